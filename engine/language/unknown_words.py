"""Words the robot could not use as said: an unknown word that means one it knows, taken as it
and said ("I will grasp the blue cup, taking 'acquire' to mean 'get'."), an unknown verb near a
known one ("Do you mean pick up the cup?"), an English verb it cannot do named ("I do not know
how to deliver yet."), a word said alone, and directions or manners left out of an action."""

from __future__ import annotations

import re

import msgspec

from engine import world
from engine.dialogue import remarks, unanswerable
from engine.goals import phrases, placing
from engine.language import acts, checks, context, known, proposals
from engine.language.context import Turn
from engine.nlu import quantities
from engine.wording import generate, meaning
from engine.wording.said import say
from schemas import events
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Term, conj, conjuncts


def thing_it_lacks(turn: Turn, semantics: Term, description: tuple[str, ...]) -> str | None:
    """'Find the corkscrew', nothing in sight fitting `description` (its words): that it does not
    know what one is when the robot has no word for the thing ("I cannot find the corkscrew: I do
    not know what a corkscrew is."), as "find me the corkscrew" is answered; None otherwise."""
    from engine.nlu import dictionary

    core = acts.core(semantics)
    kinds = _scene_kinds(turn)
    noun = next((w.replace("_", " ") for w in description if _lacks_a_word_for(w, kinds)), None)
    if core is None or noun is None or not checks.known_or_asked(turn, semantics) or _a_part(turn, noun):
        return None
    verb = "look at" if core.name == "look" else generate.verb(core.name)
    said = (_said_through(turn, noun) or _said_as_placed(turn, noun)
            or f"{verb} the {noun}")  # "put the red block in the bin", not "put the bin"
    return generate.unknown_thing(said, noun, dictionary.lemma(noun, dictionary.NOUN))


def _said_through(turn: Turn, noun: str) -> str | None:
    """The command's words up to the noun, when it opens with a verb of the lexicon ("drop the red
    block in the bin"), without a benefactive "me"; None otherwise."""
    from engine.nlu import meant
    from engine.nlu.lexicon import load

    ws = meant.said_words(turn.heard.text, turn.heard.robot_name)
    if not ws or ws[0] not in load().verb_words or noun not in ws:
        return None
    return " ".join(w for w in ws[:ws.index(noun) + 1] if w not in ("me", "us"))


_GOES = frozenset({"goes", "go", "belongs", "belong"})


def _said_as_placed(turn: Turn, noun: str) -> str | None:
    """'The red block goes in the cabinet' (where a thing goes, taken as its placement): "put the red
    block in the cabinet", a word said twice in a row once; None when the words say no thing goes
    somewhere before the noun."""
    from engine.nlu import meant

    ws = meant.said_words(turn.heard.text, turn.heard.robot_name)
    goes = next((i for i, w in enumerate(ws) if w in _GOES), None)
    if not goes or noun not in ws[goes + 1:]:
        return None
    said = ws[:goes] + ws[goes + 1:ws.index(noun, goes) + 1]
    return " ".join(["put", *(w for i, w in enumerate(said) if not i or w != said[i - 1])])


def _a_part(turn: Turn, noun: str) -> bool:
    """Whether the noun was said as a part of a thing ("the handle of the knife"): a part has no
    object of its own to find, which the failure says, not the word."""
    from engine.nlu import meant

    ws = meant.said_words(turn.heard.text, turn.heard.robot_name)
    return any(w == noun and ws[i + 1 : i + 2] == ["of"] for i, w in enumerate(ws))


def without_unknown_things(turn: Turn, parts: tuple[Term, ...]) -> tuple[Term, ...]:
    """'Grab the stapler and the cup': the commands whose thing is a noun the robot has no word
    for (not the lexicon's, not a kind in sight, no kind of one) set aside when others are left,
    their nouns kept to be said with the first command done (issue 27.4)."""
    if len(parts) < 2:
        return parts
    from engine.language import pictures, places

    kinds = _scene_kinds(turn)
    unknown = [None if pictures.in_command(part) or places.place_acted_on(part) is not None
               else _thing_it_lacks(part, kinds) for part in parts]  # those have replies of their own
    kept = tuple(p for p, noun in zip(parts, unknown) if noun is None)
    if not kept or len(kept) == len(parts):
        return parts
    turn.things_left_out = tuple(noun for noun in unknown if noun is not None)
    turn.heard = turn.heard._replace(parts=len(kept))
    return kept


def unknown_verb(turn: Turn, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool] | None:
    """An unknown word taken for a verb of no known action: one whose meaning is a known
    verb's is taken as it; a known verb close to it is offered ("Do you mean pick up the
    cup?"), a word said alone is named ("qwerty"); None leaves it to the goal manager ("Sorry,
    I don't know how to do that.", the seed's reply)."""
    from engine.language.turn import command  # the turn goes on (turn.py imports this module)

    by_meaning = _by_meaning(turn, refs, semantics)
    if by_meaning is not None:
        return by_meaning
    core = acts.core(semantics)
    if (not turn.judging or core is None or core.name not in turn.heard.inferred_verbs
            or core.name in turn.commands or checks.known_or_asked(turn, semantics)):
        return None
    opened = _refused_as_opening(turn, refs, semantics, core)
    if opened is not None:
        return opened
    suggested = _suggestion(turn, core.name)
    if suggested is not None and _particle_left_out(turn, core.name, suggested[0]):  # "pick the cup": pick up
        turn.taken_as += ((core.name, suggested[0].near.phrase),)
        return command(turn, refs, suggested[1][0])
    if suggested is not None:
        return _ask_suggestion(turn, refs, (semantics,) + turn.rest, core.name, *suggested)
    if core.arity == 1 and turn.heard.parts == 1 and turn.index == 0:
        turn.out.append(events.WordJudged(cause=turn.seq, word=core.name, judged="named"))
        turn.record(refs, turn.nlu.Resolution("failed", reason=f"'{core.name}' is not a word I know"))
        from engine.nlu import dictionary  # the parser's data, for deciding only

        asked = unanswerable.reply(turn.heard.text, [core.name]) if turn.heard.text.rstrip().endswith("?") else None
        turn.say(asked or (generate.unknown_verb(core.name) if dictionary.is_verb(core.name)
                           else generate.unknown_word(core.name)))  # "Can you whistle?": an ability asked about
        return refs, False
    return None


def _by_meaning(turn: Turn, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool] | None:
    """This command with its unknown verb taken as a known verb that WordNet says it means
    ("acquire": get), or its unknown nouns as the scene's kinds they are kinds of ("cube":
    block), when that makes it a command the robot knows; None otherwise. A taught action's
    own name is known, so it is never taken for another (issue 27.5)."""
    from engine.language.turn import command  # the turn goes on (turn.py imports this module)
    from engine.nlu import meant

    core = acts.core(semantics)
    if not turn.judging or turn.index < 0 or core is None or core.name in turn.commands:
        return None
    heard = turn.heard
    if core.name in heard.inferred_verbs and not checks.known_or_asked(turn, semantics):
        tried = meant.verb_rewordings(heard.text, core.name, [p for _, p in _verb_phrases(turn)], _scene_kinds(turn),
                                      turn.speaker, heard.robot_name, heard.agents)
    elif _names_a_thing_it_lacks(semantics):
        nouns = meant.noun_rewording(heard.text, _scene_kinds(turn), turn.speaker, heard.robot_name, heard.agents)
        tried = [nouns] if nouns is not None and any(f"{w}(" in str(semantics) for w, _ in nouns.taken) else []
    else:
        return None
    for rewording in tried:
        parts = tuple(rewording.parsed.parts or [rewording.parsed.semantics]) if rewording.parsed.ok else ()
        if len(parts) != heard.parts or core.name in rewording.parsed.inferred_verbs:
            continue
        part = parts[turn.index]
        if acts.core(part) is not None and not acts.is_reply(part) and checks.known_or_asked(turn, part):
            own = tuple(t for t in rewording.taken if t[0] == core.name or f"{t[0]}(" in str(semantics))
            turn.taken_as += tuple(t for t in own if t not in turn.taken_as)
            turn.heard = heard._replace(ignored=tuple(rewording.parsed.ignored_words))
            return command(turn, refs, part)
    return None


def grasp_offered(turn: Turn, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool] | None:
    """'Fetch a cup from the table', 'bring me the knife' while the robot has not learned to hand
    things over (`pass`): a pick and bring, whose pick it can do, so it offers that in one
    question ("I have not learned to bring things to you yet. Shall I grasp the cup?"; "yes"
    grasps it). None for any other command, or when the thing is not one in sight."""
    core = acts.core(semantics)
    if core is None or turn.index < 0 or checks.known_or_asked(turn, semantics) or not (
            core.name == PASS and core.arity == 3 and _fetching_said(turn.heard.text, turn.heard.robot_name)
            or core.arity == 2 and core.name in turn.heard.inferred_verbs and _means_fetching(core.name)):
        return None  # ("retrieve the cup": an unknown verb WordNet says is fetching)
    grasp = _with_core(semantics, GRASP, core)
    if not checks.known_or_asked(turn, grasp):
        return None
    resolved_refs, resolution = turn.nlu.resolve(refs, grasp, turn.speaker)
    ref = resolution.bindings.get(str(core.args[-1])) if resolution.status == "resolved" else None
    if ref is None:
        return None
    question = meaning.grasp_instead(phrases.verb_phrase(context.describer(turn, resolved_refs), GRASP, [ref]))
    # a no drops it, a thing said is taken
    return proposals.ask_to_do(turn, refs, (grasp,) + tuple(turn.rest), question, "no hand-over is learned"), False


def unparsed_by_meaning(turn: Turn, refs: ReferenceState, unknown: list[str]) -> bool:
    """An utterance that did not parse ("clasp it then raise it and move it"), done when its
    unknown verbs and nouns taken as the known words they mean make all of it commands the
    robot knows."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module)
    from engine.nlu import dictionary, meant, word_meaning

    heard, known = turn.heard, [p for _, p in _verb_phrases(turn)]
    ws, taken = meant.said_words(heard.text, heard.robot_name), []
    for word in unknown:
        meanings = word_meaning.verb_meanings(word, known) if word in ws else ()
        if meanings:
            ws = [meanings[0].known if w == word else w for w in ws]
            taken.append((word, meanings[0].known))
    if any(w in ws and dictionary.is_verb(w) and not dictionary.NOUN in dictionary.kinds(w) for w in unknown):
        return False  # a verb it means nothing by is still unknown: the reworded parse would take it for one
    text = " ".join(ws)
    nouns = meant.noun_rewording(text, _scene_kinds(turn), turn.speaker, heard.robot_name, heard.agents)
    if nouns is not None:
        taken += nouns.taken
        parsed = nouns.parsed
    elif taken:
        parsed = turn.nlu.parse(text, turn.speaker, heard.robot_name, heard.agents)
    else:
        return False
    parts = tuple(parsed.parts or [parsed.semantics]) if parsed.ok else ()
    if not parts or parsed.inferred_verbs or not all(
            acts.core(p) is not None and not acts.is_reply(p) and checks.known_or_asked(turn, p) for p in parts):
        return False
    turn.taken_as = tuple(taken)
    turn.heard = turn.heard._replace(parts=len(parts), ignored=tuple(parsed.ignored_words))
    commands_in_order(turn, refs, parts, said=True)
    return True


def _refused_as_opening(turn: Turn, refs: ReferenceState, semantics: Term, core: Predicate):
    """'Open the red block.' (parsed, "open" a verb of no action): refused as `refuse_opening` is."""
    from engine.language import places

    if core.name not in places.OPENING or core.arity != 2:
        return None
    resolved_refs, resolution = turn.nlu.resolve(refs, semantics, turn.speaker)
    ref = resolution.bindings.get(str(core.args[1])) if resolution.status == "resolved" else None
    w: world.World = turn.state.world
    seen = w.objects.get(context.entity(resolved_refs)(ref)) if ref is not None else None
    if seen is None:  # "open the box", no box in sight: a verb it could be taught
        turn.record(refs, turn.nlu.Resolution("failed", reason=f"no action is '{core.name}'"))
        turn.say(generate.unknown_verb(core.name))
        return refs, False
    turn.record(resolved_refs, turn.nlu.Resolution("failed", semantics=resolution.semantics,
                                                   bindings=resolution.bindings, reason=f"no action is '{core.name}'"))
    turn.say(places.cannot_open(core.name, context.describer(turn, resolved_refs)(ref), seen.type))
    return resolved_refs, False


def refuse_opening(turn: Turn, refs: ReferenceState, parsed) -> bool:
    """'Close the plate.' (no parse: the robot has no action that opens or closes, and the
    thing is one in sight): refused in one sentence that says whether the thing opens at all
    (`places.cannot_open`), the thing kept in focus for what is said next; False otherwise."""
    from engine.language import focused, places

    verb = places.opening_verb(turn.heard.text, turn.heard.robot_name)
    found = focused.thing_understood(turn, refs, parsed) if verb is not None else None
    if found is None:
        return False
    resolved_refs, resolution, thing = found
    w: world.World = turn.state.world
    seen = w.objects.get(context.entity(resolved_refs)(thing))
    if seen is None:
        return False
    turn.record(resolved_refs, resolution)
    turn.say(places.cannot_open(verb, context.describer(turn, resolved_refs)(thing), seen.type))
    return True


def unknown_verb_said_first(turn: Turn, unknown: list[str]) -> str | None:
    """The English verb (with its particle) that opens an utterance that did not parse, when
    the robot has no command of it ("Deliver the stapler to the copy room.": deliver); None
    for an auxiliary ("Does a steeple"), a command it knows ("stop", "continue") or a non-verb."""
    from engine.nlu import dictionary, meant
    from engine.nlu.lexicon import load

    ws = meant.said_words(turn.heard.text, turn.heard.robot_name)
    verb = ws[0] if ws else ""
    lexicon = load()  # "close" is a word of the lexicon ("close to the cup"), but no action's verb
    lemma = dictionary.lemma(verb, dictionary.VERB)
    phrasal = _phrasal_verb_it_lacks(lexicon, lemma, ws)
    if unknown and phrasal is not None:  # "turn on the light": not "turn" (a look), a verb of its own
        return phrasal
    if (not unknown or not dictionary.is_verb(verb) or lemma in _AUXILIARIES or verb in lexicon.verb_words
            or verb in lexicon.settings.politeness or any("S" in str(t.categ()) for t in lexicon.entries.get(verb, ()))):
        return None
    return f"{lemma} {ws[1]}" if len(ws) > 1 and ws[1] in lexicon.particles else lemma  # "throw away"


def refuse_unknown_verb(turn: Turn, refs: ReferenceState, verb: str) -> None:
    """That it cannot do `verb` yet, naming it, and how to teach it, whatever else it did not
    understand."""
    turn.out.append(events.WordJudged(cause=turn.seq, word=verb.split()[0], judged="named"))
    turn.record(refs, turn.nlu.Resolution("failed", reason=f"no known action is '{verb}'"))
    turn.say(generate.unknown_verb(verb))


def _said_of_me(ws: list[str]) -> bool:
    """'you found ten doorways', 'you saw two shoes': what the robot did, said to it, no command."""
    from engine.nlu import morphology

    if ws[:1] != ["you"] or len(ws) < 2:
        return False
    lemmas = morphology.lemminflect_module().getAllLemmas(ws[1]).get("VERB", ())
    return any(lemma != ws[1] for lemma in lemmas)  # a past or a third person: "found" is find's too


def refuse_unknown_thing(turn: Turn, refs: ReferenceState, unknown: list[str]) -> bool:
    """'Find the doorway.' (no parse, opened by a verb of the robot's, a noun it lacks): what it
    cannot do and why, naming the word ("I cannot find the doorway: I do not know what a
    doorway is."), in one sentence (issue 27.4); False (nothing said) when the utterance does
    not open with a known verb or no unknown word is a noun."""
    from engine.nlu import dictionary, meant
    from engine.nlu.lexicon import load

    lexicon = load()
    ws = meant.said_words(turn.heard.text, turn.heard.robot_name)
    while ws and ws[0] in lexicon.settings.politeness:  # "please find the doorway"
        ws = ws[1:]
    if _said_of_me(ws):
        return False
    if ws[:1] == ["you"] and len(ws) > 1:  # "you grab the doorway": the command, said to "you"
        ws = ws[1:]
    if not ws or not (ws[0] in lexicon.verb_words or ws[0] in turn.commands):
        return False
    said_unknown = [w for w in ws[1:] if w in unknown]
    if not said_unknown or not all(dictionary.NOUN in dictionary.kinds(w) and not w.endswith("ing")
                                   for w in said_unknown):
        return False  # "grab it by closing your fingers": a manner, not a thing
    noun = said_unknown[0]
    end = ws.index(noun) + 1
    verb_phrase = " ".join(w for w in ws[:end] if w not in ("me", "us"))  # "find me the corkscrew"
    turn.out.append(events.WordJudged(cause=turn.seq, word=noun, judged="named"))
    turn.record(refs, turn.nlu.Resolution("failed", reason=f"'{noun}' is not a word I know"))
    turn.say(generate.unknown_thing(verb_phrase, noun, dictionary.lemma(noun, dictionary.NOUN)))
    return True


def _scene_kinds(turn: Turn) -> tuple[str, ...]:
    """The kinds of thing in the scene ("block", "cup"), in name order."""
    w: world.World = turn.state.world
    return tuple(sorted({o.type for o in w.objects.values() if o.type}))


def _suggestion(turn: Turn, word: str):
    """(the reworded utterance, its parse, the part meant) when a known verb near the word
    makes this command one the robot knows."""
    if turn.index < 0:
        return None
    found = _reworded(turn, word)
    if found is None:
        return None
    parts = tuple(found.parsed.parts or [found.parsed.semantics])
    if len(parts) != turn.heard.parts or acts.is_reply(parts[turn.index]) or not checks.known_or_asked(turn, parts[turn.index]):
        return None
    return found, parts[turn.index:]


def suggest_unparsed(turn: Turn, refs: ReferenceState, word: str) -> bool:
    """An utterance that did not parse, asked about when a known verb near `word` makes all of it
    commands the robot knows."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module)

    found = _reworded(turn, word)
    if found is None:
        return False
    meant = tuple(found.parsed.parts or [found.parsed.semantics])
    if not all(acts.core(p) is not None and checks.known_or_asked(turn, p) for p in meant):
        return False
    if _particle_left_out(turn, word, found):  # "pick the green block that is small": pick up
        turn.taken_as = ((word, found.near.phrase),)
        turn.heard = turn.heard._replace(parts=len(meant), ignored=tuple(found.parsed.ignored_words))
        commands_in_order(turn, refs, meant, said=True)
        return True
    _ask_suggestion(turn, refs, (), word, found, meant)
    return True


def _particle_left_out(turn: Turn, word: str, found) -> bool:
    """Whether `word` is a known phrasal verb said without its particle, and the only known verb
    phrase it opens ("pick" of "pick up"): taken as it and said, never asked about; a word that
    opens several ("pick up", "pick out") or is a slip of one is asked about."""
    return found.near.distance == 0 and len(found.near.words) > 1 and opens_one_verb_phrase(turn, word)


def opens_one_verb_phrase(turn: Turn, word: str) -> bool:
    """Whether `word` is the first word of a known verb phrase of several words, and of no other."""
    opened = {phrase for _, phrase in _verb_phrases(turn) if phrase.split()[0] == word}
    return len(opened) == 1 and " " in next(iter(opened))


def _reworded(turn: Turn, word: str):
    from engine.nlu import suggest

    found = suggest.reworded(turn.heard.text, word, _verb_phrases(turn), turn.speaker, turn.heard.robot_name,
                             turn.heard.agents)
    if found is None or not found.parsed.ok or word in found.parsed.inferred_verbs:
        return None
    return found


def _ask_suggestion(turn: Turn, refs: ReferenceState, otherwise: tuple[Term, ...], word: str, found, meant: tuple[Term, ...]):
    action = acts.core(meant[0])
    question = generate.did_you_mean(found.said)
    turn.out.append(events.WordJudged(cause=turn.seq, word=word, judged="suggested",
                                      action=action.name if action is not None else found.near.action,
                                      reworded=found.said))
    return proposals.ask_if_meant(turn, refs, meant, otherwise, question,
                                  f"'{word}' is close to '{found.near.phrase}'"), False


def _verb_phrases(turn: Turn) -> tuple[tuple[str, str], ...]:
    """(action, verb phrase) of every action the robot knows now, in name order."""
    from engine.nlu.lexicon import load

    w: world.World = turn.state.world
    names = set(turn.state.goals.scripts) | {placing.PUT}
    names |= {spec.name for adapter in w.adapters.values() for spec in adapter.primitives}
    lexicon = load()
    return tuple((name, phrase) for name in sorted(names)
                 for phrase in dict.fromkeys([generate.verb(name), *lexicon.verb_phrases(name)]))


def refused_measure(turn: Turn, refs: ReferenceState, resolution) -> bool:
    """A known action said with a measure ("look left ninety degrees", "move the cup five
    centimetres"): no action takes one and leaving it out changes what is done, so it is
    refused with that reason (an unknown action is refused as unknown)."""
    core = acts.core(resolution.semantics)
    measures = [w for w in turn.heard.ignored if _measure(w)]
    if not measures or core is None or core.name in turn.commands or not checks.known_or_asked(turn, resolution.semantics):
        return False
    if _beside_a_thing(core) or _measured_later(turn, core):  # "two spaces above the plate": the distance left out
        return False
    turn.record(refs, turn.nlu.Resolution("failed", reason=f"no action takes a measure ('{measures[0]}')"))
    done = phrases.verb_phrase(context.describer(turn, refs), core.name, [str(a) for a in core.args[1:]])
    turn.say(generate.no_measure(done, measures[0]))
    return True


def _beside_a_thing(core: Predicate) -> bool:
    """Whether an action puts a thing by another ("above the plate"), where a distance said with it can be left out
    and the relation still holds; a move's own distance ("two spaces to the left") would change the move."""
    return (core.name == placing.PUT and len(core.args) == 4 and isinstance(core.args[2], Constant)
            and core.args[2].name in (*placing.RELATIONS, placing.ROW, placing.COLUMN) and core.args[2].name != placing.ON)


_MOVING = frozenset({placing.PUT, placing.MOVE})


def _measured_later(turn: Turn, core: Predicate) -> bool:
    """Whether a measure, a distance or a second place said belongs to a later command of the utterance, the one
    that moves the thing ("take the block and slide it two spaces left": the slide's, not the grasp's)."""
    return core.name not in _MOVING and any(getattr(acts.core(part), "name", "") in _MOVING for part in turn.rest)


def _a_distance(words: str) -> bool:
    from engine.nlu import board_adjuncts, board_distances  # the parser's data, for deciding only

    return board_distances.is_distance(words) or board_adjuncts.is_gap(words)


def leaving_out(turn: Turn, refs: ReferenceState, resolution) -> tuple[object, list]:
    """A known action said with a direction it does not take ("raise the cup up high") or how
    to do it ("quickly"): done without them, and said so (the resolution kept, and the events
    that say what was left out)."""
    core = acts.core(resolution.semantics)
    if core is None or core.name in turn.commands or core.name in acts.LEARNING_GOALS or not checks.known_or_asked(turn, resolution.semantics):
        return resolution, []
    params = known.action_params(turn.state, core.name)
    extra = core.args[len(params):] if params is not None else ()
    beyond = _beyond_the_lesson(turn, refs, core.name, extra)  # "put the cup on the plate", `put` taught with one thing
    if beyond:
        turn.heard = turn.heard._replace(ignored=(*turn.heard.ignored, beyond))
    elif not all(isinstance(a, Constant) and known.is_direction(a.name) for a in extra):
        extra = ()
    directions = [] if beyond else [a.name.replace("_", " ") for a in extra]
    from engine.nlu import reasons  # the parser's data, for deciding only

    later = [w for w in turn.heard.ignored if (_measure(w) or _a_distance(w) or _a_place(w)) and _measured_later(turn, core)]
    set_aside = [w for w in turn.heard.ignored if not _courtesy(w) and not reasons.is_reason(w) and w not in later]
    why = [w for w in turn.heard.ignored if reasons.is_reason(w)][:1]
    manners = [w for w in set_aside if _manner(w)]
    unknown = [w for w in set_aside if not _manner(w) and _unknown_word(w)]
    places = [w for w in set_aside if not _manner(w) and w not in unknown and _a_place(w)]
    distances = [w for w in set_aside if _beside_a_thing(core) and w not in unknown + places
                 and (_measure(w) or _a_distance(w))]
    ways = [w for w in set_aside if not _manner(w) and w not in unknown + places + distances]
    things, turn.things_left_out = turn.things_left_out, ()
    left_out = directions + manners + ways + places + distances + unknown + [f"the {noun}" for noun in things]
    taken, turn.taken_as = heard_corrections(turn.heard) + turn.taken_as, ()
    turn.heard = turn.heard._replace(corrected=())  # said once, with the first command
    if not left_out and not taken and not why:
        return resolution, []
    turn.heard = turn.heard._replace(ignored=tuple(later))  # said once, with the first command that leaves them out
    kept = Predicate(core.name, core.args[: len(core.args) - len(extra)])
    act = resolution.semantics
    notes: list = [events.WordJudged(cause=turn.seq, word=words, judged="ignored", action=core.name, command=kept)
                   for words in left_out]
    done = phrases.verb_phrase(context.describer(turn, refs), kept.name, [str(a) for a in kept.args[1:]])
    if taken:
        done = f"{done}, {meaning.taking(taken)}"
    if why:  # "as I do not know where it is": the person's reason, from the robot's side
        done = f"{done}, {remarks.said_back(why[0])}"
    notes.append(say(turn.seq, generate.leaving_out(done, generate.verb(kept.name), directions, manners, ways,
                                                    unknown, things, places, distances)
                         if left_out else meaning.will(done), turn.speaker))
    return msgspec.structs.replace(resolution, semantics=Predicate(act.name, act.args[:2] + (kept,))), notes


def _beyond_the_lesson(turn: Turn, refs: ReferenceState, name: str, extra: tuple) -> str:
    """The words of what a learned action was told beyond the parameters it was taught with
    ("on the plate", "on each other"), or '' when that is nothing or only directions."""
    if name not in turn.state.goals.scripts or all(isinstance(a, Constant) and known.is_direction(a.name) for a in extra):
        return ""
    describe = context.describer(turn, refs)
    return " ".join("each other" if str(a) == quantities.EACH_OTHER else describe(str(a)) for a in extra)


PASS, GRASP = "pass", "graspObject"
FETCHING = frozenset({"fetch", "bring", "get", "retrieve", "collect"})  # a pick and bring, not a hand-over ("pass", "give")
WANTING = frozenset({"want", "need", "like", "love", "have"})  # "have": "can i have the cup" (as_asked_for)


def _fetching_said(text: str, robot_name: str) -> bool:
    """Whether the verb said is one of fetching ("fetch", "brought", "go get") or of wanting a thing
    ("I want my cup", "I'd like the cup": engine/nlu/utterances.py `as_asked_for`), by its lemma."""
    from engine.nlu import dictionary, meant

    return any(dictionary.lemma(w, dictionary.VERB) in FETCHING | WANTING
               for w in meant.said_words(text, robot_name)[:4])


def _means_fetching(verb: str) -> bool:
    from engine.nlu import dictionary, word_meaning

    return dictionary.lemma(verb, dictionary.VERB) in FETCHING or bool(word_meaning.verb_meanings(verb, sorted(FETCHING)))


def _with_core(semantics: Term, name: str, core: Predicate) -> Term:
    """The instruction with its action `name` done by the robot to the thing `core` acted on last."""
    rest = conjuncts(semantics.args[2])[1:]
    return Predicate(semantics.name, semantics.args[:2] + (conj([Predicate(name, (core.args[0], core.args[-1])), *rest]),))


_PROPERTY = re.compile(r"([a-z]\w*)\(([A-Z]\w*)\)")


def _thing_it_lacks(command: Term, kinds: tuple[str, ...]) -> str | None:
    """The noun of a command's thing when the robot has no word for it ("stapler(X)"); None otherwise."""
    core = acts.core(command)
    if core is None or core.arity != 2:
        return None
    thing = str(core.args[1])
    return next((name.replace("_", " ") for name, var in _PROPERTY.findall(str(command))
                 if var == thing and _lacks_a_word_for(name, kinds)), None)


def _lacks_a_word_for(name: str, kinds: tuple[str, ...]) -> bool:
    """Whether the robot has no word for a thing named `name`: not the lexicon's, not a kind in
    sight, and no kind of one by WordNet ("teacup" is a cup)."""
    from engine.nlu import dictionary, word_meaning
    from engine.nlu.lexicon import load

    return (name not in MARKS and not load().knows(name.replace("_", " ")) and name not in kinds
            and dictionary.NOUN in dictionary.kinds(name) and word_meaning.noun_kind(name, kinds) is None)


# What a reference's conjuncts mark besides its kind ("plural(X)", "definite(X)"): never a thing's noun
MARKS = frozenset({"plural", "seen", "definite", "indefinite", "inFocus", "activated", "familiar", "every", "other",
                   "asked", "negated"})


def _names_a_thing_it_lacks(semantics: Term) -> bool:
    """Whether a referent's property is a word the lexicon lacks ("stapler(X)"), the cheap test
    before WordNet is asked what kind of thing it is."""
    from engine.nlu import dictionary
    from engine.nlu.lexicon import load

    lexicon = load()
    return any(not lexicon.knows(name.replace("_", " ")) and dictionary.NOUN in dictionary.kinds(name)
               for name, _ in _PROPERTY.findall(str(semantics)))


def _phrasal_verb_it_lacks(lexicon, lemma: str, ws: list[str]) -> str | None:
    """'turn on', 'switch off': a verb and its particle (said after it or last) that WordNet has as
    one verb and the lexicon has no phrase of; None otherwise."""
    from engine.nlu import wordnet

    if len(ws) < 3 or not wordnet.available():
        return None
    for particle in (ws[1], ws[-1]):  # "turn on the light", "turn the oven off"
        if particle in _PHRASAL_PARTICLES and (ws[0], particle) not in lexicon.phrases \
                and wordnet.senses(f"{lemma} {particle}", wordnet.VERB):
            return f"{lemma} {particle}"
    return None


_PHRASAL_PARTICLES = frozenset({"on", "off", "up", "down", "over", "in", "out", "away", "around", "back"})
_AUXILIARIES = frozenset({"be", "have", "do", "will", "shall", "can", "may", "must", "need", "dare", "ought"})


def heard_corrections(heard) -> tuple[tuple[str, str], ...]:
    """The content words the parser corrected the spelling of ("cupp" as "cup"), said back."""
    return tuple(getattr(heard, "corrected", ()))


COURTESIES = ("if you can", "if you could", "if possible", "if you would", "for me", "thank you", "thanks",
              # a place said by pointing after the thing named ("the plate over there"): it adds nothing
              "here", "there", "over there", "over here", "right there", "right here")


def _courtesy(words: str) -> bool:
    """Politeness and discourse words set aside change nothing that is done, so they are not said
    to be left out ("please", "um", "if you can"); nor is a particle said last, which belongs to
    its verb ("throw it away": refused as unknown, "turn around": a look)."""
    from engine.nlu.lexicon import load

    lexicon = load()
    settings = lexicon.settings
    return (words in settings.politeness or words in settings.discourse_markers or words in COURTESIES
            or words in lexicon.particles or all(w in lexicon.standalone for w in words.split()))


def _manner(words: str) -> bool:
    """How to act ("quickly", "right away"): a lexicon manner word, or one word ending in -ly."""
    from engine.nlu.lexicon import load

    return tuple(words.split()) in load().settings.manner_words or (" " not in words and words.endswith("ly"))


def _a_place(words: str) -> bool:
    """A second place of a placement, set aside ("below the plate"): it opens with a placement phrase."""
    from engine.nlu.lexicon import load

    return any(words.startswith(p + " ") for p in load().placement_words)


def _unknown_word(words: str) -> bool:
    """One word the lexicon does not know, left out of a noun phrase ("the shiny cup")."""
    from engine.nlu.lexicon import load

    lexicon = load()
    return " " not in words and not lexicon.knows(words) and not lexicon.is_function_word(words)


def _measure(words: str) -> bool:
    """A measure set aside ("ninety degrees", "another five feet")."""
    from engine.nlu import utterances
    from engine.nlu.lexicon import load

    return utterances.without_measures(words.split(), load())[1] == [words]
