"""The seed 002 study taught through the engine (`--through-engine`): every simulated teacher's
session goes in as bus inputs (utterances, the teacher's hands as body actions), is parsed,
answered by the dialogue, acted in the tabletop world and journaled; the measures come from the
journals. No test here asserts the direction or size of the TT/NTT difference.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from studies.transparency import sessions as study_sessions
from engine.cli.main import main
from engine.transparency import clarify, relations
from studies.transparency import experiment
from studies.teachers import spoken as study_teacher
from studies.tasks import spec as world
from studies.transparency.goal_distance import goal_distance
from replay.check import check
from replay.reader import read_journal
from schemas import events, inputs
from tests.transparency.teachers import IDEAL_TT, NEVER_AGAIN, simulated_teacher

TEACHERS = 2


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """A small study through the engine: 2 teachers, both tasks, both conditions (paired)."""
    out = tmp_path_factory.mktemp("study")
    runner = study_sessions.through_engine(out)
    results = {task: experiment.run_experiment(task, TEACHERS, seed=0, design="paired", session=runner)
               for task in ("cleanup", "door")}
    return out, results


def _journals(out):
    return sorted(out.glob("*/*.mcap"))


def _records(path) -> list:
    return [e.record for e in read_journal(path).entries]


def test_every_session_of_the_study_is_a_journal_of_its_own(study):
    out, _ = study
    names = [f"{p.parent.name}/{p.name}" for p in _journals(out)]
    assert names == [f"{task}/teacher-{i:02d}-{c}.mcap" for task in ("cleanup", "door")
                     for i in range(TEACHERS) for c in ("NTT", "TT")]


def test_every_session_of_the_study_replays_exactly(study):
    out, _ = study
    for path in _journals(out):
        read = read_journal(path)
        result = check(read.entries, read.metadata)
        assert result.divergence is None, (path, result.divergence)
        assert result.inputs > 20


def test_the_teacher_speaks_to_the_parser_and_the_dialogue_answers(study):
    out, _ = study
    for path in _journals(out):
        records = _records(path)
        said = [r.body.text for r in records if isinstance(r, inputs.Input) and isinstance(r.body, inputs.Utterance)]
        robot = [r.text for r in records if isinstance(r, events.Said)]
        assert said[0].startswith("I want to teach you to") and "Okay Simon, let's move on." in said
        assert any(t.startswith("That is how you") for t in robot)
        moved = [r.body for r in records if isinstance(r, inputs.Input) and isinstance(r.body, inputs.BodyAction)]
        assert moved and all(b.agent == "human" and b.primitive == "placeObject" for b in moved)
        assert not [r for r in records if isinstance(r, events.InputRejected)]
        misheard = [t for t in said if study_teacher.MISHEARD_WORD in t]  # the only lines the robot may refuse
        assert len([r for r in records if isinstance(r, events.TaskCommandRefused)]) <= len(misheard)


def test_the_measures_are_those_of_the_journals(study):
    out, results = study
    for task, result in results.items():
        for row in result["rows"]:
            for condition in ("NTT", "TT"):
                session = row[condition.lower()]
                records = _records(out / task / f"teacher-{row['teacher']:02d}-{condition}.mcap")
                ended = [r for r in records if isinstance(r, events.TaskDemonstrationEnded)]
                clarified = [r for r in records if isinstance(r, events.TaskGoalClarified)]
                assert session["demonstrations"] == len(ended)
                assert session["clarifications"] == len(clarified)
                last_goal = [r.goal for r in records if isinstance(r, (events.TaskExecutionFinished,))][-1]
                expert = world.load_task(task).expert_goal()
                learned = list(last_goal)
                assert session["distance"] == goal_distance(expert, learned)


def test_without_clarifications_the_sessions_agree_with_the_library(study):
    """The teacher's draws follow the library's: the same demonstrations, the same NTT judgement.
    (TT differs where the robot samples what it states: the engine seeds it with the sequence number.)"""
    _, results = study
    for task in ("cleanup", "door"):
        library = experiment.run_experiment(task, TEACHERS, seed=0, design="paired")
        for mine, theirs in zip(results[task]["rows"], library["rows"]):
            assert mine["ntt"] == theirs["ntt"]
            assert mine["tt"]["after_demonstrations"] == theirs["tt"]["after_demonstrations"]


def _engine_session(tmp_path, task, index, condition, **changes):
    spec, teacher = simulated_teacher(task, index, **changes)
    return study_sessions.run_session(tmp_path, condition, spec, teacher, np.random.default_rng(7)), tmp_path


def test_a_teacher_who_never_clarifies_keeps_the_demonstrations_goal(tmp_path):
    session, _ = _engine_session(tmp_path, "door", 1, "TT", tt__notice=0.0, tt__misread=0.0, tt__add_missing=0.0,
                                 **NEVER_AGAIN)
    assert session.clarifications == 0 and session.attempts == 0
    assert session.distance == session.after_demonstrations[0]


def test_a_teacher_without_errors_and_with_unlimited_patience_teaches_the_clean_up_exactly(tmp_path):
    session, _ = _engine_session(tmp_path, "cleanup", 0, "TT", **IDEAL_TT)
    assert session.distance == 0
    assert session.clarifications == session.attempts > 0


def test_a_misheard_or_unknown_clarification_is_journaled_and_changes_nothing(tmp_path):
    session, out = _engine_session(tmp_path, "cleanup", 1, "TT", **{**IDEAL_TT, "tt__miss_rate": 0.5,
                                                                    "tt__unknown_relation": 0.5})
    records = _records(out / "cleanup" / "teacher-01-TT.mcap")
    edits = [r for r in records if isinstance(r, inputs.Input) and isinstance(r.body, inputs.Utterance)
             and r.body.text.startswith(("Forget", "Also", "Only"))]
    heard_wrong = [r for r in edits if study_teacher.MISHEARD_WORD in r.body.text
                   or any(w in r.body.text for w in study_teacher.UNKNOWN_RELATION_WORDS.values())]
    assert heard_wrong, "no utterance went unrecognised"
    assert session.attempts == len(edits) > session.clarifications
    assert not [r for r in records if isinstance(r, events.InputRejected)]


def test_a_task_whose_relation_alphabet_the_engine_lacks_is_refused_clearly(tmp_path, capsys):
    text = (world.task_path("door_seed")).read_text().replace('relations = "models_seed"', 'relations = "models_nowhere"')
    path = tmp_path / "door_nowhere.toml"
    path.write_text(text)
    assert main(["experiment", "transparency", "--task", str(path), "--through-engine", "--teachers", "1"]) == 2
    err = capsys.readouterr().err
    assert "cannot be taught through the engine" in err and "no relation alphabet 'models_nowhere'" in err


def test_the_door_at_the_seeds_scale_is_learned_through_the_engine_with_the_seeds_alphabet(tmp_path):
    """The session passes the task's alphabet as the engine's `relations` setting: it is journaled,
    the engine's first demonstration is the library's (65 under models_seed; 13 would be today's
    models.json), and the journal replays exactly."""
    from engine import app

    spec, teacher = simulated_teacher("door_seed", 0, **NEVER_AGAIN)
    session = study_sessions.run_session(tmp_path, "NTT", spec, teacher, np.random.default_rng(3))
    library = experiment.non_transparent(spec, teacher, experiment.relation_models(spec), np.random.default_rng(3))
    assert session.after_demonstrations == library.after_demonstrations
    log = study_sessions.journal_path(tmp_path, "door_seed", 0, "NTT")
    read = read_journal(log)
    assert app.settings_from_metadata(read.metadata).relations == "models_seed"
    assert check(read.entries, read.metadata).divergence is None


def test_journals_without_the_engine_is_a_clear_error(tmp_path, capsys):
    assert main(["experiment", "transparency", "--teachers", "1", "--journals", str(tmp_path)]) == 2
    assert "--through-engine" in capsys.readouterr().err


def test_the_command_writes_the_journals_where_it_is_told(tmp_path, capsys):
    code = main(["experiment", "transparency", "--task", "door", "--teachers", "2", "--through-engine",
                 "--journals", str(tmp_path)])
    assert code == 0
    assert "Sessions taught through the engine" in capsys.readouterr().out
    # --task door is the door at the seed's scale (the default --scale seed)
    assert len(list((tmp_path / "door_seed").glob("teacher-*.mcap"))) == 2  # the seed's design: one condition each


# --- hearing the robot --------------------------------------------------------------------
CLEANUP = world.load_task("cleanup")
DOOR = world.load_task("door")


def _relations_of(spec):
    ids = sorted(o.id for o in spec.objects)
    pairs = st.tuples(st.sampled_from(ids), st.sampled_from(ids)).filter(lambda p: p[0] != p[1])
    return st.lists(st.builds(lambda name, p: relations.Relation(name, *p), st.sampled_from(relations.RELATION_NAMES),
                              pairs), max_size=clarify.SAID_AT_MOST)


@given(st.one_of(_relations_of(CLEANUP).map(lambda rs: (CLEANUP, rs)), _relations_of(DOOR).map(lambda rs: (DOOR, rs))))
def test_the_teacher_hears_back_every_objective_the_robot_states(case):
    spec, said = case
    names = study_teacher.spoken_names(spec)
    sentence = clarify.explain_goal(said, names)
    assert study_teacher.hear_objectives(sentence, {n: i for i, n in names.items()}) == tuple(said)


def test_a_sentence_that_states_no_objectives_is_not_taken_for_one():
    ids = {n: i for i, n in study_teacher.spoken_names(CLEANUP).items()}
    assert study_teacher.hear_objectives("Put it here.", ids) is None
    assert study_teacher.hear_objectives("I believe the objective is for the moon to be next to the sun.", ids) is None


def _decided(path) -> list:
    """The journal's records without the inputs' own ids and sources (a script's teacher is another adapter run)."""
    return [e.record for e in read_journal(path).entries if not isinstance(e.record, inputs.Input)]


@pytest.mark.parametrize("condition", ["NTT", "TT"])
def test_a_study_session_run_again_as_a_fixed_script_decides_the_same(study, tmp_path, condition):
    from adapters.session_script import load_script
    from engine.cli.session import run_local
    from engine.settings import Settings

    out, _ = study
    script = out / "door" / f"teacher-01-{condition}.txt"
    assert "teachbus run --scene door" in script.read_text()
    again = run_local("door", load_script(script), tmp_path / "again.mcap", Settings(transparent=condition == "TT"),
                      physics=False)
    assert again.result.completed, again.result.problem
    assert _decided(again.log) == _decided(out / "door" / f"teacher-01-{condition}.mcap")
