"""The table as a place (issue 27.3): "is the cup in the middle of the table?", "what is on the
left side of the table?", "the knife is on the right side of the table". The table is not a thing
the robot sees (it is what the things stand on), so "the table" as the landmark of a part or a side
is a part of the table, `tablePart(PART, X)`, judged where the robot says things are
(`answers.where_words`): bands near, in the middle of and far from its base (the far one is the
person's side), left and right of its middle line, as the robot sees them (a bare "left" is the
robot's, as it is for the references).
"""

from __future__ import annotations

from schemas.terms import Predicate, Term, Variable, atom, conj, conjuncts, pred

TABLE_PART = "tablePart"
TABLE_WORDS = frozenset({"table", "tabletop", "desk", "worktop", "workspace"})
ON = "on"  # on the table at all: anywhere on it, not held
# (the parser's predicate, its first argument) -> the part of the table
PARTS = {("part", "middle"): "middle", ("part", "left"): "left", ("part", "right"): "right",
         ("part", "outside"): "edge", ("related", "left_of"): "left", ("related", "right_of"): "right",
         ("related", "on"): ON, ("related", "next_to"): ON}
PART_WORDS = {"middle": "in the middle of the table", "left": "on the left side of the table, as I see it",
              "right": "on the right side of the table, as I see it", "edge": "at the edge of the table",
              "near": "on my side of the table", "far": "on your side of the table", ON: "on the table"}
ASKING = frozenset({"QUESTION", "STATEMENT"})
SEEING, EXISTS, ASKED = "askSeeing", "askExists", "asked"


def as_place(semantics: Term) -> Term:
    """A question's or statement's semantics with the table as a landmark taken as a part of it;
    as it was when the table is something else in it ("is the cup on the table?" stays `seen`)."""
    if not (isinstance(semantics, Predicate) and semantics.name in ASKING and semantics.arity == 3):
        return semantics
    content = semantics.args[2]
    parts = conjuncts(content)
    tables = {str(p.args[0]) for p in parts if isinstance(p, Predicate) and p.arity == 1
              and p.name in TABLE_WORDS and isinstance(p.args[0], Variable)}
    if not tables:
        return semantics
    rewritten = [_placed(p, tables) for p in parts if not _marks(p, tables)]
    if any(str(a) in tables for p in rewritten for a in _atoms(p)):
        return semantics  # the table is more than a landmark here
    rewritten = _into_the_question(rewritten)
    if rewritten is None:
        return semantics
    return Predicate(semantics.name, semantics.args[:2] + (conj(rewritten),))


def _marks(term: Term, tables: set[str]) -> bool:
    """table(Y), definite(Y): what says Y is the table."""
    return isinstance(term, Predicate) and term.arity == 1 and str(term.args[0]) in tables


def _placed(term: Term, tables: set[str]) -> Term:
    if not isinstance(term, Predicate):
        return term
    args = [str(a) for a in term.args]
    if len(args) == 3 and args[2] in tables and (term.name, args[0]) in PARTS:
        return Predicate(TABLE_PART, (atom(PARTS[term.name, args[0]]), term.args[1]))
    return Predicate(term.name, tuple(_placed(a, tables) for a in term.args))


def _into_the_question(parts: list[Term]) -> list[Term] | None:
    """A part of the table said of a noun ("is there a cup in the middle of the table?") goes into
    the question: whether something there fits. None when it cannot (nothing but the table was said:
    "where is the table?")."""
    if not parts:
        return None
    core, rest = parts[0], parts[1:]
    said = [p for p in rest if isinstance(p, Predicate) and p.name == TABLE_PART]
    if not said:
        return parts
    if not (isinstance(core, Predicate) and core.name == SEEING and core.arity == 1):
        return None
    thing = core.args[0]
    return [pred(EXISTS, conj([pred(ASKED, thing), *said]))] + [p for p in rest if p not in said]


def _atoms(term: Term):
    if isinstance(term, Predicate):
        for a in term.args:
            yield from _atoms(a)
    else:
        yield term


def holds(view, part: str, oid: str) -> bool | None:
    """Whether the object is in that part of the table (None: a part not judged)."""
    if view.holder(oid) is not None:
        return False
    from engine.dialogue import answers  # answers imports the modules that import this one

    x, y = (float(v) for v in view.world.objects[oid].pose[:2])
    if part == ON:
        return True
    if part == "middle":
        return answers.NEAR_M <= x <= answers.FAR_M
    if part == "near":
        return x < answers.NEAR_M
    if part == "far":
        return x > answers.FAR_M
    if part == "left":
        return y > answers.SIDE_M
    if part == "right":
        return y < -answers.SIDE_M
    return None


def words(part: str) -> str:
    return PART_WORDS.get(part, f"at the {part} of the table")


def judged(view, part: str, value: str):
    """The claim tablePart(PART, X) judged (`world_answers.Judgement`), or None."""
    from engine.dialogue import world_answers

    oid = view.entity(value)
    if oid is None:
        return None
    said = f"{view.name(value)} is {words(part)}"
    there = holds(view, part, oid)
    if there is None or there:
        return world_answers.Judgement(there, said)
    holder = view.holder(oid)
    if holder is not None:
        who = {view.robot: "I am", view.speaker: "you are"}.get(holder, f"{view.name(holder)} is")
        return world_answers.Judgement(False, said, f"{who} holding it")
    return world_answers.Judgement(False, said, f"it is {world_answers.where_words(view, oid)}")
