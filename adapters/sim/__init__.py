"""SAPIEN simulation world (headless CPU physics) for teachbus: scenes, bodies, primitives, observers.

The engine never imports this package; a bus adapter wraps `World`. Scenes (`scene`), states
and the primitive and observer specs (`specs`) do not need SAPIEN, and the kinematic tabletop
uses them: `World` (which loads SAPIEN) is imported only when first asked for.
"""

from .scene import SceneError, SceneSpec, load_scene
from .states import ActionResult, AgentState, Capabilities, ObjectState, ObserverSpec, PrimitiveSpec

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


def __getattr__(name: str):
    if name == "World":
        from .world import World

        return World
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
