"""Every bus key teachbus uses, built here only (schemas knows nothing above it, so the engine,
the adapters and the access rules all build their keys with it).

    teachbus/<session>/in/<kind>      inputs to the engine (kind = the input's tag)
    teachbus/<session>/in/<kind>/<source>  the same, on a key that names the envelope's source
                                      (so access control can bind an identity to its sources)
    teachbus/<session>/in/_wake       wakes the engine's loop; never an input
    teachbus/<session>/out/<adapter>/<kind>  what the engine sends one adapter: its acks (`ack`)
                                      and the effects addressed to it (action, observe, cancel,
                                      say), so access control lets each identity read its own only
    teachbus/<session>/events         every journaled record
    teachbus/<session>/alive/<name>   liveliness tokens of adapters (and the engine)
    teachbus/<session>/knowledge      queryable: the engine's learned actions

A kind or a name may be a wildcard (`*`, `**`): the result is then a key expression.
"""

from __future__ import annotations

from schemas.inputs import INPUT_KINDS

PREFIX = "teachbus"
WAKE = "_wake"
ACK = "ack"


def input_key(session: str, kind: str) -> str:
    return f"{PREFIX}/{session}/in/{kind}"


def source_input_key(session: str, kind: str, source: str) -> str:
    return f"{PREFIX}/{session}/in/{kind}/{source}"


def input_keys(session: str) -> dict[str, str]:
    """Each input key of a session and the kind it carries."""
    return {input_key(session, kind): kind for kind in INPUT_KINDS}


def wake_key(session: str) -> str:
    return input_key(session, WAKE)


def out_key(session: str, adapter: str, kind: str) -> str:
    """Where the engine publishes to `adapter`: its acks and effects share the one subscription
    `out/<adapter>/*`, so an adapter gets them in the order the engine published them."""
    return f"{PREFIX}/{session}/out/{adapter}/{kind}"


def ack_key(session: str, source: str) -> str:
    return out_key(session, source, ACK)


def is_key_chunk(name: str) -> bool:
    """Whether `name` can stand as one chunk of a key (an addressee): no separator or wildcard."""
    return bool(name) and not any(c in name for c in "/*$?#")


def events_key(session: str) -> str:
    return f"{PREFIX}/{session}/events"


def alive_key(session: str, name: str) -> str:
    return f"{PREFIX}/{session}/alive/{name}"


def knowledge_key(session: str) -> str:
    return f"{PREFIX}/{session}/knowledge"
