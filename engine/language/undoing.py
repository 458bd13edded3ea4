""""Undo" said when nothing is being taught: the robot's last deed taken back, where it can be.
Right after it took a thing ("Grab the red block." "Undo."), what it took is put down again, and
said; any other deed is not undone here (the goal manager says there is no step to undo)."""

from __future__ import annotations

from engine import world
from engine.language import acts, context, free_hand, known, taking_back
from engine.language.context import Turn
from engine.wording import generate
from schemas.references import ReferenceState


def taken_last(turn: Turn, refs: ReferenceState) -> str | None:
    """The object the robot holds because the speaker's last goal, done, made it take it; None
    when a step is taught or a task shown (their undo is the lesson's), or it holds nothing so."""
    state = turn.state
    if state.goals.learning or taking_back.showing_a_task(turn) or known.teaching_a_task(state):
        return None
    held = world.held_by(state.world, turn.settings.robot)
    mine = [r for r in state.goals.records.values() if r.by == turn.speaker and r.announce != "now"]
    last = max(mine, key=lambda r: r.goal_id, default=None)
    if len(held) != 1 or last is None or last.status != "succeeded":
        return None
    taken = free_hand.hand_after(last.goal, turn.settings.robot, state.goals.scripts, None, context.entity(refs))
    return taken if taken == held[0] else None


def put_back(turn: Turn, refs: ReferenceState, thing: str) -> tuple[ReferenceState, bool]:
    """'Undo.' after a grasp: the thing put down again, said first, as its release."""
    from engine.language.turn import command  # the turn goes on (turn.py imports this module)

    name = generate.object_phrase(turn.state.world.objects, thing)
    release = turn.nlu.parse(f"release {name}", turn.speaker, turn.heard.robot_name, turn.heard.agents)
    if not (release.ok and acts.core_name(release.semantics) == RELEASE):
        return refs, False
    turn.say(generate.put_down_again(name))
    return command(turn, refs, release.semantics)


RELEASE = "releaseObject"
