"""One focused question for an utterance that did not parse as a whole but named a thing the robot
sees (issue 27.4): "close the plate" (no verb it knows) -> "What should I do with the white plate?".
The thing is resolved and recorded, so that the answer's "it" is that thing ("Grab it.")."""

from __future__ import annotations

import msgspec

from engine.goals import phrases
from engine.language import acknowledgements, acts, checks, context, promised
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.references import Pending
from schemas.terms import Constant, conjuncts


def ask_about_the_thing(turn, refs, parsed) -> bool:
    """Asked, when the longest part understood is a noun phrase that stands for one thing in
    sight; False (nothing said) otherwise."""
    found = thing_understood(turn, refs, parsed)
    if found is None:
        return False
    resolved_refs, resolution, thing = found
    asked = Pending(resolution.semantics, turn.speaker, "", (acts.WHAT_TO_DO,), ())  # "No.", "Never mind.": dropped
    turn.record(msgspec.structs.replace(resolved_refs, pending=asked), resolution)
    turn.say(generate.what_to_do_with(context.describer(turn, resolved_refs)(thing)))
    return True


def answered(turn, refs, content) -> bool:
    """The answer to "What should I do with the red block?": a no or a drop lets the question go
    ("Ok, I will leave it."); anything else is taken as if nothing were asked (False)."""
    core = conjuncts(content)[0]
    if core == Constant(acts.YES):  # "Yes.": it asks what, so the question again; it stays open
        thing = acknowledgements.thing_asked_about(refs, refs.pending) if refs.pending is not None else None
        turn.record(refs, turn.nlu.Resolution("ambiguous", reason="a yes does not say what to do"))
        turn.say(acknowledgements.what_to_do_asked_again(context.describer(turn, refs)(thing) if thing else "it"))
        return True
    if not (isinstance(core, Constant) and core.name in (acts.NO, acts.DROPPED)):
        return False
    turn.record(msgspec.structs.replace(refs, pending=None), turn.nlu.Resolution("failed", reason="the question was answered no"))
    turn.say(generate.dropped_question(""))
    return True


def thing_understood(turn, refs, parsed):
    """(the references resolved, the resolution, the reference id) when the longest part of a
    failed parse understood is a noun phrase that stands for one thing in sight; None otherwise."""
    if not parsed.understood or len(parsed.understood.split()) < 2:
        return None
    part = turn.nlu.parse(parsed.understood, turn.speaker, turn.heard.robot_name, turn.heard.agents)
    if not part.ok or not acts.is_reply(part.semantics):
        return None
    resolved_refs, resolution = turn.nlu.resolve(refs, part.semantics, turn.speaker)
    things = sorted(set(resolution.bindings.values()))
    seen = {e.ref_id for e in resolved_refs.entities if e.percept is not None}
    if resolution.status != "resolved" or len(things) != 1 or things[0] not in seen:
        return None  # "a block": several fit, or one only hypothesised
    return resolved_refs, resolution, things[0]


def taken_without(turn, refs, resolution) -> str | None:
    """What the robot says when it took a thing whose description fitted nothing in sight (the
    resolution's reason says what did not fit), as the only one of its kind; None otherwise."""
    core = acts.core(resolution.semantics)
    if resolution.status != "resolved" or not resolution.reason or core is None:
        return None
    phrase = phrases.verb_phrase(context.describer(turn, refs), core.name, [str(a) for a in core.args[1:]])
    return generate.taken_without(phrase, resolution.reason)


# ---- a noun's modifier not understood (issue 27.4) --------------------------------------------
# "Pick up the blue block that is in between a red and a red block.": the verb and the head noun
# are understood, the words after them are not. The command is not failed: the one thing of that
# kind in sight is taken, and the words left out said; several are asked about, naming them and
# the words not understood.
MODIFIER_CUTS = 1  # the openings tried, the shortest first: a bound on the parses a failure costs


def set_aside_modifier(turn, refs, text: str, unknown: tuple[str, ...] = ()) -> bool:
    """Done or asked, when `text` is a command whose object's description ends in words not
    understood (`unknown`: the words the lexicon lacks, which the command cannot hold); False
    (nothing said) otherwise."""
    split = _command_and_modifier(turn, text, {w.lower() for w in unknown})
    return split is not None and done_or_asked(turn, refs, *split)


def done_or_asked(turn, refs, parsed, modifier: str) -> bool:
    """A command understood without the words `modifier` that describe its thing: done on the one
    of its kind in sight, the words said; asked which when several are; False (nothing said) when
    none is in sight."""
    from engine.language.turn import commands_in_order, resolved  # the turn goes on (turn.py imports this module)

    if not checks.known_or_asked(turn, parsed.semantics):  # an action it lacks: the seed's one refusal, as said alone
        commands_in_order(turn, refs, (parsed.semantics,), said=True)
        return True
    looked, resolution = turn.nlu.resolve(refs, parsed.semantics, turn.speaker, in_sight=True)
    if resolution.status == "ambiguous":
        question = generate.which_by(resolution.question, modifier)
        resolved(turn, refs, looked, msgspec.structs.replace(resolution, question=question))
        return True
    if resolution.status != "resolved" or _hypothesised(looked, resolution):
        return False  # nothing of the kind in sight: the whole utterance is said not understood
    mark = len(turn.out)
    commands_in_order(turn, refs, (parsed.semantics,), said=True)
    done = next((i for i in range(mark, len(turn.out)) if isinstance(turn.out[i], events.ReferencesResolved)), None)
    if done is not None and turn.out[done].status == "resolved" and promised.may_promise(turn, looked, resolution.semantics):
        core = acts.core(parsed.semantics)
        phrase = phrases.verb_phrase(context.describer(turn, looked), core.name, [str(a) for a in acts.core(resolution.semantics).args[1:]])
        turn.out.insert(done + 1, say(turn.seq, generate.taken_leaving_out(phrase, modifier), turn.speaker))
    return True


def _hypothesised(refs, resolution) -> bool:
    seen = {e.ref_id for e in refs.entities if e.percept is not None}
    return bool(resolution.hypothesised) or not set(resolution.bindings.values()) <= seen | {"self"}


def _command_and_modifier(turn, text: str, unknown: set[str]):
    """(the parse of the shortest opening that is a command on a noun, the words after it), or None.
    The opening ends before the first word the lexicon lacks, and before a word that opens a
    modifier ("that", "with", "in" ...)."""
    said = text.strip().rstrip(".!?").split()
    if any(w[-1] in ".!?;" for w in said) or _another_command(said):
        return None  # the words after it may be a sentence or a command of their own, not a modifier
    known = next((i for i, w in enumerate(said) if w.strip(",").lower() in unknown), len(said))
    cuts = [cut for cut in range(min(known, len(said) - 2), 1, -1)  # a modifier is two words at least
            if _ends_in_a_noun(said[cut - 1]) and _opens_a_modifier(said[cut])]
    for cut in cuts[-MODIFIER_CUTS:][::-1]:  # the head alone first: it parses as said, at the cost of one parse
        head = " ".join(said[:cut]).rstrip(",")
        parsed = turn.nlu.parse(head, turn.speaker, turn.heard.robot_name, turn.heard.agents)
        if (parsed.ok and not parsed.parts and not parsed.inferred_verbs and not parsed.unknown_words
                and acts.core(parsed.semantics) is not None):
            return parsed, " ".join(said[cut:]).strip(",;: ")
    return None


def _another_command(said: list[str]) -> bool:
    """'... and put it on the plate', '... then wobble it': 'then', or 'and' before a verb."""
    from engine.nlu import dictionary
    from engine.nlu.lexicon import load

    lexicon = load()
    ws = [w.strip(",").lower() for w in said]
    return "then" in ws or any(w == "and" and (ws[i + 1] in lexicon.verb_words or dictionary.is_verb(ws[i + 1]))
                               for i, w in enumerate(ws[:-1]))


# The words a noun's modifier begins with: a relative word, a preposition, a participle's
# adverb, a comma, or the subject of a relative clause ("the cup my sister left"); never "the":
# a noun phrase after a noun phrase is another thing ("grab the knife the cup").
MODIFIER_OPENERS = frozenset({"that", "which", "who", "whose", "that's", "with", "without", "in", "on", "at", "to",
                              "near", "by", "of", "from", "between", "behind", "under", "above", "below", "beside",
                              "next", "closest", "nearest", "furthest", "farthest", "touching", "directly", "just",
                              "right", "left", "immediately", "sitting", "lying", "standing", "my", "your", "his",
                              "her", "our", "their", "you", "i", "we", "he", "she", "they"})


def _opens_a_modifier(word: str) -> bool:
    return word.endswith(",") or word.lower() in MODIFIER_OPENERS


def _ends_in_a_noun(word: str) -> bool:
    from engine.nlu.lexicon import load

    entries = load().entries
    key = word.strip(",.;:!?").lower()
    return any(str(t.categ()) == "N" for k in (key, key[:-1] if key.endswith("s") else key) for t in entries.get(k, ()))
