"""Spatial relations grounded as uni-modal Gaussians over relational features (section 5.1):
trained from labelled examples and loaded from the packaged alphabets.

Features: Relational_Position(A, B) = p_A - p_B (x, y, z) and Relational_Distance(A, B) =
|p_A - p_B|_2. A relation model is the mean and sample covariance of one feature over
positive examples; a relation holds when the sample lies within two deviations of the
mean, i.e. its Mahalanobis distance is at most 2. The models as values and that test are
`common.relation_models` (below the engine and the views that read a journal's recorded
models), re-exported here.

Files (JSON): examples `{"version": 1, "seed": int, "examples": [{"relation", "a", "b",
"label", "split"}]}`; models `{"version": 1, "threshold": 2.0, "models": [{"name",
"feature", "mean", "cov", "n"}]}`.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterable

import msgspec
import numpy as np

from common.relation_models import (  # noqa: F401 - the models and their test, re-exported for the library's users
    BOTTOM_OF, DISTANCE, FEATURE_OF, LEFT_OF, NEXT_TO, POSITION, RELATION_NAMES, RIGHT_OF, THRESHOLD, TOP_OF,
    RelationModel, RelationModels, feature_value, holds, log_density, mahalanobis, true_relations)
from common.relation_forms import parse_relation  # noqa: F401 - the library's users take it here
from schemas.tasks import Relation  # noqa: F401 - the library's users take it here

DATA_DIR = Path(__file__).parent / "relations_data"
EXAMPLES_PATH = DATA_DIR / "examples.json"
MODELS_PATH = DATA_DIR / "models.json"


class Example(msgspec.Struct, frozen=True):
    """One labelled training example: positions of the two referents."""

    relation: str
    a: tuple[float, float, float]
    b: tuple[float, float, float]
    label: bool = True
    split: str = "train"


class ExampleSet(msgspec.Struct, frozen=True):
    examples: tuple[Example, ...]
    seed: int = 0
    version: int = 1


def fit(name: str, samples: np.ndarray) -> RelationModel:
    """Fit the Gaussian of section 5.1 (mean, unbiased covariance) to relational positions."""
    feature = FEATURE_OF[name]
    x = feature_value(feature, np.asarray(samples, float))
    mean = x.mean(axis=0)
    cov = np.atleast_2d(np.cov(x, rowvar=False, ddof=1))
    return RelationModel(
        name=name,
        feature=feature,
        mean=tuple(float(v) for v in mean),
        cov=tuple(tuple(float(v) for v in row) for row in cov),
        n=int(x.shape[0]),
    )


def load_examples(path: str | Path = EXAMPLES_PATH) -> ExampleSet:
    """Read a labelled example file."""
    return msgspec.json.decode(Path(path).read_bytes(), type=ExampleSet)


# 7.2: "left AND bottom" between two referents is "right AND top" with the referents in opposite
# order. Each direction's converse, for an alphabet whose converses are one fact (`converses=True`).
CONVERSE: dict[str, str] = {LEFT_OF: RIGHT_OF, RIGHT_OF: LEFT_OF, TOP_OF: BOTTOM_OF, BOTTOM_OF: TOP_OF}


def train_models(examples: Iterable[Example], threshold: float = THRESHOLD, converses: bool = False) -> RelationModels:
    """Fit one model per relation from the positive training examples. With `converses`, an
    example of Left_Of(A, B) is also one of Right_Of(B, A) (likewise Top_Of and Bottom_Of), so
    each direction's model is its converse's mirror image: Left_Of(A, B) holds exactly when
    Right_Of(B, A) does, as the seed's distance takes them (7.2)."""
    by_name: dict[str, list[np.ndarray]] = {}
    for ex in examples:
        if ex.label and ex.split == "train":
            by_name.setdefault(ex.relation, []).append(np.subtract(ex.a, ex.b))
            if converses and ex.relation in CONVERSE:
                by_name.setdefault(CONVERSE[ex.relation], []).append(np.subtract(ex.b, ex.a))
    fitted = {name: fit(name, np.asarray(samples)) for name, samples in by_name.items()}
    if converses:  # the same samples negated; mirrored exactly, not refitted in another order
        for name in (RIGHT_OF, BOTTOM_OF):
            if CONVERSE[name] in fitted:
                fitted[name] = _mirrored(fitted[CONVERSE[name]], name)
    return RelationModels(models=tuple(fitted[name] for name in sorted(fitted)), threshold=threshold)


def _mirrored(model: RelationModel, name: str) -> RelationModel:
    """The converse's model: the relational position negated (mean negated, covariance the same)."""
    return msgspec.structs.replace(model, name=name, mean=tuple(0.0 - v for v in model.mean))


def train(examples_path: str | Path = EXAMPLES_PATH, out_path: str | Path = MODELS_PATH,
          converses: bool = False) -> RelationModels:
    """Train the relation models from an example file and write the models file."""
    models = train_models(load_examples(examples_path).examples, converses=converses)
    text = json.dumps(msgspec.to_builtins(models), indent=1, sort_keys=True)
    Path(out_path).write_text(text + "\n")
    return models


def load_models(path: str | Path = MODELS_PATH) -> RelationModels:
    """Read a trained models file (the packaged one by default)."""
    return msgspec.json.decode(Path(path).read_bytes(), type=RelationModels)


def alphabet_names() -> tuple[str, ...]:
    """The relation alphabets shipped in relations_data/: its models files without .json."""
    return tuple(sorted(p.stem for p in DATA_DIR.glob("models*.json")))


_ALPHABETS: dict[str, RelationModels] = {}


def alphabet(name: str = "") -> RelationModels:
    """The relation alphabet named `name` (a models file of relations_data/ without .json; ""
    is models.json), read once; ValueError naming the shipped ones for any other name."""
    key = name or MODELS_PATH.stem
    if key not in _ALPHABETS:
        if key not in alphabet_names():
            raise ValueError(f"no relation alphabet {name!r} (shipped: {', '.join(alphabet_names())})")
        _ALPHABETS[key] = load_models(DATA_DIR / f"{key}.json")
    return _ALPHABETS[key]


if __name__ == "__main__":
    import sys

    args = sys.argv[1:]
    converses = "--converses" in args
    args = [a for a in args if a != "--converses"]
    trained = train(*args, converses=converses)
    print(" ".join(f"{m.name}(n={m.n})" for m in trained.models))
