"""The dialogue's memory, folded from the journal's events: what was said to the robot (so an
answer can quote the utterance a goal was asked for in), what the robot asked the world to do
(the provenance "why did you grasp the knife?" is answered from), and what a person told it
that it could not see for itself (claims taken as beliefs), the rules a person set ("don't use
the cup") and whose things are ("the blue cup is mine").

Bounded: the newest KEPT of what was heard, done and told; rules and owners are never dropped
(a rule lasts until it is lifted, an owner until another is told), and the journal keeps every one."""

from __future__ import annotations

import msgspec

from schemas import events

KEPT = 128


class Done(msgspec.Struct, frozen=True):
    """A primitive the robot asked the world for, under which goal."""

    goal_id: int
    actor: str
    name: str
    args: tuple[str, ...]
    time_ns: int = 0  # when it was asked for (simulated time: "when did you grasp the knife?")


class Memory(msgspec.Struct, frozen=True):
    heard: tuple[tuple[int, str, str], ...] = ()  # (seq of the utterance's input, speaker, text)
    done: tuple[Done, ...] = ()
    told: tuple[events.ClaimJudged, ...] = ()  # claims taken as beliefs (not checked against the world)
    rules: tuple[tuple[int, events.RuleKept], ...] = ()  # (seq of the rule_kept, the rule), oldest first
    owners: tuple[tuple[str, str], ...] = ()  # (object id, owner), by object id


def initial() -> Memory:
    return Memory()


def _heard(memory: Memory, seq: int, time_ns: int, event: events.UtteranceParsed) -> Memory:
    return msgspec.structs.replace(memory, heard=(memory.heard + ((event.cause, event.speaker, event.text),))[-KEPT:])


def _requested(memory: Memory, seq: int, time_ns: int, event: events.ActionRequested) -> Memory:
    done = Done(event.goal_id, event.actor, event.name, tuple(event.args), time_ns)
    return msgspec.structs.replace(memory, done=(memory.done + (done,))[-KEPT:])


def _judged(memory: Memory, seq: int, time_ns: int, event: events.ClaimJudged) -> Memory:
    if event.judged != "believed":
        return memory
    kept = tuple(c for c in memory.told if c.claim != event.claim)
    return msgspec.structs.replace(memory, told=(kept + (event,))[-KEPT:])


def _rule_kept(memory: Memory, seq: int, time_ns: int, event: events.RuleKept) -> Memory:
    return msgspec.structs.replace(memory, rules=memory.rules + ((seq, event),))


def _rule_lifted(memory: Memory, seq: int, time_ns: int, event: events.RuleLifted) -> Memory:
    return msgspec.structs.replace(memory, rules=tuple(r for r in memory.rules if r[0] != event.rule))


def _owner_told(memory: Memory, seq: int, time_ns: int, event: events.OwnerTold) -> Memory:
    owners = dict(memory.owners)
    owners.update((oid, event.owner) for oid in event.objects)
    return msgspec.structs.replace(memory, owners=tuple(sorted(owners.items())))


FOLDS = {events.UtteranceParsed: _heard, events.ActionRequested: _requested, events.ClaimJudged: _judged,
         events.RuleKept: _rule_kept, events.RuleLifted: _rule_lifted, events.OwnerTold: _owner_told}


def owner_of(memory: Memory, oid: str) -> str | None:
    return dict(memory.owners).get(oid)


def text_of(memory: Memory, utterance: int) -> str:
    """The words of the utterance whose input had that seq, if still remembered."""
    return next((text for seq, _, text in reversed(memory.heard) if seq == utterance), "")


def state_view(memory: Memory) -> dict:
    view: dict = {}
    if memory.told:
        view["told"] = [str(c.claim) for c in memory.told]
    if memory.rules:
        view["rules"] = [f"not {rule.said or rule.action}" for _, rule in memory.rules]
    if memory.owners:
        view["owners"] = dict(memory.owners)
    return view
