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


def test_why_an_argument_became_var_0_actor_or_stayed_a_constant(handover_read):
    steps = _action(handover_read, "pass")["steps"]
    actor_of_grab = steps[3]["args"][0]
    assert (actor_of_grab["name"], actor_of_grab["value"], actor_of_grab["kind"]) == ("?var_0", "human", "agent")
    assert "other than self" in actor_of_grab["why"]
    forward = steps[1]["args"][2]
    assert (forward["name"], forward["kind"]) == ("forward", "constant")
    actor = steps[1]["args"][0]
    assert actor["name"] == "?actor" and "first argument of pass(self,human,object_0)" in actor["why"]
    first = _action(handover_read, "pickUp")["steps"][0]["args"][1]
    assert (first["name"], first["kind"]) == ("?object", "input")
    assert "object_0 (knife) equals argument 2 of pickUp(self,object_0)" in first["why"]
    later = _action(handover_read, "pickUp")["steps"][1]["args"][1]
    assert later["kind"] == "known" and "already named ?object at step 1" in later["why"]


def test_the_command_prints_text_and_json_and_names_missing_actions(handover_log, capsys):
    assert main(["explain", str(handover_log)]) == 0
    out = capsys.readouterr().out
    assert "action pass: learned at seq" in out and "no tasks learned" in out
    assert main(["explain", str(handover_log), "pickUp", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert [a["name"] for a in report["actions"]] == ["pickUp"]
    assert report["journal"]["scene"] == "handover"
    assert main(["explain", str(handover_log), "juggle"]) == 2
    assert "learned: pass, pickUp" in capsys.readouterr().err


def test_learned_tasks_and_goals_are_explained_through_their_hooks(handover_read):
    entries = list(handover_read.entries)
    utterance = next(e for e in entries if e.is_input and e.record.kind == "utterance")
    last = entries[-1].seq
    entries.append(entry_for(last + 1, entries[-1].time_ns, events.SubsystemChanged(
        cause=utterance.seq, subsystem="tasks", change="task_learned", payload='{"task":"cleanup"}')))
    entries.append(entry_for(last + 2, entries[-1].time_ns, events.SubsystemChanged(
        cause=utterance.seq, subsystem="contexts", change="goal_learned", payload='{"goal":"Take the Rubble"}')))
    report = explain.explain(entries)
    assert report["tasks"][0]["payload"] == {"task": "cleanup"}
    assert report["tasks"][0]["source"]["utterance"]["seq"] == utterance.seq
    assert report["context_goals"][0]["payload"]["goal"] == "Take the Rubble"
    assert "no tasks learned" not in explain.text(report)
    assert "no tasks learned" in explain.text(explain.explain(handover_read.entries))


def test_a_large_replay_shows_a_progress_bar_and_replays_the_same(handover_read):
    import io

    from rich.console import Console

    from engine import app, views
    from replay.check import check

    sink = io.StringIO()
    console = Console(file=sink, force_terminal=True, width=100)
    entries = explain.tracked(handover_read.entries, "replaying", force=True, console=console)
    assert isinstance(entries, explain.Tracked)
    folded = app.fold_entries(app.settings_from_metadata(handover_read.metadata), entries)
    assert "replaying" in sink.getvalue()
    plain = app.fold_entries(app.settings_from_metadata(handover_read.metadata), handover_read.entries)
    assert views.state_json(folded) == views.state_json(plain)
    again = explain.tracked(handover_read.entries, "checking", force=True, console=console)
    assert check(again, handover_read.metadata).divergence is None
    assert explain.tracked(handover_read.entries) is handover_read.entries  # small: no bar
