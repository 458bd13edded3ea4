"""Several hosts: the engine and the simulation in two network namespaces joined by a veth pair.

Each namespace is a host of its own (its own interfaces, addresses 10.231.x.1/2, routes,
loopback); the engine listens on its veth address in one, `teachbus sim` runs the tabletop
world and the handover script in the other and connects across. Where namespaces cannot be
made (not root, no CAP_NET_ADMIN, no `ip`), the test is skipped with the reason, and the
reason is also issued as a warning so it shows in every summary.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import warnings

import pytest

from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from tests.reliability.helpers import HANDOVER, env, learned, python, spoken, stop

SIM_TIMEOUT_S = 120


def ip(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["ip", *args], capture_output=True, text=True, timeout=20)


class Hosts:
    """Two namespaces, `<tag>-engine` (10.231.n.1) and `<tag>-sim` (10.231.n.2), joined by veth."""

    def __init__(self) -> None:
        n = os.getpid() % 250 + 1
        self.tag = f"tb{os.getpid()}"
        self.engine_ns, self.sim_ns = f"{self.tag}-engine", f"{self.tag}-sim"
        self.engine_ip, self.sim_ip = f"10.231.{n}.1", f"10.231.{n}.2"
        self.made: list[str] = []

    def make(self) -> str | None:
        """None when both hosts are up, else why they could not be made."""
        if shutil.which("ip") is None:
            return "the `ip` command (iproute2) is not installed"
        if os.geteuid() != 0:
            return "network namespaces need root (or CAP_NET_ADMIN)"
        steps = [
            ("netns", "add", self.engine_ns), ("netns", "add", self.sim_ns),
            ("link", "add", f"{self.tag}a", "type", "veth", "peer", "name", f"{self.tag}b"),
            ("link", "set", f"{self.tag}a", "netns", self.engine_ns), ("link", "set", f"{self.tag}b", "netns", self.sim_ns),
            ("-n", self.engine_ns, "addr", "add", f"{self.engine_ip}/24", "dev", f"{self.tag}a"),
            ("-n", self.sim_ns, "addr", "add", f"{self.sim_ip}/24", "dev", f"{self.tag}b"),
            ("-n", self.engine_ns, "link", "set", f"{self.tag}a", "up"), ("-n", self.sim_ns, "link", "set", f"{self.tag}b", "up"),
            ("-n", self.engine_ns, "link", "set", "lo", "up"), ("-n", self.sim_ns, "link", "set", "lo", "up"),
        ]
        for step in steps:
            done = ip(*step)
            if done.returncode != 0:
                return f"`ip {' '.join(step)}` failed: {done.stderr.strip() or done.returncode}"
            if step[:2] == ("netns", "add"):
                self.made.append(step[2])
        ping = subprocess.run(["ip", "netns", "exec", self.sim_ns, python(), "-c",
                               f"import socket; s=socket.socket(); s.settimeout(5); print(s.connect_ex(('{self.engine_ip}', 9)))"],
                              capture_output=True, text=True, timeout=30)
        if ping.returncode != 0 or ping.stdout.strip() not in ("111", "0"):  # refused = reached the other host
            return f"the two namespaces cannot reach each other ({ping.stdout.strip()} {ping.stderr.strip()[:200]})"
        return None

    def run_in(self, ns: str, cmd: list[str], **kw) -> subprocess.Popen:
        return subprocess.Popen(["ip", "netns", "exec", ns, *cmd], env=env(), stdin=subprocess.DEVNULL, **kw)

    def remove(self) -> None:
        for ns in self.made:  # deleting a namespace removes its end of the veth, and so the pair
            ip("netns", "del", ns)


@pytest.fixture
def hosts():
    h = Hosts()
    why = h.make()
    if why is not None:
        h.remove()
        message = f"cannot make two network namespaces, so the two-host test does not run: {why}"
        print(message)
        warnings.warn(message)
        pytest.skip(message)
    yield h
    h.remove()


def test_engine_and_simulation_on_two_hosts(hosts, tmp_path):
    from engine.cli import session

    reference = session.run_local("handover", session_lines(), tmp_path / "reference", Settings(), physics=False)
    ref = read_journal(reference.log)
    port = 7447
    endpoint = f"tcp/{hosts.engine_ip}:{port}"
    log = tmp_path / "journal"
    engine = hosts.run_in(hosts.engine_ns, [python(), "-m", "engine.cli.main", "engine", "--log", str(log),
                                            "--listen", endpoint, "--scene", "handover"])
    try:
        sim = hosts.run_in(hosts.sim_ns, [python(), "-m", "engine.cli.sim", "--scene", "handover", "--script", str(HANDOVER),
                                          "--connect", endpoint, "--tabletop", "--json"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        out, err = sim.communicate(timeout=SIM_TIMEOUT_S)
        assert sim.returncode == 0, (out[-2000:], err[-2000:])
    finally:
        stop(engine)
    assert '"completed": true' in out
    read = read_journal(log)
    assert read.damage == []
    assert check(read.entries, read.metadata).divergence is None
    assert learned(read.entries, read.metadata) == learned(ref.entries, ref.metadata)
    assert spoken(read.entries) == spoken(ref.entries)


def session_lines():
    from adapters.session_script import load_script

    return load_script(HANDOVER)
