"""Natural-language generation for the robot's replies (every reply the seeds show).

Functions take terms and ids plus a `describe(id) -> "the knife"` callback, so the
caller decides how referents are named (from beliefs, percepts or reference state).
"""

from __future__ import annotations

import re
from typing import Callable, Iterable, Sequence

from schemas.terms import Predicate, Term

Describe = Callable[[str], str]

RELATION_PHRASES = {
    "Next_To": "next to",
    "Left_Of": "to the left of",
    "Right_Of": "to the right of",
    "Top_Of": "on top of",
    "Bottom_Of": "below",
}

# Verb words for actions whose lexicon entry is not the plainest English (falls back to the lexicon).
_VERBS = {
    "graspObject": "grasp",
    "findObject": "find",
    "moveObject": "move",
    "releaseObject": "release",
    "pointTo": "point to",
    "pickUp": "pick up",
    "look": "look",
}


def ok() -> str:
    """The acknowledgement."""
    return "Ok."


def unknown_action(name: str = "", variant: str = "don't") -> str:
    """The reply for an action the robot does not know; variant "don't" or "do not" (the seed uses both)."""
    negation = "do not" if variant == "do not" else "don't"
    return f"Sorry, I {negation} know how to do that."


def not_understood(word: str) -> str:
    """The reply for a word that was not understood."""
    return f"I did not understand '{word}'."


def default_describe(name: str) -> str:
    """'blue_block' -> 'the blue block' (for ids that are type names)."""
    return "the " + name.replace("_", " ")


def describe_agent(agent_id: str, speaker: str, robot_name: str, describe: Describe = default_describe) -> str:
    """An agent as the robot says it to the speaker: 'I', 'you', the robot's name or a description."""
    if agent_id == "self":
        return "I"
    if agent_id == speaker:
        return "you"
    if agent_id.lower() == robot_name.lower():
        return robot_name
    return describe(agent_id)


def verb(action: str) -> str:
    """The base verb phrase of an action name: pickUp -> 'pick up', pass -> 'pass'."""
    if action in _VERBS:
        return _VERBS[action]
    try:
        from engine.nlu.lexicon import load

        known = load().base_verb(action)
    except Exception:
        known = action
    # a name the lexicon does not know is read as its words: goToLocation -> 'go to location'
    return re.sub(r"(?<!^)([A-Z])", r" \1", known).lower() if known == action else known


def ing(phrase: str) -> str:
    """The -ing form of a verb phrase's first word: 'move' -> 'moving', 'pick up' -> 'picking up'."""
    first, _, rest = phrase.partition(" ")
    vowels = "aeiou"
    if first.endswith("ie"):
        word = first[:-2] + "ying"
    elif first.endswith("e") and not first.endswith("ee") and len(first) > 2:
        word = first[:-1] + "ing"
    elif (len(first) >= 3 and first[-1] not in vowels + "wxy" and first[-2] in vowels
          and first[-3] not in vowels and sum(c in vowels for c in first) == 1):
        word = first + first[-1] + "ing"  # grab -> grabbing, drop -> dropping
    else:
        word = first + "ing"
    return f"{word} {rest}".strip()


def _object_of(action: Term, describe: Describe) -> str:
    """The thing an action is about: its last non-agent, non-direction argument."""
    if not isinstance(action, Predicate):
        return describe(str(action))
    args = [str(a) for a in action.args[1:]]
    if action.name == "moveObject" and len(args) >= 2:
        args = args[:1]
    if action.name == "pass" and len(args) >= 2:
        args = args[-1:]
    return describe(args[-1]) if args else ""


def failure(action: Term, reason: str, describe: Describe = default_describe, speaker: str = "human", robot_name: str = "Simon") -> str:
    """Say why an action failed; reason is not_found | not_able | not_observed | simulation_lost, or free text."""
    name = action.name if isinstance(action, Predicate) else str(action)
    actor = str(action.args[0]) if isinstance(action, Predicate) and action.args else "self"
    v = verb(name)
    obj = _object_of(action, describe)
    tail = f" {obj}" if obj else ""
    if reason == "not_found":
        return f"I could not {v}{tail}."
    if reason == "not_able":
        return f"I was not able to {v}{tail}."
    if reason == "not_observed":
        who = describe_agent(actor, speaker, robot_name, describe)
        return f"I did not see {'myself' if who == 'I' else who} {v}{tail}."
    if reason == "simulation_lost":
        return f"The simulation went away while I was {ing(v)}{tail}."
    if reason == "unknown_action":
        return unknown_action(name)
    return f"I could not {v}{tail}: {reason}."


def _relation_text(rel: Term, describe: Describe) -> str:
    if isinstance(rel, Predicate) and rel.arity == 2:
        phrase = RELATION_PHRASES.get(rel.name, rel.name.replace("_", " ").lower())
        return f"{describe(str(rel.args[0]))} to be {phrase} {describe(str(rel.args[1]))}"
    return str(rel)


def objective(relations: Iterable[Term], describe: Describe = default_describe) -> str:
    """'I believe the objective is for the blue block to be next to the blue keystone and ...'."""
    parts = [_relation_text(r, describe) for r in relations]
    if not parts:
        return "I do not know the objective yet."
    return "I believe the objective is for " + " and ".join(parts) + "."


def _one(colour_or_place: str) -> str:
    return f"the {colour_or_place} one" if colour_or_place not in ("left", "right", "middle") else (
        "the one in the middle" if colour_or_place == "middle" else f"the one on the {colour_or_place}")


def ambiguity_question(noun: str, candidates: Sequence[tuple[str, tuple[float, float, float]]]) -> str:
    """Ask which of several things is meant; candidates are (colour, (x, y, z)), +y is the robot's left."""
    head = f"Which {noun} do you mean"
    ys = sorted(c[1][1] for c in candidates)
    colours = [c[0] for c in candidates]
    if len(candidates) in (2, 3) and len(set(ys)) == len(ys):
        places = ["left", "right"] if len(candidates) == 2 else ["left", "middle", "right"]
    elif colours and all(colours) and len(set(colours)) == len(colours):
        places = sorted(colours)
    else:
        return f"{head}? I can see {len(candidates)} of them."
    options = [_one(p) for p in places]
    return f"{head}, {', '.join(options[:-1])} or {options[-1]}?"
