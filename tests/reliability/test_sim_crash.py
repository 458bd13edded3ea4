"""The simulation adapter, a process of its own, dies mid-action (or while observing); a
restarted one carries on.

`python -m engine.cli.sim` (= `teachbus sim`) runs the tabletop world and a one-line script
against a `teachbus engine` subprocess. The first run SIGKILLs itself right after starting
the robot's first requested action: its liveliness token disappears, the engine records
`adapter_left`, and the running goal fails on that input itself (nothing ticks without the
sim, so no simulated timeout could fire), with the reason, which the robot says; requests
still waiting on the sim are cancelled. A second sim process advertises again and the same
request then succeeds.
"""

from __future__ import annotations

import subprocess

import pytest

from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import events, inputs
from tests.reliability.helpers import Journaled, engine_bus, env, python, stop

SIM_TIMEOUT_S = 60


def sim_process(endpoint: str, script, *extra: str) -> subprocess.Popen:
    cmd = [python(), "-m", "engine.cli.sim", "--scene", "handover", "--script", str(script), "--connect", endpoint,
           "--tabletop", *extra]
    return subprocess.Popen(cmd, env=env(), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def kind(m: dict) -> str:
    record = m["record"]
    return record.get("kind") or record.get("body", {}).get("kind", "")


@pytest.mark.parametrize("crash, cancelled, requested_type", [
    ("--crash-at-request", events.ActionCancelled, events.ActionRequested),  # mid-action
    ("--crash-at-observation", events.ObservationCancelled, events.ObservationRequested),  # an observer waiting
])
def test_sim_killed_mid_action_fails_the_goal_and_a_restarted_sim_works(tmp_path, crash, cancelled, requested_type):
    script = tmp_path / "grasp.txt"
    script.write_text("human: Grasp the knife.\n")
    settings = Settings()
    endpoint = session.free_endpoint()
    log = tmp_path / "journal"
    engine = session.spawn_engine(settings, log, endpoint, "handover", env=env())
    try:
        with engine_bus(endpoint) as bus:
            journaled = Journaled(bus)
            assert session.wait_for_engine(bus, settings.session)
            first = sim_process(endpoint, script, crash, "1")
            out, err = first.communicate(timeout=SIM_TIMEOUT_S)
            assert first.returncode == -9, (first.returncode, out, err)
            assert "crashing on purpose" in err

            # the goal fails on the adapter_left input, and the robot says why
            assert journaled.wait_for(lambda ms: any(kind(m) == "goal_failed" for m in ms)), journaled.kinds()
            second = sim_process(endpoint, script)
            out2, err2 = second.communicate(timeout=SIM_TIMEOUT_S)
            assert second.returncode == 0, (out2, err2)
            assert journaled.wait_for(lambda ms: sum(kind(m) == "goal_succeeded" for m in ms) >= 1)
    finally:
        stop(engine)

    read = read_journal(log)
    entries = read.entries
    assert check(entries, read.metadata).divergence is None
    left = [e for e in entries if e.is_input and isinstance(e.record.body, inputs.AdapterLeft) and e.record.body.adapter == "sim"]
    assert left, "the engine did not record that the sim left"
    left_seq = left[0].seq
    failed = [e for e in entries if isinstance(e.record, events.GoalFailed)]
    assert len(failed) == 1 and failed[0].record.code == "adapter_gone"
    # it failed on the adapter_left input itself: within no further simulated time
    assert failed[0].time_ns == left[0].time_ns and failed[0].seq > left_seq
    assert all(e.seq > left_seq for e in failed)
    requested = [e.record for e in entries if isinstance(e.record, requested_type) and e.seq < left_seq]
    answered = {e.record.body.request_id for e in entries if e.is_input and e.seq < left_seq
                and isinstance(e.record.body, (inputs.ActionResult, inputs.ObservationResult))}
    assert requested and requested[-1].request_id not in answered, "the request was not under way when the sim died"
    # what was under way is cancelled, on the same input
    assert [e.record.request_id for e in entries if isinstance(e.record, cancelled) and e.record.cause == left_seq] \
        == [requested[-1].request_id]
    said = [e.record.text for e in entries if isinstance(e.record, events.Said) and e.seq > left_seq]
    print("robot said:", said)
    assert any(failed[0].record.reason in text or text in failed[0].record.reason for text in said)
    # nothing keeps waiting on the dead sim: every request made of it before is answered or cancelled
    open_requests = session.outstanding_requests([e for e in entries if e.seq <= left_seq + 50 and e.seq < next(
        e.seq for e in entries if e.is_input and isinstance(e.record.body, inputs.Capabilities) and e.seq > left_seq)])
    assert open_requests == [], [e.record for e in open_requests]
    # the second sim advertised again and its goal succeeded
    joined = [e for e in entries if isinstance(e.record, events.AdapterJoined) and e.record.adapter == "sim"]
    assert len(joined) == 2 and joined[1].seq > left_seq
    assert any(isinstance(e.record, events.GoalSucceeded) and e.seq > joined[1].seq for e in entries)
