"""The engine SIGKILLed at 20 points of the handover session; resumed, it continues the journal.

The engine runs as `teachbus engine` in a subprocess (tabletop world in this process, over
Zenoh). A watcher follows the journal on `events` and, each time it passes the next of 20
seeded random sequence numbers, kills the engine with SIGKILL and starts it again with
`--resume` on the same segment directory. The adapters wait for the restarted engine and
resend what it did not acknowledge. Afterwards: every acknowledged input is in the journal
exactly once, the journal replays identically, the resumed engine's learned actions equal
the fold of the journal, and the session ends with the actions a crash-free run learns. Every
engine started again takes the session's keys it finds, so the adapters, which check its
certificate, reach it again.
"""

from __future__ import annotations

import json
import random
import signal
import subprocess
import threading
import time

from engine import session_keys
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import codec, events, inputs, keys
from tests.reliability.helpers import Journaled, engine_bus, env, goals, spoken, handover_lines, learned, stop

KILLS = 20


class Killer:
    """Kills the engine when the journal passes each chosen point, and starts it again."""

    def __init__(self, settings, log, endpoint, points, journaled: Journaled) -> None:
        self.settings, self.log, self.endpoint = settings, log, endpoint
        self.points = list(points)
        self.journaled = journaled
        self.kills: list[int] = []
        self.proc = self._spawn(resume=False)
        self.done = threading.Event()
        self.error: BaseException | None = None
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _spawn(self, resume: bool) -> subprocess.Popen:
        n = len(self.kills)
        with open(self.log.parent / f"engine-{n:02d}.stderr", "w") as err:  # what each engine said, for a failing run
            return session.spawn_engine(self.settings, self.log, self.endpoint, "handover", resume=resume,
                                        env=env(), stderr=err)

    def _run(self) -> None:
        try:
            for point in self.points:
                point = max(point, self.kills[-1] + 1 if self.kills else 0)  # each kill at a new point
                if not self.journaled.wait_for(lambda _: self.journaled.high >= point or self.done.is_set(), 120):
                    raise AssertionError(f"the journal never reached {point}")
                if self.done.is_set():
                    return
                self.proc.send_signal(signal.SIGKILL)
                self.proc.wait(10)
                self.kills.append(self.journaled.high)
                self.proc = self._spawn(resume=True)
        except BaseException as err:  # noqa: BLE001 - reported by the test
            self.error = err


def test_engine_killed_at_twenty_points_resumes_and_finishes_the_session(tmp_path):
    lines = handover_lines()
    settings = Settings()
    reference = session.run_local("handover", lines, tmp_path / "reference", settings, physics=False)
    assert reference.result.completed, reference.result.problem
    ref = read_journal(reference.log)
    last_seq = ref.entries[-1].seq
    points = sorted(random.Random(8).sample(range(3, last_seq - 40), KILLS))  # all before the session's end

    log = tmp_path / "crashed"
    endpoint = session.free_endpoint()
    acked: list[tuple[str, int]] = []
    started = time.monotonic()
    session_keys.ensure(settings.session)  # made before any engine, as `teachbus run` does: every restart finds them
    with engine_bus(endpoint, extra={"connect/retry": '{"period_init_ms": 100, "period_max_ms": 200, "period_increase_factor": 1.5}'}) as bus:
        journaled = Journaled(bus)

        def on_ack(key: str, payload: bytes) -> None:
            for ack in inputs.each_ack(codec.decode_acks(payload)):
                if ack.accepted and ack.seq > 0:
                    acked.append((ack.source, ack.input_id))

        for source in ("sim", "teacher"):  # the script's identity reads what is addressed to its sources
            bus.subscribe(keys.ack_key("default", source), on_ack)
        killer = Killer(settings, log, endpoint, points, journaled)
        try:
            assert session.wait_for_engine(bus, settings.session)
            killer.thread.start()
            result = session._drive(bus, settings, "handover", lines, None, 0, physics=False, engine_wait_s=60)
            killer.done.set()
            killer.thread.join(30)
            assert killer.error is None, killer.error
            assert session.wait_for_engine(bus, settings.session)  # the last restart is up
            answer = bus.query(keys.knowledge_key(settings.session), 10.0)
        finally:
            killer.done.set()
            stop(killer.proc)
    elapsed = time.monotonic() - started
    print(f"{len(killer.kills)} kills at journal positions {killer.kills}; {elapsed:.1f} s")
    completed = sum("completed the cascade" in p.read_text() for p in tmp_path.glob("engine-*.stderr"))
    print(f"{completed} restarts completed a cascade the kill had cut short")

    assert result.completed, result.problem
    assert len(killer.kills) == KILLS and len(set(killer.kills)) == KILLS
    read = read_journal(log)
    assert len(list(log.glob("segment-*.mcap"))) == KILLS + 1
    inputs_journaled = [(e.record.source, e.record.input_id) for e in read.entries if e.is_input]
    assert len(inputs_journaled) == len(set(inputs_journaled)), "an input was applied twice"
    assert set(acked) <= set(inputs_journaled), "an acknowledged input is missing from the journal"
    assert [e.seq for e in read.entries] == list(range(1, len(read.entries) + 1))
    # resending in id order never made an input arrive out of order (nor anything else rejected)
    assert not [e.record.reason for e in read.entries if isinstance(e.record, events.InputRejected)]
    assert check(read.entries, read.metadata).divergence is None
    # the live engine's projections equal a full replay of the journal
    assert answer and json.loads(answer[0])["scripts"] == list(learned(read.entries, read.metadata))
    # and the session learned what a crash-free run learns, deciding the same events
    assert learned(read.entries, read.metadata) == learned(ref.entries, ref.metadata)
    # (sequence numbers, and the ids made from them, shift with the network's order of inputs)
    assert spoken(read.entries) == spoken(ref.entries)
    assert goals(read.entries) == goals(ref.entries)
