"""Compass directions in people's words (issue 27 item 3; docs/language/clauses.md section 1): "to the
east", "towards the west", "due south", "south west", "north-east", "up north" are the compass point the
lexicon has ("east", "southwest"); "to the east of the plate" stays a placement. Phrasings written for
this test (before the code), none taken from a corpus."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from tests.nlu.forms import form as _form
from engine.nlu.compass_words import as_compass_points
from tests.nlu import corpus


@pytest.mark.parametrize("said, plain", [
    ("turn toward the east", "turn east"),
    ("face due south", "face south"),
    ("rotate towards the west", "rotate west"),
    ("slide the red block to the south", "slide the red block south"),
    ("look out to the south east", "look southeast"),
    ("go to the north-west", "go northwest"),
])
def test_a_compass_point_said_with_its_preposition_is_the_point(said, plain):
    assert _form(said) == _form(plain)


@pytest.mark.parametrize("corner", ["northeast", "northwest", "southeast", "southwest"])
def test_a_corner_of_the_compass_is_a_direction_not_a_thing(corner):
    form = _form(f"move {corner}")
    assert f"{corner}(X)" not in form and corner in form


@pytest.mark.parametrize("text, relation", [
    ("put the cup to the east of the plate", "left_of"),
    ("put the knife to the north of the plate", "in_front_of"),
    ("place the red block on the south side of the blue block", "behind"),
])
def test_a_compass_point_of_a_thing_stays_a_placement(text, relation):
    assert f"putObject(self,X,{relation},Y)" in _form(text)


def test_driving_north_east_is_refused_in_one_sentence_not_asked_about_a_thing():
    outcome = corpus.run_case(corpus.Case("compass", "head off to the north east three metres", "refused", (), ()))
    assert outcome.reply_class == "refused", outcome.replies
    assert "northeast" not in " ".join(outcome.replies).replace("north east", "")


@given(st.text(alphabet="nsewortha -", max_size=30))
@settings(max_examples=150, deadline=None)
def test_words_with_no_compass_point_are_left_as_said(text):
    if not any(p in text.lower() for p in ("north", "south", "east", "west")):
        assert as_compass_points(text) == text


@pytest.mark.parametrize("said, plain", [("turn to face west", "face west"), ("rotate to face the plate", "face the plate"),
                                         ("pivot to face due north", "face north")])
def test_a_turn_said_with_what_it_is_for_is_the_face_itself(said, plain):
    assert _form(said) == _form(plain)
