"""Learned actions keep no session ids: an object that is not an input is kept as its description
(`the_blue_cup`), shown so in `actions` and `.asl` files, and found again in another scene."""

import subprocess
import sys

from hypothesis import given, strategies as st

from adapters.session_script import parse_script
from common.term_syntax import parse_term
from engine.cli import session
from engine.goals import descriptions
from engine.goals.scripts import parse_scripts, to_text
from engine.settings import Settings
from schemas.inputs import ObjectPercept
from tests.goals.conftest import Session

TEACH_TIDY = """
human: I will teach you how to tidy up.
human: Grasp the cup.
human: That is how you tidy up.
"""


def _run_in(scene: str, text: str, log, knowledge=None) -> Session:
    return Session(session.run_local(scene, parse_script(text), log, Settings(), knowledge=knowledge, physics=False))


def _saved_actions(s: Session, out) -> str:
    subprocess.run([sys.executable, "-m", "engine.cli.main", "actions", str(s.log), "--out", str(out)], check=True)
    return out.read_text()


def test_a_taught_step_names_the_cup_by_its_description_not_by_a_session_id(run_session):
    s = run_session(TEACH_TIDY)
    assert s.action("tidy")["steps"] == ["graspObject ?actor the_blue_cup"]
    [learned] = s.events("step_learned")
    kept = learned.record.arguments[1]
    assert (kept.value, kept.written, kept.rule) == ("object_0", "the_blue_cup", "constant")
    assert s.replays_exactly()


def test_a_wrong_description_earlier_leaves_no_reference_id_in_a_learned_step(run_session):
    s = run_session("human: Find the red cup.\n" + TEACH_TIDY)
    assert s.replies[0] == "I could not find a red cup; I can see a blue cup."
    assert s.action("tidy")["steps"] == ["graspObject ?actor the_blue_cup"]
    assert "object_" not in s.action("tidy")["script"]


def test_the_saved_file_round_trips_and_grasps_the_cup_in_a_scene_where_object_0_is_the_knife(run_session, tmp_path):
    taught = run_session(TEACH_TIDY)
    text = _saved_actions(taught, tmp_path / "tidy.asl")
    assert "?actor.graspObject(the_blue_cup)" in text
    assert "".join(to_text(s) for s in parse_scripts(text)) == text.replace("\n\n", "\n")
    # the cup is mug_7 there, listed first; "Find the knife." makes the knife the reference object_0
    s = _run_in("tests/scenes/renamed_cup.toml", "human: Find the knife.\nhuman: Tidy up.\n", tmp_path / "j",
                knowledge=tmp_path / "tidy.asl")
    assert s.replies == ["Ok.", "Ok."]
    assert [e.record.args for e in s.events("action_requested")] == [("knife",), ("mug_7",)]
    assert "holding(self,mug_7)" in s.state["facts"] and "holding(self,knife)" not in s.state["facts"]
    assert s.replays_exactly()


def test_a_description_that_fits_nothing_or_several_objects_is_answered_in_words(run_session, tmp_path):
    asl = tmp_path / "described.asl"
    asl.write_text("action tidy(?actor,?arg_1)\n  ?actor.graspObject(the_red_cup)\nend\n"
                   "action stack(?actor,?arg_1)\n  ?actor.graspObject(the_block)\nend\n")
    s = run_session("human: Tidy up.\nhuman: Stack up.\n", knowledge=asl)
    assert s.replies == ["I could not find the red cup.", "Which block do you mean, the blue one or the red one?"]
    assert not s.events("action_requested")
    assert s.replays_exactly()


# --- the description constants themselves -------------------------------------------------
_WORD = st.text(alphabet="abcdefghijklmnopqrstuvwxyz", min_size=1, max_size=8)
_COLOUR = st.sampled_from(["", "red", "blue", "silver", "white"])


def _percept(oid: str, type_: str, colour: str) -> ObjectPercept:
    return ObjectPercept(id=oid, type=type_, colour=colour, size=(0.1, 0.1, 0.1), pose=(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0))


@given(st.lists(_WORD, min_size=1, max_size=2).map("_".join), _COLOUR)
def test_an_object_fits_its_own_description_and_the_description_is_a_plain_constant(type_, colour):
    obj = _percept("x1", type_, colour)
    written = descriptions.of_object(obj)
    assert descriptions.is_description(written) and descriptions.fits(obj, written)
    assert str(parse_term(f"graspObject(self,{written})")) == f"graspObject(self,{written})"


def test_a_description_tells_objects_apart_by_colour_and_type():
    objects = {o.id: o for o in (_percept("a", "cup", "blue"), _percept("b", "cup", "red"), _percept("c", "block", "blue"))}
    assert descriptions.matches(objects, "the_blue_cup") == ["a"]
    assert descriptions.matches(objects, "the_cup") == ["a", "b"]
    assert descriptions.matches(objects, "the_blue_block") == ["c"]
    assert descriptions.matches(objects, "the_green_cup") == []
