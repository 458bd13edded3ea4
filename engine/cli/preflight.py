"""Checking what a user typed before a session starts on it.

Every check raises a `UserError` whose message names the fix. They run before a journal
directory, an engine process or a bus session exists, so a mistake leaves nothing behind.
"""

from __future__ import annotations

import os
import re
import socket
import tempfile
from pathlib import Path

from engine.cli.reading import UserError

MAX_LINE_CHARS = 4096  # schemas.inputs.Text: an utterance the bus and the journal can carry
MAX_SESSION_CHARS = 128  # schemas.inputs.Name
_KEY_UNSAFE = re.compile(r"[/*$?#\s]")
_ENDPOINT = re.compile(r"^(?P<proto>[A-Za-z0-9-]+)/(?P<address>[^?#]+)(?:[?#].*)?$")
_HOST_PORT = re.compile(r"^(?:\[(?P<ipv6>[^\]]+)\]|(?P<host>[^:]+)):(?P<port>[^:]+)$")
_TCP, _UDP = ("tcp", "tls", "ws"), ("udp", "quic")


# --- journal directories -------------------------------------------------------------------
def default_log_dir() -> Path:
    return Path(os.environ.get("TEACHBUS_RUNS", "runs"))


def new_log_dir(scene: str) -> Path:
    """A journal directory not used yet: `<runs>/<scene>-<n>` (a scene file's stem for a path)."""
    base, name = default_log_dir(), Path(scene).stem if str(scene).endswith(".toml") else scene
    n = 0
    while (base / f"{name}-{n}").exists():
        n += 1
    return base / f"{name}-{n}"


def holds_journal(log: Path) -> bool:
    from replay.mcap_journal import segment_paths

    return log.is_file() or (log.is_dir() and bool(segment_paths(log)))


def next_free(log: Path) -> Path:
    """`runs/show-1`, `runs/show-2`, ...: the first that does not exist."""
    stem, suffix = (log.stem, log.suffix) if log.suffix == ".mcap" else (log.name, "")
    n = 1
    while log.with_name(f"{stem}-{n}{suffix}").exists():
        n += 1
    return log.with_name(f"{stem}-{n}{suffix}")


def journal_dir(log: Path, resume: bool, new: bool) -> Path:
    """The directory a session writes: `log` itself, continued with `resume`, or with `new` the
    next free name when `log` holds a journal already. A journal is never appended to without
    `resume`: a second session in it would not be one `replay --check` can follow."""
    log = Path(log)
    if resume:
        if not log.exists():
            raise UserError(f"--resume {log}: there is no journal there; to start a new one, use --log {log}")
        if log.is_file():
            raise UserError(f"--resume {log}: a single .mcap file cannot be continued (it would be rewritten); "
                            "resume a journal directory, or start one with --log DIR")
        if not holds_journal(log):
            raise UserError(f"--resume {log}: the directory holds no journal (no segment-*.mcap files)")
        from replay.reader import check_journal_version

        check_journal_version(log)
        return log
    if holds_journal(log):
        if not new:
            raise UserError(f"{log} already holds a journal: add --resume to continue it, "
                            f"or --new to start the next free one ({next_free(log)})")
        log = next_free(log)
    check_writable(log)
    return log


def check_resume_matches(log: Path, session: str, transparent: bool) -> None:
    """A resumed journal goes on as it began: the settings the engine decides with are the
    journal's (a different mode mid-journal is a journal `replay --check` cannot follow)."""
    from engine import app
    from replay.reader import read_journal

    began = app.settings_from_metadata(read_journal(log).metadata)
    if began.transparent != transparent:
        mode = "transparent" if began.transparent else "non-transparent (--non-transparent)"
        raise UserError(f"--resume {log}: the journal was made in {mode} mode; resume it in the same mode")
    if began.session != session:
        raise UserError(f"--resume {log}: the journal's session is {began.session!r}: resume it with --session {began.session}")


def remove_if_unused(log: Path) -> None:
    """After a start that failed: remove the journal directory it made if no record reached it
    (only metadata and attachments), so that no stub is left behind."""
    import shutil

    from replay.mcap_journal import is_journal_file
    from replay.reader import read_journal

    if not log.is_dir():
        return
    try:
        empty = not read_journal(log).entries
    except Exception:  # noqa: BLE001 - a journal that cannot be read is kept for the user to look at
        return
    if empty and all(is_journal_file(p) for p in log.iterdir()):
        shutil.rmtree(log)


def check_writable(log: Path) -> None:
    """`log` can be created (or written) by this user."""
    if log.exists() and not log.is_dir() and log.suffix != ".mcap":
        raise UserError(f"--log {log} is a file, not a directory: choose a directory for the journal")
    existing = log
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise UserError(f"--log {log}: {existing} is a file, not a directory: choose another --log")
    try:  # os.access says yes to root everywhere; making a directory is the real test
        os.rmdir(tempfile.mkdtemp(prefix=".teachbus-probe-", dir=existing))
    except OSError as err:
        raise UserError(f"--log {log}: cannot write in {existing} ({err.strerror or err}): choose another --log") from None


# --- files the session reads ---------------------------------------------------------------
def _text_of(path: Path, what: str) -> str:
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise UserError(f"{what} {path} does not exist") from None
    except IsADirectoryError:
        raise UserError(f"{what} {path} is a directory, not a file") from None
    except OSError as err:
        raise UserError(f"cannot read {what} {path}: {err.strerror or err}") from None
    if b"\0" in data:
        line = data[:data.index(b"\0")].count(b"\n") + 1
        raise UserError(f"{what} {path} is not a text file (binary data on line {line})")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[:err.start].count(b"\n") + 1
        raise UserError(f"{what} {path}, line {line}: not UTF-8 text (byte {data[err.start]:#04x}); "
                        "save the file as UTF-8") from None


def check_script(path: Path, scene: str | None = None) -> list:
    """The lines of a session script, or a `UserError` naming the line that is wrong: one that
    does not parse, or (given the `scene`) the robot's own line or an agent the scene does not
    have."""
    from adapters.session_script import ScriptError, check_script_cast, parse_script

    text = _text_of(path, "the session script")
    for number, line in enumerate(text.splitlines(), 1):
        if len(line) > MAX_LINE_CHARS:
            raise UserError(f"the session script {path}, line {number}: {len(line):,} characters; a line may hold at most "
                            f"{MAX_LINE_CHARS:,}: split it into several turns")
    try:
        lines = parse_script(text)
        if scene:
            from engine.cli.scenes import cast

            check_script_cast(lines, cast(scene))
        return lines
    except ScriptError as err:
        raise UserError(f"the session script {path}, {err}") from None


def check_knowledge(path: Path) -> str:
    """`--knowledge`: an .asl file that parses, or a journal of this version, with at least one
    action in it; returns what it holds ("2 actions: pass, pickUp")."""
    from engine.cli import knowledge

    path = Path(path)
    if path.suffix == ".asl":
        from engine.goals.scripts import ScriptSyntaxError, parse_scripts

        text = _text_of(path, "the knowledge file")
        try:
            parse_scripts(text)
        except ScriptSyntaxError as err:
            raise UserError(f"the knowledge file {path}, {located(str(err), text)}") from None
        except RecursionError:
            raise UserError(f"{path}: the scripts are nested too deeply to read") from None
        scripts = knowledge.load(path)
        if not scripts:
            raise UserError(f"the knowledge file {path} holds no action script (`action NAME(ARGS)` ...): "
                            "nothing to start with")
        return knowledge.loaded(scripts)
    if not path.exists():
        raise UserError(f"the knowledge {path} does not exist (a journal directory or an .asl file)")
    if not holds_journal(path):
        raise UserError(f"the knowledge {path} is neither a journal nor an .asl file")
    from replay.reader import check_journal_version, read_journal

    check_journal_version(path)
    if not read_journal(path).entries:
        raise UserError(f"the knowledge {path} is neither a journal with records nor an .asl file of action scripts")
    scripts = knowledge.load(path)
    if not scripts:
        raise UserError(f"the knowledge {path} is a journal in which no action was learned: nothing to start with")
    return knowledge.loaded(scripts)


def located(message: str, text: str) -> str:
    """A `ScriptSyntaxError`'s "line N: ..." as "line N, column C: ...": the column of the term
    it names (its "at position P in 'TERM'"), or else where the line's text begins."""
    match = re.match(r"line (\d+): (.*)$", message, re.S)
    if not match:
        return message
    number, rest = int(match[1]), match[2]
    lines = text.splitlines()
    raw = lines[number - 1] if 0 < number <= len(lines) else ""
    column = len(raw) - len(raw.lstrip()) + 1
    term = re.search(r"at position (\d+) in '(.*)'", rest)
    cut = re.search(r"unexpected end of '(.*)'", rest)
    if term and term[2] in raw:
        column = raw.index(term[2]) + int(term[1]) + 1
    elif cut and cut[1] in raw:
        column = raw.index(cut[1]) + len(cut[1]) + 1
        rest += " (expected the rest of the term, up to its closing ')')"
    return f"line {number}, column {column}: {rest}"


# --- names and the bus ---------------------------------------------------------------------
def check_session_name(name: str, flag: str = "--session") -> None:
    if not name.strip():
        raise UserError(f"{flag} is empty: give the session a name, e.g. {flag} default")
    if len(name) > MAX_SESSION_CHARS or _KEY_UNSAFE.search(name):
        raise UserError(f"{flag} {name!r}: a session name is up to {MAX_SESSION_CHARS} characters "
                        "without spaces or any of / * $ ? #")


def check_journal_flags(resume: bool, new: bool, knowledge: Path | None, truncate_damaged: bool, log: Path | None) -> None:
    """The journal flags that contradict one another, refused before anything is read."""
    if truncate_damaged and not resume:
        raise UserError("--truncate-damaged sets aside the damaged end of a journal being resumed: "
                        "it needs --resume")
    if resume and new:
        raise UserError(f"--resume continues the journal {log}, --new starts another one: give one of them")
    if resume and knowledge is not None:
        raise UserError(f"--knowledge with --resume {log}: the journal loaded its knowledge when it began; "
                        "drop --knowledge, or start a new journal with it")


def check_port_number(port: int, flag: str) -> None:
    if not 1 <= port <= 65535:
        raise UserError(f"{flag} {port}: a port is a number from 1 to 65535 (e.g. {flag} 8765)")


def check_positive_seconds(seconds: float, flag: str) -> None:
    if not seconds > 0 or seconds == float("inf"):
        raise UserError(f"{flag} {seconds:g}: give a number of seconds greater than 0 (e.g. {flag} 30)")


def check_bus(listen: list[str], connect: list[str], config: Path | None) -> None:
    for endpoint in listen:
        proto, host, port = parse_endpoint(endpoint, "--listen")
        if port and proto in _TCP + _UDP:
            check_port_free(host, port, f"--listen {endpoint}", udp=proto in _UDP)
    for endpoint in connect:
        parse_endpoint(endpoint, "--connect")
    if config is not None:
        check_config(Path(config))


def check_open(open_bus: bool, config: Path | None, access: Path | None = None) -> None:
    """`--open` (no authentication) contradicts a configuration or an access file (authentication)."""
    given = [flag for flag, value in (("--config", config), ("--access", access)) if value is not None]
    if open_bus and given:
        raise UserError(f"--open leaves the bus unauthenticated, {' and '.join(given)} authenticates it: give one")


def parse_endpoint(endpoint: str, flag: str) -> tuple[str, str, int]:
    """(protocol, host, port) of a Zenoh endpoint such as tcp/127.0.0.1:7447 (port 0 for
    endpoints without one)."""
    match = _ENDPOINT.match(endpoint)
    if not match:
        raise UserError(f"{flag} {endpoint!r} is not a Zenoh endpoint: write it as tcp/HOST:PORT, "
                        "e.g. tcp/127.0.0.1:7447")
    proto = match["proto"].lower()
    if proto not in _TCP + _UDP:
        return proto, match["address"], 0
    address = _HOST_PORT.match(match["address"])
    if not address or not address["port"].isdigit() or not 0 <= int(address["port"]) <= 65535:
        raise UserError(f"{flag} {endpoint!r}: the address is HOST:PORT with PORT a number up to 65535, "
                        "e.g. tcp/127.0.0.1:7447")
    host = address["ipv6"] or address["host"]
    try:
        socket.getaddrinfo(host, None)
    except (socket.gaierror, UnicodeError):
        raise UserError(f"{flag} {endpoint!r}: no host is called {host!r}: give an address such as 127.0.0.1") from None
    return proto, host, int(address["port"])


def check_port_free(host: str, port: int, what: str, udp: bool = False) -> None:
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_DGRAM if udp else socket.SOCK_STREAM) as probe:
        if not udp:
            probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind((host, port))
        except OSError as err:
            raise UserError(f"{what}: cannot listen on {host}:{port} ({err.strerror or err}): "
                            "choose another port, or stop what listens there") from None


def check_config(path: Path) -> None:
    if not path.is_file():
        raise UserError(f"--config {path} does not exist (a Zenoh JSON5 file; config/ has examples)")
    import zenoh

    try:
        zenoh.Config.from_file(str(path))
    except Exception as err:  # noqa: BLE001 - zenoh.ZError, a Rust error as text
        raise UserError(f"--config {path} is not a Zenoh configuration: {_zenoh_text(err)}") from None


def _zenoh_text(err: Exception) -> str:
    """Zenoh's message without the Rust source location it ends with."""
    text = re.sub(r"\s+at /\S+\.rs:\d+\.?$", "", str(err).strip())
    return " ".join(text.split())
