"""`teachbus explain LOG [ACTION]`: why the robot learned what it did, from the journal alone.

For a learned action: its script in the seed's Learning State form (name, args, steps,
effects) and, for every step and argument, where it came from (the utterance and its
sequence number) and why an argument became `?actor`, `?var_N`, a parameter name, or stayed
a constant (seed 000, Table 3, as `engine.goals.learning.generalise` applies it). Everything
is derived from the journal's events and their `cause` chains: `learning_started`,
`step_learned` (it carries the bindings), `action_learned`, `goal_submitted`,
`utterance_parsed`, `references_resolved`.

Learned tasks (seed 002) and learned goals (seed 001) are explained by one function per kind
(`explain_tasks`, `explain_context_goals`): they read the `subsystem_changed` events those
subsystems write, and say "no tasks learned" when there are none.

This module also says what a journal is (`provenance`, `attachments`), which the session
writes into every journal segment so that a log found on a disk explains itself.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path
from typing import Iterable

from engine.journal import Entry
from schemas import events, inputs
from schemas.terms import Predicate, try_parse_term

PROJECT_ROOT = Path(__file__).resolve().parents[2]
LEXICON_PATH = PROJECT_ROOT / "engine" / "nlu" / "lexicon.toml"
TASK_SUBSYSTEMS = ("tasks", "transparency")  # seed 002's subsystems, by the names they may take
CONTEXT_SUBSYSTEMS = ("contexts",)  # seed 001's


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
    try:
        import tomllib

        declared = tomllib.loads(data.decode()).get("settings", {}).get("version")
    except (ValueError, UnicodeDecodeError):
        declared = None
    return f"{declared} ({digest})" if declared else digest


def _scene_file(scene: str) -> Path | None:
    if not scene:
        return None
    from adapters.sim.scene import resolve_scene_path

    path = resolve_scene_path(scene)
    return path if path.is_file() else None


def provenance(scene: str, script: Path | None = None) -> dict[str, str]:
    """Metadata for a new journal segment (the seed and the scene name come with the session)."""
    meta = {"git_revision": git_revision(), "lexicon_version": lexicon_version()}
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


# --- progress on large journals ----------------------------------------------------------
PROGRESS_MIN_RECORDS = 20_000  # below this a replay is quick enough to need no bar
PROGRESS_CHUNK = 1_000


class Tracked(list):
    """The entries of a journal, showing a `rich` progress bar on stderr the first time they
    are iterated (folding, `replay --check`); later iterations are plain. A drop-in for the
    list `app.fold_entries` and `replay.check.check` take."""

    def __init__(self, entries, description: str, console=None) -> None:
        super().__init__(entries)
        self.description = description
        self.console = console
        self._shown = False

    def __iter__(self):
        if self._shown:
            yield from super().__iter__()
            return
        self._shown = True
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        console = self.console or Console(stderr=True)
        columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
        with Progress(*columns, console=console, transient=True) as bar:
            task = bar.add_task(self.description, total=len(self))
            for i, entry in enumerate(super().__iter__(), 1):
                if i % PROGRESS_CHUNK == 0:
                    bar.update(task, completed=i)
                yield entry
            bar.update(task, completed=len(self))


def tracked(entries: list[Entry], description: str = "replaying", force: bool = False, console=None) -> list[Entry]:
    """`entries` with a progress bar when the journal is large and stderr is a terminal."""
    import sys

    if force or (len(entries) >= PROGRESS_MIN_RECORDS and sys.stderr.isatty()):
        return Tracked(entries, description, console)
    return entries


# --- reading the journal -----------------------------------------------------------------
class Journal:
    """The entries of a journal, indexed by sequence number and by cause."""

    def __init__(self, entries: list[Entry]) -> None:
        self.entries = entries
        self.by_seq = {e.seq: e for e in entries}
        self.position = {e.seq: i for i, e in enumerate(entries)}
        self.agents: set[str] = set()
        self.refs: dict[str, str] = {}  # reference id -> entity (object_0 -> knife)
        self._index()

    def _index(self) -> None:
        selected: dict[int, events.ActionSelected] = {}
        for e in self.entries:
            r = e.record
            if isinstance(r, inputs.Input) and isinstance(r.body, (inputs.Capabilities, inputs.Percepts)):
                self.agents.update(a.id for a in r.body.agents)
            elif isinstance(r, events.ReferenceGrounded):
                self.refs[r.ref] = r.entity
            elif isinstance(r, events.ActionSelected) and not r.script:
                selected[r.goal_id] = r
            elif isinstance(r, events.ActionRequested) and r.goal_id in selected:
                chosen = selected.pop(r.goal_id)
                term = try_parse_term(chosen.action.partition(".")[2])
                if isinstance(term, Predicate) and len(term.args) == len(r.args):
                    for ref, value in zip((str(a) for a in term.args), r.args):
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


def _step_parts(text: str) -> tuple[str, str, tuple[str, ...]]:
    """'?actor.moveObject(?object,up)' -> ('?actor', 'moveObject', ('?object', 'up'))."""
    actor, _, call = text.partition(".")
    term = try_parse_term(call)
    if isinstance(term, Predicate):
        return actor, term.name, tuple(str(a) for a in term.args)
    return actor, call, ()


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
            term = try_parse_term(goal.goal) if isinstance(goal, events.GoalSubmitted) else None
            if isinstance(term, Predicate) and term.name == "startActionLearning" and term.args:
                term = term.args[0]  # the action being learned, as the teacher asked for it
            open_states.append({
                "name": r.name, "inputs": list(r.args), "depth": r.depth, "started_seq": e.seq,
                "goal": str(term) if term is not None else "",
                "taught_by": _where(journal, r.cause), "steps": [],
                "names": {"?actor": r.args[0]} if r.args else {},
                "named_at": {"?actor": {"seq": e.seq, "why": "the learning state's actor: the first argument of the goal"}},
            })
        elif isinstance(r, events.StepLearned) and open_states:
            state = next((s for s in reversed(open_states) if s["name"] == r.name), open_states[-1])
            state["steps"].append(_explain_step(journal, state, e))
        elif isinstance(r, events.ActionLearned) and open_states:
            index = next((i for i in range(len(open_states) - 1, -1, -1) if open_states[i]["name"] == r.name), len(open_states) - 1)
            state = open_states.pop(index)
            done.append(_finish(journal, state, e))
        elif isinstance(r, events.LearningAbandoned) and open_states:
            index = next((i for i in range(len(open_states) - 1, -1, -1) if open_states[i]["name"] == r.name), None)
            if index is not None:
                open_states.pop(index)
    return done


def _finish(journal: Journal, state: dict, e: Entry) -> dict:
    from engine.goals import scripts

    r: events.ActionLearned = e.record
    try:
        script = scripts.parse_script(r.script)
        args, effects, steps = list(script.args), list(script.effects), scripts.steps_seed_form(script.body)
        params = list(script.params)
    except (scripts.ScriptSyntaxError, ValueError):
        args, effects, steps, params = [], [], [], []
    return {
        "name": r.name, "params": params, "args": args, "steps_seed_form": steps, "effects": effects,
        "script": r.script, "learned_seq": e.seq, "ended_by": _where(journal, r.cause),
        "goal": state["goal"], "inputs": state["inputs"], "depth": state["depth"], "started_seq": state["started_seq"],
        "taught_by": state["taught_by"], "steps": state["steps"],
    }


def _explain_step(journal: Journal, state: dict, e: Entry) -> dict:
    r: events.StepLearned = e.record
    actor, name, args = _step_parts(r.step)
    goal_id = journal.goal_of_step(e)
    cause = journal.record(r.cause)
    if goal_id is not None:
        source = {"kind": "goal", "goal": journal.record(goal_id).goal, "goal_seq": goal_id, **_where(journal, goal_id)}
    elif isinstance(cause, events.GoalSubmitted) and cause.goal.startswith("endActionLearning("):
        learned = next((x for x in journal.before(e)
                        if isinstance(x.record, events.ActionLearned) and x.record.name == name), None)
        source = {"kind": "sub-action", "goal": cause.goal, "goal_seq": r.cause, **_where(journal, r.cause),
                  "learned_seq": learned.seq if learned else None}
    else:
        source = {"kind": "other", **_where(journal, r.cause)}
    before = dict(state["names"])
    bindings = dict(r.bindings)
    explained = []
    for position, token in enumerate((actor,) + args):
        explained.append(_explain_arg(journal, state, before, bindings, position, token, e.seq, source))
    for token, value in bindings.items():
        if token not in state["names"]:
            state["names"][token] = value
            state["named_at"][token] = {"seq": e.seq, "step": len(state["steps"]) + 1, "utterance": source.get("utterance")}
    return {"seq": e.seq, "step": r.step, "seed_form": " ".join((name, actor) + args), "source": source,
            "resolved": journal.resolution(source["utterance"]["seq"]) if source.get("utterance") else {},
            "args": explained}


def _explain_arg(journal: Journal, state: dict, before: dict, bindings: dict, position: int, token: str,
                 seq: int, source: dict) -> dict:
    role = "actor" if position == 0 else f"argument {position}"
    goal = state["goal"] or f"{state['name']}({','.join(state['inputs'])})"
    if not token.startswith("?"):
        return {"position": role, "name": token, "value": token, "kind": "constant",
                "why": f"{token} is neither an agent nor one of the values {goal} was taught with "
                       f"({', '.join(state['inputs'])}), so it stays a constant"}
    value = bindings.get(token, before.get(token, ""))
    shown = journal.entity(value)
    if token in before:
        named = state["named_at"].get(token, {})
        if token == "?actor" and named.get("step") is None:
            why = f"{shown} is the actor of the learning state: the first argument of {goal}, named ?actor when learning began"
        else:
            where = f" at step {named['step']} (seq {named['seq']})" if named.get("step") else ""
            why = f"{shown} was already named {token}{where}, so the step uses that name"
        return {"position": role, "name": token, "value": value, "kind": "known", "why": why, "named_at": named}
    if value in journal.agents or position == 0:
        if token.startswith("?var_"):
            why = (f"{shown} is an agent other than {before.get('?actor', 'the actor')} (already ?actor), "
                   f"so it becomes a new variable {token}")
        else:
            why = f"{shown} is an agent not yet named; it takes the step's parameter name {token}"
        kind = "agent"
    elif value in state["inputs"]:
        k = state["inputs"].index(value) + 1
        if token.startswith("?var_"):
            why = (f"{shown} equals argument {k} of {goal}; the step's parameter name was already taken by "
                   f"another value, so it gets a fresh variable {token}")
        else:
            why = f"{shown} equals argument {k} of {goal}, so it is named after the step's parameter, {token}"
        kind = "input"
    else:
        why = f"{shown} is named {token}"
        kind = "named"
    return {"position": role, "name": token, "value": value, "kind": kind, "why": why,
            "mentioned": source.get("utterance")}


# --- hooks for the other learners --------------------------------------------------------
def _subsystem_changes(journal: Journal, subsystems: Iterable[str], words: tuple[str, ...]) -> list[dict]:
    out = []
    for e in journal.entries:
        r = e.record
        if isinstance(r, events.SubsystemChanged) and r.subsystem in subsystems and any(w in r.change for w in words):
            try:
                payload = json.loads(r.payload)
            except ValueError:
                payload = r.payload
            out.append({"seq": e.seq, "subsystem": r.subsystem, "change": r.change, "payload": payload,
                        "source": _where(journal, r.cause)})
    return out


def explain_tasks(journal: Journal) -> list[dict]:
    """Seed 002: tasks learned from demonstration (goals, plans), as their subsystem journals them."""
    return _subsystem_changes(journal, TASK_SUBSYSTEMS, ("learned", "plan", "goal"))


def explain_context_goals(journal: Journal) -> list[dict]:
    """Seed 001: goals learned as sequences of contexts, as their subsystem journals them."""
    return _subsystem_changes(journal, CONTEXT_SUBSYSTEMS, ("learned", "goal", "context"))


def explain(entries: list[Entry], action: str | None = None, metadata: dict[str, str] | None = None) -> dict:
    journal = Journal(entries)
    actions = learned_actions(journal)
    if action is not None:
        actions = [a for a in actions if a["name"] == action]
    return {"journal": dict(metadata or {}), "actions": actions, "tasks": explain_tasks(journal),
            "context_goals": explain_context_goals(journal)}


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
    out += ["  " + line for line in learning_state_text(action)]
    out.append(f"  taught from {_said(action['taught_by'])}: goal {action['goal']}; "
               f"learning state opened at seq {action['started_seq']} (depth {action['depth']}) "
               f"with the values {', '.join(action['inputs'])}")
    for i, step in enumerate(action["steps"], 1):
        src = step["source"]
        if src["kind"] == "sub-action":
            origin = (f"the action {_step_parts(step['step'])[1]} learned at seq {src.get('learned_seq')}, "
                      f"ended by {_said(src)}")
        else:
            origin = f"{_said(src)} -> goal {src.get('goal', '?')}"
        resolved = ", ".join(f"{k} = {v}" for k, v in step["resolved"].items())
        out.append(f"  step {i}: {step['seed_form']}   (step_learned seq {step['seq']})")
        out.append(f"    from {origin}" + (f"; resolved {resolved}" if resolved else ""))
        for arg in step["args"]:
            out.append(f"    {arg['name']:<10} {arg['position']}: {arg['why']}")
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
            out.append("    " + json.dumps(item["payload"], sort_keys=True))
    return "\n".join(out).rstrip() + "\n"


def run(args: argparse.Namespace) -> int:
    from engine.cli import inspect as inspecting

    read = inspecting._read(args.log)
    report = explain(tracked(read.entries, "explaining"), args.action, read.metadata)
    if args.action is not None and not report["actions"]:
        learned = sorted({a["name"] for a in learned_actions(Journal(read.entries))})
        raise inspecting.UserError(f"no action {args.action!r} was learned in {args.log}"
                                   f" (learned: {', '.join(learned) or 'none'})")
    if args.json:
        print(json.dumps(report, sort_keys=True))
    else:
        print(text(report), end="")
    return 0
