"""Seeded sequences of grasps, releases, places, handovers and cancelled places, run step by
step on the SAPIEN world and on the kinematic tabletop, to check that the two agree on who
holds what after each step and on which requests they take (tests/sim/test_hands_agree.py).

The vocabulary of a scene (its objects and places) is data: tests/sim/hands_steps.toml.
"""

from __future__ import annotations

import copy
import random
import tomllib
from pathlib import Path
from typing import NamedTuple

from adapters import tabletop

STEPS = Path(__file__).with_name("hands_steps.toml")
SAPIEN_MAX_STEPS = 4000  # 16 simulated seconds: every primitive here ends well within it
BEFORE_GRASP_STEPS = 25  # a SAPIEN place cancelled this early is still reaching for its object
AFTER_GRASP_STEPS = 25  # ... and this long after the gripper closed, it is carrying it


class Vocabulary(NamedTuple):
    scene: str
    objects: tuple[str, ...]
    robot_places: tuple[str, ...]
    human_places: tuple[str, ...]
    giver: str
    receiver: str


class Step(NamedTuple):
    """One thing done: grasp / release (agent, object), place (agent, object, location), give
    (the giver holds it out, the receiver takes it, the giver lets go) or cancel (the robot's
    place of object at location, cancelled before or after its grasp)."""

    kind: str
    agent: str = ""
    obj: str = ""
    location: str = ""
    when: str = ""  # of a cancel: "before" or "after" the grasp

    def __str__(self) -> str:
        return " ".join(p for p in self if p)


class Outcome(NamedTuple):
    """What a world did with a step: accepted or refused (with the reason) per request, and
    who held what afterwards."""

    results: tuple[tuple[bool, str], ...]
    held: tuple[str, ...]  # "agent:object", sorted


def vocabularies() -> dict[str, Vocabulary]:
    data = tomllib.loads(STEPS.read_text())
    return {s["name"]: Vocabulary(s["name"], tuple(s["objects"]), tuple(s["robot_places"]), tuple(s["human_places"]),
                                  s["giver"], s["receiver"]) for s in data["scene"]}


def sequence(vocabulary: Vocabulary, seed: int, length: int) -> tuple[Step, ...]:
    """A seeded sequence of steps over the scene's vocabulary (the same in any process). Steps
    lean toward what could be done (releasing, placing or giving what is held, grasping what
    nobody holds), judged on a tabletop run alongside, so the refusals drawn stay a share."""
    rng = random.Random(f"{vocabulary.scene}:{seed}")
    world = tabletop.TabletopWorld.from_scene_file(vocabulary.scene)
    out: list[Step] = []
    for _ in range(length):
        step = _draw(rng, vocabulary, world)
        run_tabletop(world, vocabulary, (step,))
        out.append(step)
    return tuple(out)


def _draw(rng: random.Random, vocabulary: Vocabulary, world) -> Step:
    kind = rng.choice(("grasp", "grasp", "grasp", "release", "release", "place", "place", "give", "cancel", "cancel"))
    agent = vocabulary.giver if kind in ("give", "cancel") else rng.choice((vocabulary.giver, vocabulary.receiver))
    holding = [o for o in vocabulary.objects if world.observe("holding", [agent, o])]
    free = [o for o in vocabulary.objects if not any(world.observe("holding", [a, o]) for a in (vocabulary.giver, vocabulary.receiver))]
    likely = free if kind == "grasp" else holding
    obj = rng.choice(likely) if likely and rng.random() < 0.75 else rng.choice(vocabulary.objects)
    places = vocabulary.robot_places if agent == vocabulary.giver else vocabulary.human_places
    if kind in ("grasp", "release", "give"):
        return Step(kind, agent, obj)
    if kind == "place":
        return Step(kind, agent, obj, rng.choice(places))
    return Step(kind, agent, obj, rng.choice(places), rng.choice(("before", "after")))


def _requests(step: Step, receiver: str) -> list[tuple[str, str, list[str]]]:
    if step.kind == "grasp":
        return [(step.agent, "graspObject", [step.obj])]
    if step.kind == "release":
        return [(step.agent, "releaseObject", [step.obj])]
    if step.kind == "place":
        return [(step.agent, "placeObject", [step.obj, step.location])]
    if step.kind == "give":
        return [(step.agent, "moveObject", [step.obj, "forward"]), (receiver, "graspObject", [step.obj]),
                (step.agent, "releaseObject", [step.obj])]
    raise ValueError(f"not a plain step: {step}")


def held(world, vocabulary: Vocabulary) -> tuple[str, ...]:
    return tuple(f"{a}:{o}" for a in sorted((vocabulary.giver, vocabulary.receiver)) for o in sorted(vocabulary.objects)
                 if world.observe("holding", [a, o]))


def run_sapien(world, vocabulary: Vocabulary, steps: tuple[Step, ...]) -> list[Outcome]:
    return _run(world, vocabulary, steps, _perform_sapien, _cancel_sapien)


def run_tabletop(world: tabletop.TabletopWorld, vocabulary: Vocabulary, steps: tuple[Step, ...]) -> list[Outcome]:
    return _run(world, vocabulary, steps, _perform_tabletop, _cancel_tabletop)


def _run(world, vocabulary: Vocabulary, steps: tuple[Step, ...], perform, cancel) -> list[Outcome]:
    out = []
    for step in steps:
        if step.kind == "cancel":
            results = [cancel(world, step)]
        else:
            results = []
            for actor, primitive, args in _requests(step, vocabulary.receiver):
                r = perform(world, actor, primitive, args)
                results.append((r.ok, r.reason))
                if not r.ok:
                    break  # a handover stops at the part that is refused
        out.append(Outcome(tuple(results), held(world, vocabulary)))
    return out


def _perform_sapien(world, actor: str, primitive: str, args: list[str]):
    return world.perform(actor, primitive, args, max_steps=SAPIEN_MAX_STEPS)


def _cancel_sapien(world, step: Step) -> tuple[bool, str]:
    h = world.start(step.agent, "placeObject", [step.obj, step.location])
    refused = world.result(h)
    if refused is not None:
        return refused.ok, refused.reason
    if step.when == "after":
        world.run_until(lambda: world.robot_holding(step.obj), SAPIEN_MAX_STEPS)
        world.step(AFTER_GRASP_STEPS)
    else:
        world.step(BEFORE_GRASP_STEPS)
    world.cancel(h)
    world.step(AFTER_GRASP_STEPS)  # the arm stops; what it holds stays held
    return True, ""


def _perform_tabletop(world: tabletop.TabletopWorld, actor: str, primitive: str, args: list[str]):
    h = world.start(actor, primitive, args)
    world.step(tabletop.ACTION_STEPS)
    return world.result(h)


def _cancel_tabletop(world: tabletop.TabletopWorld, step: Step) -> tuple[bool, str]:
    """A place the tabletop refuses says so only as it ends: the same place, not cancelled, on a
    copy of the world tells whether it was taken (as SAPIEN refuses it before it moves)."""
    taken = _perform_tabletop(copy.deepcopy(world), step.agent, "placeObject", [step.obj, step.location])
    if not taken.ok:
        return taken.ok, taken.reason
    h = world.start(step.agent, "placeObject", [step.obj, step.location])
    world.step(tabletop.PLACE_GRASPED_STEPS if step.when == "after" else 1)
    world.cancel(h)
    world.step(tabletop.ACTION_STEPS)
    return True, ""
