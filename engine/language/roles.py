"""The role swap in people's words: "Take the cup from me", "Here, take it" (said while the
speaker holds it) are the other agent's hand-over, announced, as "I will pass you the cup" is;
the robot then does its own role of the learned action (seed 000's role swap)."""

from __future__ import annotations

import re

from engine import world
from engine.language import acts, aliases, free_hand, giving, known
from schemas.terms import Constant, Predicate, Term, conj, conjuncts

HAND_OVER = "pass"  # the lexicon's action of handing something over ("hand", "give", "bring")
GRASP = "graspObject"
PUT = "putObject"  # a placement (engine/goals/placing.py): "take the cup to me" is one next to the speaker


def announced(state, robot: str, semantics: Term, describe_entity) -> Term:
    """An instruction whose action is another agent's, as that agent's announced action
    (STATEMENT will(...)); "take it" of what another agent holds, as that agent's hand-over
    when the robot has learned one. `describe_entity(value)`: the object id a value stands for."""
    w: world.World = state.world
    semantics = _begun_or_permitted(state, semantics, robot, w)
    core = acts.core(semantics)
    if core is None or semantics.name != "INSTRUCT" or not core.args:
        return semantics
    actor = str(core.args[0])
    if actor != robot and actor in w.agents and core.name not in acts.LEARNING_GOALS:
        return _will(semantics, core)
    to = _to_an_agent(w, core, robot)
    if to is not None and (hand_over := _learned_hand_over(state)) is not None:  # "take the cup to me": hand it over
        return Predicate(semantics.name, semantics.args[:2] + (Predicate(hand_over, (Constant(robot), Constant(to), core.args[1])),))
    hand_over = _learned_hand_over(state) if core.name == GRASP and core.arity == 2 and actor == robot else None
    if hand_over is not None:
        holder = _holder(w, describe_entity(str(core.args[1])))
        if holder is not None and holder != robot:
            return _will(semantics, Predicate(hand_over, (Constant(holder), Constant(robot), core.args[1])))
    return semantics


BEGIN = "beginAction"  # the grammar's "I am V-ing" (the task learner's demonstration, seed 002)
PERMIT = "allowDo"  # the grammar's "you can V" (engine/dialogue/rules.py)


def _begun_or_permitted(state, semantics: Term, robot: str, w: world.World) -> Term:
    """'I am handing you the cup.' (while no task is taught) and 'You can take the cup from me.':
    the other agent's hand-over, announced as "I will hand you the cup" is."""
    if not (isinstance(semantics, Predicate) and semantics.arity == 3 and semantics.name in ("STATEMENT", "INSTRUCT")):
        return semantics
    content, *rest = conjuncts(semantics.args[2])
    wrapper = {"STATEMENT": BEGIN, "INSTRUCT": PERMIT}[semantics.name]
    if not (isinstance(content, Predicate) and content.name == wrapper and content.arity == 1):
        return semantics
    action = content.args[0]
    if not (isinstance(action, Predicate) and action.args and str(action.args[0]) != robot
            and str(action.args[0]) in w.agents and action.name in aliases.group(HAND_OVER)):
        return semantics
    if wrapper == BEGIN and known.teaching_a_task(state):
        return semantics
    hand_over = _learned_hand_over(state) or action.name
    return _will(Predicate("STATEMENT", semantics.args[:2] + (conj([content, *rest]),)),
                 Predicate(hand_over, action.args), rest)


def _to_an_agent(w: world.World, core: Predicate, robot: str) -> str | None:
    """The agent a robot's placement next to an agent brings its object to ("take the cup to
    me", "carry the knife over to Ada"), or None."""
    if core.name != PUT or core.arity != 4 or str(core.args[0]) != robot or str(core.args[2]) != "next_to":
        return None
    to = str(core.args[3])
    return to if to != robot and to in w.agents else None


def _will(semantics: Predicate, action: Predicate, said: list | None = None) -> Predicate:
    will = Predicate("will", (action,))
    return Predicate("STATEMENT", semantics.args[:2] + (conj([will, *said]) if said else will,))


def _holder(w: world.World, oid: str) -> str | None:
    return next((agent for agent in sorted(w.agents) if oid in free_hand.held(w, agent)), None)


def _learned_hand_over(state) -> str | None:
    scripts = state.goals.scripts
    return next((name for name in aliases.group(HAND_OVER) if name in scripts), None)


# The person's own hand-over in any words that make the person the giver and the robot the receiver,
# said again as the grammar's "I will hand you X" before it is parsed once more (`giving`), after a
# turn-taking opener ("get ready,", "heads up:", "my turn:"); and, while the speaker holds a thing,
# what people say as they hold it out ("here you go", "you can have it", "here's the cup").
_GIVING = r"(?:hand|give|pass|bring|offer|fetch)"
_READY = r"(?:(?:ok|okay|alright|all right|so|now|right|get ready|ready|heads up|here|watch|look|attention|" \
         r"(?:now )?(?:it is )?my turn(?! to\b))\s*[,:;-]?\s+)*"
_HELD_OUT = re.compile(r"^(?:here you go|here you are|there you go|here|you can have it|it is yours|this is for you|"
                       r"that is for you|here it is|for you|have it|go on take it)$")
_HERE_IS = re.compile(r"^(?:here is|here are|this is) (.+?)(?: for you)?$|^take (.+?) here$")
_ROLE_TEXT = re.compile(r"\b(?:hand|giv|gave|pass|bring|brought|offer|fetch|toss|throw|threw|deliver|send|sent|slid|lend|lent|"
                        r"present|transfer|chuck|provid|suppl)\w*|\b(?:from|here|yours|have it|for you)\b", re.I)


def reread(state, nlu, parsed, text: str, speaker: str, robot_name: str, agents):
    """The parse of the person's hand-over as people word it, said again in the grammar's words
    (`giving`), or None when the words are none of those shapes or the grammar takes them as
    they are (a hand-over stated or a thing taken from the speaker already)."""
    if _ROLE_TEXT.search(text) is None or parsed.ok and _hand_over_said(parsed.semantics):
        return None  # most utterances
    from engine.nlu import meant

    said = " ".join(w for w in meant.said_words(text, robot_name) if w not in (",", ".", "!", "?", ";", ":", "-"))
    said = re.sub(r"^" + _READY, "", said)
    said = re.sub(r"\b(" + _GIVING + r") (it|the \w+|that|this) over to\b", r"\1 \2 to", said)  # "hand the cup over to me"
    said = re.sub(r"\b(" + _GIVING + r") over\b", r"\1", said)  # "hand over the knife": the particle
    said = giving.reworded(said.split(), agents) or said  # "you'll be getting the cup from me"
    if free_hand.held(state.world, speaker):  # "here you go" as the speaker holds the cup out
        plain = _plain(text)
        if _HELD_OUT.match(plain):
            said = "take it from me"
        elif (here := _HERE_IS.match(plain)) is not None:
            said = f"take {here[1] or here[2]} from me"
    if said == " ".join(meant.said_words(text, robot_name)):
        return None
    found = nlu.parse(said, speaker, robot_name, agents)
    return found if found.ok and _hand_over_said(found.semantics) else None


def _plain(text: str) -> str:
    """The words as typed, lower case, without punctuation ("Here's the cup!" -> "here is the cup")."""
    text = re.sub(r"[’']s\b", " is", text.lower())
    return " ".join(re.findall(r"[a-z]+", text))


def _hand_over_said(semantics: Term) -> bool:
    """A statement of an agent's hand-over, or the robot told to take a thing from someone."""
    if not (isinstance(semantics, Predicate) and semantics.arity == 3 and semantics.name in ("STATEMENT", "INSTRUCT")):
        return False
    core = conjuncts(semantics.args[2])[0]
    if isinstance(core, Predicate) and core.name in ("will", BEGIN) and core.args:  # will V, am V-ing
        core = core.args[0]
    return isinstance(core, Predicate) and core.name in aliases.group(HAND_OVER)
