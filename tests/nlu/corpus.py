"""The utterance corpus (tests/nlu/corpus.toml) run against the handover scene without physics.

`Table` is the kinematic tabletop of the handover scene in lockstep with an engine, in one
thread and with no bus: the engine's effects go straight to the adapter, the adapter's reports
straight to the engine, as `adapters.lockstep` does over a bus. `run_case` says the case's
`before` lines, then its utterance, each once the engine is quiescent, and returns what the
robot said to the utterance and the primitives it asked the world to do.

Reply classes, from the words a person hears (`reply_class`):
understood (it agrees and does it: "Ok."), question (it asks back), answer (it tells what it
knows), social (a greeting, thanks), refused (it will not or cannot do that, and says why),
failed (it tried and could not), not_understood ("I did not understand ...").
"""

from __future__ import annotations

import random
import re
import time
import tomllib
from pathlib import Path
from typing import NamedTuple

from adapters.sim_adapter import SimAdapter
from adapters.tabletop import TabletopWorld
from engine import app
from engine.journal import MemoryJournal
from engine.nlu import parser
from engine.settings import Settings
from replay.check import check
from schemas import codec, events, inputs

CORPUS = Path(__file__).with_name("corpus.toml")
CLASSES = ("understood", "question", "answer", "social", "refused", "failed", "not_understood")
MAX_PERIODS = 400  # 12.8 simulated seconds of waiting for quiescence after one line
_EFFECTS = {events.ActionRequested: "action", events.ObservationRequested: "observe",
            events.ActionCancelled: "cancel", events.ObservationCancelled: "cancel"}

_NOT_UNDERSTOOD = re.compile(r"^(I did not understand|Sorry, I did not understand|Sorry, I do not know what you mean|I don't know the word"
                             r"|could not understand|I did not ask anything|there is nothing to understand"
                             r"|the utterance|'.*' (is|names) )")
_REFUSED = re.compile(r"^(Sorry, I (don't|do not) know how|I will not|I won't|I cannot|I can't|I was not learning"
                      r"|I need to know|I am not learning|I do not know how|There is no step|I have no step"
                      r"|You have not shown me|I am not teaching|Sorry, I cannot|There is nothing|I am already holding)")
_FAILED = re.compile(r"^(I could not|I was not able|I did not see|I took too long|I stopped \w+ing|The simulation"
                     r"|I did not add|The \w+ adapter)")
_UNDERSTOOD = re.compile(r"^(Ok[.,!]|Okay|All right|I stopped\.|I will |I already know how to .*will replace it)")
# A note that takes the class of the reply it goes with: "I did not add that step to wave." after
# a failed step; the side a placement took, said before it is done ("I will put the knife to the
# left of the plate, as you see it.").
_NOTE = re.compile(r"^(I did not add that step|I will (put|move) .*, as (you|I) see it\.$)")
_SOCIAL = re.compile(r"^(Hello|Hi|Good (morning|afternoon|evening)|You are welcome|You're welcome|Goodbye|Bye"
                     r"|Thank you|Nice to)")


def reply_class(text: str) -> str:
    """The class of one reply, from its words (the order of the tests matters)."""
    if _NOT_UNDERSTOOD.match(text):
        return "not_understood"
    if text.rstrip().endswith("?"):
        return "question"
    if _SOCIAL.match(text):
        return "social"
    if _REFUSED.match(text):
        return "refused"
    if _FAILED.match(text):
        return "failed"
    if _UNDERSTOOD.match(text):
        return "understood"
    return "answer"


class Case(NamedTuple):
    group: str
    text: str
    expect: str  # a reply class
    primitives: tuple[str, ...]  # the primitives asked of the world, in order ('graspObject:red_block': its first arguments too)
    before: tuple[str, ...]  # lines said first (an '@human primitive args' line: the human does it)
    after: tuple[str, ...] = ()  # lines done after the utterance; their replies count as its own


class Outcome(NamedTuple):
    case: Case
    replies: tuple[str, ...]
    classes: tuple[str, ...]  # one per reply, in order
    primitives: tuple[str, ...]
    decide_ms: float  # parse + resolve + decide of the utterance (the engine's accept, no world)
    problem: str = ""  # a traceback or a session that did not settle
    arguments: tuple[tuple[str, ...], ...] = ()  # each primitive's arguments, in order

    @property
    def reply_class(self) -> str:
        """The utterance's one class, or '' when it got none or several."""
        kinds = set(self.classes)
        return self.classes[0] if len(kinds) == 1 else ""

    @property
    def as_expected(self) -> bool:
        return (not self.problem and self.reply_class == self.case.expect
                and len(self.primitives) == len(self.case.primitives)
                and all(_is(wanted, name, args) for wanted, name, args
                        in zip(self.case.primitives, self.primitives, self.arguments or ((),) * len(self.primitives))))


def _is(wanted: str, name: str, args: tuple[str, ...]) -> bool:
    """'graspObject' names the primitive; 'graspObject:red_block' its first arguments too."""
    wanted_name, *wanted_args = wanted.split(":")
    return wanted_name == name and tuple(wanted_args) == args[:len(wanted_args)]


def load(path: Path = CORPUS) -> list[Case]:
    with open(path, "rb") as f:
        data = tomllib.load(f)
    out = []
    for group in data["group"]:
        before, after = tuple(group.get("before", ())), tuple(group.get("after", ()))
        for raw in group["cases"]:
            text, expect, *rest = raw
            primitives = tuple(" ".join(rest).split())
            out.append(Case(group["name"], text, expect, primitives, before, after))
    return out


class Table:
    """The handover scene's tabletop and an engine, in lockstep in this thread (the adapter's client is us)."""

    def __init__(self, settings: Settings = Settings(), scene: str = "handover", world=None) -> None:
        """`world`: another world for the scene (the SAPIEN one), instead of the tabletop."""
        self.settings = settings
        self.journal = MemoryJournal()
        self.engine = app.fresh_engine(settings, self.journal)
        self._ids: dict[str, int] = {}
        self._handlers: dict[str, list] = {}
        self.sim = SimAdapter(world if world is not None else TabletopWorld.from_scene_file(scene), self)
        self.sim.start()
        self._human_action: int | None = None
        self.sim.period()  # the first percepts: the robot sees the table before anyone speaks

    # --- the AdapterClient calls the adapter makes -----------------------------------------
    def on(self, kind: str, handler) -> None:
        self._handlers.setdefault(kind, []).append(handler)

    def send(self, body: inputs.Body, time_ns: int = 0, source: str = "sim") -> list:
        self._ids[source] = self._ids.get(source, 0) + 1
        record = inputs.Input(source=source, input_id=self._ids[source], time_ns=time_ns, body=body)
        entries = self.engine.accept_input(record).entries
        for entry in entries:
            kind = _EFFECTS.get(type(entry.record))
            if kind is not None:
                for handler in self._handlers.get(kind, ()):
                    handler(codec.encode(entry.record))
        return entries

    def send_and_wait(self, body: inputs.Body, time_ns: int = 0) -> inputs.Ack:
        entries = self.send(body, time_ns)
        return inputs.Ack(source="sim", input_id=self._ids["sim"], seq=entries[0].seq if entries else 0, accepted=True)

    # --- a session --------------------------------------------------------------------------
    def quiescent(self) -> bool:
        state = self.engine.state
        return self.engine.registry.quiescent(state) and self._human_action is None and self.sim.settled()

    def settle(self) -> bool:
        """Run control periods until the engine waits on nothing of its own; False if it never does."""
        for _ in range(MAX_PERIODS):
            if self._human_action is not None and self.sim.world.result(self._human_action) is not None:
                self._human_action = None
            if self.quiescent():
                return True
            self.sim.period()
        return False

    @classmethod
    def after(cls, *lines: str) -> "Table":
        """A table on which these script lines were said or done, in order."""
        table = cls()
        for line in lines:
            table.line(line)
        return table

    # --- what happened ----------------------------------------------------------------------
    def requested(self, since: int = 0) -> list[tuple[str, tuple[str, ...]]]:
        """The primitives asked of the world: (name, args)."""
        return [(r.name, r.args) for r in self.records(events.ActionRequested, since)]

    def records(self, kind: type, since: int = 0) -> list:
        return [e.record for e in self.journal.entries[since:] if isinstance(e.record, kind)]

    def said(self, since: int = 0) -> list[str]:
        return [r.text for r in self.records(events.Said, since)]

    def replays(self) -> bool:
        """Whether `replay --check` decides the journal again identically."""
        return check(self.journal.entries, app.settings_metadata(self.settings)).divergence is None

    def say(self, text: str, speaker: str = "human") -> list:
        return self.send(inputs.Utterance(speaker=speaker, text=text), self.sim.world.time_ns, source="teacher")

    def line(self, text: str) -> bool:
        """A script line: 'words' said by the human, '@agent primitive args' done by the agent's body,
        or '!words' said without waiting for the robot to settle. False if the robot never settled."""
        if text.startswith("!"):
            self.say(text[1:])
            self.sim.period()  # the request reaches the world, which starts on it
            return True
        if text.startswith("@"):
            agent, primitive, *args = text[1:].split()
            self._human_action = self.sim.start_body_action(agent, primitive, tuple(args))
        else:
            self.say(text)
        return self.settle()


def said_on(table: Table, before: tuple[str, ...], text: str, after: tuple[str, ...],
            cold: bool = False) -> tuple[int, float, bool]:
    """On `table`: the `before` lines, then `text`, then the `after` lines. Returns the journal's
    length before `text`, the milliseconds of its parse + resolve + decide, and whether the
    engine settled. `cold`: `text` is parsed afresh (the parser's cache cleared first)."""
    for line in before:
        table.line(line)
    mark = len(table.journal.entries)
    if cold:
        parser.clear_cache()
    t0 = time.perf_counter()
    table.say(text)
    decide_ms = (time.perf_counter() - t0) * 1000
    settled = table.settle()
    for line in after:
        settled = table.line(line) and settled
    return mark, decide_ms, settled


def own_fault(entries) -> str:
    """The first fault of the engine's own among journal `entries` (a parser's or a decider's error, an input
    rejected because a decider raised), or "": a bug said to the person as a fault is still a bug, never an
    expectation met."""
    for e in entries:
        if isinstance(e.record, events.UtteranceParsed) and e.record.error.startswith("internal "):
            return e.record.error
        if isinstance(e.record, events.InputRejected) and e.record.reason.startswith("deciding on record"):
            return e.record.reason  # a decider raised (a late result of a cancelled request is no fault)
    return ""


def run_case(case: Case, settings: Settings = Settings(), cold: bool = False) -> Outcome:
    """A fresh table, the case's `before` lines, then its utterance; never raises. `cold`: the
    utterance is parsed afresh (the parser's cache is cleared first), as the bench measures it."""
    try:
        table = Table(settings)
        mark, decide_ms, settled = said_on(table, case.before, case.text, case.after, cold)
        new = table.journal.entries[mark:]
        replies = tuple(e.record.text for e in new if isinstance(e.record, events.Said))
        classed = tuple(r for r in replies if not _NOTE.match(r))
        requested = [e.record for e in new if isinstance(e.record, events.ActionRequested)]
        problem = own_fault(new) or ("" if settled else "the engine did not settle")
        return Outcome(case, replies, tuple(reply_class(r) for r in classed), tuple(r.name for r in requested), decide_ms,
                       problem, tuple(tuple(r.args) for r in requested))
    except Exception as exc:  # noqa: BLE001 - a traceback is an outcome the corpus reports
        return Outcome(case, (), (), (), 0.0, f"{type(exc).__name__}: {exc}")


def run_corpus(cases: list[Case] | None = None, cold: bool = False) -> list[Outcome]:
    return [run_case(c, cold=cold) for c in (cases if cases is not None else load())]


def _p99(xs: list[float]) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(0.99 * (len(xs) - 1))))] if xs else 0.0


def _tick_ms(rounds: int = 200) -> list[float]:
    """The baseline: the engine accepting a tick on the same table (its own cost per input)."""
    table = Table()
    out = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        table.send(inputs.Tick(), table.sim.world.time_ns)
        out.append((time.perf_counter() - t0) * 1000)
    return out


def bench_figure(rounds: int = 3) -> dict:
    """`make bench`: the share of the corpus that behaves as expected, and the p99 of parse +
    resolve + decide per utterance (a cold parse; each utterance's best of `rounds`, since a
    neighbour on a shared machine slows single samples), against the engine's cost of taking a tick."""
    outcomes = run_corpus(cold=True)
    best = [o.decide_ms for o in outcomes]
    for _ in range(rounds - 1):
        best = [min(b, o.decide_ms) for b, o in zip(best, run_corpus(cold=True))]
    p99 = _p99(best)
    base = _p99(_tick_ms())
    return {"figure": "nlu_corpus", "utterances": len(outcomes), "rounds": rounds, "as_expected": round(share_as_expected(outcomes), 4),
            "target_as_expected": ">= 0.95", "p99_ms": round(p99, 3), "target_p99_ms": "<= 5",
            "baseline": "the engine accepting a tick, p99", "baseline_value": round(base, 4),
            "ratio": round(p99 / base, 1) if base > 0 else None}


def share_as_expected(outcomes: list[Outcome]) -> float:
    return sum(o.as_expected for o in outcomes) / len(outcomes) if outcomes else 0.0


def report(outcomes: list[Outcome]) -> str:
    """The share as expected and one line per case that was not."""
    lines = [f"{share_as_expected(outcomes):.1%} of {len(outcomes)} utterances behave as expected"]
    for o in outcomes:
        if not o.as_expected:
            got = o.reply_class or ("/".join(o.classes) or "silence")
            lines.append(f"  [{o.case.group}] {o.case.text!r}: expected {o.case.expect} {' '.join(o.case.primitives)}"
                         f" | got {got} {' '.join(':'.join((n, *a)) for n, a in zip(o.primitives, o.arguments))}"
                         f" {list(o.replies)} {o.problem}")
    return "\n".join(lines)


if __name__ == "__main__":
    print(report(run_corpus()))


def dialogue_acts(path: Path = Path(__file__).with_name("followups.toml")) -> list[str]:
    """'Yes.', 'Simon, no!', 'Well, right.': the `[acts]` of followups.toml, `count` drawn
    (seeded) from openers x words x closers, then each word alone as a sentence."""
    data = tomllib.loads(path.read_text())["acts"]
    every = sorted(f"{o}{w}{c}" for o in data["openers"] for w in data["words"] for c in data["closers"])
    drawn = random.Random(data["seed"]).sample(every, data["count"])
    return drawn + [w.capitalize() + "." for w in data["words"] if w.capitalize() + "." not in drawn]
