"""Identity percepts from an RFID reader: tags within range are read, with seeded noise and dropouts."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable

import msgspec
import numpy as np


class TagRead(msgspec.Struct, frozen=True):
    """One tag read-out: which tag, the distance estimate (metres) and signal strength in (0, 1]."""

    tag: str
    distance_m: float
    strength: float


@dataclass(frozen=True)
class ReaderModel:
    """Range and noise of the reader; a tag beyond `range_m` (jittered per read) is never read."""

    range_m: float = 4.0
    range_jitter_m: float = 0.3  # standard deviation of the effective range of one read
    dropout: float = 0.08  # chance that a tag well within range is missed on one read
    edge_fraction: float = 0.8  # beyond edge_fraction * range the read probability falls to 0
    distance_noise_m: float = 0.1
    strength_noise: float = 0.05  # standard deviation of the (fading) signal strength
    strength_falloff: float = 0.5  # strength is 1 - falloff * (d / range)^2 before noise


def nominal_strength(distance_m: float, model: ReaderModel = ReaderModel()) -> float:
    """Signal strength of a tag read at `distance_m`, before fading noise (not clipped)."""
    return 1.0 - model.strength_falloff * (distance_m / model.range_m) ** 2


def strength_from_distance(distance_m: float, model: ReaderModel = ReaderModel()) -> float:
    """What the engine makes of a read whose only measurement is its distance estimate: the
    nominal strength at that distance, clipped as reads are (used for `percepts` inputs)."""
    return min(1.0, max(0.05, nominal_strength(max(0.0, distance_m), model)))


def read(
    robot_xy: tuple[float, float],
    tags: Iterable[tuple[str, tuple[float, float]]],
    rng: np.random.Generator,
    model: ReaderModel = ReaderModel(),
) -> tuple[TagRead, ...]:
    """Read the tags (tag id, position) around the robot; random draws come only from `rng`.

    Tags are visited in sorted order so the draws, and hence the reads, depend only on the seed.
    """
    out: list[TagRead] = []
    for tag, (x, y) in sorted(tags):
        d = math.hypot(x - robot_xy[0], y - robot_xy[1])
        effective = model.range_m + model.range_jitter_m * float(rng.standard_normal())
        u = float(rng.random())
        noise = model.distance_noise_m * float(rng.standard_normal())
        fading = model.strength_noise * float(rng.standard_normal())
        if d > effective:
            continue
        edge = model.edge_fraction * effective
        p = 1.0 - model.dropout
        if d > edge:
            p *= max(0.0, (effective - d) / (effective - edge))
        if u < p:
            strength = nominal_strength(d, model) + fading
            out.append(TagRead(tag=tag, distance_m=max(0.0, d + noise), strength=min(1.0, max(0.05, strength))))
    return tuple(out)


def distance_from_strength(strength: float, model: ReaderModel = ReaderModel()) -> float:
    """The range a signal strength implies (the inverse of `nominal_strength`): how a reader
    that ranges tags by their signal strength estimates their distance."""
    return model.range_m * math.sqrt(max(0.0, 1.0 - float(strength)) / model.strength_falloff)


def ranged(reads: Iterable[TagRead], model: ReaderModel = ReaderModel()) -> tuple[TagRead, ...]:
    """Reads whose distance is the one their signal strength implies, so that a consumer who gets
    only positions (a `percepts` input) recovers the strength, noise included, with
    `strength_from_distance`."""
    return tuple(TagRead(tag=r.tag, distance_m=distance_from_strength(r.strength, model), strength=r.strength) for r in reads)


def seeded_reader(seed: int, model: ReaderModel = ReaderModel()):
    """The reader of a simulated session: `read(robot_xy, tags)` with draws from a generator seeded
    with `seed`, its distances the ones the signal strengths imply (`ranged`), so the engine
    recovers the strengths from the positions of the `percepts` inputs."""
    rng = np.random.default_rng([seed, 11])
    return lambda robot_xy, tags: ranged(read(robot_xy, tags, rng, model), model)
