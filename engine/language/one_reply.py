"""A line of several sentences, decided as a whole before anything is done, so that it gets one
reply (issue 27.4; docs/language/one_reply.md).

Each sentence is read by its parse alone (`_part`): a command the robot can do (DO); a greeting,
thanks or "please" (SOCIAL); a remark or a reason it did not parse and that no command after it
points back to with "it" or "that" (ASIDE: "Grab the cup. Yesterday was exhausting."); or an
imperative or a question it did not understand, a verb it has no action for, or a description a
later "it" may name (UNCLEAR: "Grab the knife. Twirl it gracefully."). A line of commands and
asides only is decided here (`foreseen`); any other (a statement, a question it understood, a
lesson) stays with `engine.language.sentences`, one sentence after another.

- An UNCLEAR part may change what is done, so nothing is done: one question names what would be
  ("I can grasp the knife, but I do not know how to twirl it. Shall I grasp the knife?"), a
  proposal (engine/language/proposals.py) whose yes does every command, whose no keeps everything.
- ASIDE parts are set aside: the commands are done, and the one reply says what was left out
  ("I will grasp the cup, leaving out 'yesterday was exhausting': I did not understand it.").
- SOCIAL parts need no reply of their own: the commands' reply answers the line.
"""

from __future__ import annotations

import re
from typing import Callable, NamedTuple

import msgspec

from engine.language import acts, context, proposals, sentences, unknown_actions
from schemas import events
from schemas.references import ReferenceState

DO, SOCIAL, ASIDE, UNCLEAR, OTHER = "do", "social", "aside", "unclear", "other"
_QUIET = frozenset({"greet", "howAreYou", "met", "thank", "praise", "listening", "obeying"})  # no reply of their own
_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")
_BACK = frozenset({"it", "its", "that", "this", "them", "they", "those", "these", "there", "one", "ones", "him", "her"})
_ASKING = frozenset({"what", "which", "where", "who", "whom", "whose", "why", "how", "when", "is", "are", "was", "were",
                     "do", "does", "did", "can", "could", "will", "would", "shall", "should", "may", "might", "have",
                     "has"})
_OPENERS = frozenset({"well", "so", "oh", "okay", "ok", "um", "uh", "and", "but", "then", "now", "also", "please", "just"})
_MOST_WORDS = 10  # a part named in a reply: its first words, then "..."


class Part(NamedTuple):
    text: str
    kind: str
    parsed: object
    said: str = ""  # the words named in the reply ("twirl it gracefully", "how to twirl")


class Line(NamedTuple):
    """What the line asks, decided as a whole: the commands' merged parse, the parts set aside (named
    in the reply), and the part that makes it ask first (or "")."""
    parsed: object
    left_out: tuple[str, ...]
    unclear: str


def foreseen(parse: Callable[[str], object], said: tuple[str, ...], knows_action: Callable[[str], bool],
             robot_name: str) -> Line | None:
    """The line's commands and what is set aside or asked about, or None for a line this policy does
    not decide (no command, or a part that is neither a command nor an aside: a statement, a question
    it understood, a lesson)."""
    parts = [_part(parse, s, knows_action, robot_name) for s in said]
    doing = [p.text for p in parts if p.kind == DO]
    if not doing or len(doing) == len(parts) or any(p.kind == OTHER for p in parts):
        return None
    parts = [_pointed_back(p, parts[i + 1:]) for i, p in enumerate(parts)]
    merged = sentences.as_one(parse, tuple(doing), knows_action)
    if merged is None:
        return None
    unclear = next((p.said for p in parts if p.kind == UNCLEAR), "")
    return Line(merged, tuple(p.said for p in parts if p.kind == ASIDE), unclear)


def _part(parse, text: str, knows_action, robot_name: str) -> Part:
    """One sentence's kind, by its parse and its first words (see the module's docstring)."""
    r = parse(sentences.presented(text) or text)
    if r.ok and r.semantics is not None and sentences.as_one(parse, (text,), knows_action) is not None:
        return Part(text, DO, r)
    if sentences.presented(text) is not None:  # "There is a cup on the left.": looked for before the command
        return Part(text, DO if r.ok and not r.unknown_words else OTHER, r)  # one not parsed: decided as said
    r = parse(text)
    name = getattr(r.semantics, "name", "")
    if r.ok and name == "SOCIAL":
        return Part(text, SOCIAL if str(r.semantics.args[2]) in _QUIET else OTHER, r)
    if r.ok and name == "INSTRUCT" and r.inferred_verbs and acts.core_name(r.semantics) not in acts.LEARNING_GOALS:
        return Part(text, UNCLEAR, r, f"how to {r.inferred_verbs[0]}")  # "Twirl it.": a verb it has no action for
    if r.ok:
        return Part(text, OTHER, r)
    words = _words(text, robot_name)
    if not words:  # "Please.", "Um."
        return Part(text, SOCIAL, r)
    if _kept_when_said(text):  # a statement kept as a belief or a description: decided as said
        return Part(text, OTHER, r)
    first = words[0]
    asks = first in _ASKING or text.rstrip().endswith("?") or _a_request(words)
    return Part(text, UNCLEAR if asks or _a_verb(first) else ASIDE, r, _named(words))


def _a_request(words: list[str]) -> bool:
    """'I will guide you ...', 'we need the cup', 'you should ...': a request or an announcement, no remark."""
    from engine.dialogue import remarks

    return len(words) > 1 and words[0] in remarks.SPEAKERS | {"you"} and (
        words[1] in remarks.ASKING or " ".join(words[1:3]) in remarks.ASKING)


def _a_verb(word: str) -> bool:
    """Whether a sentence opened by `word` is an imperative: a verb the lexicon has, or an English verb's base form."""
    from engine.nlu import morphology
    from engine.nlu.lexicon import load

    if word in load().verb_words:
        return True
    return morphology.is_verb(word) and morphology.lemminflect_module().getLemma(word, upos="VERB")[0] == word


def _pointed_back(part: Part, after: list[Part]) -> Part:
    """An aside before a command that says "it" or "that": it may be what the command points at
    ("Over there sits a silver thing. Grab it."), so it is asked about, not set aside."""
    if part.kind != ASIDE or not any(p.kind == DO and _BACK & set(_WORD.findall(p.text.lower())) for p in after):
        return part
    return part._replace(kind=UNCLEAR)


def _kept_when_said(text: str) -> bool:
    from engine.dialogue import descriptions, statements
    from engine.language import explanations

    return any(f(0, "", text) is not None for f in (explanations.told, descriptions.statement, statements.told))


def _words(text: str, robot_name: str) -> list[str]:
    words = [w for w in _WORD.findall(text.lower()) if w != robot_name.lower()]
    while words and words[0] in _OPENERS:
        words = words[1:]
    return words


def _named(words: list[str]) -> str:
    return " ".join(words[:_MOST_WORDS]) + (" ..." if len(words) > _MOST_WORDS else "")


def ask(turn, refs: ReferenceState, parts: tuple, line: Line) -> None:
    """Nothing done: the one question of a line with a part it did not understand, naming what it
    would do; a proposal whose yes does every command of the line, whose no keeps everything."""
    doing = _doing(turn, refs, parts)
    cannot = f"I do not know {line.unclear}" if line.unclear.startswith("how to ") else \
        f"I did not understand '{line.unclear}'"
    question = f"I can {doing}, but {cannot}. Shall I {doing}?"
    proposals.ask_to_do(turn, refs, parts, question, "a part of the line it did not understand")


def _doing(turn, refs: ReferenceState, parts: tuple) -> str:
    """'grasp the knife and then put it on the plate': the commands as the robot would do them."""
    phrases = []
    for part in parts:
        refs, resolution = turn.nlu.resolve(refs, part, turn.speaker)
        core = acts.core(resolution.semantics) if resolution.status == "resolved" else None
        said = acts.core(part)
        phrases.append(unknown_actions.doing(context.describer(turn, refs), core) if core is not None
                       else said.name.replace("_", " ") if said is not None else "do it")
    return " and then ".join(phrases)


def said_with_the_rest(turn, refs: ReferenceState, mark: int) -> None:
    """What the line set aside, said in the turn's one reply (the events since `mark`): after what
    it will do, or before the question it asked."""
    if not turn.line_left_out:
        return
    note = f"leaving out {', '.join(repr(x) for x in turn.line_left_out)}: I did not understand it"
    turn.line_left_out = ()
    said = [i for i in range(mark, len(turn.out)) if isinstance(turn.out[i], events.Said)]
    if said:
        last = turn.out[said[-1]]
        text = (f"I am {note}. {last.text}" if last.text.rstrip().endswith("?")
                else f"{last.text.rstrip().rstrip('.')}, {note}.")
        turn.out[said[-1]] = msgspec.structs.replace(last, text=text)
        return
    goals = [e.goal for e in turn.out[mark:] if isinstance(e, events.GoalSubmitted) and e.by == turn.speaker]
    doing = [unknown_actions.doing(context.describer(turn, refs), g) for g in goals if hasattr(g, "arity")]
    turn.say(f"I will {' and then '.join(doing)}, {note}." if doing else f"I am {note}.")
