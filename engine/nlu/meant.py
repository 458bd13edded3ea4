"""An utterance reworded with the known words its unknown words mean (engine/nlu/word_meaning.py):
"acquire the blue cup" -> "get the blue cup", "grab the cube" -> "grab the block", parsed, for
the robot to do it and say what it took each word as."""

from __future__ import annotations

import functools
from typing import NamedTuple, Sequence

from engine.nlu import dictionary, morphology, word_meaning
from engine.nlu.lexicon import load
from engine.nlu.parser import ParseResult, parse
from engine.nlu.utterances import strip_addressing, words

MOST_TRIED = 3  # the meanings of one word tried, best first (each costs a parse)


class Rewording(NamedTuple):
    taken: tuple[tuple[str, str], ...]  # (word as said, known word it was taken as), in the order said
    said: str
    parsed: ParseResult


def said_words(text: str, robot_name: str) -> list[str]:
    return list(_said_words(text, robot_name))


@functools.lru_cache(maxsize=256)
def _said_words(text: str, robot_name: str) -> tuple[str, ...]:
    lexicon = load()
    return tuple(strip_addressing(words(text, lexicon), lexicon, robot_name))


def verb_rewordings(text: str, word: str, known: Sequence[str], kinds: Sequence[str], speaker: str,
                    robot_name: str, agents: tuple[tuple[str, str], ...] = ()) -> list[Rewording]:
    """The utterance with the unknown verb `word` replaced by each known verb it may mean (best
    first, at most MOST_TRIED), and its unknown nouns by the kinds of `kinds` they name, each
    parsed; [] when the verb means none."""
    ws = said_words(text, robot_name)
    if word not in ws:
        return []
    out = []
    for meaning in word_meaning.verb_meanings(word, known)[:MOST_TRIED]:
        taken = {word: meaning.known, **_noun_kinds(ws, kinds)}
        said = _replaced(ws, taken)
        out.append(Rewording(tuple(taken.items()), said, parse(said, speaker, robot_name, agents)))
    return out


def noun_rewording(text: str, kinds: Sequence[str], speaker: str, robot_name: str,
                   agents: tuple[tuple[str, str], ...] = ()) -> Rewording | None:
    """The utterance with each noun the lexicon lacks replaced by the one kind of `kinds` (the
    scene's) it names a kind of, parsed; None when no noun changed."""
    ws = said_words(text, robot_name)
    taken = _noun_kinds(ws, kinds)
    if not taken:
        return None
    said = _replaced(ws, taken)
    return Rewording(tuple(taken.items()), said, parse(said, speaker, robot_name, agents))


def _noun_kinds(ws: list[str], kinds: Sequence[str]) -> dict[str, str]:
    """{noun said: the kind of `kinds` it names}, for the nouns the lexicon lacks ("cubes": blocks)."""
    lexicon = load()
    taken: dict[str, str] = {}
    for w in ws:
        if w.isalpha() and not lexicon.knows(w) and not lexicon.is_function_word(w) and dictionary.NOUN in dictionary.kinds(w):
            lemma = dictionary.lemma(w, dictionary.NOUN)
            kind = word_meaning.noun_kind(lemma, kinds)
            if kind is not None:
                taken[w] = kind if lemma == w else (morphology.plurals(kind) or (kind,))[0]
    return taken


def _replaced(ws: list[str], taken: dict[str, str]) -> str:
    return " ".join(taken.get(w, w) for w in ws).replace(" ,", ",")
