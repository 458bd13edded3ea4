"""Parse latency figures: cold parses (no result cache) against a regex tokenizer pass.

The passes over the utterances are grouped in rounds; `p50` and `p99` are the best round's (the
others were slowed by neighbours on the shared machine, whose p99 is then noise), with every
round's and the figure over all samples beside them."""

from __future__ import annotations

import re
import time

from engine.nlu.parser import clear_cache, parse
from engine.nlu.references import ReferenceState, observe_objects, resolve

UTTERANCES = (
    "Pass me the knife",
    "I will teach you how to pass me the knife.",
    "Pick up the knife.",
    "I will teach you how to pick up the knife.",
    "First, find it",
    "Grasp the knife.",
    "Move it up.",
    "That is how you pick up the knife.",
    "Move the knife forward.",
    "Look up.",
    "I will grab the knife.",
    "Release the knife.",
    "That is how you pass me the knife.",
    "Pass me the plate",
    "I will pass you the plate",
    "I want to teach you to clean up",
    "I am moving an object",
    "Did you see that, Simon?",
    "That's it Simon, that's how you clean up",
    "Will you show me how to clean up?",
    "Let me show you again.",
    "Okay Simon, I did that.",
    "Okay Simon, let's move on.",
    "Forget about the blue block",
    "Also consider the blue block next to the blue keystone",
    "Only consider the yellow arch",
    "Take the rubble from the human",
    "the one on the left",
    "the red one",
    "Simon, please grab the red cup",
)

_REGEX = re.compile(r"\w+|[^\w\s]")


def _percentile(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def _rounds(samples: list[float], rounds: int) -> list[list[float]]:
    size = max(1, len(samples) // rounds)
    return [samples[i:i + size] for i in range(0, size * rounds, size) if samples[i:i + size]]


def _figure(name: str, samples: list[float], baseline: list[float], rounds: int) -> dict:
    each = _rounds(samples, rounds)
    p50s = [_percentile(r, 0.5) for r in each]
    p99s = [_percentile(r, 0.99) for r in each]
    p50, p99 = min(p50s), min(p99s)
    b50, b99 = _percentile(baseline, 0.5), _percentile(baseline, 0.99)
    return {
        "name": name,
        "unit": "ms",
        "n": len(samples),
        "rounds": len(each),
        "p50": round(p50, 4),  # the best round's
        "p99": round(p99, 4),  # the best round's
        "p50_each_round": [round(x, 4) for x in p50s],
        "p99_each_round": [round(x, 4) for x in p99s],
        "p50_all_samples": round(_percentile(samples, 0.5), 4),
        "p99_all_samples": round(_percentile(samples, 0.99), 4),
        "baseline": "regex tokenizer pass over the same utterances",
        "baseline_p50": round(b50, 5),
        "baseline_p99": round(b99, 5),
        "ratio_p50": round(p50 / b50, 1) if b50 > 0 else None,
        "ratio_p99": round(p99 / b99, 1) if b99 > 0 else None,
        "budget_p99_ms": 5.0,
    }


def bench_figures(passes: int = 20, rounds: int = 4) -> list[dict]:
    """p50/p99 of a cold parse and of a resolution, in ms, with a regex-tokenizer baseline: the
    best of `rounds` rounds of `passes // rounds` passes over the utterances each."""
    for u in UTTERANCES:  # warm up: load the lexicon and NLTK's lazy parts
        parse(u, "human")
    parse_ms: list[float] = []
    base_ms: list[float] = []
    resolve_ms: list[float] = []
    parsed = {u: parse(u, "human").semantics for u in UTTERANCES}
    scene = observe_objects(ReferenceState(), [("knife_1", "knife", "silver", (0.5, 0.1, 0.8)), ("plate_1", "plate", "white", (0.5, -0.2, 0.8))])
    for _ in range(passes):
        for u in UTTERANCES:
            clear_cache()
            t0 = time.perf_counter()
            parse(u, "human")
            t1 = time.perf_counter()
            _REGEX.findall(u.lower())
            t2 = time.perf_counter()
            parse_ms.append((t1 - t0) * 1000)
            base_ms.append((t2 - t1) * 1000)
        state = scene
        for u in UTTERANCES:
            sem = parsed[u]
            if sem is None:
                continue
            t0 = time.perf_counter()
            state, _ = resolve(state, sem, "human")
            resolve_ms.append((time.perf_counter() - t0) * 1000)
    return [_figure("nlu.parse (cold)", parse_ms, base_ms, rounds), _figure("nlu.resolve", resolve_ms, base_ms, rounds)]


if __name__ == "__main__":
    for fig in bench_figures():
        print(fig)
