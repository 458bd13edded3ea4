"""A bounded cache of the names already found good, in front of `schemas.inputs.first_bad_name`.

A stream of percepts names the same objects, types and colours again and again; checking each
against `inputs.NAME_PATTERN` every time cost more than the rest of the check. The engine keeps
the names it found good here and checks a percepts input against them first.

Bounded: when it holds `LIMIT` names it is emptied and fills again (a plain set, not an LRU: a
hit costs one set lookup and nothing else, and a robot's scene names far fewer than 4,096
things, so only a sender inventing new names every time empties it, which costs it a re-check).
One cache per engine; it changes no answer, only how fast it comes.
"""

from __future__ import annotations

from schemas import inputs

LIMIT = 4096  # names kept at most


class NameCache:
    def __init__(self, limit: int = LIMIT) -> None:
        self.limit = limit
        self._good: set[str] = set()

    def __len__(self) -> int:
        return len(self._good)

    def first_bad_name(self, record: inputs.Input) -> str | None:
        """`inputs.first_bad_name(record)`, answered from the cache for a percepts input whose
        names were all found good before."""
        body = record.body
        if type(body) is not inputs.Percepts:
            return inputs.first_bad_name(record)  # rare next to percepts: not worth caching
        # the names `inputs.first_bad_name` checks in a percepts input: the source, each
        # object's id, type and colour, each agent's id (`_learn` keeps the same)
        good = self._good
        if record.source in good:
            for o in body.objects:
                if o.id not in good or o.type not in good or o.colour not in good:
                    break
            else:
                for a in body.agents:
                    if a.id not in good:
                        break
                else:
                    return None
        bad = inputs.first_bad_name(record)
        if bad is None:
            self._learn(record.source, body)
        return bad

    def _learn(self, source: str, body: inputs.Percepts) -> None:
        good = self._good
        if len(good) + 1 + 3 * len(body.objects) + len(body.agents) > self.limit:
            good.clear()
        good.add(source)
        for o in body.objects:
            good.add(o.id)
            good.add(o.type)
            good.add(o.colour)
        for a in body.agents:
            good.add(a.id)
