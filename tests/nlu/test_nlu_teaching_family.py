"""The teaching family's corpus blocks (issue 27.5/27.6), checked for the objects acted on:
tests/nlu/corpus.toml says which primitives run, these say on what."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.language import correction_words, free_hand
from schemas import events
from schemas.scripts import IfElse, RepeatUntil, Script, step
from schemas.terms import pred
from tests.nlu.corpus import Table


def _requested(before: tuple[str, ...], line: str) -> list[tuple[str, tuple[str, ...]]]:
    table = Table.after(*before)
    mark = len(table.journal.entries)
    assert table.line(line), line
    assert table.replays()
    return table.requested(mark)


def _said_after(before: tuple[str, ...], line: str) -> tuple[Table, int, list[str]]:
    table = Table.after(*before)
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table, mark, table.said(mark)


@pytest.mark.parametrize("line, wanted", [
    ("Not the red one, the blue one.", "blue_block"), ("The blue block, not the red one.", "blue_block"),
    ("The plate instead of the block.", "plate"), ("Not the red block but the knife.", "knife"),
    ("Not that block.", "blue_block"), ("Wrong block.", "blue_block"), ("Oops, the blue one.", "blue_block"),
    ("Whoops, sorry, the plate.", "plate"), ("Make that the plate.", "plate"), ("Try the other one.", "blue_block"),
    ("Nope, the other.", "blue_block")])
def test_a_correction_in_peoples_words_replaces_the_last_reference(line, wanted):
    assert _requested(("Find the knife.", "Grab the red block."), line) == [
        ("releaseObject", ("red_block",)), ("graspObject", (wanted,))]


@pytest.mark.parametrize("line, wanted", [("Look at the blue one.", ("look", "blue_block")),
                                          ("Grab the blue one instead.", ("graspObject", "blue_block")),
                                          ("Find the blue one.", ("findObject", "blue_block"))])
def test_one_with_no_noun_takes_the_noun_of_the_last_commands_object(line, wanted):
    [(name, args)] = _requested(("Point at the red block.",), line)
    assert (name, args[0]) == wanted


def test_a_bare_one_with_nothing_said_before_is_still_asked_about():
    table = Table()
    mark = len(table.journal.entries)
    table.line("Point at the blue one.")
    assert table.said(mark) == ["Which one do you mean, the block or the cup?"]


@pytest.mark.parametrize("line, wanted", [("No, the knife.", ("graspObject", "knife")),
                                          ("Not the plate, the cup.", ("graspObject", "cup")),
                                          ("No, point at the cup.", ("pointTo", "cup"))])
def test_a_correction_while_the_robot_still_acts_stops_it_first(line, wanted):
    table, mark, said = _said_after(("!Grab the plate.",), line)
    assert said[0] == "Ok, I stopped grasping the plate.", said
    assert [(n, a[0]) for n, a in table.requested(mark)] == [wanted]
    first, *_ = sorted(table.engine.state["goals"].records.values(), key=lambda r: r.goal_id)
    assert first.status == "cancelled", "the grasp corrected is cut short, not finished"
    assert table.replays()


CLOSINGS = ["That's the end of the lesson.", "We're through.", "Lesson over.", "That will be all, thanks.",
            "Okay, you can stop learning now.", "There you go, that's how it's done.",
            "Alright, I have shown you everything.", "End of the demonstration.", "That should be it for now."]


@pytest.mark.parametrize("closing", CLOSINGS)
def test_a_lesson_ended_in_peoples_words_keeps_its_steps(closing):
    table = Table.after("I will teach you how to stow the knife.", "Grab the knife.", "Move it up.")
    mark = len(table.journal.entries)
    assert table.line(closing)
    assert table.said(mark) == ["Ok."]
    goals = table.engine.state["goals"]
    assert not goals.learning
    assert [s.name for s in goals.scripts["stow"].body] == ["graspObject", "moveObject"]
    assert table.replays()


@pytest.mark.parametrize("closing", ["Lesson over.", "We're through.", "That will be all."])
def test_a_lesson_end_with_no_lesson_open_says_there_is_nothing_to_end(closing):
    table = Table()
    mark = len(table.journal.entries)
    table.line(closing)
    assert table.said(mark) == ["I am not learning an action now, so there is nothing to end."]
    assert not table.engine.state["goals"].scripts


def test_the_following_tasks_said_at_once_are_each_a_step_in_order():
    table = Table.after("I will teach you how to serve the plate.", "Grab the plate.",
                        "Do the following tasks: point at the knife, then look left.", "Lesson over.")
    assert [s.name for s in table.engine.state["goals"].scripts["serve"].body] == ["graspObject", "pointTo", "look"]
    assert table.replays()


@pytest.mark.parametrize("line, refusal", [
    ("Wait for me to take the spoon.", "Sorry, I cannot wait for you to take the spoon as a step yet"),
    ("Then wait while Ada moves the cup.", "Sorry, I cannot wait while Ada moves the cup as a step yet"),
    ("Ask me where the plate goes.", "Sorry, I cannot ask a question as a step yet"),
    ("Now ask the person which block to use.", "Sorry, I cannot ask a question as a step yet")])
def test_a_step_it_cannot_take_is_refused_in_one_sentence_and_the_lesson_goes_on(line, refusal):
    table = Table.after("I will teach you how to serve the plate.", "Grab the plate.")
    mark = len(table.journal.entries)
    assert table.line(line)
    said = table.said(mark)
    assert said[0].startswith(refusal) and said[1:] == ["I did not add that step to serve."], said
    assert not table.requested(mark)
    table.line("Look up.")
    table.line("That will be all.")
    assert [s.name for s in table.engine.state["goals"].scripts["serve"].body] == ["graspObject", "look"]


NOES = ["Nah.", "No thanks.", "No, never mind.", "Oh, no way.", "Neither of them.", "Not really.", "No, don't."]


@pytest.mark.parametrize("no", NOES)
def test_a_no_in_peoples_words_answers_the_robots_question_and_drops_it(no):
    table = Table.after("Point at the block.")
    mark = len(table.journal.entries)
    assert table.line(no)
    assert table.said(mark) == ["Ok, I will not point anything then."] or table.said(mark)[0].startswith("Ok, I will not")
    assert table.engine.state["language"].refs.pending is None
    assert not table.requested(mark)


@pytest.mark.parametrize("no", NOES[:4])
def test_a_no_in_peoples_words_to_an_alias_question_keeps_the_lesson(no):
    table = Table.after("I will teach you how to fetch me the knife.", "Grab the knife.",
                        "That is how you fetch me the knife.", "I will teach you how to hand me the spoon.")
    before = table.engine.state["goals"].scripts["fetch"]
    mark = len(table.journal.entries)
    assert table.line(no)
    assert table.said(mark) == ["Ok, I will keep 'hand' as 'fetch'; nothing new is learned."]
    assert table.engine.state["goals"].scripts == {"fetch": before}
    assert not table.engine.state["goals"].learning


HAND_OVER = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.",
             "I will grab the knife.", "@human graspObject knife", "Release the knife.",
             "That is how you pass me the knife.", "@human releaseObject knife")


@pytest.mark.parametrize("line", ["I'm handing you the cup.", "You can take the cup from me.",
                                  "I am now giving you the cup.", "I'd like to give you the cup.",
                                  "Ada is going to hand you the cup."])
def test_the_role_swap_in_peoples_wordings_ends_with_the_robot_taking_the_cup(line):
    table = Table.after(*HAND_OVER)
    mark = len(table.journal.entries)
    assert table.line(line)
    assert table.said(mark) == ["Ok."]
    for done in ("@human graspObject cup", "@human moveObject cup forward", "@human releaseObject cup"):
        table.line(done)
    assert ("graspObject", ("cup",)) in table.requested(mark)
    assert table.replays()


@pytest.mark.parametrize("line, wanted", [("Grab the cup.", "cup"), ("Point at the plate and then grab the cup.", "cup"),
                                          ("Take hold of the red block.", "red_block")])
def test_a_grasp_said_while_another_grasp_runs_puts_that_down_first(line, wanted):
    table, mark, said = _said_after(("!Grab the knife.",), line)
    assert said[0] == "I will put the knife down first.", said
    names = [(n, a[0]) for n, a in table.requested(mark)]
    assert names[-2:] == [("releaseObject", "knife"), ("graspObject", wanted)]
    assert table.replays()


def test_a_grasp_after_a_release_that_waits_puts_nothing_down():
    table = Table.after("Grab the knife.", "!Release the knife.")
    mark = len(table.journal.entries)
    assert table.line("Grab the plate.")
    assert "I will put the knife down first." not in table.said(mark)
    assert [(n, a[0]) for n, a in table.requested(mark)][-1] == ("graspObject", "plate")


GOALS = st.lists(st.tuples(st.sampled_from(["graspObject", "releaseObject", "placeObject", "pointTo", "look", "carry"]),
                           st.sampled_from(["self", "human"]), st.sampled_from(["cup", "knife", "plate"])), max_size=8)
CARRY = Script(name="carry", params=("?actor", "?object"), args=("?actor", "?object"), effects=(),
               body=(step("?actor", "graspObject", "?object"), step("?actor", "moveObject", "?object", "up")))


@given(GOALS, st.sampled_from([None, "cup", "knife"]))
def test_the_hand_after_goals_is_what_the_last_grasp_took_unless_let_go_since(goals, start):
    hand = start
    for name, actor, thing in goals:
        hand = free_hand.hand_after(pred(name, actor, thing), "self", {"carry": CARRY}, hand)
    expected = start
    for name, actor, thing in goals:
        if actor == "self" and name in ("graspObject", "carry"):
            expected = thing
        elif actor == "self" and name in ("releaseObject", "placeObject"):
            expected = None
    assert hand == expected


@given(st.lists(st.sampled_from(["no", "nope", ",", "the", "blue", "red", "one", "not", "cup", "instead", "of",
                                 "wrong", "i", "meant", "other", "block", "but", "please"]), max_size=9))
def test_a_correction_read_from_any_words_names_only_words_said(words):
    said = correction_words.read(words)
    if said is not None:
        assert set(said.instead) | set(said.not_meant) <= set(words) | {"one", "that"}
        assert "," not in said.instead + said.not_meant


@pytest.mark.parametrize("line, wanted", [("Let go of it.", ("releaseObject", "cup")), ("Drop it.", ("releaseObject", "cup")),
                                          ("Put it on the plate.", ("placeObject", "cup")),
                                          ("Place it next to the red block.", ("placeObject", "cup")),
                                          ("Look at it.", ("look", "knife"))])
def test_it_is_what_is_held_when_the_verb_acts_on_what_is_in_hand(line, wanted):
    table, mark, _ = _said_after(("Grab the cup.", "Point at the knife."), line)
    [(name, args)] = table.requested(mark)
    assert (name, args[0]) == wanted
    assert table.replays()


@pytest.mark.parametrize("line, verb", [("I'll show you how to bring me the plate.", "bring"),
                                        ("I am going to show you how to fetch the cup for me.", "fetch"),
                                        ("Now I will teach you how to hand me the red block.", "hand"),
                                        ("I want to show you how to give me the spoon.", "give")])
def test_an_alias_of_a_learned_action_is_asked_about_and_the_lesson_kept(line, verb):
    table, mark, said = _said_after(HAND_OVER, line)
    before = table.engine.state["goals"].scripts["pass"]
    assert said == [f"I know '{verb}' as 'pass'. Shall I learn '{verb}' as a new action?"]
    assert not table.engine.state["goals"].learning
    table.line("Nah.")
    assert table.engine.state["goals"].scripts == {"pass": before}


@pytest.mark.parametrize("line, inner", [("I'm going to show you how to shake it.", "shake"),
                                         ("Now I will show you how to present the plate.", "present"),
                                         ("I am about to show you how to salute.", "salute")])
def test_a_lesson_begun_inside_another_says_so_and_both_are_kept(line, inner):
    table, mark, said = _said_after(("I will teach you how to stow the knife.", "Grab the knife."), line)
    assert said[0].startswith(f"I will learn how to {inner} as a step of how to stow")
    for next_line in ("Look up.", "That's the end of the lesson.", "Move it up.", "We're through."):
        table.line(next_line)
    scripts = table.engine.state["goals"].scripts
    assert [s.name for s in scripts[inner].body] == ["look"]
    assert [s.name for s in scripts["stow"].body] == ["graspObject", inner, "moveObject"]


def test_a_lesson_that_would_call_itself_through_another_is_refused_in_peoples_words_and_kept_open():
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.", "That's all.", "Release the knife.",
                        "I will teach you how to shake the knife.", "Wave the knife.", "Lesson over.",
                        "Release the knife.", "I will teach you how to wave the knife.", "Shake the knife.")
    old = table.engine.state["goals"].scripts["wave"]
    mark = len(table.journal.entries)
    assert table.line("We're through.")
    [refusal] = table.said(mark)
    assert refusal.startswith("I cannot learn how to wave like this: wave calls shake and then shake calls wave")
    assert [ls.name for ls in table.engine.state["goals"].learning] == ["wave"], "the lesson stays open"
    assert table.engine.state["goals"].scripts["wave"] == old, "the old lesson is kept"


def test_a_step_said_by_an_alias_of_the_action_taught_is_the_call_that_is_refused():
    table = Table.after(*HAND_OVER, "I will teach you how to pass me the cup.", "Hand me the cup.",
                        "@human graspObject cup")
    mark = len(table.journal.entries)
    assert table.line("That will be all.")
    [refusal] = table.said(mark)
    assert refusal.startswith("I cannot learn how to pass like this: pass calls pass, so it would never stop.")
    assert [ls.name for ls in table.engine.state["goals"].learning] == ["pass"]


# ---- fifth session: corrections judged, explained, turned round, placed again; asides; waiting as a step ----
@pytest.mark.parametrize("line", ["That's the wrong block.", "This is the incorrect one.", "It's the wrong block.",
                                  "That is not the right block.", "That isn't the correct one.",
                                  "That's not the one I wanted."])
def test_a_statement_that_judges_the_thing_just_taken_badly_is_a_correction_not_a_claim(line):
    table, mark, said = _said_after(("Grab the red block.",), line)
    assert table.requested(mark) == [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))], said
    assert not table.records(events.ClaimJudged, mark), "no claim that it is the block was judged"
    assert table.replays()


@pytest.mark.parametrize("line, kept", [
    ("No, the drawer opens by pulling the handle.", "the drawer opens by pulling the handle"),
    ("Nope, the lid comes off when you twist it.", "the lid comes off when I twist it"),
    ("No, the cup is for drinking.", "the cup is for drinking"),
    ("Actually, the bottle needs to stay upright.", "the bottle needs to stay upright")])
def test_a_no_before_how_a_thing_works_is_kept_as_a_belief_in_one_sentence(line, kept):
    table, mark, said = _said_after(("Grab the red block.",), line)
    assert said == [f"I take your word that {kept}; I cannot see that for myself."]
    assert [c.judged for c in table.records(events.ClaimJudged, mark)] == ["believed"]
    assert not table.requested(mark)


@pytest.mark.parametrize("line", ["No, the other way.", "The other side.", "Wrong way, the other direction.",
                                  "Nope, the opposite way, please."])
def test_the_other_way_turns_the_last_move_round(line):
    table, mark, said = _said_after(("Grab the cup.", "Move it left a bit."), line)
    assert table.requested(mark) == [("moveObject", ("cup", "right_a_bit"))], said
    assert table.replays()


def test_the_other_way_after_no_move_is_not_taken_as_one():
    table, mark, said = _said_after(("Point at the cup.",), "The other way.")
    assert not table.requested(mark) and not any("otherWay" in s for s in said), said


@pytest.mark.parametrize("line, relation, reference", [
    ("No, behind the plate.", "behind", "plate"), ("On the plate.", "on", "plate"),
    ("Actually, next to the knife.", "next_to", "knife"), ("I meant to the left of the red block.", "left_of", "red_block")])
def test_a_place_said_after_a_placement_puts_the_same_thing_there_instead(line, relation, reference):
    table, mark, said = _said_after(("Put the cup next to the blue block.",), line)
    chosen = table.records(events.PlacementChosen, mark)
    assert [(c.object, c.relation, c.reference) for c in chosen] == [("cup", relation, reference)], said
    assert table.replays()


@pytest.mark.parametrize("text", ["The cup is blue. Grab it.", "Grab the cup. It is blue.",
                                  "The knife is clean. Look at it.", "The plate is white, point at it please."])
def test_a_statement_with_a_command_gets_the_commands_reply_and_is_kept_as_judged(text):
    table, mark, said = _said_after((), text)
    assert said == ["Ok."]
    assert [c.judged for c in table.records(events.ClaimJudged, mark)] in (["agreed"], ["believed"])
    assert table.requested(mark)
    assert table.replays()


def test_a_statement_found_wrong_is_still_said_beside_the_command():
    table, mark, said = _said_after((), "The red block is next to the plate. Point at it.")
    assert said[0].startswith("No, ") and said[-1] == "Ok."
    assert [c.judged for c in table.records(events.ClaimJudged, mark)] == ["corrected"]


def test_statements_alone_are_each_answered():
    table, mark, said = _said_after((), "The plate is white. The knife is silver.")
    assert len(said) == 2 and all(s.startswith("Yes, ") for s in said)


WAITING = ("I will teach you how to serve the plate.", "Wait until the red block is on the plate.", "Grab the knife.",
           "That's how you serve the plate.")


def test_wait_until_is_learned_as_a_step_that_waits_while_the_condition_does_not_hold():
    table, mark, said = _said_after(WAITING[:1], WAITING[1])
    assert len(said) == 1 and said[0].startswith("Ok, each time I serve, I will wait until the red block is on the ")
    assert said[0].endswith(" before I go on.")  # the plate as the action's input, as a condition names it
    for line in WAITING[2:]:
        table.line(line)
    body = table.engine.state["goals"].scripts["serve"].body
    waiting, grasp = body
    assert isinstance(waiting, IfElse) and str(waiting.condition).startswith("not(related(on,")
    assert isinstance(waiting.then[0], RepeatUntil) and waiting.then[0].body == (step("?actor", "wait", "1"),)
    assert grasp.name == "graspObject"
    mark = len(table.journal.entries)
    table.line("Serve the plate.")
    assert not table.requested(mark), "the red block is not on the plate: it waits"
    assert table.engine.state["goals"].active is not None
    table.line("Stop.")
    assert table.replays()


def test_a_wait_until_the_condition_holds_goes_straight_on():
    table = Table.after(*WAITING, "Put the red block on the plate.")
    mark = len(table.journal.entries)
    table.line("Serve the plate.")
    assert [name for name, _ in table.requested(mark)][-1] == "graspObject"
    assert table.replays()


def test_wait_until_outside_a_lesson_is_refused_and_nothing_waits():
    table, mark, said = _said_after((), "Wait until the knife is on the plate.")
    assert said[0].startswith("Sorry, I cannot wait until the knife is on the plate now")
    assert table.engine.state["goals"].active is None


@pytest.mark.parametrize("closing", ["That completes the task.", "Now you've learned it.", "That concludes the lesson.",
                                     "I'm done teaching you.", "We're all set.", "This wraps up our lesson.",
                                     "No more steps.", "Nothing more to it.", "That'll do.", "I think that's it.",
                                     "Done teaching.", "That is all the steps.", "Now you know how to stow it."])
def test_a_lesson_closed_in_more_of_peoples_words_is_learned(closing):
    table = Table.after("I will teach you how to stow the knife.", "Grab the knife.")
    table.line(closing)
    goals = table.engine.state["goals"]
    assert not goals.learning and [s.name for s in goals.scripts["stow"].body] == ["graspObject"]
