"""Plurals, quantities and groups in a reference (issue 27.3): which things a plural stands for.

A definite plural is every one of its kind that fits ("the blocks", "the ones on the plate",
"the three cups": that many, else said); an indefinite number is that many of them, any ("two
blocks", "two of the cups"); "them", "those", "one of them" refer back to the last group spoken
of as one, else to what is in focus; "the rest", "the other cups" are the ones of the kind not
just spoken of. `engine/nlu/references.py` asks this module and builds the entities; this module
knows words and ids only (no percept geometry), so it imports nothing of the resolution.
"""

from __future__ import annotations

from typing import Callable, Iterable

import msgspec

from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Variable

PLURAL, EVERY, ANY_OF, OTHER = "plural", "every", "anyOf", "other"
COUNT = "count_"
GROUP = "group"  # "the pile", "the cluster": a group said by its own noun
BACK = ("inFocus", "activated", "familiar")  # "them", "these", "those": said of what was spoken of
_NUMBERS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")


def count(props: Iterable[str]) -> int | None:
    """How many were said ("the three cups": 3), or None."""
    return next((int(p[len(COUNT):]) for p in props if p.startswith(COUNT) and p[len(COUNT):].isdigit()), None)


def as_quantified(given: str, props: tuple[str, ...]) -> tuple[str, ...]:
    """The properties with what a plural or a number says of how many: a definite plural or
    number is every one of them ("the blocks", "the two cups"), an indefinite number that many,
    any of them ("two blocks")."""
    if given == "definite" and EVERY not in props and (PLURAL in props or count(props) is not None):
        return props + (EVERY,)
    if given == "indefinite" and EVERY in props and count(props) is not None and ANY_OF not in props:
        return props + (ANY_OF,)
    return props


def as_group(props: tuple[str, ...]) -> tuple[str, ...]:
    """'The pile', 'this cluster': every one of the things it groups, said back as 'all of them'."""
    return tuple(p for p in props if p != GROUP) + (PLURAL, EVERY)


def refers_back(given: str, props: tuple[str, ...]) -> bool:
    """'Them', 'those blocks', 'one of them', 'all of these': a plural said of things spoken of."""
    return given in BACK and PLURAL in props


def spoken_of(state: ReferenceState, fits: Callable[[str], bool]) -> tuple[str, ...]:
    """The reference ids a plural said back stands for: the last group spoken of as one, else
    what is in focus, else what was spoken of lately, each kept if `fits` (of the kind said)."""
    for pool in (state.group, state.focus, state.activated):
        found = tuple(rid for rid in pool if fits(rid))
        if found:
            return found
    return ()


def rest(spoken: set[str], percepts: list[tuple[str, str, set[str]]], kind: set[str]) -> list[str]:
    """'The rest', 'the other blocks': the percept ids of the kind said that are not the ones
    spoken of (`spoken`, percept ids); with no kind said, of a type spoken of when others of it
    are in sight, else every other thing. `percepts`: (id, type, its properties), in order."""
    others = [(pid, props) for pid, _, props in percepts if pid not in spoken]
    if kind:
        return [pid for pid, props in others if kind <= props]
    for type_ in dict.fromkeys(t.rsplit("_", 1)[-1] for pid, t, _ in percepts if pid in spoken):
        alike = [pid for pid, props in others if type_ in props]
        if alike:
            return alike
    return [pid for pid, _ in others]


def counted(ids: tuple[str, ...], props: tuple[str, ...], said: str) -> tuple[tuple[str, ...], str]:
    """Of the things that fit, those the count picks, or the reason it cannot: every one of
    them must be as many as said ("the three cups", "both blocks"); of "two blocks", "two of
    them", "one of them" any that many will do, the first in order. `said`: the kind in words."""
    n = count(props)
    if n is None:
        return ids, ""
    if ANY_OF in props and len(ids) >= n:
        return ids[:n], ""
    if ANY_OF not in props and len(ids) == n:
        return ids, ""
    return (), miscounted(len(ids), n, said)


def miscounted(seen: int, said_count: int, kind: str) -> str:
    """'I see only one blue block, not two' (or 'three blocks, not two' when more were seen)."""
    only = "only " if seen < said_count else ""
    return f"I see {only}{number(seen)} {kind if seen == 1 else plural_of(kind)}, not {number(said_count)}"


def number(n: int) -> str:
    return _NUMBERS[n] if 0 <= n < len(_NUMBERS) else str(n)


def plural_of(phrase: str) -> str:
    """'blue block' -> 'blue blocks' (lemminflect, the parser's own morphology library)."""
    from engine.nlu import morphology  # its tables from the build cache

    head, _, last = phrase.rpartition(" ")
    forms = morphology.lemminflect_module().getInflection(last, tag="NNS") if last else ()
    return f"{head} {forms[0] if forms else last + 's'}".strip()


def group_meant_by_one(state: ReferenceState, given: str, props: tuple[str, ...], said_a_noun: bool) -> frozenset[str]:
    """'The one closest to you', 'the short one', 'a red one' said with no noun: "one" stands for
    the noun last spoken of (an N-bar ellipsis), so its thing is one of the group just spoken of
    ("There are two blocks.", "Look at the silver things."), else one of the kind of the one thing
    in focus when several of that kind are in sight ("Look at the blue block. Point at the right
    one."). The percept ids it is one of; empty when nothing was spoken of."""
    if said_a_noun or given not in ("definite", "indefinite") or OTHER in props or not state.focus:
        return frozenset()
    grounded = state.groundings()
    if state.group and state.focus[0] in state.group:  # "two blocks near the plate": the plate only places them
        focused = [p for p in state.percepts if p.id in {grounded.get(rid) for rid in state.focus}]
        if len(focused) >= 2 and len({p.type for p in focused}) == 1:  # "a plate and two blocks": the blocks, said last
            return frozenset(p.id for p in focused)
        return frozenset(grounded[rid] for rid in state.group if rid in grounded)
    focused = next((p for p in state.percepts if p.id == grounded.get(state.focus[0])), None)
    if focused is None or len(state.focus) > 1:
        return frozenset()
    kind = focused.type.rsplit("_", 1)[-1]
    alike = frozenset(p.id for p in state.percepts if p.type.rsplit("_", 1)[-1] == kind)
    return alike if len(alike) >= 2 else frozenset()


def spoken_together(state: ReferenceState, spoken: Iterable[str]) -> ReferenceState:
    """The memory with the things one turn's commands spoke of, in order, as the last group ("look
    at the knife and the spoon": "them", "the longer one"), when they are several things and the
    group is not already one a command spoke of as one (then unchanged, the same value)."""
    things = {e.ref_id for e in state.entities}
    together = tuple(dict.fromkeys(rid for rid in spoken if rid in things))
    if len(together) < 2 or set(together) <= set(state.group):
        return state
    return msgspec.structs.replace(state, group=together)


def acted_on(semantics, bindings: dict[str, str]) -> list[str]:
    """The reference ids an act is about, its core's ("find two blocks next to the plate": the
    blocks, not the plate that only places them); every one bound when its core names none."""
    from schemas.terms import atoms, conjuncts

    core = conjuncts(semantics.args[2])[0] if isinstance(semantics, Predicate) and semantics.arity == 3 else None
    named = {str(a) for a in atoms(core) if isinstance(a, Constant)} if core is not None else set()
    about = [rid for rid in bindings.values() if rid in named]
    return about or list(bindings.values())


def remembered(state: ReferenceState, groups: Iterable[tuple[str, ...]],
               seen_fewer: Iterable[tuple[str, ...]] = ()) -> ReferenceState:
    """The memory with the last group spoken of as one (for 'them', 'the rest', 'the middle one');
    unchanged when the command spoke of none. `seen_fewer`: groups said as more than are seen
    ("find two blue blocks" with one in sight), a group even when one is seen."""
    several = [g for g in groups if len(g) >= 2] + [g for g in seen_fewer if g]
    if not several:
        return state
    return msgspec.structs.replace(state, group=tuple(several[-1]))


EACH_OTHER = "eachOther"  # the place of "put the blocks together", "stack them" (lexicon)


def placed_by_itself(core, each: dict[str, tuple[str, ...]]):
    """putObject(self,X,REL,eachOther) of one thing ("stack the red block", "put the cup together"):
    no place is said for it, so putObject(self,X) (asked where); `core` as it was otherwise."""
    if not (isinstance(core, Predicate) and core.name == "putObject" and len(core.args) == 4
            and core.args[3] == Constant(EACH_OTHER) and isinstance(core.args[1], Variable)):
        return core
    return core if len(each.get(core.args[1].name, ())) > 1 else Predicate(core.name, core.args[:2])
