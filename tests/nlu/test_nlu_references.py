"""Reference resolution (GH-POWER): table-driven resolved forms, chains, ambiguity, grounding."""

from __future__ import annotations

import tomllib
from pathlib import Path

import msgspec
import pytest

from common.term_syntax import parse_term
from engine.nlu import parse
from engine.nlu.references import (
    ReferenceState,
    Resolution,
    advertise_vision,
    answer,
    bind,
    grounding,
    observe_objects,
    resolve,
)

def load_table() -> dict:
    """The utterance table next to this file."""
    with open(Path(__file__).with_name("utterances.toml"), "rb") as f:
        return tomllib.load(f)


CASES = [u for u in load_table()["utterance"] if "resolved" in u or "status" in u]


def _say(state: ReferenceState, text: str, speaker: str = "human") -> tuple[ReferenceState, Resolution]:
    r = parse(text, speaker)
    assert r.ok, r.error
    return resolve(state, r.semantics, speaker)


@pytest.mark.parametrize("case", CASES, ids=[c["text"] for c in CASES])
def test_semantics_after_resolution(case, make_scene):
    state = make_scene()
    speaker = case.get("speaker", "human")
    for before in case.get("before", []):
        state, res = _say(state, before, speaker)
        assert res.status == "resolved", res.reason
    state, res = _say(state, case["text"], speaker)
    assert res.status == case.get("status", "resolved"), res.reason
    if "resolved" in case:
        assert res.semantics == parse_term(case["resolved"])
    if "hypothesised" in case:
        assert res.hypothesised == case["hypothesised"]
    for ref_id, percept in case.get("grounded", {}).items():
        assert grounding(state, ref_id) == percept


def test_resolution_count():
    assert len(CASES) >= 40


def test_the_knife_handover_chain_in_an_empty_world():
    """Open world: the knife is hypothesised before it is seen, and every later mention is the same id."""
    state = ReferenceState()
    chain = [
        ("Pass me the knife", "INSTRUCT(human,self,pass(self,human,object_0))"),
        ("I will teach you how to pass me the knife.", "INSTRUCT(human,self,startActionLearning(pass(self,human,object_0)))"),
        ("Pick up the knife.", "INSTRUCT(human,self,pickUp(self,object_0))"),
        ("I will teach you how to pick up the knife.", "INSTRUCT(human,self,startActionLearning(pickUp(self,object_0)))"),
        ("First, find it", "INSTRUCT(human,self,findObject(self,object_0))"),
        ("Grasp the knife.", "INSTRUCT(human,self,graspObject(self,object_0))"),
        ("Move it up.", "INSTRUCT(human,self,moveObject(self,object_0,up))"),
        ("That is how you pick up the knife.", "INSTRUCT(human,self,endActionLearning(pickUp(self,object_0)))"),
        ("Move the knife forward.", "INSTRUCT(human,self,moveObject(self,object_0,forward))"),
        ("Look up.", "INSTRUCT(human,self,look(self,up))"),
        ("I will grab the knife.", "STATEMENT(human,self,will(graspObject(human,object_0)))"),
        ("Release the knife.", "INSTRUCT(human,self,releaseObject(self,object_0))"),
        ("That is how you pass me the knife.", "INSTRUCT(human,self,endActionLearning(pass(self,human,object_0)))"),
        ("Pass me the plate", "INSTRUCT(human,self,pass(self,human,object_1))"),
        ("I will pass you the plate", "STATEMENT(human,self,will(pass(human,self,object_1)))"),
    ]
    hypothesised = []
    for i, (text, expected) in enumerate(chain):
        state, res = _say(state, text)
        assert res.status == "resolved", (text, res.reason)
        assert res.semantics == parse_term(expected), text
        hypothesised += res.hypothesised
        if text == "First, find it":
            assert grounding(state, "object_0") is None
            state = observe_objects(state, [("k7", "knife", "silver", (0.5, 0.0, 0.8))])
            state = bind(state, "object_0", "k7")  # findObject grounded it
    assert hypothesised == ["object_0", "object_1"]
    assert grounding(state, "object_0") == "k7"


def test_a_percept_is_bound_automatically_when_exactly_one_matches(scene):
    state, res = _say(scene, "Grasp the knife")
    assert res.bindings == {"X": "object_0"} and res.hypothesised == []
    assert grounding(state, "object_0") == "knife"
    state, res = _say(state, "release it")
    assert res.semantics == parse_term("INSTRUCT(human,self,releaseObject(self,object_0))")


def test_a_new_noun_gets_a_new_id_and_old_ones_keep_theirs(scene):
    state, a = _say(scene, "grab the knife")
    state, b = _say(state, "pass me the plate")
    state, c = _say(state, "release the knife")
    state, d = _say(state, "find it")
    assert [a.bindings["X"], b.bindings["X"], c.bindings["X"], d.bindings["X"]] == ["object_0", "object_1", "object_0", "object_0"]


TWO_KNIVES = [
    ("knife_a", "knife", "red", (0.5, 0.3, 0.8)),
    ("knife_b", "knife", "blue", (0.5, -0.3, 0.8)),
]


@pytest.mark.parametrize(
    "reply, percept",
    [("the one on the left", "knife_a"), ("the left one", "knife_a"), ("The one on the right.", "knife_b"),
     ("the red one", "knife_a"), ("the blue one", "knife_b")],
)
def test_ambiguity_is_asked_about_and_the_answer_resolves_it(reply, percept):
    state = observe_objects(ReferenceState(), TWO_KNIVES)
    state, res = _say(state, "grab the knife")
    assert res.status == "ambiguous" and res.semantics is None
    assert res.question == "Which knife do you mean, the blue one or the red one?"  # colour tells them apart
    assert state.pending is not None
    state, res = answer(state, parse(reply, "human"))
    assert res.status == "resolved", res.reason
    assert res.semantics == parse_term("INSTRUCT(human,self,graspObject(self,object_0))")
    assert grounding(state, "object_0") == percept and state.pending is None
    state, res = _say(state, "release it")
    assert res.semantics == parse_term("INSTRUCT(human,self,releaseObject(self,object_0))")


def test_an_answer_that_does_not_single_one_out_asks_again():
    state = observe_objects(ReferenceState(), TWO_KNIVES)
    state, _ = _say(state, "grab the knife")
    state, res = answer(state, parse("the green one", "human"))
    assert res.status == "ambiguous" and res.question.startswith("Which knife")
    assert state.pending is not None


def test_answer_without_a_question_fails(scene):
    _, res = answer(scene, parse("the red one", "human"))
    assert res.status == "failed" and "no question" in res.reason


def test_ambiguity_in_the_second_reference_keeps_the_first_binding():
    state = observe_objects(ReferenceState(), TWO_KNIVES + [("cup", "cup", "red", (0.6, 0.0, 0.8))])
    state, res = _say(state, "Also consider the cup next to the knife")
    assert res.status == "ambiguous" and res.bindings == {"X": "object_0"}
    state, res = answer(state, parse("the one on the right", "human"))
    assert res.semantics == parse_term("INSTRUCT(human,self,alsoConsider(Next_To(object_0,object_1)))")
    assert grounding(state, "object_1") == "knife_b"


def test_a_spatial_description_picks_without_asking():
    state = observe_objects(ReferenceState(), TWO_KNIVES)
    state, res = _say(state, "grab the knife on the right")
    assert res.status == "resolved" and grounding(state, "object_0") == "knife_b"


def test_colour_picks_without_asking():
    state = observe_objects(ReferenceState(), TWO_KNIVES)
    state, res = _say(state, "grab the red knife")
    assert res.status == "resolved" and grounding(state, "object_0") == "knife_a"


def test_it_with_nothing_in_focus_fails_with_a_reason(scene):
    _, res = _say(scene, "grab it")
    assert res.status == "failed" and "focus" in res.reason


def test_agents_resolve_to_agent_ids(scene):
    state, res = _say(scene, "find the human")
    assert res.semantics == parse_term("INSTRUCT(human,self,findObject(self,human))")
    assert state.entities == ()


def test_vision_consultant_advertises_what_it_can_perceive(scene):
    state = advertise_vision(scene, ["knife", "plate", "cup", "spoon", "block", "red", "blue", "silver", "white"])
    _, ok = _say(state, "grab the knife")
    assert ok.status == "resolved"
    _, res = _say(state, "grab the spork")
    assert res.status == "failed" and "spork" in res.reason


def test_state_is_a_plain_value_that_round_trips(scene):
    state, _ = _say(scene, "grab the knife")
    state, _ = _say(state, "pass me the plate")
    data = msgspec.json.encode(state)
    assert msgspec.json.decode(data, type=ReferenceState) == state


def test_resolution_is_deterministic(scene):
    texts = ["grab the knife", "pass me the plate", "I am moving an object", "find it", "release the knife"]
    runs = []
    for _ in range(2):
        state, out = scene, []
        for t in texts:
            state, res = _say(state, t)
            out.append(msgspec.json.encode(res))
        runs.append((out, msgspec.json.encode(state)))
    assert runs[0] == runs[1]


def test_resolve_never_raises_on_odd_terms(scene):
    for text in ["foo", "INSTRUCT(human,self,X)", "grab(self,X) ∧ knife(X)", "INSTRUCT(a,b)"]:
        _, res = resolve(scene, parse_term(text), "human")
        assert res.status in ("resolved", "failed", "ambiguous")
