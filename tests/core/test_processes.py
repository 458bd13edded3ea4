"""The engine and the adapters in separate processes, over Zenoh on loopback, deterministically."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from replay.reader import read_journal

HANDOVER = "adapters/sessions/handover.txt"
EPOCH = re.compile(rb',"epoch":\d+')


def teachbus(*args: str, **kw) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "engine.cli.main", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, stdin=subprocess.DEVNULL, **kw)


def decided(log: Path) -> list[bytes]:
    """The journal's records, the adapters' epochs left out: each adapter picks its own id space
    at random when it starts (`inputs.Input.epoch`), so that is all two runs may differ in."""
    return [EPOCH.sub(b"", e.data) if e.is_input else e.data for e in read_journal(log).entries]


def finish(proc: subprocess.Popen, timeout_s: float = 400) -> dict:
    out, err = proc.communicate(timeout=timeout_s)
    assert proc.returncode == 0, err[-3000:]
    return json.loads(out.strip().splitlines()[-1])


def test_a_session_over_zenoh_with_the_engine_in_its_own_process_equals_one_in_process(tmp_path):
    over_zenoh = teachbus("run", "--scene", "handover", "--script", HANDOVER, "--world", "tabletop",
                          "--log", str(tmp_path / "zenoh"), "--json")
    in_process = teachbus("run", "--scene", "handover", "--script", HANDOVER, "--world", "tabletop",
                          "--log", str(tmp_path / "local"), "--local", "--json")
    a, b = finish(over_zenoh), finish(in_process)
    assert a["completed"] and b["completed"]
    assert a["transcript"] == b["transcript"]
    assert decided(tmp_path / "zenoh") == decided(tmp_path / "local")  # the network changed nothing
    check = teachbus("replay", str(tmp_path / "zenoh"), "--check", "--json")
    out, _ = check.communicate(timeout=120)
    assert check.returncode == 0 and json.loads(out)["check"] == "identical"


@pytest.mark.slow
def test_the_physical_handover_gives_the_same_journal_in_two_processes(tmp_path):
    runs = [teachbus("run", "--scene", "handover", "--script", HANDOVER, "--log", str(tmp_path / f"run{i}"), "--local", "--json")
            for i in range(2)]
    results = [finish(p) for p in runs]
    assert all(r["completed"] for r in results)
    first, second = decided(tmp_path / "run0"), decided(tmp_path / "run1")
    assert len(first) > 500 and first == second
    for i in range(2):
        check = teachbus("replay", str(tmp_path / f"run{i}"), "--check")
        check.communicate(timeout=120)
        assert check.returncode == 0


def test_the_engine_builds_what_a_first_utterance_needs_before_it_declares_itself_alive():
    """`teachbus engine` rehearses an utterance on a throwaway engine before its liveliness token:
    the lexicon is built then (on a loaded machine the first utterance waited for it past the
    adapter's 12 s), and the rehearsal journals nothing anywhere else."""
    from engine.cli import session
    from engine.nlu import lexicon
    from engine.settings import Settings

    lexicon.load.cache_clear()
    session.rehearse_an_utterance(Settings())
    assert lexicon.load.cache_info().currsize == 1
    source = Path(session.__file__).read_text()
    serve = source[source.index("def serve_engine("):source.index("def rehearse_an_utterance(")]
    assert serve.index("rehearse_an_utterance(settings)") < serve.index("shell.start()")
