"""A group said before the command that picks one of it (issue 27.3, the reference family): "Of the
two blue blocks closest to me, pick up the one that is closest to you." The grammar reads the
group said first as `amongGroup(GROUP, ACT)` around the command (lexicon: "of", "out of", "among"
as (S/S)/NP); here it becomes the command with its object picked among the group,
part(among,x,GROUP), as "the one ... among the two blue blocks" reads (positions.in_part)."""

from __future__ import annotations

from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute, variables

AROUND_THE_COMMAND = "amongGroup"
ACTS = ("INSTRUCT", "STATEMENT", "REPLY", "QUESTION", "SOCIAL")


def attached(top: Term, refs: list[Term]) -> Term | None:
    """ACT(speaker, self, content ∧ part(among,OBJECT,GROUP) ∧ refs) for amongGroup(GROUP, ACT(...)),
    OBJECT the command's object; None when `top` is no such group, or the command has no object."""
    if not (isinstance(top, Predicate) and top.name == AROUND_THE_COMMAND and top.arity == 2):
        return None
    group, act = top.args
    if not (isinstance(act, Predicate) and act.name in ACTS and act.arity == 3 and isinstance(group, Variable)):
        return None
    core = conjuncts(act.args[2])[0]
    picked = core.args[1] if isinstance(core, Predicate) and core.arity >= 2 else core
    if not isinstance(picked, Variable):
        return None
    among = Predicate("part", (Constant("among"), picked, group))
    return Predicate(act.name, (act.args[0], act.args[1], conj([act.args[2], among, *refs])))


# ---- a domain said for what follows ------------------------------------------------------------
# "Narrow the search to the blue blocks. Find the one closest to you. Pick it up.", "Only look at
# the red ones and point at the tallest.", "Look at the cluster of cups on your left. Grab the one
# in its middle.": a sentence that says which things to look among, before commands, is no command
# of its own; each command after it picks its object among that group, as "of the blue blocks,
# find the one closest to you" does. A group said so is the domain until the utterance ends; one
# said inside it narrows it further.
RESTRICTING = "onlyConsider"  # "only consider", "narrow the search to", "focus on" (lexicon)
LOOKING = ("look", "lookAt")  # looking at a group before a command directs attention to it
_BACK = ("inFocus", "activated")  # "it", "this": a thing spoken of, not picked among the group


def restricts(part: Term) -> bool:
    """Whether an instruction says which things to look among: 'only consider the blue blocks',
    'narrow the search to cups'; looking at a group ('look at the blocks on your left')."""
    group = _group_of(part)
    return group is not None


def restricted(parts: list[Term]) -> list[Term]:
    """The commands with each domain said before them attached (part(among,OBJECT,GROUP) and the
    group's description) when their object may be one of the group ("the one closest to you",
    "the blue block" of the blocks, not "the cup"). A domain no command after it picks from is
    what it said (looking at the group), or, said as a domain, nothing to do."""
    if len(parts) < 2 or not any(map(restricts, parts[:-1])):
        return parts
    out: list[Term] = []
    domains: list[tuple[Variable, list[Term], frozenset[str]]] = []  # group, description named apart, its kinds
    fresh = iter(range(_APART, _APART + 60 * len(parts)))
    for i, part in enumerate(parts):
        picked = _object_of(part)
        group = _group_of(part)
        if group is not None and any(_kinds_meet(_kinds(group[1], group[0]), p) for p in parts[i + 1:]):
            variable, description = _renamed(group[0], group[1], fresh)
            inside = [_among(variable, d[0]) for d in domains if _meet(d[2], _kinds(group[1], group[0]))][-1:]
            domains.append((variable, description + inside, _kinds(group[1], group[0])))
            continue
        if group is not None and conjuncts(part.args[2])[0].name == RESTRICTING:  # type: ignore[union-attr]
            continue  # "narrow the search to the cups. grab the knife.": nothing picked among them
        if domains:  # "Of these, pick up the one on the left.": these are the group just said
            part = _these_as(part, domains[-1][0])
        mine = [d for d in domains if picked is not None and _meet(d[2], _kinds(conjuncts(part.args[2]), picked))]  # type: ignore[union-attr]
        if not mine or _said_back(part.args[2], picked):  # type: ignore[union-attr, arg-type]
            out.append(part)
            continue
        extra = [_among(picked, mine[-1][0]), *(t for d in domains for t in d[1])]  # type: ignore[arg-type]
        out.append(Predicate(part.name, (part.args[0], part.args[1], conj([part.args[2], *extra]))))  # type: ignore[union-attr]
    return out or parts


def _these_as(part: Term, group: Variable) -> Term:
    """The command with a group it says back ("of these", "among them") as the domain's group."""
    content = conjuncts(part.args[2])  # type: ignore[union-attr]
    back = {str(p.args[2]) for p in content if isinstance(p, Predicate) and p.name == "part" and p.arity == 3
            and any(isinstance(q, Predicate) and q.arity == 1 and q.args[0] == p.args[2] and q.name in _BACK for q in content)}
    if not back:
        return part
    kept = [p for p in content if not (isinstance(p, Predicate) and p.arity == 1 and str(p.args[0]) in back)]
    said = substitute(conj(kept), {name: group for name in back})
    return Predicate(part.name, (part.args[0], part.args[1], said))  # type: ignore[union-attr]


def _kinds(description, variable: Variable) -> frozenset[str]:
    """The kinds of thing a description says its variable is ('block' of the blue blocks), none
    for 'one', 'thing' or a bare superlative ('the fourth closest')."""
    from engine.nlu.lexicon import load
    from engine.nlu.semantics import GIVENNESS

    lexicon = load()
    said = {p.name.rsplit("_", 1)[-1] for p in description
            if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == variable and p.name not in GIVENNESS}
    return frozenset(w for w in said if w.isalpha() and w not in _MARKS and w not in lexicon.adjectives
                     and w not in lexicon.sizes)


_MARKS = frozenset({"plural", "every", "anyOf", "other", "group", "seen", "one", "thing", "object", "medium",
                    "left", "right", "middle", "alone", "closest", "nearest"})


def _meet(group: frozenset[str], thing: frozenset[str]) -> bool:
    """Whether a thing of these kinds may be one of a group of those (either said none)."""
    return not group or not thing or bool(group & thing)


def _kinds_meet(group: frozenset[str], part: Term) -> bool:
    """Whether a later command's object may be picked among a group of these kinds."""
    picked = _object_of(part)
    return picked is not None and not _said_back(part.args[2], picked) and _meet(  # type: ignore[union-attr]
        group, _kinds(conjuncts(part.args[2]), picked))  # type: ignore[union-attr]


_APART = 60  # a domain's variables are named from the 60th on (X21, Y21, ...): no command names so many


def _group_of(part: Term) -> tuple[Variable, list[Term]] | None:
    """(the group's variable, its description) of a restricting instruction, else None."""
    if not (isinstance(part, Predicate) and part.name == "INSTRUCT" and part.arity == 3):
        return None
    core, *rest = conjuncts(part.args[2])
    if not isinstance(core, Predicate):
        return None
    target = _object_of(part)
    if not isinstance(target, Variable):
        return None
    marks = {p.name for p in rest if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == target}
    several = bool(marks & {"plural", "every", "group"}) and not marks & set(_BACK[:1])
    if core.name == RESTRICTING and several or core.name in LOOKING and several:
        return target, list(rest)
    return None


def _object_of(part: Term) -> Variable | None:
    """The thing an instruction acts on: the first variable of its core."""
    if not (isinstance(part, Predicate) and part.name == "INSTRUCT" and part.arity == 3):
        return None
    core = conjuncts(part.args[2])[0]
    if not isinstance(core, Predicate):
        return None
    return next((a for a in core.args if isinstance(a, Variable)), None)


def _said_back(content: Term, picked: Variable) -> bool:
    """'Pick it up', 'grab this one': the object is one spoken of, not one to pick among the group."""
    return any(isinstance(p, Predicate) and p.arity == 1 and p.args[0] == picked and p.name in _BACK
               for p in conjuncts(content))


def _among(picked: Variable, group: Variable) -> Term:
    return Predicate("part", (Constant("among"), picked, group))


def _renamed(variable: Variable, description: list[Term], fresh) -> tuple[Variable, list[Term]]:
    """The group's variables given names no command uses (each command names its own X, Y, ...)."""
    from engine.nlu.semantics import reference_variable

    names = {name: Variable(reference_variable(next(fresh))) for name in dict.fromkeys([variable.name, *_names(*description)])}
    return names[variable.name], [substitute(t, names) for t in description]  # type: ignore[arg-type]


def _names(*terms: Term) -> list[str]:
    return [v.name for t in terms for v in variables(t)]


# ---- a description said after the command ------------------------------------------------------
# "Pick up the blue block closest to you. It's in the right half of the group.", "Grab the cup. It
# is next to the plate.": a statement about "it" right after a command, in the same utterance,
# says more of the command's object; it picks the object with the rest of its description.
def describes(part: Term) -> bool:
    """Whether a sentence is a claim about 'it' that a noun's modifiers could say ('it is next to
    the cup', 'it's the one on the left')."""
    return _claimed(part) is not None


def described(parts: list[Term]) -> list[Term]:
    """The commands with each claim about 'it' said right after one put on the command's object."""
    if len(parts) < 2 or not any(map(describes, parts[1:])):
        return parts
    out: list[Term] = []
    fresh = iter(range(_APART, _APART + 60 * len(parts)))
    for part in parts:
        claim = _claimed(part)
        picked = _object_of(out[-1]) if out and claim is not None else None
        if claim is None or picked is None:
            out.append(part)
            continue
        it, said = claim
        if part.name == "REPLY" and not _same_kind(said, it, out[-1], picked):  # "Grab the cup. The knife.": another
            out.append(part)
            continue
        last = out.pop()
        extra = [substitute(t, {it.name: picked}) for t in _renamed_but(it, said, fresh)]
        out.append(Predicate(last.name, (last.args[0], last.args[1], conj([last.args[2], *extra]))))  # type: ignore[union-attr]
    return out


def _claimed(part: Term) -> tuple[Variable, list[Term]] | None:
    """(it, what is claimed of it and the description of what else the claim names) of
    STATEMENT(claim(C) ∧ inFocus(X) ∧ ...), C a noun's modifiers of X; None otherwise."""
    from engine.nlu.semantics import is_constraint

    if isinstance(part, Predicate) and part.name == "REPLY" and part.arity == 3:
        return _appended(part.args[2])
    if not (isinstance(part, Predicate) and part.name == "STATEMENT" and part.arity == 3):
        return None
    core, *rest = conjuncts(part.args[2])
    if not (isinstance(core, Predicate) and core.name == "claim" and core.arity == 1):
        return None
    it = next((p.args[0] for p in rest if isinstance(p, Predicate) and p.name == "inFocus" and p.arity == 1
               and isinstance(p.args[0], Variable)), None)
    inner = list(conjuncts(core.args[0]))
    if it is None or not all(is_constraint(c) and it in c.args or (isinstance(c, Predicate) and c.arity == 1 and c.args[0] == it)
                             for c in inner):
        return None
    from engine.nlu.lexicon import load

    vacuous = load().settings.vacuous_properties  # "it's the one on the left": "one" says nothing of it
    inner = [c for c in inner if not (isinstance(c, Predicate) and c.arity == 1 and c.name in vacuous)]
    return it, inner + [p for p in rest if not (isinstance(p, Predicate) and p.args and p.args[0] == it)]


def _appended(content: Term) -> tuple[Variable, list[Term]] | None:
    """'Grab the block. The one closest to you.': a noun phrase said alone after a command (an
    afterthought, in apposition to its object) is more of the object's description: (the phrase's
    thing, what it says of it and of what else it names, without its givenness)."""
    from engine.nlu.lexicon import load
    from engine.nlu.semantics import GIVENNESS

    core, *rest = conjuncts(content)
    if not isinstance(core, Variable) or not rest:
        return None
    vacuous = load().settings.vacuous_properties
    said = [c for c in rest if not (isinstance(c, Predicate) and c.arity == 1 and c.args[0] == core
                                    and (c.name in GIVENNESS or c.name in vacuous))]
    return (core, said) if said else None


def _same_kind(said: list[Term], it: Variable, command: Term, picked: Term) -> bool:
    """Whether an afterthought names no kind, or the kind the command's object was said to be."""
    def nouns(terms, thing) -> set[str]:
        from engine.nlu.lexicon import load

        lexicon = load()
        return {t.name for t in terms if isinstance(t, Predicate) and t.arity == 1 and t.args[0] == thing
                and t.name not in lexicon.adjectives and t.name not in lexicon.sizes and t.name not in _MARKS}

    theirs = nouns(conjuncts(command.args[2]), picked)  # type: ignore[union-attr]
    return all(n in theirs or n.rsplit("_", 1)[-1] in theirs for n in nouns(said, it))  # "the red block" of "the block"


_MARKS = frozenset({"definite", "indefinite", "inFocus", "activated", "familiar", "plural", "every", "anyOf"})


def _renamed_but(it: Variable, said: list[Term], fresh) -> list[Term]:
    """The claim's terms with every variable but 'it' named apart."""
    from engine.nlu.semantics import reference_variable

    names = {v: Variable(reference_variable(next(fresh))) for v in dict.fromkeys(_names(*said)) if v != it.name}
    return [substitute(t, names) for t in said]  # type: ignore[arg-type]


# ---- a placement's place said inside its object ------------------------------------------------
# "Put the block you are holding next to the cup", "put the block held in your hand on the plate":
# the chart may attach the last phrase of place to the object's other modifier ("the block [you are
# holding] [next to the cup]"), leaving "put" with no place. "Put" needs its place (it is the verb's
# complement, attached high), so the last relation said of its object is the place.
PUT = "putObject"
_PLACES = frozenset({"on", "next_to", "left_of", "right_of", "in_front_of", "behind", "above", "below"})


def place_of_put(content: Term) -> Term:
    """putObject(self,X) ∧ ... ∧ related(REL,X,Y) -> putObject(self,X,REL,Y) ∧ ..., when X says
    something else of itself besides (held, another relation); `content` as it was otherwise."""
    said = conjuncts(content)
    core = said[0] if said else None
    if not (isinstance(core, Predicate) and core.name == PUT and core.arity == 2 and isinstance(core.args[1], Variable)):
        return content
    thing = core.args[1]
    relations = [i for i, c in enumerate(said) if isinstance(c, Predicate) and c.name == "related" and c.arity == 3
                 and c.args[1] == thing and str(c.args[0]) in _PLACES and isinstance(c.args[2], Variable)]
    others = [c for c in said[1:] if isinstance(c, Predicate) and c.arity >= 2 and thing in c.args[1:]
              and c.name not in ("related",)] + [said[i] for i in relations[:-1]]
    if not relations or not others:
        return content
    last = said[relations[-1]]
    put = Predicate(PUT, (core.args[0], thing, last.args[0], last.args[2]))
    return conj([put] + [c for i, c in enumerate(said[1:], 1) if i != relations[-1]])


ADD = "addObject"  # the lexicon's "add X to Y": a thing it has put there, a new one refused (engine/language/unable.py)


def added_as_put(content: Term) -> Term:
    """addObject(self,X,REL,Y) ∧ ... -> putObject(self,X,REL,Y) ∧ ...: "add the red block to the
    plate" puts the thing said there (a new thing is refused before it is resolved)."""
    said = conjuncts(content)
    core = said[0] if said else None
    if not (isinstance(core, Predicate) and core.name == ADD):
        return content
    return conj([Predicate(PUT, core.args), *said[1:]])
