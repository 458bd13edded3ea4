"""SAPIEN simulation world (headless CPU physics) for teachbus: scenes, bodies, primitives, observers.

The engine never imports this package; a bus adapter wraps `World`.
"""

from .scene import SceneError, SceneSpec, load_scene
from .states import ActionResult, AgentState, Capabilities, ObjectState, ObserverSpec, PrimitiveSpec
from .world import World

__all__ = [
    "ActionResult",
    "AgentState",
    "Capabilities",
    "ObjectState",
    "ObserverSpec",
    "PrimitiveSpec",
    "SceneError",
    "SceneSpec",
    "World",
    "load_scene",
]
