"""Parsing an utterance with the CCG lexicon into semantics; never raises."""

from __future__ import annotations

import functools
import re

import msgspec
from nltk.ccg import chart as ccg
from nltk.ccg.combinator import BackwardApplication, BackwardCombinator, ForwardApplication
from nltk.ccg.lexicon import Token
from nltk.sem.logic import ApplicationExpression, ConstantExpression, Expression, Variable

from engine.nlu import (bare_attributes, centre_words, colour_nouns, compass_words, degree_words, dictionary, fronted_turns, memo,
                        noun_phrases, of_a_group, own_arm, partitives, presentations, readings, run_ons, shared_object, typed_noun_phrases)
from engine.nlu.lexicon import Lexicon, load, role_of_unknown, without_verbs
from engine.nlu.semantics import SemanticsError, to_term
from engine.nlu.utterances import NOUN_PHRASE_OPENERS, UtteranceError, tokenize
from schemas.terms import Constant, Predicate, Term

#: A chart with more edges than this is abandoned (a bound on time that needs no clock).
MAX_EDGES = 5000
#: The edges all the readings of one utterance may add, in all (engine/nlu/readings.py).
READING_EDGES = 1500


class Effort:
    """What one utterance's parses may still cost: the chart edges left for all of them (the
    words as said and every reading tried after: no more than one chart's bound in all), and
    which entries they may use (tier 1: those of a noun modified by a phrase too)."""

    def __init__(self) -> None:
        self.edges = MAX_EDGES
        self.tier = 0
#: NLTK's ApplicationRuleSet, as its two combinators: forward (X/Y Y) and backward (Y X\\Y).
_COMBINATORS = (ForwardApplication, BackwardApplication)
# Full-span categories a sentence may have, in order of preference, and how each becomes an act.
_IMPERATIVE = Expression.fromstring(r"\V.INSTRUCT(SPEAKER,self,V(self))")
_REPLY = Expression.fromstring(r"\Q.REPLY(SPEAKER,self,Q(\y.y))")
_DIRECTION_REPLY = Expression.fromstring(r"\d.REPLY(SPEAKER,self,d)")
# "On the plate." answers "Where should I put the cup?": placeAt(on,Y) ∧ plate(Y) ∧ definite(Y)
_PLACE_REPLY = Expression.fromstring(r"\L.REPLY(SPEAKER,self,L(\r p.placeAt(r,p)))")
_ACTS_OF = {"VP": _IMPERATIVE, "NP": _REPLY, "Dir": _DIRECTION_REPLY, "Place": _PLACE_REPLY}
_SELF_NP = Expression.fromstring(r"\P.P(self)")
_SPEAKER_NP = Expression.fromstring(r"\P.P(SPEAKER)")


class ParseResult(msgspec.Struct, frozen=True):
    ok: bool
    semantics: Term | None = None
    text_form: str = ""
    unknown_words: list[str] = []
    inferred_verbs: list[str] = []
    error: str = ""
    parts: list[Term] = []  # a coordination ("grab the knife and look up"): every command, in order
    ignored_words: list[str] = []  # how to act ("quickly"), an instrument, a phrase set aside: taken out and said
    corrected: list[tuple[str, str]] = []  # (said, taken as): content words whose spelling was corrected
    understood: str = ""  # a failure's longest part understood, in words (for one focused question)


def parse(text: str, speaker: str, robot_name: str = "Simon", agents: tuple[tuple[str, str], ...] = (),
          vocabulary: tuple[str, ...] = (), taught: frozenset[str] = frozenset()) -> ParseResult:
    """Parse an utterance from `speaker`; failures come back as ok=False with a clear error.
    `agents`: (name, id) of the agents the utterance may name; `vocabulary`: the scene's words
    (types, colours) a misspelt word may be corrected to, besides the lexicon's; `taught`: verbs
    the person taught as actions of their own, read as the lesson read them, not as the lexicon's."""
    try:
        if not isinstance(text, str):
            return ParseResult(ok=False, error="the utterance is not text")
        r = _parse_cached(text, speaker, robot_name, tuple(agents), tuple(vocabulary), frozenset(taught))
        # a copy, so that a caller mutating its lists cannot change the cached result
        return msgspec.structs.replace(r, unknown_words=list(r.unknown_words), inferred_verbs=list(r.inferred_verbs),
                                       parts=list(r.parts), ignored_words=list(r.ignored_words),
                                       corrected=list(r.corrected))
    except Exception as exc:  # the parser must never take the engine down
        return ParseResult(ok=False, error=f"internal parser error: {type(exc).__name__}: {exc}")


@functools.lru_cache(maxsize=1024)
def _parse_cached(text: str, speaker: str, robot_name: str, agents: tuple[tuple[str, str], ...],
                  vocabulary: tuple[str, ...], taught: frozenset[str] = frozenset()) -> ParseResult:
    lexicon = load()
    text, aside = own_arm.rewritten(text)  # "move your hand to the knife and grab it": grab the knife
    shared = shared_object.rewritten(text.lower().rstrip(".!").split(), lexicon) if " and " in text or " then " in text else None
    text = " ".join(shared) if shared else text  # "grab and lift the cup": grab the cup and lift it
    r = parse_with(without_verbs(lexicon, taught) if taught else lexicon, text, speaker, robot_name, agents, vocabulary)
    return msgspec.structs.replace(r, ignored_words=[*aside, *r.ignored_words]) if aside and r.ok else r


def clear_cache() -> None:
    """Forget cached parses and the words worked out for them (benchmarks measure cold parses)."""
    _parse_cached.cache_clear()
    memo.clear()


def parse_with(lexicon: Lexicon, text: str, speaker: str, robot_name: str,
               agents: tuple[tuple[str, str], ...] = (), vocabulary: tuple[str, ...] = ()) -> ParseResult:
    """Parse with a given lexicon (tests and user lexicons); may raise on a broken lexicon.

    The utterance as said is parsed first with the lexicon's plain entries. When that fails, or
    leaves a word unknown that is not a verb to learn, readings of it are tried in turn
    (`engine.nlu.readings`): with the entries of tier 1 (a noun modified by a phrase), a particle
    moved back to its verb, misspellings corrected, and phrases set aside that change nothing done;
    the first that parses is taken, with what it changed."""
    effort = Effort()
    text = noun_phrases.correlatives(text)  # "both the cup and the knife": the two, not two cups
    text = noun_phrases.exceptions_after_all(text)  # "all the objects apart from the plate": except the plate
    text = noun_phrases.one_in_digits(text)  # "except 1 red box": except one red box
    text = noun_phrases.floating_quantifiers(lexicon, text)  # "the blocks that are all red": the blocks that are red
    text = presentations.as_existential(text)  # "On the left are two blocks.": there are two blocks on the left
    text = of_a_group.as_among(lexicon, of_a_group.fronted_by_number(text))  # "the middle one of the three blocks"
    text = run_ons.for_me(text)  # "get a cup for me": get me a cup
    text = compass_words.as_compass_points(text)  # "turn towards the east": turn east
    text = fronted_turns.turn_after(text)  # "to your left turn thirty degrees": turn thirty degrees to your left
    text = degree_words.without_degrees(lexicon, text)  # "pretty close to you": close to you
    text = degree_words.without_over_before_degree(text)  # "move it over a smidge to the right": a smidge
    text = colour_nouns.as_adjectives(lexicon, text)  # "the block whose colour is red": the block that is red
    text = typed_noun_phrases.without_shades(lexicon, text)  # "remove light red block": our colours are the scene's
    text = typed_noun_phrases.placed_plural_with_the(lexicon, text)  # "put red ones on blue ones": the red ones
    text = typed_noun_phrases.all_typed(lexicon, text)  # "remove all but left red block": all the things except it
    text = bare_attributes.without_more(lexicon, text)  # "add four more red blocks": four red blocks
    text = centre_words.as_nearest_the_middle(lexicon, text)  # "the one most in the center": closest to the middle
    first = _parse_said(lexicon, text, speaker, robot_name, agents, effort)
    if first.ok and any(w in lexicon.confusables or w in lexicon.sound_alikes for w in (*first.inferred_verbs, *first.unknown_words)):
        first = _as_sounded(lexicon, text, speaker, robot_name, agents, effort, first) or first  # "i cant see it"
    if first.ok and first.inferred_verbs and not readings.a_verb_mistyped(lexicon, first.inferred_verbs):
        # a verb to learn, unless it is a known one's first word ("pick the cup up") or mistyped ("grabb", "grabthe")
        return _with_particle_moved(lexicon, text, speaker, robot_name, agents, effort) or first
    if first.ok and not first.unknown_words:
        return first
    effort.tier, effort.edges = 1, min(effort.edges, READING_EDGES)
    with_a_verb_to_teach: ParseResult | None = None
    held: ParseResult | None = None  # the first reading that parsed leaving a word unknown
    for reading in readings.of(lexicon, text, robot_name, speaker, agents, vocabulary, first):
        if effort.edges <= 0:
            break
        if with_a_verb_to_teach is not None and not _may_know_the_verb(lexicon, with_a_verb_to_teach.inferred_verbs,
                                                                        reading.text.split()):
            continue  # it would take the same word for a verb again: only a reading without it may do better
        effort.tier = reading.tier
        again = _parse_said(lexicon, reading.text, speaker, robot_name, agents, effort)
        effort.tier = 1
        unseen = [w for w in again.unknown_words if w not in vocabulary]  # a word of the scene is known there
        if not again.ok or len(unseen) + first.ok > len(first.unknown_words):
            continue
        taken = msgspec.structs.replace(again, ignored_words=list(reading.set_aside) + again.ignored_words,
                                        corrected=list(reading.corrected))
        if not again.inferred_verbs and unseen and not first.ok:
            held = held or taken  # a later reading may know the word ("to the lef of the plate": left)
            continue
        if not again.inferred_verbs:
            return taken
        if with_a_verb_to_teach is None and not first.ok and all(map(dictionary.is_verb, again.inferred_verbs)):
            with_a_verb_to_teach = taken  # "smack the cup with the knife": an English verb the robot lacks
    if held is not None or with_a_verb_to_teach is not None:
        return held or with_a_verb_to_teach
    return first if first.ok else _for_a_person(first)


def _may_know_the_verb(lexicon: Lexicon, verbs: list[str], ws: list[str]) -> bool:
    """Whether a reading may read the words taken for unknown verbs otherwise: one of them is not
    in it (corrected, set aside), or is said with its particle ("pick up it")."""
    return not set(verbs) <= set(ws) or any(w in verbs and (w, ws[i + 1]) in lexicon.phrases
                                            for i, w in enumerate(ws[:-1]))


def _with_particle_moved(lexicon: Lexicon, text: str, speaker: str, robot_name: str,
                         agents: tuple[tuple[str, str], ...], effort: Effort) -> ParseResult | None:
    """'Pick the spoon up': parsed as 'pick up the spoon' when that needs no verb to learn."""
    moved = readings.particle_moved(lexicon, text, robot_name)
    if moved is None:
        return None
    again = _parse_said(lexicon, moved, speaker, robot_name, agents, effort)
    return again if again.ok and not again.inferred_verbs and not again.unknown_words else None


def _as_sounded(lexicon: Lexicon, text: str, speaker: str, robot_name: str,
               agents: tuple[tuple[str, str], ...], effort: Effort, first: ParseResult) -> ParseResult | None:
    """'I cant see the cup', 'it wont fit': a word the parse left to learn or unknown read as the
    word it sounds like or the contraction it spells without its apostrophe ('can not', 'will
    not'), when that parses with no word to learn; None when it does not."""
    swapped = readings.sounded(lexicon, text, robot_name, {*first.inferred_verbs, *first.unknown_words})
    if swapped is None:
        return None
    again = _parse_said(lexicon, swapped, speaker, robot_name, agents, effort)
    return again if again.ok and not again.inferred_verbs and not again.unknown_words else None


def _for_a_person(result: ParseResult) -> ParseResult:
    """A failure in words a person reads: no parser term, no function word called unknown."""
    if "\\" in result.error or "still expects" in result.error:
        return msgspec.structs.replace(result, error=result.error.split(" (")[0])
    return result


def _parse_said(lexicon: Lexicon, text: str, speaker: str, robot_name: str,
                agents: tuple[tuple[str, str], ...], effort: Effort) -> ParseResult:
    try:
        toks = tokenize(text, lexicon, robot_name, speaker, agents)
    except UtteranceError as exc:
        return ParseResult(ok=False, error=str(exc))
    unknown = sorted(set(toks.unknown), key=toks.unknown.index)
    if _too_many_unknown(lexicon, unknown):
        return ParseResult(ok=False, unknown_words=unknown, error=_not_understood(unknown))
    extra: dict[str, list[Token]] = {}
    in_verb_position = _in_verb_position(lexicon, toks.keys)
    for word in unknown:
        if word.isalpha() and word.isascii() and len(word) >= 2:
            extra[word] = lexicon.frame_tokens(word, word in in_verb_position)
    for word in toks.robot_mentions:
        extra[word] = [Token(word, lexicon.category("NP"), _SELF_NP)]
    for word in toks.speaker_mentions:
        extra[word] = [Token(word, lexicon.category("NP"), _SPEAKER_NP)]
    for word, agent in toks.agent_mentions.items():
        extra[word] = [Token(word, lexicon.category("NP"), _agent_np(agent))]
        if effort.tier:  # "Ada will give you the cup": what another agent does, said by the speaker
            extra[word].append(Token(word, lexicon.category("S/(S\\NP)"), _agent_statement(agent)))
    if toks.task:
        extra[toks.task] = [Token(toks.task, lexicon.category("Task"), ConstantExpression(Variable(toks.task)))]
    keys = _pairs_joined(lexicon, toks.keys)
    segments = _segments(keys, lexicon.settings.conjunctions)
    if len(segments) == 1:
        result = _parse_keys(lexicon, text, segments[0], extra, unknown, speaker, effort)
    else:
        result = _parse_sequence(lexicon, text, segments, extra, unknown, speaker, effort)
        if not result.ok and effort.tier and "and" in keys:
            # "the block closest to you and furthest to the left": an 'and' inside a noun phrase (reference family)
            whole = _parse_keys(lexicon, text, keys, extra, unknown, speaker, effort)
            result = whole if whole.ok else result
    if result.ok and toks.degree:
        result = _with_degree(result, toks.degree, lexicon.settings.degree_directions)
    if result.ok and (toks.manner or toks.measures or toks.reasons or toks.places):
        result = msgspec.structs.replace(result, ignored_words=toks.measures + toks.manner + result.ignored_words
                                         + toks.reasons + toks.places)
    if not result.ok and toks.adverbs:
        without = _without_words(text, toks.adverbs)
        plain = _parse_said(lexicon, without, speaker, robot_name, agents, effort) if without.strip() else result
        if plain.ok:
            return msgspec.structs.replace(plain, ignored_words=plain.ignored_words + list(toks.adverbs))
    if not result.ok and effort.tier and _a_bare_description(lexicon, keys):
        # "blue block in front of you next to a red block": a description said without its article is a definite one
        definite = _parse_said(lexicon, f"the {text}", speaker, robot_name, agents, effort)
        if definite.ok:
            return definite
    if not result.ok and "," in text:
        # "grab the knife, move it up and release it": the commas may separate commands
        commas = _parse_said(lexicon, text.replace(",", " and "), speaker, robot_name, agents, effort)
        if commas.ok and not commas.inferred_verbs:
            return commas
    return result


@functools.lru_cache(maxsize=256)
def _agent_np(agent: str) -> Expression:
    """A named agent as a noun phrase (read once for each agent: NLTK reads an expression slowly)."""
    return Expression.fromstring(rf"\P.P({agent})")


@functools.lru_cache(maxsize=256)
def _agent_statement(agent: str) -> Expression:
    return Expression.fromstring(rf"\V.STATEMENT(SPEAKER,self,V({agent}))")


def _in_verb_position(lexicon: Lexicon, keys: list[str]) -> set[str]:
    """The keys where a command's verb may stand: first, after a conjunction, or after a word
    that takes a command ("can you", "will", "how to")."""
    return {key for i, key in enumerate(keys)
            if i == 0 or keys[i - 1] in lexicon.settings.conjunctions or lexicon.takes_a_verb_after(keys[i - 1])}


def _too_many_unknown(lexicon: Lexicon, unknown: list[str]) -> bool:
    """More unknown words than a chart is built for: those tried as verbs (a word of no English
    kind, or a verb) are bounded by `max_unknown`, all of them by `max_unknown_words`."""
    as_verbs = [w for w in unknown if not dictionary.kinds(w) or dictionary.is_verb(w)]
    return len(as_verbs) > lexicon.settings.max_unknown or len(unknown) > lexicon.settings.max_unknown_words


def _without_words(text: str, removed: list[str]) -> str:
    for word in removed:
        text = re.sub(rf"\b{re.escape(word)}\b", " ", text, count=1, flags=re.IGNORECASE)
    return text


def _with_degree(result: ParseResult, degree: str, directions: tuple[str, ...]) -> ParseResult:
    """A degree word written on a move's direction: moveObject(self,X,left) -> ...left_a_bit
    (the goal manager scales a placement by it; a primitive move drops it)."""
    def walk(t: Term) -> Term:
        if not isinstance(t, Predicate):
            return t
        args = tuple(walk(a) for a in t.args)
        if t.name == "moveObject" and len(args) == 3 and isinstance(args[2], Constant) and args[2].name in directions:
            args = args[:2] + (Constant(f"{args[2].name}_{degree}"),)
        return Predicate(t.name, args)

    semantics = walk(result.semantics) if result.semantics is not None else None
    parts = [walk(p) for p in result.parts]
    text_form = " ; ".join(str(p) for p in parts) if parts else str(semantics)
    return msgspec.structs.replace(result, semantics=semantics, parts=parts, text_form=text_form)


def _segments(keys: list[str], conjunctions: tuple[str, ...]) -> list[list[str]]:
    """The keys split at the conjunctions: one list per command."""
    out: list[list[str]] = [[]]
    for key in keys:
        if key in conjunctions:
            out.append([])
        else:
            out[-1].append(key)
    return out


def _pairs_joined(lexicon: Lexicon, keys: list[str]) -> list[str]:
    """The keys without each 'and' that joins the two things of "between" ("between the cup and
    the plate": one phrase, not two commands); an 'and' after a group and before a modifier stays
    ("between two red blocks and close to you": two modifiers of one thing)."""
    out: list[str] = []
    pairing = False
    for i, key in enumerate(keys):
        if key == "and" and pairing:
            pairing = False
            if _opens_noun_phrase(lexicon, keys[i + 1] if i + 1 < len(keys) else ""):
                continue
        out.append(key)
        pairing = pairing or key.rsplit("_", 1)[-1] == "between"
    return out


_RELATION_CATEGORIES = ("(Place/NP)", "Rel", "(Pred/NP)", "((N\\N)/NP)")


def _opens_noun_phrase(lexicon: Lexicon, key: str) -> bool:
    """Whether a noun phrase starts at `key` ("the", "two", "red", "cup"), not a modifier ("close to")."""
    categories = _categories(lexicon, key)
    return bool(categories & {"NP", "N", "(NP/N)", "(N/N)"}) and not categories & set(_RELATION_CATEGORIES)


def _categories(lexicon: Lexicon, key: str) -> set[str]:
    """The categories of every entry of `key`, the ones added later included, as text."""
    return {str(t.categ()) for t in (*lexicon.entries.get(key, ()), *lexicon.later.get(key, ()))}


def _a_bare_description(lexicon: Lexicon, keys: list[str]) -> bool:
    """Whether the keys open with a noun or an adjective and no article or verb ("blue block in ..."),
    nor an article right after the first word ("close the plate": a verb the robot lacks)."""
    if not keys or keys[0] in lexicon.verb_words or keys[0] in NOUN_PHRASE_OPENERS or set(keys[1:2]) & NOUN_PHRASE_OPENERS:
        return False
    categories = _categories(lexicon, keys[0])
    return bool(categories & {"N", "(N/N)"}) and not any(c.startswith("((S") or c.startswith("(VP") for c in categories)


def _verb_prefix(lexicon: Lexicon, keys: list[str]) -> list[str]:
    """The keys of a command before its first noun phrase: 'grab the knife' -> ['grab']."""
    for i, key in enumerate(keys):
        if any(str(t.categ()) in ("(NP/N)", "NP") for t in lexicon.entries.get(key, ())):
            return keys[:i]
    return keys


def _parse_sequence(lexicon: Lexicon, text: str, segments: list[list[str]], extra, unknown: list[str],
                    speaker: str, effort: Effort) -> ParseResult:
    """Commands in a row, each parsed alone; a bare noun phrase ("... and the cup") takes the verb
    of the command before it."""
    results: list[ParseResult] = []
    previous: list[str] | None = None
    for keys in segments:
        if not keys:
            return ParseResult(ok=False, unknown_words=unknown,
                               error=f"could not understand '{text.strip()}': a command is missing before or after 'and' or 'then'")
        r = _parse_keys(lexicon, text, keys, extra, unknown, speaker, effort)
        if previous is not None and (_is_act(r.semantics, "REPLY") or not r.ok or keys[0] in r.inferred_verbs):
            keys, r = _with_verb_of(lexicon, text, previous, keys, r, extra, unknown, speaker, effort)
        if not r.ok:
            part = " ".join(k.replace("_", " ") for k in keys)
            return msgspec.structs.replace(r, error=r.error if r.unknown_words and r.error.startswith("I did not") else
                                           f"could not understand '{part}' in '{text.strip()}'")
        if not any(_is_act(r.semantics, act) for act in _IN_A_ROW):  # "listen to me and ..."
            part = " ".join(k.replace("_", " ") for k in keys)
            return ParseResult(ok=False, unknown_words=unknown, error=f"could not understand '{part}' as a command in '{text.strip()}'")
        results.append(r)
        previous = keys
    inferred = [v for r in results for v in r.inferred_verbs]
    parts = partitives.restricted([r.semantics for r in results])  # "look at the cups and grab the blue one"
    said = [r.semantics for r in results]
    text_form = " ; ".join(r.text_form for r in results) if parts == said else " ; ".join(map(str, parts))
    return ParseResult(ok=True, semantics=parts[0], text_form=text_form,
                       unknown_words=unknown, inferred_verbs=list(dict.fromkeys(inferred)),
                       parts=parts,
                       ignored_words=list(dict.fromkeys(w for r in results for w in r.ignored_words)))


def _with_verb_of(lexicon: Lexicon, text: str, previous: list[str], keys: list[str], r: ParseResult, extra,
                  unknown: list[str], speaker: str, effort: Effort) -> tuple[list[str], ParseResult]:
    """A command without its verb takes the verb of the command before it: "... and the cup"
    (a bare noun phrase), "look at the cup and then at the plate" (the verb's own preposition
    said again: look_at + at the plate -> look_at the plate). Kept as parsed when neither reads."""
    prefix = _verb_prefix(lexicon, previous)
    tries = [prefix + keys] if _is_act(r.semantics, "REPLY") or not r.ok else []
    if prefix and prefix[-1].endswith("_" + keys[0]):  # "at" read as an unknown verb is not a verb here
        tries.insert(0, prefix + keys[1:])
    for candidate in tries:
        again = _parse_keys(lexicon, text, candidate, extra, unknown, speaker, effort)
        # an unknown verb is taken only as the command before it took it ("tidy the cup and the knife")
        new_verbs = set(again.inferred_verbs) - set(r.inferred_verbs) - set(prefix)
        if again.ok and (_is_act(again.semantics, "INSTRUCT") or _there_is(again.semantics)) and not new_verbs:
            return candidate, again
    return keys, r


def _there_is(term: Term | None) -> bool:
    """'There is a plate and two blocks': a claim that things are there, said again of the next noun phrase."""
    from schemas.terms import Predicate, conjuncts

    core = conjuncts(term.args[2])[0] if _is_act(term, "STATEMENT") and term.arity == 3 else None
    return (isinstance(core, Predicate) and core.name == "claim" and core.arity == 1 and isinstance(core.args[0], Predicate)
            and core.args[0].name == "seen")


# The acts that may follow one another in one utterance: commands, courtesies, and statements
# ("the cup is blue and the plate is white": each judged in turn).
_IN_A_ROW = ("INSTRUCT", "SOCIAL", "STATEMENT")


def _is_act(term: Term | None, act: str) -> bool:
    from schemas.terms import Predicate

    return isinstance(term, Predicate) and term.name == act


def _parse_keys(lexicon: Lexicon, text: str, keys: list[str], extra, unknown: list[str], speaker: str,
                effort: Effort) -> ParseResult:
    """Parse one command's keys."""
    sub = lexicon.sub_lexicon(keys, extra, effort.tier)
    if not all(sub.categories(k) for k in keys):  # a word with no entry: no reading spans them all
        said = _not_understood(unknown) if unknown else f"could not understand '{_words(keys)}' as a sentence"
        return ParseResult(ok=False, unknown_words=unknown, error=said)
    chart = _chart(sub, keys, effort)
    if chart is None:
        return ParseResult(ok=False, unknown_words=unknown, error=f"'{text.strip()}' is too ambiguous to parse")
    found = _best(chart, len(keys))
    if not found:
        if unknown:
            return ParseResult(ok=False, unknown_words=unknown, error=_not_understood(unknown))
        return ParseResult(ok=False, error=_no_sentence(chart, keys), understood=_longest_part(chart, keys))
    for kind, edge in found:  # the first that is a whole proposition ("Ada will ...": not NP + VP)
        leaves: list[tuple[str, Token]] = []
        sem = _derive(chart, edge, leaves)
        if kind in _ACTS_OF:
            sem = ApplicationExpression(_ACTS_OF[kind], sem)
        try:
            term = to_term(sem, speaker, lexicon.settings.vacuous_properties)
        except SemanticsError:  # the term stays in the parser: a person reads only where it broke
            continue
        said = [w for w in unknown if w in keys]
        return ParseResult(ok=True, semantics=term, text_form=str(term), unknown_words=unknown,
                           inferred_verbs=_unknown_as(leaves, said, "verb"), ignored_words=_unknown_as(leaves, said, "left_out"))
    return ParseResult(ok=False, unknown_words=unknown, error=f"could not understand '{text.strip()}' as a sentence")


class _Chart:
    """The edges of one utterance's chart in the order they were made, each with the first pair
    of edges it was made of: all of NLTK's CCGChart that a parse reads (its derivation is the
    first; NLTK's bookkeeping of every other cost more than the combining). An edge is known by
    a key of numbers (its span, its category's number, its rule), not by NLTK's edge, which
    hashes and compares its category's structure at every lookup."""

    def __init__(self) -> None:
        self._keys: set[tuple] = set()
        self._edges: list = []  # in the order made
        self._children: dict[int, tuple] = {}  # id(edge) -> its first children
        self._spans: dict[tuple[int, int], list] = {}  # span -> its edges with their categories' numbers

    def has(self, key: tuple) -> bool:
        return key in self._keys

    def add(self, key: tuple, edge, number: int, children: tuple) -> None:
        """A new edge (`has(key)` was false), its category's number and the edges it was made of."""
        self._keys.add(key)
        self._edges.append(edge)
        self._children[id(edge)] = children
        self._spans.setdefault(edge.span(), []).append((edge, number))

    def parts(self) -> tuple[set, list, dict, dict]:
        """Its keys, edges, children and spans, for `_chart` to fill an edge's span at once (`add`
        does the same for one edge)."""
        return self._keys, self._edges, self._children, self._spans

    def num_edges(self) -> int:
        return len(self._edges)

    def edges(self) -> list:
        return list(self._edges)

    def spanning(self, span: tuple[int, int]) -> list[tuple[object, int]]:
        """(edge, its category's number) of the edges of a span, in the order made."""
        return list(self._spans.get(span, ()))

    def children(self, edge) -> tuple:
        return self._children[id(edge)]


def _chart(lex, keys: list[str], effort: Effort) -> _Chart | None:
    """Fill a CCG chart by application only; None when it grows past the edges left (which it
    spends). The edges are kept by start and end as they are made (NLTK's select scans every
    edge, which made a long utterance slow however few edges it had); the chart's own order is kept."""
    if len(_NUMBERS) >= _NUMBERS_MAX:  # a bound on the memory: forget them all, between charts
        _NUMBERS.clear()
        _COMBINED.clear()
    chart, n = _Chart(), len(keys)
    cells: list[list[list | None]] = [[None] * (n + 1) for _ in range(n)]  # [start][end]: (edge, its category's number)
    ends: list[list[int]] = [[] for _ in range(n)]  # [start]: the ends of its cells with edges, ascending
    for i in range(n):
        for token in lex.categories(keys[i]):
            number = _category_number(token.categ())
            key = (i, number, keys[i])  # as NLTK's leaf edge compares: position, category, word
            if not chart.has(key):
                edge = ccg.CCGLeafEdge(i, token, keys[i])
                chart.add(key, edge, number, ())
                cells[i][i + 1] = (cells[i][i + 1] or []) + [(edge, number)]
        if cells[i][i + 1]:
            ends[i].append(i + 1)
    made_keys, made_edges, children, spans = chart.parts()  # filled here: the inner loop's calls cost most
    for span in range(2, n + 1):
        for start in range(0, n - span + 1):
            end, row, made = start + span, cells[start], []
            for mid in ends[start]:  # every one before `end`: the cells are filled shortest first
                rights = cells[mid][end]
                if not rights:
                    continue
                for left, left_number in row[mid]:
                    combined = _COMBINED[left_number]
                    for right, right_number in rights:
                        found = combined.get(right_number)
                        if found is None:
                            found = combined[right_number] = _combined(left.categ(), right.categ())
                        for rule, (combinator, categ, number) in found:  # as NLTK's BinaryCombinatorRule.apply
                            key = (start, end, number, rule)
                            if key not in made_keys:  # an edge made again makes nothing new
                                edge = ccg.CCGEdge(span=(start, end), categ=categ, rule=combinator)
                                made_keys.add(key)
                                made_edges.append(edge)
                                children[id(edge)] = (left, right)
                                made.append((edge, number))
            if made:
                row[end] = made
                ends[start].append(end)
                spans[(start, end)] = list(made)
            if len(made_edges) > effort.edges:
                effort.edges = 0
                return None
    effort.edges -= chart.num_edges()
    return chart


def _category_number(categ) -> int:
    """A number for each category (equal categories, one number): what `_COMBINED` is indexed by."""
    number = _NUMBERS.get(categ)
    if number is None:
        number = _NUMBERS[categ] = len(_COMBINED)
        _COMBINED.append({})
    return number


def _combined(left, right) -> tuple:
    """(combinator, category, its number) of what the two combinators make of two categories, in
    NLTK's order: they depend on the categories alone, and the same pairs meet in every chart, so
    each pair is unified once (NLTK unifies them again for every pair of edges)."""
    return tuple((rule, (combinator, categ, _category_number(categ))) for rule, combinator in enumerate(_COMBINATORS)
                 if combinator.can_combine(left, right) for categ in combinator.combine(left, right))


_NUMBERS: dict[object, int] = {}
_COMBINED: list[dict[int, tuple]] = []  # by a left category's number: by a right one's, what they make
_NUMBERS_MAX = 20_000


_KINDS = {"S": "S", "(S\\NP)": "VP", "NP": "NP", "Dir": "Dir", "Place": "Place"}  # by a full span's category


def _best(chart: _Chart, n: int) -> list[tuple[str, object]]:
    """The full-span edges in order of preference: sentences, else imperative VPs, else answers
    (a noun phrase, a direction, a place); in chart order within a kind."""
    found = []
    for edge, _ in chart.spanning((0, n)):
        kind = _KINDS.get(str(edge.categ()))
        if kind:
            found.append((("S", "VP", "NP", "Dir", "Place").index(kind), len(found), kind, edge))
    return [(kind, edge) for _, _, kind, edge in sorted(found, key=lambda f: f[:2])]


def _derive(chart: _Chart, edge, leaves: list[tuple[str, Token]]) -> Expression:
    """The first derivation's semantics, unreduced (one simplify at the end is much cheaper
    than NLTK's normalisation at every step); collects the leaf tokens used."""
    if isinstance(edge, ccg.CCGLeafEdge):
        leaves.append((edge.leaf(), edge.token()))
        return edge.token().semantics()
    left, right = chart.children(edge)
    a = _derive(chart, left, leaves)
    b = _derive(chart, right, leaves)
    if isinstance(edge.rule(), BackwardCombinator):
        return ApplicationExpression(b, a)
    return ApplicationExpression(a, b)


def _unknown_as(leaves: list[tuple[str, Token]], unknown: list[str], role: str) -> list[str]:
    """Unknown words that the derivation used in this role (`lexicon.role_of_unknown`)."""
    out = []
    for word, token in leaves:
        if word in unknown and role_of_unknown(token) == role and word not in out:
            out.append(word)
    return out


def _not_understood(words: list[str]) -> str:
    quoted = ", ".join(f"'{w}'" for w in words)
    return f"I did not understand {quoted}."


def _words(keys: list[str]) -> str:
    return " ".join(k.replace("_", " ") for k in keys)


def _longest_part(chart: _Chart, keys: list[str]) -> str:
    """The longest part that was understood, in words."""
    best = (0, 0)
    for edge in chart.edges():
        s, e = edge.span()
        if e - s > best[1] - best[0]:
            best = (s, e)
    return " ".join(k.replace("_", " ") for k in keys[best[0] : best[1]])


def _no_sentence(chart: _Chart, keys: list[str]) -> str:
    """Name the longest part that was understood, to say where the sentence broke."""
    return f"could not understand '{_words(keys)}' as a sentence; the longest part understood is '{_longest_part(chart, keys)}'"
