"""GH-POWER reference resolution as pure state transitions over a plain `ReferenceState`.

Givenness (Gundel et al.) decides where a referring expression is looked for:

=================  =====================  ==============================================
marker             written as             searched
=================  =====================  ==============================================
inFocus            "it"                   focus, then activated (short-term memory)
activated          "this", "that", "this  focus, activated; "this N" then as definite
                   N"
familiar           "that N"               focus, activated, long-term memory, then as
                                          definite
definite           "the N"                focus, activated, long-term memory, then the
                                          consultants; none seen: a hypothesised entity
indefinite         "a N"                  always a new (hypothesised) entity
=================  =====================  ==============================================

Consultants: the agents consultant knows agent ids and their types ("the human" ->
``human``); the vision consultant holds percepts and advertises object types and colours
(``vision_types`` empty means an open vocabulary). A new vision entity is named
``object_<n>``. Binding: when a new entity is created from a description that exactly one
unbound percept matches, it is bound to it at once; otherwise it stays hypothesised until
`bind` is called (the goal manager does, when findObject grounds it). Left and right are
in the robot's frame: +y is left, +x forward.
"""

from __future__ import annotations

import functools
import re

from typing import Callable

import msgspec

from engine.nlu import grounding as grounding_
from engine.nlu import partitives, positions, quantities, shapes, table_parts
from engine.nlu.semantics import GIVENNESS, constraints, split_content
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute, variables
from schemas.references import Agent, Entity, Pending, Percept, ReferenceState

SPATIAL = ("left", "right", "middle", "alone", "together")
QUANTITY = ("every", "anyOf")  # "every cup", "both cups": each of them (count_N: that many; anyOf: any that many)
EVERY = "every"
PLURAL = "plural"  # "the cups": of that kind, one of them asked about when several are seen
RELATED, HOLDING = "related", "holding"  # constraints a noun's modifiers put on it (see `_fits`)
EXCEPT = "except"  # related(except,x,Y): "all the blocks except the red one": x is none of what Y names
MOST, ANCHOR = "most", "anchor"  # "closest to you", "second from the left"; "the nearest cup to me" (from what)
RANK = "rank_"  # "the second block from the left": rank_2(X)
AROUND = "around"  # around(REL,x,Y): at least as many of Y as said stand in REL to x
PART = "part"  # part(SIDE,x,GROUP): "in the left half of the group", "at the centre of the cluster"
BETWEEN = "between"  # related(between,x,Y) & related(between,x,Z): between Y and Z, taken together
OTHER = "other"  # "the other one": of the kind of the thing in focus, not that thing
SEEN = "seen"  # "the block that is on the table", "the cups you see": only that it is in sight
NEGATED = "negated"  # negated(C): "the blocks which are not red", "anything that isn't on the plate"
THAN = "than"  # than(WORD,x,Y): "a block taller than the one you are holding" (WORD a size word's comparative)
DID = "did"  # did(ACTION(AGENT,x,...)): "the cup that you moved", "the block I put down"
DEEDS_KEPT = 64
# A verb's action done as one of the primitives the robot asks for ("the block you picked up": grasped)
DONE_AS = {"pickUp": ("graspObject",), "putObject": ("placeObject", "releaseObject"), "putDown": ("releaseObject",),
           "moveObject": ("moveObject", "placeObject"), "pass": ("graspObject", "moveObject", "releaseObject"),
           "lookAt": ("look",), "look": ("look",)}
ROW = "row"  # row(WHICH,x,VIEWER): "the block in the first row", "the cup in the back row"
PROPERTY = "hasProperty"  # hasProperty(x,WORD) said in a relative ("the block that is red"): a property of x
ACTS = ("INSTRUCT", "STATEMENT", "REPLY", "QUESTION", "SOCIAL")
STM_SIZE = 8


class Resolution(msgspec.Struct, frozen=True):
    status: str  # "resolved" | "ambiguous" | "failed"
    semantics: Term | None = None
    bindings: dict[str, str] = msgspec.field(default_factory=dict)
    hypothesised: list[str] = msgspec.field(default_factory=list)
    question: str = ""
    reason: str = ""  # why it failed or asked; resolved, what of a description fitted nothing ("none is ...")
    # "every cup", "the cups", "both plates": a variable that stands for several, each one's id in
    # order (the semantics binds the first); the dialogue does the command for each
    each: dict[str, tuple[str, ...]] = msgspec.field(default_factory=dict)


# ---- consultants: percepts and agents ---------------------------------------------


def observe_objects(state: ReferenceState, objects: list[tuple]) -> ReferenceState:
    """Replace the vision consultant's percepts by these (id, type, colour, (x, y, z)), each
    perhaps followed by its size (x, y, z extents) and the agent holding it."""
    percepts = tuple(_percept_of(*o) for o in sorted(objects, key=lambda o: o[0]))
    return msgspec.structs.replace(state, percepts=percepts)


def _percept_of(oid: str, type_: str, colour: str, position, size=(), holder: str = "") -> Percept:
    return Percept(oid, type_, colour, tuple(float(v) for v in position), tuple(float(v) for v in size), holder or "")


def observe_agents(state: ReferenceState, places: list[tuple[str, tuple]]) -> ReferenceState:
    """Where each agent is, (id, (x, y, z)), for what is said of a thing relative to one."""
    found = tuple(Percept(aid, "agent", "", tuple(float(v) for v in pos[:3])) for aid, pos in sorted(places))
    return msgspec.structs.replace(state, places=found)


def observe_deeds(state: ReferenceState, deeds: list[tuple[str, str, str]]) -> ReferenceState:
    """What the robot did, oldest first: (actor, primitive, object id), for "the cup you moved"."""
    return msgspec.structs.replace(state, deeds=tuple(deeds[-DEEDS_KEPT:]))


def add_agent(state: ReferenceState, agent_id: str, types: tuple[str, ...] = ("agent",)) -> ReferenceState:
    """Let the agents consultant know an agent (replacing one with the same id)."""
    others = tuple(a for a in state.agents if a.id != agent_id)
    return msgspec.structs.replace(state, agents=others + (Agent(agent_id, tuple(types)),))


def advertise_vision(state: ReferenceState, types: list[str]) -> ReferenceState:
    """Restrict the vision consultant to the types and properties it says it can perceive."""
    return msgspec.structs.replace(state, vision_types=tuple(sorted(set(types))))


def bind(state: ReferenceState, ref_id: str, percept_id: str) -> ReferenceState:
    """Ground a reference id in a percept (e.g. after findObject found it)."""
    return state.bound(ref_id, percept_id)


def grounding(state: ReferenceState, ref_id: str) -> str | None:
    """The percept a reference id is bound to, if any."""
    for e in state.entities:
        if e.ref_id == ref_id:
            return e.percept
    return None


def entity(state: ReferenceState, ref_id: str) -> Entity | None:
    for e in state.entities:
        if e.ref_id == ref_id:
            return e
    return None


def _percept(state: ReferenceState, pid: str | None) -> Percept | None:
    for p in state.percepts:
        if p.id == pid:
            return p
    return None


def _percept_props(p: Percept) -> set[str]:
    props = {p.type, p.colour, f"{p.colour}_{p.type}"} if p.colour else {p.type}
    if "_" in p.type:
        props.add(p.type.rsplit("_", 1)[-1])  # a "red_block" is also a "block"
    props |= {_plural(word) for word in list(props) if word and word != p.colour}  # "the blocks": each is one
    props.add("object")
    return props | _shape_words(p.size)  # "the square block", "the rectangular one"


@functools.lru_cache(maxsize=256)
def _shape_words(size: tuple[float, ...]) -> frozenset[str]:
    """The lexicon's shape words that a thing of these dimensions fits (engine/nlu/shapes.py)."""
    from engine.nlu.lexicon import load

    fitting = shapes.of_size(size)
    return frozenset(w for w, shape in load().shapes.items() if shape in fitting) if fitting else frozenset()


def _plural(noun: str) -> str:
    return noun + ("es" if noun.endswith(("s", "sh", "ch", "x")) else "s")


def _singular(word: str, types: set[str]) -> str:
    """'blocks' -> 'block' when a candidate is a block (the question names one of them)."""
    return next((t for t in sorted(types) if _plural(t) == word), word)


def _entity_props(state: ReferenceState, e: Entity) -> set[str]:
    props = set(e.properties) | {"object"}
    p = _percept(state, e.percept)
    if p is not None:
        props |= _percept_props(p)
    return props


# ---- resolution ---------------------------------------------------------------------


def _descriptions(refs: list[Predicate], order: list[str]) -> list[tuple[str, str, tuple[str, ...]]]:
    """Per reference variable, in order: (variable, givenness, properties)."""
    out = []
    for var in order:
        props = [r.name for r in refs if r.args[0] == Variable(var)]
        given = next((p for p in props if p in GIVENNESS), "definite")
        out.append((var, given, tuple(p for p in props if p not in GIVENNESS)))
    return out


ALONE = "alone"  # "the block by itself", "the one on its own": the furthest from anything else in sight
LOOKING_FIRST = "lookingFirst"  # lookingFirst(x): a find before another command (engine/language/sentences.py)
TOGETHER = "together"  # "the touching blocks", "the blocks next to each other": each near another of them
TOGETHER_M = 0.12  # things this close (centre to centre) are together: touching, or about a block apart


def _alone_pick(state: ReferenceState, ids: list[str]) -> list[str]:
    """Of the candidates, those whose nearest other thing in sight is the furthest away."""
    apart = {}
    for i in ids:
        p = _percept(state, i)
        others = [grounding_.distance(p, q) for q in state.percepts if p is not None and q.id != p.id and not q.holder]
        if p is not None and others:
            apart[i] = round(min(others), 3)
    if len(apart) < 2:
        return ids
    best = max(apart.values())
    return [i for i in ids if apart.get(i) == best]


def _together_pick(state: ReferenceState, ids: list[str]) -> list[str]:
    """Of the candidates, those near another of them; one candidate is a group of one, kept."""
    located = [p for i in ids if (p := _percept(state, i)) is not None]
    if len(located) < 2:
        return ids
    return [p.id for p in located if any(q.id != p.id and grounding_.distance(p, q) <= TOGETHER_M for q in located)]


def _spatial_pick(state: ReferenceState, ids: list[str], spatial: list[str]) -> list[str]:
    """Keep the candidates (percept ids) that fit left/right/middle in the robot's frame, those
    standing alone, and those together with others of them, when that is said."""
    if ALONE in spatial:
        ids = _alone_pick(state, ids)
    if TOGETHER in spatial:
        ids = _together_pick(state, ids)
    for word in spatial:
        located = [(p.position[1], p.id) for i in ids if (p := _percept(state, i)) is not None]
        if len(located) < 2:
            continue
        located.sort()
        if word == "left":
            top = located[-1][0]
            ids = [i for y, i in located if y == top]
        elif word == "right":
            low = located[0][0]
            ids = [i for y, i in located if y == low]
        elif word == "middle" and len(located) % 2 == 1:
            ids = [located[len(located) // 2][1]]
    return ids


def _kind(props: tuple[str, ...]) -> tuple[str, ...]:
    """The properties a referent must have (not where it is, how big, or how many)."""
    return tuple(p for p in props if p not in SPATIAL and p != OTHER and not _is_marker(p))


def _is_marker(prop: str) -> bool:
    return (prop in QUANTITY or prop in (PLURAL, SEEN, MEDIUM, LOOKING_FIRST) or prop.startswith(("count_", RANK))
            or prop in _size_words())


MEDIUM = "medium"  # the middle one by volume ("the medium block"): of an odd number of different sizes
_NONE_OF_THAT_SIZE = re.compile(r", so (?:neither|none) is the [a-z]+ one$")


def singles_out_none(reason: str) -> bool:
    """Whether a failure's reason is that the size words fit none (an answer, not a failure to understand)."""
    return bool(_NONE_OF_THAT_SIZE.search(reason))


def _same_size(state: ReferenceState, ids: list[str], props: tuple[str, ...]) -> str:
    """'The large block' when every block is as large as the others (or 'the medium block' of
    two): why none is singled out, or "" when the sizes pick one or no size word was said."""
    sizes = _size_words()
    said = [p for p in props if (p in sizes and sizes[p][0] != "distance") or p == MEDIUM]
    percepts = [p for i in ids if (p := _percept(state, i)) is not None]
    if not said or len(percepts) < 2:
        return ""
    word = said[0]
    measure_ = sizes[word][0] if word in sizes else "volume"
    values = {grounding_.measure(p, measure_) for p in percepts}
    types = {p.type.rsplit("_", 1)[-1] for p in percepts}  # "the larger of the two blocks": of their kind
    things = _plural(_said(_kind(props)) if _kind(props) else types.pop() if len(types) == 1 else "thing")
    none = "neither" if len(percepts) == 2 else "none"
    if None in values:
        return ""
    if len(values) > 1:
        if word == MEDIUM and len(percepts) % 2 == 0:
            return f"I see {len(percepts)} {things} of different sizes, so {none} is the medium one"
        return ""
    same = {"volume": "size", "height": "height", "length": "length", "width": "width", "extent": "length"}[measure_]
    return f"the {things} are {'both' if len(percepts) == 2 else 'all'} the same {same}, so {none} is the {word} one"


def _size_words() -> dict[str, tuple[str, bool, str]]:
    from engine.nlu.lexicon import load

    return load().sizes


def _size_pick(state: ReferenceState, ids: list[str], props: tuple[str, ...], rank: int = 1,
               as_class: bool = False) -> list[str]:
    """Keep the candidates (percept ids) that the size words single out: the most (or least) of
    the measure, or the `rank`-th most of the last one said ("the second-closest block", "the
    third largest cup"); a size word said of one candidate, or of things without sizes, keeps them all.
    `as_class` (a plural, an indefinite): a plain size word keeps those of that size
    (`grounding.of_that_size`: "the big ones", "a small block")."""
    sizes = _size_words()
    if as_class:
        for word in (p for p in props if p in sizes and sizes[p][2] == "positive" and sizes[p][0] != "distance"):
            measure, more, _ = sizes[word]
            percepts = [q for i in ids if (q := _percept(state, i)) is not None]
            fit = {p.id for p in grounding_.of_that_size(percepts, measure, more)}
            ids = [i for i in ids if i in fit]
        props = tuple(p for p in props if not (p in sizes and sizes[p][2] == "positive" and sizes[p][0] != "distance"))
    if MEDIUM in props:
        ranked = grounding_.by_size([p for i in ids if (p := _percept(state, i)) is not None], "volume", True)
        if len(ranked) % 2 == 1 and len(ranked) >= 3:
            ids = [ranked[len(ranked) // 2].id]
    said = [p for p in props if p in sizes]
    for n, word in enumerate(said):
        measure, more, _ = sizes[word]
        ranked = grounding_.by_size([p for i in ids if (p := _percept(state, i)) is not None], measure, more)
        if len(ranked) >= 2:
            values = sorted({round(v, 6) for p in ranked if (v := grounding_.measure(p, measure)) is not None},
                            reverse=more)
            nth = values[min(rank if n == len(said) - 1 else 1, len(values)) - 1]
            ids = [p.id for p in ranked if round(grounding_.measure(p, measure), 6) == nth]  # type: ignore[arg-type]
    return ids


def _memory_match(state: ReferenceState, pool: tuple[str, ...], props: tuple[str, ...]) -> list[str]:
    out = []
    for rid in pool:
        e = entity(state, rid)
        if e is not None and set(_kind(props)) <= _entity_props(state, e) and rid not in out:
            out.append(rid)
    return out


def _long_term(state: ReferenceState) -> tuple[str, ...]:
    return tuple(e.ref_id for e in reversed(state.entities))


def _new_entity(state: ReferenceState, props: tuple[str, ...], percept: str | None) -> tuple[ReferenceState, str]:
    rid = f"object_{state.next_object}"
    e = Entity(rid, "vision", _kind(props), percept)
    return msgspec.structs.replace(state, entities=state.entities + (e,), next_object=state.next_object + 1), rid


def _can_perceive(state: ReferenceState, props: tuple[str, ...]) -> bool:
    return not state.vision_types or set(_kind(props)) <= set(state.vision_types)


class _Outcome(msgspec.Struct, frozen=True):
    status: str
    ref_id: str = ""
    candidates: tuple[str, ...] = ()
    reason: str = ""
    hypothesised: bool = False
    group: tuple[str, ...] = ()  # every referent of a quantified phrase, ref_id first
    note: str = ""  # what of the description fitted nothing, when the thing was taken (or asked) without it


class Fits(msgspec.Struct, frozen=True):
    """What a noun's modifiers require of a percept: each (relation, reference percept), each
    (relation, agent) side, or (holding, agent); strictly by the relation models, loosely as
    people say it; and the superlatives that pick among those that fit (`positions`)."""

    related: tuple[tuple[str, Percept | None], ...] = ()
    holders: tuple[str, ...] = ()
    said: str = "like that"
    sides: tuple[tuple[str, positions.Anchor], ...] = ()  # "in front of you", "to my left"
    ranks: tuple[tuple[str, positions.Anchor], ...] = ()  # "closest to you", "furthest to the left"
    anchor: positions.Anchor | None = None  # "the nearest cup to me": whom "nearest" is said from
    between: tuple[tuple[Percept | None, Percept | None], ...] = ()  # "between the cup and the plate"
    parts: tuple[tuple[str, tuple[Percept, ...]], ...] = ()  # "in the left half of the group": (side, the group)
    around: tuple[tuple[str, tuple[Percept, ...], int], ...] = ()  # "that has two cups to its left": (relation, cups, 2)
    robot: positions.Anchor | None = None  # whose left and right a part of a group is said in
    unlike: tuple["Fits", ...] = ()  # "that is not on the plate": what it must not strictly fit
    excepted: frozenset[str] = frozenset()  # "except the red one": the percept ids it must not be
    not_properties: tuple[str, ...] = ()  # "which are not red": properties it must not have
    not_most: tuple[str, ...] = ()  # "the one that is not furthest away": superlatives it must not be the most of
    compared: tuple[tuple[str, bool, Percept | None], ...] = ()  # "taller than the cup": (measure, more, the cup)
    rows: tuple[tuple[str, positions.Anchor], ...] = ()  # "in the first row": (which, whose view)
    done: tuple[tuple[str, str], ...] = ()  # "that you moved": (the agent, the action) done to it
    deeds: tuple[tuple[str, str, str], ...] = ()  # what the robot did: (actor, primitive, object id)
    layout: tuple[Percept, ...] = ()  # what the rows are rows of: the things of the kind said on the table

    def _held(self, p: Percept) -> bool:
        """What is true of `p` whatever the relation models say: who holds it, what it is not, how
        it compares with another; and on the side of an agent said."""
        return (all(p.holder == h for h in self.holders) and self._on_sides(p) and p.id not in self.excepted
                and not (self.not_properties and set(self.not_properties) & _percept_props(p))
                and not any(u.strictly(p) for u in self.unlike if not u.ranks) and all(_exceeds(p, *c) for c in self.compared)
                and all(positions.in_row(which, p, list(self.layout), a) for which, a in self.rows))

    def _on_sides(self, p: Percept) -> bool:
        return all(positions.on_side(r, p, a) for r, a in self.sides)

    def _between(self, p: Percept, band: float) -> bool:
        return all(a is not None and b is not None and positions.between(p, a, b, band) for a, b in self.between)

    def _surrounded(self, p: Percept, holds, band: float = positions.BETWEEN_BAND) -> bool:
        """As many of each group said stand in its relation to `p` as said ("has two cups to its
        left"); "between two red blocks": some two of the group with `p` between them."""
        return all(positions.between_two_of(p, group, band) if r == BETWEEN else _surrounded_by(p, group, count, holds, band)
                   if r == SURROUNDED else sum(holds(r, g, p) for g in group) >= count for r, group, count in self.around)

    def _done_to(self, p: Percept, exactly: bool) -> bool:
        """Whether each deed said was done to `p`: by that agent with that action (any action, not `exactly`)."""
        return all(any(obj == p.id and actor == agent and (not exactly or name in DONE_AS.get(action, (action,)))
                       for actor, name, obj in self.deeds) for agent, action in self.done)

    def strictly(self, p: Percept) -> bool:
        return self._done_to(p, True) and self._held(p) and self._between(p, positions.BETWEEN_BAND) and all(
            t is not None and grounding_.related(r, p, t) for r, t in self.related) and self._surrounded(
            p, grounding_.related)

    def loosely(self, p: Percept) -> bool:
        return self._done_to(p, False) and self._held(p) and self._between(p, 2 * positions.BETWEEN_BAND) and all(
            t is not None and grounding_.loosely(r, p, t) for r, t in self.related) and self._surrounded(
            p, grounding_.loosely, 2 * positions.BETWEEN_BAND)

    def roughly(self, p: Percept) -> bool:
        """On the relation's side of its thing at all, in the person's view (left, right, in
        front, behind); the other relations as loosely."""
        return self._done_to(p, False) and self._held(p) and self._between(p, 2 * positions.BETWEEN_BAND) and self._surrounded(
            p, grounding_.loosely, 2 * positions.BETWEEN_BAND) and all(t is not None and (positions.beyond(r, p, t) if r in positions.SIDES else grounding_.loosely(r, p, t))
            for r, t in self.related)

    def furthest_that_way(self, percepts: list[Percept]) -> list[str]:
        """Of those roughly on that side, the one furthest that way of the (first) thing."""
        side = next(((r, t) for r, t in self.related if t is not None and r in positions.SIDES), None)
        if side is None or len(percepts) < 2:
            return [p.id for p in percepts]
        return positions.most_beyond(side[0], percepts, side[1])

    def nearest(self, percepts: list[Percept]) -> list[str]:
        """Of those fitting loosely, the nearest to the (first) thing they are related to."""
        target = next((t for _, t in self.related if t is not None), None)
        if target is None or len(percepts) < 2:
            return [p.id for p in percepts]
        ranked = sorted(percepts, key=lambda p: (grounding_.distance(p, target), p.id))
        return [ranked[0].id]

    def nth_from(self, percepts: list[Percept], rank: int) -> list[str]:
        """'The second block behind the cup': of those that fit, the rank-th nearest the (first)
        thing they are related to (none when fewer fit)."""
        target = next((t for _, t in self.related if t is not None), None)
        if target is None:
            return [p.id for p in percepts]
        ranked = sorted(percepts, key=lambda p: (round(grounding_.distance(p, target), 3), p.id))
        return [ranked[rank - 1].id] if len(ranked) >= rank else []

    def in_parts(self, percepts: list[Percept]) -> list[Percept]:
        """Of those that fit, the ones in each part of its group said (of the candidates
        themselves when the group is not something seen)."""
        for side, group in self.parts:
            among = list(group) if len(group) >= 2 or side == "among" else percepts  # one of a group: of those seen
            keep = set(positions.in_part(side, percepts, among, self.robot))
            percepts = [p for p in percepts if p.id in keep]
        return percepts

    def picked(self, percepts: list[Percept], rank: int, count: int) -> list[str]:
        """Of those that fit, the one most squarely on each side said, then the superlatives'."""
        for relation, anchor in self.sides:
            keep = set(positions.most_on_side(relation, percepts, anchor))
            percepts = [p for p in percepts if p.id in keep]
        if len(self.ranks) > 1 and rank == 1 and count == 1:  # "closest to you and furthest to the left": both at once
            return positions.best_together(percepts, list(self.ranks))
        for _, anchor in self.ranks:  # "the thing nearest the cup": another thing than the cup
            percepts = [p for p in percepts if anchor.agent or tuple(p.position) != tuple(anchor.position)] or percepts
        for i, (measure, anchor) in enumerate(self.ranks):
            last = i == len(self.ranks) - 1  # "the second ...", "the two ..." go with the last said
            keep = set(positions.ranked(percepts, measure, anchor, rank if last else 1, count if last else 1))
            percepts = [p for p in percepts if p.id in keep]
        return [p.id for p in percepts]


def _exceeds(p: Percept, measure: str, more: bool, other: Percept | None) -> bool:
    """Whether `p` is more (or less) of the measure than `other`, by more than the margin."""
    if other is None or p.id == other.id:
        return False
    mine, theirs = grounding_.measure(p, measure), grounding_.measure(other, measure)
    if mine is None or theirs is None:
        return False
    return grounding_.exceeds(mine, theirs, more)


def _normalised(content: Term) -> Term:
    """A property said in a relative clause ("the block that is red", "the one which is bigger":
    hasProperty(X,red)) as the reference's own property (red(X)), when the lexicon knows the word
    as a colour, an adjective or a size; the rest as said."""
    parts = conjuncts(content)
    known = _property_words()
    kept = [Predicate(str(p.args[1]), (p.args[0],)) if _is_property(p, known) else _denied_kind(p) for p in parts[1:]]
    kept = _exceptions_of_one(_not_among(kept))
    return conj([parts[0], *kept]) if kept != parts[1:] else content


def _among_of(p: Term) -> Predicate | None:
    return p if isinstance(p, Predicate) and p.name == PART and p.arity == 3 and str(p.args[0]) == "among" else None


def _not_among(parts: list[Term]) -> list[Term]:
    """'the block that is not part of that group', 'the thing which is not among them': x is none
    of the group, as an exception says (related(except,x,GROUP)); read so as the chart leaves it,
    negated(part(among,x,G)), or negated(part(x) ∧ part(among,x,G)), or "not part" denied alone
    beside part(among,x,G)."""
    out: list[Term] = []
    denied_part = {str(p.args[0].args[0]) for p in parts if isinstance(p, Predicate) and p.name == NEGATED
                   and isinstance(p.args[0], Predicate) and p.args[0] in (Predicate(PROPERTY, (p.args[0].args[0], Constant("part"))),
                                                                          Predicate("part", p.args[0].args[:1]))}
    for p in parts:
        inner = p.args[0] if isinstance(p, Predicate) and p.name == NEGATED and p.arity == 1 else None
        said = conjuncts(inner) if isinstance(inner, Predicate) else ()
        among = next(filter(None, map(_among_of, said)), None) if said and all(  # "not the biggest of them": among them
            _among_of(c) is not None or (isinstance(c, Predicate) and c.arity == 1 and c.name == "part") for c in said) else None
        if among is None and _among_of(p) is not None and str(p.args[1]) in denied_part:
            among = p
        if among is not None:
            out.append(Predicate(RELATED, (Constant(EXCEPT), among.args[1], among.args[2])))
        elif not (isinstance(inner, Predicate) and str(inner.args[0]) in denied_part and inner.name in (PROPERTY, "part")):
            out.append(p)
    return out if len(out) != len(parts) or out != parts else parts


def _exceptions_of_one(parts: list[Term]) -> list[Term]:
    """'every block except the cup except the spoon' (the spoon read as the cup's exception):
    each exception of an exception is the first thing's (related(except,X,Z))."""
    of = {str(p.args[2]): p.args[1] for p in parts if isinstance(p, Predicate) and _excepted(p)}
    if not any(str(p.args[1]) in of for p in parts if isinstance(p, Predicate) and _excepted(p)):
        return parts

    def first(v: Term) -> Term:
        seen = set()
        while str(v) in of and str(v) not in seen:
            seen.add(str(v))
            v = of[str(v)]
        return v
    return [Predicate(RELATED, (p.args[0], first(p.args[1]), p.args[2])) if isinstance(p, Predicate) and _excepted(p)
            else p for p in parts]


_COUNTING_MARKS = frozenset({"plural", *QUANTITY, "definite", "indefinite"})


def _denied_kind(p: Term) -> Term:
    """negated(block(X) ∧ plural(X)) ("everything except the blocks") -> negated(block(X)): what
    is denied is the kind, not how many; any other term as it is."""
    if not (isinstance(p, Predicate) and p.name == NEGATED and p.arity == 1 and isinstance(p.args[0], Predicate)
            and p.args[0].name == "and"):
        return p
    said = [c for c in conjuncts(p.args[0]) if not (isinstance(c, Predicate) and c.arity == 1 and
                                                   (c.name in _COUNTING_MARKS or c.name.startswith("count_")))]
    return Predicate(NEGATED, (said[0],)) if len(said) == 1 else p


def _is_property(p: Term, known: frozenset[str]) -> bool:
    return (isinstance(p, Predicate) and p.name == PROPERTY and p.arity == 2 and isinstance(p.args[0], Variable)
            and isinstance(p.args[1], Constant) and str(p.args[1]) in known)


def _property_words() -> frozenset[str]:
    from engine.nlu.lexicon import load

    lexicon = load()
    return lexicon.adjectives | frozenset(lexicon.sizes)


def _unwrapped(c: Predicate) -> Predicate:
    """The constraint a negation says is not so ("not on the plate": related(on,x,Y)), or the deed
    said done ("that you moved": moveObject(self,x)), else itself."""
    inner = c.args[0] if c.name in (NEGATED, DID) and c.arity == 1 else None
    return inner if isinstance(inner, Predicate) else c


def _said_of(c: Predicate, var: str) -> bool:
    """Whether the constraint picks `var` (its second argument; a property's first)."""
    inner = _unwrapped(c)
    if inner.name == PROPERTY or inner.arity == 1:  # "not red", "not a block"
        return bool(inner.args) and inner.args[0] == Variable(var)
    return len(inner.args) >= 2 and inner.args[1] == Variable(var)


def _consult(state: ReferenceState, props: tuple[str, ...], fits: "Fits | None" = None,
             instruct: bool = False, any_one: bool = False, indefinite: bool = False) -> tuple[ReferenceState, _Outcome]:
    """Ask the consultants about a description not found in memory. `any_one`: "find a block
    which is taller than the cup" asks for any that fits, the first in order."""
    kind = _kind(props)
    agents = [a.id for a in state.agents if kind and set(kind) <= set(a.types) | {a.id}]
    if agents and fits is None:
        if len(agents) == 1:
            return state, _Outcome("resolved", agents[0])
        return state, _Outcome("failed", reason=f"more than one agent is a {' '.join(kind)}")
    if not _can_perceive(state, props):
        return state, _Outcome("failed", reason=f"no consultant can perceive a {' '.join(kind)}")
    every = any(p in QUANTITY for p in props)
    sized = any(p in _size_words() for p in props)  # "the tallest thing": of all in sight, spoken of or not
    bound = set() if every or fits is not None or sized else {e.percept for e in state.entities if e.percept is not None}
    if any_one:  # what is in hand is one to do it with, spoken of or not
        bound -= {p.id for p in state.percepts if p.holder == "self"}
    alike = [p for p in state.percepts if p.id not in bound and set(kind) <= _percept_props(p)]
    seen = _fitting(state, alike, props, fits, every, as_class=indefinite)
    if not seen and TOGETHER in props and len(alike) >= 2:  # "the blocks touching each other", none of them is
        return state, _Outcome("failed", reason=f"I see no {quantities.plural_of(_said_noun(_kind(props)))} together")
    if any_one:  # "put a small one on the plate" holding a small block: the one in hand
        seen = sorted(seen, key=lambda i: (getattr(_percept(state, i), "holder", "") != "self"))
    of_kind = [p.id for p in state.percepts if set(kind) <= _percept_props(p)] if fits is None else seen
    none_of_that_size = "" if every or indefinite else _same_size(state, of_kind, props)
    if none_of_that_size and instruct and len(of_kind) > 1:  # "grab the large block" of two alike: said, and asked which
        return state, _Outcome("ambiguous", candidates=tuple(of_kind), note=none_of_that_size)
    if none_of_that_size:  # "is the large block ...?" of two alike: said, not asked which
        return state, _Outcome("failed", reason=none_of_that_size)
    if fits is not None and not seen:
        return _nothing_fits(state, props, fits, alike if instruct else [], every)
    if every and seen:
        return _each(state, props, seen)
    known = next((e.ref_id for e in state.entities if len(seen) == 1 and e.percept == seen[0]), None)
    if known is not None:  # picked by its modifiers, a thing already spoken of
        return state, _Outcome("resolved", known)
    if len(seen) == 1 or (seen and any_one):
        state, rid = _new_entity(state, props, seen[0])
        return state, _Outcome("resolved", rid)
    if len(seen) > 1:
        return state, _Outcome("ambiguous", candidates=tuple(seen))
    state, rid = _new_entity(state, props, None)
    return state, _Outcome("resolved", rid, hypothesised=True)


def _nothing_fits(state: ReferenceState, props: tuple[str, ...], fits: "Fits", alike: list[Percept],
                  every: bool) -> tuple[ReferenceState, _Outcome]:
    """'The blue block left of the red block' when no blue block is: the description's modifiers
    fit nothing, but its head noun was understood. One thing of that kind in sight is taken, and
    the robot says what did not fit; several are asked about, naming them; none, or a modifier that
    is a fact rather than a place (what is held), or a count, fails as said."""
    kind = _kind(props)
    none = f"no {_said(kind)}" if kind and set(kind) - {"object"} else "nothing"
    said = f"I see {none} {fits.said}".rstrip()
    if every or fits.holders or not alike:
        return state, _Outcome("failed", reason=said)
    if len(alike) > 1:
        return state, _Outcome("ambiguous", candidates=tuple(p.id for p in alike), note=said)
    known = next((e.ref_id for e in state.entities if e.percept == alike[0].id), None)
    if known is None:
        state, known = _new_entity(state, props, alike[0].id)
    return state, _Outcome("resolved", known, note=f"none is {fits.said}")


def _fitting(state: ReferenceState, alike: list[Percept], props: tuple[str, ...], fits: "Fits | None",
             every: bool = False, as_class: bool = False) -> list[str]:
    """The ids of the percepts of the kind said that its modifiers pick: those that fit the
    relation models, else loosely, else roughly on that side; then by left or right, size, an
    agent's side and the superlatives."""
    if fits is not None and fits.rows:  # rows of things of the kind said ("the one in the back row" of blocks)
        types = {p.type for p in alike}
        fits = msgspec.structs.replace(fits, layout=tuple(p for p in state.percepts if not p.holder and p.type in types))
    seen = [p.id for p in alike if fits is None or fits.strictly(p)]
    if fits is not None and not seen:
        seen = fits.nearest([p for p in alike if fits.loosely(p)])
    if fits is not None and not seen:  # "the block left of the blue block": the one that is most that way
        seen = fits.furthest_that_way([p for p in alike if fits.roughly(p)])
    fits, props = _anchored(fits, props)
    if fits is not None and fits.parts:  # the part of the group first: "the smaller one among the yellow boxes"
        candidates = [p for i in seen if (p := _percept(state, i)) is not None]
        seen = [p.id for p in fits.in_parts(candidates)]
    ranked_by_fits = fits is not None and bool(fits.ranks)  # "the second block closest to you": the superlative's rank
    seen = _size_pick(state, _spatial_pick(state, seen, [p for p in props if p in SPATIAL]), props,
                      1 if ranked_by_fits else _rank(props), as_class=every or as_class)
    if fits is not None and fits.related and not fits.ranks and _rank(props) > 1 and not any(p in _size_words() for p in props):
        rank = _rank(props)  # "the second block behind the cup": counted among the strictest that has so many
        pool = next((fitting for fitting in ([p for p in alike if fits.strictly(p)], [p for p in alike if fits.loosely(p)],
                                             [p for p in alike if fits.roughly(p)]) if len(fitting) >= rank), [])
        seen = fits.nth_from(pool, rank)
    if fits is not None and (fits.sides or fits.ranks):
        seen = fits.picked([p for i in seen if (p := _percept(state, i)) is not None], _rank(props),
                           _count(props) if every else 1)
    for unlike in (u for u in (fits.unlike if fits is not None else ()) if u.ranks):
        gone = set(unlike.picked(alike, 1, 1))  # "the yellow box that is not closest to you": of the yellow boxes
        seen = [i for i in seen if i not in gone]
    for word in (fits.not_most if fits is not None else ()):  # "not the furthest": of the kind, all but the most
        gone = set(_size_pick(state, [p.id for p in alike], (word,)))
        seen = [i for i in seen if i not in gone or len(gone) == len(alike)]
    return seen


def _anchored(fits: "Fits | None", props: tuple[str, ...]) -> tuple["Fits | None", tuple[str, ...]]:
    """'The nearest cup to me': a distance word said from someone is a superlative from them."""
    if fits is None or fits.anchor is None:
        return fits, props
    sizes = _size_words()
    said = [w for w in props if w in sizes and sizes[w][0] == "distance"]
    if not said:
        return fits, props
    measure = "far" if sizes[said[0]][1] else "near"
    ranks = fits.ranks + ((measure, fits.anchor),)
    return msgspec.structs.replace(fits, ranks=ranks), tuple(p for p in props if p not in said)


def _rank(props: tuple[str, ...]) -> int:
    return next((int(p[len(RANK):]) for p in props if p.startswith(RANK) and p[len(RANK):].isdigit()), 1)


def _count(props: tuple[str, ...]) -> int:
    return next((int(p[6:]) for p in props if p.startswith("count_") and p[6:].isdigit()), 1)


def _said(kind: tuple[str, ...]) -> str:
    """A description in words, its adjectives first: ("cup", "blue") -> "blue cup"."""
    from engine.nlu.lexicon import load

    adjectives = load().adjectives
    ordered = [k for k in kind if k in adjectives] + [k for k in kind if k not in adjectives]
    return " ".join(ordered).replace("_", " ") or "thing"


def _said_noun(kind: tuple[str, ...]) -> str:
    """A description in words that ends in a noun: ("blue",) -> "blue thing"."""
    from engine.nlu.lexicon import load

    said = _said(kind)
    return f"{said} thing" if kind and said.split()[-1] in load().adjectives else said


def _each(state: ReferenceState, props: tuple[str, ...], seen: list[str]) -> tuple[ReferenceState, _Outcome]:
    """'Every cup', 'both plates': one entity for each percept seen (the one already known for a
    percept that has one); 'both' and 'two cups' must be that many."""
    seen, miscounted = quantities.counted(tuple(seen), props, _said_noun(_kind(props)))
    if miscounted:
        return state, _Outcome("failed", reason=miscounted)
    group = []
    for pid in seen:
        known = next((e.ref_id for e in state.entities if e.percept == pid), None)
        if known is None:
            state, known = _new_entity(state, props, pid)
        group.append(known)
    return state, _Outcome("resolved", group[0], group=tuple(group))


def _other(state: ReferenceState, props: tuple[str, ...]) -> tuple[ReferenceState, _Outcome]:
    """'The other one' / 'the other block': a thing of the kind said (else of the focused thing's
    type) that is not the thing in focus."""
    focused = [p for rid in state.focus if (p := _percept(state, grounding(state, rid))) is not None]
    said = {word.rsplit("_", 1)[-1] for word in _kind(props)}  # "the other red_block": another block
    kind = said - {"one", "thing", "object"} or ({focused[0].type} if focused else set())
    if not kind:
        return state, _Outcome("failed", reason="nothing has been mentioned for 'the other one' to differ from")
    excluded = {p.id for p in focused}
    seen = [p.id for p in state.percepts if p.id not in excluded and kind <= _percept_props(p)]
    coloured = set(_kind(props)) - said  # "the other blue block": another blue one, when one is
    if coloured and len(seen) > 1:
        seen = [i for i in seen if (p := _percept(state, i)) is not None and coloured <= _percept_props(p)] or seen
    if len(seen) == 1:
        state, rid = _new_entity(state, tuple(sorted(kind)), seen[0])
        return state, _Outcome("resolved", rid)
    if len(seen) > 1:
        return state, _Outcome("ambiguous", candidates=tuple(seen))
    return state, _Outcome("failed", reason=f"I see no other {' '.join(sorted(kind)).replace('_', ' ')}")


def _said_back(state: ReferenceState, given: str, props: tuple[str, ...]) -> tuple[ReferenceState, _Outcome]:
    """'Them', 'those blocks', 'one of them': the group last spoken of, else what is in focus, of
    the kind said (`quantities.spoken_of`); with nothing spoken of, 'those blocks' and 'all of
    them' are every one in sight."""
    kind = set(_kind(props))
    back = quantities.spoken_of(state, lambda rid: (e := entity(state, rid)) is not None and kind <= _entity_props(state, e))
    if not back and given == "inFocus" and EVERY not in props:
        return state, _Outcome("failed", reason="nothing has been mentioned for 'them' to refer to")
    if not back:
        return _consult(state, props if EVERY in props else props + (EVERY,))
    picked, miscounted = quantities.counted(back, props, _said_noun(_kind(props)))
    if miscounted:
        return state, _Outcome("failed", reason=miscounted)
    return state, _Outcome("resolved", picked[0], group=picked)


def _the_rest(state: ReferenceState, props: tuple[str, ...]) -> tuple[ReferenceState, _Outcome]:
    """'The rest', 'the other blocks': every one of the kind not just spoken of (`quantities.rest`)."""
    spoken = {g for r in state.group + state.focus if (g := grounding(state, r)) is not None}
    kind = set(_kind(props)) - {"object", "thing", "one"}
    seen = quantities.rest(spoken, [(p.id, p.type, _percept_props(p)) for p in state.percepts], kind)
    if not seen:
        return state, _Outcome("failed", reason=f"I see no other {quantities.plural_of(_said_noun(tuple(kind)))}"
                               if kind else "I see nothing else")
    return _each(state, props, seen)


def _resolve_one(state: ReferenceState, given: str, props: tuple[str, ...], instruct: bool = False,
                 fits: "Fits | None" = None) -> tuple[ReferenceState, _Outcome]:
    props = quantities.as_quantified(given, props)  # "the blocks", "the two cups": each of them
    if fits is None:
        props = _one_of_the_kind_in_focus(state, props)
    if fits is None and quantities.refers_back(given, props):
        return _said_back(state, given, props)
    if fits is None and quantities.GROUP in props:  # "the pile", "this cluster": the group spoken of, else all in sight
        return _said_back(state, "inFocus", quantities.as_group(props))
    if OTHER in props and EVERY in props:
        return _the_rest(state, props)
    if OTHER in props:
        return _other(state, props)
    if fits is not None or any(p in QUANTITY or p == MEDIUM for p in props) or any(p in _size_words() for p in props):
        # what the modifiers say is checked on what is seen; "a block that is ..." in a command: any that fits
        sized = any(p in _size_words() for p in props)  # "put a small one on the plate": any small one
        return _consult(state, props, fits, instruct, any_one=given == "indefinite" and instruct and (fits is not None or sized),
                        indefinite=given == "indefinite")
    if given == "inFocus":
        pool = state.focus + state.activated
        if not pool:
            return state, _Outcome("failed", reason="nothing is in focus for 'it' to refer to")
        return state, _Outcome("resolved", pool[0])
    if given == "indefinite" and instruct:  # "find a block": any block in sight will do, the first
        bound = {e.percept for e in state.entities if e.percept is not None}
        seen = [p.id for p in state.percepts if p.id not in bound and set(_kind(props)) <= _percept_props(p)]
        seen = _spatial_pick(state, seen, [p for p in props if p in SPATIAL])
        if seen:
            state, rid = _new_entity(state, props, seen[0])
            return state, _Outcome("resolved", rid)
    if given == "indefinite":
        state, rid = _new_entity(state, props, None)
        return state, _Outcome("resolved", rid, hypothesised=True)
    tiers = [state.focus, state.activated]
    if given in ("familiar", "definite"):
        tiers.append(_long_term(state))
    for tier in tiers:
        found = _memory_match(state, tier, props)
        spatial = [p for p in props if p in SPATIAL]
        if found and spatial:
            grounded = [g for r in found if (g := grounding(state, r)) is not None]
            picked = _spatial_pick(state, grounded, spatial)
            found = [r for r in found if grounding(state, r) in picked] or found
        if found:
            return state, _Outcome("resolved", found[0])
    if given == "activated" and not _kind(props):
        return state, _Outcome("failed", reason="nothing has been mentioned for 'this' or 'that' to refer to")
    return _consult(state, props)


def _said_a_noun(props: tuple[str, ...]) -> bool:
    """Whether a description names a kind of thing, not only its colour or other modifiers ("the red one")."""
    from engine.nlu.lexicon import load

    modifiers = load().adjectives
    return any(k not in modifiers for k in _kind(props))


def _resolved_among(state: ReferenceState, among: frozenset[str], given: str, props: tuple[str, ...], instruct: bool,
                    fits: "Fits | None") -> tuple[ReferenceState, _Outcome] | None:
    """The description resolved among these percepts only (the group "one" stands for); None when
    none of them fits it, so that it is resolved among everything in sight instead."""
    view = msgspec.structs.replace(state, percepts=tuple(p for p in state.percepts if p.id in among))
    after, out = _resolve_one(view, given, props, instruct=instruct, fits=fits or Fits(said=""))  # spoken of, too
    if out.status == "failed" or out.hypothesised:
        return None
    return msgspec.structs.replace(after, percepts=state.percepts), out


def _one_of_the_kind_in_focus(state: ReferenceState, props: tuple[str, ...]) -> tuple[str, ...]:
    """'A small one', 'the bigger one', 'the second one' said with no noun after a thing was spoken
    of: one of that thing's kind ("one" stands for its noun), when several of that kind are in sight."""
    sizes = _size_words()
    if _kind(props) or not any(p in sizes or p.startswith(RANK) for p in props):
        return props
    focused = next((p for rid in state.focus if (p := _percept(state, grounding(state, rid))) is not None), None)
    if focused is None:
        return props
    kind = focused.type.rsplit("_", 1)[-1]
    if sum(kind in _percept_props(p) for p in state.percepts) < 2:
        return props
    return props + (kind,)


def _ordered_variables(core: Term, refs: list[Predicate]) -> list[str]:
    names = [v.name for v in variables(core)]
    for r in refs:
        n = r.args[0].name  # type: ignore[union-attr]
        if n not in names:
            names.append(n)
    return names


def _run(
    state: ReferenceState, semantics: Term, speaker: str, prebound: dict[str, str], question: Callable[[ReferenceState, tuple[str, ...], list[str]], str],
    in_sight: bool = False,
) -> tuple[ReferenceState, Resolution]:
    act = semantics if isinstance(semantics, Predicate) and semantics.name in ACTS and semantics.arity == 3 else None
    content = table_parts.sides_as_parts(partitives.place_of_put(partitives.added_as_put(
        _normalised(act.args[2] if act else semantics))))
    core, refs = split_content(content)
    limits = constraints(content)
    bindings = dict(prebound)
    hypothesised: list[str] = []
    each: dict[str, tuple[str, ...]] = {}
    notes: list[str] = []  # what of a description fitted nothing, its thing taken without it
    unseen: list[str] = []  # things a description named that nothing in sight is ("beside the bowl")
    described = {r.args[0].name for r in refs}  # type: ignore[union-attr]
    groups: dict[str, tuple[Percept, ...]] = {}  # "the group" of a part: what it names in sight, never a referent
    counts: dict[str, int] = {}  # how many of a group are said ("two cups to its left")
    names: dict[str, str] = {}  # a group's kind in words ("red block")
    fewer: list[tuple[str, ...]] = []  # groups said with more than are seen ("find two blue blocks"): the ones seen
    for var, given, props in _descriptions(refs, _constrained_last(_ordered_variables(core, refs), limits)):
        if var in bindings:
            continue
        if _only_a_group(var, core, limits):  # "the two blue blocks closest to me": its own modifiers pick it
            props = props if _kind(props) else props + _noun_of_the_one(var, refs, limits)  # "with two in front of it"
            alike = _group_said_back(state, given, props) or [  # "of the things on the table": of any kind
                p for p in state.percepts if (_kind(props) or PLURAL in props) and set(_kind(props)) <= _percept_props(p)]
            one = not (PLURAL in props or any(p in QUANTITY or p.startswith(quantities.COUNT) for p in props)) and all(
                _excepted(c) for c in limits if Variable(var) in c.args[2:])  # "except the one closest to you": one
            picked = set(_fitting(state, alike, props, _fits(state, limits, var, bindings, speaker, groups, counts, names),
                                  every=not one))
            groups[var] = tuple(p for p in alike if p.id in picked)
            counts[var], names[var] = _count(props), _said(tuple(_singular(k, set(_kind(props))) for k in _kind(props)))
            continue
        if var not in described:
            return state, Resolution("failed", bindings=bindings, hypothesised=hypothesised, reason=f"{var} has no description to resolve")
        if not _said_a_noun(props):  # "put the red block on the blue one": a block
            props = props + (_noun_said_before(state, var, refs, limits, props) or _noun_of_its_group(var, refs, limits))
        fits = _fits(state, limits, var, bindings, speaker, groups, counts, names)
        if fits is None and in_sight and given == "definite":
            fits = Fits(said="")  # every one of the kind in sight, not the one spoken of before
        instruct = act is not None and act.name == "INSTRUCT"
        among = frozenset() if act is not None and act.name == "STATEMENT" or fits is not None and fits.excepted \
            else quantities.group_meant_by_one(  # "One is red and one is blue.": said of each, not one
                state, given, props, _said_a_noun(props))  # "the thing that is not part of that group": not among it
        state, out = (_resolved_among(state, among, given, props, instruct, fits) if among else None) or _resolve_one(
            state, given, props, instruct=instruct, fits=fits)
        if out.status == "failed" and instruct and (Variable(var) not in variables(core) or _looked_for(core, var, given, props)):
            short = _landmark_as_seen(state, given, props, fits, out)
            if short is not None:
                state, out = short
                fewer.append(out.group or (out.ref_id,))
        if instruct and _a_landmark_unseen(out, var, given, props, core, limits):
            # "grab the knife beside the bowl" with no bowl in sight: the knife is picked without it (issue 27.4)
            limits = [c for c in limits if Variable(var) not in c.args[2:]]
            unseen.append(f"I see no {_said_noun(_kind(props))}")
            continue
        if out.group:
            each[var] = out.group
        if out.status == "ambiguous":
            pending = Pending(semantics, speaker, var, props, out.candidates, tuple(sorted(bindings.items())))
            state = msgspec.structs.replace(state, pending=pending)
            asked = question(state, props, list(out.candidates))
            said = "; ".join([*unseen, *([out.note] if out.note else [])])
            return state, Resolution(
                "ambiguous", bindings=bindings, hypothesised=hypothesised, question=f"{said[0].upper()}{said[1:]}. {asked}" if said else asked,
                reason=f"{len(out.candidates)} things match '{' '.join(props)}'" + (f" ({out.note})" if out.note else ""),
            )
        if out.status == "failed":
            return state, Resolution("failed", bindings=bindings, hypothesised=hypothesised, reason=out.reason)
        bindings[var] = out.ref_id
        if out.note:
            notes.append(out.note)
        if out.hypothesised:
            hypothesised.append(out.ref_id)
    resolved_core = substitute(quantities.placed_by_itself(core, each), {v: Constant(i) for v, i in bindings.items()})
    resolved = Predicate(act.name, (act.args[0], act.args[1], resolved_core)) if act else resolved_core
    mentioned = [i for v in _ordered_variables(core, refs) if v in bindings for i in each.get(v, (bindings[v],))]
    state = quantities.remembered(_attend(state, mentioned), each.values(), fewer)
    asked_back = act is not None and act.name == "QUESTION"  # a question asked back leaves the robot's own open
    return msgspec.structs.replace(state, pending=state.pending if asked_back else None), Resolution(
        "resolved", semantics=resolved, bindings=dict(sorted(bindings.items())), hypothesised=hypothesised,
        each=dict(sorted(each.items())), reason="; ".join([*notes, *unseen]))


def _a_landmark_unseen(out: _Outcome, var: str, given: str, props: tuple[str, ...], core: Term,
                       limits: list[Predicate]) -> bool:
    """Whether `var` is only a thing another is described by ("the knife beside the bowl", "the block
    behind a vase"), said as one seen (not "a cup" to be found) and of a kind nothing in sight is:
    a modifier the robot cannot ground, which must not sink the command (issue 27.4)."""
    return (out.status == "resolved" and out.hypothesised and given != "indefinite"
            and Variable(var) not in variables(core) and any(Variable(var) in c.args[2:] for c in limits)
            and table_parts.TABLE not in _kind(props)  # the table the robot stands at is seen, no percept ("the back of the table")
            and not any(Variable(var) in c.args[2:] for c in map(_unwrapped, limits) if c.name == PART))


def _looked_for(core: Term, var: str, given: str, props: tuple[str, ...]) -> bool:
    """Whether `var` is what a find looks for any that many of ("find two blue blocks", "There are two
    cups." before a command), or what a find before another command looks for ("Find the two blue
    blocks. Pick up the one on the left."): what is seen of it is found, the count said. A definite
    find alone ("Find the four spoons.") is answered with the count."""
    return ((LOOKING_FIRST in props or given == "indefinite") and isinstance(core, Predicate)
            and core.name == "findObject" and core.args[1:2] == (Variable(var),))


def _landmark_as_seen(state: ReferenceState, given: str, props: tuple[str, ...], fits: "Fits | None",
                      failed: _Outcome) -> tuple[ReferenceState, _Outcome] | None:
    """'Pick up the blue block behind the two red blocks' with one red block in sight: a thing the
    command's object is described by, said with more of it than the table holds (the speaker saw
    another table), is the ones seen; the count is said as a note, not a reason to refuse. None
    when none is seen, or the count was not what failed."""
    said = quantities.count(props)
    if said is None:
        return None
    uncounted = tuple(p for p in props if not p.startswith(quantities.COUNT) and p != quantities.ANY_OF)
    after, out = _resolve_one(state, given, uncounted, instruct=True, fits=fits)
    if out.status != "resolved" or out.hypothesised or len(out.group or (out.ref_id,)) >= said:
        return None
    return after, msgspec.structs.replace(out, note="; ".join(n for n in (out.note, failed.reason) if n))


def _noun_said_before(state: ReferenceState, var: str, refs: list[Predicate], limits: list[Predicate],
                      props: tuple[str, ...]) -> tuple[str, ...]:
    """The noun an N-bar ellipsis of the same sentence stands for ("the red block on the blue one",
    "stack red block on blue"): that of the last thing said before it with a noun, when something
    in sight is of that kind with what is said of the one; nothing otherwise ("the knife and the
    blue one": no blue knife, any blue thing)."""
    from engine.nlu.lexicon import load

    adjectives, mine = load().adjectives, Variable(var)
    picking = {a for c in limits if len(c.args) > 2 and c.args[1] == mine for a in c.args[2:]}  # "between the blocks"
    before = []
    for r in refs:
        if r.args[0] == mine:
            break
        if r.args[0] not in picking and not _is_marker(r.name) and r.name not in GIVENNESS and r.name not in adjectives \
                and r.name not in SPATIAL:
            before.append(r.name.rsplit("_", 1)[-1])
    if not before:
        return ()
    noun, wanted = before[-1], set(_kind(props))
    return (noun,) if any({noun} | wanted <= _percept_props(p) for p in state.percepts) else ()


def _noun_of_the_one(var: str, refs: list[Predicate], limits: list[Predicate]) -> tuple[str, ...]:
    """The noun a group said by its number alone stands for ("one blue block with two in front of
    it": blocks): that of the thing it is said of."""
    of = next((c.args[1] for c in limits if Variable(var) in c.args[2:] and isinstance(c.args[1], Variable)), None)
    return _nouns_of(of, refs)[:1]


def _nouns_of(thing: Term | None, refs: list[Predicate]) -> tuple[str, ...]:
    """The nouns said of `thing` ("blue_block" -> "block"), in order."""
    from engine.nlu.lexicon import load

    adjectives = load().adjectives
    return tuple(r.name.rsplit("_", 1)[-1] for r in refs if r.args[0] == thing and not _is_marker(r.name)
                 and r.name not in GIVENNESS and r.name not in adjectives and r.name not in SPATIAL)


def _noun_of_its_group(var: str, refs: list[Predicate], limits: list[Predicate]) -> tuple[str, ...]:
    """The noun "one" stands for when it is picked among a group ("the middle one among the
    blocks", "the leftmost of the cups"): the group's."""
    group = next((c.args[2] for c in map(_unwrapped, limits) if c.name == PART and len(c.args) == 3
                  and str(c.args[0]) == "among" and c.args[1] == Variable(var)), None)
    return _nouns_of(group, refs)[:1] if group is not None else ()


def _group_said_back(state: ReferenceState, given: str, props: tuple[str, ...]) -> list[Percept]:
    """The group of 'of these', 'among them': the things last spoken of as one (`quantities.spoken_of`)."""
    if not quantities.refers_back(given, props):
        return []
    kind = set(_kind(props))
    back = quantities.spoken_of(state, lambda rid: (e := entity(state, rid)) is not None and kind <= _entity_props(state, e))
    return [p for rid in back if (p := _percept(state, grounding(state, rid))) is not None]


def _constrained_last(order: list[str], limits: list[Predicate]) -> list[str]:
    """The variables in order, each a constraint picks among after the ones it refers to ("the
    spoon beside the cup": the cup first; "the block left of the cup that is closest to you":
    the cup, picked by its own superlative, before the block)."""
    after: dict[str, set[str]] = {v: set() for v in order}
    for c in map(_unwrapped, limits):
        picked = c.args[1] if len(c.args) > 1 else None
        for refers in c.args[2:]:  # "that you put on the plate": placeObject(self,x,on,Y)
            if isinstance(picked, Variable) and isinstance(refers, Variable) and picked.name in after:
                after[picked.name].add(refers.name)
    picked_any = {a.name for c in map(_unwrapped, limits) for a in c.args[1:2] if isinstance(a, Variable)}
    depth = {v: 0 if v not in picked_any else 1 for v in order}
    for _ in order:  # a chain of references is no longer than the variables
        depth = {v: max([depth[v]] + [depth.get(r, 0) + 1 for r in after[v] if r != v]) for v in order}
    return sorted(order, key=lambda v: (depth[v], order.index(v)))


def _only_a_group(var: str, core: Term, limits: list[Predicate]) -> bool:
    """Whether `var` is only the group a part is said of ("the left half of the group")."""
    said_of = [c for c in limits if Variable(var) in c.args[2:]]  # its own modifiers pick it ("the two cups nearest me")
    return (bool(said_of) and all(c.name in (PART, AROUND) or _excepted(c) for c in said_of)
            and Variable(var) not in variables(core))


def _excepted(c: Predicate) -> bool:
    """related(except,x,Y): Y is what an exception names ("except the red one"), all of it in sight."""
    return c.name == RELATED and len(c.args) == 3 and str(c.args[0]) == EXCEPT


def _fits(state: ReferenceState, limits: list[Predicate], var: str, bindings: dict[str, str], speaker: str,
          groups: dict[str, tuple[Percept, ...]] | None = None, counts: dict[str, int] | None = None,
          names: dict[str, str] | None = None) -> Fits | None:
    """What the constraints on `var` require of a percept, or None when there are none."""
    mine = [c for c in limits if _said_of(c, var)]
    if not mine:
        return None
    related, holders, said, sides, ranks, anchor = [], [], [], [], [], None
    unlike: list[Fits] = []
    not_properties: list[str] = []
    not_most: list[str] = []
    compared: list[tuple[str, bool, Percept | None]] = []
    rows: list[tuple[str, positions.Anchor]] = []
    done: list[tuple[str, str]] = []
    ends: list[tuple[Percept | None, str]] = []  # the two things of "between", in the order said
    parts: list[tuple[str, tuple[Percept, ...]]] = []
    around: list[tuple[str, tuple[Percept, ...], int]] = []
    excepted: set[str] = set()
    for c in mine:
        if _excepted(c):  # "except the red one": what the exception names, resolved on its own as a group
            group = (groups or {}).get(str(c.args[2]), ())
            excepted |= {p.id for p in group}
            kind = (names or {}).get(str(c.args[2])) or "thing"
            said.append(f"other than the {kind if len(group) < 2 else quantities.plural_of(kind)}")
            continue
        if c.name == DID:
            deed = _unwrapped(c)
            agent = str(deed.args[0])
            done.append((agent, deed.name))
            who = "I" if agent == "self" else "you" if agent == speaker else agent
            verb = _said_verb(deed.name)
            said.append(f"that {who} {verb}")
            continue
        if c.name == NEGATED:
            inner = _unwrapped(c)
            if (inner.name == PROPERTY and inner.arity == 2) or inner.arity == 1:  # "not red", "not a block"
                word = str(inner.args[1]) if inner.arity == 2 else inner.name
                (not_most if _size_words().get(word, ("", False, ""))[2] == "superlative" else not_properties).append(word)
                said.append(f"that is not {word.replace('_', ' ')}")
            elif (sub := _fits(state, [inner], var, bindings, speaker, groups, counts, names)) is not None:
                unlike.append(sub)
                said.append(f"that is not {sub.said}")
            continue
        if c.name == THAN and len(c.args) == 3:
            word, other = str(c.args[0]), c.args[2]
            if word in _size_words():
                ref = bindings.get(other.name) if isinstance(other, Variable) else str(other)
                measure_, more, _ = _size_words()[word]
                compared.append((measure_, more, _percept(state, grounding(state, ref)) if ref else None))
                said.append(f"{word} than {_named(state, other, bindings, speaker)}")
            continue
        if c.name == ROW and len(c.args) == 3:
            viewer = _anchor(state, c.args[2], bindings)
            if viewer is not None:
                rows.append((str(c.args[0]), viewer))
                said.append(f"in the {c.args[0]} row as {_named(state, c.args[2], bindings, speaker).replace('you', 'you see')} it"
                            if str(c.args[2]) != "self" else f"in the {c.args[0]} row")
            continue
        if c.name == AROUND and len(c.args) == 3:
            relation, group = str(c.args[0]), (groups or {}).get(str(c.args[2]), ())
            count = (counts or {}).get(str(c.args[2]), 1)
            around.append((relation, group, count))
            kind = (names or {}).get(str(c.args[2])) or "thing"
            group_said = f'{quantities.number(count)} {quantities.plural_of(kind)}' if count > 1 else generate_indefinite(kind)
            plural = group_said if count > 1 else f"the {quantities.plural_of(kind)}" if kind != "thing" else "other things"
            said.append(f"between {plural}" if relation == BETWEEN else f"surrounded by {plural}" if relation == SURROUNDED
                        else f"with {group_said} {_AROUND_SAID.get(relation, relation)}")
            continue
        if c.name == PART and len(c.args) == 3:
            side, group = str(c.args[0]), (groups or {}).get(str(c.args[2]), ())
            parts.append((side, group))
            named = (names or {}).get(str(c.args[2]))
            said.append(_PART_SAID.get(side, side) + (f" the {_plural(named)}" if named and len(group) >= 2 else
                                                      f" the {named}" if named else " the group"))
            continue
        if c.name == HOLDING:
            holders.append(str(c.args[0]))
            said.append("in my hand" if str(c.args[0]) == "self" else "in your hand")  # as the robot says it
        elif c.name == ANCHOR and len(c.args) == 3:
            anchor = _anchor(state, c.args[2], bindings)
        elif c.name in (RELATED, MOST) and len(c.args) == 3:
            relation, other = str(c.args[0]), c.args[2]
            spot = _toward_table_spot(state, relation, other, bindings)
            if spot is not None:  # "closest to the opposite end of the table": a superlative along the table
                ranks.append(spot)
                said.append(f"{_MOST_SAID.get(relation, relation)} {_SPOT_SAID.get(str(other), 'that part of the table')}")
                continue
            place = _anchor(state, other, bindings)
            if c.name == MOST or (place is not None and place.agent and relation == "next_to"):
                if place is not None:
                    ranks.append(("near" if relation == "next_to" else relation, place))
                said.append(f"{_MOST_SAID.get(relation, relation)} {_named(state, other, bindings, speaker)}")
                continue
            if place is not None and place.agent:  # "in front of you", "to my left": in that agent's view
                sides.append((relation, place))
                said.append(f"{relation.replace('_', ' ')} {_named(state, other, bindings, speaker)}")
                continue
            ref = bindings.get(other.name) if isinstance(other, Variable) else str(other)
            target = _percept(state, grounding(state, ref)) if ref else None
            if target is None and not isinstance(other, Variable):
                continue  # an agent whose place is not known: not checked
            if relation == BETWEEN:
                ends.append((target, _named(state, other, bindings, speaker)))
                continue
            related.append((relation, target))
            said.append(f"{relation.replace('_', ' ')} {_named(state, other, bindings, speaker)}")
    pairs = tuple((a[0], b[0]) for a, b in zip(ends[::2], ends[1::2]))
    said += [f"between {a[1]} and {b[1]}" for a, b in zip(ends[::2], ends[1::2])]
    robot = next((a.id for a in state.agents if "robot" in a.types), "self")
    return Fits(tuple(related), tuple(holders), " and ".join(said) or "like that", tuple(sides), tuple(ranks), anchor,
                between=pairs, parts=tuple(parts), around=tuple(around),
                robot=_anchor(state, Constant(robot), bindings) if parts else None, unlike=tuple(unlike),
                excepted=frozenset(excepted),
                not_properties=tuple(not_properties), not_most=tuple(not_most), compared=tuple(compared), rows=tuple(rows),
                done=tuple(done), deeds=state.deeds if done else ())


def _said_verb(action: str) -> str:
    """An action's verb in the past, as the lexicon's first word for it says it ("moved", "picked up")."""
    from engine.nlu import morphology
    from engine.nlu.lexicon import load

    first, *rest = load().action_words.get(action, [action])[0].split()
    past = morphology.lemminflect_module().getInflection(first, tag="VBD")
    return " ".join([past[0] if past else first, *rest])


def generate_indefinite(noun: str) -> str:
    from engine.wording.generate import indefinite

    return indefinite((noun,))


# "Surrounded by blue blocks": around(surrounded,x,G), at least two of G (or as many as said) next to x,
# on more than one side of it (x between some two of them).
SURROUNDED = "surrounded"


def _surrounded_by(p: Percept, group: tuple[Percept, ...], count: int, holds, band: float) -> bool:
    near = [g for g in group if g.id != p.id and holds("next_to", g, p)]
    return len(near) >= max(count, 2) and positions.between_two_of(p, near, band)


_AROUND_SAID = {"in_front_of": "in front of it", "behind": "behind it", "left_of": "to its left",
                "right_of": "to its right", "next_to": "next to it", "on": "on it"}


_PART_SAID = {"left": "in the left half of", "right": "in the right half of", "middle": "in the middle of",
              "outside": "on the outside of", "among": "among"}




_MOST_SAID = {"near": "closest to", "next_to": "closest to", "far": "furthest from", "left": "furthest to the left of",
              "right": "furthest to the right of", "front": "furthest in front of", "back": "furthest behind",
              "top": "at the top as seen by", "bottom": "at the bottom as seen by", "top_left": "at the top left as seen by",
              "top_right": "at the top right as seen by", "bottom_left": "at the bottom left as seen by",
              "bottom_right": "at the bottom right as seen by", "corner": "in a corner as seen by"}


def _toward_table_spot(state: ReferenceState, relation: str, other: Term,
                       bindings: dict[str, str]) -> tuple[str, positions.Anchor] | None:
    """A superlative or a nearness to a part of the table (`positions.toward_table_spot`), in the robot's view."""
    if isinstance(other, Variable) or not str(other).startswith(positions.TABLE_SPOT):
        return None
    robot = _anchor(state, Constant(next((a.id for a in state.agents if "robot" in a.types), "self")), bindings)
    if robot is None:
        return None
    measure = "near" if relation in ("near", "next_to") else relation
    return positions.toward_table_spot(measure, str(other), robot, [p for p in state.percepts if not p.holder])


_SPOT_SAID = {f"{positions.TABLE_SPOT}{k}": v for k, v in {
    "far": "the far end of the table", "near": "my end of the table", "left": "the left end of the table",
    "right": "the right end of the table", "middle": "the middle of the table", "far_left": "the far left corner of the table",
    "far_right": "the far right corner of the table", "near_left": "the near left corner of the table",
    "near_right": "the near right corner of the table"}.items()}


def _anchor(state: ReferenceState, other: Term, bindings: dict[str, str]) -> positions.Anchor | None:
    """Where a relation is said from: an agent's place in its view, or a seen thing's place in
    the person's view."""
    if isinstance(other, Variable):
        ref = bindings.get(other.name)
        target = _percept(state, grounding(state, ref)) if ref else None
        return positions.anchor_of(target, robot=False, agent=False) if target is not None else None
    place = next((p for p in state.places if p.id == str(other)), None)
    if place is None:
        return None
    agent = next((a for a in state.agents if a.id == place.id), None)
    return positions.anchor_of(place, robot=agent is not None and "robot" in agent.types)


def _named(state: ReferenceState, other: Term, bindings: dict[str, str], speaker: str) -> str:
    """The thing or agent a relation is said to, in the person's words ("the plate", "you", "me")."""
    if not isinstance(other, Variable):
        return "you" if str(other) == "self" else "me" if str(other) == speaker else str(other)
    ref = bindings.get(other.name)
    target = _percept(state, grounding(state, ref)) if ref else None
    e = entity(state, ref) if ref else None
    said = _kind(e.properties) if e else ()  # as the person said it ("the red block"), else what it is
    named = _said(said) if said else target.type if target else "thing"
    return f"the {named.replace('_', ' ')}"


def _attend(state: ReferenceState, ids: list[str]) -> ReferenceState:
    """Update focus and short-term memory with the objects just mentioned (agents excluded)."""
    objects = [i for i in ids if entity(state, i) is not None]
    if not objects:
        return state
    focus = tuple(dict.fromkeys(objects))
    activated = tuple(dict.fromkeys(objects + list(state.activated)))[:STM_SIZE]
    return msgspec.structs.replace(state, focus=focus, activated=activated)


def _question(state: ReferenceState, props: tuple[str, ...], candidates: list[str]) -> str:
    from engine.wording.generate import ambiguity_question

    ps = [p for c in candidates if (p := _percept(state, c)) is not None]
    colours = {p.colour for p in ps}
    types = {p.type for p in ps} | {p.type.rsplit("_", 1)[-1] for p in ps}
    from engine.nlu.lexicon import load

    shape_words = load().shapes  # "which square do you mean": a shape word names no kind
    noun = " ".join(_singular(k, types) for k in _kind(props) if k not in colours and k not in shape_words).replace("_", " ")
    return ambiguity_question(noun or "one", [(p.colour, p.position, p.type) for p in ps])


def resolve(state: ReferenceState, semantics: Term, speaker: str, in_sight: bool = False) -> tuple[ReferenceState, Resolution]:
    """Resolve the reference variables of parsed semantics to reference ids. `in_sight`: a definite
    description is looked for among all in sight first (its words were not all understood, so
    the one spoken of before may not be meant)."""
    try:
        return _run(state, semantics, speaker, {}, _question, in_sight)
    except Exception as exc:  # resolution reports, never crashes the engine
        return state, Resolution("failed", reason=f"internal resolution error: {type(exc).__name__}: {exc}")


def answer(state: ReferenceState, reply: object) -> tuple[ReferenceState, Resolution]:
    """Use an answer ("the one on the left", "the red one") to finish a pending ambiguous resolution."""
    pending = state.pending
    if pending is None:
        return state, Resolution("failed", reason="no question about a reference is waiting for an answer")
    term = getattr(reply, "semantics", reply)
    if not isinstance(term, (Predicate, Constant, Variable)):
        return state, Resolution("ambiguous", question=_question(state, pending.properties, list(pending.candidates)),
                                 reason="the answer was not understood")
    content = _normalised(term.args[2] if isinstance(term, Predicate) and term.name in ACTS and term.arity == 3 else term)
    core = conjuncts(content)[0]
    mine = [p for p in conjuncts(content)[1:] if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == core]
    described = tuple(p.name for p in mine if p.name not in GIVENNESS)
    kind = set(_kind(described))
    alike = [p for c in pending.candidates if (p := _percept(state, c)) is not None and kind <= _percept_props(p)]
    if OTHER in described:  # "the other one": not the one just spoken of
        spoken = {grounding(state, rid) for rid in state.focus}
        alike = [p for p in alike if p.id not in spoken]
    state, fits = _answer_fits(state, content, core, pending.speaker)
    if not alike and kind - {"object"}:  # "Which block?" "The long silver knife.": another thing is meant
        meant = _fitting(state, [p for p in state.percepts if kind <= _percept_props(p)], described, fits)
        if len(meant) == 1:
            return _settle_otherwise(state, meant[0], described)
    ids = _fitting(state, alike, described, fits)
    if not ids and len(alike) == 1 and kind and len(alike) < len(pending.candidates):
        # "Which block?" "Blue block surrounded by more blue blocks.": the words name one of them, the rest fits nothing
        state, out = settle(state, alike[0].id)
        said = fits.said if fits is not None and fits.said != "like that" else ""
        return state, msgspec.structs.replace(out, reason="; ".join(r for r in (
            out.reason, f"none is {said}" if said else "") if r))
    if len(ids) != 1:
        why = "none of them fits" if not ids else "more than one still fits"
        asked = _question(state, pending.properties, ids or list(pending.candidates))
        same = _same_size(state, [p.id for p in alike], pending.properties + described) if len(ids) > 1 else ""
        return state, Resolution("ambiguous", question=f"{same[0].upper()}{same[1:]}. {asked}" if same else asked,
                                 reason=f"the answer did not single one out: {why}")
    return settle(state, ids[0])


def _settle_otherwise(state: ReferenceState, percept: str, described: tuple[str, ...]) -> tuple[ReferenceState, Resolution]:
    """Finish a pending resolution with this percept, described so: one of those asked about, or a
    thing the answer names that was not among them (the person meant another thing than the
    words first said: "Which block?" "The long silver knife.")."""
    pending = state.pending
    state, rid = _new_entity(state, described, percept)
    prebound = dict(pending.bindings)
    prebound[pending.variable] = rid
    state = msgspec.structs.replace(state, pending=None)
    return _run(state, pending.semantics, pending.speaker, prebound, _question)


def _answer_fits(state: ReferenceState, content: Term, core: Term, speaker: str) -> tuple[ReferenceState, Fits | None]:
    """What an answer's modifiers require of the candidate ("the one closest to you", "the one
    next to the cup"): the things they refer to resolved first, as in a command."""
    if not isinstance(core, Variable):
        return state, None
    limits = constraints(content)
    _, refs = split_content(content)
    bindings: dict[str, str] = {}
    for var, given, props in _descriptions(refs, _constrained_last(_ordered_variables(core, refs), limits)):
        if var == core.name:
            continue
        state, out = _resolve_one(state, given, props, fits=_fits(state, limits, var, bindings, speaker))
        if out.status == "resolved":
            bindings[var] = out.ref_id
    return state, _fits(state, limits, core.name, bindings, speaker)


def settle(state: ReferenceState, candidate: str) -> tuple[ReferenceState, Resolution]:
    """Finish a pending ambiguous resolution with one of its candidates (an answer's, or the one
    the dialogue singles out)."""
    pending = state.pending
    if pending is None or candidate not in pending.candidates:
        return state, Resolution("failed", reason=f"'{candidate}' is not one of the things asked about")
    return _settle_otherwise(state, candidate, pending.properties)
