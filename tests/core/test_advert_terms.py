"""An adapter's capability advert carries its conditions as terms (schema 9, issue 26.3): the engine
takes an advert of terms and uses them as they came; an advert whose terms hold a name that could
stand in no term, nest too deep, or arrive as version 8's text is refused with a reason, and the
engine goes on taking inputs."""

from __future__ import annotations

import msgspec
from hypothesis import given
from hypothesis import strategies as st

from engine import fold, intake, world
from engine.core import Engine, input_key
from engine.journal import MemoryJournal
from engine.settings import Settings
from schemas import codec, events, inputs
from schemas.terms import Constant, Predicate, Variable

SETTINGS = Settings()
HOLDING = Predicate("holding", (Variable("?actor"), Variable("?object")))


def _engine() -> Engine:
    return Engine(fold.Registry([intake.SUBSYSTEM, world.SUBSYSTEM]), MemoryJournal(), SETTINGS)


def _advert(input_id: int, pre=(HOLDING,), observed=HOLDING) -> bytes:
    body = inputs.Capabilities(adapter="sim", primitives=(inputs.PrimitiveSpec("releaseObject", ("?actor", "?object"), pre),),
                               observers=(inputs.ObserverSpec(observed),))
    return codec.encode(inputs.Input(source="sim", input_id=input_id, body=body))


def _refusal(engine: Engine, payload: bytes) -> str:
    """Why the engine refused an advert: the journaled rejection's reason (an input that does not
    decode names no source to acknowledge), else the ack's."""
    outcome = engine.accept(input_key(SETTINGS.session, "capabilities"), payload)
    assert outcome.ack is None or not outcome.ack.accepted
    rejected = [e.record for e in outcome.entries if isinstance(e.record, events.InputRejected)]
    return rejected[0].reason if rejected else outcome.ack.reason


def _nested(depth: int) -> Predicate:
    term = Predicate("holding", (Variable("?actor"), Variable("?object")))
    for _ in range(depth - 1):
        term = Predicate("not", (term,))
    return term


def test_an_advert_of_terms_is_taken_and_its_conditions_are_the_terms_sent():
    engine = _engine()
    assert engine.accept(input_key(SETTINGS.session, "capabilities"), _advert(1)).ack.accepted
    adapter, spec = world.primitive(engine.state.world, "releaseObject")
    assert adapter == "sim" and spec.preconditions == (HOLDING,)
    assert world.observer(engine.state.world, "holding", 2) == "sim"
    joined = [e.record for e in engine.journal.entries if isinstance(e.record, events.AdapterJoined)]
    assert joined[0].observers == (HOLDING,)


@given(bad=st.sampled_from(["no good", "hold(ing", "é", "a,b", ""]), where=st.sampled_from(["predicate", "argument"]))
def test_a_term_with_a_name_no_term_can_hold_is_refused_and_the_engine_goes_on(bad, where):
    engine = _engine()
    term = Predicate(bad, (Variable("?actor"),)) if where == "predicate" else Predicate("holding", (Constant(bad),))
    reason = _refusal(engine, _advert(1, pre=(term,)))
    assert "has characters other than letters, digits" in reason
    assert engine.accept(input_key(SETTINGS.session, "capabilities"), _advert(2)).ack.accepted


def test_a_term_nested_deeper_than_the_bound_is_refused_saying_so():
    engine = _engine()
    assert engine.accept(input_key(SETTINGS.session, "capabilities"), _advert(1, observed=_nested(inputs.TERM_DEPTH))).ack.accepted
    reason = _refusal(engine, _advert(2, observed=_nested(inputs.TERM_DEPTH + 1)))
    assert f"nested more than {inputs.TERM_DEPTH} deep" in reason


def test_an_advert_with_version_8s_text_is_refused_as_an_invalid_input():
    engine = _engine()
    raw = msgspec.to_builtins(inputs.Input(source="sim", input_id=1, body=inputs.Capabilities(adapter="sim")))
    raw["body"]["observers"] = [{"predicate": "touching(?x,?y)"}]
    reason = _refusal(engine, msgspec.json.encode(raw))
    assert reason.startswith("invalid capabilities input") and "body.observers[0].predicate" in reason
    assert engine.accept(input_key(SETTINGS.session, "capabilities"), _advert(1)).ack.accepted
