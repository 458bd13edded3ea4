"""The tasks subsystem in an engine fed by hand: the table 1 dialogue, both modes, refusals."""

from __future__ import annotations

import msgspec

from common.term_syntax import parse_term
from engine.tasks.projection import clarification_text
from engine import fold
from engine.settings import Settings
from engine.transparency import learning
from engine.tasks import projection as task_view
from engine.tasks import view as tasks_view
from engine.tasks import subsystem as tasks
from studies.tasks import spec as task_world
from schemas import events, inputs
from schemas.commands import Command
from schemas.tasks import Relation
from tests.transparency.table_session import TableSession, task_objects

SPEC = task_world.load_task("cleanup")


class NonTransparent(Settings, frozen=True):
    transparent: bool = False


class _Session(TableSession):
    """The clean-up task's table as its task file lays it out."""

    def __init__(self, chosen, settings: Settings = Settings()) -> None:
        super().__init__(chosen, task_objects(SPEC), settings)


def _said(records) -> list[str]:
    return [r.text for r in records if isinstance(r, events.Said)]


def _goals(records) -> list[str]:
    return [str(r.goal) for r in records if isinstance(r, events.GoalSubmitted)]


TRANSITIONS = (
    events.TaskStarted, events.TaskMoveBegun, events.TaskMoveObserved, events.TaskDemonstrationEnded,
    events.TaskDemonstrationRepeated, events.TaskExecutionStarted, events.TaskActionShown,
    events.TaskPlacementChosen, events.TaskGoalClarified, events.TaskActionDone, events.TaskExecutionFinished,
    events.TaskCommandRefused,
)


def _changes(records) -> list[str]:
    """The kinds of the task transitions among `records` (task_started, ...), in order."""
    return [events.kind_of(r) for r in records if isinstance(r, TRANSITIONS)]


def _teach(s: _Session) -> None:
    assert _said(s.say("I want to teach you to clean up")) == ["Okay, I will learn how to clean up."]
    for demo, (yb, bk) in enumerate((((-0.05, -0.05), (-0.15, 0.13)), ((-0.25, -0.05), (-0.25, 0.23)))):
        if demo:
            for oid in ("yellow_block", "blue_keystone"):
                s.move(oid, *SPEC.initial_positions()[oid][:2])
            assert _said(s.say("Let me show you again")) == ["Okay, show me again."]
        for obj, where in (("yellow_block", yb), ("blue_keystone", bk)):
            assert _said(s.say("I am moving an object")) == ["Okay."]
            s.move(obj, *where)
            out = s.say("Did you see that, Simon?")
            assert "Yes, I saw that." in _said(out)
        out = s.say("That's it Simon, that's how you clean up")
        assert "task_demonstration_ended" in _changes(out)
    for oid in ("yellow_block", "blue_keystone"):
        s.move(oid, *SPEC.initial_positions()[oid][:2])


def test_transparent_dialogue(tasks_registered):
    s = _Session(tasks_registered)
    _teach(s)
    t = learning.task(s.value.learning, "clean_up")
    assert len(t.demonstrations) == 2 and [d.order for d in t.demonstrations] == [("yellow_block", "blue_keystone")] * 2

    out = s.say("Will you show me how to clean up?")
    assert _said(out) == ["Pick up the yellow block."]
    assert _goals(out) == ["look(self,yellow_block)"]
    out = s.say("Okay Simon, I did that.")
    said = _said(out)
    assert said[0] == "Put it here." and said[1].startswith("I believe the objective is for")
    (point,) = [g for g in _goals(out) if g.startswith("pointTo(")]
    assert point.startswith("pointTo(self,xyz_")
    s.move("yellow_block", *s.value.pointed[:2])
    out = s.say("Okay Simon, let's move on.")
    assert _said(out) == ["Pick up the blue keystone."]
    s.say("Okay Simon, I did that.")
    before = learning.learned_goal(s.value.learning, "clean_up")

    out = s.say("Forget about the yellow block")
    assert "task_goal_clarified" in _changes(out)
    after = learning.learned_goal(s.value.learning, "clean_up")
    assert set(after) < set(before)
    assert not any("yellow_block" in (r.a, r.b) for r in learning.current_action(s.value.learning).objectives)
    out = s.say("Also consider the blue keystone next to the blue block")
    assert "task_goal_clarified" in _changes(out)
    out = s.say("Only consider the blue block")
    assert "task_goal_clarified" in _changes(out)
    # None deletes history: the demonstrations stay and every clarification is kept, in order.
    t = learning.task(s.value.learning, "clean_up")
    assert len(t.demonstrations) == 2
    assert [type(e).__name__ for _, e in t.clarifications] == ["Forget", "AlsoConsider", "OnlyConsider"]
    out = s.say("Okay Simon, let's move on.")
    assert _said(out) == ["That is how you clean up."]
    assert "task_execution_finished" in _changes(out)
    assert s.value.learning.mode == learning.IDLE

    # The state survives a snapshot and a restore (the value is plain data).
    reg = s.engine.registry
    restored = reg.restore(reg.snapshot(s.engine.state))
    assert restored[tasks.NAME] == s.value
    view = tasks_view.state_view(s.value)["tasks"]
    assert len(view["tasks"]["clean_up"]["clarifications"]) == 3


def test_same_inputs_same_sentences(tasks_registered):
    texts = []
    for _ in range(2):
        s = _Session(tasks_registered)
        _teach(s)
        s.say("Will you show me how to clean up?")
        texts.append(_said(s.say("Okay Simon, I did that.")))
    assert texts[0] == texts[1]


def test_non_transparent_mode(tasks_registered):
    s = _Session(tasks_registered, NonTransparent())
    _teach(s)
    out = s.say("Will you show me how to clean up?")
    assert _said(out) == ["Pick up the yellow block."] and _goals(out) == []  # no gaze
    out = s.say("Okay Simon, I did that.")
    assert _said(out) == ["Put it here."]  # no belief sentence; pointing stays
    assert len([g for g in _goals(out) if g.startswith("pointTo(")]) == 1
    out = s.say("Forget about the blue block")
    assert "task_command_refused" in _changes(out)
    assert learning.task(s.value.learning, "clean_up").clarifications == ()
    s.say("Okay Simon, let's move on.")
    s.say("Okay Simon, I did that.")
    s.say("Okay Simon, let's move on.")
    assert s.value.learning.mode == learning.IDLE
    assert "Okay, show me again." in _said(s.say("Let me show you again"))


def test_commands_out_of_turn_are_refused(tasks_registered):
    s = _Session(tasks_registered)
    for text in ("Did you see that, Simon?", "Okay Simon, I did that.", "Will you show me how to clean up?",
                 "Forget about the blue block"):
        out = s.say(text)
        assert "task_command_refused" in _changes(out), text
        assert any(t.startswith("Sorry, I cannot do that now") for t in _said(out))
    assert s.value.learning == learning.LearningState()
    s.say("I want to teach you to clean up")
    out = s.say("That's it Simon, that's how you build a door")
    assert "task_command_refused" in _changes(out)
    s.say("I am moving an object")
    out = s.say("Did you see that, Simon?")
    assert _said(out) == ["I did not see anything move."]


def test_the_task_views_initial_value_round_trips():
    assert msgspec.json.decode(msgspec.json.encode(task_view.initial()), type=task_view.Tasks) == task_view.initial()


UTTERANCES = (
    "I want to teach you to clean up", "I am moving an object", "Did you see that, Simon?",
    "That's it Simon, that's how you clean up", "Let me show you again", "Will you show me how to clean up?",
    "Okay Simon, I did that.", "Okay Simon, let's move on.", "Forget about the blue block",
    "Also consider the yellow arch next to the yellow block", "Only consider the blue keystone",
)


def _corpus_lines() -> tuple[str, ...]:
    """A person's own words from tests/transparency/clarification_corpus.toml, for the sequences below."""
    import tomllib
    from pathlib import Path

    corpus = tomllib.loads((Path(__file__).parent / "clarification_corpus.toml").read_text())
    lines = [line for a in corpus["answers"] for line in [a["canonical"], *a["phrasings"], *a["unparsed"]]]
    lines += corpus["unasked"]["phrasings"] + [c["line"] for c in corpus["unknown"] + corpus["unchanged"]]
    lines += [line for c in corpus["corrections"] for line in c["lines"]]
    return tuple(sorted(set(lines)))


def test_any_sequence_of_commands_folds_and_replays(tasks_registered):
    from hypothesis import given, settings, strategies as st

    from replay.check import check

    step = st.one_of(
        st.sampled_from(UTTERANCES),
        st.sampled_from(_corpus_lines()),
        st.tuples(st.sampled_from(sorted(o.id for o in SPEC.objects)),
                  st.floats(-0.5, 0.5), st.floats(-0.4, 0.4)),
    )

    seen = []

    @settings(max_examples=25, deadline=None, database=None)
    @given(st.lists(step, max_size=14))
    def run(steps):
        seen.append(len(steps))
        s = _Session(tasks_registered)
        for x in steps:
            if isinstance(x, str):
                out = s.say(x)
                assert not any(isinstance(r, events.TaskCommandRefused) and "Error" in r.reason for r in out), out
            else:
                s.move(*x)
        assert check(s.engine.journal.entries, {}).divergence is None

    run()
    assert len(seen) >= 10 and max(seen) > 3


def test_when_no_place_satisfies_every_objective_the_robot_says_it_points_to_the_closest(tasks_registered):
    s = _Session(tasks_registered)
    _teach(s)
    s.say("Will you show me how to clean up?")
    s.say("Okay Simon, I did that.")
    s.move("yellow_block", *s.value.pointed[:2])
    s.say("Okay Simon, let's move on.")
    s.say("Okay Simon, I did that.")
    s.say("Also consider the blue keystone to the left of the blue block")
    out = s.say("Also consider the blue keystone to the right of the blue block")
    said = _said(out)
    assert any(t.startswith("I cannot find a place where everything holds; this is the closest, but not for") for t in said), said


# --- the decider alone, on a hand-built state (no language subsystem needed) ---------------
class _Direct:
    """World and tasks only: percepts folded, commands decided by the tasks decider itself."""

    def __init__(self, settings: Settings = Settings()) -> None:
        from engine import intake, world

        self.registry = fold.Registry([intake.SUBSYSTEM, world.SUBSYSTEM, tasks.subsystem(settings)])
        self.state = self.registry.initial()
        self.seq = 0
        self.records: list = []
        self.positions = dict(SPEC.initial_positions())
        self.percepts()

    def _fold(self, record) -> int:
        self.seq += 1
        self.records.append((self.seq, self.seq * 1000, record))
        self.state = self.registry.evolve(self.state, self.seq, self.seq * 1000, record)
        return self.seq

    def percepts(self) -> None:
        objs = tuple(
            inputs.ObjectPercept(id=o.id, type=o.type, colour=o.colour, size=(0.04, 0.04, 0.04),
                                 pose=tuple(self.positions[o.id]) + (1.0, 0.0, 0.0, 0.0))
            for o in sorted(SPEC.objects, key=lambda o: o.id)
        )
        self._fold(inputs.Input(source="sim", input_id=self.seq + 1, body=inputs.Percepts(objects=objs)))

    def move(self, obj: str, x: float, y: float) -> None:
        self.positions[obj] = (x, y, self.positions[obj][2])
        self.percepts()

    def command(self, command: str) -> list:
        cmd = events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker="human", command=Command.of(parse_term(command)))
        seq = self._fold(cmd)
        out = [e for decide in self.registry.deciders_for(cmd) for e in decide(self.state, seq, seq * 1000, cmd)]
        for e in out:
            assert e.cause == seq
            self._fold(e)
        return out

    @property
    def value(self) -> tasks.Tasks:
        return self.state[tasks.NAME]


def _teach_direct(d: _Direct) -> list:
    out = d.command("startTaskLearning(clean_up)")
    for demo, (yb, bk) in enumerate((((-0.05, -0.05), (-0.15, 0.13)), ((-0.25, -0.05), (-0.25, 0.23)))):
        if demo:
            for oid in ("yellow_block", "blue_keystone"):
                d.move(oid, *SPEC.initial_positions()[oid][:2])
            out += d.command("repeatDemonstration")
        for obj, where in (("yellow_block", yb), ("blue_keystone", bk)):
            out += d.command("beginAction")
            d.move(obj, *where)
            out += d.command("endAction")
        out += d.command("endTaskLearning(clean_up)")
    for oid in ("yellow_block", "blue_keystone"):
        d.move(oid, *SPEC.initial_positions()[oid][:2])
    return out


def _show_direct(d: _Direct) -> list:
    out = d.command("performTask(clean_up)")
    out += d.command("moveOn")  # I did that
    d.move("yellow_block", *d.value.pointed[:2])
    out += d.command("moveOn")  # let's move on
    out += d.command("moveOn")  # I did that
    out += d.command("forget(yellow_block)")
    out += d.command("alsoConsider(Next_To(blue_keystone,blue_block))")
    out += d.command("onlyConsider(blue_block)")
    d.move("blue_keystone", *d.value.pointed[:2])
    out += d.command("moveOn")  # let's move on
    return out


def test_the_decider_emits_one_typed_event_per_transition_then_the_learner():
    d = _Direct()
    out = _teach_direct(d)
    assert _changes(out) == (
        ["task_started"] + (["task_move_begun", "task_move_observed"] * 2 + ["task_demonstration_ended"])
        + ["task_demonstration_repeated"] + ["task_move_begun", "task_move_observed"] * 2 + ["task_demonstration_ended"])
    assert _said(out).count("Yes, I saw that.") == 4
    observed = [e for e in out if isinstance(e, events.TaskMoveObserved)]
    assert [e.object for e in observed] == ["yellow_block", "blue_keystone"] * 2
    assert all(isinstance(e.objectives, tuple) and all(isinstance(r, Relation) for r in e.objectives) for e in observed)
    ended = [e for e in out if isinstance(e, events.TaskDemonstrationEnded)]
    assert [e.demonstrations for e in ended] == [1, 2] and ended[-1].goal and ended[-1].plan
    looks = [e for e in out if isinstance(e, events.GoalSubmitted)]
    assert [str(g.goal) for g in looks] == ["look(self,yellow_block)", "look(self,blue_keystone)"] * 2
    assert all((g.by, g.announce, g.requester, g.purpose) == ("engine", "never", tasks.NAME, "look") for g in looks)

    out = _show_direct(d)
    assert _changes(out) == [
        "task_execution_started", "task_action_shown", "task_placement_chosen", "task_action_done",
        "task_action_shown", "task_placement_chosen", "task_goal_clarified",
        "task_placement_chosen",  # forgetting the yellow block moves the keystone's place: it points again
        "task_goal_clarified", "task_goal_clarified", "task_action_done", "task_execution_finished",
    ]
    assert _said(out).count("Put it here instead.") == 1
    clarified = [e for e in out if isinstance(e, events.TaskGoalClarified)]
    assert [clarification_text(e) for e in clarified] == [
        "forget(yellow_block)", "also_consider(Next_To(blue_keystone,blue_block))", "only_consider(blue_block)"]
    assert [e.clarification for e in clarified] == [1, 2, 3]
    points = [g for g in out if isinstance(g, events.GoalSubmitted) and g.purpose == "point"]
    assert points and all(str(g.goal).startswith("pointTo(self,xyz_") and g.requester == tasks.NAME for g in points)
    placed = [e for e in out if isinstance(e, events.TaskPlacementChosen)]
    assert all(isinstance(e.position, tuple) and len(e.position) == 3 for e in placed)
    assert _said(out)[-1] == "That is how you clean up."
    assert d.value.learning.mode == learning.IDLE

    # Every command that changed the learner (or where it pointed) ends with its new state,
    # and only those; the projection is exactly the last one.
    updates = [r for _, _, r in d.records if isinstance(r, events.TaskLearnerUpdated)]
    assert updates[-1].learning == d.value.learning and updates[-1].pointed == d.value.pointed
    assert len(updates) == sum(1 for _, _, r in d.records if isinstance(r, events.CommandUnderstood))


def test_a_refusal_changes_nothing_and_updates_no_learner():
    d = _Direct()
    out = d.command("endAction")
    assert _changes(out) == ["task_command_refused"]
    (refused,) = [e for e in out if isinstance(e, events.TaskCommandRefused)]
    assert refused.command == Command("endAction") and refused.mode == learning.IDLE
    assert not any(isinstance(e, events.TaskLearnerUpdated) for e in out)
    assert _said(out) == [f"Sorry, I cannot do that now: {refused.reason}."]
    assert d.value == task_view.initial()
    assert d.command("pursueGoal(rubble)") == []  # another subsystem's command


def test_the_tasks_value_folds_from_the_events_alone(forbid_task_learner):
    from schemas import codec

    d = _Direct()
    _teach_direct(d)
    _show_direct(d)
    live = d.value
    # The records as a journal holds them (JSON and back), folded by the tasks subsystem only.
    records = [(seq, t, codec.decode_event(codec.encode(r))) for seq, t, r in d.records if isinstance(r, events.Base)]
    forbid_task_learner()
    registry = fold.Registry([tasks.PROJECTION])
    folded = registry.fold(registry.initial(), records)[tasks.NAME]
    assert folded == live
    one_by_one = registry.initial()
    for entry in records:
        one_by_one = registry.evolve(one_by_one, *entry)
    assert one_by_one[tasks.NAME] == live


def test_floats_an_event_cannot_carry_are_guarded(monkeypatch):
    from engine.transparency import placement
    from schemas import codec

    real = placement.placement

    def nan_place(*args, **kwargs):
        chosen = real(*args, **kwargs)
        return msgspec.structs.replace(chosen, position=(float("nan"), float("inf"), chosen.position[2]))

    d = _Direct()
    _teach_direct(d)
    d.command("performTask(clean_up)")
    monkeypatch.setattr(placement, "placement", nan_place)
    out = d.command("moveOn")
    (placed,) = [e for e in out if isinstance(e, events.TaskPlacementChosen)]
    assert placed.position[:2] == (0.0, 0.0)
    (update,) = [e for e in out if isinstance(e, events.TaskLearnerUpdated)]
    assert update.pointed[:2] == (0.0, 0.0)
    for e in out:
        assert codec.decode_event(codec.encode(e)) == e


def test_the_subsystem_is_declared():
    sub = tasks.subsystem(Settings())
    assert sub.name == tasks.NAME and sub.commands == tasks.COMMAND_NAMES
    assert set(sub.folds) == {events.TaskLearnerUpdated} and set(sub.deciders) == {events.CommandUnderstood}
    assert sub.initial() == task_view.Tasks() and sub.state_view is tasks_view.state_view
    assert [f.name for f in msgspec.structs.fields(task_view.Tasks)] == ["learning", "pointed"]


# --- the whole engine: the live value is the fold of its journal ----------------------------
def test_a_teaching_session_s_tasks_value_is_the_fold_of_its_journal(tasks_registered, forbid_task_learner):
    from schemas import codec

    s = _Session(tasks_registered)
    _teach(s)
    s.say("Will you show me how to clean up?")
    s.say("Okay Simon, I did that.")
    s.move("yellow_block", *s.value.pointed[:2])
    s.say("Okay Simon, let's move on.")
    s.say("Okay Simon, I did that.")
    s.say("Forget about the yellow block")
    live = s.value
    assert learning.task(live.learning, "clean_up").clarifications
    entries = [(e.seq, e.time_ns, codec.decode_event(e.data) if isinstance(e.record, events.Base) else e.record)
               for e in s.engine.journal.entries]
    forbid_task_learner()
    registry = fold.Registry([tasks.PROJECTION])
    assert registry.fold(registry.initial(), entries)[tasks.NAME] == live


def test_a_wrong_clarification_taken_back_restores_the_objectives_and_stays_in_the_history():
    """'Forget about the blue block' - 'no, not that one': the keystone's objectives are those
    before the forget again, the forget and its retraction both stay in the task, in order."""
    from schemas import codec

    d = _Direct()
    _teach_direct(d)
    d.command("performTask(clean_up)")
    d.command("moveOn")
    d.move("yellow_block", *d.value.pointed[:2])
    d.command("moveOn")
    d.command("moveOn")  # the keystone, picked up
    shown = learning.current_action(d.value.learning).objectives
    d.command("forget(blue_block)")
    assert learning.current_action(d.value.learning).objectives != shown
    out = d.command("undoClarification")
    (taken,) = [e for e in out if isinstance(e, events.TaskGoalClarified)]
    assert clarification_text(taken) == "retract(forget(blue_block))" and taken.after == tuple(shown)
    assert learning.current_action(d.value.learning).objectives == shown
    assert any(t.startswith("I believe the objective is for") for t in _said(out))
    t = learning.task(d.value.learning, "clean_up")
    assert [type(e).__name__ for _, e in t.clarifications] == ["Forget", "Retract"]
    # nothing else of this move to take back: refused, and nothing changes
    before = d.value
    out = d.command("undoClarification")
    assert _changes(out) == ["task_command_refused"] and d.value == before
    d.command("forget(yellow_block)")
    assert not any("yellow_block" in (r.a, r.b) for r in learning.current_action(d.value.learning).objectives)
    assert codec.decode_event(codec.encode(out[0])) == out[0]
    update = [r for _, _, r in d.records if isinstance(r, events.TaskLearnerUpdated)][-1]
    assert codec.decode_event(codec.encode(update)) == update


def test_taking_back_is_refused_outside_the_transparent_dialogue():
    d = _Direct(NonTransparent())
    _teach_direct(d)
    d.command("performTask(clean_up)")
    assert _changes(d.command("undoClarification")) == ["task_command_refused"]
    assert _changes(_Direct().command("undoClarification")) == ["task_command_refused"]
