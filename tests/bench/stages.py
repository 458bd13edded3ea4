"""Where an utterance's time goes inside the engine's process, for the streaming latency figure.

`UtteranceStages(shell, bus, session)` wraps one running shell's own attributes (its `process`,
its engine's `accept_batch`, its journal's `flush`, its bus's `put`) and listens on the inputs
with a callback of its own, so for each utterance (told apart by its bytes, which carry its
source and id) it knows when it reached the engine's process, when the engine thread took it,
when its decisions were made, when the journal was on stable storage, and when the first action
request went out. Only the bench uses it; the shell itself reads no clock.
"""

from __future__ import annotations

import time

from schemas import keys

MARKS = ("arrived", "taken", "decided", "durable", "request")
STAGES = tuple(f"{a}_to_{b}" for a, b in zip(MARKS, MARKS[1:]))


class UtteranceStages:
    def __init__(self, shell, bus, session: str) -> None:
        self._marks: dict[bytes, dict[str, float]] = {}  # an utterance's bytes -> its marks
        self._current: dict[str, float] | None = None  # the marks of the utterance being processed
        self._utterances = keys.input_key(session, "utterance") + "/"  # then the source's name
        self._wrap(shell, bus, keys.out_key(session, "sim", "action"))
        bus.subscribe(self._utterances + "*", self._on_input)

    def _wrap(self, shell, bus, request_key: str) -> None:
        process, accept_batch = shell.process, shell.engine.accept_batch
        flush, put = shell.engine.journal.flush, bus.put
        clock = time.perf_counter

        def timed_process(batch):
            batch = list(batch)
            said = [p for k, p in batch if isinstance(k, str) and k.startswith(self._utterances)]
            self._current = self._marks.setdefault(said[0], {}) if said else None
            if self._current is not None:
                self._current["taken"] = clock()
            try:
                return process(batch)
            finally:
                self._current = None

        def timed_accept_batch(run):
            result = accept_batch(run)
            self._mark("decided", clock())
            return result

        def timed_flush():
            flush()
            self._mark("durable", clock())

        def timed_put(key, payload):
            put(key, payload)
            if key == request_key:
                self._mark("request", clock())

        shell.process, shell.engine.accept_batch = timed_process, timed_accept_batch
        shell.engine.journal.flush, bus.put = timed_flush, timed_put

    def _mark(self, name: str, at: float) -> None:
        if self._current is not None:
            self._current.setdefault(name, at)  # the first: the first request, the batch's decisions

    def _on_input(self, key: str, payload: bytes) -> None:
        self._marks.setdefault(payload, {}).setdefault("arrived", time.perf_counter())

    def spans_ms(self) -> dict[str, list[float]]:
        """Each stage's durations, sorted, over the utterances every mark was taken for."""
        complete = [m for m in self._marks.values() if len(m) == len(MARKS)]
        return {stage: sorted((m[b] - m[a]) * 1000 for m in complete) for stage, a, b in zip(STAGES, MARKS, MARKS[1:])}
