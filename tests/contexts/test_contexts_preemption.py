"""A running context's step cut short (seed 001: "As long as the conditions are still
satisfied, the associated behavior primitive will be executed"): when a re-check at the reader's
read-outs shows the context's effect already holds, its object of attention gone or turned up,
or another goal's context is asked for, the contexts subsystem asks the goal manager to cancel
the step's goal, and when it ends cancelled chooses the next context. Deciders and folds here;
through the engine and the SAPIEN world in `test_rubble_session.py`."""

from __future__ import annotations

import msgspec
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.contexts import carrying
from engine.contexts import projection as contexts_view
from engine.contexts import subsystem as contexts
from engine.contexts.actions import Seen, Situation
from studies.rubble.experiment import GOAL, REPORT_GOAL, teach_rubble
from common.term_syntax import parse_term
from schemas import events, inputs
from schemas.contexts import Carrying

from tests.contexts.test_contexts_seed_protocol import _read_out, _state
from engine.settings import Settings

DECIDERS = contexts.subsystem(Settings()).deciders  # as the engine's, acting as "self"

FIND = ("Find Human", "Get Rubble", "Move Rubble")
TICK = 200_000_000  # the reader reads every 0.2 s


@pytest.fixture(scope="module")
def learned():
    return teach_rubble(2, 0).state


def _value(learned, c: Carrying, **fields):
    return msgspec.structs.replace(contexts_view.initial(), learning=learned, carrying=c, **fields)


def _fold_all(value, seq, time_ns, out):
    for k, event in enumerate(out, start=seq + 1):
        fn = contexts_view.FOLDS.get(type(event))
        value = value if fn is None else fn(value, k, time_ns, event)
    return value


def _read(value, seq, time_ns, robot, seen):
    out = DECIDERS[inputs.Percepts](_state(value), seq, time_ns, _read_out(seq, time_ns, robot, seen))
    return out, _fold_all(value, seq, time_ns, out)


def _cancelled(value, seq, time_ns, goal_id):
    event = events.GoalFailed(cause=seq - 1, goal_id=goal_id, reason="I stopped.", code="cancelled")
    value = _fold_all(value, seq - 1, time_ns, [event])
    out = DECIDERS[events.GoalFailed](_state(value), seq, time_ns, event)
    return out, _fold_all(value, seq, time_ns, out)


def _kinds(out):
    return [type(e).__name__ for e in out]


# --- when a step is cut short ------------------------------------------------------------------
def _check(context="Find Human", satisfied=False, attention=""):
    return carrying.Check(context=context, satisfied=satisfied, gripper_ok=True, attention=attention)


def test_which_results_cut_which_steps_short():
    nobody = Situation(x=0.0, y=0.0, holding=None, seen=())
    john = Situation(x=0.0, y=0.0, holding=None, seen=(Seen("John", 3.0, 0.0),))
    stroll = Carrying(goal=GOAL, remaining=FIND, phase="stroll", step=parse_term("goToLocation(self,xyz_3_0_0)"), goal_id=7)
    reach = msgspec.structs.replace(stroll, phase="reach", attention="John", step=parse_term("goToLocation(self,john)"))
    grab = msgspec.structs.replace(reach, remaining=FIND[1:], phase="grab", attention="Stone1", step=parse_term("grip(self,stone1)"))
    assert carrying.preemption(stroll, _check(), nobody) == ""
    assert carrying.preemption(stroll, _check(attention="John"), john) == "attention_found"
    assert carrying.preemption(stroll, _check(satisfied=True, attention="John"), john) == "effect_holds"
    assert carrying.preemption(reach, _check(attention="John"), john) == ""
    assert carrying.preemption(reach, _check(satisfied=True, attention="John"), john) == "effect_holds"
    assert carrying.preemption(reach, _check(), nobody) == "attention_gone"
    # a grip runs to its end; a step whose goal-manager goal is not known yet is not cut short
    assert carrying.preemption(grab, _check("Get Rubble", satisfied=True, attention="Stone1"), nobody) == ""
    assert carrying.preemption(msgspec.structs.replace(reach, goal_id=0), _check(), nobody) == ""


def test_a_step_is_cut_short_when_its_effect_has_held_for_three_read_outs(learned):
    c = Carrying(goal=GOAL, remaining=FIND, phase="reach", attention="John", step=parse_term("goToLocation(self,john)"), goal_id=7)
    value = _value(learned, c)
    out, value = _read(value, 10, TICK, (0.0, 0.0), {"John": (2.5, 0.0)})
    assert _kinds(out) == ["NetworkActivated", "ContextChecked"] and not out[1].satisfied
    out, value = _read(value, 20, 2 * TICK, (1.6, 0.0), {"John": (2.5, 0.0)})  # within a metre: not yet
    assert _kinds(out) == ["NetworkActivated", "ContextChecked"] and out[1].satisfied
    out, value = _read(value, 30, 3 * TICK, (1.7, 0.0), {"John": (2.5, 0.0)})
    assert _kinds(out) == ["NetworkActivated"]
    out, value = _read(value, 40, 4 * TICK, (1.75, 0.0), {"John": (2.5, 0.0)})  # held for 0.4 s: cut short
    assert _kinds(out) == ["NetworkActivated", "ContextPreempted", "GoalCancelRequested"]
    preempted, cancel = out[1], out[2]
    assert (preempted.context, str(preempted.step), preempted.goal_id, preempted.because) == (
        "Find Human", "goToLocation(self,john)", 7, "effect_holds")
    assert (cancel.goal_id, cancel.requester) == (7, contexts.NAME)
    assert value.preempted == (7, "effect_holds", "")
    out, value = _read(value, 50, 5 * TICK, (1.75, 0.0), {"John": (2.5, 0.0)})
    assert _kinds(out) == ["NetworkActivated"]  # asked once
    # The goal ends cancelled: Find Human is done and Get Rubble starts on the stone held out.
    out, value = _cancelled(value, 61, 5 * TICK, 7)
    assert _kinds(out) == ["ContextDone", "ContextStarted", "ContextStepChosen", "CarryingUpdated", "GoalSubmitted"]
    assert out[0].context == "Find Human" and out[1].context == "Get Rubble"
    assert value.carrying.remaining == FIND[1:] and value.preempted is None


def test_a_result_that_flickers_cuts_nothing_short(learned):
    c = Carrying(goal=GOAL, remaining=FIND, phase="reach", attention="John", step=parse_term("goToLocation(self,john)"), goal_id=7)
    value = _value(learned, c)
    kinds = []
    for k, x in enumerate((1.6, 0.0, 1.6, 0.0, 1.6)):  # in reach, out, in, ...: a noisy distance
        out, value = _read(value, 10 * (k + 1), (k + 1) * TICK, (x, 0.0), {"John": (2.5, 0.0)})
        kinds += _kinds(out)
    assert "ContextPreempted" not in kinds and kinds.count("ContextChecked") == 5


def test_a_stroll_is_cut_short_when_the_object_of_attention_turns_up(learned):
    c = Carrying(goal=GOAL, remaining=FIND, phase="stroll", step=parse_term("goToLocation(self,xyz_3_0_0)"), goal_id=7,
                 stroll_anchor=(0.0, 0.0))
    value = _value(learned, c)
    for k in range(3):
        out, value = _read(value, 10 * (k + 1), (k + 1) * TICK, (0.1 * k, 0.0), {"John": (3.5, 1.0)})
    assert out[-2].because == "attention_found" and out[-2].attention == "John"
    out, value = _cancelled(value, 41, 3 * TICK, 7)
    assert _kinds(out) == ["ContextStepChosen", "CarryingUpdated", "GoalSubmitted"]
    assert (out[0].phase, str(out[0].step)) == ("reach", "goToLocation(self,john)")


def test_a_reach_whose_person_is_gone_strolls_again(learned):
    c = Carrying(goal=GOAL, remaining=FIND, phase="reach", attention="John", step=parse_term("goToLocation(self,john)"), goal_id=7)
    value = _value(learned, c, sightings=(contexts.Sighting("John", 3.0, 0.0, 0),))
    kinds = []
    for k in range(12):  # John unread from now on: he leaves the memory after a second
        out, value = _read(value, 10 * (k + 1), (k + 1) * TICK, (0.0, 0.0), {})
        kinds.append(_kinds(out))
    cut = [k for k, ks in enumerate(kinds) if "ContextPreempted" in ks]
    assert len(cut) == 1 and value.preempted[1] == "attention_gone"
    out, value = _cancelled(value, 200, 13 * TICK, 7)
    assert out[0].phase == "stroll" and value.carrying.phase == "stroll"


def test_a_stop_from_the_teacher_still_ends_the_goal(learned):
    """A cancelled goal the subsystem did not cut short (the teacher said "stop"): given up, with why."""
    c = Carrying(goal=GOAL, remaining=FIND, phase="reach", attention="John", step=parse_term("goToLocation(self,john)"), goal_id=7)
    out, value = _cancelled(_value(learned, c), 11, TICK, 7)
    assert _kinds(out) == ["CarryingAbandoned", "CarryingUpdated", "Said"] and value.carrying is None


# --- another goal's context asked for -----------------------------------------------------------
def _pursue(value, seq, time_ns, goal):
    record = inputs.Input(source="tutor", input_id=seq, time_ns=time_ns,
                          body=inputs.TutorCommand(command="pursue", args=(goal.replace(" ", "_"),)))
    out = DECIDERS[inputs.TutorCommand](_state(value), seq, time_ns, record)
    return out, _fold_all(value, seq, time_ns, out)


def test_another_goal_asked_for_cuts_the_step_short_and_its_context_runs(learned):
    """Beside a person after Find Human, "Report the Victim" is asked for: Find Victim is already
    satisfied, so Report Victim, the context competing with Get Rubble (seed Fig. 9), runs."""
    c = Carrying(goal=GOAL, remaining=FIND[1:], done=FIND[:1], phase="stroll", step=parse_term("goToLocation(self,xyz_1_0_0)"),
                 goal_id=9, stroll_anchor=(0.0, 0.0))
    value = _value(learned, c)
    _, value = _read(value, 10, TICK, (0.0, 0.0), {"Kate": (0.8, 0.0)})
    out, value = _pursue(value, 20, 2 * TICK, REPORT_GOAL)
    assert _kinds(out) == ["GoalSelected", "Said", "ContextPreempted", "GoalCancelRequested"]
    assert out[0].goal == REPORT_GOAL and out[0].skipped == ("Find Victim",) and out[0].pending == ("Report Victim",)
    assert (out[2].because, out[2].next_goal, out[3].goal_id) == ("other_goal", REPORT_GOAL, 9)
    out, value = _cancelled(value, 31, 2 * TICK, 9)
    assert _kinds(out)[:2] == ["CarryingAbandoned", "ContextStarted"]
    assert (out[0].goal, out[0].reason) == (GOAL, f"{REPORT_GOAL} was asked for")
    assert out[1].context == "Report Victim" and value.carrying.goal == REPORT_GOAL
    assert isinstance(out[-1], events.GoalSubmitted) and out[-1].purpose == contexts_view.CARRY


def test_another_goal_cannot_take_over_a_grip_or_a_load(learned):
    grab = Carrying(goal=GOAL, remaining=FIND[1:], done=FIND[:1], phase="grab", attention="Stone1",
                    step=parse_term("grip(self,stone1)"), goal_id=9)
    out, _ = _pursue(_value(learned, grab), 20, TICK, REPORT_GOAL)
    assert _kinds(out) == ["Said"] and "in the middle of Get Rubble" in out[0].text
    carry = Carrying(goal=GOAL, remaining=FIND[2:], done=FIND[:2], phase="carry", attention="Safe Sign",
                     step=parse_term("goToLocation(self,safe_sign)"), goal_id=9)
    out, _ = _pursue(_value(learned, carry, holding="Stone1"), 20, TICK, REPORT_GOAL)
    assert _kinds(out) == ["Said"] and "while I hold Stone1" in out[0].text
    out, _ = _pursue(_value(learned, carry, holding="Stone1"), 20, TICK, GOAL)
    assert [e.text for e in out] == [f"I am already carrying out {GOAL}."]


# --- properties ---------------------------------------------------------------------------------
_names = st.sampled_from(["", "John", "Mary", "Safe Sign"])


@given(phase=st.sampled_from(["", "stroll", "reach", "grab", "carry", "release"]), goal_id=st.integers(0, 3),
       satisfied=st.booleans(), attention=_names, step_attention=_names, seen=st.lists(_names, max_size=3))
def test_only_a_known_drive_is_ever_cut_short(phase, goal_id, satisfied, attention, step_attention, seen):
    c = Carrying(goal=GOAL, remaining=FIND, phase=phase, attention=step_attention, step=parse_term("s"), goal_id=goal_id)
    now = Situation(x=0.0, y=0.0, holding=None, seen=tuple(Seen(n, 1.0, 0.0) for n in sorted(set(seen)) if n))
    because = carrying.preemption(c, _check(satisfied=satisfied, attention=attention), now)
    if goal_id == 0 or phase not in carrying.PREEMPTIBLE:
        assert because == ""
    assert because in ("", "effect_holds", "attention_found", "attention_gone")


_event = st.one_of(
    st.builds(lambda g, b, n: events.ContextPreempted(cause=1, goal=GOAL, context="Find Human", step=parse_term("s"), goal_id=g,
                                                      because=b, next_goal=n),
              st.integers(1, 9), st.sampled_from(["effect_holds", "attention_gone", "attention_found", "other_goal"]),
              st.sampled_from(["", REPORT_GOAL])),
    st.builds(lambda s, a: events.ContextChecked(cause=1, goal=GOAL, context="Find Human", satisfied=s, attention=a),
              st.booleans(), _names),
    st.builds(lambda r: events.CarryingUpdated(cause=1, carrying=Carrying(goal=GOAL, remaining=FIND[r:]) if r < 3 else None),
              st.integers(0, 3)),
)


@settings(max_examples=60)
@given(st.lists(st.tuples(_event, st.integers(0, 10**10)), max_size=12))
def test_the_folds_record_what_the_last_event_says(timed):
    value = contexts_view.initial()
    for k, (event, time_ns) in enumerate(timed, start=1):
        value = contexts_view.FOLDS[type(event)](value, k, time_ns, event)
    preempted = [(k, e) for k, (e, _) in enumerate(timed) if isinstance(e, events.ContextPreempted)]
    updated = [k for k, (e, _) in enumerate(timed) if isinstance(e, events.CarryingUpdated)]
    if preempted and (not updated or preempted[-1][0] > updated[-1]):
        e = preempted[-1][1]
        assert value.preempted == (e.goal_id, e.because, e.next_goal)
    else:
        assert value.preempted is None
    checks = [t for e, t in timed if isinstance(e, events.ContextChecked)]
    assert value.checked_ns == (checks[-1] if checks else 0)  # when the last check came out so
