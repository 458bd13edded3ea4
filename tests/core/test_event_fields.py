"""Events carry structure, not text (issue 26.3): every field of every event type that holds text
(a `str`, or strings in a tuple or dict) is named below as words, a name or an id; a field that
holds a term, a command or a table has their types (`schemas.terms`, `schemas.commands`,
`schemas.tasks.Relation`, `schemas.contexts.ContextTable`). The fields that still hold a term's
text form are named apart (`TERMS_AS_TEXT`), so the test fails on a new text field in neither
set and on a field said to hold words whose journaled values are terms."""

from __future__ import annotations

from pathlib import Path

import msgspec
import msgspec.inspect as mi
import pytest

from common.term_syntax import try_parse_term
from replay.reader import read_journal
from schemas import events, inputs
from schemas.commands import Command
from schemas.contexts import Carrying, Disconnected, NotLearned
from schemas.execution import Frame, Wait
from schemas.scripts import IfElse, RepeatUntil, Script, Step
from schemas.tasks import Plan, Relation
from schemas.terms import Predicate

# kind -> its fields that hold words (said, written, a reason), names or ids
TEXT_FIELDS: dict[str, frozenset[str]] = {kind: frozenset(fields.split()) for kind, fields in {
    "input_rejected": "source key reason preview",
    "adapter_joined": "adapter primitives",
    "adapter_withdrawn": "adapter primitives",
    "utterance_parsed": "speaker text error inferred_verbs unknown_words",
    "sentences_left": "speaker sentences",  # the commands helper's event: the sentences said after one
    "references_resolved": "bindings hypothesised question reason",  # reference variable -> entity id
    "reference_grounded": "ref entity",
    "command_understood": "act speaker",
    "said": "text to",
    "goal_submitted": "by requester purpose",  # a requester's tag ("carry"); a taught step's is a TaughtStep
    "action_selected": "script",
    "action_requested": "adapter actor name args",  # a primitive's name and its argument values
    "observation_requested": "adapter",
    "observation_cancelled": "reason",
    "action_cancelled": "reason",
    "step_failed": "reason",
    "goal_failed": "reason",
    "goal_cancel_requested": "requester reason",
    "placement_chosen": "object reference relation side",
    "learning_started": "name args",
    "step_learned": "name args bindings names",
    "action_learned": "name",
    "actions_loaded": "origin",
    "learning_abandoned": "name reason",
    "step_retracted": "name names",
    "conditional_step_learned": "name names by",  # the lessons helper's event
    "action_forgotten": "name",
    "task_started": "task objects",
    "task_move_begun": "task",
    "task_move_observed": "task object moved",
    "task_demonstration_ended": "task lost_moves",
    "task_demonstration_repeated": "task",
    "task_execution_started": "task order",
    "task_action_shown": "task object",
    "task_placement_chosen": "task object",
    "task_goal_clarified": "task object",
    "task_action_done": "task object",
    "task_execution_finished": "task",
    "task_command_refused": "reason mode",
    "demonstration_started": "goal by",  # seed 001's goals and contexts are names
    "context_demonstrated": "goal context action primitive",
    "demonstration_recorded": "goal contexts",
    "contexts_learned": "goals contexts",
    "goal_selected": "goal by contexts pending skipped scores names",
    "network_activated": "names",
    "context_named": "name",
    "teleoperated": "primitive holding released undoes",
    "holding_believed": "holding",
    "context_started": "goal context action attention",
    "context_step_chosen": "goal context phase object",
    "context_done": "goal context",
    "carrying_done": "goal done",
    "carrying_abandoned": "goal context reason",
    "rule_kept": "speaker action args said",  # a forbidden action's name and argument values, as action_requested's
    "rule_lifted": "speaker said",
    "owner_told": "speaker owner objects",
    "context_checked": "goal context attention",
    "context_preempted": "goal context attention next_goal",
    "word_judged": "word action reworded",  # `reworded`: the utterance reworded, in words
    "follow_up_resolved": "reason",
    "claim_judged": "speaker seen",
    "thing_named": "name entity speaker replaced",  # naming: a name given by the person, the object id it means
    "word_taught": "word of speaker",  # naming: a new word and the type it is a kind of
}.items()}

# kind -> its fields that still hold a term's text form (or a structure as text): what is left of 26.3
TERMS_AS_TEXT: dict[str, frozenset[str]] = {kind: frozenset(fields.split()) for kind, fields in {
}.items()}

# the fields issue 26.3 names, and their types now
TYPED = {
    ("adapter_joined", "observers"): Predicate,
    ("adapter_withdrawn", "observers"): Predicate,
    ("goal_submitted", "goal"): Predicate,
    ("action_selected", "action"): Step,
    ("condition_checked", "condition"): Predicate,
    ("observation_requested", "predicate"): Predicate,
    ("step_succeeded", "step"): Step,
    ("step_failed", "step"): Step,
    ("facts_changed", "added"): Predicate,
    ("facts_changed", "removed"): Predicate,
    ("command_understood", "command"): Command,
    ("task_command_refused", "command"): Command,
    ("references_resolved", "semantics"): Predicate,
    ("follow_up_resolved", "command"): Predicate,
    ("task_move_observed", "objectives"): Relation,
    ("task_demonstration_ended", "changed"): Relation,
    ("task_demonstration_ended", "goal"): Relation,
    ("task_demonstration_ended", "dropped"): Relation,
    ("task_execution_started", "goal"): Relation,
    ("task_action_shown", "objectives"): Relation,
    ("task_placement_chosen", "satisfied"): Relation,
    ("task_placement_chosen", "unsatisfied"): Relation,
    ("task_goal_clarified", "before"): Relation,
    ("task_goal_clarified", "after"): Relation,
    ("task_goal_clarified", "goal"): Relation,
    ("task_execution_finished", "goal"): Relation,
    ("step_learned", "definition"): Step,
    ("conditional_step_learned", "definition"): IfElse,
    ("action_learned", "definition"): Script,
    ("step_retracted", "step"): Step,  # a script node: a step, an IfElse or a RepeatUntil
    ("action_forgotten", "script"): Script,
    ("contexts_learned", "disconnected"): Disconnected,
    ("contexts_learned", "not_learned"): NotLearned,
    ("claim_judged", "claim"): Predicate,
    ("task_demonstration_ended", "plan"): Plan,
    ("context_step_chosen", "step"): Predicate,
    ("context_preempted", "step"): Predicate,
    ("word_judged", "command"): Predicate,
}

PREVIOUS = Path(__file__).parents[1] / "replay" / "previous"


def _holds_text(t: mi.Type) -> bool:
    """Whether a field's type is text, or holds text directly (a tuple, list or dict of strings)."""
    if isinstance(t, mi.StrType):
        return True
    if isinstance(t, mi.TupleType):
        return any(_holds_text(x) for x in t.item_types)
    if isinstance(t, (mi.VarTupleType, mi.ListType, mi.SetType, mi.FrozenSetType)):
        return _holds_text(t.item_type)
    if isinstance(t, mi.DictType):
        return _holds_text(t.key_type) or _holds_text(t.value_type)
    if isinstance(t, mi.UnionType):
        return any(_holds_text(x) for x in t.types)
    return False


def _text_fields(event_type: type) -> set[str]:
    return {f.name for f in mi.type_info(event_type).fields if _holds_text(f.type)}


@pytest.mark.parametrize("event_type", events.EVENT_TYPES, ids=events.EVENT_KINDS)
def test_every_text_field_is_named_as_words_or_as_a_term_left_in_text(event_type):
    kind = event_type.__struct_config__.tag
    words, terms = TEXT_FIELDS.get(kind, frozenset()), TERMS_AS_TEXT.get(kind, frozenset())
    found = _text_fields(event_type)
    assert not words & terms, f"{kind}: {sorted(words & terms)} named both as words and as terms"
    unnamed = found - words - terms
    assert not unnamed, (f"{kind}: the text fields {sorted(unnamed)} are named nowhere: a term, a command or a "
                         "table has its type; words, names and ids go in TEXT_FIELDS")
    assert (words | terms) <= found, f"{kind}: {sorted((words | terms) - found)} are no text fields"


def test_the_fields_issue_26_names_hold_terms_commands_and_relations():
    by_kind = dict(zip(events.EVENT_KINDS, events.EVENT_TYPES))
    for (kind, field), expected in TYPED.items():
        info = next(f for f in mi.type_info(by_kind[kind]).fields if f.name == field)
        assert not _holds_text(info.type), f"{kind}.{field} holds text"
        assert expected.__name__ in repr(info.type), f"{kind}.{field} is not a {expected.__name__}: {info.type}"


def _values(value) -> list[str]:
    if isinstance(value, str):
        return [value]
    if isinstance(value, (tuple, list)):
        return [v for item in value for v in _values(item)]
    if isinstance(value, dict):
        return [v for pair in value.items() for v in _values(pair)]
    return []


def _a_term(text: str) -> bool:
    """A predicate with arguments in its text form ("forget(object_3)", "On(a,b)")."""
    term = try_parse_term(text) if "(" in text and text.rstrip().endswith(")") else None
    return isinstance(term, Predicate) and term.arity > 0


@pytest.mark.parametrize("name", ["handover", "cleanup", "corpus_slice", "rubble"])
def test_no_field_said_to_hold_words_holds_a_term_in_a_recorded_session(name):
    seen: dict[str, str] = {}
    for entry in read_journal(PREVIOUS / name).entries:
        record = entry.record
        if entry.is_input:
            continue
        kind = events.kind_of(record)
        for field in TEXT_FIELDS.get(kind, ()):
            for text in _values(getattr(record, field)):
                if _a_term(text):
                    seen.setdefault(f"{kind}.{field}", text)
    assert not seen, f"fields named as words hold terms: {seen}"


# the values inside events that hold a script or a goal's execution: their text fields are names
NAMES_IN_VALUES = {Script: {"name", "params", "args"}, Step: {"name"}, IfElse: set(),
                   RepeatUntil: set(), Frame: {"name", "actor", "args", "bindings", "adapter"},
                   Wait: {"adapter", "asked"},
                   Carrying: {"goal", "remaining", "done", "phase", "attention"}}


@pytest.mark.parametrize("value_type", NAMES_IN_VALUES, ids=lambda t: t.__name__)
def test_the_conditions_of_scripts_and_of_a_goals_execution_are_terms(value_type):
    assert _text_fields(value_type) == NAMES_IN_VALUES[value_type]


def test_a_command_names_only_what_a_subsystem_declares():
    raw = {"kind": "command_understood", "cause": 1, "act": "INSTRUCT", "speaker": "human",
           "command": {"name": "juggle", "args": []}}
    with pytest.raises(msgspec.ValidationError):
        msgspec.json.decode(msgspec.json.encode(raw), type=events.Event)
    with pytest.raises(ValueError):
        Command.of(Predicate("juggle", ()))


# An adapter's capability advert (an input, schema 9): its text fields are names; its conditions are terms.
ADVERT_NAMES = {inputs.PrimitiveSpec: {"name", "args"}, inputs.ObserverSpec: set()}
ADVERT_TERMS = {(inputs.PrimitiveSpec, "preconditions"), (inputs.PrimitiveSpec, "effects"), (inputs.ObserverSpec, "predicate")}


@pytest.mark.parametrize("value_type", ADVERT_NAMES, ids=lambda t: t.__name__)
def test_an_adverts_conditions_are_terms_and_its_text_names(value_type):
    assert _text_fields(value_type) == ADVERT_NAMES[value_type]
    for owner, field in ADVERT_TERMS:
        if owner is value_type:
            info = next(f for f in mi.type_info(owner).fields if f.name == field)
            assert "Predicate" in repr(info.type), f"{owner.__name__}.{field} is not a term: {info.type}"


# Every input body's text fields (schema 10): words, names or ids; an observed report's facts are terms,
# a knowledge input's scripts are scripts.
INPUT_TEXT_FIELDS = {inputs.Utterance: {"speaker", "text"}, inputs.ObjectPercept: {"id", "type", "colour"},
                     inputs.AgentPercept: {"id", "kind", "name"}, inputs.LinkPose: {"name"},
                     inputs.ActionResult: {"reason"}, inputs.ConsultantSpec: {"name", "types", "properties"},
                     inputs.Capabilities: {"adapter"}, inputs.AdapterLeft: {"adapter"},
                     inputs.TutorCommand: {"command", "args"}, inputs.Knowledge: {"origin"},
                     inputs.BodyAction: {"agent", "primitive", "args", "reason"},
                     inputs.Observed: {"predicates", "things"}, inputs.Percepts: set(), inputs.Tick: set(),
                     inputs.ObservationResult: set()}


@pytest.mark.parametrize("body_type", INPUT_TEXT_FIELDS, ids=lambda t: t.__name__)
def test_an_inputs_text_fields_are_words_names_or_ids(body_type):
    assert _text_fields(body_type) == INPUT_TEXT_FIELDS[body_type]


def test_every_input_body_is_named_and_an_observed_reports_facts_are_predicates_and_knowledge_scripts():
    assert set(inputs.InputBody.__args__) <= set(INPUT_TEXT_FIELDS)
    for owner, field, expected in ((inputs.Observed, "facts", "Predicate"), (inputs.Knowledge, "scripts", "Script")):
        info = next(f for f in mi.type_info(owner).fields if f.name == field)
        assert not _holds_text(info.type) and expected in repr(info.type), f"{owner.__name__}.{field}: {info.type}"
