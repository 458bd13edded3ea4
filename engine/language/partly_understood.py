"""An utterance that did not parse as a whole, read in part (issue 27.4; docs/language/partial.md).

The largest part of it that parses as a command the robot knows is its reading
(`engine.nlu.partial_readings`). What is left out decides what the robot does with it:
- nothing that changes what is done (a manner, an instrument, a reason, politeness or a fragment
  said before the command: "right so, grab the knife", "take the knife nice and easy like"): the
  command is done and what was left out said in one sentence, as a manner the parser set aside is;
- a description of the command's one thing ("grab the spoon, the shiny one i mean, ..."): the one
  of that kind in sight is taken and the words said, or the robot asks which (`focused.done_or_asked`);
- anything else (a second clause it cannot read, a place it cannot follow): one question that names
  the reading ("I did not follow 'do the thing with the fork'. Shall I grasp the knife?"), kept as a
  proposal (`proposals`): a yes does it, a no keeps everything as it was.
It runs only when every other reply to a failed parse has passed, behind a cheap guard."""

from __future__ import annotations

from typing import Callable


from engine.goals import phrases
from engine.language import acts, checks, context, focused, proposals
from engine.language.context import Heard, Turn
from engine.nlu import dictionary, partial_readings, reasons
from engine.nlu.lexicon import load
from engine.nlu.utterances import strip_addressing, words
from schemas.references import ReferenceState

MOST_TRIED = 3  # the readings parsed at most: a bound on what a failure costs
SILENT, MANNER, INSTRUMENT, REASON, DESCRIPTION, CONTENT = "silent", "manner", "instrument", "reason", "description", "content"
SET_ASIDE = frozenset({SILENT, MANNER, INSTRUMENT, REASON})  # kinds of span that change nothing done
#: Said before a command, they only open it ("right, grab the knife", "fine, take the cup").
_OPENERS = frozenset({"right", "alright", "fine", "good", "cool", "sure", "yes", "no", "lets", "let's", "see"})
#: A description of a thing opens with one of these ("the shiny one", "that one", "which is ...").
_DESCRIBING = frozenset({"the", "a", "an", "that", "this", "which", "who", "whose", "one", "it's", "its"})
_MEANS = frozenset({"with", "using", "by", "via"})
_BECAUSE = frozenset({"because", "cause", "cos", "coz", "cuz", "since"})
#: How much, said of how to act or how much to say ("a bit more", "a little"): a how-word.
_DEGREE = frozenset({"bit", "little", "lot", "more", "less", "tad", "touch", "smidge", "detail"})
_MANNER_OPENERS = (("in", "a"), ("in", "an"), ("like",), ("as",), ("nice", "and"), ("real",), ("ever",), ("very",))
#: Verbs that ask the robot to tell, not to act ("describe it a bit more"): a reading may begin there.
_ASKING = frozenset({"describe", "tell", "explain", "name", "list"})


def worth_reading(ws: list[str]) -> bool:
    """The cheap guard: three words or more, one of them a verb of the lexicon or one that asks."""
    return len(ws) >= 3 and any(_opens(w) for w in ws)


def _opens(word: str) -> bool:
    """Whether a command or a request to tell may begin at the word ("grab", "describe")."""
    return word in load().verb_words or word in _ASKING


def read_in_part(turn: Turn, refs: ReferenceState, parse: Callable[[str], object]) -> bool:
    """Done, asked about, or False (nothing said) when no part of the utterance reads as a command
    the robot knows. `parse`: the decider's parse of a text (taught verbs and names included)."""
    lexicon = load()
    ws = strip_addressing(words(turn.heard.text, lexicon), lexicon, turn.heard.robot_name, commas=True)
    if not worth_reading(ws):
        return False
    found = _best_reading(turn, ws, parse)
    if found is None:
        return False
    partial, parsed, parts = found
    said = _spans_said(partial, parsed)
    spans = [span for span, _ in said if span]
    kinds = [kind_of(span, first) for span, first in said if span]
    if _asks(parts[0]):
        return all(k in SET_ASIDE for k in kinds) and _answered(turn, refs, parts)
    if all(k in SET_ASIDE for k in kinds):
        _done_setting_aside(turn, refs, partial, parsed, parts, [s for s, k in zip(spans, kinds) if k != SILENT])
        return True
    if len(parts) == 1 and all(k in SET_ASIDE or k == DESCRIPTION for k in kinds):
        modifier = " ".join(" ".join(s) for s, k in zip(spans, kinds) if k == DESCRIPTION)
        if focused.done_or_asked(turn, refs, parsed, modifier):
            return True
    _ask(turn, refs, partial, parts, [s for s, k in zip(spans, kinds) if k != SILENT])
    return True


def _best_reading(turn: Turn, ws: list[str], parse):
    """(the partial reading, its parse, its commands) of the largest part that parses as commands
    the robot knows, trying at most MOST_TRIED; None when none does."""
    lexicon = load()
    tried = [p for p in partial_readings.partials(ws, _ends_a_noun, _opens) if _may_open(p.text)][:MOST_TRIED]
    for partial in tried:
        parsed = parse(partial.text)
        if not parsed.ok or parsed.semantics is None or parsed.unknown_words or parsed.inferred_verbs:
            continue
        parts = tuple(parsed.parts or [parsed.semantics])
        if all(acts.core(p) is not None and not acts.is_reply(p) and checks.known_or_asked(turn, p) for p in parts):
            return partial, parsed, parts
        if len(parts) == 1 and _asks(parts[0]):  # "describe it a bit more": a question, answered when all else is how
            return partial, parsed, parts
    return None


_PRONOUNS = frozenset({"it", "them", "one", "me", "this", "that", "these", "those", "him", "her", "us"})


#: Said before a command's verb ("can you grab ...", "you grab ...", "let's grab ...").
_BEFORE_A_VERB = frozenset({"can", "could", "would", "will", "you", "let", "lets", "let's", "now", "just", "do", "don't"})


def _may_open(text: str) -> bool:
    """Whether a reading may be a command or a request to tell: it opens with a verb, or a word said
    before one (a reading of no command is never parsed: a failure costs the parser most)."""
    first = text.split(" ", 1)[0]
    return _opens(first) or first in _BEFORE_A_VERB


def _asks(semantics) -> bool:
    return getattr(semantics, "name", "") == "QUESTION"


def _answered(turn: Turn, refs: ReferenceState, parts) -> bool:
    """The question answered; how much or how to say it is not a thing the robot varies."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module's callers)

    turn.heard = turn.heard._replace(parts=1)
    commands_in_order(turn, refs, parts, said=True)
    return True


def _ends_a_noun(word: str) -> bool:
    """A noun of the lexicon or a pronoun: a command's thing may end there ("grab the cup ...")."""
    return word in _PRONOUNS or load().word_kind(word) == "noun"


def _spans_said(partial, parsed) -> list[tuple[tuple[str, ...], bool]]:
    """(each span left out as said back, whether it was said first): the reading's, and those its own
    parse set aside; one of those that ends the words kept is one span with the words left out after
    it ("with your one" + "and only claw thingy")."""
    said = [(_said(span), start == 0) for span, (start, _) in zip(partial.left_out, partial.removed)]
    kept, last = partial.kept, (partial.removed[-1][1] == len(partial.words))
    for phrase in parsed.ignored_words:
        ws = tuple(phrase.split())
        if last and said and _without_commas(kept)[-len(ws):] == ws:
            said[-1] = (ws + tuple(w for w in partial.left_out[-1] if w != ","), said[-1][1])
        else:
            said.append((ws, False))
    return [(_without_courtesy(piece), first and not i) for span, first in said for i, piece in enumerate(_clauses(span))]


def _clauses(span: tuple[str, ...]) -> list[tuple[str, ...]]:
    """A span cut where another clause begins: at a joining word or a comma before a verb ("with your
    sensors and remember that ...": an instrument, then a clause of its own, each judged apart)."""
    out: list[list[str]] = [[]]
    for i, w in enumerate(span):
        if w in (",", "and", "then", "but") and i + 1 < len(span) and out[-1] and dictionary.is_verb(span[i + 1]) \
                and not load().is_function_word(span[i + 1]):
            out.append([])
        out[-1].append(w)
    return [tuple(piece) for piece in out]


def _without_courtesy(span: tuple[str, ...]) -> tuple[str, ...]:
    """A span without its thanks and pleases, which change nothing done and are not said back."""
    ws = list(span)
    for i in range(len(ws) - 1):
        if ws[i : i + 2] == ["thank", "you"]:
            ws[i : i + 2] = ["", ""]
    return _said(tuple(w for w in ws if w and w not in _COURTESY))


def _without_commas(ws) -> tuple[str, ...]:
    return tuple(w for w in ws if w != "," and w not in partial_readings.BOUNDARIES)


_COURTESY = frozenset({"please", "kindly", "thanks", "cheers", "pls", "plz"})


def _said(span: tuple[str, ...]) -> tuple[str, ...]:
    """A span as said back: without the commas and joining words at its ends ("and then ..." keeps "then")."""
    ws = [w for w in span if w != ","]
    while ws and ws[0] in ("and", ";", ":"):
        ws = ws[1:]
    while ws and ws[-1] in partial_readings.BOUNDARIES:
        ws = ws[:-1]
    return tuple(ws)


def kind_of(span: tuple[str, ...], first: bool = False) -> str:
    """What a span left out is: SILENT (politeness, discourse, a fragment said first), MANNER (how to
    act: "ever so delicately", "nice and easy like"), INSTRUMENT ("with your one and only claw"),
    REASON ("because it is dirty"), DESCRIPTION (of a thing: "the shiny one i mean") or CONTENT."""
    lexicon = load()
    settings = lexicon.settings
    plain = set(settings.politeness) | set(settings.discourse_markers) | set(settings.fillers)
    if all(w in plain or (first and w in _OPENERS) for w in span):
        return SILENT
    if span[0] in _BECAUSE or span[0] == "as" and span[1:2] and span[1] in reasons.SUBJECTS:
        return REASON  # "... because it is dirty", not "so it is placed under ...": that says what to do
    if span[0] in _MEANS or any(span[: len(p)] == p for p in lexicon.instrument_prefixes):
        return INSTRUMENT
    if any(w in _DEGREE for w in span) and all(w in _DEGREE or lexicon.is_function_word(w) for w in span):
        return MANNER  # "a bit more", "a little"
    if span[0] in _DESCRIBING:
        return DESCRIPTION
    if _how(span, lexicon, plain):
        return MANNER
    return CONTENT


def _how(span: tuple[str, ...], lexicon, plain: set[str]) -> bool:
    """Whether every word says how (an adverb or adjective, a manner word, a degree, a function word) and
    one of them is no function word, or the span opens as a manner does ("in a hurry", "like a pro")."""
    if any(span[: len(o)] == o for o in _MANNER_OPENERS) and not any(lexicon.word_kind(w) == "verb" for w in span):
        return True
    content = [w for w in span if w not in plain and not lexicon.is_function_word(w) and w not in _DEGREE]
    return bool(content) and all(_an_adverb_or_adjective(w, lexicon) for w in content)


def _an_adverb_or_adjective(word: str, lexicon) -> bool:
    if any(word in m for m in lexicon.settings.manner_words) or word.endswith("ly"):
        return True
    kinds = dictionary.kinds(word)
    return bool(kinds) and kinds <= {dictionary.ADJ, dictionary.ADV} and lexicon.word_kind(word) in ("", "modifier")


def _done_setting_aside(turn: Turn, refs: ReferenceState, partial, parsed, parts, said) -> None:
    """The commands done, what was left out said with the first (`unknown_words.leaving_out`)."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module's callers)

    ignored = tuple(" ".join(s) for s in said)
    turn.heard = Heard(turn.heard.text, turn.heard.robot_name, turn.heard.agents, (), ignored, len(parts),
                       tuple(parsed.corrected))
    commands_in_order(turn, refs, parts, said=True)


def _ask(turn: Turn, refs: ReferenceState, partial, parts, said) -> None:
    """One question that names the reading; its answer is read as any proposal's (`proposals.answered`)."""
    left = [" ".join(s) for s in said] or [" ".join(w for span in partial.left_out for w in span if w != ",")]
    quoted = " and ".join(f"'{w}'" for w in left)
    question = f"I did not follow {quoted}. Shall I {_what_would_be_done(turn, refs, partial, parts)}?"
    proposals.ask_to_do(turn, refs, parts, question, f"{quoted} not understood")  # a no keeps all as it was


def _what_would_be_done(turn: Turn, refs: ReferenceState, partial, parts) -> str:
    """The command as the robot would do it ("grasp the silver knife"); the words kept, from the robot's
    side, when there are several or its thing is not one in sight."""
    doings, named = [], set()
    for part in parts:  # "grasp the blue block and put it down": each in turn, "it" for a thing named before
        refs, resolution = turn.nlu.resolve(refs, part, turn.speaker)
        core = acts.core(resolution.semantics) if resolution.status != "failed" else None
        seen = {e.ref_id for e in refs.entities if e.percept is not None} | {turn.speaker, "self"}
        if core is None or not set(resolution.bindings.values()) <= seen:
            return " ".join(_FROM_THE_ROBOT.get(w, w) for w in partial.text.split()).replace(", and ", " and ")
        describe = context.describer(turn, refs)
        args = [str(a) for a in core.args[1:]]
        doings.append(phrases.verb_phrase(lambda a: "it" if a in named else describe(a), core.name, args))
        named |= set(args)
    return " and ".join(doings)


_FROM_THE_ROBOT = {"me": "you", "my": "your", "mine": "yours", "you": "I", "your": "my", "i": "you"}
