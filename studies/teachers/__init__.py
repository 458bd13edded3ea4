"""Seed 002's simulated teachers (`model`: their traits and decisions, from teachers.toml) and the
teacher who talks to the engine through its inputs (`spoken`). Nothing of the engine: the study
through the engine drives it with their lines, and the library run decides with the same model."""
