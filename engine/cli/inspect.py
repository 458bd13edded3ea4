"""`teachbus replay`, `log`, `state` and `actions`: reading journals, never a traceback for the user.

`log`, `state` and `actions` read the journal as it is: the state is the fold of its records
(`app.fold_entries`, the registry's folds), so no decider runs and no parser, planner or data
file is needed. Only `replay --check` decides again, to tell whether today's code agrees."""

from __future__ import annotations

import argparse
import itertools
import json
import sys

import msgspec

from engine import app, views
from engine.cli import reading
from engine.cli.reading import UserError, refuse_undecodable_settings, tracked, tracked_stream
from engine.cli.reading import read as _read
from engine.journal import Entry
from schemas import events, inputs

HIGHLIGHT = {"input_rejected", "goal_failed", "step_failed"}


def _no_traceback(command):
    """A journal too damaged for a command gives a message, never a traceback."""
    import functools

    @functools.wraps(command)
    def guarded(args: argparse.Namespace) -> int:
        try:
            return command(args)
        except (UserError, KeyboardInterrupt, BrokenPipeError):
            raise
        except ImportError as err:  # an installation out of date, never the journal's fault
            raise UserError(f"cannot {command.__name__} {getattr(args, 'log', '')}: teachbus's own code failed to load "
                            f"({err}); the journal is not blamed: run `make` to install again") from None
        except Exception as err:  # noqa: BLE001 - the user gets one clear line instead
            where = f"cannot {command.__name__} {getattr(args, 'log', '')}"
            if is_damage(err):
                raise UserError(f"{where}: the journal is damaged in a way this command cannot work around "
                                f"({type(err).__name__}: {err})") from None
            raise UserError(f"{where}: teachbus's own code failed on records that read correctly ({type(err).__name__}: "
                            f"{err}, in {_failed_at(err)}); the journal is not blamed: this is a bug to report, "
                            "with the journal") from None

    return guarded


# What a journal's damage raises when its bytes are read or a record's text is decoded: the
# decoders' errors (by module, so that none is imported to recognise it). Anything else raised
# while folding or viewing records that read correctly is an error in teachbus's code.
_DAMAGE = (EOFError, UnicodeDecodeError, json.JSONDecodeError, msgspec.DecodeError)
_DAMAGE_MODULES = ("mcap", "zstandard", "lz4", "struct", "replay.reader", "replay.decoding", "common.term_syntax")


def is_damage(err: BaseException) -> bool:
    """Whether `err` is what a damaged journal raises, not a bug in the code reading it."""
    return isinstance(err, _DAMAGE) or any(
        cls.__module__ == m or cls.__module__.startswith(m + ".") for cls in type(err).__mro__ for m in _DAMAGE_MODULES)


def _failed_at(err: BaseException) -> str:
    """Where in teachbus's code `err` was raised: the innermost frame of ours, as path:line."""
    import traceback
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    ours = [f for f in traceback.extract_tb(err.__traceback__) if Path(f.filename).resolve().is_relative_to(root)
            and ".venv" not in Path(f.filename).parts]
    frame = ours[-1] if ours else traceback.extract_tb(err.__traceback__)[-1]
    path = Path(frame.filename).resolve()
    return f"{path.relative_to(root) if path.is_relative_to(root) else path}:{frame.lineno}"


def kind_of(entry: Entry) -> str:
    return entry.record.kind if entry.is_input else events.kind_of(entry.record)


def source_of(entry: Entry) -> str:
    return entry.record.source if entry.is_input else "engine"


def summary(entry: Entry) -> str:
    """One line saying what the record was."""
    r = entry.record
    if isinstance(r, inputs.Input):
        b = r.body
        if isinstance(b, inputs.Utterance):
            return f'{b.speaker}: "{b.text}"'
        if isinstance(b, inputs.Percepts):
            return f"{len(b.objects)} objects, {len(b.agents)} agents"
        if isinstance(b, inputs.ActionResult):
            return f"request {b.request_id} {'succeeded' if b.ok else 'failed: ' + b.reason}"
        if isinstance(b, inputs.ObservationResult):
            return f"request {b.request_id}: {'holds' if b.holds else 'does not hold'}"
        if isinstance(b, inputs.Capabilities):
            return f"{b.adapter} offers {', '.join(p.name for p in b.primitives)}"
        if isinstance(b, inputs.AdapterLeft):
            return f"{b.adapter} left"
        if isinstance(b, inputs.Knowledge):
            return f"{len(b.scripts)} scripts from {b.origin}"
        if isinstance(b, inputs.BodyAction):
            did = " ".join((b.agent, b.primitive) + b.args)
            return f"{did}: {b.outcome}" + (f": {b.reason}" if b.reason else "")
        if isinstance(b, inputs.Observed):
            return f"{len(b.facts)} {'/'.join(b.predicates)} facts hold"
        return b.__struct_config__.tag
    fields = {k: v for k, v in ((f, getattr(r, f)) for f in r.__struct_fields__) if k != "cause" and v not in ("", (), {}, None)}
    return " ".join(f"{k}={_brief(v)}" for k, v in fields.items())


def _brief(value) -> str:
    """A field for the timeline: the state an event carries (a goal's stack, the discourse
    memory, a network) by its type only; `log --json` has it whole."""
    if isinstance(value, events.NamedArgument):
        return f"{value.written}={value.value}({value.rule}{', fresh' if value.fresh else ''})"
    if isinstance(value, msgspec.Struct):
        return str(value) if _has_text_form(value) else f"{type(value).__name__}(…)"
    if isinstance(value, tuple) and value and all(isinstance(v, msgspec.Struct) for v in value):
        if all(isinstance(v, events.NamedArgument) for v in value):
            return ",".join(_brief(v) for v in value)
        if all(_has_text_form(v) for v in value):  # a parse's terms: as the parser writes them
            return " ; ".join(str(v) for v in value)
        return f"[{len(value)} × {type(value[0]).__name__}]"
    return str(value)


def _has_text_form(value: msgspec.Struct) -> bool:
    """A value with a text form of its own (a term, a goal edit), shown as that."""
    return type(value).__str__ is not object.__str__


def check_kinds(kinds: list[str]) -> None:
    """`log --kind`: every kind one a journal can hold, or a message listing them."""
    known = set(events.EVENT_KINDS) | set(inputs.INPUT_KINDS)
    unknown = [k for k in kinds if k not in known]
    if unknown:
        raise UserError(f"--kind {unknown[0]}: no record is of that kind; the kinds are "
                        f"{', '.join(sorted(known))}")


def check_at(first: int | None, last: int | None, at: int | None) -> None:
    """`state --at SEQ`: a sequence number inside the journal, whose records run from `first`
    to `last` (None: it has none)."""
    if at is None:
        return
    first, last = first or 0, last or 0
    if at > last or at < first:
        raise UserError(f"--at {at}: the journal ends at seq {last}" + (f" and begins at seq {first}" if at < first else "")
                        + f": give a sequence number from {first} to {last}")


def _select(entries: list[Entry], args: argparse.Namespace) -> list[Entry]:
    kinds, sources = set(args.kind), set(args.source)
    return [
        e for e in entries
        if (not kinds or kind_of(e) in kinds)
        and (not sources or source_of(e) in sources)
        and (args.first is None or e.seq >= args.first)
        and (args.last is None or e.seq <= args.last)
    ]


@_no_traceback
def log(args: argparse.Namespace) -> int:
    check_kinds(args.kind)
    read = _read(args.log)
    chosen = _select(read.entries, args)
    if args.json:
        for e in chosen:
            print(json.dumps({"seq": e.seq, "time_ns": e.time_ns, "source": source_of(e), "kind": kind_of(e),
                              "summary": summary(e), "record": json.loads(e.data)}))
        return 0
    color = sys.stdout.isatty()
    for e in chosen:
        line = f"{e.seq:>7} {e.time_ns / 1e9:>10.3f}s {source_of(e):<8} {kind_of(e):<22} {summary(e)}"
        if kind_of(e) in HIGHLIGHT:
            line = f"\x1b[1;31m{line}\x1b[0m" if color else f"! {line}"
        print(line)
    return 0


@_no_traceback
def state(args: argparse.Namespace) -> int:
    from engine import world
    from engine.cli import relations_view

    folded, metadata = _streamed_fold(args)
    view = views.state_json(folded)
    view["relations"] = relations_view.view(folded[world.NAME], metadata)
    if args.json:
        print(json.dumps(view, sort_keys=True))
        return 0
    for key in ("facts", "goals", "learning"):
        print(f"{key}:")
        for item in view[key]:
            print(f"  {item}")
    print("\n".join(relations_view.lines(view["relations"])))
    print("actions:")
    for action in view["actions"]:
        print("  " + action["script"].replace("\n", "\n  ").rstrip())
    return 0


def _streamed_fold(args: argparse.Namespace):
    """The fold of the journal at `args.log` up to `args.at`, each record folded as soon as it
    is read and then let go (a long journal's records never all in memory at once), and the
    journal's metadata."""
    found = reading.stream(args.log)
    entries = reading.entries(found, args.log)
    first = next(entries, None)  # read after its segment's metadata: the settings are known now
    refuse_undecodable_settings(found)
    chained = itertools.chain(() if first is None else (first,), entries)
    folded = app.fold_entries(tracked_stream(chained, "replaying", force=getattr(args, "progress", False)),
                              args.at)
    check_at(found.first_seq, found.last_seq, args.at)
    refuse_undecodable_settings(found)  # those of a later segment, too
    return folded, found.metadata


@_no_traceback
def replay(args: argparse.Namespace) -> int:
    from replay.check import check, describe

    read = _read(args.log, settings_must_decode=False)  # it lists the damage; --check fails on it
    folded = app.fold_entries(tracked(read.entries, "replaying", force=getattr(args, "progress", False)))
    view = views.state_json(folded)
    report = {
        "records": len(read.entries),
        "inputs": sum(1 for e in read.entries if e.is_input),
        "damage": [d._asdict() for d in read.damage],
        "actions": [a["name"] for a in view["actions"]],
        "goals": {s: sum(1 for g in view["goals"] if g["status"] == s) for s in ("active", "succeeded", "failed")},
        "facts": len(view["facts"]),
    }
    status = 0
    if args.check:
        problem = _unchecked(read)
        result = check(list(tracked(read.entries, "checking")), read.metadata)
        report["check"] = "failed" if problem else "diverged" if result.divergence is not None else "identical"
        if problem:
            report["check_problem"] = problem
            status = 1
        if result.divergence is not None:
            report["divergence"] = result.divergence._asdict()
            status = 1
    if args.json:
        print(json.dumps(report, sort_keys=True))
        return status
    print(f"{report['records']} records, {report['inputs']} inputs; "
          f"goals: {report['goals']['succeeded']} succeeded, {report['goals']['failed']} failed, {report['goals']['active']} active")
    print(f"learned actions: {', '.join(report['actions']) or 'none'}")
    if args.check:
        if problem is not None:  # what today decides differently follows from it: `--json` has both
            print(f"check: failed: {problem}")
        elif result.divergence is not None:
            print(describe(result.divergence))
        else:
            print(f"check: every one of {result.records} records decided again identically")
    return status


def _unchecked(read) -> str | None:
    """Why a check of this journal cannot pass whatever today's code decides: the reader skipped
    or could not trust some records (a crash's cut end is no reason; a journal with no records
    at all is refused before, by `reading.read`)."""
    damaged = read.damaged
    if damaged:
        first = damaged[0]
        more = f" (and {len(damaged) - 1} more, listed above)" if len(damaged) > 1 else ""
        return f"the journal does not read whole: {first.path}: {first.what}{more}"
    return None


def actions(args: argparse.Namespace) -> int:
    read = _read(args.log)
    scripts = app.learned_scripts(app.fold_entries(read.entries))
    text = "\n".join(scripts)
    if args.out is None:
        print(text, end="")
        return 0
    try:
        args.out.write_text(text)
    except OSError as err:
        raise UserError(f"cannot write {args.out}: {err.strerror or err}") from None
    print(f"{len(scripts)} actions written to {args.out}")
    return 0
