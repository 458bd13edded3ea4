"""Questions about the robot's own past, answered from the journal's events (issue 27.3): what it
did ("What have you done so far?"), and why it did something ("Why did you grasp the knife?"),
from the recorded provenance: the goal a primitive was requested under, the learned steps that
lead from that goal to it, and the utterance the goal was asked for in. What it learned and how
it does something stay `answers.learned` and `answers.know_how`.
"""

from __future__ import annotations

from typing import NamedTuple

from engine.dialogue import memory
from engine.goals import phrases, placing
from engine.wording import generate
from schemas.scripts import IfElse, RepeatUntil, Step
from schemas.terms import Predicate, Term

LAST = "last"  # askWhy(last): "why did you do that?"
ANY = "?any"  # an action that fits every one done (what was done last with an object)
ENGINE = "engine"  # the goals the engine submits itself (a full hand put down first)
MAX_DEPTH = 8
KEPT_IN_ANSWER = 8  # the newest goals a "what have you done" answer lists
_IRREGULAR = {"find": "found", "put": "put", "take": "took", "hold": "held", "give": "gave", "bring": "brought",
              "set": "set", "get": "got", "go": "went", "do": "did", "lift": "lifted", "let": "let", "make": "made",
              "see": "saw", "show": "showed", "say": "said"}


def past(phrase: str) -> str:
    """The past tense of a verb phrase's first word: 'grasp the cup' -> 'grasped the cup'."""
    first, _, rest = phrase.partition(" ")
    if first in _IRREGULAR:
        word = _IRREGULAR[first]
    elif first.endswith("e"):
        word = first + "d"
    elif first.endswith("y") and first[-2:-1] not in "aeiou":
        word = first[:-1] + "ied"
    else:
        gerund = generate.ing(first)  # grab -> grabbing: the doubled consonant is the past's too
        word = gerund[:-3] + "ed"
    return f"{word} {rest}".strip()


class Asked(NamedTuple):
    """A goal of the robot's, as the person asked for it."""

    goal: Term
    by: str
    text: str  # the words it was asked for in ("" when not remembered)
    status: str


def _records(view) -> list:
    return sorted(getattr(view.goals, "records", {}).values(), key=lambda r: r.goal_id)


def _asked(view, record) -> Asked:
    return Asked(record.goal, record.by, memory.text_of(view.memory, record.utterance), record.status)


def _words(view, goal: Term) -> str:
    """A goal in words, as the robot says it: 'pass you the knife', 'put the cup on the plate'."""
    if not isinstance(goal, Predicate):
        return str(goal)
    return phrases.verb_phrase(view.name, goal.name, [str(a) for a in goal.args[1:]])


def _mine(view) -> list:
    """The goals the robot pursued for people, ended (not the lessons' bookkeeping)."""
    return [r for r in _records(view) if r.by != ENGINE and r.announce != "now" and r.status != "active"
            and not (isinstance(r.goal, Predicate) and r.goal.name in ("startActionLearning", "endActionLearning"))]


def _outcome(view, record) -> str:
    words = _words(view, record.goal)
    if record.status == "succeeded":
        return past(words)
    if record.status == "failed":
        return f"tried to {words}, but could not"
    return f"began to {words}, and stopped"


def last_done(view) -> str:
    """The newest goal the robot ended, in words ('grasped the blue cup'); '' when none."""
    mine = _mine(view)
    return _outcome(view, mine[-1]) if mine else ""


def done(view) -> str:
    """'What have you done so far?': the robot's goals in order, what came of each."""
    mine = _mine(view)
    if not mine:
        return "I have not done anything yet."
    said = [_outcome(view, record) for record in mine[-KEPT_IN_ANSWER:]]
    before = len(mine) - KEPT_IN_ANSWER
    earlier = f"Before that, {before} {'thing' if before == 1 else 'things'} more. " if before > 0 else ""
    return f"{earlier}So far I have {_listing(said)}."


def why(view, asked: Term) -> str:
    """'Why did you grasp the knife?': the newest thing the robot did that fits the question, the
    learned steps that led to it, and who asked for it in which words."""
    found = _newest_fitting(view, asked)
    if found is None:
        what = "that" if str(asked) == LAST else past(_words(view, asked))
        instead = _newest_with_object(view, asked)
        if instead is not None:  # "why did you move the red block?" when it was put on the plate
            return f"I did not {_words(view, asked)} as such; " + _because(view, *instead)
        return f"I do not remember that I {what}."
    return _because(view, *found)


def _because(view, record, chain, step_words: str) -> str:
    """'I grasped the knife as a step of how I pass, as you taught me; you asked me to ... .'"""
    ask = _asked(view, record)
    did = past(step_words)
    if ask.by == ENGINE:
        return f"I {did} to have my hand free: you asked me to take something else, and I have one hand."
    quoted = ask.text.strip().rstrip(".!")
    said = f", when you said '{quoted}'" if quoted else ""
    who = "you" if ask.by == view.speaker else view.name(ask.by)
    if not chain:
        return f"I {did} because {who} asked me to{said}."
    inner, *outer = chain
    steps = "".join(f", which is a step of how I {generate.verb(name)}" for name in outer)
    return (f"I {did} as a step of how I {generate.verb(inner)}, as you taught me{steps}; "
            f"{who} asked me to {_words(view, ask.goal)}{said}.")


def did(view, asked: Term) -> str:
    """'Did you grab the knife?', 'have you moved the cup?': from the journal, what came of it, and
    who asked for it; when it did not, what it did with that object instead."""
    found = _newest_fitting(view, asked)
    if found is None:
        instead = _newest_with_object(view, asked)
        no = f"No, I have not {participle(_words(view, asked))}"
        if instead is not None:
            record, _, step_words = instead
            return f"{no}; I {past(step_words)}{_when_asked(view, record)}."
        return f"{no}."
    record, _, step_words = found
    if record.status == "failed":
        return f"I tried to {step_words}{_when_asked(view, record)}, but could not."
    if record.status == "cancelled":
        return f"I began to {step_words}{_when_asked(view, record)}, but stopped."
    if record.status == "active":
        return f"I am {generate.ing(step_words.split()[0])} {' '.join(step_words.split()[1:])} now.".replace("  ", " ")
    return f"Yes, I {past(step_words)}{_when_asked(view, record)}."


def when(view, asked: Term) -> str:
    """'When did you grab the knife?': how long ago (the journal's time), and the words it was asked for in."""
    found = _newest_fitting(view, asked)
    if found is None:
        return f"I have not {participle(_words(view, asked))}."
    record, _, step_words = found
    times = [d.time_ns for d in view.memory.done if d.goal_id == record.goal_id and d.time_ns]
    ago = _ago(view.now_ns - times[-1]) if times and view.now_ns >= times[-1] else ""
    return f"I {past(step_words)}{' ' + ago if ago else ''}{_when_asked(view, record)}."


def _ago(ns: int) -> str:
    seconds = round(ns / 1e9)
    if seconds < 2:
        return "just now"
    if seconds < 120:
        return f"{seconds} seconds ago"
    return f"{round(seconds / 60)} minutes ago"


def _when_asked(view, record) -> str:
    """', when you said 'Grab the knife'' (the words the goal was asked for in), or ''."""
    ask = _asked(view, record)
    quoted = ask.text.strip().rstrip(".!")
    if not quoted or ask.by == ENGINE:
        return ""
    who = "you" if ask.by == view.speaker else view.name(ask.by)
    return f", when {who} said '{quoted}'"


def participle(phrase: str) -> str:
    """The past participle of a verb phrase's first word: 'take the cup' -> 'taken the cup'."""
    first, _, rest = phrase.partition(" ")
    from engine.nlu import morphology  # lemminflect's tables; the dialogue decides, a journal is never read here

    forms = morphology.lemminflect_module().getInflection(first, tag="VBN")
    return f"{forms[0]} {rest}".strip() if forms else past(phrase)


def _newest_with_object(view, asked: Term):
    """What the robot did last with the object a question names, whatever the action."""
    if not isinstance(asked, Predicate) or asked.arity < 2:
        return None
    return _newest_fitting(view, Predicate(ANY, asked.args))


def how(view, asked: Term) -> str:
    """'How did you do it?', 'how did you put the block on the plate?': the primitives the robot
    asked the world for under the goal, in order, from the journal's events."""
    found = _newest_fitting(view, asked)
    if found is None:
        return "I have not done anything yet." if str(asked) == LAST else (
            f"I do not remember that I {past(_words(view, asked))}.")
    record = found[0]
    steps = [d for d in view.memory.done if d.goal_id == record.goal_id and d.actor == view.robot]
    goal = _words(view, record.goal)
    said = [past(phrases.verb_phrase(view.name, d.name, list(d.args))) for d in steps]
    if len(said) <= 1:
        return f"I {past(goal)}: I asked my arm to do it in one step." if said else f"I {past(goal)}."
    return f"To {goal}, I {_listing(said[:-1])} and then {said[-1]}."


def _newest_fitting(view, asked: Term):
    """(goal record, learned actions from the goal down to the step, the step in words) of the
    newest thing done that fits `asked` (an action, its object a reference; or `last`)."""
    records = {r.goal_id: r for r in _records(view)}
    for d in reversed(view.memory.done):
        record = records.get(d.goal_id)
        if record is None or d.actor != view.robot:
            continue
        if _fits(view, asked, d.name, d.args):
            goal = record.goal
            chain = _chain(view, goal, d.name) if isinstance(goal, Predicate) and goal.name != d.name else ()
            return record, chain, phrases.verb_phrase(view.name, d.name, list(d.args))
    for record in reversed(list(records.values())):  # a goal with no primitive of its own (putObject)
        goal = record.goal
        if record.by != view.speaker and record.by != ENGINE or not isinstance(goal, Predicate):
            continue
        if record.status != "active" and _fits(view, asked, goal.name, tuple(str(a) for a in goal.args[1:])):
            return record, (), _words(view, goal)
    return None


def _fits(view, asked: Term, name: str, args: tuple[str, ...]) -> bool:
    if str(asked) == LAST:
        return True
    if not isinstance(asked, Predicate) or not (asked.name == ANY or _same_action(asked.name, name)):
        return False
    wanted = [view.entity(str(a)) for a in asked.args[1:2]]
    return not wanted or wanted[0] is None or any(view.entity(a) == wanted[0] for a in args)


def _same_action(asked: str, done_: str) -> bool:
    """A question's action and a done one are the same, counting a put as the world's place."""
    return asked == done_ or {asked, done_} == {placing.PUT, placing.PLACE}


def _chain(view, goal: Predicate, primitive: str) -> tuple[str, ...]:
    """The learned actions from the goal's action down to the one whose step is `primitive`."""
    scripts = getattr(view.goals, "scripts", {})

    def down(name: str, depth: int) -> tuple[str, ...] | None:
        script = scripts.get(name)
        if script is None or depth == 0:
            return None
        for step in _steps(script.body):
            if step.name == primitive:
                return (name,)
            below = down(step.name, depth - 1)
            if below is not None:
                return below + (name,)
        return None

    return down(goal.name, MAX_DEPTH) or ()


def _steps(nodes) -> list[Step]:
    out: list[Step] = []
    for node in nodes:
        if isinstance(node, Step):
            out.append(node)
        elif isinstance(node, IfElse):
            out.extend(_steps(node.then) + _steps(node.otherwise))
        elif isinstance(node, RepeatUntil):
            out.extend(_steps(node.body))
    return out


def _listing(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]
