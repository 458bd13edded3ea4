"""While an action is taught, an instruction the robot could not take as a step ("Then lift it up
a bit." when that did not parse, "Grab the fork." with no fork in sight, "More." with nothing to
go on from) is never dropped in silence: the robot says it did not add it, as it does for a step
that failed (`engine.speech`). A question it asked back is not a drop: the answer completes the step.
"""

from __future__ import annotations

from engine.goals import phrases
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.terms import Predicate, Term

NOT_STEPS = ("SOCIAL", "QUESTION", "REPLY")  # acts that are never a step ("Yes.", asked nothing)


def note(state, seq: int, speaker: str, semantics: Term | None, out: list) -> list[events.Said]:
    """'I did not add that step to tidy.' when an action is taught and the utterance's events
    (`out`) took nothing on (no goal, no command, no question back); else nothing."""
    learning = state.goals.learning
    if not learning or (isinstance(semantics, Predicate) and semantics.name in NOT_STEPS):
        return []
    if any(isinstance(e, (events.GoalSubmitted, events.CommandUnderstood)) for e in out):
        return []
    if any(isinstance(e, events.Said) and e.text.rstrip().endswith("?") for e in out):
        return []
    text = phrases.step_not_added(learning[-1].name)
    if semantics is None:  # not understood at all: perhaps an ending the robot did not take, so it says the lesson is open
        text += f" {generate.still_learning(phrases.verb(learning[-1].name))}"
    return [say(seq, text, speaker)]
