"""Simulated teachers the transparency tests share: one without errors, one who never demonstrates again."""

from __future__ import annotations

import numpy as np

from studies.teachers import model as teacher_model
from studies.tasks import spec as world

IDEAL_TT = dict(tt__notice=1.0, tt__misread=0.0, tt__wrong_forget=0.0, tt__re_add=1.0, tt__add_missing=1.0,
                tt__unknown_relation=0.0, tt__give_up=0.0, tt__content=0.0, tt__patience=1000, tt__miss_rate=0.0,
                tt__hard_to_recognise=0.0, tt__only_consider=0.0)
NEVER_AGAIN = dict(ntt__again_above=1.0)  # no share of the goal is more than all of it


def simulated_teacher(task: str, index: int, **changes) -> tuple[world.TaskSpec, teacher_model.Teacher]:
    """Teacher `index` of the calibrated model for `task`, with some parameters changed."""
    spec = world.load_task(task)
    model = teacher_model.with_parameters(teacher_model.load_model(), **changes)
    return spec, teacher_model.make_teacher(index, spec, np.random.default_rng(index), model)
