"""The edges of an imperative clause that add nothing to what is done (issue 27.1, the words family;
docs/language/words.md section 1): a tag question after a comma ("point at the knife, would you?",
"find it, okay?"), a courtesy or discourse word said last ("grab the cup if you don't mind", "...,
though"), an opener said before a comma ("right, now grab the plate"), the emphatic "do" ("do grab
the cup", "please do point at it") and the words that ask for it to be done now ("right now", "at
once", "immediately": the robot acts at once anyway, so they are neither parsed nor said back), and
the "not" of a negative yes/no question ("isn't the cup blue?": is it blue).
Each is closed-class: a short list, matched on word sequences after contractions are expanded."""

from __future__ import annotations

# After a comma, last: a question tag or an assent asked for ("won't you": "will not you")
TAGS = tuple(tuple(t.split()) for t in (
    "will you", "would you", "can you", "could you", "will not you", "would not you", "can not you", "cannot you",
    "could not you", "will you please", "would you please", "okay", "ok", "alright", "all right", "right",
    "got it", "understood", "please", "thanks", "thank you", "for me", "if you can", "if you could"))
# Last, with or without a comma: a courtesy or a discourse word ("grab the cup if you don't mind")
CLOSERS = tuple(tuple(t.split()) for t in (
    "if you do not mind", "if that is okay", "if that is ok", "if that is alright", "if it is okay",
    "if it is ok", "if it is alright", "if you would", "if you please", "if you", "if you would not mind", "though",
    "for now", "for me", "for us", "for me please", "now please"))
# First, before a comma only ("right, now ...", "good, now ...": "right of the cup" stays a place)
# ("yes, it did" and "no, the cup" answer and correct: never openers)
COMMA_OPENERS = frozenset({"right", "good", "fine", "cool", "listen", "look"})
# Asking for it now: the robot starts at once anyway ("grab the cup right now")
IMMEDIATELY = tuple(tuple(t.split()) for t in (
    "right now", "right away", "at once", "immediately", "straight away", "straightaway", "this instant",
    "without delay", "asap", "now"))
_FIRST_WORDS = frozenset(seq[0] for seq in TAGS + CLOSERS + IMMEDIATELY)
# A yes/no question opened by an auxiliary and "not", its subject after them ("isn't the cup blue?",
# "aren't you holding it?", "don't you see the plate?"): it asks what the question without "not"
# asks (the speaker expects a yes); "do not grab it", its verb after "not", is a command
AUXILIARIES = frozenset({"is", "are", "was", "were", "am", "do", "does", "did", "have", "has", "had", "can", "could",
                         "will", "would", "should"})
SUBJECTS = frozenset({"you", "it", "they", "we", "i", "he", "she", "there", "the", "this", "that", "these", "those",
                      "your", "my", "its", "their", "our", "a", "an", "any", "anything", "something"})


def _ending(ws: list[str], sequences: tuple[tuple[str, ...], ...]) -> int:
    """How many last words are one of the sequences (the longest), 0 when none is."""
    return max((len(s) for s in sequences if len(s) < len(ws) and tuple(ws[-len(s):]) == s), default=0)


def without_edges(ws: list[str], is_verb) -> list[str]:
    """The words (commas still in them) without the clause's empty edges: tags, closers, openers
    before a comma, the emphatic "do" and asking for it now. `is_verb`: a word the lexicon has as a
    verb (the emphatic "do" is dropped only before one)."""
    if len(ws) > 2 and ws[0] in AUXILIARIES and ws[1] == "not" and ws[2] in SUBJECTS:
        ws = ws[:1] + ws[2:]  # "is not the cup blue": is the cup blue
    if not _FIRST_WORDS.intersection(ws) and "do" not in ws and not (ws and ws[0] in COMMA_OPENERS):
        return ws  # most utterances: nothing to take off
    out = list(ws)
    while True:
        before = len(out)
        n = _ending(out, TAGS)
        if n and len(out) > n + 1 and out[-n - 1] == ",":
            del out[-n - 1:]
        n = _ending(out, CLOSERS)
        if n and len(out) > n + 1:
            del out[-n:]
        while out and out[-1] == ",":
            out.pop()
        if len(out) > 2 and out[0] in COMMA_OPENERS and out[1] == ",":
            del out[:2]
        if len(out) == before:
            break
    out = _without_emphatic_do(out, is_verb)
    return _without_now(out, is_verb)


def _without_emphatic_do(ws: list[str], is_verb) -> list[str]:
    """'Do grab the cup': the command; "do" where a command opens, before a verb, not "do not"."""
    return [w for i, w in enumerate(ws)
            if not (w == "do" and (i == 0 or ws[i - 1] in (",", "and", "then", "please", "just"))
                    and i + 1 < len(ws) and ws[i + 1] != "not" and ws[i + 1] not in SUBJECTS
                    and is_verb(ws[i + 1]))]  # ("do you know ...": a question)


def _without_now(ws: list[str], is_verb) -> list[str]:
    """Without a phrase asking for it now ("grab the cup right now", "at once find it"): only when a
    verb opens the words after it, so "now" stays where it names a time the rest depends on."""
    if not ws or not _FIRST_WORDS.intersection(ws):
        return ws
    first = next((s for s in IMMEDIATELY if tuple(ws[:len(s)]) == s), ())
    if not is_verb(ws[len(first)] if len(first) < len(ws) else ""):  # "right away grab the knife" too
        return ws
    out: list[str] = []
    i = 0
    while i < len(ws):
        said = next((s for s in IMMEDIATELY if tuple(ws[i:i + len(s)]) == s), None)
        if said is None:
            out.append(ws[i])
            i += 1
        else:
            i += len(said)
    return out if len(out) > 1 else ws
