"""Several sentences in one utterance ("There is a block in the middle. Pick it up."): each is its
own turn, in the order said, so what one sets up ("it", a lesson opened, a question asked) is there
for the next.

- `split` finds the sentences: a sentence ends at '.', '!', '?' or ';' before the next word, or at
  a line break; never inside quotes ('Say "There is a fire." to the CO'), after an abbreviation
  ("Mr. Robot") or inside a number ("0.5").
- Sentences that are all commands are one turn, as if joined by "and then" (`as_one`): a question
  the first asks ("Which block do you mean?") keeps the ones after it waiting for the answer.
- A sentence that presents a thing before a command ("There is a block in the middle.", "There
  are two cups on the left.") is looking for it first, as "if you see the cup, pick it up" is:
  the command after it acts on what it presented ("it").
- Any other sentences are decided one after another: the utterance's decision ends with a
  `sentences_left` event holding the rest, which the language decider takes as the next turn.
"""

from __future__ import annotations

import re
from typing import Callable

import msgspec

from engine.language import acts
from engine.nlu import block_moves, restatements, run_on_statements, run_ons
from engine.nlu.lexicon import load
from schemas.terms import Predicate

_QUOTED = re.compile(r"\"[^\"]*\"|“[^”]*”")
_END = re.compile(r"(?<=[.!?;])\s+(?=\S)|\s*\n\s*")
_ABBREVIATIONS = frozenset({"mr", "mrs", "ms", "dr", "st", "prof", "vs", "etc", "e.g", "i.e", "approx", "no"})
MOST = 8  # sentences taken apart; the rest stay in the last one (a bound on the turns one input makes)


def split(text: str) -> tuple[str, ...]:
    """The utterance's sentences as said (their own punctuation kept), empty ones left out; a
    request said after a statement with no stop between them a sentence of its own (`run_ons.marked`)."""
    text = run_ons.marked(text)  # "i would like a cup can you bring me one"
    text = run_on_statements.marked(text)  # "the cup is dirty put it on the plate": told, then commanded
    text = _dash_before_a_command(text)  # "there are five blue blocks - pick up the middle one"
    if not any(c in text for c in ".!?;\n"):
        return (text,)
    hidden = _QUOTED.sub(lambda m: "\0" * len(m.group()), text)  # no sentence ends inside quotes
    cuts = [0]
    for m in _END.finditer(hidden):
        before = hidden[:m.start()].rstrip()
        word = before.rsplit(None, 1)[-1].rstrip(".!?;").lower() if before else ""
        if before.endswith(".") and word in _ABBREVIATIONS or _a_pause(hidden, before, m.end()):
            continue
        cuts.append(m.end())
    parts = [text[a:b].strip() for a, b in zip(cuts, cuts[1:] + [len(text)])]
    out: list[str] = []
    for p in parts:  # punctuation alone ("Grab it. . .") stays with the sentence it ends
        if out and not any(c.isalnum() for c in p):
            out[-1] = f"{out[-1]} {p}".strip()
        elif p:
            out.append(p)
    if len(out) > MOST:
        out = out[: MOST - 1] + [" ".join(out[MOST - 1:])]
    return restatements.joined(block_moves.kept_still(tuple(out), load().placement_relations)) if out else (text,)


_DASH = re.compile(r"\s+[-\u2013\u2014]{1,2}\s+(?=(?:please\s+)?(\w+))", re.IGNORECASE)


def _dash_before_a_command(text: str) -> str:
    """'On your left there are five blocks - pick up the middle one': a dash before a command ends
    the sentence before it, as a stop would; a dash before anything else ("the same colour - red")
    is left."""
    if "-" not in text and "\u2013" not in text and "\u2014" not in text:
        return text
    verbs = load().verb_words
    return _DASH.sub(lambda m: ". " if m.group(1).lower() in verbs else m.group(0), text)


def _a_pause(text: str, before: str, next_at: int) -> bool:
    """An ellipsis before a word not capitalised ("grab the... the knife"): a pause in the sentence."""
    return (before.endswith("..") or before.endswith("\u2026")) and next_at < len(text) and text[next_at].islower()


def presented(sentence: str, before_a_command: bool = True) -> str | None:
    """'There is a block in the middle.' -> 'find a block in the middle': what a sentence that
    presents a thing before a command asks (looking for it first); None for any other sentence."""
    from engine.nlu import presentations  # the shapes are read from the lexicon's relation words

    return presentations.presented(sentence, before_a_command)


def as_one(parse: Callable[[str], object], sentences: tuple[str, ...], knows_action: Callable[[str], bool]):
    """The sentences as one turn of commands in order, when every one of them is a command the
    robot may act on (a sentence that presents a thing looks for it): the parses merged as one
    sequence ("grab the block. put it on the plate." as "grab the block and then put it on the
    plate"); None when one is not (a statement, a question, a lesson's start, a word unknown)."""
    from engine.nlu import partitives  # the NLU is imported to decide only

    results = []
    for i, sentence in enumerate(sentences):
        searched = presented(sentence) if i < len(sentences) - 1 else None
        r = parse(searched or sentence)
        parts = list(r.parts) or ([r.semantics] if r.semantics is not None else [])
        last = i == len(sentences) - 1  # "Narrow the search to the cups.": a domain for the commands after it
        if not r.ok or r.unknown_words or r.inferred_verbs or not parts or not all(
                _a_command(p, knows_action) or not last and partitives.restricts(p) or i and partitives.describes(p)
                for p in parts):
            return None
        results.append((r, parts))
    first = results[0][0]
    merged = partitives.restricted(partitives.described([p for _, parts in results for p in parts]))
    if not all(_a_command(p, knows_action) for p in merged):  # a domain with no command after it
        return None
    merged = [_looking_first(p) if i < len(merged) - 1 else p for i, p in enumerate(merged)]
    return msgspec.structs.replace(
        first, semantics=merged[0], parts=merged,
        text_form=" ; ".join(r.text_form for r, _ in results),
        ignored_words=list(dict.fromkeys(w for r, _ in results for w in r.ignored_words)),
        corrected=list(dict.fromkeys(c for r, _ in results for c in r.corrected)))


def _looking_first(term):
    """A find before another command ("There are two blue blocks. Pick up the middle one."): its
    thing marked as looked for first (references.LOOKING_FIRST), so that a count the table does not
    hold is said, not a reason to stop; any other command as it is."""
    from engine.nlu.references import LOOKING_FIRST
    from schemas.terms import Variable, conj

    core = acts.core(term)
    if core is None or core.name != "findObject" or len(core.args) < 2 or not isinstance(core.args[1], Variable):
        return term
    return Predicate(term.name, (*term.args[:2], conj([term.args[2], Predicate(LOOKING_FIRST, (core.args[1],))])))


def _a_command(term, knows_action: Callable[[str], bool]) -> bool:
    """An instruction to do an action the robot has (not a lesson's start or end, not a dialogue act)."""
    if not isinstance(term, Predicate) or term.name != "INSTRUCT":
        return False
    name = acts.core_name(term)
    return name is not None and name not in acts.LEARNING_GOALS and knows_action(name)

