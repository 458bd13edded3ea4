"""An utterance that only calls for the robot's attention: its name or "robot" alone ("Simon?",
"hey robot", "robot <notification sound>"), a filler ("um", "uh"), or a sound the transcript marks and
no word ("<throat clear>"). Nothing is asked of it yet, so it answers as a person does, "Yes?", and
waits for what comes next: no "I did not understand"."""

from __future__ import annotations

from engine.nlu import utterances
from engine.nlu.lexicon import load

MAX_CHARS = 40
ATTENTION_WORDS = frozenset({"hey", ","})  # "hey robot": a greeting ("hello Simon") is answered as one


def only_called(text: str, robot_name: str, marked: bool) -> bool:
    """Whether `text` (the words said, a transcript's marks read: `marked` when there were marks)
    holds nothing but a call: the robot's name or a vocative, fillers, or nothing but marked sounds."""
    if len(text) > MAX_CHARS:  # a call is a word or two
        return False
    lexicon = load()
    said = utterances.words(text, lexicon, disfluent=True)
    if not said:
        return marked  # "<throat clear>": a sound, no word ("" typed is not understood, as before)
    fillers = frozenset(lexicon.settings.fillers)
    names = frozenset(lexicon.settings.vocatives) | {robot_name.lower()}
    rest = [w for w in said if w not in fillers and w not in names and w not in ATTENTION_WORDS]
    return not rest and any(w in names or w in fillers for w in said)


def reply() -> str:
    return "Yes?"
