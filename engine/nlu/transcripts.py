"""A transcriber's marks in what a person said, read as what they stand for (ARL SCOUT's convention,
and the usual one of speech transcripts): text in angle brackets is not a word of the utterance.

- a pause or a sound ("<pause>", "<pause .49>", "<long pause>", "<throat clear>", "<notification
  noise>", "<laughter>", "<unintelligible>", "<cut off>"): nothing was said there;
- a broken-off word ("tak<disfl> take a picture", "f<disfl> twenty degrees"): the fragment and its mark
  go, the word said again stays;
- a fragment or a word the transcriber heard cut off ("on the left <lef>", "take a pict <picture>"):
  the mark goes where it repeats the word before it, its word stays where it completes it ("pict" and
  "picture": the fragment is dropped later, as any word begun and said again), and a mark that is no
  English word ("<th>", "<sto>") goes;
- words said aside or overlapping, with or without a speaker's label ("<X: how many doorways were
  there>", "<a: um so you can go ahead and>", "<and how many shovels were there>"): the words are
  what was said, the brackets and the label go.

Only an utterance with a "<" in it is read here; every other one is returned as it is."""

from __future__ import annotations

import re

from engine.nlu import dictionary

# the words a transcriber uses for what is not speech ("<long pause>", "<alarm noise>", "<lip smack>")
NOT_SPEECH = frozenset({
    "pause", "pauses", "silence", "sound", "sounds", "noise", "noises", "laugh", "laughs", "laughter", "laughing",
    "sigh", "sighs", "breath", "breathing", "inhale", "exhale", "cough", "coughs", "click", "clicks", "smack",
    "static", "alarm", "beep", "beeping", "beeps", "yawn", "whisper", "whispers", "whispered", "whispering",
    "unintelligible", "unintelligble", "inaudible", "xxx", "muffled", "crosstalk", "disfl", "voice", "throat",
    "sync", "cut", "mumble", "mumbles", "mumbling", "background", "timer", "notification", "speech",
})
_MARK = re.compile(r"(\S*?)<([^<>]*)>")  # an innermost mark, with the word glued before it ("tak<disfl>")
_UNCLOSED = re.compile(r"<\s*(?:[A-Za-z]{1,2}\s*:)?|>")  # a bracket left over ("<X: okay <unintelligible>")
_LABEL = re.compile(r"^\s*(?:[A-Za-z]{1,2}|whisper|whispered|aside)\s*:\s*", re.IGNORECASE)
_WORD = re.compile(r"[a-z']+")


def spoken(text: str) -> str:
    """The words said, the transcriber's marks read as the module says."""
    if "<" not in text:
        return text
    while True:
        marked = _MARK.sub(_read_mark, text)
        if marked == text:
            break
        text = marked
    return " ".join(_UNCLOSED.sub(" ", text).split())


def _read_mark(mark: re.Match) -> str:
    glued, inside = mark.group(1), mark.group(2)
    if _is_broken_off(inside):  # "tak<disfl>": the fragment goes with it
        return " "
    before = _last_word(mark.string[:mark.start()] + " " + glued)
    return f"{glued} {_what_was_said(inside, before)} "


def _is_broken_off(inside: str) -> bool:
    return inside.strip().lower() == "disfl"


def _what_was_said(inside: str, word_before: str) -> str:
    """The words of one mark's inside that were said (none for a sound or a pause)."""
    words = _LABEL.sub("", inside).strip()
    said = _WORD.findall(words.lower())
    if not said or any(w in NOT_SPEECH for w in said) and not _LABEL.match(inside):
        return ""  # "<pause .49>", "<lip smack>", "<xxx unintelligible>"
    if len(said) == 1 and not _LABEL.match(inside):
        return _one_word(said[0], word_before)
    return " ".join(w for w in words.split() if w.strip(".,").lower() not in NOT_SPEECH)


def _one_word(word: str, word_before: str) -> str:
    """A one-word mark: gone where it repeats or begins the word before ("left <lef>", "degrees
    <degree>") or is no English word ("<th>"); the word itself where it completes the one before
    ("pict <picture>") or is a word said aside ("<yeah>")."""
    if word_before and (word_before.startswith(word) or word.rstrip("s") == word_before.rstrip("s")):
        return ""
    return word if dictionary.is_english(word) else ""


def _last_word(text: str) -> str:
    found = _WORD.findall(text.lower())
    return found[-1] if found else ""
