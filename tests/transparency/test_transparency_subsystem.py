"""The tasks subsystem in an engine fed by hand: the table 1 dialogue, both modes, refusals."""

from __future__ import annotations

import msgspec

from engine import fold
from engine.core import Engine
from engine.journal import MemoryJournal
from engine.settings import Settings
from engine.transparency import learning
from engine.transparency import subsystem as tasks
from engine.transparency import world as task_world
from schemas import events, inputs

SPEC = task_world.load_task("cleanup")


class NonTransparent(Settings, frozen=True):
    transparent: bool = False


class _Session:
    def __init__(self, chosen: list, settings: Settings = Settings()) -> None:
        self.engine = Engine(fold.Registry(chosen, settings), MemoryJournal(), settings)
        self.positions = dict(SPEC.initial_positions())
        self.ids = {"sim": 0, "teacher": 0}
        self.percepts()

    def _send(self, source: str, body) -> list:
        self.ids[source] += 1
        out = self.engine.accept_input(inputs.Input(source=source, input_id=self.ids[source], body=body))
        return [e.record for e in out.entries[1:]]

    def percepts(self) -> None:
        objs = tuple(
            inputs.ObjectPercept(id=o.id, type=o.type, colour=o.colour, size=(0.04, 0.04, 0.04),
                                 pose=tuple(self.positions[o.id]) + (1.0, 0.0, 0.0, 0.0))
            for o in sorted(SPEC.objects, key=lambda o: o.id)
        )
        self._send("sim", inputs.Percepts(objects=objs))

    def move(self, obj: str, x: float, y: float) -> None:
        self.positions[obj] = (x, y, self.positions[obj][2])
        self.percepts()

    def say(self, text: str) -> list:
        return self._send("teacher", inputs.Utterance(speaker="human", text=text))

    @property
    def value(self) -> tasks.Tasks:
        return self.engine.state[tasks.NAME]


def _said(records) -> list[str]:
    return [r.text for r in records if isinstance(r, events.Said)]


def _goals(records) -> list[str]:
    return [r.goal for r in records if isinstance(r, events.GoalSubmitted)]


def _changes(records) -> list[str]:
    return [r.change for r in records if isinstance(r, events.SubsystemChanged)]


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
        assert "demonstration_ended" in _changes(out)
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
    assert "goal_clarified" in _changes(out)
    after = learning.learned_goal(s.value.learning, "clean_up")
    assert set(after) < set(before)
    assert not any("yellow_block" in (r.a, r.b) for r in learning.current_action(s.value.learning).objectives)
    out = s.say("Also consider the blue keystone next to the blue block")
    assert "goal_clarified" in _changes(out)
    out = s.say("Only consider the blue block")
    assert "goal_clarified" in _changes(out)
    # None deletes history: the demonstrations stay and every clarification is kept, in order.
    t = learning.task(s.value.learning, "clean_up")
    assert len(t.demonstrations) == 2
    assert [type(e).__name__ for _, e in t.clarifications] == ["Forget", "AlsoConsider", "OnlyConsider"]
    out = s.say("Okay Simon, let's move on.")
    assert _said(out) == ["That is how you clean up."]
    assert "execution_finished" in _changes(out)
    assert s.value.learning.mode == learning.IDLE

    # The state survives a snapshot and a restore (the value is plain data).
    reg = s.engine.registry
    restored = reg.restore(reg.snapshot(s.engine.state))
    assert restored[tasks.NAME] == s.value
    view = tasks.state_view(s.value)["tasks"]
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
    assert "command_refused" in _changes(out)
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
        assert "command_refused" in _changes(out), text
        assert any(t.startswith("Sorry, I cannot do that now") for t in _said(out))
    assert s.value.learning == learning.LearningState()
    s.say("I want to teach you to clean up")
    out = s.say("That's it Simon, that's how you build a door")
    assert "command_refused" in _changes(out)
    s.say("I am moving an object")
    out = s.say("Did you see that, Simon?")
    assert _said(out) == ["I did not see anything move."]


def test_location_atom_round_trip():
    from adapters.sim.primitives import parse_location

    atom = tasks.location_atom((-0.1496, 0.1485, 0.02))
    assert atom == "xyz_m0.150_0.148_0.020"
    assert tuple(round(float(v), 3) for v in parse_location(atom)) == (-0.15, 0.148, 0.02)
    assert parse_location("0.5,-0.1") is not None and parse_location("xyz_1_2") is None
    assert msgspec.json.decode(msgspec.json.encode(tasks.initial()), type=tasks.Tasks) == tasks.initial()


UTTERANCES = (
    "I want to teach you to clean up", "I am moving an object", "Did you see that, Simon?",
    "That's it Simon, that's how you clean up", "Let me show you again", "Will you show me how to clean up?",
    "Okay Simon, I did that.", "Okay Simon, let's move on.", "Forget about the blue block",
    "Also consider the yellow arch next to the yellow block", "Only consider the blue keystone",
)


def test_any_sequence_of_commands_folds_and_replays(tasks_registered):
    from hypothesis import given, settings, strategies as st

    from replay.check import check

    step = st.one_of(
        st.sampled_from(UTTERANCES),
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
                assert not any(isinstance(r, events.SubsystemChanged) and "Error" in r.payload for r in out), out
            else:
                s.move(*x)
        import engine.subsystems as subsystems_

        assert subsystems_.default_subsystems() == tasks_registered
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
