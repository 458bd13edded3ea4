"""The rubble study's tables (seed 001's tables I-VI) in plain text, beside the seed's own
(`seed001_tables.toml`, a transcription): for the library run and for the run through the engine,
whose tables come from its journal's `contexts_learned`."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

from studies.rubble.scenes import GOAL

SEED_TABLES = Path(__file__).with_name("seed001_tables.toml")


def seed_tables() -> list[dict[str, Any]]:
    """Seed 001's tables I-VI (seed001_tables.toml), per context: F crit and per node
    BG, WG, T, BDF, WDF, TDF, F and weight."""
    data = tomllib.loads(SEED_TABLES.read_text())
    keys = ("BG", "WG", "T", "BDF", "WDF", "TDF", "F", "weight")
    return [{"context": tb["context"], "tables": tb["tables"], "F_crit": tb["F_crit"],
             "rows": {node: dict(zip(keys, values)) for node, values in tb["rows"].items()}}
            for tb in data["table"]]


ROMAN = ("I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII")


def _seed_columns(seed: dict[str, Any] | None, node: str, keys: tuple[str, ...], width: int = 9) -> str:
    """The seed's values of `node` (blank when the seed's table has no such node)."""
    row = (seed or {}).get("rows", {}).get(node)
    if row is None:
        return "".join(f"{'':>{width}}" for _ in keys) if seed else ""
    return "".join(f"{row[k]:>{width}.4g}" for k in keys)


def _context_table_lines(tb: dict[str, Any], seed: dict[str, Any] | None) -> tuple[list[str], list[str]]:
    """One context's ANOVA table and weight table, with the seed's columns when it has this context."""
    ours = [r["node"] for r in tb["rows"]]
    extra = [n for n in (seed or {}).get("rows", {}) if n not in ours]  # nodes only the seed's table has
    by_node = {r["node"]: r for r in tb["rows"]}
    head_seed = f"  |{'seed BG':>9}{'WG':>9}{'Cal. F':>9}" if seed else ""
    anova = [f"{'Node':<11}{'BG':>10}{'WG':>10}{'T':>10}{'BDF':>5}{'WDF':>5}{'TDF':>5}{'Cal. F':>11}{'F crit':>8}  kept{head_seed}"]
    weights = [f"{'Node':<11}{'Weight':>8}" + (f"  |{'seed':>8}" if seed else "")]
    for node in ours + extra:
        r = by_node.get(node)
        seed_anova = f"  |{_seed_columns(seed, node, ('BG', 'WG', 'F'))}" if seed else ""
        seed_weight = f"  |{_seed_columns(seed, node, ('weight',), 8)}" if seed else ""
        if r is None:
            anova.append(f"{node:<11}{'(not in our network or never active)':<69}{seed_anova}")
            weights.append(f"{node:<11}{'—':>8}{seed_weight}")
            continue
        f = r["F"] if isinstance(r["F"], str) else f"{r['F']:.4g}"
        anova.append(f"{node:<11} {r['BG']:>9.4g} {r['WG']:>9.4g} {r['T']:>9.4g}{r['BDF']:>5}{r['WDF']:>5}{r['TDF']:>5}"
                     f" {f:>10}{r['F_crit']:>8.4g}  {'yes' if r['kept'] else 'NO ':<4}{seed_anova}")
        weights.append(f"{node:<11}{r['weight']:>8.4f}{seed_weight}" + ("" if r["kept"] else "  (disconnected)"))
    return anova, weights


def context_tables(tables: list[dict[str, Any]], seed_tables: list[dict[str, Any]]) -> list[str]:
    """Plain-text tables I-VI: per context its ANOVA values, then its weights, the rubble goal's
    beside the seed's (`seed_tables`). A table is the library's dict or a `contexts_learned`
    event's `ContextTable` as builtins (its defaults left out)."""
    out: list[str] = []
    seeds = {tb["context"]: tb for tb in seed_tables}
    n = 0
    for tb in tables:
        tb = {"goal": "", "attention": None, **tb}
        title = tb["context"].upper()
        seed = seeds.get(tb["context"]) if tb["goal"] == GOAL else None
        anova, weights = _context_table_lines(tb, seed)
        beside = f"; seed: F crit {seed['F_crit']}, its table {seed['tables'][0]}" if seed else ""
        out.append(f"TABLE {ROMAN[n] if n < len(ROMAN) else n + 1}  \"{title}\" CONTEXT LEARNING VALUES  "
                   f"(goal {tb['goal']!r}, action {tb['action']!r}, samples {list(tb['samples'])}{beside})")
        out.extend(anova)
        out.append("")
        n += 1
        out.append(f"TABLE {ROMAN[n] if n < len(ROMAN) else n + 1}  \"{title}\" WEIGHT VALUES  (object of attention: {tb['attention']})")
        out.extend(weights)
        out.append("")
        n += 1
    return out
