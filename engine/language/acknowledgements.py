"""An okay to what the robot said, when it asked nothing ("okay", "alright", "sure", "okay so", "yeah
okay" after "I will look left."): taken as a person takes it, "Ok.", where a bare "Yes." still says the
robot asked nothing. And a yes to "What should I do with the red block?": that question asks what,
so a yes does not answer it; the robot asks it again in other words (the question stays open)."""

from __future__ import annotations

import re

from engine.nlu import utterances
from engine.nlu.lexicon import load
from schemas.terms import Constant, atoms

YES_WORDS = frozenset({"yes", "yeah", "yep", "yup", "yea", "aye"})  # an answer to a question, never an okay
APPROVING = YES_WORDS | {"okay", "ok", "alright", "great", "good", "perfect", "correct", "right", "you"}


def only_acknowledges(text: str, robot_name: str) -> bool:
    """Whether the words said are an okay and no yes ("okay", "alright then", "sure", "yeah okay")."""
    lexicon = load()
    said = utterances.strip_addressing(utterances.words(text, lexicon), lexicon, robot_name)
    return bool(said) and not (set(said) & YES_WORDS) or said[-1:] in (["okay"], ["ok"], ["alright"])


# How far the person takes the work to be, said to keep the robot going: "almost done", "OK, last
# one", "you are nearly there", "one more to go" — no command (and not "keep going", which goes on) and no lesson's end: taken ("Ok.").
_PROGRESS = re.compile(
    r"(?:(?:ok|okay|great|good|alright|so|yes|yeah|well|and) )*"
    r"(?:(?:you are|you re|we are|it is|that is|i think you are) )?"
    r"(?:(?:almost|nearly|just about|pretty much) (?:done|finished|there|through|complete)"
    r"|(?:the )?last one|one (?:more|left)(?: to go)?|(?:just )?(?:one|two|a few) more (?:to go|left)"
    r"|good progress|getting there|halfway there)")
_PROGRESS_WORD = re.compile(r"almost|nearly|just about|pretty much|last|more|left|progress|getting|halfway",
                            re.IGNORECASE)


def progress_said(text: str, robot_name: str) -> bool:
    """Whether the words only say how far the work has got (see `_PROGRESS`)."""
    if _PROGRESS_WORD.search(text) is None:  # most utterances: no word of progress, nothing more to read
        return False
    lexicon = load()
    said = [w for w in utterances.strip_addressing(utterances.words(text, lexicon), lexicon, robot_name) if w != ","]
    return bool(said) and _PROGRESS.fullmatch(" ".join(said)) is not None


def approves(text: str, robot_name: str) -> bool:
    """Whether a lesson's end said with no lesson open approves what the robot did: said with a yes
    or an okay ("yes that's it", "ok, you are done", "Ah, yes that's it"), or of the robot ("you are
    done", "you got it"); "That's all." or "Lesson over." alone still has nothing to end."""
    lexicon = load()
    said = [w for w in utterances.words(text, lexicon) if w not in (",", robot_name.lower())]
    return bool(set(said[:3]) & APPROVING)


def what_to_do_asked_again(thing: str) -> str:
    """A yes to "What should I do with X?": the question again, with what the robot can be asked."""
    return f"Yes, but what should I do with {thing}: grab it, point at it, or something else?"


def thing_asked_about(refs, pending) -> str | None:
    """The reference id of the thing "What should I do with X?" asked about: the pending question's
    binding, else the one thing in sight its terms name."""
    bound = [ref for _, ref in pending.bindings]
    seen = {e.ref_id for e in refs.entities if e.percept is not None}
    named = [a.name for a in atoms(pending.semantics) if isinstance(a, Constant) and a.name in seen]
    return next(iter(bound + named), None)
