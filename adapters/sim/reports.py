"""What a tabletop world reports it sees, so the engine's beliefs follow it: every holding,
touching and visible fact over the scene's agents and objects that holds now (`observed_facts`),
and which agents place objects themselves in this scene (places(agent): a person always, the
robot where its scene says `places = true`), so "What can you do?" is answered from beliefs.

Works on any world with `agents()`, `objects()` and `observe(predicate, args)`: the SAPIEN
world and the kinematic tabletop. No SAPIEN here.
"""

from __future__ import annotations

REPORTED = ("holding", "touching", "visible", "places")


def things(world) -> tuple[str, ...]:
    """The agents and objects a report speaks for."""
    return tuple(sorted([a.id for a in world.agents()] + [o.id for o in world.objects()]))


def observed_facts(world) -> tuple[str, ...]:
    """The facts of `REPORTED` that hold now, sorted; any other such fact does not hold."""
    agents = [a.id for a in world.agents()]
    objects = [o.id for o in world.objects()]
    out = []
    for agent in agents:
        for obj in objects:
            for predicate in ("holding", "touching", "visible"):
                if world.observe(predicate, [agent, obj]):
                    out.append(f"{predicate}({agent},{obj})")
    out.extend(f"visible({obj})" for obj in objects if world.observe("visible", [obj]))
    out.extend(f"places({agent})" for agent in agents if world.observe("places", [agent]))
    return tuple(sorted(out))
