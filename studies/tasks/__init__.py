"""Seed 002's task files (*.toml here, or any FILE.toml) and how they read (`spec`): objects on the
table, the expert goals of table 3 and the teacher's steps. Below both the teachers (`studies.teachers`,
who carry a task's steps out) and the transparency study (`studies.transparency`, which runs them)."""
