"""Where an utterance's time goes inside the engine's process, for the streaming latency figure.

`UtteranceStages(shell, bus)` wraps one running shell's own attributes (its `process`, its
engine's `accept_batch`, its journal's `flush`, its bus's `put`) and listens on the inputs
with a callback of its own, so for each batch that holds an utterance it knows when the
utterance reached the engine's process, when the engine thread took it, when its decisions
were made, when the journal was on stable storage, and when the first action request went
out. Only the bench uses it; the shell itself reads no clock.
"""

from __future__ import annotations

import time

from schemas import keys

STAGES = ("arrived_to_taken", "taken_to_decided", "decided_to_durable", "durable_to_request")


def _is_utterance(key: str) -> bool:
    """An utterance's input key: `.../in/utterance/<source>` (see `keys.source_input_key`)."""
    return "/in/utterance/" in key


class UtteranceStages:
    def __init__(self, shell, bus, session: str) -> None:
        self._marks: dict[str, list[float]] = {name: [] for name in
                                               ("arrived", "taken", "decided", "durable", "request")}
        self._in_utterance_batch = False
        self._wrap(shell, bus)
        bus.subscribe(keys.input_key(session, "**"), self._on_input)

    def _wrap(self, shell, bus) -> None:
        process, accept_batch = shell.process, shell.engine.accept_batch
        flush, put = shell.engine.journal.flush, bus.put
        clock, marks = time.perf_counter, self._marks

        def timed_process(batch):
            batch = list(batch)
            self._in_utterance_batch = any(isinstance(k, str) and _is_utterance(k) for k, _ in batch)
            if self._in_utterance_batch:
                marks["taken"].append(clock())
            try:
                return process(batch)
            finally:
                self._in_utterance_batch = False

        def timed_accept_batch(run):
            result = accept_batch(run)
            if self._in_utterance_batch:
                marks["decided"].append(clock())
            return result

        def timed_flush():
            flush()
            if self._in_utterance_batch:
                marks["durable"].append(clock())

        def timed_put(key, payload):
            put(key, payload)
            if self._in_utterance_batch and key.endswith("/action") and len(marks["request"]) < len(marks["taken"]):
                marks["request"].append(clock())

        shell.process, shell.engine.accept_batch = timed_process, timed_accept_batch
        shell.engine.journal.flush, bus.put = timed_flush, timed_put

    def _on_input(self, key: str, payload: bytes) -> None:
        if _is_utterance(key):
            self._marks["arrived"].append(time.perf_counter())

    def medians_ms(self) -> dict[str, float | None]:
        """The median of each stage over the utterances every mark was taken for."""
        marks = self._marks
        n = min(len(v) for v in marks.values())
        names = ("arrived", "taken", "decided", "durable", "request")
        medians: dict[str, float | None] = {}
        for stage, (a, b) in zip(STAGES, zip(names, names[1:])):
            spans = sorted((marks[b][i] - marks[a][i]) * 1000 for i in range(n))
            medians[stage] = round(spans[n // 2], 3) if n else None
        return medians
