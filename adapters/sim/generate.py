"""Seeded handover trials: a table layout and a teaching session, with what should come of it.

`trial(seed)` places a few objects on the handover table (`layout`), anywhere both agents
reach and some only one of them does, and writes a session (`session_text`): the robot is
taught to pass one object it can reach (nesting 1-3 levels: pass, pick up, raise), then either
asked for another object (the robot gives) or told the human will pass it one (the robot
takes), each worded as the utterance corpus words it ("hand me", "give me", ...; see
`adapters.sim.phrasings`). Its `expected` outcome follows from the scene: possible, or
refused with the true reason ("the spoon is out of my reach" when the robot cannot reach what
it is asked for, "the spoon is out of your reach" when the human cannot reach what it offers).
The same seed gives the same trial, in any process.

    python -m adapters.sim.generate --out tests/sessions/generated --count 4

writes trials as `<name>.toml` (the scene) and `<name>.txt` (the session) files. No SAPIEN here.
"""

from __future__ import annotations

import argparse
import math
import random
from dataclasses import dataclass
from pathlib import Path

from . import phrasings
from .handover import reach_origin
from .scene import SceneSpec, load_scene, resolve_scene_path

# type, colour, size (full box, m): the handover scene's objects, and more blocks.
CATALOGUE = (
    ("knife", "silver", (0.20, 0.024, 0.02)),
    ("plate", "white", (0.16, 0.06, 0.02)),
    ("cup", "blue", (0.06, 0.06, 0.09)),
    ("spoon", "silver", (0.14, 0.02, 0.016)),
    ("block", "red", (0.05, 0.05, 0.05)),
    ("block", "blue", (0.05, 0.05, 0.05)),
    ("block", "green", (0.05, 0.05, 0.05)),
    ("block", "yellow", (0.05, 0.05, 0.05)),
)
X_RANGE, Y_RANGE = (0.32, 1.05), (-0.45, 0.45)  # on the table, clear of the robot's base (its arm
# cannot bend down closer than about 0.3 m)
SPACING_M = 0.14  # between object centres
SURE_M = 0.05  # a place this far inside or outside a reach, not on its edge (IK and grips vary there)
ROLES = ("robot_gives", "human_gives")



@dataclass(frozen=True)
class Placed:
    id: str
    type: str
    colour: str
    size: tuple[float, float, float]
    position: tuple[float, float, float]
    robot_reaches: bool
    human_reaches: bool

    @property
    def spoken(self) -> str:
        return f"{self.colour} {self.type}" if self.type == "block" else self.type


@dataclass(frozen=True)
class Trial:
    name: str
    seed: int
    objects: tuple[Placed, ...]
    role: str  # robot_gives | human_gives
    taught: str  # the object id the robot is taught with
    asked: str  # the object id the request is about
    depth: int  # 1-3 levels of teaching
    script: str
    possible: bool
    reason: str  # the true reason it is refused, when it is not possible

    def scene_toml(self, base: str = "handover") -> str:
        return scene_toml(self.name, self.objects, base)

    @property
    def reason_wordings(self) -> tuple[str, ...]:
        """The reason as the robot may word it: "the red block ...", or "the block ..." when no
        other block is on the table."""
        asked = next(o for o in self.objects if o.id == self.asked)
        return (self.reason, self.reason.replace(f"the {asked.spoken} ", f"the {asked.type} ", 1)) if self.reason else ()

    @property
    def receiver(self) -> str:
        return "human" if self.role == "robot_gives" else "self"

    @property
    def goal(self) -> str:
        return f"pass(self,human,{self.asked})" if self.role == "robot_gives" else f"pass(human,self,{self.asked})"


def layout(rng: random.Random, scene: SceneSpec, count: int) -> tuple[Placed, ...]:
    """`count` objects on the table, none on the edge of a reach; at least two the robot reaches."""
    robot = next(a for a in scene.agents if a.kind == "robot")
    human = next(a for a in scene.agents if a.kind == "human")
    kinds = rng.sample(CATALOGUE, count)
    for _ in range(1000):
        placed: list[Placed] = []
        for type_, colour, size in kinds:
            for _ in range(200):
                x, y = rng.uniform(*X_RANGE), rng.uniform(*Y_RANGE)
                p = (round(x, 3), round(y, 3), round(size[2] / 2, 4))
                if any(math.dist(p[:2], o.position[:2]) < SPACING_M for o in placed):
                    continue
                r, h = _reach(robot, p), _reach(human, p)
                if r is None or h is None:
                    continue
                oid = f"{colour}_block" if type_ == "block" else type_
                placed.append(Placed(oid, type_, colour, size, p, r, h))
                break
        if len(placed) == count and sum(o.robot_reaches for o in placed) >= 2:
            return tuple(sorted(placed, key=lambda o: o.id))
    raise RuntimeError("no layout found")  # not reached with the table's ranges


def _reach(agent, point) -> bool | None:
    """True inside the agent's reach, False outside it, None on its edge."""
    d = math.dist(point, tuple(reach_origin(agent)))
    if d <= agent.reach - SURE_M:
        return True
    if d >= agent.reach + SURE_M:
        return False
    return None


def trial(seed: int, base: str = "handover", count: int = 4) -> Trial:
    rng = random.Random(seed)
    scene = load_scene(base)
    objects = layout(rng, scene, count)
    by_id = {o.id: o for o in objects}
    teachable = [o.id for o in objects if o.robot_reaches]
    taught = rng.choice(teachable)
    role = rng.choice(ROLES)
    asked = rng.choice([o.id for o in objects if o.id != taught])
    depth = rng.choice((1, 2, 3))
    script = session_text(rng, by_id[taught], by_id[asked], role, depth)
    target = by_id[asked]
    possible = target.robot_reaches if role == "robot_gives" else target.human_reaches
    reason = "" if possible else f"the {target.spoken} is out of {'my' if role == 'robot_gives' else 'your'} reach"
    script += "# expected: " + ("it changes hands" if possible else f"refused: {reason}") + "\n"
    return Trial(f"trial_{seed:04d}", seed, objects, role, taught, asked, depth, script, possible, reason)


def session_text(rng: random.Random, taught: Placed, asked: Placed, role: str, depth: int) -> str:
    """The teaching of `pass` with `taught`, `depth` levels deep, then the request about `asked`,
    worded as the utterance corpus words them (`adapters.sim.phrasings`)."""
    words = phrasings.load()
    a, b = f"the {taught.spoken}", f"the {asked.spoken}"
    verb = rng.choice(words.verbs)
    levels = "1 level" if depth == 1 else f"{depth} levels"
    nested = ("pick up", "raise")[:depth - 1]
    lines = [f"# generated: teach pass ({verb}) with {taught.id} ({levels}), then {role} {asked.id}",
             "human: " + rng.choice(words.teach).format(verb=verb, what=a)]
    lines += ["human: " + rng.choice(words.teach).format(verb=v, what=a) for v in nested]
    lines.append(rng.choice(("human: First, find it", f"human: Find {a}.")))
    lines += [f"human: Grasp {a}.", "human: Move it up."]
    lines += ["human: " + rng.choice(words.end).format(verb=v, what=a) for v in reversed(nested)]
    lines.append(f"human: Move {a} forward.")
    if rng.random() < 0.5:
        lines.append("human: Look up.")
    lines += [f"human: I will grab {a}.", f"@human graspObject {taught.id}", f"human: Release {a}.",
              "human: " + rng.choice(words.end).format(verb=verb, what=a), f"@human releaseObject {taught.id}"]
    if role == "robot_gives":
        lines += ["human: " + rng.choice(words.ask).format(what=b), f"@human graspObject {asked.id}"]
    else:
        lines += ["human: " + rng.choice(words.offer).format(what=b), f"@human graspObject {asked.id}",
                  f"@human moveObject {asked.id} up", f"@human moveObject {asked.id} forward",
                  f"@human releaseObject {asked.id}"]
    return "\n".join(lines) + "\n"


def scene_toml(name: str, objects: tuple[Placed, ...], base: str = "handover") -> str:
    """The base scene's text (physics, table, agents) with these objects in place of its own."""
    text = resolve_scene_path(base).read_text()
    head = text.split("[[objects]]", 1)[0].replace(f'name = "{base}"', f'name = "{name}"', 1)
    parts = [head.rstrip() + "\n"]
    for o in objects:
        parts.append(f'\n[[objects]]\nid = "{o.id}"\ntype = "{o.type}"\ncolour = "{o.colour}"\nname = "{o.spoken}"\n'
                     f"size = [{', '.join(repr(v) for v in o.size)}]\n"
                     f"pose = [{', '.join(repr(v) for v in o.position)}]\n"
                     f"# robot reaches: {str(o.robot_reaches).lower()}, human reaches: {str(o.human_reaches).lower()}\n")
    return "".join(parts)


def write(trial_: Trial, out: Path) -> tuple[Path, Path]:
    """The trial's scene and session files in `out`."""
    out.mkdir(parents=True, exist_ok=True)
    scene, script = out / f"{trial_.name}.toml", out / f"{trial_.name}.txt"
    scene.write_text(trial_.scene_toml())
    script.write_text(trial_.script)
    return scene, script


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--count", type=int, default=4)
    parser.add_argument("--first", type=int, default=1, help="the first seed")
    args = parser.parse_args(argv)
    for seed in range(args.first, args.first + args.count):
        for path in write(trial(seed), args.out):
            print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
