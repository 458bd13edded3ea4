"""What every simulated world does on the bus: run in lockstep with the engine, as its clock.

Each control period a `LockstepAdapter` steps its world, reports the actions that finished and
the observations it can answer, sends its percepts, sends a tick and waits for its ack, and
only then takes the requests that arrived (DESIGN.md, rule 4). Everything the engine decided up
to that tick was published before the ack, on the subscription the ack came by, so it has all
arrived: the journal's order never depends on the network. A subclass says what its world
offers (`capabilities`), what it sees (`percepts`) and, where a predicate needs more than the
world's own observer, how it holds (`_holds`).
"""

from __future__ import annotations

import threading
from typing import NamedTuple

from adapters.client import AdapterClient
from schemas import codec, events, inputs
from schemas.terms import Predicate


class Watch(NamedTuple):
    """An observation the engine asked for: answered now, when it holds, or when it stops holding."""

    request_id: int
    predicate: Predicate  # without the negation
    negated: bool
    mode: str  # now | until | while
    deadline_ns: int
    reference: tuple[float, float, float] | None = None  # where a displacement counts from


class LockstepAdapter:
    """A world on the bus; all traffic goes through `client`, requests addressed to `name`."""

    name = "sim"

    def __init__(self, world, client: AdapterClient, steps_per_period: int) -> None:
        self.world = world
        self.client = client
        self.steps_per_period = steps_per_period
        self._lock = threading.Lock()
        self._requests: list[bytes] = []
        self._running: dict[int, int] = {}  # world handle -> request id
        self._watches: dict[int, Watch] = {}

    # --- what a world says about itself --------------------------------------------------
    def capabilities(self) -> inputs.Capabilities:
        raise NotImplementedError

    def percepts(self) -> inputs.Percepts:
        raise NotImplementedError

    def _holds(self, w: Watch) -> bool:
        return bool(self.world.observe(w.predicate.name, [str(a) for a in w.predicate.args])) != w.negated

    def _reference(self, predicate: Predicate, mode: str) -> tuple[float, float, float] | None:
        """Where a displacement predicate counts from; None for the others."""
        return None

    def _after_reports(self) -> None:
        """Called each period once the reports are made, before they are sent."""

    # --- bus -----------------------------------------------------------------------------
    def start(self) -> None:
        for kind in ("action", "observe", "cancel"):
            self.client.on(kind, self._queue)
        self.client.send_and_wait(self.capabilities(), time_ns=self.world.time_ns)

    def _queue(self, payload: bytes) -> None:
        with self._lock:
            self._requests.append(payload)

    # --- one control period --------------------------------------------------------------
    def period(self) -> inputs.Ack:
        """Step, report, tick; then take the requests that came before the tick's ack."""
        self.world.step(self.steps_per_period)
        now = self.world.time_ns
        reports = self._finished_actions() + self._answered_watches(now)
        self._after_reports()
        for body in reports:
            self.client.send(body, time_ns=now)
        self.client.send(self.percepts(), time_ns=now)
        ack = self.client.send_and_wait(inputs.Tick(), time_ns=now)
        self.apply_requests()
        return ack

    def apply_requests(self) -> None:
        """Take the requests that arrived, in order: start actions, register observers (with the
        poses they count from), drop what was cancelled."""
        with self._lock:
            requests, self._requests = self._requests, []
        for payload in requests:
            try:
                event = codec.decode_event(payload)
            except Exception:  # noqa: BLE001 - an effect we cannot read is dropped, the engine times out
                continue
            if isinstance(event, events.ActionRequested) and event.adapter == self.name:
                if event.request_id not in self._running.values():  # a resumed engine may ask again
                    self._start_action(event)
            elif isinstance(event, events.ObservationRequested) and event.adapter == self.name:
                self._watch(event)
            elif isinstance(event, events.ObservationCancelled):
                self._watches.pop(event.request_id, None)
            elif isinstance(event, events.ActionCancelled):
                for handle, rid in sorted(self._running.items()):
                    if rid == event.request_id:
                        self.world.cancel(handle)
                        del self._running[handle]

    def settled(self) -> bool:
        """No observation is about to be answered: every request that arrived is registered and
        none of the waiting observers already holds. A script's next line waits for this, so the
        engine sees the effects of one line before the next one changes the world again."""
        self.apply_requests()
        return all(w.mode == "while" or not self._holds(w) for w in self._watches.values())

    def start_body_action(self, actor: str, primitive: str, args: tuple[str, ...]) -> int:
        """An agent's body acts (a script's '@human ...' line); returns the world's handle."""
        return self.world.start(actor, primitive, list(args))

    def _start_action(self, request: events.ActionRequested) -> None:
        handle = self.world.start(request.actor, request.name, list(request.args))
        self._running[handle] = request.request_id

    def _finished_actions(self) -> list[inputs.Body]:
        out: list[inputs.Body] = []
        for handle in sorted(self._running):
            result = self.world.result(handle)
            if result is not None:
                out.append(inputs.ActionResult(request_id=self._running.pop(handle), ok=result.ok, reason=result.reason))
        return out

    # --- observers -----------------------------------------------------------------------
    def _watch(self, request: events.ObservationRequested) -> None:
        term = request.predicate
        negated = isinstance(term, Predicate) and term.name == "not" and term.arity == 1
        inner = term.args[0] if negated else term
        if not isinstance(inner, Predicate):
            self.client.send(inputs.ObservationResult(request_id=request.request_id, holds=False), time_ns=self.world.time_ns)
            return
        self._watches[request.request_id] = Watch(request.request_id, inner, negated, request.mode, request.deadline_ns,
                                                  self._reference(inner, request.mode))

    def _answered_watches(self, now: int) -> list[inputs.Body]:
        out: list[inputs.Body] = []
        for rid in sorted(self._watches):
            w = self._watches[rid]
            holds = self._holds(w)
            answer: bool | None = None
            if w.mode == "now":
                answer = holds
            elif w.mode == "until":
                answer = True if holds else (False if w.deadline_ns and now >= w.deadline_ns else None)
            elif w.mode == "while" and not holds:
                answer = False
            if answer is not None:
                del self._watches[rid]
                out.append(inputs.ObservationResult(request_id=rid, holds=answer))
        return out
