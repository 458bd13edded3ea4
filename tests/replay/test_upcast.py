"""Journals of earlier schema versions (version 2, recorded by commit 178b446: tests/replay/version2/;
version 3, recorded by 7654781: tests/replay/version3/; version 4, by 90e2bfc: tests/replay/version4/; version 5, by
57f3edf: tests/replay/version5/; version 6, by 1bc5ec2: tests/replay/version6/; version 7, by 8df8eb5:
tests/replay/version7/; version 8, by a397e0b: tests/replay/version8/; version 9, by afed107:
tests/replay/version9/; kept as they were written) read as today's
records through `replay.upcast`, and every reader answers as it did: the records are today's types,
today's deciders decide them again identically (`replay --check`), a resumed old journal reads on,
the node names of the seed-001 network come from the journal, not from today's file, and each
field versions 3 and 4 changed upcasts from the older form for any value."""

from __future__ import annotations

import importlib
import math
import shutil
from pathlib import Path

import msgspec
import pytest
from hypothesis import given, strategies as st

from engine import app, views
from engine.contexts import ontology
from replay import check, upcast
from replay.reader import read_journal
from schemas import SCHEMA_VERSION, codec, events, inputs
from common.points import is_point, point_name, point_of
from engine.contexts.carrying import goal_of
from schemas.contexts import Carrying, ContextTable, NetworkState, NodeRow
from schemas.tasks import AlsoConsider, Forget, OnlyConsider, Relation
from schemas.commands import COMMAND_NAMES, Command
from schemas.execution import Active, Frame, TaughtStep, Teleoperation
from schemas.scripts import IfElse, RepeatUntil, Script, Step, to_text
from schemas.terms import Constant, Predicate, Term, Variable, atom, fact
from tests.core.test_terms import terms as _any_terms

cli = importlib.import_module("engine.cli.main")


def _no_old_point(text: str) -> bool:
    """Not a name versions 2-7 gave a point (xy_1_2, xyz_1_2_3): version 8 names those anew, for any record."""
    return upcast._OLD_POINT.fullmatch(text) is None


terms = _any_terms.filter(lambda t: "xy" not in str(t))  # no name that is an old point's (tested below)
VERSION2 = Path(__file__).parent / "version2"
VERSION3 = Path(__file__).parent / "version3"
VERSION4 = Path(__file__).parent / "version4"
VERSION5 = Path(__file__).parent / "version5"
VERSION6 = Path(__file__).parent / "version6"
VERSION7 = Path(__file__).parent / "version7"
VERSION8 = Path(__file__).parent / "version8"
VERSION9 = Path(__file__).parent / "version9"
JOURNALS = (VERSION2 / "handover", VERSION2 / "rubble", VERSION3 / "handover", VERSION3 / "cleanup",
            VERSION4 / "handover", VERSION4 / "cleanup", VERSION4 / "rubble",
            VERSION5 / "handover", VERSION5 / "cleanup", VERSION5 / "rubble", VERSION5 / "statements",
            VERSION6 / "handover", VERSION6 / "rubble", VERSION7 / "handover", VERSION7 / "cleanup", VERSION7 / "rubble",
            VERSION8 / "handover", VERSION8 / "cleanup", VERSION8 / "rubble", VERSION8 / "words",
            VERSION9 / "handover", VERSION9 / "role_swap", VERSION9 / "rubble")


# An old journal that recorded a bug since mended diverges exactly where the mend decides otherwise, and
# nowhere else: (path, sequence number, what today decides there).
# A check stops at the first divergence, so where a journal recorded two mended bugs the first is named.
MENDED = {
    # seq 46: after "There are two knives next to the plate." the plate is no longer in focus: the group a
    # turn spoke of is what it acts on, so a later "the closest one" is a knife (s10-plural, 2026-12-25);
    # seq 91 (behind it): "If the knife is on the table, then grasp it." was learned as isA(object_0, seen)
    # ("is a seen"); since s9-itl (2026-12-25) the condition is the table as a state, related(object_0, on, table)
    VERSION5 / "statements": (46, "memory.focus"),
}


def _diverges_only_where_mended(path, result) -> bool:
    if result.divergence is None:
        return True
    seq, today = MENDED.get(path, (None, None))
    return result.divergence.seq == seq and today in check.describe(result.divergence)


def test_the_old_journals_are_of_the_versions_before():
    versions = {read_journal(path).metadata["schema_version"] for path in JOURNALS}
    assert versions == {str(v) for v in upcast.UPCAST} == {"2", "3", "4", "5", "6", "7", "8", "9"} and SCHEMA_VERSION == 10


@pytest.mark.parametrize("path", JOURNALS, ids=lambda p: f"{p.parent.name}-{p.name}")
def test_an_old_journal_reads_as_todays_records_and_is_decided_again_identically(path):
    found = read_journal(path)
    assert not found.damage and found.entries
    for entry in found.entries:  # today's types, each record's bytes its encoding today
        decoded = codec.decode_input(entry.data) if entry.is_input else codec.decode_event(entry.data)
        assert decoded == entry.record
        assert not entry.is_input or entry.record.v == SCHEMA_VERSION
    result = check.check(found.entries, found.metadata)
    assert result.inputs > 0 and _diverges_only_where_mended(path, result), check.describe(result.divergence)


def _rubble():
    return read_journal(VERSION2 / "rubble")


def test_the_old_contexts_fields_are_typed_and_the_network_named_once():
    entries = _rubble().entries
    learned = [e.record for e in entries if isinstance(e.record, events.ContextsLearned)]
    assert learned and all(isinstance(t, ContextTable) for t in learned[0].tables)
    rows = [r for t in learned[0].tables for r in t.rows]
    assert rows and all(r.F == "inf" or math.isfinite(r.F) for r in rows)
    assert {t.context for t in learned[0].tables} == set(learned[0].contexts)
    named = [e.record for e in entries if isinstance(e.record, (events.NetworkActivated, events.GoalSelected))
             and e.record.names]
    assert len(named) == 1 and named[0].names == upcast.V2_NODE_NAMES


def test_reading_a_journal_reads_no_network_file(monkeypatch):
    """The state of a journal decided today, and of an old one, with the network file gone:
    the node names are the journal's own."""
    read = _rubble()
    before = views.state_json(app.fold_entries(read.entries))
    today = check.check(read.entries, read.metadata)  # decided again today: names journaled by the decider
    assert today.divergence is None

    def no_file(*args, **kwargs):
        raise AssertionError("a reader read the network file")

    monkeypatch.setattr(ontology, "read", no_file)
    after = views.state_json(app.fold_entries(read.entries))
    assert after == before and after["seed001_goals"]["activation"]
    assert set(after["seed001_goals"]["activation"]) <= set(upcast.V2_NODE_NAMES)


@pytest.mark.parametrize("old_log", [VERSION2 / "handover", VERSION3 / "handover", VERSION4 / "handover",
                                     VERSION5 / "statements", VERSION6 / "handover", VERSION7 / "handover",
                                     VERSION8 / "handover", VERSION9 / "handover"],
                         ids=["version2", "version3", "version4", "version5", "version6", "version7", "version8", "version9"])
def test_a_resumed_old_journal_goes_on_in_a_segment_of_todays_version(tmp_path, capsys, old_log):
    log = tmp_path / "handover"
    shutil.copytree(old_log, log)
    script = tmp_path / "one.txt"
    script.write_text("human: Look up.\n")
    assert cli.main(["run", "--resume", str(log), "--script", str(script), "--world", "tabletop", "--local"]) == 0
    capsys.readouterr()
    segments = sorted(log.glob("segment-*.mcap"))
    assert len(segments) == 2
    found = read_journal(log)
    old = read_journal(old_log)
    assert not found.damaged and found.metadata["schema_version"] == str(SCHEMA_VERSION)
    assert found.entries[:len(old.entries)] == old.entries and len(found.entries) > len(old.entries)
    result = check.check(found.entries, found.metadata)
    assert _diverges_only_where_mended(old_log, result), check.describe(result.divergence)


# -- the upcasting of each changed field, for any value ------------------------------------

_finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
_rows = st.builds(NodeRow, node=st.text(min_size=1, max_size=8), BG=_finite, WG=_finite, T=_finite,
                  BDF=st.integers(0, 50), WDF=st.integers(0, 500), TDF=st.integers(0, 550),
                  F=st.one_of(_finite, st.just("inf")), F_crit=_finite, significant=st.booleans(), kept=st.booleans(),
                  weight=_finite)
_tables = st.builds(ContextTable, context=st.text(min_size=1, max_size=8), action=st.text(max_size=8),
                    demonstrations=st.integers(0, 9), samples=st.lists(st.integers(0, 99), max_size=4).map(tuple),
                    F_crit=_finite, rows=st.lists(_rows, max_size=3).map(tuple), goal=st.text(max_size=8),
                    attention=st.one_of(st.none(), st.text(max_size=8)),
                    demonstrations_used=st.lists(st.integers(1, 9), max_size=4).map(tuple))


def _as_version2(event: events.Base, field: str) -> bytes:
    """The event as version 2 wrote it: `field` as JSON text (an infinite F as "inf"), no names."""
    raw = msgspec.to_builtins(event)
    raw.pop("names", None)
    if field in raw:
        raw[field] = msgspec.json.encode(raw[field], order="deterministic").decode()
    return msgspec.json.encode(raw, order="deterministic")


@given(tables=st.lists(_tables, max_size=3).map(tuple))
def test_contexts_learned_tables_upcast_to_the_typed_tables(tables):
    event = events.ContextsLearned(cause=5, goals=("g",), contexts=tuple(t.context for t in tables), tables=tables)
    assert upcast.Upcaster().decode_event(_as_version2(event, "tables")) == event


@given(scores=st.dictionaries(st.text(max_size=8), _finite, max_size=4), primed=st.booleans())
def test_goal_selected_scores_upcast_and_the_first_network_is_named(scores, primed):
    network = NetworkState(time_ns=1, nodes=(0, 3), activation=(0.5, 1.0)) if primed else None
    event = events.GoalSelected(cause=3, goal="g", explicit=False, scores=scores, network=network)
    caster = upcast.Upcaster()
    first = caster.decode_event(_as_version2(event, "scores"))
    assert first == msgspec.structs.replace(event, names=upcast.V2_NODE_NAMES if primed else ())
    assert caster.decode_event(_as_version2(event, "scores")) == event  # named once per journal


def test_an_unchanged_event_and_an_input_upcast_as_they_were():
    said = events.Said(cause=2, text="Ok.", to="human")
    assert upcast.Upcaster().decode_event(codec.encode(said)) == said
    entry = next(e for e in read_journal(VERSION2 / "handover").entries if e.is_input)
    assert entry.record.v == SCHEMA_VERSION and b'"v":2' not in entry.data


_names = st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True).filter(_no_old_point)
_edits = st.one_of(st.builds(Forget, object=_names), st.builds(OnlyConsider, object=_names),
                   st.builds(AlsoConsider, relation=st.builds(Relation, name=st.from_regex(r"[A-Z][a-z_]{0,8}", fullmatch=True),
                                                              a=_names, b=_names)))


def _version2_edit_text(edit) -> str:
    """How version 2 wrote a goal edit (engine/tasks/subsystem.py's edit_text at 178b446)."""
    if isinstance(edit, Forget):
        return f"forget({edit.object})"
    if isinstance(edit, AlsoConsider):
        return f"also_consider({edit.relation})"
    return f"only_consider({edit.object})"


@given(edit=_edits, retracted=st.booleans())
def test_a_goal_edit_upcasts_from_its_text_form(edit, retracted):
    event = events.TaskGoalClarified(cause=9, task="t", object="o", edit=edit, clarification=2,
                                     before=(Relation("On", "a", "b"),), retracted=retracted)
    text = _version2_edit_text(edit)
    raw = msgspec.to_builtins(event)
    raw["before"] = ["On(a,b)"]  # as versions 2 and 3 wrote it
    raw.pop("retracted", None)
    raw["edit"] = f"retract({text})" if retracted else text
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw)) == event


@pytest.mark.parametrize("text", ["", "forget(", "forget(a,b)", "remember(cup)", "also_consider(cup)"])
def test_a_goal_edit_that_is_no_edit_is_a_record_that_does_not_decode(text):
    raw = {"kind": "task_goal_clarified", "cause": 1, "task": "t", "object": "o", "edit": text, "clarification": 1}
    with pytest.raises(msgspec.ValidationError):
        upcast.Upcaster().decode_event(msgspec.json.encode(raw))


def _no_conjunction(term) -> bool:
    """A term that is no conjunction anywhere (one of fewer than two conjuncts has no text of its own)."""
    return not isinstance(term, Predicate) or (term.name != "and" and all(_no_conjunction(a) for a in term.args))


@given(parse=st.lists(terms.filter(_no_conjunction), max_size=3).map(tuple), ok=st.booleans())
def test_a_parse_upcasts_from_its_text_form_to_its_terms(parse, ok):
    event = events.UtteranceParsed(cause=1, speaker="human", text="grab it and then look up", ok=ok, semantics=parse)
    raw = msgspec.to_builtins(event)
    raw.pop("semantics", None)
    if parse:
        raw["semantics"] = " ; ".join(str(t) for t in parse)  # as version 2 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw)) == event


def test_a_parse_whose_text_is_no_term_is_a_record_that_does_not_decode():
    raw = {"kind": "utterance_parsed", "cause": 1, "speaker": "human", "text": "x", "ok": True, "semantics": "grab(("}
    with pytest.raises(msgspec.ValidationError):
        upcast.Upcaster().decode_event(msgspec.json.encode(raw))


_commands = st.builds(Command, name=st.sampled_from(sorted(COMMAND_NAMES)),
                      args=st.lists(terms.filter(_no_conjunction), max_size=3).map(tuple))


@given(command=_commands, act=st.sampled_from(["INSTRUCT", "QUESTION", "STATEMENT"]))
def test_a_command_upcasts_from_its_text_form_and_from_its_term(command, act):
    event = events.CommandUnderstood(cause=4, act=act, speaker="human", command=command)
    raw = msgspec.to_builtins(event)
    raw["command"] = str(command)  # as version 2 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), version=2) == event
    raw["command"] = msgspec.to_builtins(command.term)  # as version 3 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), version=3) == event


@given(command=_commands)
def test_a_refused_task_command_upcasts_from_its_text_form(command):
    event = events.TaskCommandRefused(cause=4, command=command, reason="I am not learning a task", mode="idle")
    raw = msgspec.to_builtins(event) | {"command": str(command)}  # as versions 2 and 3 wrote it
    for version in (2, 3):
        assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), version=version) == event


@given(term=st.one_of(st.none(), terms.filter(_no_conjunction)))
def test_resolved_semantics_and_a_follow_up_upcast_from_their_text_form(term):
    resolved = events.ReferencesResolved(cause=2, status="resolved", semantics=term)
    follow_up = events.FollowUpResolved(cause=2, way="repeat", command=term)
    for event, field in ((resolved, "semantics"), (follow_up, "command")):
        raw = msgspec.to_builtins(event) | {field: "" if term is None else str(term)}  # as version 3 wrote it
        assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), version=3) == event


_relations = st.lists(st.builds(Relation, name=st.from_regex(r"[A-Z][a-z_]{0,8}", fullmatch=True),
                                a=_names, b=_names), max_size=3).map(tuple)


@given(goal=_relations, satisfied=_relations, unsatisfied=_relations)
def test_the_task_learners_relations_upcast_from_their_text_form(goal, satisfied, unsatisfied):
    cases = (events.TaskExecutionStarted(cause=1, task="t", order=("a",), goal=goal),
             events.TaskPlacementChosen(cause=1, task="t", object="a", position=(0.0, 0.0, 0.0), satisfied=satisfied,
                                        unsatisfied=unsatisfied),
             events.TaskDemonstrationEnded(cause=1, task="t", demonstrations=1, changed=satisfied, goal=goal,
                                           dropped=unsatisfied))
    for event in cases:
        raw = {k: [f"{r['name']}({r['a']},{r['b']})" for r in v] if isinstance(v, tuple) and v and isinstance(v[0], dict)
               else v for k, v in msgspec.to_builtins(event).items()}  # as version 3 wrote them: name(a,b)
        assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), version=3) == event


@pytest.mark.parametrize("raw", [
    {"kind": "command_understood", "cause": 1, "act": "INSTRUCT", "speaker": "h", "command": {"type": "var", "name": "X"}},
    {"kind": "command_understood", "cause": 1, "act": "INSTRUCT", "speaker": "h", "command": {"type": "const", "name": "juggle"}},
    {"kind": "task_command_refused", "cause": 1, "command": "forget((", "reason": "r", "mode": "idle"},
    {"kind": "task_execution_started", "cause": 1, "task": "t", "goal": ["On(a)"]},
    {"kind": "task_execution_started", "cause": 1, "task": "t", "goal": ["On"]},
])
def test_a_version3_record_that_is_none_of_todays_does_not_decode(raw):
    with pytest.raises(msgspec.ValidationError):
        upcast.Upcaster().decode_event(msgspec.json.encode(raw), version=3)


def test_the_version3_commands_and_relations_read_typed():
    entries = read_journal(VERSION3 / "cleanup").entries
    commands = [e.record.command for e in entries if isinstance(e.record, events.CommandUnderstood)]
    assert commands and all(isinstance(c, Command) for c in commands)
    assert {c.name for c in commands} >= {"startTaskLearning", "moveOn", "forget"}
    clarified = [e.record for e in entries if isinstance(e.record, events.TaskGoalClarified)]
    assert clarified and all(isinstance(r, Relation) for e in clarified for r in e.before + e.after + e.goal)


# -- version 4 to 5: the goal manager's terms and steps --------------------------------------

def _version4(raw: dict) -> bytes:
    return msgspec.json.encode(raw)


@given(term=terms, facts=st.lists(terms, max_size=3))
def test_the_goal_managers_terms_upcast_from_their_text_forms(term, facts):
    caster = upcast.Upcaster()
    submitted = caster.decode_event(_version4({"kind": "goal_submitted", "cause": 1, "goal": str(term), "by": "human"}), 4)
    assert submitted == events.GoalSubmitted(cause=1, goal=term, by="human")
    checked = caster.decode_event(_version4({"kind": "condition_checked", "cause": 1, "goal_id": 2, "condition": str(term),
                                             "role": "pre", "holds": True, "how": "observed"}), 4)
    assert checked.condition == term
    changed = caster.decode_event(_version4({"kind": "facts_changed", "cause": 1, "added": [str(f) for f in facts],
                                             "removed": [str(term)]}), 4)
    assert changed.added == tuple(facts) and changed.removed == (term,)


_actors = st.from_regex(r"[a-z?][a-z0-9_]{0,8}", fullmatch=True).filter(_no_old_point)  # an agent id or ?actor
_values = st.from_regex(r"[a-z?][a-z0-9_.]{0,8}", fullmatch=True).filter(_no_old_point)  # a name, a number


@given(actor=_actors, name=_names, args=st.lists(_values, max_size=4).map(tuple))
def test_a_bound_step_upcasts_from_its_text_form(actor, name, args):
    from schemas.scripts import Step

    step = Step(atom(actor), name, tuple(map(atom, args)))
    raw = {"kind": "step_succeeded", "cause": 1, "goal_id": 2, "step": f"{actor}.{name}({','.join(args)})", "observed": True}
    assert upcast.Upcaster().decode_event(_version4(raw), 4) == events.StepSucceeded(cause=1, goal_id=2, step=step,
                                                                                     observed=True)


def test_an_observer_that_is_no_predicate_is_left_out_as_todays_decider_leaves_it():
    raw = {"kind": "adapter_joined", "cause": 1, "adapter": "sim", "primitives": ["look"],
           "observers": ["touching(?x,?y)", "not a term", "visible"]}
    joined = upcast.Upcaster().decode_event(_version4(raw), 4)
    assert [str(o) for o in joined.observers] == ["touching(?x,?y)"]


LEARNED = """action pass_me(?object)
  args ?object
  effect holding(human,?object)
  self.graspObject(?object)
  if not(holding(human,?object))
    self.giveObject(human,?object)
  end
end"""


def test_the_text_copies_of_learned_steps_and_actions_go_and_taken_back_steps_and_forgotten_actions_are_typed():
    from engine.goals.scripts import parse_script
    from schemas.scripts import Step

    script = parse_script(LEARNED)
    step, conditional = script.body
    definitions = msgspec.to_builtins(script)
    caster = upcast.Upcaster()
    v4 = {"kind": "step_learned", "cause": 1, "name": "pass_me", "step": step.text(), "args": ["?object"],
          "definition": {"type": "step", "actor": "self", "name": "graspObject", "args": ["?object"]}}
    assert caster.decode_event(_version4(v4), 4) == events.StepLearned(cause=1, name="pass_me", definition=step,
                                                                         args=("?object",))
    older = {k: v for k, v in v4.items() if k != "definition"}  # a record with the text alone
    assert caster.decode_event(_version4(older), 4).definition == Step(Constant("self"), "graspObject", (Variable("?object"),))
    learned = caster.decode_event(_version4({"kind": "action_learned", "cause": 1, "name": "pass_me", "script": LEARNED}), 4)
    assert learned == events.ActionLearned(cause=1, name="pass_me", definition=script)
    assert msgspec.to_builtins(learned.definition) == definitions
    taken_back = caster.decode_event(_version4({"kind": "step_retracted", "cause": 1, "name": "pass_me",
                                                "step": "if not(holding(human,?object))\n  self.giveObject(human,?object)\nend"}), 4)
    assert taken_back.step == conditional
    forgotten = caster.decode_event(_version4({"kind": "action_forgotten", "cause": 1, "name": "pass_me", "script": LEARNED}), 4)
    assert forgotten.script == script
    with pytest.raises(msgspec.ValidationError):
        caster.decode_event(_version4({"kind": "step_retracted", "cause": 1, "name": "pass_me", "step": "no step"}), 4)


def test_the_pairs_of_contexts_learned_upcast_from_their_text():
    from schemas.contexts import Disconnected, NotLearned

    raw = {"kind": "contexts_learned", "cause": 1, "goals": ["Clear Rubble"], "disconnected": ["Find Human: Kate"],
           "not_learned": ["Report: shown once: two demonstrations are needed"]}
    learned = upcast.Upcaster().decode_event(_version4(raw), 4)
    assert learned.disconnected == (Disconnected("Find Human", "Kate"),)
    assert learned.not_learned == (NotLearned("Report", "shown once: two demonstrations are needed"),)


# -- version 5 to 6: claims, purposes and plans ------------------------------------------------

_pieces = st.text(st.characters(blacklist_characters="(),", blacklist_categories=("Cs",)), max_size=8)  # "", "it's"


@given(name=st.sampled_from(["sees", "there", "told", "describes"]), pieces=st.lists(_pieces, min_size=1, max_size=3))
def test_a_claim_the_robot_wrote_upcasts_to_its_constants_as_written(name, pieces):
    claim = fact(name, *pieces)
    raw = {"kind": "claim_judged", "cause": 1, "speaker": "human", "claim": f"{name}({','.join(pieces)})",
           "judged": "believed"}  # as version 5 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), 5) == events.ClaimJudged(
        cause=1, speaker="human", claim=claim, judged="believed")


@given(claim=terms.filter(lambda t: _no_conjunction(t) and getattr(t, "name", "") not in ("sees", "there", "told",
                                                                                        "describes")))
def test_a_persons_claim_upcasts_to_its_term(claim):
    raw = {"kind": "claim_judged", "cause": 1, "speaker": "human", "claim": str(claim), "judged": "agreed"}
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), 5).claim == claim


@given(kind=st.sampled_from(["goal", "if", "wait"]), condition=terms.filter(_no_conjunction), done=st.booleans(),
       words=st.from_regex(r"[A-Za-z_.!?']{1,12}", fullmatch=True), tutor=st.text(max_size=8))
def test_a_goals_purpose_upcasts_from_its_tag(kind, condition, done, words, tutor):
    def purpose(tag: str):
        raw = {"kind": "goal_submitted", "cause": 1, "goal": ["c", "g"], "by": "human", "purpose": tag}
        return upcast.Upcaster().decode_event(msgspec.json.encode(raw), 5).purpose

    assert purpose(f"{kind} step{'' if done else ' not done'}: {condition}") == TaughtStep(kind, condition, done)
    assert purpose(f"said step not done: {words}") == TaughtStep("said", Constant(words), done=False)
    assert purpose(f"teleop {tutor}") == Teleoperation(tutor)
    assert purpose("carry") == "carry" and purpose("continue") == "continue"


_objects = st.lists(_names, min_size=1, max_size=5, unique=True)


@given(objects=_objects, data=st.data())
def test_a_plan_upcasts_from_its_indented_text_to_the_plan_it_printed(objects, data):
    from engine.transparency.plans import learn_plan, plan_text

    demos = data.draw(st.lists(st.permutations(objects), min_size=1, max_size=3))
    objectives = {o: data.draw(st.lists(st.builds(Relation, name=st.sampled_from(["Left_Of", "On_Top_Of"]), a=st.just(o),
                                                  b=st.sampled_from(objects)), max_size=2)) for o in objects}
    plan = learn_plan(demos, objectives)
    raw = {"kind": "task_demonstration_ended", "cause": 1, "task": "t", "demonstrations": len(demos),
           "plan": plan_text(plan)}  # as version 5 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw), 5).plan == plan


# -- version 6 to 7: seed 001's carrying steps ---------------------------------------------------

_entities = st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True).filter(_no_old_point)  # a network node: safe_sign
def _fixed(v: float) -> str:
    return ("m" if v < 0 else "") + f"{abs(v):.3f}"


def version6_point(x: float, y: float) -> str:
    """A ground point as versions 2-7 named it (engine/contexts/carrying.py at 8df8eb5): xy_8.200_m3.000."""
    return f"xy_{_fixed(x)}_{_fixed(y)}"


# a thing as version 6 named it, and as today names it (a point's name changed in version 8)
_things = st.one_of(_entities.map(lambda e: (e, e)),
                    st.tuples(st.floats(-50, 50), st.floats(-50, 50)).map(
                        lambda p: (version6_point(*p), point_name(round(p[0], 3), round(p[1], 3)))))


@given(primitive=st.sampled_from(["goToLocation", "grip", "release"]), things=_things,
       phase=st.sampled_from(["stroll", "reach", "grab", "carry", "release"]), goal_id=st.integers(1, 9999))
def test_a_carrying_step_upcasts_from_its_text_to_the_goal_it_submits(primitive, things, phase, goal_id):
    written, today = things
    step = goal_of(primitive, "self", today)
    text = f"{primitive}(self,{written})"  # as version 6 wrote it (engine/contexts/carrying.py at 1bc5ec2)
    caster = upcast.Upcaster()
    chosen = {"kind": "context_step_chosen", "cause": 1, "goal": "g", "context": "c", "phase": phase, "object": "o",
              "step": text}
    assert caster.decode_event(msgspec.json.encode(chosen), 6).step == step
    preempted = {"kind": "context_preempted", "cause": 1, "goal": "g", "context": "c", "step": text,
                 "goal_id": goal_id, "because": "attention_gone"}
    assert caster.decode_event(msgspec.json.encode(preempted), 6).step == step
    running = Carrying(goal="g", remaining=("c",), phase=phase, step=step, goal_id=goal_id)
    raw = {"kind": "carrying_updated", "cause": 1, "carrying": msgspec.to_builtins(running) | {"step": text}}
    assert caster.decode_event(msgspec.json.encode(raw), 6) == events.CarryingUpdated(cause=1, carrying=running)


def test_a_carrying_without_a_step_and_a_step_that_is_no_term_upcast_as_version_6_meant():
    caster = upcast.Upcaster()
    between = {"kind": "carrying_updated", "cause": 1, "carrying": {"goal": "g", "remaining": ["c"], "step": ""}}
    assert caster.decode_event(msgspec.json.encode(between), 6).carrying == Carrying(goal="g", remaining=("c",))
    ended = {"kind": "carrying_updated", "cause": 1}
    assert caster.decode_event(msgspec.json.encode(ended), 6).carrying is None
    for step in ("", "goToLocation(self,"):
        raw = {"kind": "context_step_chosen", "cause": 1, "goal": "g", "context": "c", "phase": "reach", "object": "o",
               "step": step}
        with pytest.raises(msgspec.ValidationError):
            caster.decode_event(msgspec.json.encode(raw), 6)


def test_the_version6_carrying_steps_read_as_the_goals_they_submitted():
    entries = read_journal(VERSION6 / "rubble").entries
    chosen = [e.record for e in entries if isinstance(e.record, events.ContextStepChosen)]
    submitted = [e.record.goal for e in entries if isinstance(e.record, events.GoalSubmitted)
                 and e.record.purpose == "carry"]
    assert chosen and [c.step for c in chosen] == submitted
    assert {c.phase for c in chosen} == {"stroll", "reach", "grab", "carry", "release"}
    preempted = [e.record.step for e in entries if isinstance(e.record, events.ContextPreempted)]
    assert preempted and set(preempted) <= set(submitted)


# -- version 7 to 8: a script step's actor and arguments are terms; one name for a point ------------

_step_terms = st.one_of(terms, st.builds(Predicate, _names, st.just(())))  # a condition may have no arguments


def _as_version7(node) -> list:
    """A script node as version 7 wrote it: a step's actor and arguments their text forms."""
    if isinstance(node, Step):
        return ["step", str(node.actor), node.name, [str(a) for a in node.args]]
    return node


@given(actor=st.one_of(_actors.map(atom)), name=_names, args=st.lists(_step_terms, max_size=4).map(tuple))
def test_a_script_step_and_a_bound_step_upcast_from_their_text_to_terms(actor, name, args):
    step = Step(actor, name, args)
    caster = upcast.Upcaster()
    learned = {"kind": "step_learned", "cause": 1, "name": "poke", "definition": _as_version7(step), "args": []}
    assert caster.decode_event(msgspec.json.encode(learned), 7).definition == step
    succeeded = {"kind": "step_succeeded", "cause": 1, "goal_id": 2, "step": _as_version7(step), "observed": True}
    assert caster.decode_event(msgspec.json.encode(succeeded), 7).step == step
    script = Script(name="poke", params=("?actor",), body=(IfElse(Predicate("ready", ()), then=(step,)),
                                                            RepeatUntil(body=(step,), until=Predicate("done", ()))))
    raw = msgspec.to_builtins(script)
    raw["body"] = [["if", raw["body"][0][1], [_as_version7(step)]], ["repeat", [_as_version7(step)], raw["body"][1][2]]]
    assert caster.decode_event(msgspec.json.encode({"kind": "action_learned", "cause": 1, "name": "poke",
                                                    "definition": raw}), 7).definition == script


def test_a_condition_a_frame_was_given_upcasts_to_its_predicate_and_a_name_stays_a_name():
    condition = Predicate("holding", (Constant("self"), Constant("cup")))
    told = Step(Constant("self"), "tellCan", (Constant("no"), Constant("graspObject"), Constant("cup"), condition))
    frame = Frame(kind="operator", name="tellCan", actor="self", args=("no", "graspObject", "cup", condition),
                  bindings={"?object": "cup"}, nodes=(told,))
    active = Active(goal_id=3, goal=Predicate("askCan", (Constant("self"), Constant("graspObject"), Constant("cup"))),
                    by="human", stack=(frame,))
    raw = {"kind": "goal_progressed", "cause": 1, "goal_id": 3, "active": msgspec.to_builtins(active)}
    written = raw["active"]["stack"][0]
    written["args"], written["nodes"] = ["no", "graspObject", "cup", str(condition)], [_as_version7(told)]
    upcast_ = upcast.Upcaster().decode_event(msgspec.json.encode(raw), 7)
    assert upcast_.active == active and upcast_.active.stack[0].args[:3] == ("no", "graspObject", "cup")


_metres = st.floats(-9.999, 9.999, allow_nan=False)


def _stripped(v: float) -> str:  # engine/goals/placing.py's location_atom at 8df8eb5
    text = f"{abs(v):.3f}".rstrip("0").rstrip(".") or "0"
    return ("m" + text) if v < 0 and text != "0" else text


@given(x=_metres, y=_metres, z=_metres)
def test_a_point_named_in_any_of_version_7s_forms_is_named_as_today_wherever_it_is(x, y, z):
    ground = point_name(round(x, 3), round(y, 3))
    pointed = point_name(round(x, 3), round(y, 3), round(z, 3))
    assert point_of(pointed) == pytest.approx((x, y, z), abs=0.0006)
    caster = upcast.Upcaster()
    stroll = {"kind": "goal_submitted", "cause": 1, "goal": ["p", "goToLocation", [["c", "self"], ["c", version6_point(x, y)]]],
              "by": "engine"}
    assert caster.decode_event(msgspec.json.encode(stroll), 7).goal == Predicate("goToLocation", (Constant("self"), Constant(ground)))
    for written in (f"xyz_{_fixed(x)}_{_fixed(y)}_{_fixed(z)}", f"xyz_{_stripped(x)}_{_stripped(y)}_{_stripped(z)}"):
        requested = {"kind": "action_requested", "cause": 1, "request_id": 1, "goal_id": 2, "adapter": "sim",
                     "actor": "self", "name": "pointTo", "args": [written]}
        assert caster.decode_event(msgspec.json.encode(requested), 7).args == (pointed,)
    said = {"kind": "said", "cause": 1, "text": f"I went to {version6_point(x, y)}."}  # words are not renamed
    assert caster.decode_event(msgspec.json.encode(said), 7).text == said["text"]


def test_the_version7_journals_read_with_terms_in_their_steps_and_todays_point_names():
    handover = read_journal(VERSION7 / "handover").entries
    learned = [e.record.definition for e in handover if isinstance(e.record, events.StepLearned)]
    assert learned and all(isinstance(s.actor, (Constant, Variable)) for s in learned)
    assert any(isinstance(a, Variable) for s in learned for a in s.args)
    rubble = read_journal(VERSION7 / "rubble").entries
    strolls = [e.record.goal.args[1].name for e in rubble if isinstance(e.record, events.GoalSubmitted)
               and e.record.goal.name == "goToLocation" and e.record.goal.args[1].name.startswith("xy")]
    assert strolls and all(point_of(s) is not None and point_name(*point_of(s)) == s for s in strolls)
    cleanup = read_journal(VERSION7 / "cleanup").entries
    pointed = [e.record.args[-1] for e in cleanup if isinstance(e.record, events.ActionRequested) and e.record.name == "pointTo"]
    assert pointed and all(is_point(p) and point_name(*point_of(p)) == p for p in pointed)  # written xyz_m0.053_m0.083_0.020


# -- version 8 to 9: a capability advert's conditions and observers are terms; a judged word's command --

def _as_version8_advert(advert: inputs.Capabilities, source: str = "sim", input_id: int = 1) -> bytes:
    """An advert as version 8 wrote it: each precondition, effect and observer its text form."""
    body = msgspec.to_builtins(advert)
    for spec in body.get("primitives", ()):
        for field in ("preconditions", "effects"):
            if field in spec:
                spec[field] = [str(msgspec.convert(t, Term)) for t in spec[field]]
    for observer in body.get("observers", ()):
        observer["predicate"] = str(msgspec.convert(observer["predicate"], Predicate))
    return msgspec.json.encode({"source": source, "input_id": input_id, "body": body, "v": 8})


_predicates = terms.filter(lambda t: isinstance(t, Predicate) and t.name != "and")
_specs = st.builds(inputs.PrimitiveSpec, name=_names, args=st.lists(_names.map(lambda n: "?" + n), max_size=3).map(tuple),
                   preconditions=st.lists(terms, max_size=3).map(tuple), effects=st.lists(terms, max_size=3).map(tuple))


@given(primitives=st.lists(_specs, max_size=3).map(tuple), observed=st.lists(_predicates, max_size=4).map(tuple))
def test_a_capability_advert_upcasts_from_its_text_to_terms(primitives, observed):
    advert = inputs.Capabilities(adapter="sim", primitives=primitives,
                                 observers=tuple(inputs.ObserverSpec(p) for p in observed))
    record = upcast.Upcaster().decode_input(_as_version8_advert(advert), version=8)
    assert record == inputs.Input(source="sim", input_id=1, body=advert)
    assert codec.decode_input(codec.encode(record)) == record  # and it is an input today's engine takes


def test_an_advert_observer_that_is_no_predicate_is_left_out_and_a_condition_that_is_no_term_does_not_decode():
    body = {"kind": "capabilities", "adapter": "sim", "observers": [{"predicate": "touching(?x,?y)"},
                                                                    {"predicate": "not a term"}, {"predicate": "visible"}]}
    raw = {"source": "sim", "input_id": 1, "body": body, "v": 8}
    record = upcast.Upcaster().decode_input(msgspec.json.encode(raw), version=8)
    assert [str(o.predicate) for o in record.body.observers] == ["touching(?x,?y)"]
    raw["body"] = {"kind": "capabilities", "adapter": "sim",
                   "primitives": [{"name": "look", "args": ["?actor"], "preconditions": ["looking(?actor"]}]}
    with pytest.raises(msgspec.ValidationError):
        upcast.Upcaster().decode_input(msgspec.json.encode(raw), version=8)


@given(command=_predicates, words=st.from_regex(r"[a-z]{1,8}( [a-z]{1,8}){0,4}", fullmatch=True),
       judged=st.sampled_from(["suggested", "ignored"]))
def test_a_judged_words_command_upcasts_to_its_term_and_words_stay_words(command, words, judged):
    def judged_as(text: str) -> events.WordJudged:
        raw = {"kind": "word_judged", "cause": 1, "word": "w", "judged": judged, "action": "look", "command": text}
        return upcast.Upcaster().decode_event(msgspec.json.encode(raw), 8)

    assert judged_as(str(command)) == events.WordJudged(cause=1, word="w", judged=judged, action="look", command=command)
    assert judged_as(words) == events.WordJudged(cause=1, word="w", judged=judged, action="look", reworded=words)
    assert judged_as("") == events.WordJudged(cause=1, word="w", judged=judged, action="look")


def test_the_version8_journals_read_with_terms_in_their_adverts_and_judged_words():
    handover = read_journal(VERSION8 / "handover").entries
    adverts = [e.record.body for e in handover if e.is_input and isinstance(e.record.body, inputs.Capabilities)]
    grasp = next(p for a in adverts for p in a.primitives if p.name == "graspObject")
    assert grasp.preconditions == (Predicate("reachable", (Variable("?actor"), Variable("?object"))),)
    assert Predicate("holding", (Variable("?actor"), Variable("?object"))) in grasp.effects
    rubble = read_journal(VERSION8 / "rubble").entries
    observers = [o.predicate for e in rubble if e.is_input and isinstance(e.record.body, inputs.Capabilities)
                 for o in e.record.body.observers]
    assert Predicate("at", (Variable("?x"), Variable("?y"))) in observers
    judged = [e.record for e in read_journal(VERSION8 / "words").entries if isinstance(e.record, events.WordJudged)]
    assert {w.judged for w in judged} == {"named", "suggested", "ignored"}
    assert [w.reworded for w in judged if w.reworded] == ["pick up the cup"]
    assert [str(w.command) for w in judged if w.judged == "ignored"] == ["moveObject(self,object_0,up)", "look(self,right)"]
    mug = next(w for w in judged if w.word == "mug")
    assert isinstance(mug.command, Predicate) and mug.command.name == "INSTRUCT"


# -- version 9 to 10: an observed report's facts are predicates ----------------------------------

def _as_version9_report(report: inputs.Observed, texts: tuple[str, ...] = ()) -> bytes:
    """An observed report as version 9 wrote it: each fact its text form (and `texts`, text that is none)."""
    body = msgspec.to_builtins(report) | {"facts": [str(f) for f in report.facts] + list(texts)}
    return msgspec.json.encode({"source": "sim", "input_id": 3, "body": body, "time_ns": 5, "v": 9})


_facts = st.builds(lambda name, args: Predicate(name, tuple(args)), _names, st.lists(_names.map(atom), min_size=1, max_size=3))


@given(facts=st.lists(_facts, max_size=6, unique=True).map(tuple),
       no_terms=st.lists(st.sampled_from(["holding(self,", "not a fact", "", "visible(cup))"]), max_size=2).map(tuple))
def test_an_observed_reports_facts_upcast_from_their_text_to_predicates(facts, no_terms):
    report = inputs.Observed(predicates=("holding", "visible"), things=("self", "cup"), facts=facts)
    record = upcast.Upcaster().decode_input(_as_version9_report(report, no_terms), version=9)
    assert record == inputs.Input(source="sim", input_id=3, body=report, time_ns=5)  # the text that is none left out
    assert codec.decode_input(codec.encode(record)) == record


def test_the_version9_journals_read_with_predicates_in_their_observed_reports_and_believe_as_before():
    for name in ("handover", "role_swap", "rubble"):
        read = read_journal(VERSION9 / name)
        reports = [e.record.body for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Observed)]
        assert reports and all(isinstance(f, Predicate) for r in reports for f in r.facts)
        believed = app.fold_entries(read.entries).world.facts
        observed = {f for e in read.entries if isinstance(e.record, events.FactsChanged) and e.record.how == "observed"
                    for f in e.record.added}
        assert observed and {f for f in believed if believed[f] == "observed"} <= observed
    handover = [e.record.body for e in read_journal(VERSION9 / "handover").entries
                if e.is_input and isinstance(e.record.body, inputs.Observed)]
    assert Predicate("holding", (Constant("human"), Constant("plate"))) in handover[-1].facts


# -- version 9 to 10: a knowledge input's scripts are scripts ------------------------------------

_params = st.lists(_names.map(lambda n: "?" + n), min_size=1, max_size=3, unique=True)


@st.composite
def _scripts(draw) -> Script:
    params = tuple(draw(_params))
    steps = draw(st.lists(st.builds(lambda name, args: Step(Variable(params[0]), name, tuple(args)), _names,
                                    st.lists(st.sampled_from(params).map(Variable) | _names.map(Constant), max_size=2)),
                          min_size=1, max_size=3))
    effects = draw(st.lists(st.builds(lambda name, p: Predicate(name, (Variable(p),)), _names, st.sampled_from(params)),
                            max_size=2))
    return Script(name=draw(_names), params=params, args=params, effects=tuple(effects), body=tuple(steps))


def _as_version9_knowledge(scripts, texts: tuple[str, ...] = ()) -> bytes:
    """A knowledge input as version 9 wrote it: each script its text form (and `texts`, text that is none)."""
    body = {"kind": "knowledge", "origin": "taught.asl", "scripts": [to_text(s) for s in scripts] + list(texts)}
    return msgspec.json.encode({"source": "engine", "input_id": 1, "body": body, "v": 9})


@given(scripts=st.lists(_scripts(), max_size=3).map(tuple),
       no_scripts=st.lists(st.sampled_from(["action broken(?actor\nend\n", "", "not a script"]), max_size=2).map(tuple))
def test_a_knowledge_inputs_scripts_upcast_from_their_text_to_scripts(scripts, no_scripts):
    record = upcast.Upcaster().decode_input(_as_version9_knowledge(scripts, no_scripts), version=9)
    assert record.body.origin == "taught.asl" and record.body.scripts == scripts
    # the text that is none kept with why, so that the rejection its decider journaled is decided again
    assert tuple(u.text for u in record.body.unread) == no_scripts and all(u.reason for u in record.body.unread)
    assert codec.decode_input(codec.encode(record)) == record


def test_the_version9_role_swap_starts_from_the_scripts_the_handover_learned():
    knowledge = [e.record.body for e in read_journal(VERSION9 / "role_swap").entries
                 if e.is_input and isinstance(e.record.body, inputs.Knowledge)]
    learned = app.fold_entries(read_journal(VERSION9 / "handover").entries).goals.scripts
    assert len(knowledge) == 1 and knowledge[0].scripts and all(isinstance(s, Script) for s in knowledge[0].scripts)
    assert {s.name: s for s in knowledge[0].scripts} == learned


def test_a_version9_segments_events_are_read_as_todays_and_decode_as_the_upcast_would():
    """Version 9 to 10 changed only inputs, so a version-9 segment's events skip the raw pass (five to
    seven times faster to read); each decodes to what the upcast of every change would give."""
    from mcap.reader import make_reader

    _, decode_event = upcast.Upcaster().decoders(9)
    assert decode_event == upcast._event_decoder.decode
    compared = 0
    for segment in sorted(VERSION9.glob("*/segment-*.mcap")):
        with open(segment, "rb") as f:
            for _, channel, message in make_reader(f).iter_messages():
                if channel.topic.split("/")[-1] in ("inputs", "input"):
                    continue
                try:
                    slow = upcast.Upcaster().decode_event(message.data, version=9)
                except msgspec.ValidationError:
                    continue
                assert decode_event(message.data) == slow, (segment, message.sequence)
                compared += 1
    assert compared > 1000
    assert upcast.Upcaster().decoders(8)[1] != upcast._event_decoder.decode  # version 8's events still change
