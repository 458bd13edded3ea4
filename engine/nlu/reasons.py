"""A clause of reason or purpose said after a command, set aside (issue 27.4, the function words
family): "look for the cup as I do not know where it is", "point at the plate because I want to
see it", "grab the knife so that I can take it", "find the spoon since it is not on the plate".
It says why the person asks, which changes nothing the robot does: the command is done, and the
reason given back from the robot's side ("I will look for the cup, as you do not know where it is.").

A clause is one when a word that opens a reason (`OPENERS`) follows the command's first words and
is followed by a subject and at least one more word (a finite clause: "as I do not know", not
"as a tower"); a phrase of the lexicon that opens with such a word ("as you see it") or ends with it
("in the same row as") is no reason.
It runs to the end of the utterance, or to an "and" or "then" that opens another command.

A clause of purpose is one too: "so as (not) to" or "in order (not) to" and a verb ("move the cup
right of the plate so as to free some space"), or a bare "to" and a verb after a place said with its
thing ("put the knife beside the plate to keep the area neat"); said first, it runs to the comma
that ends it ("In order to tidy up, put the knife on the plate", "To make space, push the block left")."""

from __future__ import annotations

from engine.nlu import dictionary

OPENERS = (("because",), ("cause",), ("cos",), ("coz",), ("cuz",), ("since",), ("as",), ("so", "that"), ("so",),
           ("in", "order", "that"), ("given", "that"), ("seeing", "that"), ("now", "that"))
SUBJECTS = frozenset({"i", "you", "we", "it", "they", "he", "she", "there", "this", "that", "the", "my", "your",
                      "our", "its", "their", "both", "nobody", "someone", "somebody", "everyone", "these", "those"})
_FIRST = frozenset(o[0] for o in OPENERS)
NEXT = frozenset({"and", "then", "and_then"})


NOT_A_PURPOSE = frozenset({"be", "have", "do", "get", "go", "come", "end", "sit", "stay", "remain", "lie", "rest",
                           "stand", "touch"})  # "for the cup to be beside the plate": the state itself
PURPOSES = (("so", "as", "not", "to"), ("so", "as", "to"), ("in", "order", "not", "to"), ("in", "order", "to"),
            ("in", "an", "attempt", "to"), ("with", "the", "aim", "of"), ("to",))
_PURPOSE_FIRST = frozenset(p[0] for p in PURPOSES)
# the last word of a thing said before a bare "to": "... beside the plate to keep it neat", not "next to", "close to"
_NOT_A_THING = frozenset({"next", "close", "up", "adjacent", "near", "on", "back", "over", "closer", "nearer", "down",
                          "going", "want", "need", "like", "have", "how", "able", "ought", "used", "due", "according"})


def set_aside(ws: list[str], lexicon) -> tuple[list[str], list[str]]:
    """The words without a clause of reason or purpose said with the command, and that clause as said."""
    for i in range(2, len(ws) - 2):
        if ws[i] not in _FIRST:
            continue
        opener = next((o for o in OPENERS if tuple(ws[i:i + len(o)]) == o), None)
        if opener is None:
            continue
        start = i + len(opener)
        if start + 1 >= len(ws) or ws[start] not in SUBJECTS or _a_phrase_at(ws, i, lexicon) \
                or _a_phrase_ending_at(ws, i, lexicon):
            continue
        end = next((j for j in range(start + 2, len(ws) - 1) if ws[j] in NEXT and ws[j + 1] in lexicon.verb_words),
                   len(ws))
        return ws[:i] + ws[end:], [" ".join(ws[i:end])]
    return ws, []


def without_purpose(ws: list[str], lexicon) -> tuple[list[str], list[str]]:
    """A clause of purpose said first (to its comma) or after the command (to its end, or to an "and"
    or "then" before another command): the words without it, and it; the words and [] when none is said.
    Taken out before the board's shapes read the words: "to make space" names no board space."""
    if not _PURPOSE_FIRST.intersection(ws):  # most utterances: no purpose opened
        return ws, []
    said = _purpose_at(ws, 0, lexicon)
    command = 0 if not said else next((j for j in range(said + 2, len(ws)) if _a_command_at(ws, j, lexicon)), 0)
    if command:  # said first, to the command's verb: "to make space (,) push the block left"
        return ws[command:], [" ".join(ws[:command])]
    for i in range(3, len(ws) - 1):
        said = _purpose_at(ws, i, lexicon)
        if not said or ws[i:i + 1] == ["to"] and not _a_thing_said_before(ws, i, lexicon):
            continue
        end = next((j for j in range(said + 1, len(ws) - 1) if ws[j] in NEXT and ws[j + 1] in lexicon.verb_words),
                   len(ws))
        return ws[:i] + ws[end:], [" ".join(ws[i:end])]
    return ws, []


def _a_command_at(ws: list[str], j: int, lexicon) -> bool:
    """Whether a command's verb stands at word j, after a word of the clause before it ("to make space push ...")."""
    return ws[j] in lexicon.verb_words and not lexicon.is_function_word(ws[j - 1]) and ws[j - 1] not in lexicon.verb_words


def _purpose_at(ws: list[str], i: int, lexicon) -> int:
    """Where the verb of a clause of purpose opened at word i stands, or 0 when none is opened there."""
    opener = next((p for p in PURPOSES if tuple(ws[i:i + len(p)]) == p), None)
    verb = i + len(opener) if opener else len(ws)
    if verb >= len(ws) - 1 or not _a_verb(ws[verb], lexicon) or ws[verb] == "be" or opener == ("to",) and (
            _a_phrase_at(ws, i, lexicon) or ws[verb] in NOT_A_PURPOSE or i > 0 and not _opens_a_purpose(ws, verb)):
        return 0
    return verb


def _opens_a_purpose(ws: list[str], verb: int) -> bool:
    """Whether a bare "to" and the word at `verb` after a command are a purpose ("to keep the area neat"): its
    verb is a verb only, or a thing follows it ("to space on the right of Y" is a place, "to make space" first)."""
    return ws[verb + 1] in _THING_OPENERS or not dictionary.kinds(ws[verb]) - {"VERB"}


_THING_OPENERS = frozenset({"the", "a", "an", "it", "them", "this", "that", "these", "those", "some", "my", "your",
                            "everything", "things", "room", "space"})


def _a_verb(word: str, lexicon) -> bool:
    return word in lexicon.verb_words or word.isalpha() and dictionary.is_verb(word) and not lexicon.knows(word)


def _a_thing_said_before(ws: list[str], i: int, lexicon) -> bool:
    """Whether a bare "to" at word i follows a thing said with the place before it ("beside the plate
    to ..."): a purpose, not the place's own "to" ("next to", "give it to")."""
    before = ws[i - 1]
    return (before not in _NOT_A_THING and not lexicon.is_function_word(before) and before not in lexicon.verb_words
            and any(w in ("the", "a", "an", "it", "them") for w in ws[max(0, i - 4):i])
            and any(lexicon.is_function_word(w) for w in ws[1:i - 2]))


def is_reason(words: str) -> bool:
    """Whether words set aside are a clause of reason or purpose (they open with one of `OPENERS` or `PURPOSES`)."""
    ws = tuple(words.split())
    return any(ws[:len(o)] == o and len(ws) > len(o) + 1 and ws[len(o)] in SUBJECTS for o in OPENERS) or any(
        ws[:len(p)] == p and len(ws) > len(p) for p in PURPOSES)


def _a_phrase_at(ws: list[str], i: int, lexicon) -> bool:
    """Whether a phrase of the lexicon starts at word i ("as you see it")."""
    return any(tuple(ws[i:i + n]) in lexicon.phrases for n in range(2, lexicon.max_phrase + 1))


def _a_phrase_ending_at(ws: list[str], i: int, lexicon) -> bool:
    """Whether a phrase of the lexicon ends at word i ("in the same row as")."""
    return any(tuple(ws[j:i + 1]) in lexicon.phrases for j in range(max(0, i + 1 - lexicon.max_phrase), i))
