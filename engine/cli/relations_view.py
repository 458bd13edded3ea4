"""The spatial relations that hold between the objects, for `teachbus state` and the console's
`:state`: seed 002's relations (Left_Of, Right_Of, Top_Of, Bottom_Of, Next_To; its Gaussian
models, `common.relation_models`) and stacking (On: one object resting on another, from
the percepts' poses and sizes).

A view must not change when a data file does after the journal was written, so the models are
the journal's own: every journal records the models its session decided with, in its metadata
(`METADATA_KEY`, written by `engine.cli.explain.provenance`). A journal from before that has
none: then today's packaged models are used, and the view says so (`models_origin`); only then,
and to record a new session's, does it read the task learner's library (`engine.transparency.relations`,
which ships the models file)."""

from __future__ import annotations

import hashlib
from typing import Mapping

ON = "On"
METADATA_KEY = "relation_models"
ON_GAP_M = 0.02  # how far a's bottom may be from b's top for a to rest on b
# seed 002's frame: Top_Of is farther from the teacher (the top of a ceiling camera's picture)
WORDS = {"Left_Of": "left of", "Right_Of": "right of", "Top_Of": "behind", "Bottom_Of": "in front of",
         "Next_To": "next to", ON: "on"}
SYMMETRIC = {"Next_To"}


def recorded_models() -> str:
    """The packaged models as the compact JSON a journal's metadata keeps."""
    import msgspec

    from engine.transparency import relations

    return msgspec.json.encode(relations.load_models()).decode()


def models_of(metadata: Mapping[str, str]):
    """(models, where they come from): the journal's own, or today's file when it has none."""
    import msgspec

    from common.relation_models import RelationModels

    text = metadata.get(METADATA_KEY)
    if text:
        try:
            models = msgspec.json.decode(text, type=RelationModels)
            return models, f"the relation models recorded in the journal ({_digest(text)})"
        except msgspec.DecodeError:
            pass  # named below: today's are used
    from engine.transparency.relations import MODELS_PATH

    today = recorded_models()
    return msgspec.json.decode(today, type=RelationModels), (
        f"today's relation models ({MODELS_PATH.name}, {_digest(today)}): the journal records none")


def _digest(text: str) -> str:
    return "sha256:" + hashlib.sha256(text.encode()).hexdigest()[:12]


def holding_between(world, models) -> list[dict]:
    """Every relation that holds between two objects of `world` (an `engine.world.World`):
    {relation, a, b, words}, sorted; a symmetric one once per pair."""
    from common.relation_models import true_relations

    objects = world.objects
    positions = {oid: tuple(float(v) for v in o.pose[:3]) for oid, o in sorted(objects.items())}
    found = [(r.name, r.a, r.b) for r in true_relations(models, positions)
             if not (r.name in SYMMETRIC and r.a > r.b)]
    found += [(ON, a, b) for a, b in stacked(objects)]
    return [{"relation": name, "a": a, "b": b, "words": f"the {_spoken(a)} is {WORDS.get(name, name)} the {_spoken(b)}"}
            for name, a, b in sorted(found, key=lambda r: (r[0] != ON, r))]


def stacked(objects) -> list[tuple[str, str]]:
    """(a, b) for every object a resting on b: a's bottom at b's top, its centre over b."""
    out = []
    for a, oa in sorted(objects.items()):
        for b, ob in sorted(objects.items()):
            if a == b:
                continue
            gap = (oa.pose[2] - oa.size[2] / 2) - (ob.pose[2] + ob.size[2] / 2)
            over = abs(oa.pose[0] - ob.pose[0]) <= ob.size[0] / 2 and abs(oa.pose[1] - ob.pose[1]) <= ob.size[1] / 2
            if over and -ON_GAP_M <= gap <= ON_GAP_M:
                out.append((a, b))
    return out


def _spoken(oid: str) -> str:
    return oid.replace("_", " ")


def view(world, metadata: Mapping[str, str]) -> dict:
    """{"models": where the models come from, "holding": `holding_between`}."""
    models, origin = models_of(metadata)
    return {"models": origin, "holding": holding_between(world, models)}


def live_view(world) -> dict:
    """`view` for a session under way (the console): the models its engine decides with."""
    import msgspec

    from common.relation_models import RelationModels

    today = recorded_models()
    models = msgspec.json.decode(today, type=RelationModels)
    return {"models": f"the relation models this session decides with ({_digest(today)})",
            "holding": holding_between(world, models)}


def lines(shown: dict) -> list[str]:
    """`view` as text: a heading naming the models, then one relation a line."""
    out = [f"relations (by {shown['models']}; On from the objects' poses and sizes):"]
    out += [f"  {r['words']}  ({r['relation']}({r['a']},{r['b']}))" for r in shown["holding"]] or ["  none"]
    return out
