"""The robot body: a Franka Panda (collision shapes only) with PD joint drives and Pinocchio IK."""

from __future__ import annotations

import importlib.metadata
import math
from pathlib import Path

import numpy as np
import sapien

from .geometry import min_jerk

PANDA_URDF = "cmeel.prefix/share/example-robot-data/robots/panda_description/urdf/panda.urdf"
DEFAULT_HOME = (0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785)
REACH_POSTURE = (0.0, 0.4, 0.0, -1.6, 0.0, 2.0, 0.785)  # arm stretched forward, an IK seed
ARM_DOF = 7
FINGER_OPEN = 0.04  # per finger, metres
MAX_GRASP_WIDTH = 0.074  # both fingers open leave 8 cm; keep a margin
SHOULDER_HEIGHT = 0.333  # panda_joint2 above the base
ARM_STIFFNESS, ARM_DAMPING = 4000.0, 400.0
FINGER_STIFFNESS, FINGER_DAMPING, FINGER_FORCE = 1000.0, 40.0, 25.0


def panda_urdf_path() -> Path:
    """The panda.urdf shipped by the example-robot-data wheel (a data-only cmeel package)."""
    dist = importlib.metadata.distribution("example-robot-data")
    path = Path(str(dist.locate_file(PANDA_URDF)))
    if path.is_file():
        return path
    for f in dist.files or []:
        if str(f).endswith("panda_description/urdf/panda.urdf"):
            return Path(str(dist.locate_file(f)))
    raise FileNotFoundError("example-robot-data does not ship panda_description/urdf/panda.urdf")


class Panda:
    """A fixed-base Panda arm with a two-finger gripper, driven by joint position targets."""

    def __init__(
        self,
        scene: sapien.Scene,
        agent_id: str,
        base: sapien.Pose,
        home: tuple[float, ...] | None,
        material: sapien.physx.PhysxMaterial,
        solver_iterations: tuple[int, int],
    ) -> None:
        loader = scene.create_urdf_loader()
        loader.fix_root_link = True
        loader.set_material(material.static_friction, material.dynamic_friction, material.restitution)
        urdf = panda_urdf_path()
        srdf = urdf.parent.parent / "srdf" / "panda.srdf"
        builder = loader.load_file_as_articulation_builder(str(urdf), str(srdf) if srdf.is_file() else None)
        for lb in builder.link_builders:
            # Headless CPU: a render component would need a GPU device, so keep collisions only.
            lb.visual_records = []
            # The hand and link 7 are joined through the massless link 8, so SAPIEN does not treat
            # them as parent and child; their meshes overlap, so filter that pair explicitly.
            if lb.name in ("panda_link7", "panda_hand"):
                lb.collision_groups[2] |= 1 << 30
        builder.set_initial_pose(base)
        # The fingers are driven to equal targets, so the URDF mimic tendon is not needed.
        self.robot = builder.build(build_mimic_joints=False)
        self.robot.name = agent_id
        self.robot.set_solver_position_iterations(solver_iterations[0])
        self.robot.set_solver_velocity_iterations(solver_iterations[1])
        for link in self.robot.links:
            link.entity.name = f"{agent_id}/{link.name}"
            # Gravity off on the arm stands in for the real robot's gravity compensation.
            link.disable_gravity = True
        self.base = base
        self.base_inv = base.inv()
        self.joints = self.robot.active_joints
        self.limits = np.array(self.robot.qlimits, dtype=np.float64)
        self.tcp = self.robot.find_link_by_name("panda_hand_tcp")
        self.tcp_index = [l.name for l in self.robot.links].index("panda_hand_tcp")
        self.finger_names = (f"{agent_id}/panda_leftfinger", f"{agent_id}/panda_rightfinger")
        self.link_names = tuple(l.entity.name for l in self.robot.links)
        self.pin = self.robot.create_pinocchio_model()
        self.home = np.array(home if home is not None else DEFAULT_HOME, dtype=np.float64)
        for i, j in enumerate(self.joints):
            if i < ARM_DOF:
                effort = 87.0 if i < 4 else 12.0
                j.set_drive_property(ARM_STIFFNESS, ARM_DAMPING, effort * 3)
            else:
                j.set_drive_property(FINGER_STIFFNESS, FINGER_DAMPING, FINGER_FORCE)
        q0 = np.concatenate([self.home, [FINGER_OPEN, FINGER_OPEN]])
        self.robot.set_qpos(q0.astype(np.float32))
        self.arm_target = self.home.copy()
        self.finger_target = FINGER_OPEN
        self.apply_targets()

    # --- state -------------------------------------------------------------------------
    def qpos(self) -> np.ndarray:
        """All 9 joint positions (7 arm, 2 fingers)."""
        return np.array(self.robot.qpos, dtype=np.float64)

    def tcp_pose(self) -> sapien.Pose:
        """World pose of the tool centre point between the finger pads."""
        return self.tcp.entity_pose

    def finger_width(self) -> float:
        """Distance between the fingers (sum of both prismatic joints)."""
        q = self.robot.qpos
        return float(q[7] + q[8])

    def shoulder(self) -> np.ndarray:
        """World position of the shoulder (joint 2), where reach is measured from."""
        return np.array((self.base * sapien.Pose([0, 0, SHOULDER_HEIGHT])).p, dtype=np.float64)

    # --- drives --------------------------------------------------------------------------
    def apply_targets(self) -> None:
        """Send the current arm and finger targets to the joint drives."""
        for i in range(ARM_DOF):
            self.joints[i].set_drive_target(float(self.arm_target[i]))
        for j in self.joints[ARM_DOF:]:
            j.set_drive_target(float(self.finger_target))

    def hold_here(self) -> None:
        """Stop: hold the arm where it is now."""
        self.arm_target = self.qpos()[:ARM_DOF]
        self.apply_targets()

    # --- kinematics ------------------------------------------------------------------------
    def ik(self, target: sapien.Pose, seed: np.ndarray) -> np.ndarray | None:
        """Arm joints putting the TCP at a world pose, or None if unreachable within joint limits.

        Pinocchio's CLIK ignores joint limits, so several seeds are tried (the given one first,
        then the home posture turned toward the target) and angles are wrapped into the limits.
        """
        mask = [1] * ARM_DOF + [0, 0]
        local = self.base_inv * target
        turn = math.atan2(float(local.p[1]), float(local.p[0]))
        seeds = [np.array(seed[:ARM_DOF], dtype=np.float64)]
        for posture in (self.home, REACH_POSTURE):
            s = np.array(posture, dtype=np.float64)
            s[0] = turn
            seeds.append(s)
        lo, hi = self.limits[:ARM_DOF, 0], self.limits[:ARM_DOF, 1]
        for start in seeds:
            q, ok, _ = self.pin.compute_inverse_kinematics(
                self.tcp_index, local, initial_qpos=np.concatenate([start, [FINGER_OPEN, FINGER_OPEN]]),
                active_qmask=mask, max_iterations=300,
            )
            if not ok:
                continue
            q = np.array(q, dtype=np.float64)[:ARM_DOF]
            for i in range(ARM_DOF):
                for k in (0.0, -2 * math.pi, 2 * math.pi):
                    if lo[i] - 1e-4 <= q[i] + k <= hi[i] + 1e-4:
                        q[i] += k
                        break
            if np.all(q >= lo - 1e-4) and np.all(q <= hi + 1e-4):
                return np.clip(q, lo, hi)
        return None

    def plan_joint(
        self, q_to: np.ndarray, dt: float, speed: float = 1.2, q_from: np.ndarray | None = None
    ) -> list[np.ndarray]:
        """Per-step arm targets from q_from (default: the current target) to q_to, min-jerk timed."""
        q_from = (q_from if q_from is not None else self.arm_target).copy()
        span = float(np.max(np.abs(q_to - q_from)))
        n = max(int(math.ceil(max(0.4, span / speed) / dt)), 1)
        return [q_from + (q_to - q_from) * min_jerk((k + 1) / n) for k in range(n)]

    def plan_line(
        self,
        target: sapien.Pose,
        dt: float,
        speed: float = 0.15,
        start: sapien.Pose | None = None,
        q_start: np.ndarray | None = None,
    ) -> list[np.ndarray] | None:
        """Per-step arm targets moving the TCP in a straight line (fixed orientation) to target.

        start/q_start default to the current TCP pose and arm target; None if IK fails on the way.
        """
        start = start if start is not None else self.tcp_pose()
        p0, p1 = np.array(start.p, dtype=np.float64), np.array(target.p, dtype=np.float64)
        dist = float(np.linalg.norm(p1 - p0))
        k = max(int(math.ceil(dist / 0.01)), 1)
        waypoints = [(q_start if q_start is not None else self.arm_target).copy()]
        for i in range(1, k + 1):
            pose = sapien.Pose(list(p0 + (p1 - p0) * (i / k)), list(target.q))
            q = self.ik(pose, waypoints[-1])
            if q is None or float(np.max(np.abs(q - waypoints[-1]))) > 0.35:
                return None
            waypoints.append(q)
        n = max(int(math.ceil(max(0.3, dist / speed) / dt)), 1)
        out = []
        for s in range(n):
            f = min_jerk((s + 1) / n) * k
            i = min(int(f), k - 1)
            out.append(waypoints[i] + (waypoints[i + 1] - waypoints[i]) * (f - i))
        return out
