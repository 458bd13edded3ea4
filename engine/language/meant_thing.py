"""A thing it lacks, close to one in sight, asked about: "Grab the mug." -> "I do not see a mug.
Do you mean the cup?" (a pending proposal, answered as every proposal is: engine/language/proposals.py).

A noun is close to a kind in sight when it is spelled one slip from the kind's name ("cupp",
"knive"), or when WordNet relates them: a sense of the noun and a sense of the kind under one
hypernym at most `MOST_STEPS` steps apart in all, whose definitions share words of substance
("mug": with handle, a drinking vessel; "cup": used for drinking, has a handle). Of the kinds
in sight only a clear nearest one is asked about (more shared words than any other): a question
the robot cannot phrase as yes or no is no help. A kind *of* a kind in sight ("beaker", a cup)
is taken as it without asking (engine/nlu/meant.py); this is the step after it.
"""

from __future__ import annotations

import functools
import re

from engine import world
from engine.language import acts, context, described_thing, proposals
from engine.wording import generate
from schemas import events
from schemas.references import ReferenceState
from schemas.terms import Predicate, Term, Variable, conj, conjuncts

MOST_STEPS = 4  # WordNet hypernym steps from the noun's sense and the kind's sense to a common one
NOUN_SENSES, KIND_SENSES = 8, 6
_MARKERS = ("definite", "indefinite", "familiar", "activated", "inFocus")
_VACUOUS = ("one", "thing", "item", "object", "other")
SHARED = 2  # words of substance the nearest kind's definitions share with the noun's, at least
# Words that say nothing of what a thing is like ("the quantity a mug will hold").
_EMPTY = frozenset("""a an the of or and to for in on with by from as is are be been was were that which who
used usually often made has have having its it at into than one some any small large something piece
containerful quantity will hold much her there where must consisting two several area this these them they
such other etc when""".split())


def asked(turn, before: ReferenceState, semantics: Term, failed: bool = False):
    """(references, False) once "Do you mean the cup?" is asked for a command whose one thing the
    robot lacks is close to one in sight; None when no such thing is (the failure is said). `failed`:
    the description fitted nothing (described_thing.after_a_failure says when that is asked about)."""
    from engine.nlu.lexicon import load  # the parser's data, for deciding only

    core = acts.core(semantics)
    if core is None or not isinstance(semantics, Predicate) or semantics.name != "INSTRUCT":
        return None
    lexicon = load()
    w: world.World = turn.state.world
    kinds = tuple(sorted({o.type for o in w.objects.values() if o.type}))
    named = [p for p in conjuncts(semantics.args[2])[1:] if isinstance(p, Predicate) and p.arity == 1
             and isinstance(p.args[0], Variable) and p.name.isalpha() and p.name not in kinds
             and p.name not in _MARKERS + _VACUOUS]
    unknown = [p for p in named if _a_noun(lexicon, p.name)] or [p for p in named if described_thing.a_new_word(turn, lexicon, p.name)]
    if len(unknown) != 1:
        return None
    noun = unknown[0].name
    if failed and not described_thing.after_a_failure(turn, lexicon, semantics, unknown[0]):
        return None
    kind = None if failed else closest_kind(noun, kinds)
    if kind is None:  # "the red gizmo": the one thing its colour, size or place picks out (described_thing)
        meant, refs, thing = described_thing.picked(turn, before, semantics, unknown[0])
    else:
        meant = _renamed(semantics, noun, kind)
        refs, resolution = turn.nlu.resolve(before, meant, turn.speaker)
        thing = resolution.bindings.get(str(unknown[0].args[0])) if resolution.status == "resolved" else None
    if thing is None:  # "the red mug", no red cup: nothing to ask about
        return None
    x = unknown[0].args[0]
    described = [p.name for p in conjuncts(semantics.args[2])[1:] if isinstance(p, Predicate) and p.args == (x,)
                 and p.name not in _MARKERS]
    question = generate.thing_meant(described, context.describer(turn, refs)(thing))
    turn.out.append(events.WordJudged(cause=turn.seq, word=noun, judged="suggested", action=core.name,
                                      command=meant))
    reason = f"'{noun}' is close to '{kind}'" if kind else f"'{noun}' is not a kind I see"
    return proposals.ask_to_do(turn, before, (meant,) + tuple(turn.rest), question, reason), False


def _a_noun(lexicon, word: str) -> bool:
    """A noun of the lexicon's (of a kind this scene lacks) or one it does not know at all."""
    from engine.nlu import dictionary

    kind = lexicon.word_kind(word)
    return kind == "noun" or not lexicon.knows(word) and dictionary.NOUN in dictionary.kinds(word)


def _renamed(semantics: Predicate, noun: str, kind: str) -> Predicate:
    parts = [Predicate(kind, p.args) if isinstance(p, Predicate) and p.name == noun else p
             for p in conjuncts(semantics.args[2])]
    return Predicate(semantics.name, semantics.args[:2] + (conj(parts),))


@functools.lru_cache(maxsize=1024)
def closest_kind(noun: str, kinds: tuple[str, ...]) -> str | None:
    """The one kind of `kinds` that `noun` is a slip of or close to by WordNet, or None."""
    slips = [k for k in kinds if _one_slip(noun, k)]
    if slips:
        return slips[0] if len(slips) == 1 else None
    from engine.nlu import wordnet

    if not wordnet.available():
        return None
    scores = {}
    for sense in wordnet.senses(noun, wordnet.NOUN)[:NOUN_SENSES]:
        up = {s.offset: d for s, d in ((sense, 0),) + wordnet.hypernym_closure(wordnet.NOUN, sense, MOST_STEPS)}
        said = _substance(sense)
        for kind in kinds:
            if _steps_apart(up, kind) > MOST_STEPS:
                continue
            shared = len(said & _kind_words(kind)) + (3 if kind in said or noun in _kind_words(kind) else 0)
            scores[kind] = max(scores.get(kind, 0), shared)
    ranked = sorted(scores.items(), key=lambda kv: (-kv[1], kv[0]))
    if not ranked or ranked[0][1] < SHARED or len(ranked) > 1 and ranked[1][1] >= ranked[0][1]:
        return None
    if wordnet.sister_terms(noun, ranked[0][0], NOUN_SENSES, KIND_SENSES):
        return None  # another thing of the same kind ("fork" and "spoon": cutlery), not a word for it
    return ranked[0][0]


def _one_slip(noun: str, kind: str) -> bool:
    from rapidfuzz.distance import OSA

    return noun != kind and abs(len(noun) - len(kind)) <= 2 and OSA.distance(noun, kind) <= (1 if len(kind) <= 5 else 2)


def _steps_apart(up: dict[int, int], kind: str) -> int:
    from engine.nlu import wordnet

    best = 99
    for sense in wordnet.senses(kind, wordnet.NOUN)[:KIND_SENSES]:
        for s, d in ((sense, 0),) + wordnet.hypernym_closure(wordnet.NOUN, sense, MOST_STEPS):
            if s.offset in up:
                best = min(best, d + up[s.offset])
    return best


@functools.lru_cache(maxsize=64)
def _kind_words(kind: str) -> frozenset[str]:
    from engine.nlu import wordnet

    out: set[str] = set()
    for sense in wordnet.senses(kind, wordnet.NOUN)[:KIND_SENSES]:
        out |= _substance(sense)
    return frozenset(out)


def _substance(sense) -> frozenset[str]:
    """The words of substance of a sense: its definition's, its own and its hypernyms' names."""
    from engine.nlu import wordnet

    text = " ".join([wordnet.gloss(wordnet.NOUN, sense.offset), *sense.words,
                     *(" ".join(wordnet.synset(wordnet.NOUN, h).words) for h in sense.hypernyms[:2])])
    return frozenset(_stem(w) for w in re.findall(r"[a-z]+", text.lower()) if len(w) > 2 and w not in _EMPTY)


def _stem(word: str) -> str:
    return word[:-1] if word.endswith("s") and len(word) > 4 else word
