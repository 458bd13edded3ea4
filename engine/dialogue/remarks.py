"""A person's narration or remark that asks nothing of the robot (issue 27.3): "well I didn't see
a whole lot of the house", "I like the blue cup", "my friend made this plate", "we were in the
kitchen before". Such a sentence that did not parse is answered in one sentence that says what the
robot took from it, the person's words given back from the robot's side ("I take it that you did
not see a whole lot of the house; there is nothing for me to do."), never a list of ordinary words
it did not understand.

A sentence is a remark by its form: after the discourse markers, a subject (a personal or
demonstrative pronoun, or a determiner and its noun) and a finite verb (an auxiliary, or a verb
in the past or the third person by lemminflect's tables). A request said that way ("I want you to
...", "we need to ...", "you should ...", "I will ...") is not a remark: it stays the parser's.
"""

from __future__ import annotations

import re

from engine.dialogue import perception

_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")
_SAID = re.compile(r"[A-Za-z0-9]+(?:'[A-Za-z]+)?")  # "the code for crate 3", "under C25": numbers kept
_SENTENCE_END = re.compile(r"[.!?;]")
MARKERS = frozenset({"well", "so", "oh", "okay", "ok", "um", "uh", "hmm", "and", "but", "yeah", "actually", "anyway", "yes", "no",
                     "honestly", "like", "also", "plus", "sorry", "ah", "now", "alright", "see", "hey"})
SUBJECTS = frozenset({"i", "we", "he", "she", "they", "it", "this", "that", "there", "everyone", "everybody",
                      "nobody", "somebody", "someone", "people", "these", "those"})
DETERMINERS = frozenset({"my", "our", "his", "her", "their", "this", "that", "these", "those", "the", "a", "an"})
AUXILIARIES = frozenset({"am", "is", "are", "was", "were", "do", "does", "did", "have", "has", "had", "would",
                         "could", "might", "must", "may", "should", "can", "cannot", "not", "will", "shall"})
ADVERBS = frozenset({"just", "really", "never", "always", "also", "already", "actually", "still", "probably",
                     "usually", "often", "sometimes", "even", "only", "once", "recently", "finally", "then"})
SPEAKERS = frozenset({"i", "we"})  # a subject whose "will", "want", "need" makes a request or an announcement
# What makes the form a request or an announcement, not a remark, right after the subject.
ASKING = frozenset({"want", "wanted", "need", "needed", "would", "should", "must", "will", "shall", "let", "wish",
                    "am going", "are going", "have to", "had to"})
_CONTRACTIONS = (("can't", "can not"), ("won't", "will not"), ("n't", " not"), ("'m", " am"), ("'re", " are"),
                 ("'ve", " have"), ("'ll", " will"), ("'d", " would"))
_IS = frozenset({"it's", "that's", "there's", "he's", "she's", "here's", "everything's", "nothing's"})
# The person's words from the robot's side.
_PERSON = {"i": "you", "me": "you", "my": "your", "mine": "yours", "myself": "yourself", "we": "you", "us": "you",
           "our": "your", "ours": "yours", "ourselves": "yourselves", "your": "my", "yours": "mine",
           "yourself": "myself"}
_AGREEING = {("you", "am"): "are", ("you", "was"): "were", ("I", "are"): "am", ("I", "were"): "was"}


def words(text: str) -> list[str]:
    """The words, contractions written out: "didn't" -> 'did', 'not'."""
    return [w.lower() for w in said_words(text)]


# Words English says twice in a row on purpose ("I know that that is the cup", "what it is is ...").
_TWICE_ON_PURPOSE = frozenset({"that", "had", "is"})
_PUNCTUATION = re.compile(r"[,;:!?]|\.(?!\d)")


# "its the top left shelf": "its" typed for "it's" when what follows is no noun it owns.
_ITS_FOR_IT_IS = re.compile(r"^\s*its\s+(?=(?:the|a|an|not|on|in|at|near|by|under|behind|next)\b)", re.IGNORECASE)


def said_words(text: str) -> list[str]:
    """The words as said (their capitals kept: "on Sunday"), contractions written out, a word typed
    twice in a row once ("the module goes in in locker Z")."""
    out: list[str] = []
    after_a_mark: set[int] = set()  # "if you don't see it, it might be ...": a word again after a comma is no slip
    text = _ITS_FOR_IT_IS.sub("it is ", text) if text.lstrip()[:4].lower() == "its " else text
    for stretch in _PUNCTUATION.split(text.replace("\u2019", "'")):
        after_a_mark.add(len(out))
        for w in _SAID.findall(stretch):
            low = w.lower()
            if low in _IS:
                out += [low[:-2], "is"]
                continue
            full = next((low[: -len(short)] + whole if short not in ("can't", "won't") else whole
                         for short, whole in _CONTRACTIONS if low.endswith(short)), None)
            out += full.split() if full is not None else [w]
    return [w for i, w in enumerate(out)
            if i in after_a_mark or w.lower() != out[i - 1].lower() or w.lower() in _TWICE_ON_PURPOSE]


# Calling the robot before a remark ("robot I love you"): skipped only before a subject or a marker
# ("robot rights are human rights" keeps its subject).
VOCATIVES = frozenset({"robot", "bot"})


def _body(ws: list[str]) -> list[str]:
    i = 0
    while i < len(ws) and (ws[i] in MARKERS or ws[i] in VOCATIVES and i + 1 < len(ws)
                           and (ws[i + 1] in SUBJECTS or ws[i + 1] in MARKERS)):
        i += 1
    return ws[i:]


def _verb_at(ws: list[str]) -> int | None:
    """Where the subject ends and its finite verb is, or None when the words do not open that way."""
    if not ws:
        return None
    if ws[0] in SUBJECTS and len(ws) > 1 and _verb_here(ws, 1):
        return _verb_after(ws, 1, ws[0] in SPEAKERS)
    if _bare_plural(ws[0]) and len(ws) > 1 and _verb_here(["they", *ws[1:]], 1):  # "capacitors don't have screens"
        return _verb_after(ws, 1, False)
    if ws[0] in DETERMINERS:  # "this plate belonged to ...", "my old friend made it"
        return next((i for i in (2, 3) if i < len(ws) and _verb_here(ws, i) and _verb_after(ws, i, False) is not None),
                    None)
    return None


def _bare_plural(word: str) -> bool:
    """A noun in the plural with no determiner, the subject of what is said of every such thing
    ("Emitters have a pattern on the front", "modules are all the same colour"): not a word that
    opens a remark otherwise, nor a verb's third person ("goes", "has")."""
    from engine.nlu import morphology  # lemminflect's tables: the language decider's own NLU

    if len(word) < 4 or not word.isalpha() or not word.endswith("s") or word.endswith("ss") or word in SUBJECTS \
            or word in AUXILIARIES:
        return False
    lemmas = morphology.lemminflect_module().getAllLemmas(word)
    if not lemmas:  # a word of the task's own ("capacitors", "optimizers"): lemminflect lacks it, as the robot does
        return True
    return "VERB" not in lemmas and "NOUN" in lemmas and lemmas["NOUN"] != (word,)


def _verb_here(ws: list[str], i: int) -> bool:
    while i < len(ws) and ws[i] in ADVERBS:
        i += 1
    return i < len(ws) and (ws[i] in AUXILIARIES or ws[i] in ASKING or _finite(ws[i], ws[0]))


def _verb_after(ws: list[str], i: int, speaking: bool = True) -> int | None:
    """The finite verb at i (after any adverbs), or None when it makes a request of the words
    (`speaking`: the subject is the speaker's side, "I", "we": "my sister will come" is no request)."""
    while i < len(ws) and ws[i] in ADVERBS:
        i += 1
    if speaking and (ws[i] in ASKING or " ".join(ws[i:i + 2]) in ASKING):
        return None
    return i


def _finite(word: str, subject: str) -> bool:
    """A verb in the past or the third person, or in its base form after I, we or they."""
    from engine.nlu import morphology  # lemminflect's tables: the language decider's own NLU

    lemmas = morphology.lemminflect_module().getAllLemmas(word).get("VERB", ())
    if not lemmas:
        return False
    return word not in lemmas or subject in ("i", "we", "they")


# Advice said before a remark: "keep in mind that I can't see your screen", "just so you know, ..."
ADVICE = tuple(tuple(a.split()) for a in (
    "keep in mind that", "keep in mind", "bear in mind that", "bear in mind", "remember that", "note that",
    "please note that", "be aware that", "be advised that", "just so you know", "for your information", "fyi",
    "do not forget that", "don't forget that", "notice that", "know that", "you should know that", "the thing is",
    "mind that", "be careful because", "careful because"))
# A condition said before a remark: "if you don't see it, it might be in the box"
_CONDITION = re.compile(r"^\W*(?:(?:well|so|and|but|oh|okay|ok|now)\W+)*(?:if|when|whenever|unless|in case|once)\b"
                        r"[^,;]*,\s*(?:then\s+)?(?P<main>\S.*)$", re.I)


def is_remark(text: str) -> bool:
    """Whether a clause is a remark by its form (a subject and its finite verb, no request)."""
    ws = _body(words(text))
    return len(ws) >= 2 and _verb_at(_without_advice(ws)) is not None


def reply(text: str) -> str | None:
    """The one sentence for a remark that did not parse, or None when the words are no remark: a
    statement, advice given ("keep in mind that ..."), or one under a condition ("if you don't
    see it, it might be in the box"), the person's words given back from the robot's side."""
    said = from_my_side(text)
    return None if said is None else f"I take it that {' '.join(said[0] + said[1])}; there is nothing for me to do."


def from_my_side(text: str) -> tuple[list[str], list[str]] | None:
    """A remark's subject and the rest (its finite verb first), from the robot's side; None when
    the words are no remark. Advice said first is left out ("keep in mind that ..."); a condition
    said first goes with the subject, its comma kept ("if I do not see it, it | might be ...")."""
    if _SENTENCE_END.search(text.strip().rstrip(".!?")):  # "That's y. But put it there.": several sentences
        return None
    said = said_words(text)
    ws = _body([w.lower() for w in said])
    conditional = _CONDITION.match(text.strip())
    main = len(said_words(conditional["main"])) if conditional is not None and is_remark(conditional["main"]) else 0
    if not main:
        ws = _without_advice(ws)
    at = _verb_at(ws[len(ws) - main:]) if main else _verb_at(ws)
    if at is None or len(ws) < 2:
        return None
    at += len(ws) - main if main else 0
    kept = said[len(said) - len(ws):]
    kept[0] = kept[0].lower()  # a subject or its determiner, capitalised only because it was said first
    mine = _from_my_side(ws, kept)
    if main:  # "if I do not see it, it might be ...": the condition's comma kept
        mine[-main - 1] += ","
    return mine[:at], mine[at:]


def said_back(text: str) -> str:
    """Words the person said, from the robot's side: "as I do not know where it is" -> "as you do
    not know where it is"."""
    said = said_words(text)
    return " ".join(_from_my_side([w.lower() for w in said], said))


def _without_advice(ws: list[str]) -> list[str]:
    """The words after advice said first ("keep in mind that"), or as said when none opens them."""
    for advice in ADVICE:
        if tuple(ws[: len(advice)]) == advice and len(ws) > len(advice):
            return _body(ws[len(advice):])
    return ws


# Verbs whose object goes on with a bare verb ("let you know", "help you find it"): that "you" is "me".
_OBJECT_BEFORE_A_VERB = frozenset({"let", "lets", "make", "makes", "made", "help", "helps", "helped", "see", "saw",
                                   "watch", "watched", "hear", "heard", "have", "had", "bid"})


def _from_my_side(ws: list[str], said: list[str]) -> list[str]:
    """The words from the robot's side (I -> you, my -> your, you -> I or me), the rest as said."""
    out: list[str] = []
    for i, w in enumerate(ws):
        if w == "you":
            following = ws[i + 1] if i + 1 < len(ws) else ""
            before = ws[i - 1] if i else ""
            object_of = before in _OBJECT_BEFORE_A_VERB or before.endswith("ing")  # "letting you know": me
            out.append("I" if following in AUXILIARIES or _finite(following, "i") and not object_of else "me")
            continue
        mine = _PERSON.get(w, said[i])
        out.append(_AGREEING.get((out[-1] if out else "", mine), mine))
    return out


BEGIN = "beginAction"  # "I am moving the cup": the parser's reading of "am" before any unknown word


def said_of_the_speaker(semantics, text: str) -> str | None:
    """'I am tired', 'I'm hungry': the parser reads "am" before an unknown word as a demonstration
    begun (`beginAction`); a word that is no -ing form is how the person is, a remark."""
    from schemas.terms import Predicate

    if not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT" and semantics.arity == 3):
        return None
    begun = semantics.args[2]
    if not (isinstance(begun, Predicate) and begun.name == BEGIN and begun.arity == 1):
        return None
    state = begun.args[0]
    if not isinstance(state, Predicate) or state.arity != 1 or state.name.endswith("ing"):
        return None
    return reply(text)


def the_speakers_own(semantics, text: str, inferred_verbs: tuple[str, ...], teaching: bool) -> str | None:
    """'I adore your voice', 'we enjoy working with you', 'i apologize for not letting you know': the
    parser reads the speaker's own verb as an action the speaker does (STATEMENT(s,self,V(s,...))); a
    verb the robot does not know, said while nothing is taught (no step shown), is what the person
    does or feels, a remark given back from the robot's side, not an action to be taught."""
    from schemas.terms import Predicate, conjuncts

    if teaching or not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT" and semantics.arity == 3):
        return None
    done = conjuncts(semantics.args[2])[0]
    if not (isinstance(done, Predicate) and done.arity >= 1 and done.name in inferred_verbs
            and done.args[0] == semantics.args[0]):
        return None
    if perception.report(semantics, str(semantics.args[0])) is not None:  # "I see a knife": a claim it judges
        return None
    return reply(text)
