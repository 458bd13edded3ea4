"""A simulated teacher of the seed 002 study who talks to the engine: lines of a session script,
decided one at a time from what the robot said and where it pointed.

The teacher model is the study's (`studies.teachers.model`: teachers.toml's traits,
`Listener`, `placement_judgement`); what changes is the channel. Instead of calling the
library's transitions, the teacher says the table 1 sentences ("I am moving an object", "Forget
about tag 8", ...), moves objects with its hands (`@human placeObject <object> <x>,<y>`), and
listens: "Pick up <object>." names the action, "I believe the objective is for ..." the
objectives it states, a pointTo gesture where the object goes.

`teach(spec, teacher, condition, rng)` is a generator: it yields a script line, and is sent
back what followed it (`heard`: an object with `said`, the robot's sentences since the line,
`pointed`, the points it pointed at since then, and `table`, every object's position now);
it returns `{"looked_wrong": bool, "wrong_share": float}`. Random draws follow the library's order, so a teacher's
demonstrations (and an NTT teacher's judgements) are the library's for the same seed; what
the robot samples (the objectives it states, the plan's order) is seeded by the engine.
"""

from __future__ import annotations

import re
from typing import Generator, Mapping

import numpy as np

from common.relation_forms import RELATION_PHRASES
from schemas.tasks import Belief, Forget, GoalEdit, OnlyConsider, Relation, describe
from studies.teachers.model import (Listener, Table, Teacher, demonstrates_again, intended, never_placed,
                                    placement_judgement, rearranged, times_missed, understood, wrong_share)
from studies.tasks import spec as task_spec

Heard = object  # duck-typed: .said (tuple[str]), .pointed (tuple of (x, y, z)), .table ({id: (x, y, z)})
Lines = Generator[str | None, Heard, dict]

# Relation words the robot has no model for (the lexicon does not know them either):
# an "also consider" with one of these cannot be taken up (teachers.toml, tt.unknown_relation).
UNKNOWN_RELATION_WORDS = {"Next_To": "touching", "Left_Of": "opposite", "Right_Of": "around",
                          "Top_Of": "inside", "Bottom_Of": "outside"}
MISHEARD_WORD = "mmhm"  # what the recogniser makes of an utterance it misses
_RELATION_OF = {phrase: name for name, phrase in RELATION_PHRASES.items()}  # the robot's words for each relation
_BELIEVE = "I believe the objective is for "
_NOTHING = "I don't believe there is any objective."
_PICK_UP = re.compile(r"^Pick up (?P<name>.+)\.$")


# --- names, hearing and saying -------------------------------------------------------------
def spoken_names(spec: task_spec.TaskSpec) -> dict[str, str]:
    """Object id -> the name the robot uses for it (its beliefs carry type and colour)."""
    return {o.id: describe(Belief(id=o.id, type=o.type, colour=o.colour)) for o in spec.objects}


def hear_objectives(sentence: str, ids: Mapping[str, str]) -> tuple[Relation, ...] | None:
    """The relations of 'I believe the objective is for A to be left of B, ... and ...'
    (ids: spoken name -> object id); None if the sentence is not such a statement."""
    if sentence == _NOTHING:
        return ()
    if not sentence.startswith(_BELIEVE) or not sentence.endswith("."):
        return None
    out = []
    for part in re.split(r", | and ", sentence[len(_BELIEVE):-1]):
        relation = _hear_relation(part, ids)
        if relation is None:
            return None
        out.append(relation)
    return tuple(out)


def _hear_relation(part: str, ids: Mapping[str, str]) -> Relation | None:
    a, sep, rest = part.partition(" to be ")
    if not sep or a not in ids:
        return None
    for phrase, name in sorted(_RELATION_OF.items(), key=lambda kv: -len(kv[0])):
        if rest.startswith(phrase + " ") and rest[len(phrase) + 1:] in ids:
            return Relation(name, ids[a], ids[rest[len(phrase) + 1:]])
    return None


def say_edit(edit: GoalEdit, names: Mapping[str, str], known_relation: bool = True) -> str:
    """A goal edit as the teacher says it (table 1)."""
    if isinstance(edit, Forget):
        return f"Forget about {names[edit.object]}"
    if isinstance(edit, OnlyConsider):
        return f"Only consider {names[edit.object]}"
    r = edit.relation
    word = RELATION_PHRASES[r.name] if known_relation else UNKNOWN_RELATION_WORDS[r.name]
    return f"Also consider {names[r.a]} {word} {names[r.b]}"


def misheard(text: str) -> str:
    """What the robot hears of an utterance the recogniser misses: its last word lost."""
    return text.rsplit(" ", 1)[0] + f" {MISHEARD_WORD}"


def _line(text: str) -> str:
    return f"human: {text}"


def _place(obj: str, x: float, y: float) -> str:
    x, y = float(np.clip(x, -0.9, 0.9)), float(np.clip(y, -0.6, 0.6))  # as the library's table clips
    return f"@human placeObject {obj} {x:.6f},{y:.6f}"


class _Ears:
    """What the teacher keeps of the robot's replies: the last statement, action and point."""

    def __init__(self, ids: Mapping[str, str]) -> None:
        self.ids = ids
        self.table: dict[str, tuple[float, float, float]] = {}
        self.statement: tuple[Relation, ...] = ()
        self.picked: str | None = None  # the object of the last "Pick up ..."
        self.pointed: tuple[float, float, float] | None = None

    def take(self, heard: Heard) -> None:
        self.table = dict(heard.table)
        if heard.pointed:
            self.pointed = tuple(heard.pointed[-1])
        for sentence in heard.said:
            objectives = hear_objectives(sentence, self.ids)
            if objectives is not None:
                self.statement = objectives
            picked = _PICK_UP.match(sentence)
            if picked and picked["name"] in self.ids:
                self.picked = self.ids[picked["name"]]


# --- the session -----------------------------------------------------------------------------
def teach(spec: task_spec.TaskSpec, teacher: Teacher, condition: str, rng: np.random.Generator) -> Lines:
    """One session (NTT or TT) as script lines; returns {"looked_wrong": ...}."""
    names = spoken_names(spec)
    ears = _Ears({name: oid for oid, name in names.items()})
    ears.take((yield None))  # a first look at the table, before saying anything
    if condition == "NTT":
        return (yield from _non_transparent(spec, teacher, rng, ears))
    return (yield from _transparent(spec, teacher, rng, ears, names))


def _say(ears: _Ears, text: str) -> Lines:
    ears.take((yield _line(text)))


def _put(ears: _Ears, obj: str, x: float, y: float) -> Lines:
    ears.take((yield _place(obj, x, y)))


def _put_by_hand(ears: _Ears, obj: str, xy, teacher: Teacher, rng: np.random.Generator) -> Lines:
    x = xy[0] + rng.normal(0, teacher.placement_noise)
    y = xy[1] + rng.normal(0, teacher.placement_noise)
    yield from _put(ears, obj, x, y)


def _nudge(ears: _Ears, obj: str, rng: np.random.Generator, lo: float, hi: float) -> Lines:
    r, theta = rng.uniform(lo, hi), rng.uniform(-np.pi, np.pi)
    x, y, _ = ears.table[obj]
    yield from _put(ears, obj, x + r * np.cos(theta), y + r * np.sin(theta))


def _reset(ears: _Ears, spec: task_spec.TaskSpec, rng: np.random.Generator, noise: float) -> Lines:
    """Put the table back as it was, by hand (experiment.rearranged's draws)."""
    movable = set(spec.movable())
    for oid, (x, y, _) in sorted(rearranged(spec, rng, noise).items()):
        if oid in movable:
            yield from _put(ears, oid, x, y)


def _demonstrate(spec: task_spec.TaskSpec, teacher: Teacher, rng: np.random.Generator, ears: _Ears, first: bool) -> Lines:
    """experiment._demonstrate, said and done."""
    yield from _say(ears, f"I want to teach you to {spec.phrase}" if first else "Let me show you again")
    steps = list(enumerate(spec.steps))
    if all(s.target is None for _, s in steps) and rng.random() < 0.5:
        steps.reverse()
    movable = spec.movable()
    for i, step in steps:
        others = [o for o in movable if o != step.object]
        if others and rng.random() < teacher.extra_move_rate:
            yield from _say(ears, "I am moving an object")
            yield from _nudge(ears, str(rng.choice(others)), rng, 0.05, 0.20)
            yield from _say(ears, "Did you see that, Simon?")
        yield from _say(ears, "I am moving an object")
        target = intended(step, teacher, teacher.sides[i], Table(spec, ears.table))
        yield from _put_by_hand(ears, step.object, target, teacher, rng)
        if others and rng.random() < teacher.bump_rate:
            yield from _nudge(ears, str(rng.choice(others)), rng, 0.01, 0.06)
        yield from _say(ears, "Did you see that, Simon?")
    yield from _say(ears, f"That's it Simon, that's how you {spec.phrase}")


def _begin_execution(spec: task_spec.TaskSpec, rng: np.random.Generator, ears: _Ears) -> Lines:
    yield from _reset(ears, spec, rng, 0.01)
    rng.integers(2**31)  # the library's linearisation seed, drawn to keep the draws in step; the engine seeds its own
    ears.picked = None
    yield from _say(ears, f"Will you show me how to {spec.phrase}?")


def _next_action(ears: _Ears) -> str | None:
    """The object the robot asked for since the last line, if any."""
    picked, ears.picked = ears.picked, None
    return picked


def _execute_ntt(spec: task_spec.TaskSpec, teacher: Teacher, rng: np.random.Generator, ears: _Ears) -> Lines:
    """experiment._execute_ntt: place where the robot points, judge it with one's own eyes."""
    yield from _begin_execution(spec, rng, ears)
    to_come = {s.object for s in spec.steps}
    wrong = judged = 0
    while (obj := _next_action(ears)) is not None:
        ears.pointed = None
        yield from _say(ears, "Okay Simon, I did that.")
        where = ears.pointed or ears.table[obj]
        to_come.discard(obj)
        w, j = placement_judgement(spec, teacher, Table(spec, ears.table), obj, where, to_come)
        wrong, judged = wrong + w, judged + j
        yield from _put_by_hand(ears, obj, where, teacher, rng)
        yield from _say(ears, "Okay Simon, let's move on.")
    missing = never_placed(spec, to_come)
    return wrong_share(wrong + missing, judged + missing)


def _non_transparent(spec: task_spec.TaskSpec, teacher: Teacher, rng: np.random.Generator, ears: _Ears) -> Lines:
    """experiment.non_transparent: demonstrate, watch, perhaps demonstrate again."""
    shares: list[float] = []
    while True:
        if shares:
            yield from _reset(ears, spec, rng, 0.01)
        yield from _demonstrate(spec, teacher, rng, ears, first=not shares)
        share = yield from _execute_ntt(spec, teacher, rng, ears)
        shares.append(share)
        if len(shares) >= teacher.max_demonstrations or not demonstrates_again(teacher, share):
            break
    return {"looked_wrong": shares[0] > 0, "wrong_share": shares[0]}


def _clarify_action(spec: task_spec.TaskSpec, teacher: Teacher, rng: np.random.Generator, ears: _Ears, obj: str,
                    names: Mapping[str, str]) -> Lines:
    """experiment._clarify_action, spoken: the statement is the one the robot made last."""
    listener = Listener(spec, teacher, obj)
    attempts = 0
    while attempts < teacher.patience:
        reply = listener.respond(ears.statement, rng)
        if reply is None:
            return
        misses, recognised = times_missed(teacher, rng)
        attempts += misses + recognised
        for _ in range(misses):
            yield from _say(ears, misheard(say_edit(reply, names)))
        if not recognised:
            continue
        if not understood(reply, teacher, rng):
            yield from _say(ears, say_edit(reply, names, known_relation=False))
            continue
        yield from _say(ears, say_edit(reply, names))
        if not listener.pending and rng.random() < teacher.give_up:
            return


def _transparent(spec: task_spec.TaskSpec, teacher: Teacher, rng: np.random.Generator, ears: _Ears,
                 names: Mapping[str, str]) -> Lines:
    """experiment.transparent: one demonstration, then the execution with the dialogue."""
    yield from _demonstrate(spec, teacher, rng, ears, first=True)
    yield from _begin_execution(spec, rng, ears)
    while (obj := _next_action(ears)) is not None:
        ears.pointed, ears.statement = None, ()
        yield from _say(ears, "Okay Simon, I did that.")
        yield from _clarify_action(spec, teacher, rng, ears, obj, names)
        where = ears.pointed or ears.table[obj]
        yield from _put_by_hand(ears, obj, where, teacher, rng)
        yield from _say(ears, "Okay Simon, let's move on.")
    return {"looked_wrong": False}


class Conversation:
    """`teach` as a function from what was heard to the next line (None when the session is over)."""

    def __init__(self, lines: Lines) -> None:
        self._lines = lines
        self._started = False
        self.outcome: dict | None = None

    def respond(self, heard: Heard) -> str | None:
        if self.outcome is not None:
            return None
        try:
            if not self._started:
                self._started = True
                next(self._lines)  # up to the first look
            return self._lines.send(heard)
        except StopIteration as stop:
            self.outcome = stop.value or {}
            return None
