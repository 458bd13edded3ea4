"""What a tabletop world reports it sees, so the engine's beliefs follow it: every holding,
touching and visible fact over the scene's agents and objects that holds now (`observed_facts`),
and which agents place objects themselves in this scene (places(agent): a person always, the
robot where its scene says `places = true`), so "What can you do?" is answered from beliefs.

Works on any world with `agents()`, `objects()` and `observe(predicate, args)`: the SAPIEN
world and the kinematic tabletop. No SAPIEN here.
"""

from __future__ import annotations

from schemas.terms import Predicate, pred

REPORTED = ("holding", "touching", "visible", "places")


def things(world) -> tuple[str, ...]:
    """The agents and objects a report speaks for."""
    return tuple(sorted([a.id for a in world.agents()] + [o.id for o in world.objects()]))


def observed_facts(world) -> tuple[Predicate, ...]:
    """The facts of `REPORTED` that hold now, in the order of their text; any other such fact does not hold."""
    return as_facts(observed_keys(world))


def observed_keys(world) -> tuple[tuple[str, ...], ...]:
    """The same facts as (name, *args) in the same order: cheap to compare every control period, so the
    terms are built only when what is seen changed (`as_facts`)."""
    agents = [a.id for a in world.agents()]
    objects = [o.id for o in world.objects()]
    out = []
    for agent in agents:
        for obj in objects:
            for predicate in ("holding", "touching", "visible"):
                if world.observe(predicate, [agent, obj]):
                    out.append((predicate, agent, obj))
    out.extend(("visible", obj) for obj in objects if world.observe("visible", [obj]))
    out.extend(("places", agent) for agent in agents if world.observe("places", [agent]))
    return tuple(sorted(out, key=_text))


def as_facts(keys: tuple[tuple[str, ...], ...]) -> tuple[Predicate, ...]:
    return tuple(pred(*key) for key in keys)


def _text(key: tuple[str, ...]) -> str:
    """A key's fact as its predicate prints: holding(self,cup)."""
    return f"{key[0]}({','.join(key[1:])})"
