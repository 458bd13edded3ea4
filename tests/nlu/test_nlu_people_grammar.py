"""The grammar people use (issue 27): function words, disfluencies, inflections, misspellings,
split particles, noun modifiers, quantifiers, size words, the copula, questions over the world
and about the robot's past, and phrases set aside. Each family is tried in several phrasings
written for this test, none taken from a corpus."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.lexicon import load
from engine.nlu.references import observe_objects, resolve
from schemas.references import ReferenceState
from schemas.terms import Predicate

LEX = load()
FUNCTION_WORDS = sorted(LEX.closed_class)


def _form(text: str) -> str:
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    return r.text_form


def _core(text: str) -> str:
    """The act and its core, without the reference conjuncts."""
    return _form(text).split(" ∧ ")[0]


# --- 27.1: function words, disfluencies, discourse ---------------------------------------------
@pytest.mark.parametrize("text, plain", [
    ("um, grab the cup", "grab the cup"),
    ("uh lift the knife up", "lift the knife up"),
    ("hand me the the spoon", "hand me the spoon"),
    ("grab the grab the plate", "grab the plate"),
    ("sorry, look at the bowl", "look at the bowl"),
    ("oops, well, okay so release it", "release it"),
    ("erm find the mug please", "find the mug"),
])
def test_disfluencies_and_discourse_words_change_nothing(text, plain):
    assert _form(text) == _form(plain)


@given(word=st.sampled_from(FUNCTION_WORDS), at=st.integers(0, 3))
@settings(max_examples=150, deadline=None)
def test_no_function_word_is_ever_called_unknown_or_taken_for_a_verb(word, at):
    said = ["grab", "the", "red", "cup"]
    said.insert(at, word)
    r = parse(" ".join(said), "human")
    assert word not in r.unknown_words
    assert word not in r.inferred_verbs
    assert "\\" not in r.error and "expects an argument" not in r.error


@given(st.lists(st.sampled_from(FUNCTION_WORDS + ["cup", "grab", "the", "blorp", ",", "?"]), min_size=1, max_size=12))
@settings(max_examples=150, deadline=None)
def test_any_string_of_words_gets_an_answer_with_no_parser_term(ws):
    r = parse(" ".join(ws), "human")
    assert r.ok or r.error
    assert "\\" not in r.error and "expects an argument" not in r.error and "internal" not in r.error
    assert not set(r.unknown_words) & LEX.closed_class


# --- 27.2: morphology and spelling ---------------------------------------------------------------
@pytest.mark.parametrize("noun", ["knife", "cup", "box", "red block", "bottle", "tag 17"])
def test_every_noun_has_its_plural(noun):
    from engine.nlu.morphology import plurals

    for plural in plurals(noun):
        assert f"{noun.replace(' ', '_')}(X) ∧ plural(X)" in _form(f"find the {plural}")


@pytest.mark.parametrize("text, action", [
    ("grabbed the cup", "graspObject"), ("I am picking up the spoon", "pickUp"), ("finds the plate", "findObject"),
    ("releasing the knife", "releaseObject"), ("why did you lifted the cup", "pickUp"),
])
def test_verb_forms_map_to_their_action(text, action):
    assert action in _core(text)


@pytest.mark.parametrize("text, prop", [
    ("grab the bigger cup", "bigger"), ("grab the tallest block", "tallest"), ("find the smallest one", "smallest"),
    ("grab the larger plate", "larger"), ("find the shortest thing", "shortest"), ("grab the nearest block", "nearest"),
])
def test_comparatives_and_superlatives_are_size_words(text, prop):
    assert f"{prop}(X)" in _form(text) and prop in LEX.sizes


@pytest.mark.parametrize("text, said, taken", [
    ("grab the spon", "spon", "spoon"), ("find the kinfe", "kinfe", "knife"), ("look at the pltae", "pltae", "plate"),
    ("grab the bleu cup", "bleu", "blue"), ("hand me the bottel", "bottel", "bottle"),
])
def test_a_misspelt_content_word_is_corrected_and_said(text, said, taken):
    r = parse(text, "human")
    assert r.ok and (said, taken) in r.corrected and taken in r.text_form


def test_a_misspelt_function_word_is_corrected_without_a_word():
    r = parse("grab teh cup", "human")
    assert r.ok and r.corrected == [] and r.text_form == _form("grab the cup")


@pytest.mark.parametrize("text, said, taken", [("Pont at the cup.", "pont", "point"), ("Grabb the knife.", "grabb", "grab"),
                                               ("Relese the plate.", "relese", "release")])
def test_a_verb_slipped_as_typists_do_is_corrected_and_said(text, said, taken):
    r = parse(text, "human")
    assert r.ok and r.corrected == [(said, taken)] and not r.inferred_verbs


@pytest.mark.parametrize("text", ["Grob the knife.", "Garb the cup.", "Fiqd the plate."])
def test_a_verb_slip_it_is_less_sure_of_is_left_for_the_robot_to_ask_about(text):
    r = parse(text, "human")
    assert not r.corrected


def test_a_word_of_the_scene_is_a_spelling_target():
    r = parse("grab the teapit", "human", vocabulary=("teapot",))
    assert r.ok and ("teapit", "teapot") in r.corrected


# --- 27.3: split particles, noun modifiers, quantifiers, directions -----------------------------
@pytest.mark.parametrize("split, joined", [
    ("pick the spoon up", "pick up the spoon"), ("put the plate down", "put down the plate"),
    ("pick it up", "pick up it"), ("set the knife down", "set down the knife"),
    ("pick the red block up", "pick up the red block"),
])
def test_a_particle_after_the_object(split, joined):
    assert _core(split) == _core(joined)


@pytest.mark.parametrize("text, relation", [
    ("grab the spoon beside the cup", "next_to"), ("find the block that is on the plate", "on"),
    ("look at the cup to the left of the knife", "left_of"), ("grab the knife which is near the bowl", "next_to"),
    ("point at the block behind the plate", "behind"), ("grab the one under the box", "below"),
])
def test_a_noun_modified_by_a_phrase_keeps_its_command(text, relation):
    form = _form(text)
    assert f"related({relation},X,Y)" in form and form.startswith("INSTRUCT")


@pytest.mark.parametrize("text", ["grab the one in your hand", "release the thing you are holding",
                                  "drop the cup in your gripper", "look at the one you are carrying"])
def test_the_one_in_your_hand(text):
    assert "holding(self,X)" in _form(text)


@pytest.mark.parametrize("text, marks", [
    ("grab every block", ("every(X)",)), ("find all the cups", ("every(X)",)), ("look at both plates", ("every(X)", "count_2(X)")),
    ("point at each spoon", ("every(X)",)), ("find three bowls", ("every(X)", "count_3(X)")), ("find 2 cups", ("count_2(X)",)),
])
def test_quantifiers_and_numbers(text, marks):
    form = _form(text)
    assert all(m in form for m in marks)


@pytest.mark.parametrize("text, relation", [
    ("move the cup towards the plate", "next_to"), ("put the spoon into the bowl", "on"),
    ("put the knife onto the plate", "on"), ("move the cup from the plate to the knife", "to"),
    ("move the cup away from the plate", "away_from"), ("put the cup above the box", "above"),
])
def test_directions_to_a_place(text, relation):
    assert f"putObject(self,X,{relation},Y)" in _core(text)


# --- 27.3: the copula, yes/no and wh-questions, the robot's past --------------------------------
@pytest.mark.parametrize("text, core", [
    ("the spoon is next to the cup", "STATEMENT(human,self,claim(related(next_to,X,Y))"),
    ("the knife is on the plate", "STATEMENT(human,self,claim(related(on,X,Y))"),
    ("the cup is red", "STATEMENT(human,self,claim(hasProperty(X,red))"),
    ("the block is not blue", "STATEMENT(human,self,claim(negated(hasProperty(X,blue)))"),
    ("you are holding the bowl", "STATEMENT(human,self,claim(holding(self,X))"),
    ("this is a knife", "STATEMENT(human,self,claim(knife(X))"),
    ("it's a spoon", "STATEMENT(human,self,claim(spoon(X))"),
])
def test_copula_statements(text, core):
    assert _core(text) == core


@pytest.mark.parametrize("text, core", [
    ("is the spoon in your hand?", "QUESTION(human,self,askIf(holding(self,X))"),
    ("is the cup next to the plate?", "QUESTION(human,self,askIf(related(next_to,X,Y))"),
    ("is the block red?", "QUESTION(human,self,askIf(hasProperty(X,red))"),
    ("is that a cup?", "QUESTION(human,self,askIf(cup(X))"),
    ("can you reach the plate?", "QUESTION(human,self,askCan(graspObject(self,X))"),
    ("are you holding anything?", "QUESTION(human,self,askHolding)"),
])
def test_yes_no_questions(text, core):
    assert _core(text) == core


@pytest.mark.parametrize("text, core", [
    ("what is next to the knife?", "QUESTION(human,self,askWhat(related(next_to,what,X))"),
    ("which block is on the plate?", "QUESTION(human,self,askWhat(block(what)"),
    ("what's behind the bowl?", "QUESTION(human,self,askWhat(related(behind,what,X))"),
    ("how many cups are there?", "QUESTION(human,self,askCount(cup(what)"),
    ("how many blocks are on the plate?", "QUESTION(human,self,askCount(block(what)"),
    ("how many spoons do you see?", "QUESTION(human,self,askCount(spoon(what)"),
])
def test_wh_questions_over_the_world(text, core):
    assert _core(text) == core


@pytest.mark.parametrize("text, core", [
    ("what did you do?", "QUESTION(human,self,askDone)"), ("what have you done so far?", "QUESTION(human,self,askDone)"),
    ("why did you grab the cup?", "QUESTION(human,self,askWhy(graspObject(self,X))"),
    ("why did you put the cup there?", "QUESTION(human,self,askWhy(putObject(self,X,at,there))"),
    ("why did you do that?", "QUESTION(human,self,askWhy(last))"),
    ("what did I teach you?", "QUESTION(human,self,askLearned)"),
])
def test_questions_about_the_robots_past(text, core):
    assert _core(text) == core


# --- 27.4: phrases set aside ----------------------------------------------------------------------
@pytest.mark.parametrize("text, plain, aside", [
    ("use your left hand to grab the cup", "grab the cup", "use your left hand to"),
    ("hand me the knife with care", "hand me the knife", "with care"),
    ("look at the plate if you can", "look at the plate", "if you can"),
    ("grab the cup with two fingers", "grab the cup", "with two fingers"),  # ("for me": an edge, periphery.py)
    ("give me the spoon using your gripper", "give me the spoon", "using your gripper"),
    ("find the bowl gently", "find the bowl", "gently"),
])
def test_a_phrase_that_changes_nothing_done_is_set_aside_and_said(text, plain, aside):
    r = parse(text, "human")
    assert r.ok and r.text_form == _form(plain) and aside in r.ignored_words


def test_a_dangling_preposition_is_not_set_aside():
    assert not parse("put the cup on", "human").ok


# --- resolution of the new references -----------------------------------------------------------
SCENE = [  # id, type, colour, position, size, holder (the robot's frame: +x toward the person, +y left)
    ("cup", "cup", "blue", (0.60, 0.05, 0.045), (0.06, 0.06, 0.09), ""),
    ("spoon", "spoon", "silver", (0.62, 0.15, 0.008), (0.14, 0.02, 0.016), ""),
    ("fork", "fork", "silver", (0.30, -0.30, 0.008), (0.14, 0.02, 0.016), ""),
    ("plate", "plate", "white", (0.45, -0.12, 0.01), (0.16, 0.16, 0.02), ""),
    ("small_block", "block", "red", (0.45, -0.12, 0.045), (0.03, 0.03, 0.03), ""),
    ("big_block", "block", "green", (0.35, 0.30, 0.03), (0.06, 0.06, 0.06), ""),
    ("knife", "knife", "silver", (0.40, 0.10, 0.05), (0.2, 0.02, 0.02), "self"),
]


def _resolved(text: str) -> tuple[str, dict]:
    state = observe_objects(ReferenceState(), SCENE)
    r = parse(text, "human")
    assert r.ok, r.error
    state, res = resolve(state, r.semantics, "human")
    assert res.status == "resolved", res.reason
    grounded = {e.ref_id: e.percept for e in state.entities}
    core = res.semantics.args[2] if isinstance(res.semantics, Predicate) else res.semantics
    objects = [grounded.get(str(a)) for a in core.args if str(a) in grounded] if isinstance(core, Predicate) else []
    return objects[0] if objects else "", {k: tuple(grounded[i] for i in v) for k, v in res.each.items()}


@pytest.mark.parametrize("text, percept", [
    ("grab the block on the plate", "small_block"), ("grab the block that is on the plate", "small_block"),
    ("find the silver thing next to the cup", "spoon"), ("grab the one in your hand", "knife"),
    ("grab the biggest block", "big_block"), ("grab the smaller block", "small_block"),
    ("grab the tallest thing", "cup"), ("grab the block beside the spoon", "big_block"),
])
def test_modifiers_and_sizes_pick_the_referent(text, percept):
    assert _resolved(text)[0] == percept


def test_every_names_each_referent():
    _, each = _resolved("find every block")
    assert sorted(each["X"]) == ["big_block", "small_block"]


def test_a_count_that_does_not_match_what_is_seen_fails_with_a_reason():
    state = observe_objects(ReferenceState(), SCENE)
    state, res = resolve(state, parse("find both cups", "human").semantics, "human")
    assert res.status == "failed" and "only one cup, not two" in res.reason


def test_a_modifier_nothing_fits_takes_the_only_one_naming_it():
    """Issue 27.4: the head noun understood, its modifier fitting nothing: the one cup is taken,
    and the reason says what did not fit (the robot says it)."""
    state = observe_objects(ReferenceState(), SCENE)
    state, res = resolve(state, parse("grab the cup on the plate", "human").semantics, "human")
    assert res.status == "resolved" and "on the plate" in res.reason


@pytest.mark.parametrize("text, core", [
    ("Ada will give you the cup", "STATEMENT(human,self,will(pass(ada_1,self,X))"),
    ("Ada hands you the knife", "STATEMENT(human,self,pass(ada_1,self,X)"),
    ("Ada is going to hand you the plate", "STATEMENT(human,self,will(pass(ada_1,self,X))"),
    ("Ada gives you the spoon", "STATEMENT(human,self,pass(ada_1,self,X)"),
    ("give the bowl to Ada", "INSTRUCT(human,self,pass(self,ada_1,X)"),
])
def test_another_agent_as_the_subject(text, core):
    r = parse(text, "human", agents=(("ada", "ada_1"),))
    assert r.ok and r.text_form.split(" ∧ ")[0] == core, r.error


@pytest.mark.parametrize("text", ["grab your knife", "give me my cup", "look at their plate", "find its lid"])
def test_possessives_are_determiners(text):
    r = parse(text, "human")
    assert r.ok and not set(r.unknown_words) & {"your", "my", "their", "its"}
