"""Bad input: 10,000+ generated payloads on every `in/**` key, then a correct session.

Most go through `Engine.accept` directly (fast); a few thousand more through a real
`teachbus engine --open` process over Zenoh (trusting, so they may go on any key). Every payload is answered by an `InputRejected` that
names the reason, or (a well-formed utterance about an object nobody knows, or in another
script) by something the robot says; the engine never raises; the journal stays valid and
replays identically; and the handover session run afterwards on the same engine says and
learns exactly what it does on a fresh engine.
"""

from __future__ import annotations

import random
from collections import Counter

from hypothesis import given, settings
from hypothesis import strategies as st

from adapters import bus as buses
from engine import access, app
from engine.cli import session
from engine.journal import MemoryJournal
from engine.settings import Settings
from engine.shell import EngineShell
from replay.check import check
from replay.reader import read_journal
from schemas import events
from tests.reliability import payloads
from tests.reliability.helpers import Journaled, env, handover_lines, learned, spoken, stop

DIRECT = 10_000
OVER_ZENOH = 2_500
SETTINGS = Settings()


def fuzzed_engine():
    engine = app.fresh_engine(SETTINGS, MemoryJournal())
    engine.source_policy = access.DEFAULT_POLICY  # as `teachbus engine` has it
    return engine


def answer_ok(outcome, expect: str) -> str | None:
    """None when the outcome answers the payload as expected, else what is wrong."""
    records = [e.record for e in outcome.entries]
    rejections = [r for r in records if isinstance(r, events.InputRejected)]
    if expect == "rejected":
        if not rejections or not all(r.reason for r in rejections):
            return f"not rejected with a reason: {[type(r).__name__ for r in records]}"
        if outcome.ack is not None and outcome.ack.accepted:
            return "rejected, yet acknowledged as accepted"
        return None
    said = [r for r in records if isinstance(r, events.Said)]
    if not said and not rejections:
        return f"no reply: {[type(r).__name__ for r in records]}"
    return None


def run_session_on(engine) -> tuple[list[str], tuple[str, ...]]:
    """The handover session (tabletop) on `engine`, over an in-process bus with the real shell."""
    hub = buses.LocalHub()
    EngineShell(engine, buses.LocalBus(hub)).start(synchronous=True)
    result = session._drive(buses.LocalBus(hub), SETTINGS, "handover", handover_lines(), None, 0, physics=False)
    assert result.completed, result.problem
    return result.transcript, app.learned_scripts(engine.state)


def test_ten_thousand_bad_payloads_then_a_session_behaves_as_on_a_fresh_engine():
    engine = fuzzed_engine()
    rng = random.Random(2026)
    problems: list[str] = []
    categories: Counter[str] = Counter()
    for n, (key, payload, expect) in enumerate(payloads.generate(rng, DIRECT, SETTINGS.limits.max_input_bytes)):
        outcome = engine.accept(key, payload)  # must never raise
        categories[expect] += 1
        wrong = answer_ok(outcome, expect)
        if wrong is not None:
            problems.append(f"#{n} on {key}: {payload[:80]!r}: {wrong}")
    assert not problems, "\n".join(problems[:20])
    assert categories["replied"] > 500 and categories["rejected"] > 8000
    entries = engine.journal.entries
    assert check(entries, app.settings_metadata(SETTINGS)).divergence is None
    rejections = [e.record for e in entries if isinstance(e.record, events.InputRejected)]
    assert len(rejections) >= categories["rejected"]
    assert engine.registry.idle(engine.state), "the bad input left a goal running"
    # the session afterwards: the same words, the same learned actions, as on a fresh engine
    after = run_session_on(engine)
    fresh = run_session_on(fuzzed_engine())
    assert after == fresh


@settings(max_examples=200, deadline=None)
@given(kind=st.sampled_from(payloads.KINDS + payloads.WEIRD_KEYS), payload=st.binary(max_size=4096))
def test_arbitrary_bytes_are_rejected_before_anything_is_applied(kind, payload):
    engine = fuzzed_engine()
    outcome = engine.accept(payloads.key(kind), payload)
    assert answer_ok(outcome, "rejected") is None
    assert not any(e.is_input for e in outcome.entries)


def test_a_message_over_the_size_limit_is_rejected_before_decoding():
    small = Settings(limits=msgspec_replace(SETTINGS.limits, max_input_bytes=1000))
    engine = app.fresh_engine(small, MemoryJournal())
    good = payloads._json(payloads.envelope("teacher", 1, {"kind": "utterance", "speaker": "human", "text": "a" * 2000}))
    outcome = engine.accept(payloads.key("utterance"), good)
    rejection = outcome.entries[0].record
    assert "over the limit of 1000" in rejection.reason and rejection.source == "teacher"
    # nested far too deeply to decode: the size answers first, so nothing tried to decode it
    deep = b'{"source":"teacher","x":' + b"[" * 5000 + b"]" * 5000 + b"}"
    rejection = engine.accept(payloads.key("utterance"), deep).entries[0].record
    assert "over the limit of 1000" in rejection.reason


def msgspec_replace(struct, **changes):
    import msgspec

    return msgspec.structs.replace(struct, **changes)


def test_bad_payloads_over_zenoh_then_a_session(tmp_path):
    """A few thousand through a real engine process: it stays up, rejects each, and the
    handover session then runs as on a fresh engine; the journal is valid and replays."""
    lines = handover_lines()
    reference = session.run_local("handover", lines, tmp_path / "reference", SETTINGS, physics=False)
    ref = read_journal(reference.log)
    endpoint = session.free_endpoint()
    log = tmp_path / "journal"
    engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", env=env(), open_bus=True)
    sent = list(payloads.generate(random.Random(7), OVER_ZENOH, SETTINGS.limits.max_input_bytes))
    try:
        with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
            journaled = Journaled(bus)
            assert session.wait_for_engine(bus, SETTINGS.session)
            import zenoh

            answered = lambda ms: sum(1 for m in ms if m["record"].get("kind") == "input_rejected"
                                      or m["record"].get("body", {}).get("kind") == "utterance")
            refused = 0
            for start in range(0, len(sent), 50):  # in chunks, each answered before the next
                for key, payload, _ in sent[start:start + 50]:
                    try:
                        bus.session.put(key, payload, congestion_control=zenoh.CongestionControl.BLOCK)
                    except zenoh.ZError as err:  # Zenoh itself refuses keys like 'in/' or 'in/tick/**'
                        assert "Key Expr" in str(err)
                        refused += 1
                due = min(start + 50, len(sent)) - refused
                assert journaled.wait_for(lambda ms: answered(ms) >= due), (due, answered(journaled.records))
            assert refused < len(sent) // 10
            result = session._drive(bus, SETTINGS, "handover", lines, None, 0, physics=False)
    finally:
        stop(engine)
    assert engine.returncode == 0
    assert result.completed, result.problem
    read = read_journal(log)
    assert read.damage == []
    assert check(read.entries, read.metadata).divergence is None
    session_part = [e for e in read.entries if e.seq > next(e.seq for e in read.entries if e.is_input and e.record.source == "sim")]
    assert spoken(session_part) == spoken(ref.entries)
    assert learned(read.entries, read.metadata) == learned(ref.entries, ref.metadata)
