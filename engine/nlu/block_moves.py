"""Block-moving instructions as people write them for a board seen from above (issue 27.3/27.4;
the grammar is docs/language/blocks.md): the shapes that say where a block ends up, read as the
placement they ask for, before the words are parsed.

- a goal said of the block ("the red block should be north of the blue block", "X has to touch Y",
  "I want X to be below Y") or a result clause ("move X so that it is above Y"): a placement;
- an adjustment with an until-clause ("slide it right until it is even with / almost touching /
  just below Y"): where it stops is the placement. Touching is the side it comes from; even with,
  lined up or aligned with is Y's row or column across the way it slides (`ROW`, `COLUMN`, chosen
  by placing from where the block is);
- a corner or an edge touching another's ("so its top-left corner touches the bottom-right corner
  of Y", "against the right edge of Y", "at Y's top left corner"): adjacency at that corner or side;
- the board's directions: a block slid or moved by board units goes up the board (away from the
  robot, whose view of the table the board is), not into the air; the board's units ("one space", "a block length") said as spaces;
- degree words before a relation ("directly below", "right next to", "to the immediate left of") and
  a space named by its relation ("in the space to the left of Y"): the relation itself;
- an elliptical placement ("the red block, left of the blue block"): put it there.

Where the words of the board ("above", "north of", "southeast of") map to the table's relations is
the lexicon's [placements]. Every utterance passes here: one membership test of its words against
the words these shapes need decides whether any regular expression runs at all."""

from __future__ import annotations

import functools
import re
from typing import Callable

@functools.lru_cache(maxsize=128)
def _re(pattern: str) -> re.Pattern:
    """A pattern of this module, compiled once. With the placement phrases in it a pattern is some two
    thousand characters, whose compiling costs tens of milliseconds each time the re module's cache, which
    every module shares, has let it go: a long instruction, which tries many shapes, paid that often."""
    return re.compile(pattern)


PLACING_VERBS = ("move", "place", "put", "set", "slide", "push", "shift", "position", "drag", "nudge", "scoot",
                 "bring", "relocate", "lay", "drop", "get", "take", "pull")
SLIDING_VERBS = ("slide", "push", "shift", "drag", "nudge", "scoot", "pull")
NOT_SUBJECTS = frozenset({"you", "i", "we", "there", "this", "that", "what", "which", "who", "where", "how", "it",
                          "they", "he", "she", "simon", "robot"})
CLAUSE_WORDS = frozenset({"is", "are", "was", "were", "be", "that", "if", "when", "whenever", "which", "who", "where",
                          "because", "and", "or", "then", "goal", "task", "not", "do", "does"})  # no noun phrase of a block
ROW, COLUMN = "in_row_with", "in_column_with"  # the placing relations of "even with" across a slide

# Board units, as spaces: "block-length", "one cube space", "a block width".
_UNITS = re.compile(r"\b(?:block|cube|box|tile)s? (?:lengths?|spaces?|widths?|sizes?)\b")
_DEGREE = r"(?:(?:directly|immediately|just|right|exactly|perfectly|squarely|evenly|flush|completely|almost|nearly|" \
          r"slightly|roughly|approximately|about|horizontally|vertically|diagonally|precisely|straight|lined up|" \
          r"positioned|placed|sitting|aligned|located) )*"
_SIDE = r"(?:top|bottom|upper|lower|left|right|north|south|east|west|northeast|northwest|southeast|southwest)"
_CORNER = rf"(?P<c>{_SIDE}(?: {_SIDE})?) (?:hand )?(?:corner|edge|side|end|part)s?"
_NP = r"(?:the |a )(?:[a-z]+ ){0,3}?[a-z]+"
_CORNER_OF = re.compile(rf"(?:the )?{_CORNER} of (?P<ref>{_NP}|it)(?= with\b| and\b| so\b| then\b|$)")
_CORNER_POSSESSED = re.compile(rf"(?P<ref>{_NP}) ?'s {_CORNER}")
_OWN_CORNER = re.compile(rf"\b(?:its|it is|it s) {_CORNER}")
_TOUCHING = r"(?:is |are |be )?(?:just |almost |nearly |barely |only )?(?:touching|touches|touch|meets|meeting|" \
            r"hits|abuts|against|adjacent to|reaches|bumps into|next to)"
_ALIGNED = r"(?:is |are |be )?(?:almost |nearly |roughly |perfectly |evenly |directly |exactly |horizontally |" \
           r"vertically )*(?:even|aligned|lined up|in line|level|flush|parallel|equal|lines up|aligns|in a line|" \
           r"in the same (?:row|column|line)|not quite clearing|not quite clear of|just short of)(?: (?:with|to(?! the (?:left|right)\b)))?"
_DIRECTION = r"(?:up|down|left|right|forward|forwards|backward|backwards|back|north|south|east|west|upward|" \
             r"upwards|downward|downwards|to the left|to the right|towards you|toward you|away|away from you)"
# The board's top is away from the robot: up the board is toward the person, east the robot's right.
_BOARD_UP = {"up": "forward", "upward": "forward", "upwards": "forward", "north": "forward",
             "down": "backward", "downward": "backward", "downwards": "backward", "south": "backward",
             "east": "left", "west": "right"}
_HORIZONTAL = frozenset({"left", "right", "to the left", "to the right", "east", "west"})
_VERTICAL = frozenset({"up", "down", "forward", "forwards", "backward", "backwards", "back", "north", "south", "upward",
                       "upwards", "downward", "downwards", "towards you", "toward you", "away", "away from you"})
# The side touched first when a block slides one way into another: it ends on the far side of its way.
# (the board's up and east as _BOARD_UP has them; left and right are the person's by now: engine/nlu/board_frame.py)
_SLID_INTO = {"left": "to the right of", "right": "to the left of", "to the left": "to the right of",
              "to the right": "to the left of", "east": "to the right of", "west": "to the left of",
              "up": "behind", "upward": "behind", "upwards": "behind", "north": "behind",
              "away": "in front of", "away from you": "in front of", "backward": "in front of", "backwards": "in front of",
              "back": "in front of", "down": "in front of", "downward": "in front of", "downwards": "in front of",
              "south": "in front of", "forward": "behind", "forwards": "behind", "towards you": "behind",
              "toward you": "behind"}
# The side a block slid one way ends on once it is past another: the far side along its way.
_FAR_SIDE = {"to the right of": "to the left of", "to the left of": "to the right of", "behind": "in front of",
             "in front of": "behind"}
_PAST = {way: _FAR_SIDE[side] for way, side in _SLID_INTO.items()}
# A side of a thing on the board: its top is its side away from the robot (in front, as the person sees it).
_VERTICAL_SIDE = {"top": "in front of", "upper": "in front of", "north": "in front of", "bottom": "behind",
                  "lower": "behind", "south": "behind"}
_HORIZONTAL_SIDE = {"left": "left", "west": "right", "right": "right", "east": "left"}
_COMPASS = {"northeast": ("top", "right"), "northwest": ("top", "left"), "southeast": ("bottom", "right"),
            "southwest": ("bottom", "left")}
_OPPOSITE = {"top": "bottom", "upper": "lower", "bottom": "top", "lower": "upper", "left": "right", "right": "left",
             "north": "south", "south": "north", "east": "west", "west": "east"}
# The words each shape needs, so that an utterance without them costs one set test per shape.
_UNIT_WORDS = frozenset({"length", "lengths", "space", "spaces", "width", "widths", "size", "sizes"})
_DEGREE_WORDS = frozenset({"directly", "immediately", "just", "right", "exactly", "perfectly", "squarely", "direct",
                           "immediate", "very", "space", "spot", "slot", "position", "place", "square", "spaces",
                           "spots", "slots", "positions", "places", "squares", "diagonally", "straight"})
_GAP_WORDS = frozenset({"separated", "apart", "spaced", "space", "gap"})
_GOAL_WORDS = frozenset({"should", "must", "needs", "need", "has", "have", "ought", "want", "like"})
_TOLD_WORDS = frozenset({"moves", "placed", "moved", "positioned", "put"})  # "X moves to the left of Y"
_TOUCH_WORDS = frozenset({"touching", "touch", "touches", "against"})
_CORNER_WORDS = frozenset({"corner", "corners", "edge", "edges", "side", "sides", "end"})
_UNTIL_WORDS = frozenset({"until", "till", "til", "untill", "stopping", "ending", "coming"})
_BOARD_WORDS = frozenset({"up", "down", "north", "south", "east", "west", "upward", "upwards", "downward", "downwards",
                          "space", "square", "spot", "spots"})
_VERB_WORDS = frozenset(PLACING_VERBS)
DEGREE = _DEGREE  # for the board's other shapes (engine/nlu/board_distances.py)
PLACING_VERBS_SET = _VERB_WORDS


# "place X above Y now slide it left" ("now" is taken off before): a second command begins at "VERB it"
_NOT_BEFORE_A_COMMAND = ("and", "then", "to", "you", "i", "we", "can", "could", "will", "would", "should", "must", "may",
                         "might", "please", "not", "and then", "also", "just", "or", "so", "then")
_A_SECOND_COMMAND = re.compile("(?<=[a-z] )" + "".join(f"(?<!\\b{w} )" for w in _NOT_BEFORE_A_COMMAND)
                               + rf"(?=(?:{'|'.join(SLIDING_VERBS)}|move|place|put) it\b)")


def as_placements(ws: list[str], placement_words: tuple[str, ...], is_verb: Callable[[str], bool],
                  said_text: str = "") -> list[str]:
    """The words with each shape of the module's note said as the placement it asks for; the same
    words when none is said. `placement_words`: the lexicon's placement phrases (lexicon [placements]);
    `said_text`: the utterance as typed (its commas: "the red block, left of the blue block")."""
    said = set(ws)
    commas = "," in said_text or ":" in said_text
    if not (said & _VERB_WORDS or said & _GOAL_WORDS or said & _TOLD_WORDS or commas):
        return ws
    text = original = " ".join(ws)
    places = _placements(placement_words)
    if said & _UNIT_WORDS:
        text = _UNITS.sub(lambda m: "spaces" if m.group(0).endswith("s") else "space", text)
    if said & _DEGREE_WORDS:
        text = _without_degree_before(text, places)
    if ws and ws[0] in _VERB_WORDS and "it" in said:
        text = _A_SECOND_COMMAND.sub("then ", text)
    if said & _GAP_WORDS:
        text = _GAP.sub("", text)
    if said & _GOAL_WORDS:
        text = _goal_said(text, is_verb)
    if said & _TOLD_WORDS:
        text = _move_told(text, places, is_verb)
    if said & _TOUCH_WORDS:
        text = _without_touching(text, places)
    if said & _CORNER_WORDS:
        text = _corner_touching(text)
    if "so" in said:
        text = _result_clause(text, places)
    if said & _UNTIL_WORDS:
        text = _until_clauses(text, places)
    if said & _BOARD_WORDS:
        text = _board_directions(text)
    if commas:
        text = _elliptical(text, places, is_verb, said_text)
    return ws if text == original else text.split()


def without_second_place(ws: list[str], placement_words: tuple[str, ...]) -> tuple[list[str], str]:
    """A placement by two things at once ("above Y and below and to the left of Z", "south of Y and
    northwest of Z", "in the same row as Y but to the left of Z"): the words without the second place,
    and the second place as said ("" when there is none). The robot puts a thing by one other at a time:
    it does the first and says it left the second out (engine/language/unknown_words.py)."""
    if not ("and" in ws or "but" in ws) or not (set(ws) & _VERB_WORDS or set(ws) & _GOAL_WORDS or set(ws) & _TOLD_WORDS):
        return ws, ""
    text = " ".join(ws)
    places = _placements(placement_words)
    m = _SECOND_PLACE(places).search(text)
    if m is None or not _re(rf"\b(?:{places}) (?:the|a|an|it|block|blocks)\b").search(text[:m.start()]):
        return ws, ""
    return text[:m.start()].split(), m.group("second")


@functools.lru_cache(maxsize=4)
def _SECOND_PLACE(places: str) -> re.Pattern:
    # after a place and its thing: "and"/"but" [also] [it is] DEGREE PLACE the|a THING, to the command's end
    return re.compile(rf"(?<=[a-z]) ,? ?(?:and|but) (?:also |it is |is |be )?{_DEGREE}(?P<second>(?:{places}) (?:the|a|an) "
                      rf"(?:(?!then\b|and then\b)[a-z']+ ?)+?)(?=$| then\b| and then\b| ,)")


def placement_pattern(placement_words: tuple[str, ...]) -> str:
    """The placement phrases as one pattern (a phrase ending at a word's end)."""
    return _placements(placement_words)


def compiled(pattern: str) -> re.Pattern:
    """A pattern compiled once (see `_re`)."""
    return _re(pattern)


@functools.lru_cache(maxsize=4)
def _placements(placement_words: tuple[str, ...]) -> str:
    """A pattern of the placement phrases as a trie of their words (a long alternation is tried
    phrase by phrase at every position; a trie follows one branch), a phrase ending at a word's end."""
    trie: dict = {}
    for phrase in set(placement_words):
        node = trie
        for w in phrase.split():
            node = node.setdefault(w, {})
        node[""] = {}
    return _trie_pattern(trie) + r"(?![a-z])"


def _trie_pattern(node: dict) -> str:
    out = []
    for w, rest in sorted(node.items()):
        if not w:
            continue
        longer = rest.keys() - {""}
        if not longer:
            out.append(re.escape(w))
        elif "" in rest:
            out.append(f"{re.escape(w)}(?: {_trie_pattern(rest)})?")
        else:
            out.append(f"{re.escape(w)} {_trie_pattern(rest)}")
    return "(?:" + "|".join(out) + ")"


def _without_degree_before(text: str, places: str) -> str:
    """'directly below', 'right next to', 'to the immediate left of', 'in the space to the left of':
    the relation, its degree and its space said with it left out (a placement is adjacent anyway)."""
    text = _re(r"\b(to|on|at) the (?:direct|immediate|exact|very) (left|right)\b").sub(r"\1 the \2", text)
    text = _re(rf"\b(?:in|into|to|at) (?:the |an |a )?(?:first |next )?(?:empty |open |free )?(?:space|spot|slot|position|"
               rf"place|square)s? (?:that is |which is |that s )?(?=(?:directly |immediately |just |right )?{places}\b)").sub("", text)
    return _re(rf"\b(?:directly|immediately|just|exactly|perfectly|squarely|right|diagonally|straight)( (?:{places}))\b").sub(
        lambda m: m.group(1).lstrip() if not m.group(1).startswith(" of") else m.group(0), text)


# A gap said with an adjacent placement, which the placement's model leaves anyway ("slightly separated").
_GAP = re.compile(r"(?:,? (?:slightly|a little|a bit|just) (?:separated|apart|spaced apart|spaced out)(?: from (?:it|them))?|"
                  r",? (?:with|leaving) (?:a |one )?(?:small |little |tiny )?(?:space|gap) (?:between|in between)"
                  r"(?: (?:them|the two|the blocks))?)(?=$| ,| then\b| and\b)")
_MODAL = r"(?:should|must|needs to|need to|has to|have to|ought to|is to|will need to|will have to)"
_BE = r"(?:be|end up|go|sit|lie|rest|be placed|be put|be moved|be positioned|be located|be set|be sitting|be lying)"


def _goal_said(text: str, is_verb: Callable[[str], bool]) -> str:
    """'X should be below Y', 'X has to touch Y', 'I want X to be left of Y': put X there."""
    m = _re(rf"^(?:i want|i would like|i d like|i need) (?P<np>.+?) to {_BE} (?P<rest>.+)$").match(text)
    m = m or _re(rf"^(?P<np>.+?) {_MODAL} (?P<be>{_BE}|touch|be touching|be against|be adjacent to|"
                 rf"be next to) (?P<rest>.+)$").match(text)
    if m is None or not _a_subject(m.group("np"), is_verb) or _re(r"\b(?:as well|too|also)$").search(m.group("rest")):
        return text
    rest = _re(r"^(?:down|south) from ").sub("below ", _re(r"^(?:up|north) from ").sub("above ", m.group("rest")))
    if "be" in m.groupdict() and m.group("be") in ("touch", "be touching", "be against", "be adjacent to"):
        rest = ("touching " if _re(r"\b(?:corner|edge|side)s?\b").search(rest) else "next to ") + rest
    return f"put {m.group('np')} {rest}"


_TOLD = re.compile(r"^(?P<np>.+?) (?:moves|is moved|is placed|is put|is positioned|gets moved|gets placed)"
                   r"(?: over| across)? (?P<rest>.+)$")


def _move_told(text: str, places: str, is_verb: Callable[[str], bool]) -> str:
    """'X moves to the left of Y', 'X is placed so that its corner touches Y', 'X moves to Y's bottom
    right corner': the move told as it is to be done (a block that only was moved stays a report)."""
    m = _TOLD.match(text)
    if m is None or not _a_subject(m.group("np"), is_verb):
        return text
    rest = m.group("rest")
    if rest.startswith("so "):
        return f"move {m.group('np')} {rest}"
    corner = _re(rf"^{_DEGREE}(?:to |at |against )?(?P<p>(?:the )?{_CORNER} of .+)$").match(rest)
    if corner:
        return f"put {m.group('np')} at {corner.group('p')}"
    for said in (_re(r"^to (?:be )?").sub("", rest), rest):  # "moves to directly left of Y", "moves to the plate"
        placed = _re(rf"^{_DEGREE}(?P<p>(?:{places}) .+)$").match(said)
        if placed:
            return f"put {m.group('np')} {placed.group('p')}"
    return text


# Touching said with an adjacent placement, which its model has anyway ("under Y, touching it", "above and
# against Y", "so their corners touch", "to where they are touching").
_TOUCHING_TOO = re.compile(r"(?:,? (?:and )?(?:just |directly )?(?:touching|against) (?:it|them|each other)(?: on the \w+(?: side)?)?|"
                           r",? so (?:that )?(?:they|their (?:corners|edges|sides)|both) (?:are |will be )?(?:touching|touch|meet)|"
                           r",? to where they (?:are )?(?:touching|touch)|,? (?:and )?(?:so )?they (?:are )?touching)(?=$| then\b| and\b)")


def _without_touching(text: str, places: str) -> str:
    text = _TOUCHING_TOO.sub("", text)
    return _re(rf"\b(?P<p>{places}) and (?:directly |just )?(?:against|touching) ").sub(r"\g<p> ", text)


def _a_subject(np: str, is_verb: Callable[[str], bool]) -> bool:
    """Whether words are a noun phrase that can be the block spoken of ("the red block", "block 6")."""
    ws = np.split()
    return (0 < len(ws) <= 5 and ws[0] not in NOT_SUBJECTS and not is_verb(ws[0])
            and not CLAUSE_WORDS.intersection(ws) and "," not in np)


_VERB = "(?:" + "|".join(PLACING_VERBS) + ")"


_A_CLAUSE = re.compile(r"(?:\band then |\band |\bthen |, )(?=(?:" + "|".join(PLACING_VERBS) + r")\b)")


def _corner_touching(text: str) -> str:
    """A corner or an edge of the block against another's: put it at that corner or side of the other."""
    if not _re(r"\b(?:corner|edge|side|end)s?\b").search(text):
        return text
    clause = [m.end() for m in _A_CLAUSE.finditer(text)]
    start = clause[-1] if clause else 0
    head = _re(rf"(?P<verb>{_VERB}) (?P<np>it|its|{_NP})(?= so\b| s\b|'s\b| ?'s | at\b| to\b| against\b|"
               rf" with\b| touching\b| next to\b| in\b| on\b| (?:{_SIDE} )+(?:corner|edge|side))").match(text[start:])
    top = _re(rf"(?P<verb>{_VERB}) the (?P<c>{_SIDE}(?: {_SIDE})?) (?:hand )?(?:corner |edge |side )?of (?P<np>{_NP})"
              rf" (?:at|to|against|on|by) ").match(text[start:])
    if head is None and top is None:
        return text
    np = (head or top).group("np").strip()
    np = "it" if np == "its" else np
    text_all, text = text, text[start:]
    refs = [m for m in _CORNER_OF.finditer(text) if m.group("ref").strip() not in (np, "it", "its")]
    refs += [m for m in _CORNER_POSSESSED.finditer(text) if m.group("ref").strip() != np]
    if refs:
        side = _relation_of(refs[-1].group("c").split())
        ref = refs[-1].group("ref").strip()
    else:
        own = top or _OWN_CORNER.search(text) or next((m for m in _CORNER_OF.finditer(text)
                                                      if m.group("ref").strip() in (np, "it")), None)
        touched = _re(rf"\b(?:touch(?:es|ing)?|meets?|against|adjacent to|at|to) (?P<ref>{_NP})(?=$| with\b| and\b)").search(
            text[own.end():]) if own is not None else None
        if own is None or touched is None:
            return text
        side = _relation_of([_OPPOSITE.get(w, w) for w in own.group("c").split()])
        ref = touched.group("ref").strip()
    if side is None:
        return text
    return f"{text_all[:start]}put {np} {side} {ref}"


def _relation_of(sides: list[str]) -> str | None:
    """The placement phrase of a side or a corner of a thing ('bottom right' -> in front of and to the right of)."""
    parts = [p for w in sides for p in _COMPASS.get(w, (w,))]
    vertical = next((_VERTICAL_SIDE[w] for w in parts if w in _VERTICAL_SIDE), None)
    horizontal = next((_HORIZONTAL_SIDE[w] for w in parts if w in _HORIZONTAL_SIDE), None)
    if vertical and horizontal:
        return f"{vertical} and to the {horizontal} of"
    if vertical:
        return vertical
    return f"to the {horizontal} of" if horizontal else None


def _result_clause(text: str, places: str) -> str:
    """'move X so (that) it is above Y': put X above Y."""
    return _re(rf"^(?:{_VERB}) (?P<np>it|(?:the )?(?:[a-z]+ ){0,3}?[a-z]+) (?:{_DIRECTION} )?so (?:that )?(?:it|(?P=np)) (?:is|sits|lies|ends up|will be|"
               rf"would be|stays)? ?{_DEGREE}(?P<rest>(?:{places}) .+)$").sub(r"put \g<np> \g<rest>", text)


def _until_clauses(text: str, places: str) -> str:
    """'VERB [X] [DIRECTION] until CLAUSE', '..., stopping REL Y': put X where the clause says it stops."""
    if not _re(r"\b(?:until|till|til|untill|stopping|ending|coming)\b").search(text):
        return text

    def stopping(m: re.Match) -> str:
        place = _stopping_place(m, places) if m.group("stop") is None else _place_at("it", m.group("at"), places)
        if place is None:
            return m.group(0)
        joined = m.group("joined") or _re(r"(?:^|\b(?:and|then|,))\s*$").search(text[:m.start()])
        return place if joined else f"and {place}"
    return _without_path(_UNTIL.sub(stopping, text))


_CLAUSE_END = r"(?=$| , | and then | then | and slide | but )"
_UNTIL = re.compile(
    rf"(?:(?P<verb>\b{_VERB}\b)(?: (?P<np>it|{_NP}))?|\b(?P<joined>then|and)(?: it)?)(?: (?P<dir>{_DIRECTION}"
    rf"(?: and (?:to the )?(?:left|right))?))?(?: {_DEGREE.rstrip('*')}*)? (?:until|till|til|untill) (?P<clause>.+?)"
    rf"{_CLAUSE_END}|\b(?P<stop>stopping|ending up|coming to rest) (?P<at>.+?){_CLAUSE_END}")


_PATH = re.compile(rf"^(?P<verb>{_VERB}) (?P<np>{_NP}) (?:{_DIRECTION} )?(?:and )?(?:around|through|past|across|along|"
                   rf"alongside) .+? (?:and then |then |and )+put it (?P<rest>.+)$")


def _without_path(text: str) -> str:
    """'slide X up and around Y and then down until ...': the way there is the robot's, which lifts
    and sets the block down; where it stops is the placement."""
    m = _PATH.match(text)
    return f"put {m.group('np')} {m.group('rest')}" if m and " put it " not in m.group("rest") else text


def _place_at(thing: str, words: str, places: str) -> str | None:
    placed = _re(rf"^{_DEGREE}(?P<p>(?:{places}) .+)$").match(words)
    return f"put {thing} {placed.group('p')}" if placed else None


def _stopping_place(m: re.Match, places: str) -> str | None:
    clause, np, way = m.group("clause"), m.group("np"), (m.group("dir") or "").split(" and ")[0]
    subject = _re(rf"^(?P<s>it|they|{_NP}) (?=(?:is|are|s|'s|just|almost|nearly|{_TOUCHING}|{_ALIGNED})\b)").match(clause)
    thing = np or (subject.group("s") if subject and subject.group("s") not in ("they",) else "it")
    rest = clause[subject.end():] if subject else clause
    rest = _re(r"^(?:is|are|s|'s) ").sub("", rest)
    aligned = _re(rf"^{_ALIGNED} (?P<ref>.+)$").match(rest)
    placed = _re(rf"^{_DEGREE}(?P<p>(?:{places}) .+)$").match(rest)
    if placed and not (aligned and not _re(rf"^{_DEGREE}(?:{places}) ").match(aligned.group("ref"))):
        return _place_at(thing, rest, places)
    past = _re(r"^(?:just |well |completely )?(?:past|beyond|passed|clear of) (?P<ref>.+)$").match(rest)
    if past and way in _PAST:  # "slide it down until it is past Y": on Y's far side along the way
        return f"put {thing} {_PAST[way]} {past.group('ref')}"
    touched = _re(rf"^{_TOUCHING} (?P<ref>.+)$").match(rest)
    edge = _re(rf"^(?:the )?{_CORNER} of (?P<ref>.+)$").match(touched.group("ref")) if touched else None
    if edge:
        return f"put {thing} {_relation_of(edge.group('c').split()) or 'next to'} {edge.group('ref')}"
    if touched:
        return f"put {thing} {_SLID_INTO.get(way, 'next to')} {touched.group('ref')}"
    if aligned:
        across = "in column with" if way in _HORIZONTAL else "in row with" if way in _VERTICAL else "next to"
        return f"put {thing} {across} {aligned.group('ref')}"
    return None


_PLACE_HINT = r"(?:(?:to the |on the )?(?:left|right) of|above|below|under|beneath|behind|in front of|north|south|east|west|" \
              r"next to|beside)"


# "push it up to the plate", "slide it on the north side of the plate": a placement, not a direction
_NOT_A_PLACE = r"(?! (?:of|to|against|into|onto|on|next|beside|from|off|in|and|(?:hand )?(?:side|edge|corner|end|part)s?)\b)"


def _board_directions(text: str) -> str:
    """A block slid up, or moved up by board units, goes up the board: away from the robot, toward the person."""
    def board(m: re.Match) -> str:
        return f"{m.group('head')}{_BOARD_UP[m.group('dir')]}"
    slid = "(?:" + "|".join(SLIDING_VERBS) + ")"
    text = _re(rf"(?P<head>\b{slid}(?: it| {_NP})?(?: (?:a bit|a little|slightly|a little bit))? )"
               rf"(?P<dir>up|upward|upwards|north|down|downward|downwards|south|east|west)\b{_NOT_A_PLACE}").sub(board, text)
    # (clausegram) "move the red block south", "move it east": the compass is the board's, whatever the verb of moving
    text = _re(rf"(?P<head>\bmove (?:it|{_NP})(?: (?:a bit|a little|slightly|a little bit))? )(?P<dir>north|south|east|west)\b"
               rf"{_NOT_A_PLACE}").sub(board, text)
    text = _re(rf"(?P<head>\b{_VERB}(?: it| {_NP})? )(?P<dir>up|upward|upwards|north|down|downward|downwards|south)"
               rf"(?= (?:by )?(?:one|two|three|four|five|a|half a|an|[0-9]+) (?:spaces?|squares?|rows?)\b)").sub(board, text)
    if _re(rf"^{_VERB}\b").match(text):  # "..., then up one space", "and then slightly down": the block again
        text = _re(r"(?P<head>(?:\bthen|, and|\band) )(?P<degree>(?:a bit|a little|slightly|a little bit) )?(?P<dir>up|down)"
                   r"(?=$| (?:one|two|a|by|slightly|a bit|a little)\b)").sub(
            lambda m: f"{m.group('head')}move it {m.group('degree') or ''}{_BOARD_UP[m.group('dir')]}", text)
    # one board space: a small move ("slide it one space to the left"), or beside it ("one space left of Y")
    text = _re(rf"\b(?:one|a|1) (?:space|square|spot) (?=(?:directly |just |immediately )?{_PLACE_HINT})").sub("", text)
    text = _re(r"\b(?:by )?(?:one|a|1) (?:space|square|spot)\b").sub("a bit", text)
    return text


def _elliptical(text: str, places: str, is_verb: Callable[[str], bool], said_text: str) -> str:
    """'the red block, left of the blue block': put it there (the comma or colon as typed)."""
    before = _re(r"^\s*([^,:]+)[,:]").match(said_text.lower())
    if before is None:
        return text
    np = " ".join(re.findall(r"[a-z]+", before.group(1)))
    m = _re(rf"^{_DEGREE}(?P<rest>(?:{places}) .+)$").match(text[len(np) + 1:]) if text.startswith(np + " ") else None
    if not np or m is None or not _a_subject(np, is_verb):
        return text
    return f"put {np} {m.group('rest')}"


# The relation seen from the other block: "X should be below Y" is "Y is above X".
CONVERSE = {"above": "behind", "behind": "in front of", "in_front_of": "behind", "left_of": "to the right of", "right_of": "to the left of",
            "next_to": "next to", "behind_left_of": "in front of and to the right of",
            "behind_right_of": "in front of and to the left of", "in_front_left_of": "behind and to the right of",
            "in_front_right_of": "behind and to the left of"}
_KEPT = re.compile(r"^(?:please )?(?:do not|don't|dont|never|you should not|you must not) (?:move|touch|shift) (?P<x>.+?)[.!]*$")


def kept_still(sentences: tuple[str, ...], placement_relations: dict[str, str]) -> tuple[str, ...]:
    """'X should be below Y. Do not move X.': Y is the block to move, to the other side of X
    ("Put Y above X."); the sentence that keeps X still stays, said after it."""
    if len(sentences) < 2 or not any(_KEPT.match(s.lower()) for s in sentences[1:]):
        return sentences
    kept = {_plain(m.group("x")) for s in sentences[1:] if (m := _KEPT.match(s.lower()))}
    places = _placements(tuple(placement_relations))
    out = list(sentences)
    for i, sentence in enumerate(sentences):
        m = _re(rf"^(?P<x>.+?) {_MODAL} {_BE} {_DEGREE}(?P<rel>{places}) (?P<y>.+?)$").match(_plain(sentence))
        relation = CONVERSE.get(placement_relations.get(m.group("rel"), "")) if m else None
        if relation is not None and m.group("x") in kept:
            out[i] = f"Put {m.group('y')} {relation} {m.group('x')}."
    return tuple(out)


def _plain(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))
