"""Dialogue: answers to questions and statements, follow-ups, the robot's own past (its wording is `engine.wording`)."""
