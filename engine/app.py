"""Building engines: fresh, resumed from a journal's entries, or seeded with an earlier session's
actions. Reading files (journals, `--knowledge`) is the CLI's: `engine.cli.session`."""

from __future__ import annotations

import json

import msgspec

from engine import subsystems
from engine.core import Engine
from engine.journal import Entry, Journal, MemoryJournal
from engine.settings import Settings
from schemas import SCHEMA_VERSION, inputs
from schemas.scripts import Script

METADATA_SETTINGS = "settings"


def settings_metadata(settings: Settings, extra: dict[str, str] | None = None) -> dict[str, str]:
    meta = {METADATA_SETTINGS: msgspec.json.encode(settings).decode(), "schema_version": str(SCHEMA_VERSION)}
    meta.update(extra or {})
    return meta


class SettingsUnreadable(ValueError):
    """A journal's settings metadata is there but does not decode: folding it with defaults
    would show another session than the one journaled. `cause` is msgspec's reason."""

    def __init__(self, cause: str) -> None:
        super().__init__(f"the journal's settings metadata does not decode ({cause})")
        self.cause = cause


def settings_from_metadata(metadata: dict[str, str], strict: bool = False) -> Settings:
    """The settings a journal was made with; the defaults when it names none (an old or an
    empty journal). Settings that are there and do not decode raise `SettingsUnreadable` when
    `strict` (what the reading commands use, `engine.cli.reading.read`); without it they are
    the defaults, for the callers that meet the reader's damage note anyway and refuse on it
    (`replay --check`, `--resume`) or list it (`replay`)."""
    raw = metadata.get(METADATA_SETTINGS)
    if raw is None:
        return Settings()
    try:
        return msgspec.json.decode(raw.encode(), type=Settings)
    except (msgspec.ValidationError, msgspec.DecodeError) as err:
        if strict:
            raise SettingsUnreadable(str(err)) from None
        return Settings()


def fresh_engine(settings: Settings, journal: Journal | None = None) -> Engine:
    return Engine(subsystems.build(settings), journal if journal is not None else MemoryJournal(), settings)


def resumed_engine(settings: Settings, journal: Journal, entries: list[Entry]) -> Engine:
    """An engine whose state is the fold of `entries`, writing on after the last one."""
    registry = subsystems.build(settings)
    state = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in entries))
    next_seq = entries[-1].seq + 1 if entries else 1
    return Engine(registry, journal, settings, state=state, next_seq=next_seq)


def fold_entries(entries: list[Entry], upto: int | None = None):
    """The projections after `entries` (up to seq `upto`): folded, no decider built or run (and no
    settings needed: they are the deciders')."""
    registry = subsystems.reading()
    chosen = entries if upto is None else (e for e in entries if e.seq <= upto)
    return registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in chosen))


def learned_definitions(state) -> tuple[Script, ...]:
    """The actions learned in `state`, in name order."""
    from engine.goals import projection

    goals: projection.Goals = state.goals
    return tuple(s for _, s in sorted(goals.scripts.items()))


def learned_scripts(state) -> tuple[str, ...]:
    """The actions learned in `state` in their text form (an .asl file's), in name order."""
    from schemas.scripts import to_text

    return tuple(map(to_text, learned_definitions(state)))


def knowledge_input(origin: str, scripts: tuple[Script, ...], input_id: int,
                    unread: tuple[inputs.UnreadScript, ...] = ()) -> inputs.Input:
    return inputs.Input(source="engine", input_id=input_id,
                        body=inputs.Knowledge(origin=origin, scripts=scripts, unread=unread))


def read_scripts(texts: tuple[str, ...]) -> tuple[tuple[Script, ...], tuple[inputs.UnreadScript, ...]]:
    """Scripts in their text form (another engine's answer) as scripts: the ones that parse, and each
    that does not with why (both journaled: the goal manager rejects the unread ones)."""
    from engine.goals.scripts import read_script

    read = [(text, read_script(text)) for text in texts]
    return (tuple(s for _, s in read if not isinstance(s, str)),
            tuple(inputs.UnreadScript(text, why) for text, why in read if isinstance(why, str)))


def knowledge_answer(engine: Engine) -> bytes:
    """What the engine serves on its knowledge queryable: its learned scripts (asked from the
    bus's thread, so from the state as last folded)."""
    return json.dumps({"scripts": list(learned_scripts(engine.last_folded))}).encode()


def scripts_from_answers(answers: list[bytes]) -> tuple[str, ...]:
    """The scripts in the answers of another engine's knowledge queryable."""
    scripts: list[str] = []
    for answer in answers:
        try:
            scripts.extend(str(s) for s in json.loads(answer).get("scripts", []))
        except (ValueError, AttributeError):
            continue
    return tuple(scripts)
