"""A line from which no reading at all came out of the parser, answered by what was understood of it
(issue 27.4; docs/language/partial.md, section "Nothing parsed"). The parts understood are found by
lookups (`engine.nlu.understood_parts`): verbs, things, the speaker's "me", ways and places. From them
the command they can stand for is said again in the lexicon's own words ("pick up the red block") and
parsed; then one reply:
- a thing alone: "What should I do with the red block?" (`focused.ask_about_the_thing`);
- a command that lacks a part the robot needs: the engine's own question for it, naming the thing
  ("Where should I put the red block?", "Which way should I move the blue block?", "Which block ...?");
- the only reading (one verb, one thing, nothing else said that changes what is done): done, and the
  words left out said, as `partly_understood` does;
- any other command: one yes/no question that names it ("I did not follow 'wotsit'. Do you want me to
  pick up the red block?"), kept as a proposal (`proposals`): a yes does it, a no keeps all as it was.
With no verb and no thing understood it says nothing (False): the line is said not understood as before.
It runs only on a line that failed whole, after every other reply to a failed parse has passed."""

from __future__ import annotations

from typing import Callable, NamedTuple

import msgspec

from engine.goals import phrases
from engine.language import acts, checks, context, focused, partly_understood, proposals
from engine.language.context import Turn
from engine.nlu import understood_parts
from engine.nlu.lexicon import load
from engine.nlu.understood_parts import PLACE, SPEAKER, THING, VERB, WAY
from engine.nlu.utterances import strip_addressing, words
from engine.wording import generate
from schemas.references import ReferenceState

#: A line that opens with one of these asks the robot something: no command is made of its parts.
_ASKING = frozenset({"what", "where", "which", "who", "why", "how", "when", "is", "are", "do", "does", "did",
                     "was", "were", "have", "has"})
#: Someone said to do or be something ("you see any more cups", "i think the cup is wonky"): a thing after
#: one of these is what the sentence is about, not a thing the robot is given to act on.
_SUBJECTS = frozenset({"you", "i", "we", "he", "she", "they", "there", "it's", "i'm", "you're", "there's"})
#: The verbs that take the speaker after them ("give me the cup", "show me the plate").
_TO_THE_SPEAKER = frozenset({"give", "hand", "bring", "pass", "fetch", "get", "show", "throw"})
MOST_TRIED = 2  # the commands parsed at most: the verb as said, then its action's own
MOST_THINGS = 2  # the things said, at most, for a command of one of them to be proposed
LONGEST_QUOTED = 6  # the most words left out said back in the question; more are "all of that"


class _Said(NamedTuple):
    """A thing's words as the longest part understood (what `focused.ask_about_the_thing` reads)."""

    understood: str


def answered(turn: Turn, refs: ReferenceState, parse: Callable[[str], object]) -> bool:
    """Asked, done, or False (nothing said) when neither a verb nor a thing was understood.
    `parse`: the decider's parse of a text (taught verbs and names included)."""
    lexicon = load()
    said = strip_addressing(words(turn.heard.text, lexicon), lexicon, turn.heard.robot_name, commas=True)
    if not said or said[0] in _ASKING:
        return False
    nouns = frozenset(o.type for o in turn.state.world.objects.values())
    taught = tuple(generate.verb(name) for name in sorted(turn.state.goals.scripts))
    found = understood_parts.find([w for w in said if w != ","], lexicon, nouns, taught)
    parsed = _parsed_command(found, parse) if found.of(VERB) else None
    if parsed is None:  # "make sure the red block is inserted": the thing alone asked about
        return _thing_asked_about(turn, refs, found)
    if not checks.known_or_asked(turn, parsed.semantics):  # "add four more red blocks": it makes none, and says so
        from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module's callers)

        commands_in_order(turn, refs, (parsed.semantics,), said=True)
        return True
    return _replied(turn, refs, found, parsed)


def _thing_asked_about(turn: Turn, refs: ReferenceState, found) -> bool:
    """"What should I do with the red block?" when one thing was understood and no one is said to do or be
    anything before it; False otherwise."""
    things = [t for t in found.of(THING) if t.head != "it"]
    if len(things) != 1 or any(w in _SUBJECTS for w in found.words[:things[0].span[0]]):
        return False
    if any(v.span[0] >= things[0].span[1] for v in found.of(VERB)):
        return False  # "knife grab": a verb after the thing, no command of them, is no thing given to act on
    if things[0].span[0] and understood_parts.ends_a_place(found.words[things[0].span[0] - 1], load()):
        return False  # "newverb3 on the plate": the plate is where, not what
    return focused.ask_about_the_thing(turn, refs, _Said(things[0].text))


def _parsed_command(found: understood_parts.Understood, parse):
    """The parse of the command the parts stand for, said with the verb as heard or, when that reads as
    nothing ("nudge the blue block" wants a way), with the first verb of its first action ("move"); None
    when neither reads as one command."""
    verb = found.of(VERB)[0]
    for said in dict.fromkeys([verb.head, *_base_verbs(verb.head)][:MOST_TRIED]):
        command = _command(found, said)
        if command is None:
            return None
        parsed = parse(command)
        if parsed.ok and parsed.semantics is not None and not parsed.unknown_words and not parsed.parts \
                and acts.core(parsed.semantics) is not None and not acts.is_reply(parsed.semantics):
            return parsed
    return None


def _base_verbs(phrase: str) -> list[str]:
    """The first verb of each action the phrase names, in the lexicon's order ("nudge": "move", "put")."""
    lexicon = load()
    return [lexicon.base_verb(action) for action, said in lexicon.action_words.items() if phrase in said]


def _command(found: understood_parts.Understood, verb_said: str) -> str | None:
    """The command the parts stand for, in the lexicon's words: the first verb, "me" when said after it,
    its thing (the first after it), and a way said after the thing; "put" for a verb that puts, when a
    place was said (which the robot then asks for). None when the verb has nothing to act on."""
    verb = found.of(VERB)[0]
    after = [p for p in found.parts if p.span[0] >= verb.span[1]]
    thing = next((p for p in after if p.kind == THING), None)
    if thing is None:  # "remove middle row": the verb alone, when all else is a place or a way ("Remove what?")
        alone = all(p.kind in (PLACE, WAY) for p in after) and not found.of(THING) and not any(
            understood_parts.unknown(w, load()) for w in found.left_out)  # not "knife grab": its thing said first
        return _verb_said(verb_said, found) if alone else None
    if not _nothing_between(found.words[verb.span[1]:thing.span[0]]):
        return None  # "make sure the red block ...": the thing is not what the verb acts on
    said = [_verb_said(verb_said, found)]
    if after and after[0].kind == SPEAKER and verb.head.split()[0] in _TO_THE_SPEAKER:
        said.append("me")
    said.append(thing.text)
    particle = verb.head.split()[-1] if len(verb.head.split()) > len(verb.words) else None
    way = next((p for p in after if p.kind == WAY and p.span[0] >= thing.span[1]), None)
    if way is not None and not found.of(PLACE) and way.words[0] != particle:  # "pick the cup up": its particle
        said.append(way.words[0])
    return " ".join(said)


def _nothing_between(ws) -> bool:
    """Whether the words between a verb and its thing say nothing of their own: function words, fillers,
    numbers, "me", "more" ("give me the cup", "pick uh the block", "add four more red blocks")."""
    lexicon = load()
    plain = set(lexicon.settings.fillers) | set(lexicon.settings.politeness) | {"more", "me"}
    numbers = sum(w.isdigit() or w in _NUMBERS for w in ws)
    return numbers <= 1 and all(w in plain or lexicon.is_function_word(w) or w.isdigit() or w in _NUMBERS for w in ws)


_NUMBERS = frozenset({"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"})


def _verb_said(verb: str, found) -> str:
    """The verb as the command says it: "put" for one of putting when a place was said ("move red
    lower middle": where to, not which way)."""
    putting = load().action_words.get("putObject", ())
    return "put" if found.of(PLACE) and verb in putting else verb


def _replied(turn: Turn, refs: ReferenceState, found, parsed) -> bool:
    """The reply to the command the parts stand for (see the module's docstring)."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module's callers)

    semantics = parsed.semantics
    looked, resolution = turn.nlu.resolve(refs, semantics, turn.speaker)
    if resolution.status == "ambiguous":  # "pick the block": "Which block do you mean ...?"
        commands_in_order(turn, refs, (semantics,), said=True)
        return True
    if resolution.status != "resolved" or not _in_sight(looked, resolution, turn.speaker):
        return False
    missing = checks.missing(turn, looked, resolution.semantics)
    if missing is not None and missing[0].properties == (acts.DIRECTION,):
        _which_way(turn, looked, resolution, missing[0])
        return True
    if missing is not None:  # "Where should I put the red block?"
        commands_in_order(turn, refs, (semantics,), said=True)
        return True
    described = [w for t in found.of(THING) for w in t.unknown]
    spans = [s for s in found.spans_left_out() if not _says_nothing(s)]
    if _only_reading(found) and not spans and described:  # "grab the blinkin cup": the one cup, 'blinkin' said
        return focused.done_or_asked(turn, refs, parsed, " ".join(described))
    if _only_reading(found) and not described and all(partly_understood.kind_of(s) in partly_understood.SET_ASIDE
                                                         for s in spans):
        turn.heard = turn.heard._replace(ignored=tuple(" ".join(s) for s in spans), parts=1)
        commands_in_order(turn, refs, (semantics,), said=True)
        return True
    if len(found.of(THING)) > MOST_THINGS:
        return False  # "grab the knife the cup the plate the spoon ...": no one command is what was said
    _proposed(turn, refs, looked, resolution, semantics, [w for s in spans for w in s] + described)
    return True


def _says_nothing(span: tuple[str, ...]) -> bool:
    """Function words, fillers and politeness alone ("the", "uh", "please"): nothing left out to say."""
    lexicon = load()
    return all(lexicon.is_function_word(w) for w in span) or partly_understood.kind_of(span) == partly_understood.SILENT


def _only_reading(found) -> bool:
    """One verb, one thing, no place and at most one way (its own, or the verb's particle said after the
    thing): nothing understood that the command leaves out."""
    return len(found.of(VERB)) == 1 and len(found.of(THING)) == 1 and not found.of(PLACE) and len(found.of(WAY)) <= 1


def _in_sight(refs: ReferenceState, resolution, speaker: str) -> bool:
    seen = {e.ref_id for e in refs.entities if e.percept is not None} | {speaker, "self"}
    return not resolution.hypothesised and set(resolution.bindings.values()) <= seen


def _which_way(turn: Turn, refs: ReferenceState, resolution, pending) -> None:
    """"Which way should I move the blue block?": the engine's question for a way, its thing named."""
    core = acts.core(resolution.semantics)
    thing = context.describer(turn, refs)(str(core.args[1])) if core is not None and core.arity > 1 else "it"
    question = checks.direction_question(pending).replace(" it?", f" {thing}?")
    refs = msgspec.structs.replace(refs, pending=pending)
    turn.record(refs, turn.nlu.Resolution("ambiguous", semantics=resolution.semantics, bindings=resolution.bindings,
                                          question=question, reason="an argument is missing"))
    turn.say(question)


def _proposed(turn: Turn, refs: ReferenceState, looked: ReferenceState, resolution, semantics,
              left_out: list[str]) -> None:
    """"I did not follow 'wotsit'. Do you want me to pick up the red block?": a yes does it, a no keeps
    `refs` (the references before the line) as they were."""
    core = acts.core(resolution.semantics)
    doing = phrases.verb_phrase(context.describer(turn, looked), core.name, [str(a) for a in core.args[1:]])
    quoted = f"'{' '.join(left_out)}'" if 0 < len(left_out) <= LONGEST_QUOTED else "all of that"
    question = f"I did not follow {quoted}. Do you want me to {doing}?"
    proposals.ask_to_do(turn, refs, (semantics,), question, f"{quoted} not understood")
