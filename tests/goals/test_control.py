"""Scripts with control elements (if/else, repeat-until) and the engine's own operators
(say, wait, equal, different) run as written, from an .asl file."""

from tests.goals.conftest import Session  # noqa: F401 (the fixture's type)

STACK = """action tidy(?actor,?object)
  args ?actor ?object
  effect did(tidy(?actor,?object))
  ?actor.findObject(?object)
  if holding(?actor,?object)
    ?actor.releaseObject(?object)
  else
    ?actor.graspObject(?object)
  end
  repeat
    ?actor.moveObject(?object,up)
  until moved(?actor,?object,up)
  if different(?object,knife)
    ?actor.say(this_is_not_the_knife)
  end
  ?actor.wait(0.5)
end
"""


def test_a_script_with_if_else_and_repeat_until_takes_the_branch_the_world_gives(run_session, tmp_path):
    scripts = tmp_path / "tidy.asl"
    scripts.write_text(STACK)
    s = run_session("human: Tidy the cup.\n", knowledge=scripts)
    assert s.result.completed, s.result.problem
    assert s.replies == ["this is not the knife", "Ok."]
    done = [(e.record.name, e.record.args) for e in s.events("action_requested")]
    assert done == [("findObject", ("cup",)), ("graspObject", ("cup",)), ("moveObject", ("cup", "up"))]
    checked = [(e.record.condition, e.record.role, e.record.holds) for e in s.events("condition_checked")
               if e.record.role in ("if", "until")]
    assert checked == [("holding(self,cup)", "if", False), ("moved(self,cup,up)", "until", True),
                       ("different(cup,knife)", "if", True)]
    said, succeeded = s.events("said")[0], s.events("goal_succeeded")[-1]
    assert succeeded.time_ns - said.time_ns >= 500_000_000  # waited half a simulated second
    assert s.state["goals"][-1]["status"] == "succeeded"
    assert s.replays_exactly()
