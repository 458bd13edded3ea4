"""What a person says they see or counted ("I counted two blocks", "I see a cup", "I found the
knife", "I noticed three spoons"), checked against what the robot sees: agreed ("Yes, I see two
blocks too."), or corrected with what it sees ("I see two blocks, not three: the blue block and
the red block."). Recorded as a claim judged (`claim_judged`: sees(<speaker>,<number>,<words>)),
as any statement about the world is.

The form, as the parser writes it: STATEMENT(s,self,V(s,X) ∧ <words of X> ∧ [count_N(X)]), V a
verb of seeing or counting in any of its forms.
"""

from __future__ import annotations

from engine.goals import descriptions as object_descriptions
from engine.wording import generate
from schemas import events
from schemas.claims import SEES
from schemas.terms import Constant, Predicate, Term, conjuncts, fact

PERCEIVING = frozenset({"see", "saw", "seen", "sees", "count", "counted", "counts", "notice", "noticed", "spot",
                        "spotted", "find", "found", "observe", "observed", "spy", "spied", "discover", "discovered"})
FIND = "findObject"  # "I spotted two knives": a synonym of finding, said with a number
_MARKS = frozenset({"indefinite", "definite", "familiar", "activated", "inFocus", "plural", "every", "seen"})
_NUMBERS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")


def report(semantics: Term, speaker: str) -> tuple[tuple[str, ...], int | None] | None:
    """(the words said of what was seen, how many were said: None when no number) of a person's
    report of seeing or counting; None for any other utterance."""
    if not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT" and semantics.arity == 3):
        return None
    core, *said = conjuncts(semantics.args[2])
    if not (isinstance(core, Predicate) and core.name in PERCEIVING | {FIND} and core.arity == 2
            and core.args[0] == Constant(speaker)):
        return None
    x = core.args[1]
    props = [p.name for p in said if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == x]
    if len(props) != len(said):
        return None  # something else said of another thing: not a plain report
    counts = [int(p[6:]) for p in props if p.startswith("count_") and p[6:].isdigit()]
    words = tuple(p for p in props if p not in _MARKS and not p.startswith("count_"))
    if core.name == FIND and not counts:
        return None  # "I found the knife": the person's own finding (the role swap), not a count
    return words, (counts[0] if counts else None)


def checked(seq: int, speaker: str, words: tuple[str, ...], number: int | None, objects: dict) -> list:
    """The claim judged and the reply, from the objects in sight."""
    from engine.wording.said import say

    seen = [oid for oid in sorted(objects) if object_descriptions.fits_words(objects[oid], words)]
    kind = words or ("thing",)
    claim = fact(SEES, speaker, str(number) if number is not None else "some", "_".join(kind))
    if number is None:
        holds = bool(seen)
        reply = (f"Yes, I see {_listing(objects, seen)} too." if holds
                 else f"I do not see {generate.noun_phrase(kind, 'a')}.")
    else:
        holds = len(seen) == number
        things = _counted(kind, len(seen))
        reply = (f"Yes, I see {things} too." if holds else
                 f"I see {things}, not {_word(number)}" + (f": {_listing(objects, seen)}." if seen else "."))
    return [events.ClaimJudged(cause=seq, speaker=speaker, claim=claim, judged="agreed" if holds else "corrected",
                               seen="" if holds else f"{len(seen)}"),
            say(seq, reply, speaker)]


def _word(n: int) -> str:
    return _NUMBERS[n] if 0 <= n < len(_NUMBERS) else str(n)


def _counted(kind: tuple[str, ...], n: int) -> str:
    phrase = generate.noun_phrase(kind, "")[1:]
    return f"{_word(n)} {phrase}" if n == 1 else f"{_word(n)} {_plural(phrase)}"


def _plural(phrase: str) -> str:
    from engine.nlu import morphology  # the parser's own morphology library, its tables from the build cache

    head, _, last = phrase.rpartition(" ")
    forms = morphology.lemminflect_module().getInflection(last, tag="NNS")
    return f"{head} {forms[0] if forms else last + 's'}".strip()


def _listing(objects: dict, ids: list[str]) -> str:
    names = [generate.object_phrase(objects, oid) for oid in ids]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
