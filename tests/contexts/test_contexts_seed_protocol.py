"""Seed 001 as the seed ran it: the protocol (the same person and objects), the exploring tutor,
the competing "Report Victim" context, explicit goal determination, the seed's tables beside
ours, and the running context re-checked at every read-out (library and engine)."""

from __future__ import annotations

import math

import msgspec
import numpy as np
import pytest

from engine import fold
from engine.contexts import carrying, inference
from engine.contexts import projection as contexts_view
from engine.contexts import subsystem as contexts
from engine.contexts.actions import GO_TO, NEAR_M, Seen, Situation
from engine.contexts.carrying import stroll_waypoint
from studies.rubble.experiment import (
    GOAL, PACE_READOUTS, PERSON_M, REPORT_GOAL, SAFE_SIGN_M, SEED_HUMAN, SEED_RUBBLE, DemoSetup, Explorer, KinematicStage, Pacer, _world_for,
    format_tables, layout, plan_demos, run_rubble, seed_tables, teach_rubble,
)
from studies.rubble.world import SPEED_M_S, TICK_NS
from common.term_syntax import parse_term
from schemas import events, inputs
from schemas.contexts import Carrying

from tests.contexts.rubble_engine import GOAL_WORDS
from engine.settings import Settings

DECIDERS = contexts.subsystem(Settings()).deciders  # as the engine's, acting as "self"


@pytest.fixture(scope="module")
def result():
    return run_rubble(demos=4, seed=0)  # the seed's protocol and the exploring tutor are the defaults


def test_the_seed_protocol_shows_the_same_person_and_objects_every_time():
    rng = np.random.default_rng(3)
    same = plan_demos(rng, 4, "seed")
    assert {(d.human, d.rubble) for d in same} == {(SEED_HUMAN, SEED_RUBBLE)}
    assert all(d.positions == same[0].positions for d in same)
    varied = plan_demos(np.random.default_rng(3), 4, "varied")
    assert len({tuple(sorted(d.positions.items())) for d in varied}) == 4
    with pytest.raises(ValueError, match="protocol"):
        plan_demos(rng, 2, "random")
    with pytest.raises(ValueError, match="tutor"):
        teach_rubble(seed=0, tutor="telepathic")


def test_the_tutor_explores_until_the_person_is_in_range_then_drives_to_them():
    positions = layout(np.random.default_rng(1), "John", "Stone1")
    stage = KinematicStage(_world_for(DemoSetup(human="John", rubble="Stone1", positions=positions), 0))
    explorer = Explorer(stage, "John")
    first = explorer.call()
    assert (first.primitive, (first.x, first.y), first.stop_m) == (GO_TO, stroll_waypoint((0.0, 0.0), 0), 0.0)
    explorer.saw({"Safe Sign": 0.4})  # something else read: still exploring
    assert (explorer.call().x, explorer.call().y) != positions["John"]
    explorer.saw({"John": 0.3})
    reach = explorer.call()
    assert (reach.x, reach.y) == pytest.approx(positions["John"])
    direct = Explorer(stage, "John", direct=True).call()
    assert (direct.x, direct.y) == pytest.approx(positions["John"])


def _ticks_to_reach(stage: KinematicStage, pacer: Pacer, target: str) -> int:
    ticks = 0
    while math.dist(stage.robot_xy, stage.bodies()[target]) > 1.0 and ticks < 500:
        stage.act(pacer.call())
        ticks += 1
    return ticks


def test_the_paced_tutor_takes_the_read_outs_of_the_seeds_tables_per_context():
    # (TDF + 1) / 4 of tables I, III and V: 108, 86 and 92 read-outs over four demonstrations.
    assert PACE_READOUTS == {"Find Human": 27, "Get Rubble": 22, "Move Rubble": 23}


@pytest.mark.parametrize("metres", [2.0, 4.5, 7.0, 9.0])
@pytest.mark.parametrize("readouts", [23, 27])
def test_the_paced_tutor_reaches_a_target_in_the_seeds_read_outs_or_at_the_robots_top_speed(metres, readouts):
    positions = {"John": (metres, 0.0), "Stone1": (metres + 0.5, 0.0), "Safe Sign": (30.0, 0.0), "Red Sign": (-30.0, 0.0)}
    stage = KinematicStage(_world_for(DemoSetup(human="John", rubble="Stone1", positions=positions), 0))
    ticks = _ticks_to_reach(stage, Pacer(stage, "John", readouts), "John")
    at_top_speed = math.ceil((metres - 1.0) / (SPEED_M_S * TICK_NS / 1e9))
    assert ticks == max(readouts, at_top_speed)  # slower than top speed only to keep the pace


def test_the_seeds_layout_is_within_the_seeds_pace_at_the_robots_top_speed():
    """The farthest person and safe sign the layout draws are reached at top speed in the seed's
    read-outs of Find Human and Move Rubble (the robot takes the rubble within 1 m of the person)."""
    per_readout = SPEED_M_S * TICK_NS / 1e9
    assert PERSON_M[1] - NEAR_M <= PACE_READOUTS["Find Human"] * per_readout
    assert SAFE_SIGN_M[1] <= PACE_READOUTS["Move Rubble"] * per_readout


def test_the_paced_tutor_grabs_in_the_seeds_read_outs_and_drives_no_faster_than_the_robot():
    paced = teach_rubble(4, 0, tutor="paced", other_goal=False)
    direct = teach_rubble(4, 0, tutor="direct", other_goal=False)
    samples = {tb["context"]: tb["samples"] for tb in paced.tables}
    assert set(samples["Get Rubble"]) == {PACE_READOUTS["Get Rubble"]}
    for tb in direct.tables:  # the drives: the pace, or the robot's top speed when that takes longer
        if tb["context"] != "Get Rubble":
            pace = PACE_READOUTS[tb["context"]]
            assert all(p >= min(d, pace) for p, d in zip(samples[tb["context"]], tb["samples"]))


def test_demonstrations_record_the_protocol_and_the_competing_goal(result):
    assert result["protocol"] == "seed" and result["tutor"] == "explore"
    assert {(d["human"], d["rubble"]) for d in result["demos"]} == {(SEED_HUMAN, SEED_RUBBLE)}
    goals = result["state"]["goals"]
    assert goals[GOAL] == ["Find Human", "Get Rubble", "Move Rubble"]
    assert goals[REPORT_GOAL] == ["Find Victim", "Report Victim"]
    assert result["state"]["contexts"]["Report Victim"]["action"] == "Explore and Reach"


def test_after_find_human_the_goal_takes_get_rubble_though_report_victim_is_active(result):
    transitions = result["outcome"]["transitions"]
    after_find = next(t for t in transitions if t["done"] == ["Find Human"])
    assert after_find["next"] == "Get Rubble"
    assert after_find["goal_of"]["Report Victim"] == REPORT_GOAL
    assert after_find["activation"]["Report Victim"] > 0  # the competing context is active too
    assert result["outcome"]["condition_checks"] == result["outcome"]["ticks"] + 1


def test_explicit_determination_skips_the_context_already_satisfied(result):
    e = result["explicit"]
    assert e["explicit"] and e["goal"] == GOAL and e["request"] == "Take the rubble from the human"
    assert e["checked"] == ["Find Human", "Get Rubble", "Move Rubble"]
    assert e["skipped"] == ["Find Human"] and e["pending"] == ["Get Rubble", "Move Rubble"]
    assert not any("Find Human" in line for line in e["log"][1:])
    text = format_tables(result)
    assert "EXPLICIT  'Take the rubble from the human'" in text and "skipped (already satisfied): Find Human" in text


def test_tables_one_to_six_are_printed_beside_the_seeds(result):
    seed = seed_tables()
    assert [(t["context"], t["tables"]) for t in seed] == [
        ("Find Human", ["I", "II"]), ("Get Rubble", ["III", "IV"]), ("Move Rubble", ["V", "VI"])]
    assert seed[0]["rows"]["John"]["F"] == 0.6017 and seed[1]["rows"]["Human"]["weight"] == 0.2241
    assert result["seed_tables"] == seed
    text = format_tables(result)
    table_one = text.split("TABLE II ")[0]
    assert "seed BG" in table_one and "0.6017" in table_one  # John's F in the seed's table I
    assert "(not in our network or never active)" in text  # the seed's Red in Move Rubble


def test_the_cli_takes_the_protocol(capsys):
    from engine.cli import main as teachbus

    code = teachbus(["experiment", "rubble", "--demos", "2", "--seed", "3", "--protocol", "varied", "--tutor", "direct",
                     "--json"])
    import json

    out = json.loads(capsys.readouterr().out)
    assert out["protocol"] == "varied" and out["tutor"] == "direct" and code in (0, 1)


# --- the engine: the running context re-checked at every read-out -----------------------------
@pytest.fixture(scope="module")
def learned():
    return teach_rubble(2, 0).state


def _state(value):
    from adapters import rubble_adapter
    from engine import world

    caps = inputs.Capabilities(adapter=rubble_adapter.ADAPTER, primitives=rubble_adapter.PRIMITIVES)
    state = fold.state_type([world.SUBSYSTEM, contexts.PROJECTION])
    return state(contexts=value, world=world.World(adapters={rubble_adapter.ADAPTER: caps}), next_seq=1)  # next_seq: no fold met here reads it


def _read_out(seq: int, time_ns: int, robot: tuple[float, float], seen: dict[str, tuple[float, float]]) -> inputs.Input:
    pose = lambda x, y: (x, y, 0.0, 1.0, 0.0, 0.0, 0.0)  # noqa: E731
    tags = {node: tag for tag, node in contexts.semantic_network().tags.items()}
    objects = tuple(inputs.ObjectPercept(id=tags[n], type="tag", colour="none", size=(0.05, 0.05, 0.01), pose=pose(*xy))
                    for n, xy in sorted(seen.items()))
    body = inputs.Percepts(objects=objects, agents=(inputs.AgentPercept(id="self", kind="robot", name="Simon",
                                                                        pose=pose(*robot)),))
    return inputs.Input(source=contexts.READER_SOURCE, input_id=seq, time_ns=time_ns, body=body)


def _decide_and_fold(value, seq, time_ns, record):
    out = DECIDERS[inputs.Percepts](_state(value), seq, time_ns, record)
    for k, event in enumerate(out, start=seq + 1):
        fn = contexts_view.FOLDS.get(type(event))
        value = value if fn is None else fn(value, k, time_ns, event)
    return out, value


def test_check_reads_the_running_contexts_conditions(learned):
    c = Carrying(goal=GOAL, remaining=("Find Human", "Get Rubble", "Move Rubble"))
    far = Situation(x=0.0, y=0.0, holding=None, seen=(Seen("Mary", 3.0, 0.0),))
    near = Situation(x=0.0, y=0.0, holding=None, seen=(Seen("Mary", 0.8, 0.0),))
    assert carrying.check(contexts.semantic_network(), learned, c, far) == ("Find Human", False, True, "Mary")
    assert carrying.check(contexts.semantic_network(), learned, c, near).satisfied
    move = Carrying(goal=GOAL, remaining=("Move Rubble",), phase="carry")
    assert not carrying.check(contexts.semantic_network(), learned, move, far).gripper_ok


def test_a_read_out_while_carrying_out_records_a_check_only_when_it_changes(learned):
    c = Carrying(goal=GOAL, remaining=("Find Human", "Get Rubble", "Move Rubble"), phase="stroll",
                 step=parse_term("goToLocation(self,xyz_3_0_0)"), goal_id=7)
    value = msgspec.structs.replace(contexts_view.initial(), learning=learned, carrying=c)
    out, value = _decide_and_fold(value, 10, 200_000_000, _read_out(1, 200_000_000, (0.0, 0.0), {}))
    checks = [e for e in out if isinstance(e, events.ContextChecked)]
    assert [(e.context, e.satisfied, e.attention) for e in checks] == [("Find Human", False, "")]
    out, value = _decide_and_fold(value, 20, 400_000_000, _read_out(2, 400_000_000, (0.1, 0.0), {}))
    assert not [e for e in out if isinstance(e, events.ContextChecked)]  # nothing changed: no event
    out, value = _decide_and_fold(value, 30, 600_000_000, _read_out(3, 600_000_000, (0.2, 0.0), {"Mary": (0.9, 0.0)}))
    (check,) = [e for e in out if isinstance(e, events.ContextChecked)]
    assert check.satisfied and check.attention == "Mary" and value.checked == ("Find Human", True, True, "Mary")
    # When the stroll step ends, the context is done without a reach: its effect holds.
    plan = carrying.on_succeeded(contexts.semantic_network(), learned, value.carrying,
                                 contexts.situation(value, 600_000_000, carrying.ATTENTION_MEMORY_NS), "self")
    assert [type(n) for n in plan.notes][:2] == [events.ContextDone, events.ContextStarted] and plan.carrying.remaining[0] == "Get Rubble"


def test_a_move_whose_gripper_comes_out_empty_is_given_up_at_once(learned):
    c = Carrying(goal=GOAL, remaining=("Move Rubble",), done=("Find Human", "Get Rubble"), phase="carry",
                 attention="Safe Sign", step=parse_term("goToLocation(self,safe_sign)"), goal_id=9)
    value = msgspec.structs.replace(contexts_view.initial(), learning=learned, carrying=c, holding=None)
    out, value = _decide_and_fold(value, 10, 200_000_000, _read_out(1, 200_000_000, (1.0, 0.0), {"Safe Sign": (4.0, 0.0)}))
    kinds = [type(e) for e in out]
    assert kinds == [events.NetworkActivated, events.ContextChecked, events.CarryingAbandoned, events.CarryingUpdated,
                     events.Said]
    assert out[2].reason == "I dropped what I was carrying on the way" and value.carrying is None and value.checked is None
    assert math.isclose(value.robot[0], 1.0)


def test_explicit_request_through_the_engine_skips_find_human_next_to_a_person(learned):
    value = msgspec.structs.replace(contexts_view.initial(), learning=learned)
    _, value = _decide_and_fold(value, 1, 200_000_000, _read_out(1, 200_000_000, (0.0, 0.0), {"Mary": (0.8, 0.0)}))
    record = inputs.Input(source="tutor", input_id=1, time_ns=400_000_000,
                          body=inputs.TutorCommand(command="pursue", args=(GOAL_WORDS,)))
    out = DECIDERS[inputs.TutorCommand](_state(value), 5, 400_000_000, record)
    selected = out[0]
    assert isinstance(selected, events.GoalSelected) and selected.skipped == ("Find Human",)
    assert selected.pending == ("Get Rubble", "Move Rubble")
    assert inference.goal_from_request(learned, "take the rubble from the human") == GOAL
