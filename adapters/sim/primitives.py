"""Primitive actions for any agent, as step generators: the world advances each one per time step.

A primitive is begun by `begin`, which validates the request at once (returning a failed
ActionResult) or returns a generator; the generator sets drive/kinematic targets, yields once per
step and finally returns its ActionResult.
"""

from __future__ import annotations

import math
from collections.abc import Generator
from typing import TYPE_CHECKING

import numpy as np
import sapien

from . import handover, observers
from .aim import UP, carry_plan, gaze_target, grasp_plan, out_of_reach, place_point, point_of, tcp_at, toward
from .geometry import box_extent_along, direction_in_world, pose_from_axes, rotation_matrix
from .hand import HAND_HALF, HumanHand
from .panda import FINGER_OPEN
from .specs import pointed_location
from .states import ActionResult
from schemas.directions import split_degree

if TYPE_CHECKING:
    from .world import World

Steps = Generator[None, None, ActionResult]

MOVE_DISTANCE = 0.15  # metres per moveObject
LOOK_TIME = 0.3  # seconds to turn the gaze
HAND_SPEED, HAND_APPROACH_SPEED = 0.35, 0.08  # m/s
SIDE_GRASP_HEIGHT = 0.04  # a hand takes objects at least this tall (a block, a cup) from the side, not from above
ARM_LINE_SPEED = 0.15  # m/s


def begin(w: "World", actor: str, primitive: str, args: list[str]) -> ActionResult | Steps:
    """Validate a request and return its step generator, or a failed result at once."""
    kind = w.agent_specs[actor].kind
    if primitive in ("graspObject", "moveObject", "releaseObject", "pointTo"):
        w.pointing.pop(actor, None)
    if primitive == "findObject":
        return _find(w, actor, args[0])
    if primitive == "look":
        return _look(w, actor, args[0])
    if primitive == "pointTo":
        return _point_robot(w, actor, args[0]) if kind == "robot" else _point_hand(w, actor, args[0])
    if primitive == "graspObject":
        return _grasp_robot(w, actor, args[0]) if kind == "robot" else _grasp_hand(w, actor, args[0])
    if primitive == "moveObject":
        return _move_robot(w, actor, *args) if kind == "robot" else _move_hand(w, actor, *args)
    if primitive == "releaseObject":
        return _release_robot(w, actor, args[0]) if kind == "robot" else _release_hand(w, actor, args[0])
    if primitive == "placeObject":
        return _place_robot(w, actor, *args) if kind == "robot" else _place_hand(w, actor, *args)
    return ActionResult(False, f"unknown primitive {primitive}")


# --- gaze ------------------------------------------------------------------------------------


def _wait(w: "World", seconds: float) -> Generator[None, None, None]:
    for _ in range(max(int(round(seconds / w.dt)), 1)):
        yield


def _find(w: "World", actor: str, obj: str) -> ActionResult | Steps:
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")

    def run() -> Steps:
        yield from _wait(w, LOOK_TIME)
        w.gaze[actor] = toward(w, actor, np.array(w.entities[obj].pose.p, dtype=np.float64))
        if observers.visible_to(w, actor, obj):
            return ActionResult(True)
        return ActionResult(False, f"I could not find the {w.spoken(obj)}.")

    return run()


def _look(w: "World", actor: str, direction: str) -> ActionResult | Steps:
    gaze = gaze_target(w, actor, direction)
    if gaze is None:
        return ActionResult(False, f"I do not know where {direction} is")

    def run() -> Steps:
        yield from _wait(w, LOOK_TIME)
        w.gaze[actor] = gaze
        return ActionResult(True)

    return run()


# --- robot -----------------------------------------------------------------------------------


def _arm(w: "World", traj: list[np.ndarray], finger_to: float | None = None) -> Generator[None, None, None]:
    """Follow per-step arm targets, optionally ramping the fingers toward finger_to meanwhile."""
    r = w.robot
    f0 = r.finger_target
    for k, q in enumerate(traj):
        r.arm_target = q
        if finger_to is not None:
            r.finger_target = f0 + (finger_to - f0) * (k + 1) / len(traj)
        r.apply_targets()
        yield


def _fingers(w: "World", to: float, seconds: float) -> Generator[None, None, None]:
    """Ramp the finger targets linearly (a gentle close, not a slam)."""
    r = w.robot
    f0 = r.finger_target
    n = max(int(round(seconds / w.dt)), 1)
    for k in range(n):
        r.finger_target = f0 + (to - f0) * (k + 1) / n
        r.apply_targets()
        yield


def _guard(w: "World", body: Steps) -> Steps:
    """Run a body; if the action is cancelled, stop the robot where it is."""
    try:
        return (yield from body)
    except GeneratorExit:
        w.robot.hold_here()
        raise


def _grasp_robot(w: "World", actor: str, obj: str) -> ActionResult | Steps:
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    if w.robot_grip is not None:
        if w.robot_grip == obj and w.robot_holding(obj):
            return ActionResult(True)  # already done: its effects hold
        if w.robot_holding(w.robot_grip):
            return ActionResult(False, f"I am already holding the {w.spoken(w.robot_grip)}")
        w.robot_grip = None
    plan = grasp_plan(w, obj)
    if isinstance(plan, str):
        return ActionResult(False, plan)
    q_pre, line = plan
    r = w.robot

    tcp = r.tcp_pose()
    safe_z = w.support_top(float(tcp.p[0]), float(tcp.p[1])) + 0.15
    lift = None
    if float(tcp.p[2]) < safe_z:  # clear the table top before a joint-space swing
        up = sapien.Pose([float(tcp.p[0]), float(tcp.p[1]), safe_z], list(tcp.q))
        lift = r.plan_line(up, w.dt, ARM_LINE_SPEED)

    def run() -> Steps:
        w.bodies[obj].wake_up()
        q_from = None
        if lift is not None:
            yield from _arm(w, lift, finger_to=FINGER_OPEN)
            q_from = lift[-1]
        yield from _arm(w, r.plan_joint(q_pre, w.dt, q_from=q_from), finger_to=FINGER_OPEN)
        yield from _arm(w, line)
        yield from _fingers(w, 0.0, 0.45)
        yield from _wait(w, 0.15)
        width = r.finger_width()
        if width > 0.003 and w.fingers_on(obj) == 2:
            w.robot_grip = obj
            return ActionResult(True)
        yield from _fingers(w, FINGER_OPEN, 0.3)
        if width <= 0.003:
            return ActionResult(False, "my gripper closed on nothing")
        return ActionResult(False, f"my gripper closed on something other than the {w.spoken(obj)}")

    return _guard(w, run())


def _held_check(w: "World", actor: str, obj: str) -> ActionResult | None:
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    holding = w.robot_holding(obj) if actor == w.robot_id else w.hands[actor].held == obj
    if not holding:
        return ActionResult(False, f"I am not holding the {w.spoken(obj)}")
    return None


def _move_vector(w: "World", actor: str, obj: str, direction: str) -> np.ndarray | ActionResult:
    """World displacement for a moveObject, shortened so the object stops on the table going down."""
    d = direction_in_world(direction, w.agent_yaw(actor))
    if d is None:
        return ActionResult(False, f"I do not know the direction {direction}")
    dist = MOVE_DISTANCE * split_degree(direction)[1]
    if d[2] < -0.5:
        pose = w.entities[obj].pose
        c = np.array(pose.p)
        bottom = c[2] - box_extent_along(pose.q, np.array(w.object_specs[obj].size) / 2, UP)
        dist = min(dist, max(bottom - w.support_top(c[0], c[1]) - 0.003, 0.0))
    return d * dist


def _handed_vectors(w: "World", actor: str, obj: str, direction: str, v: np.ndarray) -> list[np.ndarray] | ActionResult:
    """A move forward holds the object out inside the reach of the agent in front (the
    handover pose; the ways there, best first); any other move keeps its fixed offset."""
    if split_degree(direction)[0] != "forward":
        return [v]
    c = np.array(w.entities[obj].pose.p, dtype=np.float64)
    ends = handover.forward_destinations(w.spec, actor, c, c + v)
    if not ends:
        return ActionResult(False, handover.cannot_hold_out(w.spec, actor, w.spoken(obj)))
    return [end - c for end in ends]


def _arm_path(w: "World", vectors: list[np.ndarray]) -> list[np.ndarray] | None:
    """Arm targets moving the gripper by the first of `vectors` it can: in a straight line,
    else in joint space to the same pose."""
    r = w.robot
    tcp = r.tcp_pose()
    for v in vectors:
        goal = sapien.Pose(list(np.array(tcp.p) + v), list(tcp.q))
        line = r.plan_line(goal, w.dt, ARM_LINE_SPEED)
        if line is not None:
            return line
        q = r.ik(goal, r.arm_target)
        if q is not None:
            return r.plan_joint(q, w.dt)
    return None


def _moves_of_held(w: "World", actor: str, obj: str, direction: str) -> list[np.ndarray] | ActionResult:
    """The displacements a moveObject of what `actor` holds may take (best first), or why it cannot."""
    bad = _held_check(w, actor, obj)
    if bad is not None:
        return bad
    v = _move_vector(w, actor, obj, direction)
    return v if isinstance(v, ActionResult) else _handed_vectors(w, actor, obj, direction, v)


def _move_robot(w: "World", actor: str, obj: str, direction: str) -> ActionResult | Steps:
    vectors = _moves_of_held(w, actor, obj, direction)
    if isinstance(vectors, ActionResult):
        return vectors
    line = _arm_path(w, vectors)
    if line is None:
        return ActionResult(False, f"I cannot move the {w.spoken(obj)} {direction} from here")
    w.mark_reference(obj, actor)

    def run() -> Steps:
        yield from _arm(w, line)
        yield from _wait(w, 0.1)
        if not w.robot_holding(obj):
            return ActionResult(False, f"I dropped the {w.spoken(obj)}")
        return ActionResult(True)

    return _guard(w, run())


def _release_robot(w: "World", actor: str, obj: str) -> ActionResult | Steps:
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    if w.robot_grip != obj:
        return ActionResult(False, f"I am not holding the {w.spoken(obj)}")
    r = w.robot

    def run() -> Steps:
        yield from _fingers(w, FINGER_OPEN, 0.3)
        w.robot_grip = None
        w.bodies[obj].wake_up()
        tcp = r.tcp_pose()
        back = r.plan_line(sapien.Pose(list(np.array(tcp.p) + UP * 0.06), list(tcp.q)), w.dt, ARM_LINE_SPEED)
        if back is not None:
            yield from _arm(w, back)
        yield from _wait(w, 0.05)
        return ActionResult(True)

    return _guard(w, run())


PLACE_CARRY_SPEED = 0.2  # m/s, the robot carrying an object to a place
PLACE_TOLERANCE = 0.03  # metres: set down farther than this from the place, it did not stay there


def _place_robot(w: "World", actor: str, obj: str, location: str) -> ActionResult | Steps:
    """Set obj down at a place (seed 002's placement, done by the robot itself where its scene
    says `places = true`): grasp it unless held, carry it above the place, lower it onto what
    is there, let go and back off. Every refusal is decided here, before the arm moves."""
    if not w.agent_specs[actor].places:
        return ActionResult(False, "I ask a person to place objects")
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    holding = w.robot_holding(obj)
    if not holding and w.robot_grip not in (None, obj) and w.robot_holding(w.robot_grip):
        return ActionResult(False, f"I am already holding the {w.spoken(w.robot_grip)}")
    in_hand = [a for a in sorted(w.hands) if w.hands[a].held == obj]
    if in_hand:
        return ActionResult(False, f"I cannot put the {w.spoken(obj)} down while {_who(w, in_hand[0])} holding it")
    centre = place_point(w, actor, obj, location)
    if isinstance(centre, str):
        return ActionResult(False, centre)
    gripped = _gripped_pose(w, obj, holding)
    if isinstance(gripped, str):
        return ActionResult(False, gripped)
    held_at = np.array(w.entities[obj].pose.p, dtype=np.float64)
    plan = carry_plan(w, obj, centre, *gripped, held_at, PLACE_CARRY_SPEED)
    if not isinstance(plan, list):
        return ActionResult(False, plan or out_of_reach(w, location))
    grasp = ActionResult(True) if holding else _grasp_robot(w, actor, obj)
    if isinstance(grasp, ActionResult) and not grasp.ok:
        return grasp
    w.pointing.pop(actor, None)
    w.mark_reference(obj, actor)
    r = w.robot

    def run() -> Steps:
        if not isinstance(grasp, ActionResult):
            got = yield from grasp
            if not got.ok:
                return got
        held = np.array(w.entities[obj].pose.p, dtype=np.float64)
        segments = carry_plan(w, obj, centre, r.tcp_pose(), r.arm_target, held, PLACE_CARRY_SPEED)
        if not isinstance(segments, list):
            return ActionResult(False, segments or out_of_reach(w, location))
        for seg in segments:
            yield from _arm(w, seg)
        yield from _wait(w, 0.05)
        if not w.robot_holding(obj):
            return ActionResult(False, f"I dropped the {w.spoken(obj)}")
        yield from _let_go(w, obj)
        end = np.array(w.entities[obj].pose.p, dtype=np.float64)
        if float(np.linalg.norm(end[:2] - centre[:2])) > PLACE_TOLERANCE:
            return ActionResult(False, f"the {w.spoken(obj)} did not stay where I put it")
        return ActionResult(True)

    return _guard(w, run())


PLACE_RELEASE_GAP = 0.006  # metres each finger opens past the object when letting it go


def _let_go(w: "World", obj: str) -> Generator[None, None, None]:
    """Open the gripper just enough to free obj (a wide open would push a neighbour set close
    beside it), then back straight up and let it settle."""
    r = w.robot
    yield from _fingers(w, min(r.finger_width() / 2 + PLACE_RELEASE_GAP, FINGER_OPEN), 0.25)
    w.robot_grip = None
    w.bodies[obj].wake_up()
    tcp = r.tcp_pose()
    back = r.plan_line(sapien.Pose(list(np.array(tcp.p) + UP * 0.08), list(tcp.q)), w.dt, ARM_LINE_SPEED)
    if back is not None:
        yield from _arm(w, back)
    yield from _fingers(w, FINGER_OPEN, 0.1)
    yield from _wait(w, 0.15)


def _gripped_pose(w: "World", obj: str, holding: bool) -> tuple[sapien.Pose, np.ndarray] | str:
    """The TCP pose and arm joints with obj in the gripper: now if it is held, else as the
    grasp will leave them; or why it cannot be grasped."""
    r = w.robot
    if holding:
        return r.tcp_pose(), r.arm_target
    plan = grasp_plan(w, obj)
    if isinstance(plan, str):
        return plan
    q = plan[1][-1]
    return tcp_at(w, q), q


def _who(w: "World", agent: str) -> str:
    """An agent as the robot addresses it: a person as "you are", another by name."""
    return "you are" if w.agent_specs[agent].kind == "human" else f"{w.agent_specs[agent].name} is"


def _point_robot(w: "World", actor: str, location: str) -> ActionResult | Steps:
    point = point_of(w, location)
    if point is None:
        return ActionResult(False, f"I do not know where {location} is")
    r = w.robot
    s = r.shoulder()
    u = point - s
    if float(np.linalg.norm(u)) < 1e-6:
        return ActionResult(False, f"I cannot point at {location}")
    u = u / np.linalg.norm(u)
    q = None
    # The Panda's wrist limits rarely allow the gripper axis exactly along the line of sight,
    # so the pointing axis is tilted toward straight down until a solution exists.
    for blend in (0.0, 0.3, 0.6, 0.8):
        z = (1 - blend) * u + blend * np.array([0.0, 0.0, -1.0])
        z = z / np.linalg.norm(z)
        side = np.cross(z, UP)
        side = side / np.linalg.norm(side) if float(np.linalg.norm(side)) > 1e-6 else np.array([0.0, 1.0, 0.0])
        for radius in (0.55, 0.45, 0.35):
            for y in (side, -side):
                q = r.ik(pose_from_axes(s + u * radius, np.cross(y, z), y, z), r.arm_target)
                if q is not None:
                    break
            if q is not None:
                break
        if q is not None:
            break
    if q is None:
        return ActionResult(False, f"I cannot point at {location}")
    traj = r.plan_joint(q, w.dt)

    def run() -> Steps:
        w.gaze[actor] = toward(w, actor, point)
        yield from _arm(w, traj)
        yield from _wait(w, 0.1)
        w.pointing[actor] = location
        return ActionResult(True)

    return _guard(w, run())


# --- human hand --------------------------------------------------------------------------------


def _hand_path(w: "World", hand: HumanHand, poses: list[sapien.Pose], stop=None) -> Generator[None, None, bool]:
    """Drive the kinematic hand along poses; True as soon as stop() holds (checked after each step)."""
    for p in poses:
        hand.set_target(p)
        yield
        if stop is not None and stop():
            return True
    return False


def _hand_guard(hand: HumanHand, body: Steps) -> Steps:
    try:
        return (yield from body)
    except GeneratorExit:
        hand.hold_here()
        raise


def _toward_agent(w: "World", actor: str, c: np.ndarray) -> np.ndarray:
    """Horizontal unit vector from point c toward the agent's base."""
    b = np.array(w.agent_specs[actor].base[:3])
    d = b - c
    d[2] = 0.0
    n = float(np.linalg.norm(d))
    if n < 1e-6:
        yaw = w.agent_yaw(actor)
        return -np.array([math.cos(yaw), math.sin(yaw), 0.0])
    return d / n


def _face_toward(q, d: np.ndarray) -> np.ndarray:
    """The outward normal of the box's upright face that looks most along d."""
    rot = rotation_matrix(q)
    best = d
    score = -math.inf
    for i in range(3):
        a = rot[:, i].copy()
        a[2] = 0.0
        n = float(np.linalg.norm(a))
        if n < 0.5:
            continue
        for s in (a / n, -a / n):
            if float(s @ d) > score:
                best, score = s, float(s @ d)
    return best


def _grasp_hand(w: "World", actor: str, obj: str) -> ActionResult | Steps:
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    hand = w.hands[actor]
    if hand.held == obj:
        return ActionResult(True)
    if hand.held is not None:
        return ActionResult(False, f"I am already holding the {w.spoken(hand.held)}")
    pose = w.entities[obj].pose
    c = np.array(pose.p, dtype=np.float64)
    w.gaze[actor] = toward(w, actor, c)  # a person reaching for a thing looks at it
    if float(np.linalg.norm(c - np.array(w.agent_specs[actor].eye))) > w.agent_specs[actor].reach:
        return ActionResult(False, f"the {w.spoken(obj)} is out of my reach")
    half = np.array(w.object_specs[obj].size) / 2
    d = _toward_agent(w, actor, c)
    holder = w.holder_of(obj)
    support = w.support_top(c[0], c[1])
    tall = 2 * box_extent_along(pose.q, half, UP) >= SIDE_GRASP_HEIGHT
    if tall and holder is None:
        d = _face_toward(pose.q, d)  # flush on a face, so another's fingers close on the two beside it
    if (holder is not None and holder != actor) or tall:
        # Held by someone else (from above), or tall (a cup): take its near side, leaving the
        # top free for another agent's gripper.
        yaw = math.atan2(-d[1], -d[0])
        target = c + d * (box_extent_along(pose.q, half, d) + HAND_HALF[0])
        approach = -d
    else:
        yaw = w.agent_yaw(actor)
        offset = max(box_extent_along(pose.q, half, d) - HAND_HALF[0], 0.0)
        target = c + d * offset + UP * (box_extent_along(pose.q, half, UP) + HAND_HALF[2])
        approach = -UP
    pre = target - approach * 0.08
    pre[2] = max(pre[2], support + HAND_HALF[2] + 0.01)
    cur = np.array(hand.target.p, dtype=np.float64)
    lift_z = max(cur[2], pre[2])
    end = target + approach * 0.006  # a little past the surface, so contact is certain

    def run() -> Steps:
        w.bodies[obj].wake_up()
        for via, spd in (((cur[0], cur[1], lift_z), HAND_SPEED), ((pre[0], pre[1], lift_z), HAND_SPEED), (pre, HAND_SPEED)):
            yield from _hand_path(w, hand, hand.plan_line(via, yaw, w.dt, spd))
        touched = yield from _hand_path(
            w, hand, hand.plan_line(end, yaw, w.dt, HAND_APPROACH_SPEED), stop=lambda: w.touching(actor, obj)
        )
        if not touched and not w.touching(actor, obj):
            return ActionResult(False, "my hand closed on nothing")
        hand.hold_here()
        hand.grip(w.scene, obj, w.entities[obj])
        yield from _wait(w, 0.05)
        return ActionResult(True)

    return _hand_guard(hand, run())


def _move_hand(w: "World", actor: str, obj: str, direction: str) -> ActionResult | Steps:
    vectors = _moves_of_held(w, actor, obj, direction)
    if isinstance(vectors, ActionResult):
        return vectors
    v = vectors[0]
    hand = w.hands[actor]
    goal = np.array(hand.target.p, dtype=np.float64) + v
    if float(np.linalg.norm(goal - np.array(w.agent_specs[actor].eye))) > w.agent_specs[actor].reach + 0.1:
        return ActionResult(False, f"I cannot move the {w.spoken(obj)} {direction} from here")
    w.mark_reference(obj, actor)

    def run() -> Steps:
        yield from _hand_path(w, hand, hand.plan_line(goal, None, w.dt, HAND_SPEED * 0.6))
        yield from _wait(w, 0.1)
        return ActionResult(True)

    return _hand_guard(hand, run())


def _release_hand(w: "World", actor: str, obj: str) -> ActionResult | Steps:
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    hand = w.hands[actor]
    if hand.held != obj:
        return ActionResult(False, f"I am not holding the {w.spoken(obj)}")
    c = np.array(w.entities[obj].pose.p, dtype=np.float64)
    at = np.array(hand.target.p, dtype=np.float64)
    off = at - c
    off[2] = 0.0
    # back off from the face the hand holds first, then up: lifting while still on a side face
    # would drag the object along
    away = off / np.linalg.norm(off) if float(np.linalg.norm(off)) > 0.01 else _toward_agent(w, actor, c)
    back = at + away * 0.05
    up = back + UP * 0.04

    def run() -> Steps:
        hand.let_go()
        yield from _hand_path(w, hand, hand.plan_line(back, None, w.dt, HAND_SPEED))
        yield from _hand_path(w, hand, hand.plan_line(up, None, w.dt, HAND_SPEED))
        return ActionResult(True)

    return _hand_guard(hand, run())


def _point_hand(w: "World", actor: str, location: str) -> ActionResult | Steps:
    point = point_of(w, location)
    if point is None:
        return ActionResult(False, f"I do not know where {location} is")
    hand = w.hands[actor]
    eye = np.array(w.agent_specs[actor].eye)
    u = point - eye
    if float(np.linalg.norm(u)) < 1e-6:
        return ActionResult(False, f"I cannot point at {location}")
    goal = eye + u / np.linalg.norm(u) * min(0.45, float(np.linalg.norm(u)))
    goal[2] = max(goal[2], w.support_top(goal[0], goal[1]) + 0.05)
    yaw = math.atan2(u[1], u[0])

    def run() -> Steps:
        w.gaze[actor] = toward(w, actor, point)
        yield from _hand_path(w, hand, hand.plan_line(goal, yaw, w.dt, HAND_SPEED))
        w.pointing[actor] = location
        return ActionResult(True)

    return _hand_guard(hand, run())


PLACE_LIFT = 0.06  # metres above the table an object is carried at
PLACE_SPEED = 0.35  # m/s


def _place_hand(w: "World", actor: str, obj: str, location: str) -> ActionResult | Steps:
    """Carry obj (held kinematically above the hand's path) to a place on the table and set it down."""
    if obj not in w.entities:
        return ActionResult(False, f"unknown object {obj}")
    hand = w.hands[actor]
    if hand.held is not None:
        return ActionResult(False, f"I am already holding the {w.spoken(hand.held)}")
    if w.holder_of(obj) is not None:  # carried off kinematically, it would be pulled out of another's grip
        return ActionResult(False, f"the {w.spoken(obj)} is held")
    if location == "pointed":
        location = pointed_location({a: v for a, v in w.pointing.items() if a != actor}) or ""
    point = point_of(w, location) if location else None
    if point is None:
        return ActionResult(False, f"I do not know where {location or 'that'} is")
    entity, body = w.entities[obj], w.bodies[obj]
    pose = entity.pose
    q = list(pose.q)
    half = np.array(w.object_specs[obj].size) / 2
    ez = box_extent_along(pose.q, half, UP)
    start = np.array(pose.p, dtype=np.float64)
    support = w.support_top(float(point[0]), float(point[1]))
    if support == -math.inf:
        return ActionResult(False, f"there is no table at {location}")
    end = np.array([float(point[0]), float(point[1]), support + ez + 0.0005])
    lift = max(start[2], end[2]) + PLACE_LIFT
    path = [np.array([start[0], start[1], lift]), np.array([end[0], end[1], lift]), end]
    grip_offset = UP * (ez + HAND_HALF[2] + 0.002)

    def carry(a: np.ndarray, b: np.ndarray) -> Generator[None, None, None]:
        n = max(int(math.ceil(float(np.linalg.norm(b - a)) / PLACE_SPEED / w.dt)), 1)
        for k in range(n):
            p = a + (b - a) * ((k + 1) / n)
            entity.set_pose(sapien.Pose(list(p), q))
            body.set_linear_velocity([0.0, 0.0, 0.0])
            body.set_angular_velocity([0.0, 0.0, 0.0])
            hand.set_target(sapien.Pose(list(p + grip_offset), list(hand.target.q)))
            yield

    def run() -> Steps:
        body.wake_up()
        yield from _hand_path(w, hand, hand.plan_line(start + grip_offset + UP * 0.05, None, w.dt, HAND_SPEED))
        a = start
        for b in path:
            yield from carry(a, b)
            a = b
        body.wake_up()
        away = np.array(hand.target.p, dtype=np.float64) + UP * 0.08
        yield from _hand_path(w, hand, hand.plan_line(away, None, w.dt, HAND_SPEED))
        yield from _wait(w, 0.2)
        return ActionResult(True)

    return _hand_guard(hand, run())
