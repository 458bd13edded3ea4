"""`teachbus run --scene NAME` without `--script`: the person at the keyboard is the human.

Type what the human says (`Pass me the knife`), or what a body does (`@human graspObject
knife`); `name: words` speaks as another agent. The robot's replies are printed above the
input line as they come (prompt_toolkit's `patch_stdout`, so a reply never garbles what is
being typed), and a status line says in words what the robot is doing
(`engine.cli.console_status`). History (kept in `~/.teachbus_history`) and tab completion of
the lexicon's words, the actions learned so far, the objects seen (their ids, colours and
types), the agents and the primitives. Commands start with a colon: `:actions`, `:objects`,
`:words`, `:explain ACTION`, `:status`, `:help`, `:quit` (or end of input).

The session is the one `teachbus run --script` runs, with the same options (`SessionOptions`):
over Zenoh with the engine in its own process, or `--local`; SAPIEN or `--world tabletop`;
`--resume`, `--knowledge`, `--non-transparent`, `--foxglove PORT`, `--json`. The simulation
stays the clock (`adapters.runner`): typed lines go into a thread-safe `LineQueue` that the
session runner takes a line from when the engine is quiescent.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import threading
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable

from adapters.runner import LineQueue, RunResult
from adapters.session_script import Cast, ScriptError, check_cast, parse_line
from engine.cli.console_status import LiveSession, Status, object_words
from engine.journal import Entry
from engine.settings import Settings
from schemas import events

HISTORY_FILE = Path(os.environ.get("TEACHBUS_HISTORY", Path.home() / ".teachbus_history"))
LEXICON = Path(__file__).resolve().parents[1] / "nlu" / "lexicon.toml"
PRIMITIVES = ("findObject", "graspObject", "moveObject", "releaseObject", "look", "pointTo")
COMMANDS = (":actions", ":objects", ":state", ":words", ":explain", ":status", ":help", ":quit")
HELP = """Type what you say to the robot, e.g.  Pass me the knife
  @human graspObject knife     your hand does it in the world
  ada: hello                   speak as another agent of the scene
  :actions         the actions learned so far     :objects   what the robot sees
  :state           what holds between the objects (the cup is on the plate, left of ...)
  :words           the words the robot knows      :explain ACTION   how ACTION was learned
  :status          what the robot is doing        :quit      end the session (or Ctrl-D)
Tab completes words, learned actions and objects; Up/Down go through the history."""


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
    """Tab completion: lexicon words, object ids, agent ids, primitives, and, from the live
    session when there is one, the actions learned so far and the objects' colours and types."""

    def __init__(self, words: Iterable[str], objects: Iterable[str], agents: Iterable[str],
                 live: LiveSession | None = None) -> None:
        self.words = sorted(set(words) | set(objects) | set(PRIMITIVES))
        self.agents = sorted(agents)
        self.live = live

    def session_words(self) -> list[str]:
        """Learned verbs (and their words: pickUp -> pick, up) and object descriptions."""
        if self.live is None:
            return []
        from engine.wording import generate

        found: list[str] = []
        for name in self.live.learned_actions():
            found += [name, *generate.verb(name).split()]
        for obj in self.live.objects().values():
            said = object_words(obj)
            found += [said, *said.split(), obj.id]
        return found

    def candidates(self, text: str, line: str) -> list[str]:
        if line.lstrip().startswith("@") and " " not in line.lstrip():
            return [f"@{a}" for a in self.agents if f"@{a}".startswith(text)]
        if text.startswith(":"):
            return [c for c in COMMANDS if c.startswith(text)]
        if line.lstrip().startswith(":explain ") and self.live is not None:
            return [a for a in self.live.learned_actions() if a.startswith(text)]
        lower = text.lower()
        out = [w for w in self.session_words() + self.words + self.agents if w.lower().startswith(lower)]
        if text[:1].isupper():
            out = [w[:1].upper() + w[1:] for w in out]
        return sorted(dict.fromkeys(out))


def prompt_completer(completer: Completer):
    """`completer` for prompt_toolkit: the word before the cursor (up to a space) is completed."""
    from prompt_toolkit.completion import Completer as PromptCompleter
    from prompt_toolkit.completion import Completion

    class _Adapter(PromptCompleter):
        def get_completions(self, document, complete_event):
            word = document.get_word_before_cursor(WORD=True)
            for candidate in completer.candidates(word, document.text_before_cursor):
                yield Completion(candidate, start_position=-len(word))

    return _Adapter()


# --- the options of `teachbus run` ---------------------------------------------------------
@dataclass(frozen=True)
class SessionOptions:
    """What `teachbus run` was asked for, the keyboard's session and the script's alike."""

    scene: str = "handover"
    log: Path = Path("runs/console")
    settings: Settings = field(default_factory=Settings)
    seed: int = 0
    knowledge: Path | None = None
    resume: bool = False
    truncate_damaged: bool = False  # with `resume`: go on after the last record before any damage
    local: bool = False
    physics: bool = True
    foxglove: int | None = None  # a port to stream the session live to Foxglove on
    as_json: bool = False
    open_bus: bool = False  # `--open`: no session keys, the trusting mode

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> "SessionOptions":
        """As `teachbus run --script` reads them (`engine.cli.main._run_script`); `args.log` is
        the journal directory `main._run` chose (the resumed one with `--resume`)."""
        from engine.cli.session import new_log_dir

        resume = getattr(args, "resume", None)
        return cls(scene=args.scene, log=Path(args.log or resume or new_log_dir(args.scene)),
                   settings=Settings(session=args.session, transparent=not getattr(args, "non_transparent", False)),
                   seed=args.seed, knowledge=getattr(args, "knowledge", None), resume=resume is not None,
                   truncate_damaged=bool(getattr(args, "truncate_damaged", False)),
                   local=bool(getattr(args, "local", False)), physics=getattr(args, "world", "sapien") == "sapien",
                   foxglove=getattr(args, "foxglove", None), as_json=bool(getattr(args, "json", False)),
                   open_bus=bool(getattr(args, "open_bus", False)))


# --- the session -------------------------------------------------------------------------
class Console:
    """An interactive session: engine, simulation and a runner fed from `submit`."""

    def __init__(self, options: SessionOptions, human: str = "human", output: Callable[[str], None] = print,
                 cast: Cast | None = None) -> None:
        self.options, self.human, self.output = options, human, output
        self.cast = cast  # who may be given a typed line (`name: words`); None: anyone
        self.lines = LineQueue()
        self.live = LiveSession(options.settings, person=human)
        self.status = Status(self.live)
        self.result: RunResult | None = None
        self.error: BaseException | None = None
        self.journal_path: Path | None = None
        self.foxglove = None  # the live Foxglove server, while the session runs
        self._number = 0
        self._last_status = ""
        self._thread: threading.Thread | None = None
        self.finished = threading.Event()
        self.stop = threading.Event()  # Ctrl-C: the session ends after the control period under way

    def start(self) -> "Console":
        """Open the Foxglove port (if asked) here, so it is open when this returns, then run
        the session in a thread."""
        if self.options.foxglove is not None:
            from engine.cli.foxglove_live import FoxgloveLive
            from engine.cli.session import scene_fixtures

            self.foxglove = FoxgloveLive(port=self.options.foxglove, fixtures=scene_fixtures(self.options.scene)).start()
            self.output(f"foxglove: open {self.foxglove.url} in Foxglove (Open connection, Foxglove WebSocket)")
        self._thread = threading.Thread(target=self._run, name="teachbus-session", daemon=True)
        self._thread.start()
        return self

    def _run(self) -> None:
        from engine.cli import session

        o = self.options
        try:
            if o.local:
                outcome = session.run_local(o.scene, self.lines, o.log, o.settings, echo=self._echo, knowledge=o.knowledge,
                                            seed=o.seed, physics=o.physics, on_entries=self._on_entries,
                                            resume=o.resume, truncate_damaged=o.truncate_damaged, stop=self.stop)
            else:
                outcome = session.run_zenoh(o.scene, self.lines, o.log, o.settings, echo=self._echo, resume=o.resume,
                                            knowledge=o.knowledge, seed=o.seed, physics=o.physics,
                                            on_event=self._on_bus_message, truncate_damaged=o.truncate_damaged,
                                            stop=self.stop, open_bus=o.open_bus)
            self.result, self.journal_path = outcome.result, outcome.log
        except BaseException as err:  # noqa: BLE001 - reported to the person, not swallowed
            self.error = err
            self.output(f"(the session stopped: {type(err).__name__}: {err})")
        finally:
            if self.foxglove is not None:
                self.foxglove.stop()
            self.finished.set()

    def _echo(self, text: str) -> None:
        if text.startswith("robot:") or text.startswith("("):
            self.output(text)

    def _on_bus_message(self, payload: bytes) -> None:
        from engine.cli.foxglove_live import entry_from_bus_message

        entry = entry_from_bus_message(payload)
        if entry is not None:
            self._on_entries([entry])

    def _on_entries(self, entries: list[Entry]) -> None:
        if entries and entries[0].seq > self.live.last_seq + 1:
            self.live.add(self._journaled_before(entries[0].seq))
        self.live.add(entries)
        if self.foxglove is not None:
            self.foxglove.publish(entries)
        self.status.update(e.record for e in entries)
        for note in self.status.take_notes():
            self.output(note)
        now = self.status.line()
        if now != self._last_status:
            self._last_status = now
            self.output(f"[robot is {now}]")

    def _journaled_before(self, seq: int) -> list[Entry]:
        """The records journaled before the console could follow them: a resumed journal's, and
        the `--knowledge` input the engine takes before it starts (read from the file)."""
        from replay.reader import JournalNotFound, read_journal

        try:
            return [e for e in read_journal(self.options.log).entries if e.seq < seq]
        except (JournalNotFound, OSError):
            return []

    def submit(self, text: str, at_once: bool = False) -> str | None:
        """Queue a typed line; returns a message for the person if it is not a valid line.
        `at_once`: typed as the robot acts, it goes in at once (a "Wait!" must not wait for the
        action to end); lines typed ahead (`run_lines`) wait their turn, as a script's."""
        text = text.strip()
        if not text or text.startswith("#"):
            return None
        problem = unsendable(text)
        if problem:
            return problem
        self._number += 1
        if not text.startswith("@") and not _looks_addressed(text):
            text = f"{self.human}: {text}"
        try:
            line = parse_line(self._number, text)
            if line is not None and self.cast is not None:
                check_cast(line, self.cast)
        except ScriptError as err:
            return str(err).split(": ", 1)[-1]
        if line is not None:
            self.lines.put(line, at_once)
        return None

    def close(self) -> None:
        self.lines.close()

    def wait(self, timeout_s: float | None = None) -> RunResult | None:
        self.finished.wait(timeout_s)
        return self.result


def unsendable(text: str) -> str | None:
    """Why a typed line cannot go to the engine as it is (it is refused, and the session goes on):
    bytes that are not UTF-8 text (the terminal hands them over as lone surrogates), or more
    characters than an utterance may hold."""
    from engine.cli.preflight import MAX_LINE_CHARS

    try:
        text.encode("utf-8")
    except UnicodeEncodeError as err:
        return (f"not sent: the line holds bytes that are not UTF-8 text (at character {err.start + 1}); "
                "type it again in UTF-8")
    if len(text) > MAX_LINE_CHARS:
        return (f"not sent: the line has {len(text):,} characters and a line may hold at most {MAX_LINE_CHARS:,}: "
                "say it in several")
    return None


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


# --- commands typed in the session ---------------------------------------------------------
def actions_text(live: LiveSession) -> str:
    from engine.goals.scripts import to_text

    scripts = live.state.goals.scripts
    if not scripts:
        return "no actions learned yet"
    return "\n".join(["actions learned:"] + ["  " + to_text(scripts[name]).replace("\n", "\n  ") for name in sorted(scripts)])


def objects_text(live: LiveSession) -> str:
    objects = live.objects()
    if not objects:
        return "no objects seen yet"
    from engine import world
    from engine.cli.holding import holders

    held_by = holders(live.state.world)
    out = ["objects seen (id: what, where, held by):"]
    for oid in sorted(objects):
        o = objects[oid]
        held = [live.describe(a) for a in held_by.get(oid, [])]
        where = f"x {o.pose[0]:.2f} y {o.pose[1]:.2f} z {o.pose[2]:.2f}"
        out.append(f"  {oid}: {object_words(o)}, {where}" + (f", held by {', '.join(held)}" if held else ""))
    return "\n".join(out)


def state_text(live: LiveSession) -> str:
    """The relations that hold between the objects seen (`engine.cli.relations_view`)."""
    from engine import world
    from engine.cli import relations_view

    if not live.objects():
        return "no objects seen yet"
    return "\n".join(relations_view.lines(relations_view.live_view(live.state.world)))


def words_text(words: Iterable[str], width: int = 88) -> str:
    out, line = [], ""
    for w in sorted(set(words), key=str.lower):
        if line and len(line) + 1 + len(w) > width:
            out.append(line)
            line = ""
        line = f"{line} {w}".strip()
    return "\n".join(["the words the robot knows:"] + ["  " + l for l in out + ([line] if line else [])])


def explain_text(live: LiveSession, action: str) -> str:
    """How `action` came to be known: taught in this session (`teachbus explain`'s account), or
    loaded with `--knowledge` (its script, and where from)."""
    from engine.cli import explain

    entries, state = live.snapshot()
    learned = [a for a in explain.learned_actions(explain.Journal(entries)) if a["name"] == action]
    if learned:
        return "\n".join(explain.action_text(learned[-1]))
    loaded = [(e.seq, e.record.origin, d) for e in entries if isinstance(e.record, events.ActionsLoaded)
              for d in e.record.definitions if d.name == action]
    if loaded:
        from engine.goals.scripts import steps_seed_form

        seq, origin, script = loaded[-1]
        form = {"name": script.name, "args": list(script.args), "steps_seed_form": steps_seed_form(script.body),
                "effects": [str(e) for e in script.effects], "steps": []}
        return "\n".join([f"action {action}: loaded at seq {seq} from {origin}, not taught in this session"]
                         + ["  " + line for line in explain.learning_state_text(form)])
    names = ", ".join(live.learned_actions()) or "none yet"
    said = f"no action {action!r} was learned" if action else "explain which action?"
    return f"{said} (learned: {names}); e.g. :explain {live.learned_actions()[0] if live.learned_actions() else 'pass'}"


def command_reply(console: Console, text: str, words: Iterable[str]) -> str:
    """The answer to a `:command` line (not `:quit`)."""
    name, _, rest = text.strip().partition(" ")
    if name == ":help":
        return HELP
    if name == ":status":
        return f"[robot is {console.status.line()}]"
    if name == ":actions":
        return actions_text(console.live)
    if name == ":objects":
        return objects_text(console.live)
    if name == ":state":
        return state_text(console.live)
    if name == ":words":
        return words_text(words)
    if name == ":explain":
        return explain_text(console.live, rest.strip())
    return f"? no command {name}; the commands are {' '.join(COMMANDS)}"


QUIT = (":quit", ":q", ":exit")


def interactive(args: argparse.Namespace, prompt_input=None, prompt_output=None,
                say: Callable[[str], None] | None = None,
                started: Callable[["Console", Completer], None] | None = None) -> int:
    """The keyboard session (`teachbus run --scene NAME`). `prompt_input`/`prompt_output` and
    `say` stand in for the terminal in tests (prompt_toolkit's pipe input and `DummyOutput`);
    `started` is shown the console and its completer."""
    from prompt_toolkit import PromptSession
    from prompt_toolkit.shortcuts import CompleteStyle
    from prompt_toolkit.history import FileHistory, InMemoryHistory
    from prompt_toolkit.patch_stdout import patch_stdout

    from engine.cli import inspect as inspecting

    try:
        objects, agents = scene_ids(args.scene)
    except Exception as err:  # noqa: BLE001 - a missing or bad scene file is the person's to fix
        raise inspecting.UserError(str(err)) from None
    human = next((a for a in agents if a == "human"), agents[-1] if agents else "human")
    options = SessionOptions.from_args(args)
    say = say or print
    from engine.cli.scenes import cast

    console = Console(options, human, output=say, cast=cast(args.scene))
    words = lexicon_words()
    completer = Completer(words, objects, agents, console.live)
    try:
        history = FileHistory(str(HISTORY_FILE))
        history.load_history_strings()
    except OSError:
        history = InMemoryHistory()
    prompt = PromptSession("you> ", history=history, completer=prompt_completer(completer),
                           complete_style=CompleteStyle.READLINE_LIKE, reserve_space_for_menu=0,
                           input=prompt_input, output=prompt_output)
    say(f"teachbus: scene {args.scene}, you are {human}; journal {options.log}. {HELP.splitlines()[0]}  (:help for more)")
    with patch_stdout(raw=True) if say is print else contextlib.nullcontext():
        console.start()
        if started is not None:
            started(console, completer)
        try:
            while not console.finished.is_set():
                try:
                    text = prompt.prompt()
                except EOFError:
                    break
                if text.strip() in QUIT:
                    break
                if text.strip().startswith(":"):
                    say(command_reply(console, text, words))
                    continue
                problem = console.submit(text, at_once=True)
                if problem:
                    say(f"? {problem}")
        except KeyboardInterrupt:  # Ctrl-C at the prompt: the session stops where it is
            console.stop.set()
        finally:
            console.close()
        result = console.wait(60.0)
    return _report(console, result, options, say)


def _report(console: Console, result: RunResult | None, options: SessionOptions, say: Callable[[str], None]) -> int:
    """The end of the session, as `teachbus run --script` reports it (`--json` as JSON)."""
    log = options.log  # the journal directory, as `run --script` says it
    interrupted = console.stop.is_set()
    if options.as_json:
        say(json.dumps({"transcript": result.transcript if result else [], "completed": bool(result and result.completed),
                        "problem": result.problem if result else "the session did not end", "log": str(log),
                        "interrupted": interrupted}))
    else:
        if result is not None and result.problem:
            say(f"(session stopped: {result.problem})")
        say(f"journal: {log}")
    if interrupted:
        from engine.cli.interrupt import EXIT_INTERRUPTED

        return EXIT_INTERRUPTED
    return 0 if result is not None and result.completed else 1
