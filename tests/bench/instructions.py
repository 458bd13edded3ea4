"""Instructions per input of the engine's own work on a stream of percepts, counted by
valgrind's callgrind: the same count run after run, whatever else the machine is doing
(the timed figures of `make bench` move by 2x from one minute to the next).

    python -m tests.bench.instructions [--without scene|fold|journal|publish|names ...] [--parts]

It runs itself under callgrind twice, with 5,000 and 15,000 percepts inputs through
`EngineShell.process` (batches of 256 as the shell takes them, the MCAP journal with its
Foxglove scene, an in-process bus nobody listens on), and prints the difference per input: the
steady state, without start-up and imports. `--without` leaves a part out; `--parts` prints what
each part costs (the whole less the whole without it, and msgspec's decode counted alone).
Needs valgrind; a count takes about a minute, and the counts run side by side, one per core.
Taking samples from Zenoh's queue is not counted (Zenoh's own threads would be counted too).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import msgspec

PARTS = ("scene", "fold", "journal", "publish", "names")
SIZES = (5_000, 15_000)
BATCH = 256


def _harness(payload_file: Path, n: int, mode: str, without: list[str]) -> None:
    """What callgrind counts: n percepts inputs through the shell, after one to start the stream
    (mode `engine`); or only each one decoded (`decode`), or only the payloads read (`load`)."""
    from adapters.bus import LocalBus, LocalHub
    from engine import app
    from engine.core import input_key
    from engine.journal import MemoryJournal
    from engine.shell import EngineShell
    from replay.mcap_journal import McapJournal
    from schemas import codec
    from tests.bench.run import SETTINGS

    payloads = msgspec.msgpack.decode(payload_file.read_bytes())[:n + 1]
    if mode == "decode":
        for payload in payloads:
            codec.decode_input(payload)
    if mode != "engine":
        return
    key = input_key(SETTINGS.session, "percepts")
    items = [(key, p) for p in payloads]
    with tempfile.TemporaryDirectory() as tmp:
        journal = MemoryJournal() if "journal" in without else McapJournal(Path(tmp) / "j", scene="scene" not in without)
        engine = app.fresh_engine(SETTINGS, journal)
        if "names" in without:
            engine.names.first_bad_name = lambda record: None
        if "fold" in without:
            engine.registry.fold = lambda state, entries: state
        shell = EngineShell(engine, LocalBus(LocalHub()))  # nobody listens
        if "publish" in without:
            shell._publish = lambda *args: None
        for i in range(0, len(items), BATCH):
            shell.process(items[i:i + BATCH])
        journal.close()


def _count(payload_file: Path, n: int, mode: str, without: tuple[str, ...]) -> int:
    command = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", sys.executable, "-m",
               "tests.bench.instructions", "--harness", str(payload_file), str(n), mode, *[f"--without={w}" for w in without]]
    env = dict(os.environ, PYTHONHASHSEED="0", OPENBLAS_NUM_THREADS="1")
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=True)
    found = re.search(r"Collected : (\d+)", done.stderr)
    if found is None:
        raise RuntimeError(f"callgrind printed no count:\n{done.stderr[-2000:]}")
    return int(found.group(1))


Variant = tuple[str, tuple[str, ...]]  # a harness mode, and the parts it leaves out


def _per_input(payload_file: Path, variants: list[Variant]) -> dict[Variant, float]:
    """Instructions per input of each variant; the counts run side by side, one per core."""
    jobs = [(variant, n) for variant in variants for n in SIZES]
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        counts = dict(zip(jobs, pool.map(lambda job: _count(payload_file, job[1], *job[0]), jobs)))
    return {v: (counts[(v, SIZES[1])] - counts[(v, SIZES[0])]) / (SIZES[1] - SIZES[0]) for v in variants}


def _variants(without: list[str], parts: bool) -> dict[str, Variant]:
    """What to count, by name: the whole (less `without`) and, for `--parts`, the whole less each
    part, and the decode alone. The journal's MCAP framing is counted with the scene already
    left out, because leaving the journal out leaves its scene out too."""
    base = frozenset(without)
    named = {"whole": base}
    if parts:
        named.update({f"less {part}": base | {part} for part in PARTS if part != "journal" and part not in base})
        if "journal" not in base:
            named["less scene"] = base | {"scene"}
            named["less scene and journal"] = base | {"scene", "journal"}
    variants = {name: ("engine", tuple(sorted(left_out))) for name, left_out in named.items()}
    if parts:
        variants.update({"decode": ("decode", ()), "load": ("load", ())})
    return variants


def _part_costs(found: dict[str, float]) -> dict[str, int]:
    costs = {part: found["whole"] - found[f"less {part}"] for part in PARTS if f"less {part}" in found}
    if "less scene and journal" in found:
        costs["journal"] = found["less scene"] - found["less scene and journal"]
    costs["decode"] = found["decode"] - found["load"]
    return {part: round(cost) for part, cost in sorted(costs.items())}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--without", action="append", default=[], choices=PARTS)
    parser.add_argument("--parts", action="store_true", help="what each part costs: the whole less the whole without it")
    parser.add_argument("--harness", nargs=3, metavar=("PAYLOADS", "N", "MODE"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.harness:
        _harness(Path(args.harness[0]), int(args.harness[1]), args.harness[2], args.without)
        return 0
    from tests.bench.publisher import percepts

    variants = _variants(args.without, args.parts)
    with tempfile.TemporaryDirectory() as tmp:
        payload_file = Path(tmp) / "percepts.msgpack"
        payload_file.write_bytes(msgspec.msgpack.encode(percepts(SIZES[1] + 1, first_id=1)))
        counted = _per_input(payload_file, sorted(set(variants.values())))
    found = {name: counted[variant] for name, variant in variants.items()}
    figure = {"figure": "engine_instructions_per_input", "without": sorted(args.without), "value": round(found["whole"])}
    if args.parts:
        figure["parts"] = _part_costs(found)
    print(json.dumps(figure, sort_keys=True), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
