"""`teachbus explain LOG [ACTION]`: why the robot learned what it did, from the journal alone.

For a learned action: its script in the seed's Learning State form (name, args, steps,
effects) and, for every step and argument, where it came from (the utterance and its
sequence number) and the rule of seed 000's Table 3 that named each argument (known, agent,
input, constant; and whether a fresh ?var_N was made), as `step_learned` records it: the
rules are applied once, by `engine.goals.learning.generalise`, and only read here. Everything
is read from the journal's events and their `cause` chains: `learning_started`, `step_learned`
(its `arguments`), `action_learned` (its `definition`), `goal_submitted`, `utterance_parsed`, `references_resolved`.

Learned tasks (seed 002) and learned goals (seed 001) are explained by one function per kind
(`explain_tasks`, `explain_context_goals`): they read the typed events those subsystems write
(`task_demonstration_ended`, `task_goal_clarified`; `contexts_learned` and the carrying out of
a goal), and say "no tasks learned" when there are none.

This module also says what a journal is (`provenance`, `attachments`), which the session
writes into every journal segment so that a log found on a disk explains itself.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
from pathlib import Path
from typing import Iterable

import msgspec

from engine.cli.reading import UserError, tracked
from engine.cli.reading import read as read_journal
from engine.journal import Entry
from schemas import events, inputs
from schemas.execution import TaughtStep
from schemas.terms import Constant, Predicate, Variable
from schemas.scripts import node_text, steps_seed_form, to_text

PROJECT_ROOT = Path(__file__).resolve().parents[2]
LEXICON_PATH = PROJECT_ROOT / "engine" / "nlu" / "lexicon.toml"


# --- provenance: what a journal is -------------------------------------------------------
def git_revision(root: Path = PROJECT_ROOT) -> str:
    """The commit checked out in `root`, read from `.git` (no git process); "" if unknown."""
    git = root / ".git"
    try:
        if git.is_file():  # a worktree: "gitdir: <path>"
            git = Path(git.read_text().split(":", 1)[1].strip())
        head = (git / "HEAD").read_text().strip()
        if not head.startswith("ref:"):
            return head
        ref = head.split(":", 1)[1].strip()
        for base in (git, Path((git / "commondir").read_text().strip()) if (git / "commondir").exists() else git):
            base = base if base.is_absolute() else git / base
            if (base / ref).is_file():
                return (base / ref).read_text().strip()
            packed = base / "packed-refs"
            if packed.is_file():
                for line in packed.read_text().splitlines():
                    if line.endswith(" " + ref):
                        return line.split(" ", 1)[0]
    except OSError:
        return ""
    return ""


def lexicon_version(path: Path = LEXICON_PATH) -> str:
    """The lexicon's `[settings] version` if it declares one, and always its content hash."""
    try:
        data = path.read_bytes()
    except OSError:
        return ""
    digest = "sha256:" + hashlib.sha256(data).hexdigest()[:16]
    declared = _declared_version(digest, data)
    return f"{declared} ({digest})" if declared else digest


@functools.lru_cache(maxsize=8)
def _declared_version(digest: str, data: bytes) -> str | None:
    """The `[settings] version` of a lexicon's bytes, parsed once per content (`digest`): each new
    journal asked again, and parsing the 160 KB lexicon took 20 ms of a tabletop trial's 0.3 s of CPU."""
    try:
        import tomllib

        return tomllib.loads(data.decode()).get("settings", {}).get("version")
    except (ValueError, UnicodeDecodeError):
        return None


def _scene_file(scene: str) -> Path | None:
    if not scene:
        return None
    from adapters.sim.scene import resolve_scene_path

    path = resolve_scene_path(scene)
    return path if path.is_file() else None


def provenance(scene: str, script: Path | None = None) -> dict[str, str]:
    """Metadata for a new journal segment (the seed and the scene name come with the session)."""
    from engine.cli import relations_view

    meta = {"git_revision": git_revision(), "lexicon_version": lexicon_version(),
            relations_view.METADATA_KEY: relations_view.recorded_models()}
    scene_file = _scene_file(scene)
    if scene_file is not None:
        meta["scene_file"] = str(scene_file)
    if script is not None:
        meta["script"] = str(script)
    return meta


def attachments(scene: str, script: Path | None = None) -> list[tuple[str, str, bytes]]:
    """(name, media type, bytes) of the scene file and the session script, for the journal."""
    out = []
    scene_file = _scene_file(scene)
    if scene_file is not None:
        out.append((f"scene/{scene_file.name}", "application/toml", scene_file.read_bytes()))
    if script is not None and Path(script).is_file():
        out.append((f"script/{Path(script).name}", "text/plain", Path(script).read_bytes()))
    return out


# --- reading the journal -----------------------------------------------------------------
class Journal:
    """The entries of a journal, indexed by sequence number and by cause."""

    def __init__(self, entries: list[Entry]) -> None:
        self.entries = entries
        self.by_seq = {e.seq: e for e in entries}
        self.position = {e.seq: i for i, e in enumerate(entries)}
        self.refs: dict[str, str] = {}  # reference id -> entity (object_0 -> knife)
        self._index()

    def _index(self) -> None:
        selected: dict[int, events.ActionSelected] = {}
        for e in self.entries:
            r = e.record
            if isinstance(r, events.ReferenceGrounded):
                self.refs[r.ref] = r.entity
            elif isinstance(r, events.ActionSelected) and not r.script:
                selected[r.goal_id] = r
            elif isinstance(r, events.ActionRequested) and r.goal_id in selected:
                chosen = selected.pop(r.goal_id)
                if len(chosen.action.args) == len(r.args):
                    for ref, value in zip(chosen.action.values()[1:], r.args):
                        if ref != value:
                            self.refs.setdefault(ref, value)

    def record(self, seq: int):
        entry = self.by_seq.get(seq)
        return entry.record if entry is not None else None

    def utterance_of(self, seq: int) -> dict | None:
        """The utterance at the root of `seq`'s cause chain."""
        seen = set()
        while seq and seq not in seen:
            seen.add(seq)
            r = self.record(seq)
            if r is None:
                return None
            if isinstance(r, inputs.Input):
                if isinstance(r.body, inputs.Utterance):
                    return {"seq": seq, "speaker": r.body.speaker, "text": r.body.text}
                return None
            seq = r.cause
        return None

    def resolution(self, utterance_seq: int) -> dict[str, str]:
        """What the utterance's referring expressions were resolved to (X -> object_0)."""
        for e in self.entries:
            if isinstance(e.record, events.ReferencesResolved) and e.record.cause == utterance_seq:
                return dict(e.record.bindings)
        return {}

    def before(self, entry: Entry) -> Iterable[Entry]:
        """The entries before `entry`, nearest first."""
        return reversed(self.entries[: self.position[entry.seq]])

    def goal_of_step(self, step: Entry) -> int | None:
        """The goal (its id, the seq of its `goal_submitted`) whose success made this step:
        the `goal_succeeded` just before it with the same cause."""
        for e in self.before(step):
            if e.seq < step.record.cause:
                break
            if isinstance(e.record, events.GoalSucceeded) and e.record.cause == step.record.cause:
                return e.record.goal_id if isinstance(self.record(e.record.goal_id), events.GoalSubmitted) else None
        return None

    def entity(self, value: str) -> str:
        grounded = self.refs.get(value)
        return f"{value} ({grounded})" if grounded and grounded != value else value


def _where(journal: Journal, seq: int) -> dict:
    utterance = journal.utterance_of(seq)
    return {"seq": seq, "utterance": utterance}


def _said(where: dict) -> str:
    u = where.get("utterance")
    return f'{u["speaker"]}: "{u["text"]}" (seq {u["seq"]})' if u else f"record {where.get('seq')}"


# --- learned actions ---------------------------------------------------------------------
def learned_actions(journal: Journal) -> list[dict]:
    """Every action learned in the journal, with its steps and their reasons, in order."""
    open_states: list[dict] = []
    done: list[dict] = []
    for e in journal.entries:
        r = e.record
        if isinstance(r, events.LearningStarted):
            goal = journal.record(r.cause)
            term = goal.goal if isinstance(goal, events.GoalSubmitted) else None
            if isinstance(term, Predicate) and term.name == "startActionLearning" and term.args:
                term = term.args[0]  # the action being learned, as the teacher asked for it
            open_states.append({
                "name": r.name, "inputs": list(r.args), "depth": r.depth, "started_seq": e.seq,
                "goal": str(term) if term is not None else "",
                "taught_by": _where(journal, r.cause), "steps": [], "retracted": [],
                "named_at": {"?actor": {"seq": e.seq, "step": None}} if r.args else {},
            })
        elif isinstance(r, events.StepLearned) and open_states:
            state = next((s for s in reversed(open_states) if s["name"] == r.name), open_states[-1])
            state["steps"].append(_explain_step(journal, state, e))
        elif isinstance(r, events.ConditionalStepLearned) and open_states:
            state = next((s for s in reversed(open_states) if s["name"] == r.name), open_states[-1])
            state["steps"].append(_explain_conditional_step(journal, e))
        elif isinstance(r, events.StepRetracted) and open_states:
            state = next((s for s in reversed(open_states) if s["name"] == r.name), open_states[-1])
            _retract_step(journal, state, e)
        elif isinstance(r, events.ActionForgotten):
            for action in done:
                if action["name"] == r.name and action["forgotten"] is None:
                    action["forgotten"] = {"seq": e.seq, "by": _where(journal, r.cause)}
        elif isinstance(r, events.ActionLearned) and open_states:
            index = next((i for i in range(len(open_states) - 1, -1, -1) if open_states[i]["name"] == r.name), len(open_states) - 1)
            state = open_states.pop(index)
            done.append(_finish(journal, state, e))
        elif isinstance(r, events.LearningAbandoned) and open_states:
            index = next((i for i in range(len(open_states) - 1, -1, -1) if open_states[i]["name"] == r.name), None)
            if index is not None:
                open_states.pop(index)
    return done


def _retract_step(journal: Journal, state: dict, e: Entry) -> None:
    """"Undo that": the last step taught is no longer a step of the action; it is kept, with
    the utterance that took it back, under `retracted`."""
    r: events.StepRetracted = e.record
    text = node_text(r.step)
    index = next((i for i in range(len(state["steps"]) - 1, -1, -1) if state["steps"][i]["step"] in (text, text.replace("\n", "; "))),
                 len(state["steps"]) - 1)
    step = state["steps"].pop(index) if state["steps"] else {"step": text}
    state["retracted"].append({"step": text, "learned_seq": step.get("seq"), "seq": e.seq,
                               "by": _where(journal, r.cause)})


def _finish(journal: Journal, state: dict, e: Entry) -> dict:
    r: events.ActionLearned = e.record
    script = r.definition
    return {
        "name": r.name, "params": list(script.params), "args": list(script.args),
        "steps_seed_form": steps_seed_form(script.body), "effects": [str(e) for e in script.effects],
        "script": to_text(script), "replaced": r.replaced, "learned_seq": e.seq, "ended_by": _where(journal, r.cause),
        "goal": state["goal"], "inputs": state["inputs"], "depth": state["depth"], "started_seq": state["started_seq"],
        "taught_by": state["taught_by"], "steps": state["steps"], "retracted": state["retracted"],
        "forgotten": None,  # {"seq", "by"} once an `action_forgotten` says so
    }


def _explain_conditional_step(journal: Journal, e: Entry) -> dict:
    """A step taught under a goal or a condition ("The goal is that ...", "If ..."): the goal
    that did it (or learned it without doing it), and its condition as the script checks it."""
    r: events.ConditionalStepLearned = e.record
    goal_id = journal.goal_of_step(e) if r.done else next(  # learned without being done: the last such goal asked
        (x.seq for x in journal.before(e)
         if isinstance(x.record, events.GoalSubmitted) and isinstance(x.record.purpose, TaughtStep)
         and not x.record.purpose.done), None)
    source = ({"kind": "goal", "goal": str(journal.record(goal_id).goal), "goal_seq": goal_id, **_where(journal, goal_id)}
              if goal_id is not None else {"kind": "other", **_where(journal, r.cause)})
    done = "done as it was taught" if r.done else (
        "not done as it was taught: the goal held already" if r.taught_as == "goal"
        else "not done as it was taught: its condition did not hold")
    text = node_text(r.definition)
    return {"seq": e.seq, "step": text.replace("\n", "; "), "seed_form": "; ".join(steps_seed_form((r.definition,))),
            "source": source, "resolved": journal.resolution(source["utterance"]["seq"]) if source.get("utterance") else {},
            "args": [], "rules": f"{text.splitlines()[0]} ({'a goal' if r.taught_as == 'goal' else 'a condition'}; {done})"}


def _explain_step(journal: Journal, state: dict, e: Entry) -> dict:
    r: events.StepLearned = e.record
    (actor, *args), name = r.definition.values(), r.definition.name
    goal_id = journal.goal_of_step(e)
    cause = journal.record(r.cause)
    if goal_id is not None:
        source = {"kind": "goal", "goal": str(journal.record(goal_id).goal), "goal_seq": goal_id, **_where(journal, goal_id)}
    elif isinstance(cause, events.GoalSubmitted) and isinstance(cause.goal, Predicate) and cause.goal.name == "endActionLearning":
        learned = next((x for x in journal.before(e)
                        if isinstance(x.record, events.ActionLearned) and x.record.name == name), None)
        source = {"kind": "sub-action", "goal": str(cause.goal), "goal_seq": r.cause, **_where(journal, r.cause),
                  "learned_seq": learned.seq if learned else None}
    else:
        source = {"kind": "other", **_where(journal, r.cause)}
    number = len(state["steps"]) + 1
    explained = [_explain_arg(journal, state, position, argument, source)
                 for position, argument in enumerate(r.arguments)]
    for argument in r.arguments:  # where each name was first given, for the steps after this one
        if argument.rule in ("agent", "input"):
            state["named_at"].setdefault(argument.written, {"seq": e.seq, "step": number})
    return {"seq": e.seq, "step": r.definition.text(), "name": name, "seed_form": " ".join((name, actor, *args)), "source": source,
            "resolved": journal.resolution(source["utterance"]["seq"]) if source.get("utterance") else {},
            "args": explained, "rules": step_rules_text(r)}


def step_rules_text(r: events.StepLearned) -> str:
    """'?actor.graspObject(?object): ?actor = self (known), ?object = object_0 (input)'."""
    step = r.definition.text()
    if not r.arguments:
        return f"{step}: (the journal does not record how its arguments were named)"
    return f"{step}: " + ", ".join(f"{a.written} = {a.value} ({rule_text(a)})" for a in r.arguments)


def rule_text(a: events.NamedArgument) -> str:
    """'input', or 'agent, fresh' when the step's parameter name was taken and a ?var_N was made."""
    return f"{a.rule}, fresh" if a.fresh else a.rule


def _explain_arg(journal: Journal, state: dict, position: int, argument: events.NamedArgument, source: dict) -> dict:
    """One argument as `step_learned` recorded it; `why` only says what its recorded rule means."""
    role = "actor" if position == 0 else f"argument {position}"
    goal = state["goal"] or f"{state['name']}({','.join(state['inputs'])})"
    name, value, rule = argument.written, argument.value, argument.rule
    shown = journal.entity(value)
    out = {"position": role, "name": name, "value": value, "kind": rule, "fresh": bool(argument.fresh)}
    if rule == "known":
        named = state["named_at"].get(name, {})
        out["named_at"] = named
        if named and named.get("step") is None:
            why = f"{shown} is the actor of the learning state: the first argument of {goal}, named {name} when learning began"
        else:
            where = f" at step {named['step']} (seq {named['seq']})" if named else ""
            why = f"{shown} was already named {name}{where}, so the step uses that name"
    elif rule in ("agent", "input"):
        what = "an agent" if rule == "agent" else f"one of the values {goal} was taught with"
        named = (f"the step's parameter name was already taken, so it becomes a new variable {name}"
                 if argument.fresh else f"it takes the step's parameter name {name}")
        why = f"{shown} is {what}, not yet named; {named}"
    else:
        why = f"{shown} is neither an agent nor one of the values {goal} was taught with, so it stays a constant"
        if name != value:
            why += f", kept as its description {name} so that it means the same in another session"
    out["why"] = why
    if rule != "known":
        out["mentioned"] = source.get("utterance")
    return out


# --- the other learners: seed 002's tasks, seed 001's contexts -----------------------------
TASK_EVENTS = (events.TaskDemonstrationEnded, events.TaskGoalClarified)  # a task's learned goal and plan
CONTEXT_EVENTS = (events.ContextsLearned, events.ContextStarted, events.ContextDone, events.ContextPreempted,
                  events.CarryingDone, events.CarryingAbandoned)  # contexts learned, goals carried out (steps cut short)
LONG_FIELDS = ("tables",)  # in the text, said by their size only


def _fields(r: events.Base) -> dict:
    out = msgspec.json.decode(msgspec.json.encode(r))  # as the JSON report holds it: lists, not tuples
    out.pop("cause", None)
    out.pop("kind", None)
    for name in r.__struct_fields__:  # a term (a carrying step) in its text form, as a person reads it
        value = getattr(r, name)
        if isinstance(value, (Predicate, Constant, Variable)):
            out[name] = str(value)
    return out


def _transitions(journal: Journal, subsystem: str, kinds: tuple[type, ...]) -> list[dict]:
    return [{"seq": e.seq, "subsystem": subsystem, "change": events.kind_of(e.record), "payload": _fields(e.record),
             "source": _where(journal, e.record.cause)}
            for e in journal.entries if isinstance(e.record, kinds)]


def explain_tasks(journal: Journal) -> list[dict]:
    """Seed 002: tasks learned from demonstration (their goals and plans, and the goals clarified)."""
    return _transitions(journal, "tasks", TASK_EVENTS)


def explain_context_goals(journal: Journal) -> list[dict]:
    """Seed 001: goals learned as sequences of contexts, and how they were carried out."""
    return _transitions(journal, "contexts", CONTEXT_EVENTS)


def steps_of_others(journal: Journal) -> list[dict]:
    """Seed 000, 3.2: the steps of others the robot followed, each observed (an observer
    saw its effects) or assumed (nothing could observe it), as `step_succeeded` records it. The
    robot is the actor the journal's action requests name."""
    robot = next((e.record.actor for e in journal.entries if isinstance(e.record, events.ActionRequested)), "self")
    scripts = {d.name for e in journal.entries if isinstance(e.record, events.ActionsLoaded) for d in e.record.definitions}
    scripts |= {e.record.name for e in journal.entries if isinstance(e.record, events.ActionLearned)}

    def known(r: events.StepSucceeded) -> str:
        if r.observed:
            return "observed"
        return "followed step by step" if r.step.name in scripts else "assumed"

    return [{"seq": e.seq, "goal_id": e.record.goal_id, "step": e.record.step.text(), "known": known(e.record)}
            for e in journal.entries
            if isinstance(e.record, events.StepSucceeded) and str(e.record.step.actor) != robot]


def explain(entries: list[Entry], action: str | None = None, metadata: dict[str, str] | None = None) -> dict:
    journal = Journal(entries)
    actions = learned_actions(journal)
    if action is not None:
        actions = [a for a in actions if a["name"] == action]
    return {"journal": dict(metadata or {}), "actions": actions, "tasks": explain_tasks(journal),
            "context_goals": explain_context_goals(journal), "steps_of_others": steps_of_others(journal)}


# --- text --------------------------------------------------------------------------------
def learning_state_text(action: dict) -> list[str]:
    lines = ["Learning State", f"Name:    {action['name']}", f"Args:    {' '.join(action['args'])}"]
    for i, step in enumerate(action["steps_seed_form"] or [s["seed_form"] for s in action["steps"]]):
        lines.append(f"{'Steps:   ' if i == 0 else '         '}{step}")
    if action["effects"]:
        lines.append(f"Effects: {', '.join(action['effects'])}")
    return lines


def action_text(action: dict) -> list[str]:
    out = [f"action {action['name']}: learned at seq {action['learned_seq']}, when {_said(action['ended_by'])}"]
    if action.get("forgotten"):
        forgotten = action["forgotten"]
        out.append(f"  forgotten at seq {forgotten['seq']}, when {_said(forgotten['by'])}: it is no longer known")
    out += ["  " + line for line in learning_state_text(action)]
    out.append(f"  taught from {_said(action['taught_by'])}: goal {action['goal']}; "
               f"learning state opened at seq {action['started_seq']} (depth {action['depth']}) "
               f"with the values {', '.join(action['inputs'])}")
    for i, step in enumerate(action["steps"], 1):
        src = step["source"]
        if src["kind"] == "sub-action":
            origin = (f"the action {step['name']} learned at seq {src.get('learned_seq')}, "
                      f"ended by {_said(src)}")
        else:
            origin = f"{_said(src)} -> goal {src.get('goal', '?')}"
        resolved = ", ".join(f"{k} = {v}" for k, v in step["resolved"].items())
        out.append(f"  step {i}: {step['rules']}   (step_learned seq {step['seq']})")
        out.append(f"    from {origin}" + (f"; resolved {resolved}" if resolved else ""))
        for arg in step["args"]:
            out.append(f"    {arg['name']:<10} {arg['position']}: {arg['why']}")
    for taken in action.get("retracted", []):
        out.append(f"  taken back: {taken['step']} (step_learned seq {taken['learned_seq']}), "
                   f"at seq {taken['seq']}, when {_said(taken['by'])}")
    return out


def text(report: dict) -> str:
    out: list[str] = []
    if not report["actions"]:
        out.append("no actions learned")
    for action in report["actions"]:
        out += action_text(action) + [""]
    for title, items, none in (("tasks", report["tasks"], "no tasks learned"),
                               ("goals (contexts)", report["context_goals"], "no context goals learned")):
        if not items:
            out.append(none)
            continue
        out.append(f"{title}:")
        for item in items:
            out.append(f"  seq {item['seq']} {item['subsystem']} {item['change']}, from {_said(item['source'])}")
            shown = {k: (f"<{len(v)} {k}>" if k in LONG_FIELDS and isinstance(v, list) else v)
                     for k, v in item["payload"].items()}
            out.append("    " + json.dumps(shown, sort_keys=True))
    if report["steps_of_others"]:
        out.append("steps of others (observed through their effects, or assumed when nothing can observe them):")
        out += [f"  seq {s['seq']} goal {s['goal_id']}: {s['step']} {s['known']}" for s in report["steps_of_others"]]
    return "\n".join(out).rstrip() + "\n"


def run(args: argparse.Namespace) -> int:
    read = read_journal(args.log)
    report = explain(tracked(read.entries, "explaining"), args.action, read.metadata)
    if args.action is not None and not report["actions"]:
        learned = sorted({a["name"] for a in learned_actions(Journal(read.entries))})
        raise UserError(f"no action {args.action!r} was learned in {args.log}"
                                   f" (learned: {', '.join(learned) or 'none'})")
    if args.json:
        print(json.dumps(report, sort_keys=True))
    else:
        print(text(report), end="")
    return 0
