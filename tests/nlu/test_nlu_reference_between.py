"""Noun phrases people use to single out one thing among many (issue 27.3/27.4): "between X and
Y", "touching", a description that fits nothing (the only one of the kind taken, or the ones of
the kind asked about), "the other one" in an answer to "which"; resolved on a scene of blocks.
Phrasings written for this test."""

from __future__ import annotations

import numpy as np
from hypothesis import given, strategies as st

from engine.nlu import parse, positions
from engine.nlu.references import answer, observe_agents, observe_objects, resolve
from schemas.references import Percept, ReferenceState
from schemas.terms import Predicate

ROBOT = (0.2, 0.0, 0.0)
PERSON = (1.0, 0.0, 0.25)
# Four blocks in a square with a cup between them; the robot's left is +y.
SCENE = [("b_near_left", "block", "red", (0.4, 0.15, 0.025)), ("b_near_right", "block", "blue", (0.4, -0.2, 0.025)),
         ("b_far_left", "block", "green", (0.8, 0.25, 0.025)), ("b_far_right", "block", "red", (0.8, -0.3, 0.025)),
         ("cup", "cup", "blue", (0.6, 0.0, 0.045))]


def _state() -> ReferenceState:
    return observe_agents(observe_objects(ReferenceState(), SCENE), [("self", ROBOT), ("human", PERSON)])


def _resolved(text: str, state: ReferenceState | None = None):
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    return resolve(state or _state(), r.semantics, "human")


def _object(state: ReferenceState, res) -> str:
    core = res.semantics.args[2]
    first = core.args[1] if isinstance(core, Predicate) else core
    return next(e.percept for e in state.entities if e.ref_id == str(first))


def test_between_two_things_picks_the_one_on_the_line_from_one_to_the_other():
    state, res = _resolved("point at the object between the green block and the blue block")
    assert res.status == "resolved" and not res.reason
    assert _object(state, res) == "cup"


def test_between_keeps_its_and_inside_the_phrase_and_a_later_and_joins_commands():
    r = parse("grab the cup in between the green block and the blue block and then release it", "human")
    assert r.ok and len(r.parts) == 2
    assert str(r.parts[0]).count("related(between") == 2


def test_touching_is_next_to():
    state, res = _resolved("point at the block that is touching the cup")
    assert res.status == "ambiguous" or res.status == "resolved"
    assert "touching" not in parse("point at the block touching the cup", "human").unknown_words


def test_nothing_fits_and_one_of_the_kind_is_seen_takes_it_saying_what_did_not_fit():
    state, res = _resolved("point at the cup on the green block")
    assert res.status == "resolved" and _object(state, res) == "cup"
    assert res.reason == "none is on the green block"


def test_nothing_fits_and_several_of_the_kind_are_seen_asks_which_naming_what_did_not_fit():
    state, res = _resolved("point at the block on the cup")
    assert res.status == "ambiguous"
    assert res.question.startswith("I see no block on the cup. Which block do you mean")
    assert state.pending is not None and len(state.pending.candidates) == 4


def test_a_question_about_a_description_that_fits_nothing_is_not_answered_about_another_thing():
    r = parse("is the cup on the green block red?", "human")
    if r.ok:  # whatever the grammar makes of it, the cup is not taken for a cup on the block
        _, res = resolve(_state(), r.semantics, "human")
        assert not (res.status == "resolved" and res.reason)


def test_the_other_one_answers_which_with_the_candidate_not_just_spoken_of():
    state, res = _resolved("point at the red block on the far right")
    assert res.status == "resolved"
    state, asked = resolve(state, parse("point at the block on the cup", "human").semantics, "human")
    assert asked.status == "ambiguous"
    reds = [c for c in state.pending.candidates if c in ("b_near_left", "b_far_right")]
    state = _only_candidates(state, reds)
    state, done = answer(state, parse("the other one", "human"))
    assert done.status == "resolved" and _object(state, done) == "b_near_left"


def _only_candidates(state: ReferenceState, candidates: list[str]) -> ReferenceState:
    import msgspec

    return msgspec.structs.replace(state, pending=msgspec.structs.replace(state.pending, candidates=tuple(candidates)))


_coord = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False)


@given(_coord, _coord, _coord, _coord, st.floats(min_value=0.05, max_value=0.95))
def test_between_is_symmetric_holds_on_the_segment_and_never_beyond_its_ends(ax, ay, bx, by, t):
    a, b = Percept("a", "block", "", (ax, ay, 0.0)), Percept("b", "block", "", (bx, by, 0.0))
    on = Percept("p", "block", "", (ax + t * (bx - ax), ay + t * (by - ay), 0.0))
    beyond = Percept("q", "block", "", (bx + (bx - ax), by + (by - ay), 0.0))
    if float(np.hypot(bx - ax, by - ay)) < positions.APART_M:
        assert not positions.between(on, a, b)
        return
    assert positions.between(on, a, b) == positions.between(on, b, a) is True
    assert not positions.between(beyond, a, b) and not positions.between(beyond, b, a)


def test_a_part_of_a_group_picks_among_the_group_in_the_robots_view():
    state, res = _resolved("point at the red block in the right portion of the group")
    assert res.status == "resolved" and _object(state, res) == "b_far_right"  # the robot's right is -y
    state, res = _resolved("point at the object in the middle of the blocks")
    assert res.status == "resolved" and _object(state, res) == "cup"


def test_a_part_of_a_group_that_leaves_several_asks_which_of_those():
    state, res = _resolved("point at the block in the left half of the group")
    assert res.status == "ambiguous" and set(state.pending.candidates) == {"b_near_left", "b_far_left"}
    assert "group" not in {e.properties[0] for e in state.entities if e.properties}  # the group is no referent


def test_has_others_on_a_side_counts_them_in_the_persons_view():
    state, res = _resolved("point at the block with a red block in front of it")  # in front: nearer the person
    assert res.status == "resolved" and _object(state, res) == "b_near_right"
    state, res = _resolved("point at the block that has a cup to its left")
    assert res.status == "resolved" and _object(state, res) == "b_far_left"


def test_has_more_than_there_are_fits_nothing_and_asks_saying_so():
    state, res = _resolved("point at the block that has two red blocks next to it")
    assert res.status == "ambiguous" and res.question.startswith("I see no block with two red blocks next to it.")


@given(st.lists(st.tuples(_coord, _coord), min_size=2, max_size=7, unique=True), st.sampled_from(positions.PARTS))
def test_a_part_of_a_group_is_never_empty_and_a_half_is_at_most_half_rounded_up(places, side):
    group = [Percept(f"p{i}", "block", "", (x, y, 0.0)) for i, (x, y) in enumerate(places)]
    kept = positions.in_part(side, group, group, None)
    assert kept and set(kept) <= {p.id for p in group}
    if side in ("left", "right"):
        assert len(kept) == (len(group) + 1) // 2


def test_a_modifier_not_understood_asks_naming_the_words_and_the_answer_finishes_the_command():
    from tests.nlu import corpus

    table = corpus.Table()
    mark, _, _ = corpus.said_on(table, (), "Grab the block that my friend stacked crookedly.", ())
    asked = table.said(mark)
    assert asked == ["Which block do you mean by 'that my friend stacked crookedly', the blue one or the red one?"]
    assert table.requested(mark) == []
    mark, _, _ = corpus.said_on(table, (), "the red one", ())
    assert table.requested(mark) == [("graspObject", ("red_block",))]


def test_a_modifier_not_understood_of_the_only_one_in_sight_is_done_and_said():
    from tests.nlu import corpus

    table = corpus.Table()
    mark, _, _ = corpus.said_on(table, (), "Point at the cup my sister left on the table this morning.", ())
    assert table.said(mark)[0] == ("I will point to the cup, the only one I see, leaving out 'my sister left on "
                                   "the table this morning': I did not understand that part.")
    assert table.requested(mark) == [("pointTo", ("cup",))]


def test_a_modifier_before_another_command_is_not_set_aside():
    from tests.nlu import corpus

    table = corpus.Table()
    mark, _, _ = corpus.said_on(table, (), "Grab the cup my sister washed and then wobble it.", ())
    assert table.requested(mark) == []
