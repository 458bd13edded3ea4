"""The rubble study (seed 001, IV-V) through the engine's inputs: the harness is a client of the bus.

The study's scenes (`studies.rubble.scenes`, laid out from the seed as the library run lays them
out) become named sceneries of the kinematic rubble world on the bus
(`studies.rubble.kinematic_adapter`), and the whole protocol becomes one session script that
the teacher's client sends (`studies.rubble.sessions`):

    @scene lay_out demo_1                 the scene of the first demonstration
    @tutor demonstrate Take_the_Rubble_from_Human
    @tutor context Find_Human
    @tutor go_to John                     ... each tele-operation a tutor_command input, which
    ...                                   the goal manager carries out in the world
    @tutor learn                          the engine's one-way ANOVA (contexts_learned)
    @scene lay_out reproduction           a person holds out concrete, never shown in teaching
    @tutor prime Concrete                 implicit selection; the goal carried out, context by context
    @scene lay_out explicit               the robot 0.8 m from the person
    human: Take the rubble from the human explicit selection: Find Human skipped

Everything the study reports is read back from the journal (`contexts_learned` for the tables
and the goals, `goal_selected` for each selection, `carrying_done` / `carrying_abandoned` for
the carrying out) and from the world (where the rubble lies when the next scene is laid out).
The tutor drives straight to each target (the library's `--tutor direct`): the exploring and the
paced tutors decide at every read-out what to send next, which a script cannot say."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Callable

import msgspec
import numpy as np

from adapters.session_script import parse_script
from engine.settings import Settings
from replay.reader import read_journal
from schemas import events, inputs
from studies.rubble import scenes, sessions
from studies.rubble.kinematic_adapter import KinematicRubbleWorld, Scenery
from studies.rubble.scenes import GOAL, OTHER_GOAL, REPORT_GOAL, DemoSetup

REQUEST = "Take the rubble from the human"  # the explicit request (the library run's REQUEST)
AT_SAFE_SIGN_M = 1.5  # the rubble counts as at the safe sign this close to it (as the library run counts it)
TUTOR = "direct"


def scenery(setup: DemoSetup) -> Scenery:
    """A demonstration's scene as the kinematic world lays it out (as the library run's world)."""
    layout = dict(setup.positions)
    if setup.bystander is not None:
        layout.setdefault(setup.bystander, (0.0, 0.0))
    offers = ((setup.human, setup.rubble),) if setup.offers else ()
    return Scenery(layout, offers=offers, bystander=setup.bystander, robot=setup.robot)


def _words(name: str) -> str:
    return name.replace(" ", "_")


def _demonstration(goal: str, steps: list[tuple[str, ...]]) -> list[str]:
    return [f"@tutor demonstrate {_words(goal)}", *(" ".join(["@tutor", *map(_words, s)]) for s in steps), "@tutor end"]


def plan(demos: int = 4, seed: int = 0, protocol: str = "seed",
         other_goals: bool = True) -> tuple[dict[str, Scenery], list[str]]:
    """The named sceneries and the session script of the study, drawn from `seed` in the order the
    library run draws them (so the same scenes as `run_rubble(seed=...)`); with `other_goals`, two
    demonstrations of each competing goal (as the library's `teach_rubble(other_goal=True)`)."""
    rng = np.random.default_rng(seed)
    named: dict[str, Scenery] = {}
    lines: list[str] = [f"# seed 001, {GOAL!r} through the engine: seed {seed}, protocol {protocol}, tutor {TUTOR}"]
    for k, setup in enumerate(scenes.plan_demos(rng, demos, protocol), start=1):
        named[f"demo_{k}"] = scenery(setup)
        lines += [f"@scene lay_out demo_{k}", *_demonstration(GOAL, [
            ("context", "Find Human"), ("go_to", setup.human), ("context", "Get Rubble"), ("grip", setup.rubble),
            ("context", "Move Rubble"), ("go_to", "Safe Sign"), ("release",)])]
    if other_goals:
        signs, victims = scenes.competing_scenes(rng, protocol)
        for k, setup in enumerate(signs, start=1):
            named[f"red_sign_{k}"] = scenery(setup)
            lines += [f"@scene lay_out red_sign_{k}", *_demonstration(OTHER_GOAL, [
                ("context", "Find Red Sign"), ("go_to", "Red Sign")])]
        for k, setup in enumerate(victims, start=1):
            named[f"victim_{k}"] = scenery(setup)
            lines += [f"@scene lay_out victim_{k}", *_demonstration(REPORT_GOAL, [
                ("context", "Find Victim"), ("go_to", setup.human), ("context", "Report Victim"), ("go_to", "Red Sign")])]
    lines.append("@tutor learn")
    shown = scenes.reproduction_scene(rng)
    named["reproduction"] = scenery(shown)
    named["explicit"] = scenery(scenes.explicit_scene(shown))
    lines += ["@scene lay_out reproduction", "@tutor prime Concrete", "@scene lay_out explicit", f"human: {REQUEST}"]
    return named, lines


def run(out_dir: Path, demos: int = 4, seed: int = 0, protocol: str = "seed", *, read: Callable | None = None,
        echo: Callable[[str], None] | None = None, other_goals: bool = True) -> dict[str, Any]:
    """Run the study through the engine into `out_dir` (journal/ and session.txt); what it found,
    read from the journal. `read` is the RFID reader handed to the world's adapter."""
    if demos < 2:
        raise ValueError("context learning needs at least two demonstrations")
    named, lines = plan(demos, seed, protocol, other_goals)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    script = out_dir / "session.txt"
    script.write_text("\n".join(lines) + "\n")
    first = named["demo_1"]
    world = KinematicRubbleWorld(first, named=named)
    outcome = sessions.run_session(world, parse_script(script.read_text()), out_dir / "journal", Settings(), read=read,
                                   echo=echo, script=script,
                                   metadata={"study": f"seed 001 rubble, seed {seed}, protocol {protocol}, tutor {TUTOR}"})
    if not outcome.result.completed:
        raise RuntimeError(f"{outcome.log}: the session did not run to its end: {outcome.result.problem}")
    scenes_laid_out = world.laid_out + [(world.scenery_name, world.snapshot())]  # the last scene as it ended
    found = findings([e.record for e in read_journal(outcome.log).entries], scenes_laid_out)
    return {"seed": seed, "protocol": protocol, "tutor": TUTOR, "network": "ours", "simulation": world.kind,
            "journal": str(outcome.log), "script": str(script), **found}


def findings(records: list, laid_out: list[tuple[str, dict]]) -> dict[str, Any]:
    """The study's results from a journal's records and the world's scene when each next one was
    laid out (`KinematicRubbleWorld.laid_out`)."""
    learned = [r for r in records if isinstance(r, events.ContextsLearned)]
    if not learned:
        raise ValueError("the journal has no contexts_learned: nothing was learned")
    last = learned[-1]
    selections = [r for r in records if isinstance(r, events.GoalSelected)]
    carried = [r for r in records if isinstance(r, (events.CarryingDone, events.CarryingAbandoned))]
    primed = next((s for s in selections if not s.explicit), None)
    asked = next((s for s in selections if s.explicit), None)
    scenes_at_end = dict(laid_out)
    return {
        "tables": [msgspec.to_builtins(t) for t in sorted(last.tables, key=lambda t: t.goal != GOAL)],  # the rubble goal's first
        "goals": {g.name: list(g.contexts) for g in last.sequences},
        "not_learned": [msgspec.to_builtins(n) for n in last.not_learned],
        "disconnected": [msgspec.to_builtins(d) for d in last.disconnected],
        "outcome": _carried_out(primed, carried[:1], scenes_at_end.get("reproduction")),
        "explicit": {"request": REQUEST, **_carried_out(asked, carried[1:2], scenes_at_end.get("explicit"))},
        "inputs": sum(isinstance(r, inputs.Input) for r in records),
    }


def _carried_out(selected: events.GoalSelected | None, ended: list, final: dict | None) -> dict[str, Any]:
    if selected is None:
        return {"selected": None}
    done = bool(ended) and isinstance(ended[0], events.CarryingDone)
    out: dict[str, Any] = {"selected": selected.goal, "scores": dict(sorted(selected.scores.items())),
                           "pending": list(selected.pending), "skipped": list(selected.skipped), "completed": done,
                           "gave_up": "" if done or not ended else ended[0].reason}
    if final is not None:
        rubble, sign = final["bodies"].get("Concrete"), final["bodies"].get("Safe Sign")
        dist = math.hypot(rubble[0] - sign[0], rubble[1] - sign[1]) if rubble and sign else math.inf
        out["rubble_to_safe_sign_m"] = round(dist, 4) if math.isfinite(dist) else None
        out["rubble_at_safe_sign"] = done and final["holding"] is None and dist <= AT_SAFE_SIGN_M
    return out


def format_result(result: dict[str, Any], seed_tables: list[dict[str, Any]]) -> str:
    """The tables beside the seed's, the goals, the two selections and their carrying out."""
    from studies.rubble.tables import context_tables

    out = [f"through the engine: {result['inputs']} inputs, journal {result['journal']}, script {result['script']}", ""]
    out += context_tables(result["tables"], seed_tables)
    out.append("GOALS")
    out += [f"  {g}: {' -> '.join(seq)}" for g, seq in result["goals"].items()]
    out += [f"  not learned: {n['goal']}: {n['reason']}" for n in result["not_learned"]]
    for title, o in (("OUTCOME (primed with Concrete)", result["outcome"]), (f"EXPLICIT {REQUEST!r}", result["explicit"])):
        out.append("")
        if o.get("selected") is None:
            out.append(f"{title}  no goal selected")
            continue
        at = o.get("rubble_at_safe_sign")
        out.append(f"{title}  {o['selected']}: {'completed' if o['completed'] else 'not completed'}; skipped "
                   f"{', '.join(o['skipped']) or 'none'}; rubble {o.get('rubble_to_safe_sign_m')} m from the safe sign -> "
                   f"{'AT the safe sign' if at else 'NOT at the safe sign'}" + (f"; {o['gave_up']}" if o["gave_up"] else ""))
    return "\n".join(out)
