"""Asked to take a picture ("take a picture of that", "snap a photo of the cup", "can you film the
plate", "photograph the knife"): the robot sees, but keeps no pictures, so it says so in one
sentence and what it can do instead (look, and tell what it sees), never "I could not find a
picture" or the words it did not understand.

A picture is a noun whose most frequent sense WordNet files under a representation, a visual
communication or a show within `DEPTH` steps (a picture, a photo, a snapshot, a video, a drawing),
said after a verb of taking or making one within `GAP` words ("take a quick photo"); or the verb
itself is one of photographing ("photograph", "film", "videotape")."""

from __future__ import annotations

from engine.nlu import dictionary, wordnet
from engine.nlu.lexicon import load
from engine.nlu.meant import said_words

PICTURE_KINDS = frozenset({
    4076846,  # representation (a picture, a photograph, a snapshot, a sketch)
    6873252,  # visual communication (a video, a drawing)
    6619065,  # show (a film, a movie)
})
DEPTH = 3
GAP = 3  # words between the verb and the picture ("take a quick photo")
TAKING = frozenset({"take", "snap", "shoot", "get", "grab", "capture", "make", "record", "draw"})
PHOTOGRAPHING = frozenset({"photograph", "film", "videotape", "video", "snapshot", "photo"})


def is_picture(word: str) -> bool:
    """Whether a noun the lexicon lacks names a picture (see the module's note)."""
    lexicon = load()
    if not word.isalpha() or lexicon.knows(word) or not wordnet.available() or dictionary.NOUN not in dictionary.kinds(word):
        return False
    for sense in wordnet.senses(dictionary.lemma(word, dictionary.NOUN), wordnet.NOUN)[:1]:
        if sense.offset in PICTURE_KINDS or any(s.offset in PICTURE_KINDS for s, _ in wordnet.hypernym_closure(
                wordnet.NOUN, sense, DEPTH)):
            return True
    return False


def asked(text: str, robot_name: str) -> bool:
    """Whether the utterance asks the robot to take a picture (cheap when it names none)."""
    ws = said_words(text, robot_name)
    for i, w in enumerate(ws):
        lemma = dictionary.lemma(w, dictionary.VERB) if w.isalpha() else w
        if lemma in PHOTOGRAPHING and i + 1 < len(ws) and (i == 0 or ws[i - 1] in ("and", "then", "you", "please", "to")):
            return True
        if lemma in TAKING and any(is_picture(x) for x in ws[i + 1:i + 2 + GAP]):
            return True
    return False


def cannot_take_pictures() -> str:
    return "I cannot take pictures: I keep nothing of what I see; I can look at it and tell you what I see."


def in_command(semantics) -> bool:
    """Whether a parsed command is one of taking a picture: its verb photographs ("photograph the
    cup", a verb to learn) or its thing is a picture ("take a picture": graspObject of a picture)."""
    from engine.language import acts
    from schemas.terms import Predicate, conjuncts

    core = acts.core(semantics)
    if core is None or not isinstance(semantics, Predicate) or semantics.arity != 3:
        return False
    if dictionary.lemma(core.name, dictionary.VERB) in PHOTOGRAPHING:
        return True
    return any(isinstance(p, Predicate) and p.arity == 1 and is_picture(p.name) for p in conjuncts(semantics.args[2])[1:])

