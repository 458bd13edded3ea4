"""The robot's wording: what it says, and the `said` events that carry it (built here only)."""
