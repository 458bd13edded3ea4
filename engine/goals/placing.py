"""Putting an object somewhere: "put the cup on the plate", "move the knife a bit to the left".

The engine's own action `putObject(actor, object, relation, reference)` (relation one of
RELATIONS) and a move of an object the robot does not hold along the table
(`moveObject(actor, object, left)`, the direction perhaps with a degree: `left_a_bit`) are
carried out by the goal manager's interpreter in two parts: this module chooses the point
once (`choose`), the interpreter records it as a `placement_chosen` event and asks the world
for the primitive `placeObject <object> <location>` (the robot grasps first if it does not
hold the object). A move of an object the robot holds stays the primitive moveObject.

The point is found with the spatial relation models of seed 002 (`engine.transparency.relations`)
and the same Nelder-Mead search its task learner uses (`placement.best_position`). The models
are in a viewer's table frame: x to the viewer's right, y away from the viewer, z up. The scene
frame is the robot's (x forward from the robot toward the person across the table, y to the
robot's left), so the person's frame is (y, -x) and the robot's (-y, x). Whose left, right and
front: the person's (the one who asked) unless the reference is an agent ("in front of you":
in that agent's own frame, from its hand or gripper). The robot says which side it took.

* on Y: Y's xy, resting on Y (the world is asked to put it on the object: its id);
* next to, left of, right of Y: Next_To, Left_Of, Right_Of;
* in front of / behind Y: Bottom_Of / Top_Of in the person's frame (toward / away from them);
  in front of an agent, or to an agent: Top_Of in the agent's frame from its hand;
* a move left, right, forward (closer to the person), back: the same relations to where the
  object is now, the displacement scaled by the degree word (`schemas.directions`).
"""

from __future__ import annotations

import functools
from typing import Callable, Mapping, NamedTuple

import msgspec
import numpy as np

# the placements' record and names are the goals projection's (reading a journal needs no relation model)
from common.points import is_point, name_of
from engine.goals.projection import MOVE, PLACE, PLACEMENTS as SUBSYSTEM, PUT, Placements  # noqa: F401
from engine.transparency import relations as rel
from engine.transparency.placement import best_position
from schemas import events
from schemas.directions import split_degree as split_direction
from common.placing_geometry import upright_blocker
from schemas.execution import Frame
from schemas.tasks import Relation
from schemas.terms import Term, pred

PARAMS = ("?actor", "?object", "?relation", "?reference")  # how a learned step names putObject's arguments
ON, NEXT_TO, LEFT_OF, RIGHT_OF, IN_FRONT_OF, BEHIND = "on", "next_to", "left_of", "right_of", "in_front_of", "behind"
# A corner's neighbour ("southeast of", "below and to the right of"): both of its sides' relations hold.
DIAGONALS = {"behind_left_of": (BEHIND, LEFT_OF), "behind_right_of": (BEHIND, RIGHT_OF),
             "in_front_left_of": (IN_FRONT_OF, LEFT_OF), "in_front_right_of": (IN_FRONT_OF, RIGHT_OF)}
# Where a slide stops "even with" a thing: its row (left or right of it) or its column (in front of
# or behind it), on the side the object is on now.
ROW, COLUMN = "in_row_with", "in_column_with"
ACROSS = {ROW: (LEFT_OF, RIGHT_OF), COLUMN: (IN_FRONT_OF, BEHIND)}
RELATIONS = (ON, NEXT_TO, LEFT_OF, RIGHT_OF, IN_FRONT_OF, BEHIND, *DIAGONALS)  # what holds between two things
_MODEL = {NEXT_TO: rel.NEXT_TO, LEFT_OF: rel.LEFT_OF, RIGHT_OF: rel.RIGHT_OF, IN_FRONT_OF: rel.BOTTOM_OF,
          BEHIND: rel.TOP_OF, **{d: d for d in DIAGONALS}}
# A move's direction as a relation to where the object is now (the lexicon's directions).
DIRECTIONS = {"left": LEFT_OF, "right": RIGHT_OF, "forward": IN_FRONT_OF, "backward": BEHIND, "back": BEHIND}
_WORDS = {ON: "on", NEXT_TO: "next to", LEFT_OF: "to the left of", RIGHT_OF: "to the right of",
          IN_FRONT_OF: "in front of", BEHIND: "behind", "behind_left_of": "behind and to the left of",
          "behind_right_of": "behind and to the right of", "in_front_left_of": "in front of and to the left of",
          "in_front_right_of": "in front of and to the right of", ROW: "in line with", COLUMN: "in line with"}
_SIDED = (LEFT_OF, RIGHT_OF, IN_FRONT_OF, BEHIND, *DIAGONALS)
PERSON = "human"  # whose side a placement takes when no person asked (the engine's own goals)
ROBOT_FORWARD = (1.0, 0.0)  # the scene frame is the robot's
# Room kept beyond the worlds' rule: the point is rounded to the millimetre, and a neighbour
# the gripper would only graze is not worth the risk.
ROOM_MARGIN_M = 0.005
TOWARD_ROBOT = 1.0  # deviations of the model a placement in front of a person moves toward the robot

# The viewers' axes in the scene frame: (right, away).
_PERSON_AXES = (np.array([0.0, 1.0]), np.array([-1.0, 0.0]))
_ROBOT_AXES = (np.array([0.0, -1.0]), np.array([1.0, 0.0]))

Point = tuple[float, float, float]


class Body(NamedTuple):
    """What placing needs of an entity: where it is, how big, and whether it is an agent."""

    position: Point
    size: Point
    agent: bool = False
    robot: bool = False


class Choice(NamedTuple):
    """The point chosen for a placement, and what to tell the world and the person."""

    relation: str
    position: Point  # the object's centre as aimed at, in the scene frame
    location: str  # placeObject's location: an object id (on it) or a point's name (common.points)
    satisfied: bool  # the relation holds there by its model
    side: str  # the agent whose side and front were taken ("" for on, next to)
    scale: float


@functools.lru_cache(maxsize=1)
def models() -> rel.RelationModels:
    """Seed 002's models, and a diagonal's model made from its two sides' (their means added, their
    covariances averaged: at its mean both sides' relations still hold)."""
    loaded = rel.load_models()
    diagonals = tuple(_diagonal(loaded, name, _MODEL[a], _MODEL[b]) for name, (a, b) in DIAGONALS.items())
    return msgspec.structs.replace(loaded, models=tuple(sorted(loaded.models + diagonals, key=lambda m: m.name)))


def _diagonal(models: rel.RelationModels, name: str, a: str, b: str) -> rel.RelationModel:
    one, other = models.get(a), models.get(b)
    mean = tuple(x + y for x, y in zip(one.mean, other.mean))
    cov = tuple(tuple((x + y) / 2 for x, y in zip(r, q)) for r, q in zip(one.cov, other.cov))
    return rel.RelationModel(name=name, feature=one.feature, mean=mean, cov=cov, n=min(one.n, other.n))


def _across(obj: str, relation: str, reference: str, bodies: Mapping[str, Body], side: str) -> str:
    """The row's or column's relation on the side `obj` is on now, seen from `side`."""
    axes = _axes(bodies[side]) if side in bodies else _PERSON_AXES
    here = np.asarray(_to_view(bodies[obj].position, axes)[:2]) - np.asarray(_to_view(bodies[reference].position, axes)[:2])
    first, second = ACROSS[relation]
    return (first if here[0] < 0 else second) if relation == ROW else (first if here[1] < 0 else second)


# --- which frames are placing's --------------------------------------------------------
def frame_for(robot: str, facts: Mapping[Term, str], ground: Callable[[str], str | None],
              can_place: bool, actor: str, name: str, args: tuple[str, ...]) -> Frame | None:
    """The operator frame placing carries out, or None: putObject always; a robot's move of an
    object it does not hold along the table when the world can place objects."""
    if name == PUT and len(args) == 3:
        return Frame(kind="operator", name=PUT, actor=actor, args=args)
    if name != MOVE or len(args) != 2 or actor != robot or not can_place:
        return None
    direction, _ = split_direction(args[1])
    entity = ground(args[0])
    if direction not in DIRECTIONS or entity is None or pred("holding", robot, entity) in facts:
        return None
    return Frame(kind="operator", name=MOVE, actor=actor, args=args)


def places(frame: Frame) -> bool:
    return frame.kind == "operator" and frame.name in (PUT, MOVE)


def request(frame: Frame, requester: str) -> tuple[str, str, str, float]:
    """(object, relation, reference, scale) of a placing frame. A reference left a variable (a
    learned step's agent no input binds: "put it in front of me" taught) is the one who asks now."""
    if frame.name == PUT:
        obj, relation, reference = frame.args
        return obj, relation, requester if reference.startswith("?") else reference, 1.0
    obj, direction = frame.args
    direction, scale = split_direction(direction)
    return obj, DIRECTIONS[direction], obj, scale


# --- choosing the point -----------------------------------------------------------------
def _axes(body: Body) -> tuple[np.ndarray, np.ndarray]:
    return _ROBOT_AXES if body.robot else _PERSON_AXES


def _to_view(p: Point, axes) -> tuple[float, float, float]:
    right, away = axes
    xy = np.asarray(p[:2], float)
    return float(xy @ right), float(xy @ away), 0.0  # compared on the table plane


def _from_view(t, axes) -> np.ndarray:
    right, away = axes
    return t[0] * right + t[1] * away


def choose(obj: str, relation: str, reference: str, bodies: Mapping[str, Body], side: str,
           scale: float = 1.0, relation_models: rel.RelationModels | None = None,
           describe: Callable[[str], str] = lambda e: f"the {e}") -> Choice | str:
    """Where to put `obj` so that `relation` holds to `reference` (both entity ids in `bodies`),
    seen from agent `side` (the person who asked); a reason in words when it cannot be done
    (`describe` names an entity in it), such as no point where the robot has room."""
    if relation not in RELATIONS and relation not in ACROSS:
        return f"I cannot put something {relation.replace('_', ' ')} something: I do not know that relation."
    if obj not in bodies or bodies[obj].agent:
        return "I cannot put a person somewhere; I put objects."
    if reference not in bodies:
        return "I cannot tell where that is."
    if relation in ACROSS:
        if reference == obj:
            return "I cannot put something in line with itself."
        relation = _across(obj, relation, reference, bodies, side)
    thing, ref = bodies[obj], bodies[reference]
    moving = reference == obj
    if relation == ON:
        if moving:
            return "I cannot put something on itself."
        if ref.agent:
            return "I cannot put something on someone; on the table or on something I can."
        top = ref.position[2] + ref.size[2] / 2 + thing.size[2] / 2
        return Choice(ON, (ref.position[0], ref.position[1], top), reference, True, "", 1.0)
    if moving and relation == NEXT_TO:
        return "I cannot put something next to itself."
    choice = _by_model(obj, relation, reference, bodies, side, scale, relation_models or models())
    return choice if choice is not None else _no_room(describe, obj, relation, reference)


ON_SLACK_M = 0.01  # how far past the reference's edge an object resting on it may reach


def holds(obj: str, relation: str, reference: str, bodies: Mapping[str, Body], side: str,
          relation_models: rel.RelationModels | None = None) -> bool | None:
    """Whether `obj` is `relation` of `reference` where they are now, by the same models a
    placement uses, seen from agent `side` (left and right are theirs); None for a relation
    placing does not know or an entity not in `bodies`."""
    if relation not in RELATIONS and relation not in ACROSS or obj not in bodies or reference not in bodies \
            or obj == reference:
        return None
    if relation in ACROSS:
        relation = _across(obj, relation, reference, bodies, side)
    thing, ref = bodies[obj], bodies[reference]
    if relation == ON:
        reach = [ref.size[i] / 2 + ON_SLACK_M for i in (0, 1)]
        over = all(abs(thing.position[i] - ref.position[i]) <= reach[i] for i in (0, 1))
        return over and thing.position[2] > ref.position[2]
    axes = _axes(bodies[side]) if side in bodies else _PERSON_AXES
    return rel.holds(relation_models or models(), Relation(_MODEL[relation], "object", "reference"),
                     {"object": _to_view(thing.position, axes), "reference": _to_view(ref.position, axes)})


def _no_room(describe: Callable[[str], str], obj: str, relation: str, reference: str) -> str:
    if reference == obj:
        direction = {LEFT_OF: "to the left", RIGHT_OF: "to the right", IN_FRONT_OF: "closer to you",
                     BEHIND: "further away"}.get(relation, _WORDS[relation])
        return f"There is no room to move {describe(obj)} {direction}."
    return f"There is no room {_WORDS[relation]} {describe(reference)}."


def _by_model(obj: str, relation: str, reference: str, bodies: Mapping[str, Body], side: str,
              scale: float, relation_models: rel.RelationModels) -> Choice | None:
    """The point of a relation with a model: Nelder-Mead in the viewer's frame, then back;
    when the robot has no room there, the likeliest point near it that has room (`_roomy`);
    None when there is none."""
    thing, ref, moving = bodies[obj], bodies[reference], obj == reference
    model, viewer = _MODEL[relation], side
    if ref.agent and relation in (IN_FRONT_OF, NEXT_TO):
        model, viewer = rel.TOP_OF, reference  # in front of the agent, from its own side
    axes = _axes(bodies[viewer]) if viewer in bodies else _PERSON_AXES
    start = _to_view(ref.position, axes)
    if model == rel.NEXT_TO:
        aim = _clear_next_to(obj, bodies, start, axes, relation_models)
    else:
        found = best_position("object", (Relation(model, "object", "reference"),),
                              {"object": _to_view(thing.position, axes), "reference": start}, relation_models)
        aim = np.asarray(found.position[:2])
    if moving:  # a move from where it is: the degree scales the displacement
        aim = np.asarray(start[:2]) + scale * (aim - np.asarray(start[:2]))
    if ref.agent and not ref.robot:
        # in front of a person, as near the robot as the relation still holds well: the robot
        # reaches across the table, and the mean (0.15 m from the hand) is at its limit
        aim = aim + np.array([0.0, TOWARD_ROBOT * float(np.sqrt(relation_models.get(model).cov[1][1]))])
    elif not moving and _away_from_robot(model, viewer, bodies, relation_models):
        aim = _nearer_the_robot(aim, relation, start, viewer, axes, bodies, relation_models)
    robot = np.asarray(_to_view(ROBOT_SPOT, axes)[:2]) if ref.agent and not ref.robot else None
    aim = _roomy(obj, aim, start, relation_models.get(model), relation_models.threshold, axes, bodies, robot)
    if aim is None:
        return None
    satisfied = rel.holds(relation_models, Relation(model, "object", "reference"),
                          {"object": (aim[0], aim[1], 0.0), "reference": start})
    xy = _from_view(aim, axes)
    position = (round(float(xy[0]), 3), round(float(xy[1]), 3), round(float(thing.position[2]), 3))
    return Choice(relation, position, name_of(position), bool(satisfied),
                  viewer if relation in _SIDED or ref.agent else "", scale)


def _toward_robot(viewer: str, bodies: Mapping[str, Body]) -> float:
    """Which way the robot is along the viewer's away axis: +1 from a person's side, -1 from its own."""
    return -1.0 if viewer in bodies and bodies[viewer].robot else 1.0


def _away_from_robot(model: str, viewer: str, bodies: Mapping[str, Body], relation_models: rel.RelationModels) -> bool:
    """Whether a relation's place is on its reference's side away from the robot (in front of it as the
    person sees it, or a front corner)."""
    return model != rel.NEXT_TO and relation_models.get(model).mean[1] * _toward_robot(viewer, bodies) < -0.05


# How far toward the robot a place on a thing's far side from it is taken, in the model's deviations:
# the first of these at which the relation (a corner: both of its sides) still holds.
NEARER_THE_ROBOT = (1.0, 0.75, 0.5, 0.25)


def _nearer_the_robot(aim: np.ndarray, relation: str, start, viewer: str, axes, bodies: Mapping[str, Body],
                      relation_models: rel.RelationModels) -> np.ndarray:
    """A place on a thing's side away from the robot (in front of it, a front corner), as near the robot
    as the relation still holds well: the robot reaches across the table, and the model's mean (0.15 m
    from the thing) can be past its reach. A corner on the thing's side away from the robot's axis comes
    nearer along the row too. `aim` itself when no such point holds."""
    model = relation_models.get(_MODEL[relation])
    step = np.array([0.0, _toward_robot(viewer, bodies) * float(np.sqrt(model.cov[1][1]))])
    robot_x = _to_view(ROBOT_SPOT, axes)[0]
    outward = np.sign(start[0] - robot_x)
    if relation in DIAGONALS and outward != 0 and np.sign(model.mean[0]) == outward:
        step[0] = -outward * float(np.sqrt(model.cov[0][0]))
    sides = DIAGONALS.get(relation, (relation,))
    for share in NEARER_THE_ROBOT:
        point = aim + share * step
        if all(rel.holds(relation_models, Relation(_MODEL[side], "object", "reference"),
                         {"object": (point[0], point[1], 0.0), "reference": start}) for side in sides):
            return point
    return aim


def _clear_next_to(obj: str, bodies: Mapping[str, Body], start, axes,
                   relation_models: rel.RelationModels) -> np.ndarray:
    """Next to: the search starts on the side the object comes from (section 5.3's start), and
    when the point found would put the object on top of another one (the reference included),
    on the other sides in turn, the first clear one kept (else the first found)."""
    here = np.asarray(_to_view(bodies[obj].position, axes)[:2]) - np.asarray(start[:2])
    heading = float(np.arctan2(here[1], here[0])) if np.hypot(*here) > 1e-9 else 0.0
    first = None
    for turn in NEXT_TO_TURNS:
        angle = heading + np.radians(turn)
        toward = (start[0] + np.cos(angle), start[1] + np.sin(angle), 0.0)
        found = best_position("object", (Relation(rel.NEXT_TO, "object", "reference"),),
                              {"object": toward, "reference": start}, relation_models)
        aim = np.asarray(found.position[:2])
        first = aim if first is None else first
        if _has_room(obj, _from_view(aim, axes), bodies):
            return aim
    return first


# The sides a placement next to something tries, in degrees from the side the object comes from.
NEXT_TO_TURNS = (0, 45, -45, 90, -90, 135, -135, 180)

# Where a placement the robot has no room for looks instead: a grid this fine and this wide
# about the point found, in the viewer's frame (metres).
ROOM_STEP_M, ROOM_REACH_M = 0.01, 0.25


def _roomy(obj: str, aim: np.ndarray, start, model: rel.RelationModel, threshold: float, axes,
           bodies: Mapping[str, Body], robot: np.ndarray | None = None) -> np.ndarray | None:
    """`aim` if the robot has room to set `obj` down there, else the grid point about it with
    room that the model likes best (fewest deviations from its mean) among those the relation
    holds at (or, when it did not hold at `aim`, that are no worse than `aim` and nearest it).
    Given the `robot`'s spot (in front of a person), the one nearest the robot: it reaches
    across the table."""
    if _has_room(obj, _from_view(aim, axes), bodies):
        return aim
    steps = np.arange(-ROOM_REACH_M, ROOM_REACH_M + ROOM_STEP_M / 2, ROOM_STEP_M)
    grid = np.column_stack([aim[0] + np.repeat(steps, len(steps)), aim[1] + np.tile(steps, len(steps))])  # dx outer, dy inner
    offsets = np.column_stack([grid - np.asarray(start[:2]), np.zeros(len(grid))])
    deviations = rel.mahalanobis(model, offsets)
    here = float(rel.mahalanobis(model, np.array([aim[0] - start[0], aim[1] - start[1], 0.0])))
    held = here <= threshold
    spread = np.linalg.norm(grid - aim, axis=1)
    keys = np.linalg.norm(grid - robot, axis=1) if robot is not None else deviations if held else spread
    for i in np.lexsort((np.arange(len(grid)), keys)):  # ties in grid order: deterministic
        if deviations[i] <= max(threshold, here) and _has_room(obj, _from_view(grid[i], axes), bodies):
            return grid[i]
    return None


def _has_room(obj: str, xy: np.ndarray, bodies: Mapping[str, Body]) -> bool:
    """Whether `obj` set down at xy lands clear of every other object and the robot's gripper
    touches none (the worlds' own rule, `common.placing_geometry`), judged where the world is
    asked to put it: xy to the millimetre, as in the location atom, with a margin of its own."""
    thing, xy = bodies[obj], np.round(np.asarray(xy, float), 3)
    others = [(oid, (b.position, b.size)) for oid, b in bodies.items() if not b.agent and oid != obj]
    ground = min((b.position[2] - b.size[2] / 2 for b in bodies.values() if not b.agent), default=0.0)
    centre = (float(xy[0]), float(xy[1]), ground + thing.size[2] / 2)
    return upright_blocker(thing.size, centre, ground, others, ROBOT_FORWARD, margin=ROOM_MARGIN_M) is None


def spoken(value: str) -> str | None:
    """Placing's constants in words ("next_to" -> "next to", "left_a_bit" -> "a bit left",
    a location atom -> "there"), or None for any other value."""
    if is_point(value):
        return "there"
    if value in _WORDS:
        return _WORDS[value]
    direction, scale = split_direction(value)
    if scale != 1.0:
        return f"{'a bit' if scale < 1 else 'a lot'} {direction}"
    return None


def chosen_event(cause: int, goal_id: int, obj: str, reference: str, choice: Choice) -> events.PlacementChosen:
    return events.PlacementChosen(cause=cause, goal_id=goal_id, object=obj, reference=reference,
                                  relation=choice.relation, position=choice.position, satisfied=choice.satisfied,
                                  side=choice.side, scale=choice.scale)


def announcement(describe: Callable[[str], str], obj: str, reference: str, choice: Choice, robot: str) -> str:
    """What the robot says of a side it took: 'I will put the cup to the left of the plate, as you see it.'"""
    if not choice.side or choice.side == reference:
        return ""  # on, next to, or in front of an agent: no side to tell
    whose = "as I see it" if choice.side == robot else "as you see it"
    what = describe(obj)
    if reference == obj:
        direction = {LEFT_OF: "to the left", RIGHT_OF: "to the right", IN_FRONT_OF: "closer to you",
                     BEHIND: "away from you"}[choice.relation]
        if choice.side == robot:
            direction = {IN_FRONT_OF: "closer to me", BEHIND: "away from me"}.get(choice.relation, direction)
        degree = " a bit" if choice.scale < 1 else " a lot" if choice.scale > 1 else ""
        seen = f", {whose}" if choice.relation in (LEFT_OF, RIGHT_OF) else ""
        return f"I will move {what}{degree} {direction}{seen}."
    return f"I will put {what} {_WORDS[choice.relation]} {describe(reference)}, {whose}."


# --- the bodies the manager's world holds -----------------------------------------------
def bodies(objects: Mapping, agents: Mapping, robot: str) -> dict[str, Body]:
    """Every object's and agent's Body, by id in sorted order."""
    return {e: b for e in sorted({*objects, *agents}) if (b := body(objects, agents, robot, e)) is not None}


def body(objects: Mapping, agents: Mapping, robot: str, entity: str) -> Body | None:
    """The Body of an object or agent percept (an agent: its hand or gripper)."""
    if entity in objects:
        o = objects[entity]
        return Body(tuple(float(v) for v in o.pose[:3]), tuple(float(v) for v in o.size))
    if entity in agents:
        a = agents[entity]
        if entity == robot or a.kind == "robot":
            return Body(ROBOT_SPOT, (0.0, 0.0, 0.0), True, True)
        return Body(tuple(float(v) for v in a.pose[:3]), (0.0, 0.0, 0.0), True, False)
    return None


# Where the robot is, for placing: a spot on its forward axis in front of its base (the scene
# frame's origin), not its gripper, which is wherever its last action left it. A person is
# where their hand is.
ROBOT_SPOT: Point = (0.2, 0.0, 0.0)
