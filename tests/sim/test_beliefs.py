"""Beliefs follow the world, and the human's own actions are in the journal (issue 18, points 3 and 4)."""

import subprocess
import sys
from pathlib import Path

from hypothesis import given
from hypothesis import strategies as st

from common.term_syntax import parse_term
from engine import world as world_subsystem
from schemas import inputs

HANDOVER = Path("adapters/sessions/handover.txt").read_text()
ROLE_SWAP = Path("tests/sessions/role_swap.txt").read_text()
TEACH_PASS = HANDOVER.split("# the human puts the knife down")[0] + "@human releaseObject knife\n"
REPORTED = ("holding", "touching", "visible", "places")  # as adapters/sim/reports.py reports them


def _covered(facts) -> set[str]:
    return {f for f in facts if f.split("(", 1)[0] in REPORTED}


def _last_report(s) -> inputs.Observed:
    return [e.record.body for e in s.read.entries if e.is_input and isinstance(e.record.body, inputs.Observed)][-1]


def test_after_the_handover_the_beliefs_are_what_the_simulation_sees(run_session):
    s = run_session(HANDOVER)
    assert _covered(s.state["facts"]) == set(map(str, _last_report(s).facts))
    # the human took the knife and put it down, the robot let go of both: none of it is still believed
    for stale in ("holding(human,knife)", "touching(human,knife)", "holding(self,knife)", "holding(self,plate)",
                  "touching(self,plate)"):
        assert stale not in s.state["facts"]
    assert "holding(human,plate)" in s.state["facts"]
    retractions = [e.record for e in s.events("facts_changed") if "holding(human,knife)" in map(str, e.record.removed)]
    assert retractions and retractions[0].how == "observed"  # retracted by an event, as observed
    assert s.replays_exactly()


def test_after_the_role_swap_the_beliefs_are_what_the_simulation_sees(run_session):
    taught = run_session(TEACH_PASS)
    s = run_session(ROLE_SWAP, knowledge=taught.log)
    assert _covered(s.state["facts"]) == set(map(str, _last_report(s).facts))
    assert "holding(human,spoon)" not in s.state["facts"] and "touching(human,spoon)" not in s.state["facts"]


def test_every_action_of_the_human_and_its_result_is_in_the_journal_and_the_log(run_session):
    s = run_session(HANDOVER + "@human graspObject red_block\n")
    acted = [e.record.body for e in s.read.entries if e.is_input and isinstance(e.record.body, inputs.BodyAction)]
    lines = [line.split(None, 2)[1:] for line in HANDOVER.splitlines() if line.startswith("@human")]
    started = [(b.primitive, b.args) for b in acted if b.outcome == "started"]
    assert started == [(p, tuple(rest.split())) for p, rest in lines] + [("graspObject", ("red_block",))]
    assert [b.outcome for b in acted].count("succeeded") == len(lines)
    failed = [b for b in acted if b.outcome == "failed"]
    assert [(b.args, b.reason) for b in failed] == [(("red_block",), "I am already holding the plate")]  # one hand
    log = subprocess.run([sys.executable, "-m", "engine.cli.main", "log", str(s.log)], capture_output=True, text=True,
                         check=True).stdout
    assert "human graspObject knife: started" in log and "human graspObject knife: succeeded" in log
    assert "human graspObject red_block: failed: I am already holding the plate" in log


FACT = st.builds(lambda p, a, b: f"{p}({a},{b})", st.sampled_from(REPORTED + ("moved", "did")),
                 st.sampled_from(("self", "human", "cup", "knife", "table")), st.sampled_from(("cup", "knife", "plate")))


@given(st.sets(FACT, max_size=8), st.sets(FACT, max_size=8), st.sets(st.sampled_from(("self", "human", "cup", "knife")), min_size=1))
def test_a_report_leaves_believed_exactly_what_it_sees_of_what_it_speaks_for(believed, seen, things):
    seen = {f for f in seen if f.split("(", 1)[0] in REPORTED}
    before = world_subsystem.World(facts={parse_term(f): "assumed" for f in sorted(believed)})
    report = inputs.Observed(predicates=REPORTED, things=tuple(sorted(things)), facts=tuple(parse_term(f) for f in sorted(seen)))
    after = before
    for event in world_subsystem.belief_changes(before, report, seq=1):
        after = world_subsystem.FOLDS[type(event)](after, 2, 0, event)

    def spoken_for(fact: str) -> bool:
        name, args = fact[:-1].split("(", 1)
        return name in REPORTED and all(a in things for a in args.split(","))

    believed_now = {str(f) for f in after.facts}
    assert {f for f in believed_now if spoken_for(f)} == {f for f in seen if spoken_for(f)}
    assert {f for f in believed_now if not spoken_for(f)} == {f for f in believed if not spoken_for(f)}
    assert world_subsystem.belief_changes(after, report, seq=3) == []  # said once, not again
