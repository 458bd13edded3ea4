"""Generated input sequences for property tests of the whole engine."""

from __future__ import annotations

from hypothesis import strategies as st

from common.term_syntax import parse_term
from schemas import inputs

UTTERANCES = [
    "Pass me the knife", "I will teach you how to pass me the knife.", "Pick up the knife.",
    "I will teach you how to pick up the knife.", "First, find it", "Grasp the knife.", "Move it up.",
    "That is how you pick up the knife.", "Move the knife forward.", "Look up.", "I will grab the knife.",
    "Release the knife.", "That is how you pass me the knife.", "Pass me the plate", "Grasp the cup",
    "blorp the zig", "Find the plate", "", "the one on the left",
]


def _terms(*texts: str) -> tuple:
    return tuple(map(parse_term, texts))


SIM_CAPABILITIES = inputs.Capabilities(
    adapter="sim",
    primitives=(
        inputs.PrimitiveSpec("findObject", ("?actor", "?object"), (), _terms("visible(?object)")),
        inputs.PrimitiveSpec("graspObject", ("?actor", "?object"), (), _terms("touching(?actor,?object)", "holding(?actor,?object)")),
        inputs.PrimitiveSpec("moveObject", ("?actor", "?object", "?direction"), _terms("holding(?actor,?object)"), _terms("moved(?actor,?object,?direction)")),
        inputs.PrimitiveSpec("releaseObject", ("?actor", "?object"), (), _terms("not(holding(?actor,?object))")),
        inputs.PrimitiveSpec("look", ("?actor", "?direction")),
    ),
    observers=tuple(inputs.ObserverSpec(p) for p in _terms("touching(?x,?y)", "holding(?x,?y)", "moved(?a,?o,?d)", "visible(?x)")),
    agents=(inputs.AgentPercept("self", "robot", "Simon", (0, 0, 0.5, 1, 0, 0, 0)),
            inputs.AgentPercept("human", "human", "Ada", (1, 0, 0.3, 1, 0, 0, 0))),
)

OBJECTS = (
    inputs.ObjectPercept("knife", "knife", "silver", (0.2, 0.02, 0.02), (0.4, 0.2, 0.01, 1, 0, 0, 0)),
    inputs.ObjectPercept("plate", "plate", "white", (0.16, 0.06, 0.02), (0.45, -0.1, 0.01, 1, 0, 0, 0)),
    inputs.ObjectPercept("cup", "cup", "blue", (0.06, 0.06, 0.09), (0.6, 0.05, 0.045, 1, 0, 0, 0)),
)

THINGS = ("self", "human", "knife", "plate", "cup")
FACTS = ("holding(self,knife)", "holding(human,cup)", "touching(self,plate)", "visible(knife)", "visible(cup)")
OBSERVED = st.lists(st.sampled_from(FACTS), max_size=4, unique=True).map(
    lambda facts: ("sim", inputs.Observed(predicates=("holding", "touching", "visible"), things=THINGS, facts=tuple(_terms(*facts)))))

_bodies = st.one_of(
    OBSERVED,
    st.sampled_from(UTTERANCES).map(lambda t: ("teacher", inputs.Utterance(speaker="human", text=t))),
    st.tuples(st.integers(1, 12), st.booleans()).map(lambda a: ("sim", inputs.ActionResult(request_id=a[0], ok=a[1], reason="" if a[1] else "it slipped"))),
    st.tuples(st.integers(1, 12), st.booleans()).map(lambda a: ("sim", inputs.ObservationResult(request_id=a[0], holds=a[1]))),
    st.just(("sim", inputs.Tick())),
    st.lists(st.sampled_from(OBJECTS), max_size=3, unique=True).map(lambda objs: ("sim", inputs.Percepts(objects=tuple(objs)))),
    st.just(("sim", SIM_CAPABILITIES)),
    st.just(("engine", inputs.AdapterLeft(adapter="sim"))),
)


@st.composite
def sessions(draw, max_size: int = 40) -> list[inputs.Input]:
    """A plausible stream of inputs: capabilities first, ids rising per source, time rising with the simulation's."""
    bodies = [("sim", SIM_CAPABILITIES), ("sim", inputs.Percepts(objects=OBJECTS))]
    bodies += draw(st.lists(_bodies, max_size=max_size))
    ids: dict[str, int] = {}
    out = []
    time_ns = 0
    for source, body in bodies:
        ids[source] = ids.get(source, 0) + 1
        if source == "sim":  # the clock's source: the others say the world's time as they speak
            time_ns += draw(st.integers(0, 3)) * 500_000_000
        out.append(inputs.Input(source=source, input_id=ids[source], body=body, time_ns=time_ns))
        if isinstance(body, inputs.AdapterLeft):
            ids.pop("sim", None)  # a restarted adapter numbers from 1 again
    return out
