"""A thing asked for once is done once (docs/language/reply_policy.md, section 2): "grab the cup and give it to me"
(the learned 'pass' grasps the cup itself), "grab the cup. grab the cup.", "put the cup on the plate, the cup
should be on the plate" (a restatement of the same request). Of two goals of one utterance, one after the
other, the first is not submitted when what the robot always does for it is where the second begins: the
second does it. Said with a word of repeating ("again", "twice", "more") the person wants it twice, and both
stay; the same goal twice in a series told step by step ("then", "until") stays as told."""

from __future__ import annotations

import re

from engine.language import free_hand
from engine.language.context import Turn
from schemas import events

REPEATING = frozenset({"again", "twice", "more", "further", "another", "repeat"})
# "move it right until it is above Y, then move it down until it touches Y": the same place reached twice, step by
# step, as the person told it (the second a finer adjustment); only a goal that the next one does more than is left
STEPWISE = frozenset({"then", "until", "lastly", "finally", "next"})
LOOKING = "findObject"  # a look first ("There are two cups. Pick up the left one."): what the person asked, kept


def dropped_repeats(turn: Turn, mark: int) -> None:
    """In the turn's events from `mark`: each goal of the speaker's whose steps begin the next one's, left out."""
    submitted = [i for i in range(mark, len(turn.out))
                 if isinstance(turn.out[i], events.GoalSubmitted) and turn.out[i].by == turn.speaker]
    if len(submitted) < 2:
        return
    words = frozenset(re.findall(r"[a-z]+", turn.heard.text.lower()))
    if REPEATING.intersection(words):
        return
    robot, scripts = turn.settings.robot, turn.state.goals.scripts
    steps = [free_hand.own_steps(turn.out[i].goal, robot, scripts) for i in submitted]
    stepwise = bool(STEPWISE.intersection(words))
    done_by_next = {submitted[k] for k in range(len(submitted) - 1)
                    if _begins(steps[k], steps[k + 1]) and not (stepwise and steps[k] == steps[k + 1])}
    if done_by_next:
        turn.out[:] = [e for i, e in enumerate(turn.out) if i not in done_by_next]


def _begins(first: list, then: list) -> bool:
    """Whether the steps `first` are where the steps `then` begin (a look alone is no step to leave out)."""
    return bool(first) and first == then[:len(first)] and any(name != LOOKING for name, _ in first)
