"""Seed 002's clarifications in a person's words (tests/nlu/clarifications.toml): every phrasing
parses as its canonical phrase does, for any object and relation, so the task learner makes the
same edit (tests/transparency/test_clarification_corpus.py checks the edits themselves)."""

from __future__ import annotations

import tomllib
from pathlib import Path

from hypothesis import given, strategies as st

from engine import nlu

DATA = tomllib.loads(Path(__file__).with_name("clarifications.toml").read_text())
PAIRS = [(a["canonical"], p) for a in DATA["answer"] for p in a["phrasings"]]


def _semantics(template: str, **words: str) -> str:
    parsed = nlu.parse(template.format(**words), "human", "Simon", ())
    assert parsed.ok, (template, words, parsed.error)
    return parsed.text_form


@given(st.sampled_from(PAIRS), st.sampled_from(DATA["objects"]), st.sampled_from(DATA["objects"]),
       st.sampled_from(DATA["relations"]))
def test_a_phrasing_of_a_clarification_parses_as_its_canonical_phrase(pair, obj, reference, relation):
    canonical, phrasing = pair
    words = {"o": obj, "r": reference, "rel": relation}
    assert _semantics(phrasing, **words) == _semantics(canonical, **words)


def test_every_phrasing_of_every_clarification_parses_as_its_canonical_phrase_for_the_first_words():
    words = {"o": DATA["objects"][0], "r": DATA["objects"][-1], "rel": DATA["relations"][0]}
    assert [p for c, p in PAIRS if _semantics(p, **words) != _semantics(c, **words)] == []


# --- corrections while the clean-up task is shown (its corpus's taught state) ----------------
def _shown():
    from tests.transparency import test_clarification_corpus as clarifying

    return clarifying._shown()


def _objectives(session) -> list[str]:
    from engine.transparency import learning

    return sorted(str(r) for r in learning.current_action(session.value.learning).objectives)


def test_a_correction_after_a_refused_clarification_takes_back_nothing_before_it():
    """'Forget about the plate' (not on the table) is refused, so 'No, I meant the yellow block'
    corrects that, not the blue block forgotten before it."""
    corrected, said_right = _shown(), _shown()
    for line in ("Forget about the blue block", "Forget about the plate", "No, I meant the yellow block"):
        corrected.say(line)
    for line in ("Forget about the blue block", "Forget about the yellow block"):
        said_right.say(line)
    assert _objectives(corrected) == _objectives(said_right)


def test_undo_that_while_a_task_is_shown_takes_back_the_last_clarification_and_says_so():
    from tests.transparency.table_session import said

    session = _shown()
    before = _objectives(session)
    session.say("Forget about the blue block")
    assert _objectives(session) != before
    assert said(session.say("Undo that")) and _objectives(session) == before
    assert said(session.say("Undo that")) == [
        "Sorry, I cannot do that now: you have not told me anything about this move to take back."]
