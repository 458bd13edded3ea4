"""The engine's cache of good names (`engine.names`) answers as the pure check does and stays bounded."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from engine.names import NameCache
from schemas import inputs

NAMES = st.sampled_from(["knife", "plate", "red", "block", "sim", "no good", "cup?", "a.b-c", "é", "x y"])


def _percepts(source: str, names: list[tuple[str, str, str]], agents: list[str]) -> inputs.Input:
    objects = tuple(inputs.ObjectPercept(i, t, c, (0.1, 0.1, 0.1), (0, 0, 0, 1, 0, 0, 0)) for i, t, c in names)
    people = tuple(inputs.AgentPercept(a, "human", "Ada", (0, 0, 0, 1, 0, 0, 0)) for a in agents)
    return inputs.Input(source=source, input_id=1, body=inputs.Percepts(objects=objects, agents=people))


@given(st.lists(st.tuples(NAMES, st.lists(st.tuples(NAMES, NAMES, NAMES), max_size=3), st.lists(NAMES, max_size=2)),
                max_size=30),
       st.integers(4, 20))
def test_the_cache_answers_as_the_pure_check_and_stays_bounded(records, limit):
    cache = NameCache(limit=limit)
    largest = 0  # one record's names are kept whole, even past the limit
    for source, objects, agents in records:
        record = _percepts(source, objects, agents)
        assert cache.first_bad_name(record) == inputs.first_bad_name(record)
        largest = max(largest, 1 + 3 * len(objects) + len(agents))
        assert len(cache) <= max(limit, largest)


def test_other_inputs_are_checked_without_the_cache():
    cache = NameCache()
    bad = inputs.Input(source="sim", input_id=1, body=inputs.AdapterLeft(adapter="no good"))
    assert cache.first_bad_name(bad) == "no good" and len(cache) == 0
