"""What people say to a robot that is no command (issue 27.3, docs/language/statements.md): a statement
over any subject kept as a belief, the speaker's own verb as a remark, an offer of help answered, a
question read without its words of time or place, the person's own next step taken."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from engine.dialogue import offers, statements
from engine.language import promises
from engine.nlu import question_forms
from schemas import events
from tests.nlu.corpus import Table

NOUNS = ("lid", "jar", "code", "key", "drawer", "switch", "door", "recipe", "card", "remote", "safe", "mat")
DETS = ("the", "this", "that", "every", "another")  # "my ...": the remarks' (engine/dialogue/remarks.py)
PREPS = ("of", "for", "on", "in", "near", "under", "behind", "from")
VERBS = ("is", "are", "might", "should", "needs", "has", "was", "must", "can")
RESTS = ("loose", "be off", "open", "to go away", "a cap", "broken", "2580")
QUANTIFIED = ("one of them", "some of these", "all three of the jars", "none of the boxes", "each of those")


@st.composite
def subjects(draw):
    """A noun phrase: a determiner, a noun, and up to two phrases after it ("the lid of the jar")."""
    words = [draw(st.sampled_from(DETS)), draw(st.sampled_from(NOUNS))]
    for _ in range(draw(st.integers(0, 2))):
        words += [draw(st.sampled_from(PREPS)), "the", draw(st.sampled_from(NOUNS))]
    return words


@settings(max_examples=150, deadline=None)
@given(st.one_of(subjects(), st.sampled_from(QUANTIFIED).map(str.split)), st.sampled_from(VERBS),
       st.sampled_from(RESTS))
def test_the_verb_of_a_statement_is_found_after_any_subject(subject, verb, rest):
    ws = subject + [verb, *rest.split()]
    assert statements.subject_and_verb(ws) == len(subject), ws


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(("grab", "put", "find", "move", "point", "if", "when", "what", "please", "you", "i")),
       subjects(), st.sampled_from(VERBS))
def test_a_command_a_question_or_a_clause_is_no_statement_about_the_world(first, subject, verb):
    assert statements.subject_and_verb([first, *subject, verb, "open"]) is None


def test_a_description_with_a_relative_clause_is_no_statement():
    assert statements.subject_and_verb("the one that is red".split()) is None


def test_a_statement_over_any_subject_is_kept_as_a_belief_and_said_from_the_robots_side():
    table = Table()
    mark = len(table.journal.entries)
    table.line("The code for crate 3 is 2580")
    judged = table.records(events.ClaimJudged, mark)
    assert [j.judged for j in judged] == ["believed"]
    assert table.said(mark) == ["I take your word that the code for crate 3 is 2580; I cannot see that for myself."]


def test_the_speakers_own_verb_the_robot_lacks_is_a_remark_not_an_action_to_teach():
    table = Table.after("I adore your voice")
    assert table.said() == ["I take it that you adore my voice; there is nothing for me to do."]
    table = Table.after("i apologize for not letting you know")
    assert table.said() == ["I take it that you apologize for not letting me know; there is nothing for me to do."]


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(("can", "could", "may", "shall", "should")), st.sampled_from(sorted(offers.HELP_VERBS)),
       st.sampled_from(("you", "it again", "anything for you", "")))
def test_an_offer_of_help_is_an_offer_whatever_its_verb(modal, verb, rest):
    assert offers.offered(f"{modal} I {verb} {rest}?".replace(" ?", "?"))


@given(st.sampled_from(("hand", "give", "pass", "grab", "take")), st.sampled_from(("can", "may", "shall")))
def test_a_hand_over_offered_is_no_offer_of_help(verb, modal):
    assert not offers.offered(f"{modal} I {verb} you the cup?")


def test_an_offer_is_answered_with_what_the_robot_needs():
    assert Table.after("do you have any questions for me?").said() == [offers.NO_QUESTION]
    table = Table.after("Grab the block.", "can I answer any questions for you?")
    assert table.said()[-1].startswith(offers.ASKED_AGAIN) and table.said()[-1].endswith("?")


@given(st.sampled_from(("do", "try", "check", "handle")), st.sampled_from(("", " it", " that")),
       st.sampled_from(("", "ok ", "sure, ", "alright ")))
def test_the_persons_own_next_step_is_a_promise(verb, thing, opener):
    assert promises.promised(f"{opener}I will {verb}{thing}")


@given(st.sampled_from(("grab", "put", "point at", "move", "find", "hand you")))
def test_an_announced_action_is_no_promise(verb):
    assert not promises.promised(f"I will {verb} the cup")


@given(st.sampled_from(("what do you see", "where is the cup", "is the knife on the plate", "how many cups can you see")),
       st.sampled_from(("right now", "at the moment", "currently", "nearby", "from where you are", "close by")))
def test_a_question_is_read_without_its_words_of_time_or_place(question, trail):
    assert question_forms.plainer(f"{question} {trail}".split()) == question.split()


def test_a_side_at_the_end_of_a_question_is_kept():
    assert question_forms.plainer("is the cup on the right".split()) is None
    assert question_forms.plainer("grab the cup now".split()) is None
