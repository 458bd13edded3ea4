"""The human body: a kinematic free-moving hand whose grip is a stiff drive made at grasp time."""

from __future__ import annotations

import math

import numpy as np
import sapien

from .geometry import min_jerk, yaw_of, yaw_quat

HAND_HALF = (0.015, 0.045, 0.02)  # along the hand's forward, lateral and vertical axes
GRIP_STIFFNESS, GRIP_DAMPING = 1.0e4, 200.0  # acceleration mode: independent of the object's mass
GRIP_ROT_STIFFNESS, GRIP_ROT_DAMPING = 1.0e4, 200.0


class HumanHand:
    """A kinematically driven box hand; it holds an object through a drive constraint."""

    def __init__(self, scene: sapien.Scene, agent_id: str, position, yaw: float) -> None:
        b = scene.create_actor_builder()
        b.add_box_collision(half_size=list(HAND_HALF))
        b.set_initial_pose(sapien.Pose(list(position), yaw_quat(yaw)))
        self.entity = b.build_kinematic(name=f"{agent_id}/hand")
        self.body = self.entity.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
        self.name = self.entity.name
        self.target = sapien.Pose(list(position), yaw_quat(yaw))
        self.held: str | None = None
        self._drive: sapien.physx.PhysxDriveComponent | None = None
        self._held_entity: sapien.Entity | None = None

    def pose(self) -> sapien.Pose:
        """Current world pose of the hand."""
        return self.entity.pose

    def set_target(self, pose: sapien.Pose) -> None:
        """Kinematic target for the next step."""
        self.target = pose
        self.body.set_kinematic_target(pose)

    def hold_here(self) -> None:
        """Stop where the hand is."""
        self.set_target(self.pose())

    def plan_line(self, to, yaw: float | None, dt: float, speed: float) -> list[sapien.Pose]:
        """Per-step poses from the current target to a point, turning to yaw on the way."""
        p0 = np.array(self.target.p, dtype=np.float64)
        p1 = np.array(to, dtype=np.float64)
        y0 = yaw_of(self.target.q)
        y1 = y0 if yaw is None else yaw
        dy = math.atan2(math.sin(y1 - y0), math.cos(y1 - y0))
        dist = float(np.linalg.norm(p1 - p0))
        n = max(int(math.ceil(max(0.2, dist / speed, abs(dy) / 2.0) / dt)), 1)
        out = []
        for k in range(n):
            s = min_jerk((k + 1) / n)
            out.append(sapien.Pose(list(p0 + (p1 - p0) * s), yaw_quat(y0 + dy * s)))
        return out

    def grip(self, scene: sapien.Scene, obj_id: str, obj: sapien.Entity) -> None:
        """Hold obj where it is relative to the hand (a stiff 6-DoF drive to the hand)."""
        rel = self.pose().inv() * obj.pose
        drive = scene.create_drive(self.entity, rel, obj, sapien.Pose())
        for set_axis in (drive.set_drive_property_x, drive.set_drive_property_y, drive.set_drive_property_z):
            set_axis(GRIP_STIFFNESS, GRIP_DAMPING, mode="acceleration")
        drive.set_drive_property_slerp(GRIP_ROT_STIFFNESS, GRIP_ROT_DAMPING, mode="acceleration")
        self._drive, self._held_entity, self.held = drive, obj, obj_id

    def let_go(self) -> None:
        """Remove the grip constraint, if any."""
        if self._drive is not None and self._held_entity is not None:
            self._held_entity.remove_component(self._drive)
            body = self._held_entity.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
            if body is not None:
                body.wake_up()
        self._drive, self._held_entity, self.held = None, None, None
