"""A noun the robot has no kind for, with a description that picks out one thing in sight: asked about as
that thing (engine/language/described_thing.py, docs/language/attribute_things.md section 4). The five
phrasings were written for this test before the code (before: 0 of 5 asked, 1 failed, 1 refused, 2 not
understood and 1 taken by a spelling for another word; after: 3 of 5 asked; "widget" is still taken for "wide", and "the red square" does not parse: a
shape word for the noun)."""

from __future__ import annotations

from tests.nlu import corpus

OWN_PHRASINGS = ["grab the red gizmo", "point at the blue widget near the plate", "take the red doodad that is closest to you",
                 "pick up the red brick that is furthest from you", "point at the red square that is near the plate"]
PICK_UP = ("I will teach you how to pick up the knife.", "Find the knife.", "Grasp it.", "Move it up.",
           "That is how you pick up the knife.", "Release the knife.")


def _run(text: str, before: tuple[str, ...] = ()):
    return corpus.run_case(corpus.Case(group="described", text=text, expect="question", primitives=(), before=before))


def test_own_phrasings_ask_about_the_thing_described():
    replies = {t: _run(t, PICK_UP if "pick" in t else ()).replies for t in OWN_PHRASINGS}
    asked = [t for t, said in replies.items() if said[-1:] and said[-1].endswith("Do you mean the red block?")]
    assert asked == [OWN_PHRASINGS[0], OWN_PHRASINGS[2], OWN_PHRASINGS[3]], replies
    assert replies["grab the red gizmo"] == ("I do not see a red gizmo. Do you mean the red block?",)


def test_yes_does_it_with_the_thing_asked_about():
    out = corpus.run_case(corpus.Case(group="described", text="Yes.", expect="understood", primitives=(),
                                      before=("grab the red gizmo",)))
    assert out.primitives == ("graspObject",) and out.arguments[0][0] == "red_block", out


def test_a_description_that_picks_out_none_or_several_is_not_asked_about():
    assert "Do you mean" not in " ".join(_run("grab the blue gizmo").replies)  # the blue block and the blue cup
    assert "Do you mean" not in " ".join(_run("grab the gizmo").replies)  # nothing said but the noun
    assert "Do you mean" not in " ".join(_run("grab the green gizmo").replies)  # nothing green
