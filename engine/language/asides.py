"""A statement said with a command in one utterance ("The cup is blue. Grab it.", "Pick up the
block closest to you. It is in the right half of the group."): it sets the scene for the
command, so the command's reply answers the whole utterance. A statement the robot agrees with
or takes on trust is kept as judged (`claim_judged`: nothing of what was said is lost) but gets
no sentence of its own; one it finds wrong is still said, since the person needs to know.
"""

from __future__ import annotations

import re
from typing import Callable

from schemas import events

QUIET = ("agreed", "believed")
STATEMENT = "STATEMENT"


def judged_here(state, settings, seq: int, time_ns: int, out: list) -> list:
    """A sentence's events when a command is said with it: a statement's claim judged here, as the
    dialogue subsystem judges one said alone (`world_answers.claim_judged`), with the sentence
    that agrees with it or takes it on trust left out; any other sentence's events as they are."""
    from engine.dialogue import answers, memory, world_answers
    from engine.language import projection

    language, dialogue = state.language, state.dialogue
    kept: list = []
    for event in out:
        if isinstance(event, events.CommandUnderstood) and event.act == STATEMENT \
                and event.command.name == world_answers.CLAIM:  # each claim of the sentence, in turn
            view = answers.View(state.world, state.goals, language, event.speaker, settings.robot,
                                settings.robot_name, dialogue, time_ns)
            judged = world_answers.claim_judged(view, seq, event.command)
            dialogue = _folded(memory.FOLDS, dialogue, seq, time_ns, judged)
            kept += with_a_command(judged)
            continue
        language = _folded(projection.FOLDS, language, seq, time_ns, [event])  # the references it resolved
        kept.append(event)
    return kept


def _folded(folds: dict, value, seq: int, time_ns: int, new: list):
    """A projection's value with new events folded in, as the engine will fold them."""
    for event in new:
        fold = folds.get(type(event))
        value = value if fold is None else fold(value, seq, time_ns, event)
    return value


def with_a_command(out: list) -> list:
    """A statement's events when a command is said with it: the sentence that agrees with the
    statement, or takes it on trust, left out."""
    kept: list = []
    for event in out:
        if isinstance(event, events.Said) and kept and isinstance(kept[-1], events.ClaimJudged) \
                and kept[-1].judged in QUIET:
            continue
        kept.append(event)
    return kept


def states(out: list) -> bool:
    """Whether a sentence's events take it as a statement about the world."""
    return any(isinstance(e, events.CommandUnderstood) and e.act == STATEMENT for e in out)


def is_command(parsed) -> bool:
    """Whether a sentence's parse asks the robot to do something."""
    semantics = parsed.semantics
    return parsed.ok and getattr(semantics, "name", "") == "INSTRUCT"


def command_said_before(state, utterance: int) -> bool:
    """Whether a goal was asked for earlier in the same utterance (`utterance`: its input's seq)."""
    records = state.goals.records
    return any(r.utterance == utterance for r in records.values())


# "The cup is blue, grab it.": a statement, a comma, and a command in the base form.
_SPLICED = re.compile(r"^(?P<statement>(?:the|this|that|it|there|my|your)\b[^,;]*?\b(?:is|are|'s|was|were)\b[^,;]+?)"
                      r"\s*,\s*(?:and\s+|so\s+|now\s+|please\s+)*(?P<command>(?P<verb>[a-z]+)\b[^,;]*?)\s*[.!]*$", re.I)
_NOT_COMMANDS = frozenset({"is", "are", "was", "were", "it", "that", "this", "the", "a", "an", "which", "who", "but",
                           "and", "or", "not", "so", "then", "i", "you", "we", "they", "he", "she", "if", "when"})


def spliced(said: tuple[str, ...], parses_whole: Callable[[str], bool]) -> tuple[str, ...]:
    """An utterance's sentences with a statement and a command joined by a comma said apart
    ("The cup is blue, grab it." -> "The cup is blue.", "grab it."), unless the grammar takes
    the whole (`parses_whole`: "That was a mistake, try again." is one correction)."""
    if len(said) != 1 or "," not in said[0]:
        return said
    m = _SPLICED.match(said[0].strip())
    if m is None or m["verb"].lower() in _NOT_COMMANDS:
        return said
    from engine.nlu import morphology

    if not morphology.is_verb(m["verb"].lower()) or morphology.lemminflect_module().getLemma(
            m["verb"].lower(), upos="VERB")[0] != m["verb"].lower():
        return said
    return said if parses_whole(said[0]) else (m["statement"] + ".", m["command"] + ".")


_A_NO_ALONE = re.compile(r"^\s*(?:(?:oh|oops|whoops|sorry|wait|hey|whoa|uh|um|err?|hmm)[\s,]*)*(?:no+|nope|nah|oops|whoops|"
                         r"sorry|wait|wrong)(?:[\s,]+no+)*[\s.!]*$", re.I)


def joined_to_a_no(said: tuple[str, ...]) -> tuple[str, ...]:
    """A no said as a sentence of its own before the rest, joined to it ("No! The plate!" ->
    "No, the plate!", a correction; "Oops. Grab the cup." -> "Oops, grab the cup.")."""
    if len(said) < 2 or _A_NO_ALONE.match(said[0]) is None:
        return said
    return (said[0].strip().rstrip(".!") + ", " + said[1][:1].lower() + said[1][1:],) + said[2:]
