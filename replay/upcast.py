"""Journals of an earlier schema version, read as today's records (upcasting).

A segment's `teachbus` metadata names the schema version its records were written with. The
reader (`replay.reader`) decodes a segment of this version with `codec`; a segment of an
earlier version it can still read (`READABLE`) through an `Upcaster`, which decodes each record
as that version wrote it and turns it into today's type, as event-sourcing libraries upcast
stored events (eventsourcing's `upcast_vN_vM` methods on an aggregate's event classes): the
old record's fields as plain values, changed where the version changed them, then converted to
today's Struct. Every reader (`state`, `explain`, `log`, `transcript`, `replay --check`,
`engine --resume`) folds what it hands out, so each reads an old journal as it read it before.

An upcast record's bytes (`Entry.data`) are its encoding today, so that `replay --check`, which
compares each record re-decided today with the journal's byte for byte, compares it with the
journal's record as today writes it: the check says whether today's deciders decide what the
old ones did, not whether the encoding changed. A resumed journal writes its new records in a
segment of today's version after the old ones.

Version 2 to 3 (`SCHEMA_VERSION` 3):
- `contexts_learned.tables` and `goal_selected.scores` were JSON text; they are typed now
  (`schemas.contexts.ContextTable`, a dict of scores).
- the network's node names were not journaled: a version-2 journal's activations index the
  nodes of the network file of its time, which the reader of version 2 took from today's file.
  The first `network_activated` or `goal_selected` with a network of a version-2 journal gets
  `names` = `V2_NODE_NAMES`, that file's nodes (engine/contexts/ontology/rubble.toml at
  178b446), kept here as they were: today's decider names the network in that same event.
- `task_goal_clarified.edit` was the edit's text form ("forget(cup)", "also_consider(on(a,b))",
  "retract(forget(cup))" for one taken back); it is the typed edit (`schemas.tasks.GoalEdit`)
  now, and `retracted` says it was taken back.
- `utterance_parsed.semantics` was the parse's text form, its commands joined by " ; "; it is
  their terms now (`schemas.terms`, tagged Structs).
- `command_understood.command` was a command's text form ("forget(object_3)", "moveOn"); it
  is its term now.
- inputs did not change: a version-2 input is stamped version 3.

Version 3 to 4 (`SCHEMA_VERSION` 4; a version-2 record is first made a version-3 one):
- `command_understood.command` was a term; it is a `schemas.commands.Command` now, its name (one
  `schemas.commands.CommandName` declares) and its arguments: `forget(object_3)` is name "forget"
  and args (object_3,), `moveOn` name "moveOn". `task_command_refused.command` was its text form.
- `references_resolved.semantics` and `follow_up_resolved.command` were a term's text form ("" for
  none); they are the term now (absent for none).
- the task learner's relations (`task_move_observed.objectives`, `task_demonstration_ended.changed`,
  `.goal`, `.dropped`, `task_execution_started.goal`, `task_action_shown.objectives`,
  `task_placement_chosen.satisfied`, `.unsatisfied`, `task_goal_clarified.before`, `.after`, `.goal`,
  `task_execution_finished.goal`) were their text forms ("On(a,b)"); they are `schemas.tasks.Relation`s.
- inputs did not change: an input of version 2 or 3 is stamped version 4.

Version 4 to 5 (`SCHEMA_VERSION` 5; older records are first made version-4 ones):
- the goal manager's terms were their text forms; they are the tagged Structs of `schemas.terms`
  now: `goal_submitted.goal`, `condition_checked.condition`, `observation_requested.predicate`,
  `facts_changed.added` and `.removed`, the goal of `goal_progressed.active` and `goal_stopped.active`.
- `action_selected.action`, `step_succeeded.step` and `step_failed.step` were a bound step's text
  form, `actor.name(args)`; they are a `schemas.scripts.Step` (its actor, name and argument values).
- `adapter_joined.observers` and `adapter_withdrawn.observers` were the observed patterns' text
  ("touching(?x,?y)"); they are predicates, and a text that is none (which observed nothing) is
  left out, as today's decider leaves it out.
- terms and script steps were JSON objects ({"type": "pred", "name": "holding", "args": [{"type":
  "const", "name": "self"}, ...]}, {"type": "step", "actor": ..., "name": ..., "args": [...]}); they are
  arrays now, their tag first (["p", "holding", [["c", "self"], ...]], ["step", actor, name, args]),
  which keeps a journal of terms as small as one of their text: every such object of an older record
  is made an array before its other changes.
- `step_learned.step`, `conditional_step_learned.step` and `.condition`, and `action_learned.script`
  were text copies of the typed `definition` beside them; they are gone (a definition missing from
  an older record is made from its text). `step_retracted.step` was a script node's text and
  `action_forgotten.script` a script's text; they are the node and the script.
- `contexts_learned.disconnected` ("context: node") and `.not_learned` ("goal: reason") were pairs
  in text; they are `schemas.contexts.Disconnected` and `NotLearned`.
- inputs did not change: an input of an earlier version is stamped version 5.

Version 5 to 6 (`SCHEMA_VERSION` 6; older records are first made version-5 ones):
- `claim_judged.claim` was a claim's text; it is its term. The claims the robot wrote itself
  (sees(human,2,red_block), there(2,block,next_to_plate), told(stove,off), describes(cup,blue_object))
  are predicates over constants named as written, an empty or unparsable one too ("there(some,block,)");
  a person's claim is the term its text is.
- `goal_submitted.purpose` was a tag in text; a tele-operation's ("teleop <tutor>") is a
  `schemas.execution.Teleoperation`, a taught step's ("goal step: C", "if step not done: C", "said
  step not done: <words>", "wait step not done: C") a `TaughtStep` (C a term, the words a constant);
  any other tag is left as it is.
- `task_demonstration_ended.plan` was the plan's indented text (`engine.transparency.plans.plan_text`:
  under each node the actions that precede it, each with "· relation" lines, then "order: a < b, ...");
  it is the `schemas.tasks.Plan` it printed: its actions sorted by object, their objectives, the
  constraints, and the tree of every node, sorted, each with its children in the order printed.
- the conditions and effects of scripts were their terms' text: a `Script`'s `pre`, `overall` and
  `effects`, an `IfElse`'s condition and a `RepeatUntil`'s `until` (in `action_learned`,
  `actions_loaded`, `action_forgotten`, `conditional_step_learned`, `step_retracted`), and in the goal
  manager's snapshots (`goal_progressed.active`, `goal_stopped.active`) each frame's `pre`, `overall`,
  `effects`, `until` and nodes, and what it waits on (`wait.condition`); they are terms now ("" for none:
  left out). An answer's wait held the value asked about in `condition`; it is `asked` now.

Version 6 to 7 (`SCHEMA_VERSION` 7; older records are first made version-6 ones):
- seed 001's carrying steps were the text of the goal-manager goal they submit
  ("goToLocation(self,john)", "grip(self,stone1)", "goToLocation(self,xy_8.200_m3.000)"): the step of
  `context_step_chosen` and `context_preempted`, and `carrying_updated.carrying.step` ("" for none:
  left out); they are that goal's term now, as the goal_submitted beside them holds it.

Version 7 to 8 (`SCHEMA_VERSION` 8; older records are first made version-7 ones):
- a script step's actor and arguments were text, parsed again each time a goal ran the step; they are
  terms now (`schemas.scripts.Step`: ?actor a variable, self a constant, the condition `tellCan` says
  back a predicate), in each step of a script or a node (`action_learned`, `actions_loaded`,
  `action_forgotten`, `step_learned`, `conditional_step_learned`, `step_retracted`), each bound step
  (`action_selected.action`, `step_succeeded.step`, `step_failed.step`) and each frame's nodes in the
  goal manager's snapshots (`goal_progressed.active`, `goal_stopped.active`). A name is the constant or
  the variable its text is, as binding read it; a text with a parenthesis that reads as a predicate is
  that predicate.
- a frame's arguments and bindings were names only; a condition given to a step as its argument (the
  robot's "I cannot grasp the cup: ..." answer to "Can you ...?") is its predicate now, no longer its text
  parsed back to be said.
- a point had three writers and two forms: seed 001's strolls and tele-operation wrote a ground point
  xy_8.200_m3.000, the task learner's pointing xyz_0.450_m0.120_0.020, the placing frames xyz_0.45_m0.12_0.02;
  one writer names every point now (`common.points`: xyz_8.2_m3_0, xyz_0.45_m0.12_0.02), and every
  value of an older record that is a point's name in one of those forms (a term's constant, a step's
  argument, a frame's value, a requested action's argument, a placement's location) is named so.

Version 8 to 9 (`SCHEMA_VERSION` 9; older records are first made version-8 ones):
- an input changed for the first time: an adapter's capability advert (`capabilities`) held its
  primitives' `preconditions` and `effects` and each observer's `predicate` as their text
  ("holding(?actor,?object)"), parsed where the goal manager used them; they are terms now. A
  precondition or effect whose text is no term is a record that does not decode (the goal manager
  could not have used it either); an observer whose text is no predicate is left out, as it observed
  nothing (`adapter_joined.observers` left it out since version 5).
- `word_judged.command` held a command's text (`str(core)`: what was carried out without a word, or
  the command a renamed noun meant) or, for a suggestion about a verb, the words it asked about; a text
  that is a predicate's is that term now, any other (words) is `reworded`.

Version 9 to 10 (`SCHEMA_VERSION` 10; older records are first made version-9 ones):
- an observed report (`observed`, the world's facts that hold now) held its facts as text
  ("holding(self,cup)"), parsed by the world's decider each time a report came; they are predicates now.
  A text that is no predicate is left out: the decider took it for a fact about nothing it reported on.
- a knowledge input (`knowledge`, the actions a session starts with or imports) held its scripts' text,
  parsed by the goal manager's decider; they are `schemas.scripts.Script`s now, read where they came from
  (an .asl file, a journal, another engine's answer). A text that is no script is left out: its rejection,
  journaled beside it, is then the one record such a journal's check does not decide again.
"""

from __future__ import annotations

import functools
import re
from typing import Any, Callable

import msgspec

from common.points import point_name
from common.term_syntax import parse_term, try_parse_term
from schemas import SCHEMA_VERSION, codec, events, inputs
from schemas.claims import FACT_CLAIMS
from schemas.execution import TaughtStep, Teleoperation
from schemas.scripts import Step
from schemas.terms import Constant, Predicate, atom, fact

OLDEST = 2  # the oldest version read
UPCAST = frozenset(range(OLDEST, SCHEMA_VERSION))  # the versions read through an `Upcaster`
READABLE = UPCAST | {SCHEMA_VERSION}  # the versions a journal may be written with

# The semantic network's node names in network order (sorted) as version 2 knew them: the
# network file of engine/contexts/ontology/rubble.toml at commit 178b446.
V2_NODE_NAMES = ("Brick", "Color", "Concrete", "David", "Explorable", "Graspable", "Human", "John", "Kate", "Mary",
                 "Red", "Red Sign", "Rubble", "Safe Sign", "Sign", "Stone", "Stone1", "Stone2", "White")

_raw_decoder = msgspec.json.Decoder()
_input_decoder = msgspec.json.Decoder(inputs.Input)
_event_decoder = msgspec.json.Decoder(events.Event)


def _json_text(raw: dict[str, Any], field: str) -> None:
    """A field version 2 held as JSON text, as the values it holds (absent: the default)."""
    if field in raw:
        raw[field] = _raw_decoder.decode(raw[field].encode())


def _term(text: str):
    """A term version 2 wrote in its text form; a text that is none is a record that does not decode."""
    try:
        return parse_term(text)
    except ValueError as err:  # a TermSyntaxError
        raise msgspec.ValidationError(str(err)) from None


_OBJECT_EDITS = ("forget", "only_consider")


def goal_edit(text: str) -> tuple[dict[str, Any], bool]:
    """A version-2 goal edit's text form as today's edit (its plain values) and whether it was a
    retraction; raises msgspec.ValidationError on a text that is no edit (the record is damaged)."""
    term = _term(text) if text else None
    retracted = isinstance(term, Predicate) and term.name == "retract" and term.arity == 1
    if retracted:
        term = term.args[0]
    if isinstance(term, Predicate) and term.arity == 1 and term.name in _OBJECT_EDITS:
        return {"type": term.name, "object": str(term.args[0])}, retracted
    if isinstance(term, Predicate) and term.name == "also_consider" and term.arity == 1:
        relation = term.args[0]
        if isinstance(relation, Predicate) and relation.arity == 2:
            return {"type": "also_consider",
                    "relation": {"name": relation.name, "a": str(relation.args[0]), "b": str(relation.args[1])}}, retracted
    raise msgspec.ValidationError(f"{text!r} is no goal edit")


# Terms and script nodes as objects (before version 5): tag -> (today's tag, fields in order, defaults)
_OBJECT_FORMS: dict[str, tuple[str, tuple[str, ...], dict[str, Any]]] = {
    "const": ("c", ("name",), {}),
    "var": ("v", ("name",), {}),
    "pred": ("p", ("name", "args"), {"args": []}),
    "step": ("step", ("actor", "name", "args"), {"args": []}),
    "if": ("if", ("condition", "then", "otherwise"), {"then": [], "otherwise": []}),
    "repeat": ("repeat", ("body", "until"), {}),
}


def _as_arrays(value: Any) -> Any:
    """A record's plain values with every term and script node written as an object made an array,
    as today's encoding writes them; an object of any other shape is left as it is."""
    if isinstance(value, list):
        return [_as_arrays(v) for v in value]
    if not isinstance(value, dict):
        return value
    form = _OBJECT_FORMS.get(value.get("type")) if isinstance(value.get("type"), str) else None
    if form is not None:
        tag, fields, defaults = form
        if value.keys() <= {"type", *fields} and all(f in value or f in defaults for f in fields):
            return [tag] + [_as_arrays(value[f]) if f in value else defaults[f] for f in fields]
    return {k: _as_arrays(v) for k, v in value.items()}


def _command(term: Any) -> dict[str, Any]:
    """A version-3 command's term (its plain values, an array) as today's command: a name and its arguments."""
    if not isinstance(term, list) or len(term) < 2 or term[0] not in ("c", "p") or not isinstance(term[1], str):
        raise msgspec.ValidationError(f"{term!r} is no command")
    args = term[2] if term[0] == "p" and len(term) > 2 else []
    return {"name": term[1], "args": args} if args else {"name": term[1]}


def _relation(text: Any) -> dict[str, str]:
    """A task relation's text form, name(a,b), as today's `schemas.tasks.Relation` (its plain values)."""
    name, sep, rest = text.partition("(") if isinstance(text, str) else ("", "", "")
    parts = rest[:-1].split(",") if sep and rest.endswith(")") else []
    if not name or len(parts) != 2:
        raise msgspec.ValidationError(f"{text!r} is no relation")
    return {"name": name, "a": parts[0], "b": parts[1]}


def _text_term(raw: dict[str, Any], field: str) -> None:
    """A field version 3 held as a term's text form ("" for none) as that term (absent for none)."""
    text = raw.pop(field, "")
    if text:
        raw[field] = msgspec.to_builtins(_term(text))


def _step(text: Any) -> dict[str, Any]:
    """A bound step's text form, actor.name(a,b), as today's `schemas.scripts.Step` (its plain values)."""
    actor, dot, call = text.partition(".") if isinstance(text, str) else ("", "", "")
    name, paren, rest = call.partition("(")
    if not actor or not dot or not name or not paren or not rest.endswith(")"):
        raise msgspec.ValidationError(f"{text!r} is no step")
    return msgspec.to_builtins(Step(actor, name, _arguments(rest[:-1])))


def _arguments(text: str) -> tuple[str, ...]:
    """The comma-separated arguments of a call's text, a nested call's commas kept in it."""
    if not text:
        return ()
    args, depth, start = [], 0, 0
    for i, c in enumerate(text):
        depth += (c == "(") - (c == ")")
        if c == "," and depth == 0:
            args.append(text[start:i])
            start = i + 1
    return tuple(args) + (text[start:],)


def _terms(*fields: str) -> Callable[["Upcaster", dict[str, Any]], None]:
    """Fields version 4 held as a term's text form (or a list of them), as those terms."""
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        for field in fields:
            value = raw.get(field)
            if isinstance(value, str):
                raw[field] = msgspec.to_builtins(_term(value))
            elif isinstance(value, list):
                raw[field] = [msgspec.to_builtins(_term(text)) for text in value]
    return change


def _steps(*fields: str) -> Callable[["Upcaster", dict[str, Any]], None]:
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        for field in fields:
            if field in raw:
                raw[field] = _step(raw[field])
    return change


def _observers(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    if "observers" in raw:
        terms = (try_parse_term(text) if isinstance(text, str) else None for text in raw["observers"])
        raw["observers"] = [msgspec.to_builtins(t) for t in terms if isinstance(t, Predicate)]


def _active_goal(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    active = raw.get("active")
    if isinstance(active, dict) and isinstance(active.get("goal"), str):
        active["goal"] = msgspec.to_builtins(_term(active["goal"]))


def _script(text: Any) -> dict[str, Any]:
    """A script's text form as today's `schemas.scripts.Script` (its plain values)."""
    from engine.goals.scripts import ScriptSyntaxError, parse_script

    try:
        return msgspec.to_builtins(parse_script(text if isinstance(text, str) else ""))
    except (ScriptSyntaxError, ValueError) as err:
        raise msgspec.ValidationError(f"{text!r} is no script: {err}") from None


def _node(text: Any) -> Any:
    """A script node's text form (a step's line, or a block's lines) as that node (its plain values)."""
    body = _script(f"action retracted()\n{text}\nend" if isinstance(text, str) else "")["body"]
    if len(body) != 1:
        raise msgspec.ValidationError(f"{text!r} is no script node")
    return body[0]


def _learned_step(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    text = raw.pop("step", None)
    if "definition" not in raw:
        raw["definition"] = _step(text)


def _learned_conditional_step(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    raw.pop("step", None)
    raw.pop("condition", None)


def _learned_action(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    text = raw.pop("script", None)
    if "definition" not in raw:
        raw["definition"] = _script(text)


def _retracted_step(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    raw["step"] = _node(raw.get("step"))


def _forgotten_action(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    text = raw.pop("script", "")
    if text:
        raw["script"] = _script(text)


def _pairs(field: str, first: str, second: str) -> Change:
    """A field of "a: b" texts (the first part a name without ': ') as objects of two fields."""
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        if field in raw:
            parts = [text.partition(": ") if isinstance(text, str) else ("", "", "") for text in raw[field]]
            if any(not sep for _, sep, _ in parts):
                raise msgspec.ValidationError(f"{raw[field]!r} are no '{first}: {second}' pairs")
            raw[field] = [{first: a, second: b} for a, _, b in parts]
    return change


def _contexts_learned_pairs(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    _pairs("disconnected", "context", "node")(upcaster, raw)
    _pairs("not_learned", "goal", "reason")(upcaster, raw)


# The claims the robot wrote as text itself (`schemas.claims`): predicates over constants; their
# constants were never parsed as terms.


def _claim(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    text = raw.get("claim")
    if not isinstance(text, str):
        return
    name, paren, rest = text.partition("(")
    if name in FACT_CLAIMS and paren and rest.endswith(")") and "(" not in rest:
        raw["claim"] = msgspec.to_builtins(fact(name, *rest[:-1].split(",")))
    else:
        raw["claim"] = msgspec.to_builtins(_term(text))


_TELEOP = "teleop "
_TAUGHT = {"goal", "if", "said", "wait"}


def _purpose(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    tag = raw.get("purpose")
    if not isinstance(tag, str):
        return
    if tag.startswith(_TELEOP):
        raw["purpose"] = msgspec.to_builtins(Teleoperation(tag[len(_TELEOP):]))
        return
    head, colon, condition = tag.partition(": ")
    kind, _, rest = head.partition(" step")
    if colon and kind in _TAUGHT and rest in ("", " not done"):
        term = Constant(condition) if kind == "said" else _term(condition)
        raw["purpose"] = msgspec.to_builtins(TaughtStep(kind, term, done=rest == ""))


_SINK = "done"


def _plan(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    """A plan's indented text (version 5) as the plan it printed; an empty text is no plan."""
    text = raw.pop("plan", "")
    if not isinstance(text, str) or not text.strip():
        return
    children: dict[str, list[str]] = {}
    objectives: dict[str, list[dict[str, str]]] = {}
    constraints: list[list[str]] = []
    parents: list[tuple[int, str]] = []  # (depth, node) of the nodes above the current line
    for line in text.splitlines():
        body = line.strip()
        if body.startswith("order:"):
            pairs = [pair.partition(" < ") for pair in body[len("order:"):].split(",")]
            constraints += [[a.strip(), b.strip()] for a, sep, b in pairs if sep]
        elif body.startswith("·"):
            objectives[parents[-1][1]].append(_relation(body[1:].strip()))
        elif body:
            depth = (len(line) - len(line.lstrip(" "))) // 2
            node = body[len("Move("):-1] if body.startswith("Move(") and body.endswith(")") else body
            while parents and parents[-1][0] >= depth:
                parents.pop()
            if parents:
                children[parents[-1][1]].append(node)
            parents.append((depth, node))
            children.setdefault(node, [])
            if node != _SINK:
                objectives.setdefault(node, [])
    if _SINK not in children:
        raise msgspec.ValidationError(f"{text!r} is no plan")
    raw["plan"] = {"actions": [{"object": o, "objectives": objectives[o]} if objectives[o] else {"object": o}
                               for o in sorted(objectives)],
                   "constraints": constraints, "tree": [[n, children[n]] for n in sorted(children)]}


def _condition(value: Any) -> Any:
    """A condition's text (version 5) as its term; a term already (made from an older script's text) as it is."""
    return msgspec.to_builtins(_term(value)) if isinstance(value, str) else value


def _node_terms(node: Any) -> Any:
    """A script node (an array, tag first) with its conditions as terms."""
    if isinstance(node, list) and len(node) > 1 and node[0] == "if":
        return ["if", _condition(node[1])] + [[_node_terms(n) for n in branch] for branch in node[2:]]
    if isinstance(node, list) and len(node) > 2 and node[0] == "repeat":
        return ["repeat", [_node_terms(n) for n in node[1]], _condition(node[2])]
    return node


def _conditions_of(holder: dict[str, Any], nodes: str) -> None:
    """A script's or a frame's conditions, effects and nodes as terms."""
    for field in ("pre", "overall", "effects"):
        if field in holder:
            holder[field] = [_condition(c) for c in holder[field]]
    if nodes in holder:
        holder[nodes] = [_node_terms(n) for n in holder[nodes]]
    if holder.get("until") == "":
        del holder["until"]
    elif "until" in holder:
        holder["until"] = _condition(holder["until"])


def _script_terms(*fields: str) -> Change:
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        for field in fields:
            value = raw.get(field)
            for script in value if isinstance(value, list) else [value]:
                if isinstance(script, dict):
                    _conditions_of(script, "body")
    return change


def _node_field(field: str) -> Change:
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        if field in raw:
            raw[field] = _node_terms(raw[field])
    return change


def _active_terms(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    active = raw.get("active")
    if not isinstance(active, dict):
        return
    for frame in active.get("stack", ()):
        if isinstance(frame, dict):
            _conditions_of(frame, "nodes")
    wait = active.get("wait")
    if isinstance(wait, dict) and "condition" in wait:
        condition = wait.pop("condition")
        if wait.get("kind") == "answer":
            wait["asked"] = condition
        elif condition != "":
            wait["condition"] = _condition(condition)


def _carrying_step(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    """The goal being carried out with its step's text (version 6; "" for none) as the step's term."""
    carrying = raw.get("carrying")
    if isinstance(carrying, dict) and "step" in carrying:
        text = carrying.pop("step")
        if text != "":
            carrying["step"] = msgspec.to_builtins(_term(text))


def _step_term(text: Any) -> Any:
    """A step's actor or argument as version 7 wrote it (text) as its term: a condition's text form
    (`tellCan`'s) its predicate, a name a constant or a variable (X, ?x), as binding read it."""
    if not isinstance(text, str):
        return text
    term = try_parse_term(text) if _compound(text) else None
    return msgspec.to_builtins(term if isinstance(term, Predicate) else atom(text))


def _frame_value(text: Any) -> Any:
    """A frame's value as version 7 held it (text): a condition's text form as its predicate, a name as it is."""
    term = try_parse_term(text) if isinstance(text, str) and _compound(text) else None
    return msgspec.to_builtins(term) if isinstance(term, Predicate) else text


def _compound(text: str) -> bool:
    """Whether a value's text may be a predicate's or a conjunction's, not a name."""
    return "(" in text or "∧" in text


def _step_node(node: Any) -> Any:
    """A script node (an array, tag first) with its steps' actors and arguments as terms."""
    if not isinstance(node, (list, tuple)) or not node:
        return node
    node = list(node)
    if node[0] == "step" and len(node) >= 3:
        return ["step", _step_term(node[1]), node[2]] + ([[_step_term(a) for a in node[3]]] if len(node) > 3 else [])
    if node[0] == "if":
        return node[:2] + [[_step_node(n) for n in branch] for branch in node[2:]]
    if node[0] == "repeat" and len(node) > 1:
        return ["repeat", [_step_node(n) for n in node[1]]] + node[2:]
    return node


def _step_nodes(*fields: str) -> Change:
    """Fields that hold a script node, a bound step or a list of them (version 7: their steps in text)."""
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        for field in fields:
            if field in raw:
                raw[field] = _step_node(raw[field])
    return change


def _script_steps(*fields: str) -> Change:
    """Fields that hold a script or a list of scripts: each body's steps with terms."""
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        for field in fields:
            value = raw.get(field)
            for script in value if isinstance(value, list) else [value]:
                if isinstance(script, dict) and "body" in script:
                    script["body"] = [_step_node(n) for n in script["body"]]
    return change


def _frame_steps(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    """A goal's execution (version 7): each frame's nodes with terms, its values a condition's predicate."""
    active = raw.get("active")
    for frame in active.get("stack", ()) if isinstance(active, dict) else ():
        if not isinstance(frame, dict):
            continue
        if "args" in frame:
            frame["args"] = [_frame_value(a) for a in frame["args"]]
        if isinstance(frame.get("bindings"), dict):
            frame["bindings"] = {k: _frame_value(v) for k, v in frame["bindings"].items()}
        if "nodes" in frame:
            frame["nodes"] = [_step_node(n) for n in frame["nodes"]]


_OLD_POINT = re.compile(r"(?:xy_(m?\d+(?:\.\d+)?)_(m?\d+(?:\.\d+)?)|xyz_(m?\d+(?:\.\d+)?)_(m?\d+(?:\.\d+)?)_(m?\d+(?:\.\d+)?))")


def _old_number(text: str) -> float:
    return -float(text[1:]) if text.startswith("m") else float(text)


def _point_names(value: Any) -> Any:
    """A record's plain values with every point named as version 7 named it (xy_8.200_m3.000,
    xyz_0.450_m0.120_0.020, xyz_0.45_m0.12_0.02) named as today (`common.points`)."""
    if isinstance(value, str):
        found = _OLD_POINT.fullmatch(value) if value.startswith("xy") else None
        if found is None:
            return value
        numbers = [_old_number(g) for g in found.groups() if g is not None]
        return point_name(*numbers)
    if isinstance(value, (list, tuple)):  # msgspec.to_builtins leaves a struct's tuples tuples
        return [_point_names(v) for v in value]
    if isinstance(value, dict):
        return {k: _point_names(v) for k, v in value.items()}
    return value


def _relations(*fields: str) -> Callable[["Upcaster", dict[str, Any]], None]:
    def change(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
        for field in fields:
            if field in raw:
                raw[field] = [_relation(text) for text in raw[field]]
    return change


Change = Callable[["Upcaster", dict[str, Any]], None]


def _advert_terms(body: dict[str, Any]) -> None:
    """A capability advert's body (version 8) with its conditions and observers as terms."""
    for spec in body.get("primitives", ()):
        for field in ("preconditions", "effects"):
            if isinstance(spec, dict) and field in spec:
                spec[field] = [_condition(text) for text in spec[field]]
    if "observers" in body:
        found = [try_parse_term(o.get("predicate")) if isinstance(o, dict) and isinstance(o.get("predicate"), str)
                 else None for o in body["observers"]]
        body["observers"] = [{"predicate": msgspec.to_builtins(t)} for t in found if isinstance(t, Predicate)]


def _observed_terms(body: dict[str, Any]) -> None:
    """An observed report's body (version 9) with its facts as predicates; a text that is no predicate
    is left out, as the beliefs left it out (it was over no thing the report spoke for)."""
    if isinstance(body.get("facts"), list):
        found = [try_parse_term(text) if isinstance(text, str) else None for text in body["facts"]]
        body["facts"] = [msgspec.to_builtins(t) for t in found if isinstance(t, Predicate)]


def _knowledge_scripts(body: dict[str, Any]) -> None:
    """A knowledge input's body (version 9) with its scripts' text as scripts, and each text that is no
    script kept as unread with why, as the decider of its time read it (so its rejection is decided again)."""
    from engine.goals.scripts import read_script

    if isinstance(body.get("scripts"), list):
        read = [(text, read_script(text) if isinstance(text, str) else "not a script's text") for text in body["scripts"]]
        body["scripts"] = [msgspec.to_builtins(s) for _, s in read if not isinstance(s, str)]
        body["unread"] = [{"text": text if isinstance(text, str) else "", "reason": why}
                          for text, why in read if isinstance(why, str)]


def _judged_command(upcaster: "Upcaster", raw: dict[str, Any]) -> None:
    """A judged word's command text (version 8): a predicate's text its term, any other its words."""
    text = raw.pop("command", "")
    term = try_parse_term(text) if isinstance(text, str) and text else None
    if isinstance(term, Predicate):
        raw["command"] = msgspec.to_builtins(term)
    elif text:
        raw["reworded"] = text


class Upcaster:
    """One journal's reading of the segments of an earlier version: each record as today's type.
    It remembers, across the journal's segments, whether the network has been named yet."""

    def __init__(self) -> None:
        self.network_named = False

    def decoders(self, version: int) -> tuple[Callable[[bytes], inputs.Input], Callable[[bytes], events.Base]]:
        """How a segment of `version` (one of `UPCAST`) decodes its inputs and its events: a version whose
        events no change touches (9: only inputs changed) decodes them as today's, without the raw pass."""
        events_as_today = version > EVENTS_LAST_CHANGED
        return (functools.partial(self.decode_input, version=version),
                _event_decoder.decode if events_as_today else functools.partial(self.decode_event, version=version))

    def decode_input(self, data: bytes, version: int = OLDEST) -> inputs.Input:
        """An input of `version` (a capability advert's conditions and an observed report's facts as
        terms, the rest unchanged but for its version); another version is left as it is, for the
        reader to refuse as a mixed journal."""
        advert = version <= 8 and b"capabilities" in data
        if advert or (version <= 9 and (b"observed" in data or b"knowledge" in data)):
            raw = _raw_decoder.decode(data)
            body = raw.get("body") if isinstance(raw, dict) else None
            kind = body.get("kind") if isinstance(body, dict) else None
            if advert and kind == "capabilities":
                _advert_terms(body)
            if kind == "observed":
                _observed_terms(body)
            if kind == "knowledge":
                _knowledge_scripts(body)
            record = msgspec.convert(raw, inputs.Input)
        else:
            record = _input_decoder.decode(data)
        return msgspec.structs.replace(record, v=SCHEMA_VERSION) if record.v == version else record

    def decode_event(self, data: bytes, version: int = OLDEST) -> events.Base:
        """An event as `version` wrote it, changed version by version up to today's."""
        raw = _raw_decoder.decode(data)
        if not isinstance(raw, dict):
            raise msgspec.ValidationError("Expected `object`, got another value")
        kind = raw.get("kind")
        raw = _as_arrays(raw)
        for since, changes in _CHANGES:
            change = changes.get(kind) if version <= since else None
            if change is not None:
                change(self, raw)
        if version <= 7 and b"xy" in data:  # a point's name, or a text with one that a change above made a term
            raw = _point_names(raw)
        return msgspec.convert(raw, events.Event)

    # --- version 2 to 3 ------------------------------------------------------------------
    def _contexts_learned(self, raw: dict[str, Any]) -> None:
        _json_text(raw, "tables")

    def _goal_selected(self, raw: dict[str, Any]) -> None:
        _json_text(raw, "scores")
        if "network" in raw:
            self._name_network(raw)

    def _task_goal_clarified(self, raw: dict[str, Any]) -> None:
        raw["edit"], retracted = goal_edit(raw.get("edit", ""))
        if retracted:
            raw["retracted"] = True

    def _utterance_parsed(self, raw: dict[str, Any]) -> None:
        text = raw.get("semantics", "")
        raw["semantics"] = msgspec.to_builtins(tuple(_term(part) for part in text.split(" ; ")) if text else ())

    def _command_understood(self, raw: dict[str, Any]) -> None:
        raw["command"] = msgspec.to_builtins(_term(raw.get("command", "")))

    def _name_network(self, raw: dict[str, Any]) -> None:
        if not self.network_named:
            raw["names"] = list(V2_NODE_NAMES)
            self.network_named = True

    # --- version 3 to 4 ------------------------------------------------------------------
    def _typed_command(self, raw: dict[str, Any]) -> None:
        raw["command"] = _command(raw.get("command"))

    def _refused_command(self, raw: dict[str, Any]) -> None:
        raw["command"] = _command(msgspec.to_builtins(_term(raw.get("command", ""))))

    def _references_resolved(self, raw: dict[str, Any]) -> None:
        _text_term(raw, "semantics")

    def _follow_up_resolved(self, raw: dict[str, Any]) -> None:
        _text_term(raw, "command")

    _changes_3: dict[str, Change] = {
        "contexts_learned": _contexts_learned,
        "goal_selected": _goal_selected,
        "network_activated": _name_network,
        "task_goal_clarified": _task_goal_clarified,
        "utterance_parsed": _utterance_parsed,
        "command_understood": _command_understood,
    }
    _changes_4: dict[str, Change] = {
        "command_understood": _typed_command,
        "task_command_refused": _refused_command,
        "references_resolved": _references_resolved,
        "follow_up_resolved": _follow_up_resolved,
        "task_move_observed": _relations("objectives"),
        "task_demonstration_ended": _relations("changed", "goal", "dropped"),
        "task_execution_started": _relations("goal"),
        "task_action_shown": _relations("objectives"),
        "task_placement_chosen": _relations("satisfied", "unsatisfied"),
        "task_goal_clarified": _relations("before", "after", "goal"),
        "task_execution_finished": _relations("goal"),
    }
    _changes_5: dict[str, Change] = {
        "adapter_joined": _observers,
        "adapter_withdrawn": _observers,
        "goal_submitted": _terms("goal"),
        "goal_progressed": _active_goal,
        "goal_stopped": _active_goal,
        "action_selected": _steps("action"),
        "condition_checked": _terms("condition"),
        "observation_requested": _terms("predicate"),
        "step_succeeded": _steps("step"),
        "step_failed": _steps("step"),
        "facts_changed": _terms("added", "removed"),
        "step_learned": _learned_step,
        "conditional_step_learned": _learned_conditional_step,
        "action_learned": _learned_action,
        "step_retracted": _retracted_step,
        "action_forgotten": _forgotten_action,
        "contexts_learned": _contexts_learned_pairs,
    }
    _changes_6: dict[str, Change] = {
        "claim_judged": _claim,
        "goal_submitted": _purpose,
        "task_demonstration_ended": _plan,
        "action_learned": _script_terms("definition"),
        "actions_loaded": _script_terms("definitions"),
        "action_forgotten": _script_terms("script"),
        "conditional_step_learned": _node_field("definition"),
        "step_retracted": _node_field("step"),
        "goal_progressed": _active_terms,
        "goal_stopped": _active_terms,
    }
    _changes_7: dict[str, Change] = {
        "context_step_chosen": _terms("step"),
        "context_preempted": _terms("step"),
        "carrying_updated": _carrying_step,
    }
    _changes_8: dict[str, Change] = {
        "action_selected": _step_nodes("action"),
        "step_succeeded": _step_nodes("step"),
        "step_failed": _step_nodes("step"),
        "step_learned": _step_nodes("definition"),
        "conditional_step_learned": _step_nodes("definition"),
        "step_retracted": _step_nodes("step"),
        "action_learned": _script_steps("definition"),
        "actions_loaded": _script_steps("definitions"),
        "action_forgotten": _script_steps("script"),
        "goal_progressed": _frame_steps,
        "goal_stopped": _frame_steps,
    }
    _changes_9: dict[str, Change] = {
        "word_judged": _judged_command,
    }

    @staticmethod
    def encode(record: object) -> bytes:
        """An upcast record's bytes: its encoding today."""
        return codec.encode(record)


# (the last version a step's records were written with, its changes to them), oldest first
_CHANGES: tuple[tuple[int, dict[str, Change]], ...] = ((2, Upcaster._changes_3), (3, Upcaster._changes_4),
                                                       (4, Upcaster._changes_5), (5, Upcaster._changes_6),
                                                       (6, Upcaster._changes_7), (7, Upcaster._changes_8),
                                                       (8, Upcaster._changes_9))
# the last version whose events a change above (or the point names of version 7) rewrites
EVENTS_LAST_CHANGED = max(8, *(since for since, _ in _CHANGES))
