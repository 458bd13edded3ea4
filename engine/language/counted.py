"""'There are two blocks next to the plate', 'there is a fork', 'three cups are on the table': a
claim that such things are there, counted against what the robot sees (the noun and its
modifiers resolved as 'every X that ...' in sight): agreed ("Yes, I see two blocks next to the
plate: the blue block and the red block."), or corrected ("I see only one block next to the
plate, not two: the red block."; "I do not see a fork."). Judged as any claim is
(`claim_judged`), and the things counted are the group spoken of ("... Point at them.")."""

from __future__ import annotations

import msgspec

from engine.language import context
from engine.nlu import quantities
from engine.wording import generate
from schemas import events
from schemas.claims import THERE
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, fact

CLAIM, SEEN = "claim", "seen"
_HOW_MANY = ("indefinite", "definite", "every", "anyOf")  # replaced by "every one of them in sight"
_RELATIONS = {"next_to": "next to", "left_of": "to the left of", "right_of": "to the right of", "on": "on",
              "in_front_of": "in front of", "behind": "behind", "near": "near", "in": "in", "under": "under"}


def existence_claim(semantics: Term) -> tuple[Variable, int | None] | None:
    """(the thing said to be there, the number said or None) of a claim that something is
    there ("there are two blocks", "a cup is on the table"); None for any other utterance."""
    if not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT" and semantics.arity == 3):
        return None
    core, *said = conjuncts(semantics.args[2])
    if not (isinstance(core, Predicate) and core.name == CLAIM and core.arity == 1 and isinstance(core.args[0], Predicate)
            and core.args[0].name == SEEN and isinstance(core.args[0].args[0], Variable)):
        return None
    thing = core.args[0].args[0]
    props = [p.name for p in said if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == thing]
    return thing, quantities.count(props)


def _every_in_sight(semantics: Predicate, thing: Variable) -> Predicate:
    """The claim's content as a description of every one of them in sight (its count left out)."""
    core, *said = conjuncts(semantics.args[2])
    kept = [p for p in said if not (isinstance(p, Predicate) and p.arity == 1 and p.args[0] == thing
                                    and (p.name in _HOW_MANY or p.name.startswith(quantities.COUNT)))]
    marks = [Predicate("every", (thing,)), Predicate("definite", (thing,))]
    return Predicate(semantics.name, (semantics.args[0], semantics.args[1], conj([core, *kept, *marks])))


SEEING_ASKED, EXISTS_ASKED = "askSeeing", "askExists"


def as_claim(semantics: Term) -> Term | None:
    """'Do you see two blocks?', 'are there blocks on the table?', 'are there three cups near the
    plate?': a question whether several things are there, as the claim that they are (judged the
    same way, answered once for them all); None for any other utterance, and for one thing asked
    after ("is there a cup?": answered with where it is)."""
    if not (isinstance(semantics, Predicate) and semantics.name == "QUESTION" and semantics.arity == 3):
        return None
    core, *said = conjuncts(semantics.args[2])
    thing = None
    if isinstance(core, Predicate) and core.name == SEEING_ASKED and core.arity == 1:
        thing = core.args[0]
    elif isinstance(core, Predicate) and core.name == EXISTS_ASKED and core.arity == 1:
        marks = conjuncts(core.args[0])
        thing = next((m.args[0] for m in marks if isinstance(m, Predicate) and m.name == "asked" and m.arity == 1), None)
        thing = thing if len(marks) == 2 and Predicate(SEEN, (thing,)) in marks else None
    props = {p.name for p in said if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == thing}
    if not isinstance(thing, Variable) or not (quantities.PLURAL in props or quantities.count(props) is not None):
        return None
    claim = Predicate(CLAIM, (Predicate(SEEN, (thing,)),))
    return Predicate("STATEMENT", (semantics.args[0], semantics.args[1], conj([claim, *said])))


def judge(turn, refs, semantics: Term):
    """The memory after the claim was judged and said, or None when `semantics` is no claim that
    things are there (or what they are said to be near is itself ambiguous: asked as usual). A
    question whether they are there (`as_claim`) is answered so, "No" before a count corrected."""
    asked = as_claim(semantics)
    semantics = asked if asked is not None else semantics
    claimed = existence_claim(semantics)
    if claimed is None:
        return None
    thing, number = claimed
    description = _every_in_sight(semantics, thing)
    after, resolution = turn.nlu.resolve(refs, description, turn.speaker)
    if resolution.status == "ambiguous":
        return None
    counted = () if resolution.status == "failed" or resolution.hypothesised else resolution.each.get(
        thing.name, (resolution.bindings.get(thing.name),))
    counted = tuple(c for c in counted if c)
    if resolution.status == "failed":
        after = refs
    elif counted:  # what the claim is about is in focus, not what only places it ("next to the plate")
        after = msgspec.structs.replace(after, focus=counted, group=counted if len(counted) > 1 else after.group)
    turn.record(after, msgspec.structs.replace(resolution, status="resolved", reason="a claim that things are there"))
    describe, entity = context.describer(turn, after), context.entity(after)
    kind = _kind_words(semantics, thing)
    where = _where(semantics, thing, describe)
    holds = len(counted) == number if number is not None else bool(counted)
    said = reply(number, kind, where, [describe(c) for c in counted])
    if asked is None:
        turn.out.append(events.ClaimJudged(cause=turn.seq, speaker=turn.speaker, claim=_claim(number, kind, where),
                                           judged="agreed" if holds else "corrected", seen="" if holds else str(len(counted))))
    turn.say(said if asked is None or said.startswith("Yes") else f"No, {said}")  # "No, I see only one cup, ..."
    return after if counted else refs


def reply(number: int | None, kind: str, where: str, named: list[str]) -> str:
    """'Yes, I see two blocks next to the plate: the blue block and the red block.', 'I see only
    one block, not two: the red block.', 'I do not see a fork on the plate.'"""
    listing = named[0] if len(named) == 1 else ", ".join(named[:-1]) + " and " + named[-1] if named else ""
    seen = f"{quantities.number(len(named))} {kind if len(named) == 1 else quantities.plural_of(kind)}{where}"
    if number is None and len(named) > 1:
        return f"Yes, I see {seen}: {listing}."
    if number is None:
        return f"Yes, I see {listing}{where}." if named else f"I do not see {generate.indefinite((kind,))}{where}."
    if len(named) == number:
        return f"Yes, I see {seen}: {listing}." if named else f"Yes, I see no {quantities.plural_of(kind)}{where}."
    only = "only " if 0 < len(named) < number else ""  # "I see only one cup, not three", "I see no spoons, not three"
    return f"I see {only}{seen}, not {quantities.number(number)}" + (f": {listing}." if named else ".")


_SAID_BACK = ("plural", "inFocus", "activated", "familiar", "anyOf")  # "three of them": no kind said


def _kind_words(semantics: Predicate, thing: Variable) -> str:
    from engine.nlu.lexicon import load

    lexicon = load()
    said = [p.name for p in conjuncts(semantics.args[2])[1:] if isinstance(p, Predicate) and p.arity == 1
            and p.args[0] == thing and p.name not in _HOW_MANY and p.name not in _SAID_BACK
            and not p.name.startswith(quantities.COUNT)]
    words = [w for w in said if w in lexicon.adjectives] + [w for w in said if w not in lexicon.adjectives]
    noun = " ".join(words).replace("_", " ")
    return noun if words and words[-1] not in lexicon.adjectives else f"{noun} thing".strip()


def _where(semantics: Predicate, thing: Variable, describe) -> str:
    """' next to the plate': the claim's relations of the thing, in words ('' for none)."""
    said = []
    for c in conjuncts(semantics.args[2])[1:]:
        if (isinstance(c, Predicate) and c.name == "related" and c.arity == 3 and c.args[1] == thing
                and str(c.args[0]) in _RELATIONS):
            said.append(f"{_RELATIONS[str(c.args[0])]} {_named(semantics, c.args[2], describe)}")
    return "".join(f" {s}" for s in said)


def _named(semantics: Predicate, other: Term, describe) -> str:
    if isinstance(other, Constant):
        return describe(other.name)
    said = [p.name for p in conjuncts(semantics.args[2])[1:] if isinstance(p, Predicate) and p.arity == 1
            and p.args[0] == other and p.name not in ("definite", "indefinite", "familiar", "activated", "inFocus")]
    return generate.noun_phrase(tuple(said) or ("thing",))


def _claim(number: int | None, kind: str, where: str) -> Predicate:
    """The claim as a term: there(2,block,next_to_plate) ("" where no place was said)."""
    return fact(THERE, str(number) if number is not None else "some", kind.replace(" ", "_"),
                where.strip().replace(" ", "_"))
