"""Journals of an earlier schema version, read as today's records (upcasting).

A segment's `teachbus` metadata names the schema version its records were written with. The
reader (`replay.reader`) decodes a segment of this version with `codec`; a segment of an
earlier version it can still read (`READABLE`) through an `Upcaster`, which decodes each record
as that version wrote it and turns it into today's type, as event-sourcing libraries upcast
stored events (eventsourcing's `upcast_vN_vM` methods on an aggregate's event classes): the
old record's fields as plain values, changed where the version changed them, then converted to
today's Struct. Every reader (`state`, `explain`, `log`, `transcript`, `replay --check`,
`engine --resume`) folds what it hands out, so each reads an old journal as it read it before.

An upcast record's bytes (`Entry.data`) are its encoding today, so that `replay --check`, which
compares each record re-decided today with the journal's byte for byte, compares it with the
journal's record as today writes it: the check says whether today's deciders decide what the
old ones did, not whether the encoding changed. A resumed journal writes its new records in a
segment of today's version after the old ones.

Version 2 to 3 (`SCHEMA_VERSION` 3):
- `contexts_learned.tables` and `goal_selected.scores` were JSON text; they are typed now
  (`schemas.contexts.ContextTable`, a dict of scores).
- the network's node names were not journaled: a version-2 journal's activations index the
  nodes of the network file of its time, which the reader of version 2 took from today's file.
  The first `network_activated` or `goal_selected` with a network of a version-2 journal gets
  `names` = `V2_NODE_NAMES`, that file's nodes (engine/contexts/ontology/rubble.toml at
  178b446), kept here as they were: today's decider names the network in that same event.
- `task_goal_clarified.edit` was the edit's text form ("forget(cup)", "also_consider(on(a,b))",
  "retract(forget(cup))" for one taken back); it is the typed edit (`schemas.tasks.GoalEdit`)
  now, and `retracted` says it was taken back.
- `utterance_parsed.semantics` was the parse's text form, its commands joined by " ; "; it is
  their terms now (`schemas.terms`, tagged Structs).
- `command_understood.command` was a command's text form ("forget(object_3)", "moveOn"); it
  is its term now.
- inputs did not change: a version-2 input is stamped version 3.
"""

from __future__ import annotations

from typing import Any, Callable

import msgspec

from common.term_syntax import parse_term
from schemas import SCHEMA_VERSION, codec, events, inputs
from schemas.terms import Predicate

PREVIOUS = SCHEMA_VERSION - 1
READABLE = frozenset({PREVIOUS, SCHEMA_VERSION})  # the versions a journal may be written with

# The semantic network's node names in network order (sorted) as version 2 knew them: the
# network file of engine/contexts/ontology/rubble.toml at commit 178b446.
V2_NODE_NAMES = ("Brick", "Color", "Concrete", "David", "Explorable", "Graspable", "Human", "John", "Kate", "Mary",
                 "Red", "Red Sign", "Rubble", "Safe Sign", "Sign", "Stone", "Stone1", "Stone2", "White")

_raw_decoder = msgspec.json.Decoder()
_input_decoder = msgspec.json.Decoder(inputs.Input)


def _json_text(raw: dict[str, Any], field: str) -> None:
    """A field version 2 held as JSON text, as the values it holds (absent: the default)."""
    if field in raw:
        raw[field] = _raw_decoder.decode(raw[field].encode())


def _term(text: str):
    """A term version 2 wrote in its text form; a text that is none is a record that does not decode."""
    try:
        return parse_term(text)
    except ValueError as err:  # a TermSyntaxError
        raise msgspec.ValidationError(str(err)) from None


_OBJECT_EDITS = ("forget", "only_consider")


def goal_edit(text: str) -> tuple[dict[str, Any], bool]:
    """A version-2 goal edit's text form as today's edit (its plain values) and whether it was a
    retraction; raises msgspec.ValidationError on a text that is no edit (the record is damaged)."""
    term = _term(text) if text else None
    retracted = isinstance(term, Predicate) and term.name == "retract" and term.arity == 1
    if retracted:
        term = term.args[0]
    if isinstance(term, Predicate) and term.arity == 1 and term.name in _OBJECT_EDITS:
        return {"type": term.name, "object": str(term.args[0])}, retracted
    if isinstance(term, Predicate) and term.name == "also_consider" and term.arity == 1:
        relation = term.args[0]
        if isinstance(relation, Predicate) and relation.arity == 2:
            return {"type": "also_consider",
                    "relation": {"name": relation.name, "a": str(relation.args[0]), "b": str(relation.args[1])}}, retracted
    raise msgspec.ValidationError(f"{text!r} is no goal edit")


class Upcaster:
    """One journal's reading of version-2 segments: each record as today's type. It remembers,
    across the journal's segments, whether the network has been named yet."""

    def __init__(self) -> None:
        self.network_named = False

    def decode_input(self, data: bytes) -> inputs.Input:
        """A version-2 input (unchanged but for its version); another version is left as it is,
        for the reader to refuse as a mixed journal."""
        record = _input_decoder.decode(data)
        return msgspec.structs.replace(record, v=SCHEMA_VERSION) if record.v == PREVIOUS else record

    def decode_event(self, data: bytes) -> events.Base:
        raw = _raw_decoder.decode(data)
        if not isinstance(raw, dict):
            raise msgspec.ValidationError("Expected `object`, got another value")
        change = self._changes.get(raw.get("kind"))
        if change is not None:
            change(self, raw)
        return msgspec.convert(raw, events.Event)

    def _contexts_learned(self, raw: dict[str, Any]) -> None:
        _json_text(raw, "tables")

    def _goal_selected(self, raw: dict[str, Any]) -> None:
        _json_text(raw, "scores")
        if "network" in raw:
            self._name_network(raw)

    def _task_goal_clarified(self, raw: dict[str, Any]) -> None:
        raw["edit"], retracted = goal_edit(raw.get("edit", ""))
        if retracted:
            raw["retracted"] = True

    def _utterance_parsed(self, raw: dict[str, Any]) -> None:
        text = raw.get("semantics", "")
        raw["semantics"] = msgspec.to_builtins(tuple(_term(part) for part in text.split(" ; ")) if text else ())

    def _command_understood(self, raw: dict[str, Any]) -> None:
        raw["command"] = msgspec.to_builtins(_term(raw.get("command", "")))

    def _name_network(self, raw: dict[str, Any]) -> None:
        if not self.network_named:
            raw["names"] = list(V2_NODE_NAMES)
            self.network_named = True

    _changes: dict[str, Callable[["Upcaster", dict[str, Any]], None]] = {
        "contexts_learned": _contexts_learned,
        "goal_selected": _goal_selected,
        "network_activated": _name_network,
        "task_goal_clarified": _task_goal_clarified,
        "utterance_parsed": _utterance_parsed,
        "command_understood": _command_understood,
    }

    @staticmethod
    def encode(record: object) -> bytes:
        """An upcast record's bytes: its encoding today."""
        return codec.encode(record)
