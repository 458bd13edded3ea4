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


# "Undo" as a verb phrase, read by its parts where the lexicon's phrases ("undo that", "undo the last
# step") stop: a verb of undoing and what it undoes, the last deed said any way ("undo last action",
# "revert your previous move", "reverse what you just did", "take back the last thing").
UNDOING = frozenset({"undo", "reverse", "revert", "unwind", "rewind", "unmake"})
LATEST = frozenset({"last", "previous", "latest", "recent", "final", "most"})
DEEDS = frozenset({"step", "action", "move", "thing", "command", "one", "change", "motion", "movement", "deed", "grab",
                   "grasp", "instruction", "operation", "task"})
_AROUND = frozenset({"please", "now", "that", "it", "this", "the", "your", "my", "just", "again", "simon", "robot"})


def undo_parse(parsed, text: str, speaker: str, robot_name: str):
    """The parse of an undo the lexicon's phrases do not take ("undo last action"), or None (most utterances)."""
    if parsed.ok:
        return None
    words = [w for w in text.lower().replace(",", " ").replace(".", " ").replace("!", " ").split() if w != robot_name.lower()]
    verbs = [i for i, w in enumerate(words) if w in UNDOING or w == "take" and "back" in words[i + 1:]]
    if len(verbs) != 1 or not _the_last_deed([w for w in words[verbs[0] + 1:] if w != "back"]) \
            or not set(words[:verbs[0]]) <= _AROUND:
        return None
    import msgspec

    from schemas.terms import Constant, Predicate

    undo = Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Constant(acts.UNDO_STEP)))
    return msgspec.structs.replace(parsed, ok=True, semantics=undo, parts=[], error="", unknown_words=[],
                                   inferred_verbs=[], understood="")


def _the_last_deed(words: list[str]) -> bool:
    """'last action', 'your previous move', 'what you just did', 'it': the robot's last deed."""
    if words[:2] == ["what", "you"]:
        return set(words[2:]) <= {"just", "did", "have", "done", "last", "did", "now", "please"}
    return set(words) <= _AROUND | LATEST | DEEDS
