"""An English verb the robot lacks is a verb of its own, not a slip of a known one it is a letter
away from (engine/nlu/near_words.py): "smack the cup with the knife" is no "stack", "pat the cup"
no "put". A typist's slip still is asked about or read: a letter swapped, left out or doubled
("garb", "fin"), a key beside the one meant."""

from __future__ import annotations

import string

from engine.nlu import morphology, near_words, readings
from engine.nlu.lexicon import load
from tests.nlu.corpus import Table

# said by the person, own phrasings but the first (aalborg_arm_users' earlier tuning half)
OWN_VERBS = ("smack the cup with the knife", "Pat the cup.", "Chuck the spoon.", "Tape the knife.", "Stick the cup.",
             "Pet the plate.")
SLIPS = (("Garb the cup.", "grab"), ("Fin the knife.", "find"))


def _replies(said: str) -> list[str]:
    table = Table()
    table.say(said)
    assert table.settle()
    return table.said()


def test_an_english_verb_it_lacks_is_refused_never_asked_as_another_verb():
    for said in OWN_VERBS:
        replies = _replies(said)
        assert replies and not any("Do you mean" in r for r in replies), (said, replies)
        assert any("know how" in r for r in replies), (said, replies)


def test_a_typists_slip_of_a_known_verb_is_still_asked_about():
    for said, verb in SLIPS:
        replies = _replies(said)
        assert any(f"Do you mean {verb}" in r for r in replies), (said, replies)


def test_no_english_verb_is_near_a_known_verb_by_a_slip_no_typist_makes():
    """Every English verb one letter (after the first) from a known verb of five letters or fewer."""
    near_by_slip = []
    for verb in sorted(w for w in load().verb_words if w.isalpha() and 3 <= len(w) <= 5):
        for at in range(1, len(verb)):
            for letter in string.ascii_lowercase:
                word = verb[:at] + letter + verb[at + 1:]
                if word == verb or not morphology.is_verb(word):
                    continue
                if near_words.nearest(word, ["the", "cup"], [("someAction", verb)]) is not None:
                    near_by_slip.append((word, verb, readings.slip_kind(word, verb)))
    assert near_by_slip, "no English verb is near a known verb at all"
    assert all(kind <= 1 for _, _, kind in near_by_slip), [n for n in near_by_slip if n[2] > 1][:10]
