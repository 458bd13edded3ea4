"""Wh-questions over the world (issue 27.3): what the parser writes as `askWhat(...)`, the
conjunction of what is said of the thing asked about (`what`), answered from what the robot sees.

    "which block is on the plate?"    askWhat(block(what) ∧ related(on,what,plate_0))
    "what is the cup on?"             askWhat(related(on,cup_0,what))      (the thing asked about second)
    "what are you holding?"           askWhat(holding(self,what))
    "what size is the red block?"     askWhat(size(what) ∧ red_block(what)) (an attribute of the thing)

Each conjunct is judged by the models a statement is (`world_answers`: relations by the
placement's models, left and right from the asker's side, sizes against the other things in sight).
"""

from __future__ import annotations

from engine.dialogue import table_parts, world_answers
from engine.goals import placing
from engine.wording import generate
from schemas.terms import Predicate, Term, atom, conj, conjuncts, pred

WHAT = "what"
ATTRIBUTES = frozenset({"size", "colour", "color", "shape", "kind", "type", "height", "length", "width"})
NOT_SAID = frozenset({"seen", "plural", "definite", "indefinite", "every"})  # marks that add no words
ON_THE_TABLE = "on the table"
NEXT_TO = "next_to"


def ask_what(view, asked: Term) -> str:
    parts = [p for p in conjuncts(asked) if isinstance(p, Predicate)]
    if _unjudged(parts):  # "What is between the cup and the plate?"
        return _cannot_judge(_unjudged(parts))
    attribute = next((p.name for p in parts if p.arity == 1 and p.name in ATTRIBUTES), None)
    if attribute is not None:
        return _attribute(view, attribute, [p for p in parts if p.name != attribute])
    backwards = next((p for p in parts if p.name == "related" and p.arity == 3 and str(p.args[2]) == WHAT
                      and str(p.args[1]) != WHAT), None)
    if backwards is not None:  # "what is the cup on?"
        return _related_to(view, str(backwards.args[0]), str(backwards.args[1]))
    return _found(view, parts, _fitting(view, parts))


def asked_of(kind: str = "", relation: str = "", ref_value: str = "") -> Term:
    """askRelated(on,plate_0,cup), askCount(block): the same question as the parser's conjunction."""
    parts = [pred(kind, WHAT)] if kind else []
    if relation and ref_value:
        parts.append(pred("related", relation, WHAT, ref_value))
    return conj(parts or [pred("seen", WHAT)])


_COUNTS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")


def ask_count(view, asked: Term) -> str:
    """'How many blocks are there?', 'how many cups are on the plate?': the count, and what is counted."""
    parts = [p for p in conjuncts(asked) if isinstance(p, Predicate)]
    if _unjudged(parts):
        return _cannot_judge(_unjudged(parts))
    fitting = _fitting(view, parts)
    noun = _kind(parts).replace("_", " ") or "thing"
    if noun in {o.colour for o in view.world.objects.values()}:  # "how many silver things": a colour is no noun
        noun = f"{noun} thing"
    described = _description(view, _said(parts))
    count = _COUNTS[len(fitting)] if len(fitting) < len(_COUNTS) else str(len(fitting))
    listed = f": {_listing([view.name(o) for o in fitting])}" if 1 < len(fitting) <= 6 else ""
    return f"I see {count} {noun if len(fitting) == 1 else _plural(noun)}{' ' + described if described else ''}{listed}."


ASKED = "asked"  # askExists(asked(X) ∧ ...): X is the thing asked about ("is there anything on the plate?")


def ask_exists(view, asked: Term) -> str:
    """'Is there anything on the plate?', 'is there a block next to the knife?': yes and what fits,
    or no and what the robot sees instead."""
    parts = [p for p in conjuncts(asked) if isinstance(p, Predicate)]
    mark = next((p for p in parts if p.name == ASKED and p.arity == 1), None)
    if mark is not None:
        thing = str(mark.args[0])
        kind = [pred(w, WHAT) for w in view.described.get(thing, ()) if w not in NOT_SAID]
        parts = kind + [_renamed(p, thing) for p in parts if p is not mark]
    if _unjudged(parts):
        return _cannot_judge(_unjudged(parts))
    fitting = _fitting(view, parts)
    found = _found(view, parts, fitting)
    return f"{'Yes' if fitting else 'No'}, {found[:1].lower() + found[1:]}" if not found.startswith("I ") else (
        f"{'Yes' if fitting else 'No'}, {found}")


def _renamed(term: Term, thing: str) -> Term:
    """The conjunct with the thing asked about as `what`."""
    if isinstance(term, Predicate):
        return Predicate(term.name, tuple(_renamed(a, thing) for a in term.args))
    return atom(WHAT) if str(term) == thing else term


def _said(parts: list[Predicate]) -> list[Predicate]:
    """The conjuncts said of the thing besides its kind: relations, properties, their negations."""
    return [p for p in parts if p.arity > 1 or p.name == world_answers.NEGATED]


def _kind(parts: list[Predicate]) -> str:
    return next((p.name for p in parts if p.arity == 1 and p.name not in NOT_SAID and p.name != world_answers.NEGATED
                 and p.name not in world_answers.VAGUE_KINDS and p.name not in world_answers.NOT_KINDS), "")


def _plural(noun: str) -> str:
    head, _, last = noun.rpartition(" ")
    if _said_plural(last):  # a word it does not know, said in the plural ("how many doorways"): not again
        return noun
    last = last[:-1] + "ies" if last.endswith("y") and last[-2:-1] not in "aeiou" else (
        last + "es" if last.endswith(("s", "x", "ch", "sh")) else last + "s")
    return f"{head} {last}".strip()


def _said_plural(word: str) -> bool:
    """'doorways', 'helmets': a noun said in the plural (its lemma is another word); not 'glass'."""
    from engine.nlu import dictionary

    return word.endswith("s") and dictionary.lemma(word, dictionary.NOUN) != word


def _fitting(view, parts: list[Predicate]) -> list[str]:
    """The objects in sight that make every conjunct true, none of them a thing the question relates
    them to ("how many things are not on the plate?" does not count the plate); of those, the most
    of each superlative said ("which block is closest to you?")."""
    named = {view.entity(str(p.args[2])) for p in _relations(parts)}
    superlatives = [p for p in parts if p.name == MOST and p.arity == 3 and str(p.args[1]) == WHAT]
    named |= {view.entity(str(p.args[2])) for p in superlatives}
    fitting = [oid for oid in sorted(view.world.objects) if oid not in named
               and all(_fits(view, p, oid) for p in parts if p not in superlatives)]
    for most in superlatives:
        fitting = _most(view, str(most.args[0]), str(most.args[2]), fitting)
    return fitting


MOST = "most"  # most(MEASURE,what,REF): "closest to you", "furthest to the left of the plate"
MOST_WORDS = {"near": "the closest to", "next_to": "the closest to", "far": "the furthest from",
              "left": "the furthest to the left of", "right": "the furthest to the right of",
              "front": "the furthest in front of", "back": "the furthest behind"}


def _most(view, measure: str, ref_value: str, candidates: list[str]) -> list[str]:
    """The candidates most of the measure from the reference (an agent from its place and in its
    view, a thing in the person's), by the model the references use (`engine.nlu.positions`)."""
    from engine.nlu import positions  # the references' own model; the dialogue decides, a journal is never read here
    from schemas.references import Percept

    def percept(oid: str) -> Percept:
        o = view.world.objects[oid]
        return Percept(oid, o.type, o.colour, tuple(float(v) for v in o.pose[:3]))

    bodies = placing.bodies({}, view.world.agents, view.robot)  # where placing takes each agent to be
    agent = view.robot if ref_value == "self" else ref_value
    if agent in bodies:
        place = Percept(agent, "agent", "", tuple(float(v) for v in bodies[agent].position[:3]))
        anchor = positions.anchor_of(place, robot=agent == view.robot)
    else:
        oid = view.entity(ref_value)
        if oid is None:
            return candidates
        anchor = positions.anchor_of(percept(oid), robot=False, agent=False)
    measure = "near" if measure == NEXT_TO else measure
    return positions.ranked([percept(o) for o in candidates], measure, anchor)


def _unjudged(parts) -> str:
    """A relation asked about that the robot does not judge ("between"), or ""."""
    return next((str(p.args[0]) for p in _relations(parts) if str(p.args[0]) not in world_answers.RELATION_WORDS), "")


def _cannot_judge(relation: str) -> str:
    return f"I cannot tell what is {relation.replace('_', ' ')} things: I do not know how to judge '{relation.replace('_', ' ')}' yet."


def _relations(parts) -> list[Predicate]:
    out = []
    for p in parts:
        if p.name == world_answers.NEGATED and p.arity == 1 and isinstance(p.args[0], Predicate):
            out.extend(_relations([p.args[0]]))
        elif p.name == "related" and p.arity == 3 and str(p.args[1]) == WHAT:
            out.append(p)
    return out


def _fits(view, part: Predicate, oid: str) -> bool | None:
    """Whether `what` = `oid` makes the conjunct true."""
    args = [oid if str(a) == WHAT else str(a) for a in part.args]
    if part.name == world_answers.NEGATED and part.arity == 1 and isinstance(part.args[0], Predicate):
        return not _fits(view, part.args[0], oid)
    if part.name in NOT_SAID or part.name in ("inFocus", "activated", "familiar"):
        return True
    if part.arity == 1:
        return set(part.name.split("_")) <= world_answers.words_of(view.world.objects[oid]) or (
            part.name in world_answers.VAGUE_KINDS)
    judged = world_answers.judge(view, _with_what(part, oid))
    return judged is not None and judged.holds is True


def _with_what(term: Term, oid: str) -> Term:
    if isinstance(term, Predicate):
        return Predicate(term.name, tuple(_with_what(a, oid) for a in term.args))
    return atom(oid) if str(term) == WHAT else term


def _found(view, parts: list[Predicate], fitting: list[str]) -> str:
    kind = _kind(parts)
    said = _said(parts)
    described = _description(view, said)
    if not fitting:
        what = generate.noun_phrase(tuple(kind.split("_")), "a") if kind else "anything"
        return f"I do not see {what}{' ' + described if described else ''}{_nearest_instead(view, said)}."
    things = _listing([view.name(oid) for oid in fitting])
    if not described:
        return f"I see {things}."
    return f"{_capitalised(things)} {'is' if len(fitting) == 1 else 'are'} {described}."


def _nearest_instead(view, said: list[Predicate]) -> str:
    """'next to' judged strictly fits nothing: the nearest thing, as a person would point it out."""
    near = next((p for p in said if p.name == "related" and p.arity == 3 and str(p.args[0]) == NEXT_TO
                 and str(p.args[1]) == WHAT), None)
    ref = view.entity(str(near.args[2])) if near is not None else None
    return _nearest(view, ref) if ref is not None else ""


def _nearest(view, oid: str) -> str:
    there = view.world.objects[oid].pose
    others = sorted((sum((a - b) ** 2 for a, b in zip(o.pose[:2], there[:2])), other)
                    for other, o in sorted(view.world.objects.items()) if other != oid)
    return f"; the nearest thing to it is {view.name(others[0][1])}" if others else ""


def _description(view, said: list[Predicate]) -> str:
    """What the question said of the thing, in words: 'on the white plate', 'in my hand'."""
    out = []
    for p in said:
        args = [str(a) for a in p.args]
        if p.name == "related" and len(args) == 3 and args[1] == WHAT:
            out.append(world_answers.where_phrase(view, [args[0]], args[2]))
        elif p.name == "holding" and len(args) == 2 and args[1] == WHAT:
            out.append({view.robot: "in my hand", view.speaker: "in your hand"}.get(args[0], f"held by {view.name(args[0])}"))
        elif p.name == MOST and len(args) == 3 and args[1] == WHAT:
            out.append(f"{MOST_WORDS.get(args[0], args[0])} {view.name(args[2])}")
        elif p.name == table_parts.TABLE_PART and len(args) == 2 and args[1] == WHAT:
            out.append(table_parts.words(args[0]))
        elif p.name == "hasProperty" and len(args) == 2:
            out.append(args[1].replace("_", " "))
        elif p.name == "negated" and p.arity == 1 and isinstance(p.args[0], Predicate):
            inner = _description(view, [p.args[0]])
            out.append(f"not {inner}" if inner else "")
    return " and ".join(w for w in out if w)


def _related_to(view, relation: str, value: str) -> str:
    """'What is the cup on?', 'what is the knife next to?': the things the relation holds to."""
    oid = view.entity(value)
    if oid is None:
        return f"I do not see {view.name(value)}."
    found = [other for other in sorted(view.world.objects) if other != oid
             and world_answers.relation_holds(view, relation, oid, other)]
    subject = _capitalised(view.name(oid))
    if found:
        return f"{subject} is {world_answers.where_phrase(view, [relation], found[0])}" + (
            "".join(f", and {world_answers.where_phrase(view, [relation], o)}" for o in found[1:])) + "."
    if relation == "on" and view.holder(oid) is None:
        return f"{subject} is {ON_THE_TABLE}, not on anything else."
    if view.holder(oid) == view.robot:
        return f"{subject} is in my hand."
    words = world_answers.RELATION_WORDS.get(relation, relation.replace("_", " "))
    return f"{subject} is not {words} anything{_nearest(view, oid) if relation == NEXT_TO else ''}."


def _attribute(view, attribute: str, parts: list[Predicate]) -> str:
    """'What size is the red block?', 'what colour is the cup?': the attribute of each thing the rest fits."""
    fitting = _fitting(view, parts)
    if not fitting:
        return _found(view, parts, [])
    return " ".join(_attribute_of(view, attribute, oid) for oid in fitting)


def _attribute_of(view, attribute: str, oid: str) -> str:
    o = view.world.objects[oid]
    subject = _capitalised(view.name(oid))
    if attribute in ("colour", "color"):
        return f"{subject} is {o.colour}." if o.colour else f"I cannot tell the colour of {view.name(oid)}."
    if attribute in ("kind", "type", "shape"):
        return f"{subject} is {generate.noun_phrase(tuple(o.type.split('_')), 'a')}."
    if not o.size:
        return f"I cannot tell how big {view.name(oid)} is."
    width, depth, height = (round(float(v) * 100) for v in o.size[:3])
    compared = world_answers.size_compared(view, oid)
    return f"{subject} is {width} by {depth} cm and {height} cm tall{', ' + compared if compared else ''}."


def _listing(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _capitalised(text: str) -> str:
    return text[:1].upper() + text[1:]
