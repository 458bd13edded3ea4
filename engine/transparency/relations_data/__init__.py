"""Relation training examples, their seeded generator and the trained models."""
