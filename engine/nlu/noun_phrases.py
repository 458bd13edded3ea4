"""Noun phrases the lexicon's categories do not take as said, read as the grammar means them
(docs/language/plurals.md, sections 1 and 5). Each is a rewrite of the words into a shape the
lexicon has, tried as one reading when the words as said do not parse (`reading`), except the
correlative "both X and Y", which parses wrongly as said ("both the cup": two cups) and is read
so before the first parse (`correlatives`).

- correlatives: "both the cup and the knife" -> "the cup and the knife";
- split coordination: "the red and (the) blue block(s)" -> "the red block and the blue block";
- exceptions: "all the blocks except (for) / but / apart from / other than / besides / excluding
  the red one" -> "all the blocks that are not red"; of a thing of another kind, "... that are not
  the cup";
- the quantified pronouns: "everything", "anything", "something" -> "every thing", "any thing",
  "a thing"; "a couple of" -> "two";
- free relatives: "whichever / whatever block is nearer to you" -> "the block that is nearer to you";
- a partitive with its group counted: "one of the two blocks" -> "one of the blocks";
- a left-dislocated topic: "the red one, point at it" -> "point at the red one";
- an end of the row, as typed (docs/language/terse.md): "the leftmost" -> "the leftmost one",
  "remove rightmost block" -> "remove the rightmost block", "left end block" -> "the leftmost block";
- a noun phrase of a relation only: "remove above red blocks" -> "remove the things above red blocks";
- a colour for the thing, after a determiner or a number: "add one red" -> "add a red one", "the 2
  blues" -> "the 2 blue ones", "take the blue" -> "take the blue one".
"""

from __future__ import annotations

from engine.nlu import bare_attributes, typed_noun_phrases
from engine.nlu.lexicon import Lexicon

_EXCEPT = (("except", "for"), ("apart", "from"), ("other", "than"), ("but", "not"), ("save", "for"), ("except",),
           ("but",), ("besides",), ("excluding",))
_UNIVERSAL = frozenset({"all", "every", "each", "everything", "both", "everyone"})
_EXCEPT_OPENERS = frozenset(m[0] for m in _EXCEPT)
_PRONOUNS = {"everything": ("every", "thing"), "anything": ("any", "thing"), "something": ("a", "thing"),
             "everyone": ("every", "thing")}
_FREE_RELATIVE = frozenset({"whichever", "whatever"})
_NUMBER_WORDS = frozenset({"two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"})
_RESUMPTIVE = ("it", "them")


def correlatives(text: str) -> str:
    """'Point at both the cup and the knife' -> 'Point at the cup and the knife' ("both ... and"
    joins two noun phrases; "both the cups" alone, a quantifier, is left as said)."""
    lowered = f" {text.lower()} "
    if " both " not in lowered or " and " not in lowered:
        return text
    ws = text.split()
    at = next((i for i, w in enumerate(ws) if w.lower() == "both"), None)
    if at is None or at + 1 >= len(ws) or ws[at + 1].lower() not in ("the", "a", "an", "this", "that", "my", "your"):
        return text
    if "and" not in (w.lower().strip(",") for w in ws[at + 2:]):
        return text
    return _relation_said_twice(ws, at) or " ".join(ws[:at] + ws[at + 1:])


# Relations that take "both X and Y" as two things the one is so related to ("the block touching both a
# red block and a blue block"): said of each ("touching a red block and touching a blue block"), never
# two things to act on.
_RELATIONS_BEFORE_BOTH = (("touching",), ("near",), ("beside",), ("behind",), ("next", "to"), ("close", "to"),
                          ("in", "front", "of"), ("adjacent", "to"), ("left", "of"), ("right", "of"))


def _relation_said_twice(ws: list[str], at: int) -> str | None:
    """'... touching both X and Y' -> '... touching X and touching Y'; None when no relation is before "both"."""
    lowered = [w.lower().strip(",") for w in ws]
    relation = next((r for r in _RELATIONS_BEFORE_BOTH if tuple(lowered[at - len(r):at]) == r), None)
    if relation is None:
        return None
    joint = next(i for i in range(at + 2, len(ws)) if lowered[i] == "and")
    return " ".join(ws[:at] + ws[at + 1:joint + 1] + list(relation) + ws[joint + 1:])


def reading(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """The words with each noun phrase of a shape above rewritten, or None when none is there."""
    out = list(ws)
    ranked_first, ranked_after = typed_noun_phrases.rewrites()  # "remove first block", "the rightmost red" (as typed)
    for rewrite in (_pronouns_split, _free_relative, _counted_partitive, _exception, _split_coordination, _dislocated,
                    *ranked_first, _row_end, *ranked_after, _relation_only,
                    *bare_attributes.rewrites(), _colour_for_the_thing):  # bare_attributes: "remove red on left"
        out = rewrite(lexicon, out) or out
    return out if out != ws else None


def _pronouns_split(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    if not any(w in _PRONOUNS or w == "couple" for w in ws):
        return None
    out: list[str] = []
    i = 0
    while i < len(ws):
        if ws[i:i + 3] == ["a", "couple", "of"]:
            out.append("two")
            i += 3
            continue
        out.extend(_PRONOUNS.get(ws[i], (ws[i],)))
        i += 1
    return out


def _free_relative(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'grab whichever block is nearer to you' -> 'grab the block that is nearer to you'."""
    at = next((i for i, w in enumerate(ws) if w in _FREE_RELATIVE), None)
    if at is None or at + 2 >= len(ws):
        return None
    verb = next((j for j in range(at + 1, min(len(ws), at + 5)) if ws[j] in ("is", "are")), None)
    if verb is None:
        return None
    return ws[:at] + ["the"] + ws[at + 1:verb] + ["that"] + ws[verb:]


def _counted_partitive(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'one of the two blocks' -> 'one of the blocks' (the group's number said again)."""
    for i in range(len(ws) - 2):
        if ws[i] == "of" and ws[i + 1] == "the" and ws[i + 2] in _NUMBER_WORDS and i >= 1:
            return ws[:i + 2] + ws[i + 3:]
    return None


def _exception(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'all the blocks except the red one' -> 'all the blocks that are not red'; 'every block but
    the cup' -> 'every block that is not the cup'."""
    for i in range(1, len(ws)):
        marker = next((m for m in _EXCEPT if tuple(ws[i:i + len(m)]) == m), None) if ws[i] in _EXCEPT_OPENERS else None
        if marker is None:
            continue
        group = _UNIVERSAL & set(ws[:i]) or (i >= 2 and ws[i - 2] == "the" and _plural_noun(lexicon, ws[i - 1]))
        if not group:  # "all the blocks but ...", "the blocks but not ..."
            continue
        rest = ws[i + len(marker):]
        if ws[i - 1] == "all":  # "point at all but the red block": all the things
            ws = ws[:i] + ["the", "things"] + ws[i:]
            i += 2
        if ws[i - 1] in _PLURAL_PRONOUNS:  # "all of them except the blue one": all of the ones that are not blue
            ws = ws[:i - 1] + ["the", "ones"] + ws[i:]
            i += 1
        verb = ["that", "are", "not"] if ws[i - 1].endswith("s") or "all" in ws[:i] else ["that", "is", "not"]
        return ws[:i] + verb + _each_denied(rest)
    return None


_PLURAL_PRONOUNS = frozenset({"them", "those", "these"})


def _each_denied(rest: list[str]) -> list[str]:
    """'the red one' -> 'red'; 'the cup and the spoon' -> 'the cup and not the spoon' (each one excepted)."""
    parts: list[list[str]] = [[]]
    for w in rest:
        if w == "and" and parts[-1]:
            parts.append([])
        else:
            parts[-1].append(w)
    said = [p[1:-1] if len(p) >= 3 and p[0] in ("the", "this", "that") and p[-1] in ("one", "ones") else p for p in parts]
    return [w for i, p in enumerate(said) for w in ((["and", "not"] if i else []) + p)]


# Words that say "except" after a universal ("all the objects apart from the plate", "everything
# other than the cup"); said of one thing ("the block apart from the others") they say where it is.
_EXCEPT_AFTER_ALL = (("apart", "from"), ("aside", "from"), ("other", "than"), ("besides",), ("excluding",),
                     ("save", "for"), ("but", "for"), ("with", "the", "exception", "of"), ("leaving", "out"))


def exceptions_after_all(text: str) -> str:
    """'point at all the objects apart from the plate' -> '... except the plate': after "all",
    "every", "each", "everything" or "both", these words name what the universal leaves out."""
    ws = text.split()
    lowered = [w.lower() for w in ws]
    first = next((i for i, w in enumerate(lowered) if w in _UNIVERSAL), None)
    if first is None:
        return text
    for i in range(first + 1, len(ws)):
        marker = next((m for m in (*_EXCEPT_AFTER_ALL, ("except",)) if tuple(lowered[i:i + len(m)]) == m), None)
        if marker is None:
            continue
        group = ws[:i]
        if lowered[i - 1] in _PRONOUNS:  # "everything except the cup": every thing (a noun the exception modifies)
            group = ws[:i - 1] + list(_PRONOUNS[lowered[i - 1]])
        elif lowered[i - 1] == "all":  # "point at all except the knife": all the things
            group = ws[:i] + ["the", "things"]
        rest = ws[i + len(marker):]
        return " ".join(group + ["except"] + _each_excepted(rest))
    return text


_OPENERS = frozenset({"the", "a", "an", "this", "that", "these", "those"})


def _each_excepted(rest: list[str]) -> list[str]:
    """'the cup and the spoon on the plate' -> 'the cup except the spoon on the plate': each of
    the noun phrases joined after "except" is excepted (an "and" before a determiner, no verb)."""
    out = list(rest)
    for j in range(1, len(out) - 1):
        if out[j].lower() == "and" and out[j + 1].lower() in _OPENERS:
            out[j] = "except"
    return out


def _split_coordination(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'the red and (the) blue block(s)' -> 'the red block and the blue block'."""
    for i in range(1, len(ws) - 3):
        if ws[i - 1] != "the" or ws[i] not in lexicon.adjectives or ws[i + 1] != "and":
            continue
        j = i + 2 + (ws[i + 2] == "the")
        if j + 1 >= len(ws) or ws[j] not in lexicon.adjectives:
            continue
        noun = _singular(lexicon, ws[j + 1])
        if noun is None:
            continue
        return ws[:i] + [ws[i], noun, "and", "the", ws[j], noun] + ws[j + 2:]
    return None


def _singular(lexicon: Lexicon, word: str) -> str | None:
    """The noun a word is, in the singular ("blocks": block), or None when it is no noun of the lexicon."""
    for noun in (word, word[:-1] if word.endswith("s") else "", word[:-2] if word.endswith("es") else ""):
        if noun and lexicon.word_kind(noun) == "noun":
            return noun
    return None


def _dislocated(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'the red one, point at it' -> 'point at the red one': a topic said first, then the command
    with a pronoun that stands for it."""
    if "," not in ws or ws[0] not in ("the", "that", "this", "those", "these"):
        return None
    comma = ws.index(",")
    command = ws[comma + 1:]
    if not command or command[0] not in lexicon.verb_words:
        return None
    at = next((i for i, w in enumerate(command) if w in _RESUMPTIVE), None)
    if at is None:
        return None
    return command[:at] + ws[:comma] + command[at + 1:]


_ENDS = {("leftmost",): "leftmost", ("rightmost",): "rightmost", ("left", "most"): "leftmost",
         ("right", "most"): "rightmost", ("left", "end"): "leftmost", ("right", "end"): "rightmost",
         ("far", "left"): "leftmost", ("far", "right"): "rightmost"}
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "every", "each", "all", "both", "my", "your"})


def _row_end(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'remove rightmost block' -> 'remove the rightmost block'; 'point at the leftmost' -> 'point
    at the leftmost one'; 'left end block' -> 'the leftmost block': the thing at an end of the row
    said as typed, with no determiner or no noun."""
    for i in range(len(ws)):
        end = next((e for e in _ENDS if tuple(ws[i:i + len(e)]) == e), None)
        if end is None:
            continue
        after = ws[i + len(end):]
        with_noun = bool(after) and (after[0] in lexicon.adjectives or _singular(lexicon, after[0]) is not None
                                     or after[0] in ("one", "ones"))
        far_place = end[0] == "far" and i >= 2 and ws[i - 1] == "the" and ws[i - 2] in _PLACE_PREPOSITIONS
        if (end[-1] == "end" or far_place) and not with_noun:
            continue  # "on the left end", "on the far left": a place, as the lexicon has it
        before = ws[:i] if i and ws[i - 1] in _DETERMINERS else [*ws[:i], "the"]
        return before + [_ENDS[end]] + (after if with_noun else ["one", *after])
    return None


# Not "over": right after a verb it is the verb's particle ("hand over the knife", "turn over the cup").
_RELATIONS = (("on", "top", "of"), ("in", "front", "of"), ("left", "of"), ("right", "of"), ("next", "to"), ("above",),
              ("below",), ("under",), ("underneath",), ("beneath",), ("beside",), ("behind",), ("near",))


def _relation_only(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'remove above red blocks' -> 'remove the things above red blocks', 'point at left of the cup'
    -> 'point at the things left of the cup': a verb's object said as its relation alone."""
    for i in range(1, len(ws) - 1):
        opens = ws[i - 1] in lexicon.verb_words or (i >= 2 and ws[i - 1] in ("at", "to") and ws[i - 2] in lexicon.verb_words)
        if opens and any(tuple(ws[i:i + len(r)]) == r and len(ws) > i + len(r) for r in _RELATIONS):
            return ws[:i] + ["the", "things"] + ws[i:]
    return None


_COUNTED_BY = frozenset({"the", "a", "an", "one", "two", "three", "four", "2", "3", "4", "this", "that", "these", "those",
                         "another", "every", "each", "all", "both", "some", "more", "other", "missing"})


def _colour_for_the_thing(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'add one red' -> 'add a red one'; 'the 2 blues' -> 'the 2 blue ones': a modifier said for the
    thing, after a determiner or a number, with no noun after it (each such in the words)."""
    out: list[str] = []
    for i, word in enumerate(ws):
        single = word in lexicon.adjectives
        plural = not single and word.endswith("s") and word[:-1] in lexicon.adjectives
        after = ws[i + 1:]
        if not (single or plural) or not i or ws[i - 1] not in _COUNTED_BY or _noun_follows(lexicon, after) \
                or _a_side_as_place(ws, i):
            out.append(word)
            continue
        if ws[i - 1] == "one":
            out[-1] = "a"
        out += [word if single else word[:-1], "ones" if plural else "one"]
    return out if out != ws else None


_SIDES = frozenset({"left", "right", "middle"})
_PLACE_PREPOSITIONS = frozenset({"to", "on", "in", "towards", "toward", "from"})


def _a_side_as_place(ws: list[str], i: int) -> bool:
    """'move the cup over to the left', 'in the middle': a side after a preposition and "the" is a place,
    not a thing of that side ("the left one")."""
    return ws[i] in _SIDES and i >= 2 and ws[i - 1] == "the" and ws[i - 2] in _PLACE_PREPOSITIONS


def _noun_follows(lexicon: Lexicon, ws: list[str]) -> bool:
    """Whether the words begin with a noun (or "one"), after any modifiers ("red block", "big one")."""
    for w in ws:
        if w in ("one", "ones") or _singular(lexicon, w) is not None:
            return True
        if w not in lexicon.adjectives:
            return False
    return False


def _plural_noun(lexicon: Lexicon, word: str) -> bool:
    """'blocks', 'boxes': a plural of a noun of the lexicon."""
    return word.endswith("s") and any(lexicon.word_kind(stem) == "noun" for stem in (word[:-1], word[:-2]) if stem)


_FLOATING = frozenset({"all", "both", "each"})
_AFTER_FLOATING = frozenset({"the", "of", "these", "those", "my", "your", "his", "her", "its", "their", "our", "this",
                             "that", "a", "an", "other", "others", "things", "objects", "blocks", "one", "ones", "together"})
_BE_PLURAL = frozenset({"are", "were", "be", "they", "them", "these", "those", "we"})


def floating_quantifiers(lexicon: Lexicon, text: str) -> str:
    """'the blocks that are all next to the plate' -> '... that are next to the plate'; 'are they
    both on the table?', 'put them all on the plate', 'the cups are each blue': a quantifier
    floated after a plural or after "are" says of every one of them what a plural says already;
    before a noun phrase ("are all the blocks red?", "all of them") it is the determiner, kept."""
    ws = text.split()
    lowered = [w.lower().strip(",.;:!?") for w in ws]
    if not _FLOATING & set(lowered):
        return text
    out = [w for i, w in enumerate(ws) if not (
        lowered[i] in _FLOATING and 0 < i < len(ws) - 1 and lowered[i + 1] not in _AFTER_FLOATING
        and w == lowered[i] and (lowered[i - 1] in _BE_PLURAL or _plural_noun(lexicon, lowered[i - 1])))]
    return " ".join(out) if len(out) != len(ws) else text


def one_in_digits(text: str) -> str:
    """'remove all except 1 red box', 'add 1 block' -> '... one red box': the digit 1 before a word and
    after no determiner is the number one (after "the" or a noun it is a name: "the 1 block", "block 1")."""
    if "1" not in text:
        return text
    ws = text.split()
    out = [("one" if w == "1" and 0 < i < len(ws) - 1 and ws[i + 1][:1].isalpha()
            and ws[i - 1].lower() not in ("the", "block", "box", "cube", "number", "row", "column", "layer") else w)
           for i, w in enumerate(ws)]
    return " ".join(out)
