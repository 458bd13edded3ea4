"""Runs of percepts are folded as one run (`RUN_FOLDS`): that must equal folding each in turn."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from engine import subsystems
from engine.settings import Settings
from schemas import inputs
from tests.core.sessions import OBJECTS, SIM_CAPABILITIES, sessions

REGISTRY = subsystems.build(Settings())
TAGGED = (  # identity tags of the seed-001 network, seen by the RFID reader
    inputs.ObjectPercept("E200-0001", "person", "none", (0.3, 0.3, 1.7), (1.0, 0.5, 0.0, 1, 0, 0, 0)),
    inputs.ObjectPercept("E200-0101", "stone", "grey", (0.2, 0.2, 0.2), (2.0, -0.5, 0.0, 1, 0, 0, 0)),
)
AGENTS = SIM_CAPABILITIES.agents

_percepts = st.tuples(
    st.sampled_from(["sim", "rfid", "sim_rubble", "camera"]),
    st.lists(st.sampled_from(OBJECTS + TAGGED), max_size=3, unique=True),
    st.lists(st.sampled_from(AGENTS), max_size=2, unique=True),
    st.integers(0, 3),  # how far the id jumps: 0 repeats the last id, 1 is the next, more skips
)


@st.composite
def percept_heavy_streams(draw) -> list[tuple[int, int, inputs.Input]]:
    """Sessions with long runs of percepts from several sources, gaps and repeats in the ids,
    and runs from one source whose ids follow one another."""
    records = list(draw(sessions(max_size=12)))
    ids = {r.source: r.input_id for r in records}
    time_ns = records[-1].time_ns
    for _ in range(draw(st.integers(1, 4))):
        run = draw(st.lists(_percepts, min_size=1, max_size=30))
        if draw(st.booleans()):  # the usual stream: one source, its ids one after another
            run = [(run[0][0], objects, agents, 1) for _, objects, agents, _ in run]
        for source, objects, agents, jump in run:
            ids[source] = max(1, ids.get(source, 0) + jump)
            time_ns = max(0, time_ns + draw(st.integers(-1, 2)) * 10_000_000)
            records.append(inputs.Input(source=source, input_id=ids[source], time_ns=time_ns,
                                        body=inputs.Percepts(objects=tuple(objects), agents=tuple(agents))))
        records.append(inputs.Input(source="sim", input_id=ids.setdefault("sim", 0) + 1, time_ns=time_ns, body=inputs.Tick()))
        ids["sim"] += 1
    return [(seq, r.time_ns, r) for seq, r in enumerate(records, start=1)]


def one_by_one(entries):
    state = REGISTRY.initial()
    for seq, time_ns, record in entries:
        state = REGISTRY.evolve(state, seq, time_ns, record)
    return state


def test_percepts_are_folded_as_runs_by_the_projections_of_outside_facts():
    assert [name for name, _ in REGISTRY.run_folds[inputs.Percepts]] == ["intake", "world"]  # inputs fold only into intake and world


@given(percept_heavy_streams())
def test_folding_runs_of_percepts_equals_folding_each_in_turn(entries):
    assert REGISTRY.snapshot(REGISTRY.fold(REGISTRY.initial(), entries)) == REGISTRY.snapshot(one_by_one(entries))


@given(percept_heavy_streams(), st.data())
def test_a_run_split_anywhere_folds_to_the_same_state(entries, data):
    cut = data.draw(st.integers(0, len(entries)))
    head = REGISTRY.fold(REGISTRY.initial(), entries[:cut])
    assert REGISTRY.snapshot(head) == REGISTRY.snapshot(one_by_one(entries[:cut]))  # a state anyone may read
    assert REGISTRY.snapshot(REGISTRY.fold(head, entries[cut:])) == REGISTRY.snapshot(one_by_one(entries))


def test_percepts_and_the_ticks_between_them_are_one_run():
    assert [name for name, _ in REGISTRY.run_folds[inputs.Tick]] == ["intake"]


def _noted(kind: str):
    """A fold that notes each record it gets, and the same as a run fold."""
    def fold(value, seq, time_ns, record):
        return value + ((kind, seq),)

    def run_fold(value, run):
        return value + tuple((kind, seq) for seq, _, _ in run)

    return fold, run_fold


def _two_run_folds_registry():
    """One subsystem with a run fold of its own for each of two types, one that folds only one of
    them, and a type no run fold takes (which ends a run)."""
    from engine.fold import Registry, Subsystem

    p, p_run = _noted("p")
    t, t_run = _noted("t")
    u, _ = _noted("u")
    both = Subsystem("both", tuple, folds={inputs.Percepts: p, inputs.Tick: t, inputs.Utterance: u},
                     run_folds={inputs.Percepts: p_run, inputs.Tick: t_run})
    only = Subsystem("only", tuple, folds={inputs.Percepts: p}, run_folds={inputs.Percepts: p_run})
    return Registry([both, only])


@given(st.lists(st.sampled_from([inputs.Percepts(), inputs.Tick(), inputs.Utterance(speaker="human", text="hi")]),
                max_size=40))
def test_a_run_of_several_types_gives_each_subsystem_its_records_in_order(bodies):
    registry = _two_run_folds_registry()
    entries = [(seq, 0, inputs.Input(source="sim", input_id=seq, body=b)) for seq, b in enumerate(bodies, start=1)]
    state = registry.initial()
    for seq, time_ns, record in entries:
        state = registry.evolve(state, seq, time_ns, record)
    folded = registry.fold(registry.initial(), entries)
    assert (folded["both"], folded["only"]) == (state["both"], state["only"])
