"""An answer to "Which block do you mean, the blue one or the red one?" that does not say which
("It has a square symbol on it", "its the one near x99", "yes, cylindrical shaped", "Excuse me,
white"): the question is still the topic, so the robot says it could not tell from that and asks it
again, the same question, rather than "I did not understand 'x99'" or taking the words as a remark
with nothing to do. The question stays open; "No." or "never mind" drops it as before. A question
the person asks back ("Are you done?", "Can you see it?") is no answer that fails to say which: it
is answered as any question is."""

from __future__ import annotations

import msgspec

from engine.wording.said import say


def asked_again(nlu, refs, speaker: str, seq: int, text: str = "", unknown: tuple[str, ...] = (),
                opener: str = "I cannot tell which one you mean from that.") -> list:
    """The events of asking the pending which-question again; [] when none is pending, its
    question cannot be put again (its references resolve otherwise now) or `text` asks a question.
    `unknown`: the answer's words the robot does not know ("It's on the top shelf.": 'shelf'), said
    as why it cannot tell; `opener`: what is said before the question."""
    pending = refs.pending
    if pending is None or len(pending.candidates) < 2 or text.rstrip().endswith("?"):
        return []
    _, resolution = nlu.resolve(msgspec.structs.replace(refs, pending=None), pending.semantics, pending.speaker)
    if resolution.status != "ambiguous" or not resolution.question:
        return []
    if unknown:
        words = " or ".join(f"'{w}'" for w in unknown)
        return [say(seq, f"I do not know {words}, so I cannot tell which one you mean. {resolution.question}", speaker)]
    return [say(seq, f"{opener} {resolution.question}", speaker)]
