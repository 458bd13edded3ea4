"""Scripts with control elements (if/else, repeat-until) and the engine's own operators
(say, wait, equal, different) run as written, from an .asl file."""

from tests.goals.conftest import Session  # noqa: F401 (the fixture's type)
from schemas.terms import pred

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
    checked = [(str(e.record.condition), e.record.role, e.record.holds) for e in s.events("condition_checked")
               if e.record.role in ("if", "until")]
    assert checked == [("holding(self,cup)", "if", False), ("moved(self,cup,up)", "until", True),
                       ("different(cup,knife)", "if", True)]
    said, succeeded = s.events("said")[0], s.events("goal_succeeded")[-1]
    assert succeeded.time_ns - said.time_ns >= 500_000_000  # waited half a simulated second
    assert s.state["goals"][-1]["status"] == "succeeded"
    assert s.replays_exactly()


CHECK = """action check(?actor,?object)
  args ?actor ?object
  if holding(?actor,?object)
    ?actor.say(held)
  else
    ?actor.say(not_held)
  end
end
"""


def test_continue_while_an_if_waited_on_its_observation_checks_the_condition_again():
    """'Stop' while an if's condition is being observed, then 'continue': the condition is
    observed again and its answer picks the branch (it used to loop until the runaway limit)."""
    from engine.goals import interpreter
    from engine.goals.scripts import parse_script
    from schemas import events

    script = parse_script(CHECK)
    ctx = interpreter.Context(robot="self", now_ns=0, scripts={"check": script}, primitive=lambda name: None,
                              observer=lambda name, arity: "sim" if name == "holding" else None, facts={},
                              ground=lambda value: value, describe=str, action_timeout_ns=10**9,
                              observation_timeout_ns=10**9)
    waiting = interpreter.start(1, ctx, 1, pred("check", "self", "cup"), "human", 1)
    assert waiting.active.wait.condition == pred("holding", "self", "cup") and waiting.active.stack[-1].phase == "branch"
    stopped = interpreter.cancel(2, ctx, waiting.active, waiting.next_request)
    assert stopped.active is None
    again = interpreter.resume(3, ctx, 3, waiting.active, stopped.next_request)
    asked = [e for e in again.events if isinstance(e, events.ObservationRequested)]
    assert [(str(e.predicate), e.request_id) for e in asked] == [("holding(self,cup)", again.active.wait.request_id)]
    assert not [e for e in again.events if isinstance(e, events.GoalFailed)]
    done = interpreter.on_observation(4, ctx, again.active, again.active.wait.request_id, False, again.next_request)
    assert [e.text for e in done.events if isinstance(e, events.Said)] == ["not held"]
    assert done.active is None and isinstance(done.events[-1], events.GoalSucceeded)
