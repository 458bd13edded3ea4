"""The wordings of interactive task learning, as Rosie's users teach: goals and conditions rather
than steps, and quoted speech.

- "The goal is that the cup is on the plate [and you are not holding the cup]." Inside a lesson,
  each part of the goal the robot can bring about is taught as a step under the goal: the step
  that reaches it (putObject, graspObject, releaseObject), done now unless the goal already
  holds, and each time the learned action is used only when the goal does not hold yet. Outside
  a lesson, the same sentence asks the robot to reach the goal. A part it cannot bring about (a
  colour, a kind) is left out, said in one sentence.
- "If C, then S." C is a state the robot can check ("the cup is on the plate", "the object is a
  block", "you are holding the cup"); inside a lesson S is learned under C (done now when C holds
  now), outside it S is done when C holds. A C it cannot check is refused, naming it.
- 'Say "There is a fire." to the person': the robot speaks, so it is a step like any other; an
  unquoted "say the response", "ask ...", "wait until ...", "wait for X to ...", "interrupt X"
  are refused with their reason; "do the following tasks: A, then B" does each as if said alone
  (a step each, in a lesson), and "do the following tasks." alone asks for them one at a time.

`decide` recognises these forms before the grammar is tried; anything else returns None.
"""

from __future__ import annotations

import re
from typing import NamedTuple

import msgspec

from engine import world
from engine.dialogue import remarks, unlearned
from engine.goals import conditions, learning, placing
from engine.language import acts, checks, context, goal_phrases, table_destination, taking_back
from engine.language.goal_phrases import GOAL
from engine.language.context import Heard, Turn
from engine.language.turn import commands_in_order
from engine.settings import Settings
from engine.wording import generate, lesson_words
from schemas import events
from schemas.execution import TaughtStep
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Term, conjuncts, pred

_END = r"\s*[.!]*\s*$"
IF = re.compile(r"^(?:and\s+|but\s+)?(?:if|whenever)\s+(?P<condition>.+?)(?:\s*,\s*then\s+|\s+then\s+|\s*,\s*)"
                r"(?P<then>.+?)" + _END, re.I)
SAY = re.compile(r"^(?:please\s+)?(?:say|tell)\s+[\"“'](?P<words>[^\"”]+?)[\"”']\s*(?:to\s+(?P<to>.+?))?" + _END, re.I)
SAY_PLAIN = re.compile(r"^(?:please\s+)?say\s+(?P<words>(?!(?:the|a|an|your|my|this|that|what|it)\b)[A-Za-z][A-Za-z ,'-]*?)"
                       r"(?:\s+to\s+(?P<to>.+?))?" + _END, re.I)
SAY_UNQUOTED = re.compile(r"^(?:please\s+)?say\s+(?P<what>(?:the|a|an|your|my|this|that)\s+.+?)(?:\s+to\s+(?P<to>.+?))?"
                          + _END, re.I)
ASK = re.compile(r"^(?:(?:please|then|now|and|next|first)\s+)*(?:ask|query)\s+(?!you\b|(?:the\s+)?robot\s+to\b).+$", re.I)
WAIT = re.compile(r"^(?:(?:please|then|now|and|next|first)\s+)*wait\s+(?:until|till|til|for\s+when)\s+"
                  r"(?P<condition>.+?)" + _END, re.I)
# "Wait for me to take the cup.", "wait for Ada", "wait for the person to hand it over": for
# someone (or something) to act, which the robot cannot watch for as a step
WAIT_FOR = re.compile(r"^(?:(?:please|then|now|and|next|first)\s+)*wait\s+(?P<what>(?:for|while)\s+(?!a\s+(?:bit|"
                      r"moment|second|minute|while)\b).+?)" + _END, re.I)
FOLLOWING = re.compile(r"^(?:please\s+)?(?:do|complete|perform|carry\s+out|execute)\s+(?:the\s+)?following\s*(?:tasks?|steps?|things?)?\s*"
                       r"(?:[.:!,-]+\s*(?P<tasks>\S.*?))?[.:!]*\s*$", re.I)
INTERRUPT = re.compile(r"^(?:please\s+)?interrupt\s+(?P<what>.+?)" + _END, re.I)
# "Repeat the following task for two times.", "repeat these steps until the cup is on the plate",
# "repeat this three times" (Rosie's loops); "repeat that" alone is doing it again (the lexicon's)
REPEAT = re.compile(r"^(?:(?:please|then|now|and|next|first)\s+)*(?:repeat|loop)\s+(?:(?:the\s+)?(?:(?:following|next|these|"
                    r"those|previous|last)(?:\s+\w+)?\s+(?:tasks?|steps?|things?|actions?)|(?:tasks?|steps?|things?|actions?)\s+"
                    r"(?:above|before|so\s+far))(?P<how>\s+.+?)?|(?:this|these|that|it|them)(?:\s+steps?)?(?P<how_it>\s+(?:for\s+)?"
                    r"(?:\w+|\d+)\s+times|\s+twice|\s+thrice|\s+(?:until|till|while|as\s+long\s+as)\s+.+?))" + _END, re.I)

_AND = re.compile(r",?\s+and\s+(?=(?:the|a|an|you|i|it|this|that|my|your)\b)", re.I)
_TO_BE = re.compile(r"^(.+?)\s+to\s+be\s+", re.I)
_NOT = re.compile(r"\b(is|are|am)\s+not\b|\b(isn't|aren't)\b", re.I)
_THE_OBJECT = re.compile(r"\b(?:the\s+(?:object|thing|item))\b", re.I)
_SPEAKABLE = re.compile(r"[^A-Za-z0-9.\- ]")
_LISTENERS = frozenset({"me", "the person", "the human", "the user", "them", "him", "her", "everyone", "everybody",
                        "the people", "us"})

FIND = "findObject"  # the grammar's "if you see X, ...": look for it first
SEEN = "seen"  # the parser's "it is there" ("on the table", "here"): no kind


class Claim(NamedTuple):
    """One state of the world said in a clause, resolved: the condition with reference ids (as
    a step's values are), and the same grounded to entity ids (to check it now)."""

    condition: Term
    grounded: Term
    words: str


class _Unclear(NamedTuple):
    reply: str  # one sentence: which part the robot cannot take


def decide(nlu, state, settings: Settings, seq: int, text: str, speaker: str, commands: frozenset[str]) -> list | None:
    """The events for an utterance in one of these forms, or None when it is in none of them."""
    form = _form(text)
    if form is None:
        return None
    name, match = form
    if name == "if" and _form(match["then"]) is None and remarks.is_remark(match["then"]):
        # "If you don't see it, it might be in the box.": advice, no step (but "then the goal is that ...")
        return None
    robot_name = settings.robot_name
    agents = _agent_names(state, settings.robot)
    out: list = [events.UtteranceParsed(cause=seq, speaker=speaker, text=text, ok=True)]
    turn = Turn(nlu, state, settings, seq, speaker, commands, out)
    turn.heard = Heard(text, robot_name, agents, (), (), 1)
    if name == "if" and not _is_claim(nlu.parse(_sentence(match["condition"]), speaker, robot_name, agents)):
        parsed = nlu.parse(text, speaker, robot_name, agents)
        if _looks_first(parsed):  # "If you see the knife, grab it.": the grammar's own (look for it first)
            return out if _not_looked_for(turn, parsed.parts) else None
    _HANDLERS[name](turn, match)
    if name == "following" and not match["tasks"]:  # an answer: the lesson goes on with the tasks
        return out
    return out + unlearned.note(state, seq, speaker, Constant(name), out)


def _not_looked_for(turn: Turn, parts) -> bool:
    """'If you see the cup, then throw it away.' with an action the robot has not got: the looking
    is only for that action, so neither is done, and it says so in one sentence (True)."""
    unknown = [p for p in parts[1:] if not checks.known_or_asked(turn, p)]
    if not unknown:
        return False
    said = conjuncts(parts[0].args[2])[1:]
    kind = next((p.name for p in said if isinstance(p, Predicate) and p.arity == 1
                 and p.name not in ("definite", "indefinite")), "")
    refs, found = turn.nlu.resolve(_refs(turn), parts[0], turn.speaker)
    if kind and any(isinstance(p, Predicate) and p.name == "indefinite" for p in said):
        thing = generate.indefinite(kind.split("_"))  # "if you see a block": any block, not the one found
    elif found.status == "resolved" and found.bindings:
        thing = context.describer(turn, refs)(next(iter(found.bindings.values())))
    else:
        thing = "it"
    verbs = " or ".join(dict.fromkeys(generate.verb(acts.core_name(p)) for p in unknown))
    turn.say(lesson_words.not_looked_for(verbs, thing))
    return True


def _looks_first(parsed) -> bool:
    """Whether the grammar took the utterance as looking for a thing, then acting on it."""
    return parsed.ok and len(parsed.parts or ()) > 1 and acts.core_name(parsed.parts[0]) == FIND


def _form(text: str) -> tuple[str, re.Match] | None:
    text = text.strip()
    for name, pattern in _FORMS:
        match = pattern.match(text)
        if match is not None:
            return name, match
    return None


# --- goals -------------------------------------------------------------------------------------
def _goal(turn: Turn, match: re.Match, refs: ReferenceState | None = None) -> None:
    """`refs`: those a condition's clause was resolved with ("if the red block is a block, then the
    goal is that it is on the plate": "it" is the red block); else the turn's own."""
    refs = _refs(turn) if refs is None else refs
    claims: list[Claim] = []
    goal, keeping = goal_phrases.kept(match["goal"])  # "the cup is always on the plate": reached, not watched
    for clause in _AND.split(goal):
        refs, claim = _claim(turn, refs, clause)
        if isinstance(claim, _Unclear):
            turn.say(claim.reply)
            return
        claims.append(claim)
    reachable = [c for c in claims if _reaching(turn, c.condition) is not None]
    if not reachable:
        turn.say(lesson_words.cannot_bring_about(_and(c.words for c in claims)))
        return
    for claim in claims:
        if claim not in reachable:
            turn.say(lesson_words.left_out_of_goal(claim.words))
    lesson = _lesson(turn)
    if keeping:
        turn.say(goal_phrases.kept_note(keeping, generate.verb(lesson.name) if lesson else None))
    mark = len(turn.out)
    for claim in reachable:
        holds = _holds_now(turn, claim.grounded)
        if lesson is None and holds:
            turn.say(lesson_words.goal_met(claim.words))
            continue
        purpose = TaughtStep(learning.GOAL, claim.condition, done=not holds) if lesson else ""
        turn.out.append(events.GoalSubmitted(cause=turn.seq, goal=_reaching(turn, claim.condition),
                                             by=turn.speaker, purpose=purpose))
    taking_back.put_down_first(turn, refs, mark)  # one hand: what it holds is set down first, never a step


def _reaching(turn: Turn, condition: Term) -> Term | None:
    """The robot's step that makes a goal true: put X on Y, grasp X, release X; None if none does."""
    robot = Constant("self")
    if not isinstance(condition, Predicate):
        return None
    if table_destination.is_state(condition):  # "the goal is that the cup is on the table"
        return table_destination.reaching(condition)
    if condition.name == "related" and condition.arity == 3 and str(condition.args[0]) in placing.RELATIONS:
        relation, obj, reference = condition.args
        return Predicate(placing.PUT, (robot, obj, relation, reference))
    if condition.name == "holding" and condition.arity == 2 and str(condition.args[0]) == "self":
        return Predicate("graspObject", (robot, condition.args[1]))
    inner = condition.args[0] if condition.name == "not" and condition.arity == 1 else None
    if isinstance(inner, Predicate) and inner.name == "holding" and inner.arity == 2 and str(inner.args[0]) == "self":
        return Predicate("releaseObject", (robot, inner.args[1]))
    return None


# --- conditionals ------------------------------------------------------------------------------
def _if(turn: Turn, match: re.Match) -> None:
    refs = _refs(turn)
    refs, claim = _claim(turn, refs, match["condition"])
    if isinstance(claim, _Unclear):
        turn.say(claim.reply)
        return
    holds = _holds_now(turn, claim.grounded)
    if holds is None:
        turn.say(lesson_words.cannot_check(_from_the_robot(match["condition"])))
        return
    then = match["then"].strip()
    then_form = _form(then)
    if then_form is not None and then_form[0] == "if":
        turn.say(lesson_words.nested_condition(claim.words))
        return
    lesson = _lesson(turn)
    if lesson is None and not holds:
        turn.say(lesson_words.if_not_done(lesson_words.condition(_negated(claim.grounded), context.describer(turn, refs)), _as_said(then)))
        return
    mark = len(turn.out)
    _step_said(turn, refs, _kind_as_the_object(turn, refs, claim, then))
    submitted = [i for i in range(mark, len(turn.out)) if isinstance(turn.out[i], events.GoalSubmitted)]
    if lesson is None or not submitted:
        return
    # the condition picks the step; a goal under it is reached by its steps ("then the goal is that ...")
    purpose = TaughtStep(learning.IF, claim.condition, done=holds)
    for i in submitted:
        turn.out[i] = msgspec.structs.replace(turn.out[i], purpose=purpose)


def _step_said(turn: Turn, refs: ReferenceState, text: str) -> None:
    """The step of a conditional, decided as if it were said alone (its own quoted speech too)."""
    form = _form(text)
    if form is not None and form[0] == "goal":  # a goal under the condition, of the things it spoke of
        _goal(turn, form[1], refs)
        return
    if form is not None:
        _HANDLERS[form[0]](turn, form[1])
        return
    parsed = turn.nlu.parse(_sentence(text), turn.speaker, turn.heard.robot_name, turn.heard.agents)
    if not parsed.ok or parsed.semantics is None or acts.is_reply(parsed.semantics):
        turn.say(generate.sentence(parsed.error) if parsed.error else generate.not_understood(text))
        return
    commands_in_order(turn, refs, tuple(parsed.parts or [parsed.semantics]), said=True)


# --- clauses: states of the world --------------------------------------------------------------
def _claim(turn: Turn, refs: ReferenceState, clause: str) -> tuple[ReferenceState, Claim | _Unclear]:
    """A clause ("the cup is on the plate", "you are not holding the cup") as a resolved claim."""
    said = _TO_BE.sub(r"\1 is ", clause.strip(), count=1)  # "for the cup to be on the plate"
    said = table_destination.said_as_a_state(said)  # "the cup is back on the tabletop"
    clause = _about_the_lesson_object(turn, refs, said)
    parsed = turn.nlu.parse(_sentence(clause), turn.speaker, turn.heard.robot_name, turn.heard.agents)
    negated = False
    if not _is_claim(parsed) and _NOT.search(clause):
        negated = True
        parsed = turn.nlu.parse(_sentence(_NOT.sub(_affirmed, clause, count=1)), turn.speaker,
                                turn.heard.robot_name, turn.heard.agents)
    if not _is_claim(parsed):
        return refs, _Unclear(lesson_words.cannot_check(_from_the_robot(clause)))
    resolved_refs, resolution = turn.nlu.resolve(refs, parsed.semantics, turn.speaker)
    if resolution.status != "resolved":
        return refs, _Unclear(resolution.question or generate.not_resolved(resolution.reason))
    turn.record(resolved_refs, resolution)
    claimed = conjuncts(resolution.semantics.args[2])[0].args[0]
    condition = table_destination.as_state(claimed, clause) or _condition(claimed)  # "the cup is on the table"
    if condition is None:
        return refs, _Unclear(lesson_words.cannot_check(_from_the_robot(clause)))
    if negated:
        condition = _negated(condition)
    entity = context.entity(resolved_refs)
    grounded = _ground(condition, entity)
    describe = context.describer(turn, resolved_refs)
    if clause != said:  # "the object" of the lesson is said as such
        lesson_object = _lesson(turn).inputs[1]
        describe = (lambda plain: lambda value: "the object" if value == lesson_object else plain(value))(describe)
    return resolved_refs, Claim(condition, grounded, lesson_words.condition(condition, describe))


def _is_claim(parsed) -> bool:
    if not parsed.ok or not isinstance(parsed.semantics, Predicate) or parsed.semantics.name != "STATEMENT":
        return False
    core = conjuncts(parsed.semantics.args[2])[0]
    return isinstance(core, Predicate) and core.name == "claim" and core.arity == 1


def _condition(claim: Term) -> Term | None:
    """The parser's claim as a condition a script checks: negated(X) -> not(X), cup(X) -> isA(X,cup)."""
    if not isinstance(claim, Predicate):
        return None
    if claim.name == "negated" and claim.arity == 1:
        inner = _condition(claim.args[0])
        return None if inner is None else _negated(inner)
    if claim.name in ("related", "hasProperty", "holding"):
        return claim
    if claim.arity == 1 and claim.name != SEEN:  # "the cup is here": that it is there, no kind to check
        return Predicate(conditions.KIND, (claim.args[0], Constant(claim.name)))
    return None


def _negated(term: Term) -> Term:
    return learning.negation(term)


def _ground(term: Term, entity) -> Term:
    if isinstance(term, Predicate):
        return Predicate(term.name, tuple(_ground(a, entity) for a in term.args))
    return Constant(entity(str(term)))


def _holds_now(turn: Turn, grounded: Term) -> bool | None:
    """Whether a grounded condition holds in the world as the robot sees it; None if it cannot tell."""
    w: world.World = turn.state.world
    robot = turn.settings.robot
    if conditions.form(grounded) == "holding":
        negated = grounded != _strip_not(grounded)
        inner = _strip_not(grounded)
        agent = robot if str(inner.args[0]) == "self" else str(inner.args[0])
        held = pred("holding", agent, inner.args[1]) in w.facts
        return held != negated
    return conditions.holds(grounded, w.objects, lambda: placing.bodies(w.objects, w.agents, robot), turn.speaker,
                            conditions.held_in(w.facts))


def _strip_not(term: Term) -> Term:
    while isinstance(term, Predicate) and term.name == "not" and term.arity == 1:
        term = term.args[0]
    return term


def _about_the_lesson_object(turn: Turn, refs: ReferenceState, clause: str) -> str:
    """'If the object is a block': in a lesson about one object, 'the object' is that object."""
    lesson = _lesson(turn)
    if lesson is None or len(lesson.inputs) != 2 or not _THE_OBJECT.search(clause):
        return clause
    return _THE_OBJECT.sub(context.describer(turn, refs)(lesson.inputs[1]), clause)


def _kind_as_the_object(turn: Turn, refs: ReferenceState, claim: Claim, text: str) -> str:
    """'If the object is a block, then the goal is that the block is on the plate': the block of
    the step is the object the condition is about."""
    condition = claim.condition
    if not (isinstance(condition, Predicate) and condition.name == conditions.KIND):
        return text
    kind = str(condition.args[1]).replace("_", " ")
    return re.sub(rf"\b(?:the|that|this)\s+{re.escape(kind)}\b", context.describer(turn, refs)(str(condition.args[0])), text,
                  flags=re.I)


def _from_the_robot(clause: str) -> str:
    """A clause as the robot says it back: 'you are in the hall' -> 'I am in the hall'."""
    clause = re.sub(r"\b(do|does|is|are)n['\u2019]t\b", r"\1 not", clause.strip().rstrip(".!?"), flags=re.I)
    clause = re.sub(r"\bcan['\u2019]t\b", "cannot", clause, flags=re.I)
    return _PERSONS.sub(lambda m: _SWAPPED[m.group(1).lower()], clause)  # in one pass: "you ... me" -> "I ... you"


_SWAPPED = {"you are": "I am", "your": "my", "you": "I", "me": "you", "my": "your"}
_PERSONS = re.compile(r"\b(you are|your|you|me|my)\b", re.I)


def _affirmed(match: re.Match) -> str:
    word = (match.group(1) or match.group(2)).lower()
    return {"isn't": "is", "aren't": "are"}.get(word, word)


# --- quoted speech and the rest -------------------------------------------------------------------
def _say(turn: Turn, match: re.Match) -> None:
    to = (match["to"] or "").strip()
    if to and not _listener(turn, to.lower()):
        turn.say(lesson_words.say_to_unknown(to))
        return
    words = "_".join(_SPEAKABLE.sub(" ", match["words"]).split())
    if not words:
        turn.say(lesson_words.say_unquoted("that"))
        return
    if _lesson(turn) is not None:  # learned and said back, not spoken in the middle of the lesson
        turn.out.append(events.GoalSubmitted(cause=turn.seq, goal=pred("say", "self", words), by=turn.speaker,
                                             purpose=TaughtStep(learning.SAID, Constant(words), done=False)))
        return
    # spoken at once: the words are the reply (saying cannot fail, so no "Ok." follows them)
    turn.out.append(events.GoalSubmitted(cause=turn.seq, goal=pred("say", "self", words), by=turn.speaker, announce="never"))


def _listener(turn: Turn, to: str) -> bool:
    """Whether the robot can say something to whoever is named: the person, or an agent it knows."""
    to = re.sub(r"^to\s+", "", to)
    if to in _LISTENERS:
        return True
    names = {name for name, _ in turn.heard.agents} | {turn.speaker}
    return to in names or re.sub(r"^the\s+", "", to) in names


def _say_unquoted(turn: Turn, match: re.Match) -> None:
    turn.say(lesson_words.say_unquoted(match["what"].strip()))


def _ask(turn: Turn, match: re.Match) -> None:
    turn.say(lesson_words.cannot_ask())


def _wait(turn: Turn, match: re.Match) -> None:
    """'Wait until the knife is on the plate.': in a lesson, a step that waits, each time the
    learned action is used, until the condition holds (it is not waited for while taught)."""
    words = match["condition"].strip()
    refs, claim = _claim(turn, _refs(turn), words)
    if isinstance(claim, _Unclear) or _holds_now(turn, claim.grounded) is None:
        turn.say(lesson_words.cannot_wait_until(words))
        return
    if _lesson(turn) is None:
        turn.say(lesson_words.waiting_not_learnable(claim.words))
        return
    name, args = learning.WAIT_STEP
    turn.out.append(events.GoalSubmitted(cause=turn.seq, goal=pred(name, "self", *args), by=turn.speaker,
                                         purpose=TaughtStep(learning.WAIT, claim.condition, done=False)))


def _wait_for(turn: Turn, match: re.Match) -> None:
    turn.say(lesson_words.cannot_wait_for(_as_the_robot_says_it(match["what"]), as_a_step=_lesson(turn) is not None))


_SPEAKER_WORDS = {"me": "you", "my": "your", "i": "you", "myself": "yourself", "mine": "yours", "you": "me",
                  "your": "my", "am": "are"}


def _as_the_robot_says_it(words: str) -> str:
    """The person's words as the robot says them back: 'for me to take my cup' -> 'for you to take
    your cup' (one pass, so 'you' and 'me' swap rather than both becoming one)."""
    swapped = [_SPEAKER_WORDS.get(w.lower(), w) for w in re.findall(r"[\w'-]+", words)]
    return " ".join(swapped)


def _following(turn: Turn, match: re.Match) -> None:
    """'Do the following tasks.': asked for them; 'Do the following tasks: grab the knife, then
    look up.': each done in turn (inside a lesson, each a step), as if said alone."""
    if match["tasks"]:
        _step_said(turn, _refs(turn), match["tasks"])
        return
    lesson = _lesson(turn)
    turn.say(lesson_words.following_tasks(generate.verb(lesson.name) if lesson else None))


def _repeat(turn: Turn, match: re.Match) -> None:
    """'Repeat the following task until ...': a loop over steps to come, which a lesson does not
    learn (each step is learned to be done once); one sentence says so and the lesson goes on."""
    turn.say(lesson_words.cannot_repeat())


def _interrupt(turn: Turn, match: re.Match) -> None:
    what = match["what"].strip()
    goals = turn.state.goals
    if goals.active is not None:
        turn.out.append(events.CommandUnderstood(cause=turn.seq, act="INSTRUCT", speaker=turn.speaker,
                                                 command=Constant("stopActing")))
        return
    turn.say(lesson_words.cannot_interrupt(what))


# --- helpers ------------------------------------------------------------------------------------
def _lesson(turn: Turn):
    learning_states = turn.state.goals.learning
    return learning_states[-1] if learning_states else None


def _refs(turn: Turn) -> ReferenceState:
    from engine.language.decider import _with_percepts  # the percepts, brought up to date as for any utterance

    return _with_percepts(turn.nlu, turn.state.language.refs, turn.state, turn.settings.robot)


def _agent_names(state, robot: str) -> tuple[tuple[str, str], ...]:
    from engine.language.decider import _agent_names as names

    return names(state, robot)


def _sentence(text: str) -> str:
    text = text.strip().rstrip(".!,;")
    return text[:1].upper() + text[1:] + "."


_SEQUENCE_WORD = re.compile(r"^(?:first|then|now|next|also|just)\s*,?\s+", re.I)


def _as_said(text: str) -> str:
    """A step as the robot repeats it: 'pick up the cup' (the person's words, lower-cased, a word of
    order before it dropped: 'first move the knife'); a goal as what it is to see to ('see to it that
    the knife is on the plate', not 'did not the goal is that ...')."""
    text = _SEQUENCE_WORD.sub("", text.strip().rstrip(".!"))
    goal = _form(text)
    if goal is not None and goal[0] == "goal":
        text = f"see to it that {goal[1]['goal']}"
    return text[:1].lower() + text[1:]


def _and(words) -> str:
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


_FORMS = (("goal", GOAL), ("if", IF), ("say", SAY), ("say_unquoted", SAY_UNQUOTED), ("say_plain", SAY_PLAIN), ("ask", ASK), ("wait", WAIT),
          ("wait_for", WAIT_FOR), ("following", FOLLOWING), ("interrupt", INTERRUPT), ("repeat", REPEAT))
_HANDLERS = {"goal": _goal, "if": _if, "say": _say, "say_unquoted": _say_unquoted, "say_plain": _say, "ask": _ask, "wait": _wait,
             "wait_for": _wait_for, "following": _following, "interrupt": _interrupt, "repeat": _repeat}
