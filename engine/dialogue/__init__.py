"""Dialogue: natural-language generation of the robot's replies."""

from engine.dialogue.generate import ambiguity_question, failure, not_understood, objective, ok, unknown_action

__all__ = ["ambiguity_question", "failure", "not_understood", "objective", "ok", "unknown_action"]
