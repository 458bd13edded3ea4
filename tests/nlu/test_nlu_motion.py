"""The robot's own motion as people ask for it (issue 27, engine/language/motion.py): moving itself
refused with its reason, a turn toward a side taken as its look (a measure left out and said), the
robot's own side, fragments that go on with the last look or are asked back, polite wrappers,
openers, hedges and a noun phrase said again."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from engine.language import motion
from engine.nlu import parse
from engine.nlu.lexicon import load
from engine.nlu.utterances import without_repairs
from tests.nlu.corpus import Table, reply_class


def _said(*lines: str) -> tuple[Table, list[str], list]:
    """A fresh table after the lines: what the last one was answered, and what it asked of the world."""
    table = Table()
    for line in lines[:-1]:
        table.say(line)
        assert table.settle()
    said, asked = len(table.said()), len(table.requested())
    table.say(lines[-1])
    assert table.settle()
    return table, table.said()[said:], table.requested()[asked:]


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(["go", "walk", "drive", "head", "move", "back up", "continue", "proceed", "pull forward"]),
       st.sampled_from(["forward", "to the plate", "through the doorway", "straight ahead four feet", "back",
                        "towards the knife", "to your left"]))
def test_moving_itself_is_refused_in_one_sentence_with_its_reason(verb, way):
    _, said, asked = _said(f"{verb} {way}")
    assert said == [motion.cannot_move_itself()] and asked == []
    assert reply_class(said[0]) == "refused"


def test_move_with_a_way_gone_and_no_object_is_the_robot_itself_but_move_alone_asks_what():
    assert _said("Move twenty feet.")[1] == [motion.cannot_move_itself()]
    assert _said("Move.")[1] == ["Move what?"]
    _, said, asked = _said("Grab the knife.", "Move it up.")  # a move of what it holds stays one
    assert asked == [("moveObject", ("knife", "up"))]


@settings(max_examples=15, deadline=None)
@given(st.sampled_from(["turn", "rotate", "swivel", "look", "face"]), st.sampled_from(["forty five", "ten", "90"]))
def test_a_turn_by_degrees_is_a_look_that_way_with_the_measure_said_left_out(verb, number):
    _, said, asked = _said(f"{verb} {number} degrees to the left")
    assert asked == [("look", ("left",))]
    assert f"'{number} degrees'" in said[0] and "fixed way" in said[0]


def test_your_right_is_the_robots_own_right_for_a_look_and_a_held_move():
    assert _said("Turn to your right.")[2] == [("look", ("right",))]
    assert _said("Could you please look to your left?")[2] == [("look", ("left",))]
    assert _said("Grab the knife.", "Move it up.", "Move it to your right.")[2] == [("moveObject", ("knife", "right"))]


def test_a_fragment_goes_on_with_the_last_look_in_its_direction():
    table, said, asked = _said("Turn left.", "And down.")
    assert asked == [("look", ("down",))]
    _, said, asked = _said("Turn left.", "Another fifteen degrees to your right.")
    assert asked == [("look", ("right",))] and "'another fifteen degrees'" in said[0]


def test_going_on_with_a_look_it_already_makes_says_it_cannot_turn_further():
    for fragment in ("A bit more.", "Twenty degrees.", "More to the left."):
        _, said, asked = _said("Look left.", fragment)
        assert asked == [] and len(said) == 1 and reply_class(said[0]) == "refused", (fragment, said)


def test_a_fragment_with_nothing_before_it_is_asked_back_and_the_answer_taken():
    table, said, asked = _said("And down.")
    assert said == [motion.nothing_to_go_on("down")] and asked == []
    table.say("Yes.")
    assert table.settle()
    assert table.requested()[-1] == ("look", ("down",))
    table, said, _ = _said("Twenty degrees.")
    assert said == [motion.nothing_to_go_on(None)]
    table.say("To the right.")
    assert table.settle()
    assert table.requested()[-1] == ("look", ("right",))


def test_more_alone_with_nothing_before_it_still_says_why_it_cannot_go_on():
    said = _said("More.")[1]
    assert len(said) == 1 and reply_class(said[0]) == "refused"


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(["", "um ", "well ", "all right ", "okay so ", "you know ", "uh well "]),
       st.sampled_from(["", "robot ", "can you ", "could you please ", "robot can you please ", "would you "]),
       st.sampled_from(["", " please", " then"]))
def test_openers_wrappers_and_a_trailing_then_change_nothing_done(opener, wrapper, tail):
    result = parse(f"{opener}{wrapper}turn to your right{tail}", "human")
    assert result.ok and result.text_form == "INSTRUCT(human,self,look(self,your_right))", result


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["a", "the", "that"]), st.lists(st.sampled_from(["red", "blue", "small", "big"]), max_size=2),
       st.sampled_from(["block", "cup", "plate"]), st.sampled_from([[], [","], ["er"]]))
def test_a_noun_phrase_said_again_keeps_its_last_version(det, said_first, noun, between):
    lexicon = load()
    words = ["grab", det, *said_first, noun, *between, "the", "red", noun]
    kept = without_repairs([w for w in words if w != "er"], lexicon)
    assert kept == ["grab", "the", "red", noun]


def test_two_things_are_not_a_repair():
    lexicon = load()
    for words in (["put", "the", "cup", "on", "the", "plate"], ["put", "the", "block", "on", "the", "block"],
                  ["give", "the", "human", "the", "cup"]):
        assert without_repairs(words, lexicon) == words


def test_go_or_come_before_a_verb_it_knows_is_that_command_not_a_move_of_its_own():
    for said, meant in (("go grab the cup", "grab the cup"), ("go and find the knife", "find the knife"),
                        ("come and look at the plate", "look at the plate"), ("go ahead and point at it", "point at it"),
                        ("grab the knife and then go find the cup", "grab the knife and then find the cup")):
        assert parse(said, "human").text_form == parse(meant, "human").text_form, said
    assert "moveSelf" in parse("go to the cup", "human").text_form


def test_an_unparsed_utterance_that_begins_with_a_move_of_its_own_is_refused_for_the_move():
    for said in ("go through door on right", "head through gap on left", "walk into kitchen on left"):
        assert not parse(said, "human").ok or "moveSelf" in parse(said, "human").text_form  # a bare noun takes its modifiers
        assert _said(said)[1] == [motion.cannot_move_itself()]
    assert not parse("head through gap on left", "human").ok
    assert not motion.moves_itself_in_part("grab the frobnicator", "human", "Simon", ())


def test_a_long_instruction_opening_with_move_is_tried_on_few_beginnings(monkeypatch):
    """Each beginning tried is a parse: a long instruction is tried on its longest beginnings up to
    a bound on the words they parse in all, not on one beginning per word left."""
    import engine.nlu as nlu

    tried: list[int] = []
    real = nlu.parse

    def counted(text, *args, **kwargs):
        tried.append(len(text.split()))
        return real(text, *args, **kwargs)

    monkeypatch.setattr(nlu, "parse", counted)
    long = ("move the red block two spaces to the left of the blue block so that it sits right beside the "
            "plate and then slide it up until its edge is even with the far edge of the plate")
    assert not motion.moves_itself_in_part(long, "human", "Simon", ())
    assert tried and tried[0] == len(long.split()) - 1  # the longest beginning first
    assert sum(tried) <= motion.PREFIX_WORDS or len(tried) == 1
    tried.clear()
    assert motion.moves_itself_in_part("go through door on right", "human", "Simon", ())  # a short one: every beginning
