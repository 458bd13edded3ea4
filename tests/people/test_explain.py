"""`teachbus explain`: a learned action in the seed's Learning State form, and why each
step and argument is what it is, from the journal alone."""

from __future__ import annotations

import json

from engine.cli import explain
from engine.cli.main import main
from engine.journal import entry_for
from schemas import events


def _action(read, name):
    report = explain.explain(read.entries, name)
    assert len(report["actions"]) == 1
    return report["actions"][0]


def test_pass_is_shown_in_the_seeds_learning_state_form(handover_read):
    action = _action(handover_read, "pass")
    assert action["args"] == ["?actor", "?object", "?var_0"]
    assert action["steps_seed_form"] == [
        "pickUp ?actor ?object", "moveObject ?actor ?object forward", "look ?actor up",
        "graspObject ?var_0 ?object", "releaseObject ?actor ?object"]
    assert action["effects"] == ["did(pass(?actor,?var_0,?object))"]
    text = "\n".join(explain.learning_state_text(action))
    assert "Name:    pass" in text and "Args:    ?actor ?object ?var_0" in text


def test_each_step_names_the_utterance_it_came_from_with_its_sequence_number(handover_read):
    action = _action(handover_read, "pass")
    by_text = {e.record.body.text: e.seq for e in handover_read.entries
               if e.is_input and e.record.kind == "utterance"}
    grab = action["steps"][3]
    assert grab["source"]["utterance"]["text"] == "I will grab the knife."
    assert grab["source"]["utterance"]["seq"] == by_text["I will grab the knife."]
    assert grab["resolved"] == {"X": "object_0"}
    assert action["taught_by"]["utterance"]["text"] == "I will teach you how to pass me the knife."
    pick = action["steps"][0]
    assert pick["source"]["kind"] == "sub-action"
    assert pick["source"]["utterance"]["text"] == "That is how you pick up the knife."


def test_each_argument_shows_the_table_3_rule_that_step_learned_recorded(handover_read):
    steps = _action(handover_read, "pass")["steps"]
    recorded = [e.record for e in handover_read.entries if isinstance(e.record, events.StepLearned) and e.record.name == "pass"]
    for step, r in zip(steps, recorded, strict=True):
        assert [(a["name"], a["value"], a["kind"], a["fresh"]) for a in step["args"]] == \
            [(a.written, a.value, a.rule, a.fresh) for a in r.arguments]
    actor_of_grab = steps[3]["args"][0]
    assert (actor_of_grab["name"], actor_of_grab["value"], actor_of_grab["kind"], actor_of_grab["fresh"]) == \
        ("?var_0", "human", "agent", True)
    assert "new variable ?var_0" in actor_of_grab["why"]
    assert steps[3]["rules"] == "?var_0.graspObject(?object): ?var_0 = human (agent, fresh), ?object = object_0 (known)"
    forward = steps[1]["args"][2]
    assert (forward["name"], forward["kind"]) == ("forward", "constant")
    actor = steps[1]["args"][0]
    assert actor["name"] == "?actor" and actor["kind"] == "known"
    assert "first argument of pass(self,human,object_0)" in actor["why"]
    pick = _action(handover_read, "pickUp")["steps"]
    assert pick[0]["rules"] == "?actor.findObject(?object): ?actor = self (known), ?object = object_0 (input)"
    first = pick[0]["args"][1]
    assert (first["name"], first["kind"]) == ("?object", "input") and "object_0 (knife)" in first["why"]
    later = pick[1]["args"][1]
    assert later["kind"] == "known" and "already named ?object at step 1" in later["why"]


def test_explain_holds_no_second_copy_of_table_3():
    """The rules are applied once, by the learner; explain only reads what it recorded."""
    import inspect

    source = inspect.getsource(explain)
    assert "agents" not in source and "state[\"inputs\"].index" not in source
    assert "generalise(" not in source


def test_the_command_prints_text_and_json_and_names_missing_actions(handover_log, capsys):
    assert main(["explain", str(handover_log)]) == 0
    out = capsys.readouterr().out
    assert "action pass: learned at seq" in out and "no tasks learned" in out
    assert "step 1: ?actor.findObject(?object): ?actor = self (known), ?object = object_0 (input)" in out
    assert main(["explain", str(handover_log), "pickUp", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert [a["name"] for a in report["actions"]] == ["pickUp"]
    assert report["journal"]["scene"] == "handover"
    assert main(["explain", str(handover_log), "juggle"]) == 2
    assert "learned: pass, pickUp" in capsys.readouterr().err


def test_learned_tasks_and_goals_are_explained_from_their_typed_events(handover_read):
    from schemas.contexts import Context, ContextTable, Goal

    entries = list(handover_read.entries)
    utterance = next(e for e in entries if e.is_input and e.record.kind == "utterance")
    last, at = entries[-1].seq, entries[-1].time_ns
    added = [
        events.TaskDemonstrationEnded(cause=utterance.seq, task="cleanup", demonstrations=1,
                                      goal=("Next_To(a,b)",), plan="done\n  Move(a)"),
        events.TaskStarted(cause=utterance.seq, task="cleanup"),  # a transition, not something learned
        events.ContextsLearned(cause=utterance.seq, goals=("Take the Rubble",), contexts=("Find Human",),
                               tables=(ContextTable(context="Find Human", action="Go to Location", demonstrations=3,
                                                    samples=(9, 8, 9), F_crit=3.4),) * 40,
                               learned=(Context(name="Find Human", action="Go to Location", attention="Human", kept=(("Human", 1.0),), disconnected=(), demonstrations=3),),
                               sequences=(Goal("Take the Rubble", ("Find Human",)),)),
        events.CarryingDone(cause=utterance.seq, goal="Take the Rubble", done=("Find Human",)),
    ]
    entries += [entry_for(last + i, at, r) for i, r in enumerate(added, 1)]
    report = explain.explain(entries)
    assert [t["change"] for t in report["tasks"]] == ["task_demonstration_ended"]
    assert report["tasks"][0]["payload"]["task"] == "cleanup"
    assert report["tasks"][0]["payload"]["goal"] == ["Next_To(a,b)"]
    assert report["tasks"][0]["source"]["utterance"]["seq"] == utterance.seq
    assert [g["change"] for g in report["context_goals"]] == ["contexts_learned", "carrying_done"]
    assert report["context_goals"][0]["payload"]["sequences"] == [{"name": "Take the Rubble", "contexts": ["Find Human"]}]
    json.dumps(report)  # the report is JSON
    shown = explain.text(report)
    assert "no tasks learned" not in shown and "no context goals learned" not in shown
    assert "seq %d tasks task_demonstration_ended" % (last + 1) in shown
    assert "<40 tables>" in shown  # the ANOVA tables are long: said by their number
    assert "no tasks learned" in explain.text(explain.explain(handover_read.entries))


def test_a_large_replay_shows_a_progress_bar_and_replays_the_same(handover_read):
    import io

    from rich.console import Console

    from engine import app, views
    from engine.cli import reading
    from replay.check import check

    sink = io.StringIO()
    console = Console(file=sink, force_terminal=True, width=100)
    entries = reading.tracked(handover_read.entries, "replaying", force=True, console=console)
    assert isinstance(entries, reading.Tracked)
    folded = app.fold_entries(entries)
    assert "replaying" in sink.getvalue()
    plain = app.fold_entries(handover_read.entries)
    assert views.state_json(folded) == views.state_json(plain)
    again = reading.tracked(handover_read.entries, "checking", force=True, console=console)
    assert check(again, handover_read.metadata).divergence is None
    assert reading.tracked(handover_read.entries) is handover_read.entries  # small: no bar


def test_explain_and_inspect_do_not_import_each_other():
    """What both need (reading a journal for a person, the progress bar) is `engine.cli.reading`."""
    import ast
    import importlib
    from pathlib import Path

    def imports(name: str) -> set[str]:
        tree = ast.parse(Path(importlib.import_module(name).__file__).read_text())
        found = set()
        for node in ast.walk(tree):  # at module level and inside functions alike
            if isinstance(node, ast.Import):
                found |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module:
                found |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
        return found

    assert not imports("engine.cli.explain") & {"engine.cli.inspect"}
    assert not imports("engine.cli.plot") & {"engine.cli.inspect", "engine.cli.explain"}
    assert not imports("engine.cli.inspect") & {"engine.cli.explain"}
    assert not imports("engine.cli.reading") & {"engine.cli.inspect", "engine.cli.explain", "engine.cli.plot"}


UNDO_AND_FORGET = """\
human: I will teach you how to pick up the knife.
human: Find the knife.
human: Grasp the knife.
human: Undo that.
human: Grasp the knife.
human: That is how you pick up the knife.
human: Forget how to pick up the knife.
"""


def test_a_step_taken_back_is_no_step_and_a_forgotten_action_is_said_forgotten(tmp_path, capsys):
    from adapters.session_script import parse_script
    from engine.cli import session
    from engine.settings import Settings

    outcome = session.run_local("handover", parse_script(UNDO_AND_FORGET), tmp_path / "log", Settings(), physics=False)
    assert outcome.result.completed
    assert main(["explain", str(tmp_path / "log"), "pickUp", "--json"]) == 0
    action = json.loads(capsys.readouterr().out)["actions"][0]
    steps = [s["source"]["utterance"]["text"] for s in action["steps"]]
    assert steps == ["Find the knife.", "Grasp the knife."]  # the first grasp was taken back
    assert [(t["by"]["utterance"]["text"], t["step"].split(".")[1].split("(")[0]) for t in action["retracted"]] \
        == [("Undo that.", "graspObject")]
    assert action["forgotten"]["by"]["utterance"]["text"] == "Forget how to pick up the knife."
    assert main(["explain", str(tmp_path / "log"), "pickUp"]) == 0
    text = capsys.readouterr().out
    assert 'taken back: ' in text and '"Undo that."' in text
    assert 'forgotten at seq' in text and '"Forget how to pick up the knife."' in text
