"""A verb taught as an action of its own is that action's name, though the lexicon has the word
as a verb of another action (issue 27.5): said, it does the lesson with the lesson's own
parameters, and what those cannot take is said as left out. A verb said alone asks what, in the
verb said."""

import pytest


def _points_at(verb: str) -> str:
    return f"action {verb}(?actor,?arg_1)\n  ?actor.pointTo(?arg_1)\nend\n"


def _requested(s) -> list[tuple[str, tuple[str, ...]]]:
    return [(e.record.name, e.record.args) for e in s.events("action_requested")]


@pytest.mark.parametrize(("verb", "line", "replies", "requested"), [
    ("stack", "Stack the blocks.", ["I will stack the blue block, then stack the red block.", "Ok.", "Ok."],
     [("pointTo", ("blue_block",)), ("pointTo", ("red_block",))]),
    ("pile", "Pile the red block.", ["Ok."], [("pointTo", ("red_block",))]),
    ("move", "Move the red block left.", ["I will move the red block, leaving out 'left': moving takes no direction.", "Ok."],
     [("pointTo", ("red_block",))]),
    ("put", "Put the cup on the plate.",
     ["I will put the cup, leaving out 'the plate': I don't know how to do it that way.", "Ok."], [("pointTo", ("cup",))]),
    ("lift", "Lift the cup.", ["Ok."], [("pointTo", ("cup",))]),
])
def test_a_verb_taught_as_its_own_action_does_the_lesson_with_its_parameters(run_session, tmp_path, verb, line, replies,
                                                                             requested):
    asl = tmp_path / "taught.asl"
    asl.write_text(_points_at(verb))
    s = run_session(f"human: {line}\n", knowledge=asl)
    assert s.replies == replies
    assert _requested(s) == requested
    assert s.replays_exactly()


def test_the_collective_place_a_lesson_cannot_take_is_left_out_in_words(run_session, tmp_path):
    asl = tmp_path / "taught.asl"
    asl.write_text(_points_at("put"))
    s = run_session("human: Put the blocks on top of each other.\n", knowledge=asl)
    assert s.replies[0] == "I will put the blue block, leaving out 'each other': I don't know how to do it that way."
    assert not any("eachOther" in r for r in s.replies)
    assert _requested(s) == [("pointTo", ("blue_block",)), ("pointTo", ("red_block",))]


def test_without_a_lesson_the_lexicon_verb_still_does_its_own_action(run_session, tmp_path):
    asl = tmp_path / "other.asl"
    asl.write_text(_points_at("tidy"))
    s = run_session("human: Stack the red block on the blue block.\n", knowledge=asl)
    assert [name for name, _ in _requested(s)][-1:] == ["placeObject"]


@pytest.mark.parametrize(("line", "question"), [("Stack.", "Stack what?"), ("Pile up.", "Pile up what?"),
                                                ("Stack up.", "Stack up what?"), ("Grab.", "Grab what?")])
def test_a_verb_said_alone_asks_what_in_the_verb_said(run_session, line, question):
    assert run_session(f"human: {line}\n").replies == [question]


def test_a_verb_taught_in_the_lexicons_frame_keeps_that_frame_when_used(run_session):
    """'fetch' taught as "fetch me the blue block" (pass's frame: the person is the recipient) is
    the same lesson when said later: "Fetch the red block." hands it over, never 'Fetch what?'."""
    s = run_session("human: Let me teach you how to fetch me the blue block\n"
                    "human: Grasp the blue block.\nhuman: Release the blue block.\n"
                    "human: That's how you fetch me the blue block.\nhuman: Fetch the red block.\n")
    assert "Fetch what?" not in s.replies
    assert ("graspObject", ("red_block",)) in _requested(s)
