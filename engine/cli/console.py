"""`teachbus run --scene NAME` without `--script`: the person at the keyboard is the human.

Type what the human says (`Pass me the knife`), or what a body does (`@human graspObject
knife`); `name: words` speaks as another agent. The robot's replies are printed as they
come, and a status line says what it is doing, derived from the events it journals:
executing a step, waiting to observe a condition, learning an action (and how deep).
History (readline, kept in `~/.teachbus_history`) and tab completion of the lexicon's words,
the scene's object and agent ids and the primitives. `:status` shows the status again,
`:quit` (or end of input) ends the session.

The simulation stays the clock (`adapters.runner`): typed lines go into a thread-safe
`LineQueue` that the session runner takes a line from when the engine is quiescent.
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
import tomllib
from pathlib import Path
from typing import Callable, Iterable

from adapters.runner import LineQueue, RunResult
from adapters.session_script import ScriptError, parse_line
from engine.journal import Entry
from engine.settings import Settings
from schemas import events, inputs

HISTORY_FILE = Path(os.environ.get("TEACHBUS_HISTORY", Path.home() / ".teachbus_history"))
LEXICON = Path(__file__).resolve().parents[1] / "nlu" / "lexicon.toml"
PRIMITIVES = ("findObject", "graspObject", "moveObject", "releaseObject", "look", "pointTo")
COMMANDS = (":status", ":quit", ":help")
HELP = """Type what you say to the robot, e.g.  Pass me the knife
  @human graspObject knife     your hand does it in the world
  ada: hello                   speak as another agent of the scene
  :status   what the robot is doing      :quit   end the session (or Ctrl-D)"""


# --- what the robot is doing -------------------------------------------------------------
class Status:
    """Follows the engine's records and says what the robot is doing; thread-safe."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.executing: dict[int, str] = {}  # request id -> step being executed
        self.waiting: dict[int, str] = {}  # request id -> condition awaited
        self.learning: list[str] = []  # open learning states, outermost first
        self.performing: dict[int, str] = {}  # goal id -> learned action being performed
        self.notes: list[str] = []  # things worth printing once (failures, learned actions)

    def update(self, records: Iterable) -> None:
        with self._lock:
            for r in records:
                self._one(r)

    def _one(self, r) -> None:
        if isinstance(r, events.ActionSelected) and r.script:
            self.performing.setdefault(r.goal_id, r.action)
        elif isinstance(r, (events.GoalSucceeded, events.GoalFailed)) and r.goal_id in self.performing:
            del self.performing[r.goal_id]
            if isinstance(r, events.GoalFailed):
                self.notes.append(f"(goal {r.goal_id} failed: {r.code or r.reason})")
        elif isinstance(r, events.ActionRequested):
            self.executing[r.request_id] = f"{r.actor}.{r.name}({','.join(r.args)})"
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
            self.notes.append(f"(learned {r.name})")
        elif isinstance(r, events.LearningAbandoned):
            if r.name in self.learning:
                self.learning.remove(r.name)
            self.notes.append(f"(stopped learning {r.name}: {r.reason})")
        elif isinstance(r, events.GoalFailed):
            self.notes.append(f"(goal {r.goal_id} failed: {r.code or r.reason})")
        elif isinstance(r, events.InputRejected):
            self.notes.append(f"(rejected from {r.source}: {r.reason})")

    def take_notes(self) -> list[str]:
        with self._lock:
            notes, self.notes = self.notes, []
            return notes

    def line(self) -> str:
        with self._lock:
            parts = []
            if self.performing:
                parts.append("performing " + ", ".join(self.performing[k] for k in sorted(self.performing)))
            if self.executing:
                parts.append("executing " + ", ".join(self.executing[k] for k in sorted(self.executing)))
            if self.waiting:
                parts.append("waiting to observe " + ", ".join(self.waiting[k] for k in sorted(self.waiting)))
            if self.learning:
                inside = f", inside {' > '.join(self.learning[:-1])}" if len(self.learning) > 1 else ""
                parts.append(f"learning {self.learning[-1]} (depth {len(self.learning)}{inside})")
            return "; ".join(parts) or "idle"


# --- words to complete -------------------------------------------------------------------
def lexicon_words(path: Path = LEXICON) -> list[str]:
    """Every word the lexicon knows (multi-word entries split into words)."""
    data = tomllib.loads(path.read_text())
    found: set[str] = set()

    def add(values) -> None:
        for v in values:
            found.update(str(v).split())

    for verb in data.get("verb", []):
        add(verb.get("words", []))
    for phrase in data.get("phrase", []):
        add(phrase.get("words", []))
    add(data.get("nouns", {}).get("words", []))
    add(data.get("adjectives", {}).get("words", []))
    for table in ("directions", "relations"):
        for values in data.get(table, {}).values():
            add(values)
    add(data.get("contractions", {}).keys())
    add(data.get("settings", {}).get("politeness", []))
    add(data.get("settings", {}).get("discourse_markers", []))
    return sorted(w for w in found if w.isascii())


def scene_ids(scene: str) -> tuple[list[str], list[str]]:
    """The scene file's object ids and agent ids."""
    from adapters.sim.scene import load_scene

    spec = load_scene(scene)
    return sorted(o.id for o in spec.objects), sorted(a.id for a in spec.agents)


class Completer:
    """Tab completion for readline: lexicon words, object ids, agent ids, primitives."""

    def __init__(self, words: Iterable[str], objects: Iterable[str], agents: Iterable[str]) -> None:
        self.words = sorted(set(words) | set(objects) | set(PRIMITIVES))
        self.agents = sorted(agents)
        self._matches: list[str] = []

    def candidates(self, text: str, line: str) -> list[str]:
        if line.lstrip().startswith("@") and " " not in line.lstrip():
            return [f"@{a}" for a in self.agents if f"@{a}".startswith(text)]
        if text.startswith(":"):
            return [c for c in COMMANDS if c.startswith(text)]
        lower = text.lower()
        pool = self.words + self.agents
        out = [w for w in pool if w.lower().startswith(lower)]
        if text[:1].isupper():
            out = [w[:1].upper() + w[1:] for w in out]
        return sorted(dict.fromkeys(out))

    def complete(self, text: str, state: int) -> str | None:
        if state == 0:
            import readline

            self._matches = self.candidates(text, readline.get_line_buffer())
        return self._matches[state] if state < len(self._matches) else None


# --- the session -------------------------------------------------------------------------
class Console:
    """An interactive session: engine, simulation and a runner fed from `submit`."""

    def __init__(self, scene: str, log: Path, settings: Settings = Settings(), seed: int = 0, physics: bool = True,
                 knowledge: Path | None = None, human: str = "human", output: Callable[[str], None] = print) -> None:
        self.scene, self.log, self.settings, self.seed = scene, Path(log), settings, seed
        self.physics, self.knowledge, self.human, self.output = physics, knowledge, human, output
        self.lines = LineQueue()
        self.status = Status()
        self.result: RunResult | None = None
        self.error: BaseException | None = None
        self.journal_path: Path | None = None
        self._number = 0
        self._last_status = ""
        self._thread: threading.Thread | None = None
        self.finished = threading.Event()

    def start(self) -> "Console":
        self._thread = threading.Thread(target=self._run, name="teachbus-session", daemon=True)
        self._thread.start()
        return self

    def _run(self) -> None:
        from adapters import bus as buses
        from engine.cli import session
        from engine.shell import EngineShell

        try:
            hub = buses.LocalHub()
            engine = session.engine_for_log(self.settings, self.log, False, self.knowledge,
                                            {"scene": self.scene, "seed": str(self.seed), "mode": "interactive"})
            self.journal_path = Path(engine.journal.path)
            shell = EngineShell(engine, buses.LocalBus(hub), on_entries=self._on_entries)
            shell.start(synchronous=True)
            try:
                self.result = session._drive(buses.LocalBus(hub), self.settings, self.scene, self.lines,
                                             self._echo, self.seed, self.physics)
            finally:
                engine.journal.close()
        except BaseException as err:  # noqa: BLE001 - reported to the person, not swallowed
            self.error = err
            self.output(f"(the session stopped: {type(err).__name__}: {err})")
        finally:
            self.finished.set()

    def _echo(self, text: str) -> None:
        if text.startswith("robot:") or text.startswith("("):
            self.output(text)

    def _on_entries(self, entries: list[Entry]) -> None:
        self.status.update(e.record for e in entries)
        for note in self.status.take_notes():
            self.output(note)
        now = self.status.line()
        if now != self._last_status:
            self._last_status = now
            self.output(f"[robot is {now}]")

    def submit(self, text: str) -> str | None:
        """Queue a typed line; returns a message for the person if it is not a valid line."""
        text = text.strip()
        if not text or text.startswith("#"):
            return None
        self._number += 1
        if not text.startswith("@") and not _looks_addressed(text):
            text = f"{self.human}: {text}"
        try:
            line = parse_line(self._number, text)
        except ScriptError as err:
            return str(err).split(": ", 1)[-1]
        if line is not None:
            self.lines.put(line)
        return None

    def close(self) -> None:
        self.lines.close()

    def wait(self, timeout_s: float | None = None) -> RunResult | None:
        self.finished.wait(timeout_s)
        return self.result


def _looks_addressed(text: str) -> bool:
    """'ada: hello' speaks as agent ada; 'Pass me the knife' is the human's."""
    head, colon, rest = text.partition(":")
    return bool(colon) and head.isidentifier() and bool(rest.strip())


def run_lines(console: Console, typed: Iterable[str]) -> RunResult | None:
    """Feed typed lines to a started console, close it, wait for the end (for scripts and tests)."""
    for text in typed:
        problem = console.submit(text)
        if problem:
            console.output(f"? {problem}")
    console.close()
    return console.wait()


def _setup_readline(completer: Completer):
    try:
        import readline
    except ImportError:  # no readline (Windows): plain input()
        return None
    readline.set_completer(completer.complete)
    readline.set_completer_delims(" \t")
    readline.parse_and_bind("tab: complete")
    try:
        readline.read_history_file(HISTORY_FILE)
    except OSError:
        pass
    readline.set_history_length(1000)
    return readline


def interactive(args: argparse.Namespace) -> int:
    """The keyboard session (`teachbus run --scene NAME`)."""
    from engine.cli import inspect as inspecting
    from engine.cli.session import new_log_dir

    try:
        objects, agents = scene_ids(args.scene)
    except Exception as err:  # noqa: BLE001 - a missing or bad scene file is the person's to fix
        raise inspecting.UserError(str(err)) from None
    human = next((a for a in agents if a == "human"), agents[-1] if agents else "human")
    log = args.log or new_log_dir(args.scene)
    physics = os.environ.get("TEACHBUS_PHYSICS", "1") != "0"
    console = Console(args.scene, log, Settings(session=args.session), args.seed, physics,
                      getattr(args, "knowledge", None), human)
    rl = _setup_readline(Completer(lexicon_words(), objects, agents))
    print(f"teachbus: scene {args.scene}, you are {human}; journal {log}. {HELP.splitlines()[0]}  (:help for more)")
    console.start()
    try:
        while not console.finished.is_set():
            try:
                text = input("you> ")
            except EOFError:
                print()
                break
            if text.strip() in (":quit", ":q", ":exit"):
                break
            if text.strip() == ":help":
                print(HELP)
                continue
            if text.strip() == ":status":
                print(f"[robot is {console.status.line()}]")
                continue
            problem = console.submit(text)
            if problem:
                print(f"? {problem}")
    except KeyboardInterrupt:
        print()
    finally:
        if rl is not None:
            try:
                rl.write_history_file(HISTORY_FILE)
            except OSError:
                pass
        console.close()
    result = console.wait(60.0)
    print(f"journal: {console.journal_path or log}")
    if result is None:
        return 1
    if result.problem:
        print(f"(session stopped: {result.problem})")
    return 0 if result.completed else 1


def main(argv: list[str] | None = None) -> int:  # pragma: no cover - `teachbus run` is the entry
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scene", default="handover")
    parser.add_argument("--log", type=Path)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--session", default="default")
    return interactive(parser.parse_args(argv))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
