"""What the keyboard console knows of its session, and what it says the robot is doing.

`LiveSession` keeps the records the engine journaled (as the console saw them go by) and
their fold, the same state `teachbus state` would show: the learned actions, the objects
seen, the references resolved. `Status` follows the records and says in words what the
robot is doing ("passing you the plate"), naming things as the robot's replies do
(`engine.goals.phrases`, `engine.wording.generate`).
"""

from __future__ import annotations

import threading
from typing import Iterable

from engine.goals import phrases
from engine.journal import Entry
from engine.settings import Settings
from engine.wording import generate
from schemas import events, inputs
from schemas.terms import Predicate, Term


class LiveSession:
    """The records seen so far and their fold; thread-safe."""

    def __init__(self, settings: Settings = Settings(), person: str = "human") -> None:
        from engine import subsystems

        self._registry = subsystems.build(settings)
        self._lock = threading.Lock()
        self.state = self._registry.initial()
        self.entries: list[Entry] = []
        self.person = person  # the agent at the keyboard: "you"

    @property
    def last_seq(self) -> int:
        return self.entries[-1].seq if self.entries else 0

    def add(self, entries: Iterable[Entry]) -> None:
        entries = [e for e in entries if e.seq > self.last_seq]
        with self._lock:
            self.entries.extend(entries)
            self.state = self._registry.fold(self.state, ((e.seq, e.time_ns, e.record) for e in entries))

    def snapshot(self) -> tuple[list[Entry], dict]:
        with self._lock:
            return list(self.entries), self.state

    def learned_actions(self) -> list[str]:
        return sorted(self.state.goals.scripts)

    def objects(self) -> dict[str, inputs.ObjectPercept]:
        return dict(self.state.world.objects)

    def agents(self) -> dict[str, inputs.AgentPercept]:
        return dict(self.state.world.agents)

    def grounded(self, name: str) -> str:
        """The object a reference id ("object_1") was resolved to, or the name itself."""
        from engine import language

        found = language.groundings(self.state.language).get(name)
        return found or self.state.goals.groundings.get(name, name)

    def describe(self, name: str) -> str:
        """An id as the robot would say it to the person: 'you', 'me', 'Ada', 'the blue cup'."""
        name = self.grounded(name)
        if name == self.person:
            return "you"
        if name == "self":
            return "me"
        agent = self.agents().get(name)
        if agent is not None:
            return agent.name or name
        obj = self.objects().get(name)
        if obj is not None:
            return "the " + object_words(obj)
        return name


def object_words(obj: inputs.ObjectPercept) -> str:
    """'blue cup', 'knife' (no colour said twice, no underscores)."""
    kind = obj.type.replace("_", " ")
    colour = obj.colour if obj.colour and obj.colour not in kind.split() else ""
    return f"{colour} {kind}".strip()


def doing_words(live: LiveSession, actor: str, name: str, args: Iterable[str]) -> str:
    """What an actor is doing: 'passing you the plate'; another agent's step is waited for."""
    args = list(args)
    if actor in ("self", "") or live.describe(actor) == "me":
        return phrases.gerund_phrase(live.describe, name, args)
    return f"waiting for {live.describe(actor)} to {phrases.verb_phrase(live.describe, name, args)}"


def condition_words(live: LiveSession, term: Term) -> str:
    """touching(human,plate) -> 'you touching the plate'; not(holding(self,x)) -> 'no longer me holding the x'."""
    if not isinstance(term, Predicate):
        return str(term)
    if term.name == "not" and len(term.args) == 1:
        return "no longer " + condition_words(live, term.args[0])
    args = [str(a) for a in term.args]
    if not args:
        return term.name
    return " ".join([live.describe(args[0]), term.name] + [live.describe(a) for a in args[1:]])


class Status:
    """Follows the engine's records and says what the robot is doing, in words; thread-safe."""

    def __init__(self, live: LiveSession) -> None:
        self.live = live
        self._lock = threading.Lock()
        self.executing: dict[int, tuple[str, str, tuple[str, ...]]] = {}  # request id -> (actor, name, args)
        self.waiting: dict[int, Term] = {}  # request id -> condition awaited
        self.learning: list[str] = []  # open learning states, outermost first
        self.performing: dict[int, tuple[str, str, tuple[str, ...]]] = {}  # goal id -> learned action performed
        self.notes: list[str] = []  # things worth printing once (failures, learned actions)

    def update(self, records: Iterable) -> None:
        with self._lock:
            for r in records:
                self._one(r)

    def _one(self, r) -> None:
        if isinstance(r, events.ActionSelected) and r.script:
            actor, *args = r.action.values()
            self.performing.setdefault(r.goal_id, (actor, r.action.name, tuple(args)))
        elif isinstance(r, (events.GoalSucceeded, events.GoalFailed)):  # a failure's reason is what the robot says
            self.performing.pop(r.goal_id, None)
        elif isinstance(r, events.ActionRequested):
            self.executing[r.request_id] = (r.actor, r.name, tuple(r.args))
        elif isinstance(r, events.ObservationRequested) and r.mode == "until":
            self.waiting[r.request_id] = r.predicate
        elif isinstance(r, (events.ObservationCancelled, events.ActionCancelled)):
            self.executing.pop(r.request_id, None)
            self.waiting.pop(r.request_id, None)
        elif isinstance(r, inputs.Input) and isinstance(r.body, inputs.ActionResult):
            self.executing.pop(r.body.request_id, None)
        elif isinstance(r, inputs.Input) and isinstance(r.body, inputs.ObservationResult):
            self.waiting.pop(r.body.request_id, None)
        elif isinstance(r, events.LearningStarted):
            self.learning.append(r.name)
        elif isinstance(r, events.ActionLearned):
            if r.name in self.learning:
                self.learning.remove(r.name)
            self.notes.append(f"(learned how to {phrases.verb(r.name)}: the action {r.name})")
        elif isinstance(r, events.LearningAbandoned):
            if r.name in self.learning:
                self.learning.remove(r.name)
            self.notes.append(f"(stopped learning how to {phrases.verb(r.name)}: {r.reason})")
        elif isinstance(r, events.InputRejected):
            self.notes.append(f"(rejected from {r.source}: {r.reason})")

    def take_notes(self) -> list[str]:
        with self._lock:
            notes, self.notes = self.notes, []
            return notes

    def line(self) -> str:
        with self._lock:
            parts = [doing_words(self.live, *self.performing[k]) for k in sorted(self.performing)]
            parts += [doing_words(self.live, *self.executing[k]) for k in sorted(self.executing)]
            parts += ["waiting to see " + condition_words(self.live, self.waiting[k]) for k in sorted(self.waiting)]
            if self.learning:
                inside = "".join(f" (while learning how to {generate.verb(n)})" for n in reversed(self.learning[:-1]))
                parts.append(f"learning how to {generate.verb(self.learning[-1])}{inside}")
            return "; ".join(dict.fromkeys(parts)) or "idle"
