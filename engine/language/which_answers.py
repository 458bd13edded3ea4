"""An answer to "Which block do you mean, the blue one or the red one?" said as a claim about "it"
with a place or a relation ("It's next to the plate.", "it is on the left side", "Its the one near
the cup"): "it" is the thing asked about, so the claim is read as the description it gives, "the
one next to the plate", and resolved as that answer would be. The grammar takes "It is red." and
"It's the one on the right." as answers already (`corrections.claim_as_answer`); a claim with a
second thing in it, or a copula with a place, it does not."""

from __future__ import annotations

from engine.language import acts, correction_words, corrections

_OPENERS = frozenset({"yes", "yeah", "yep", "ok", "okay", "well", "oh", "ah", "so", ","})
_IT_IS = (("it", "is"), ("it's",), ("its",), ("it", "'s"),  # "that's the bottom right one": the thing asked about, too
          ("that", "is"), ("that's",), ("thats",), ("that", "'s"), ("this", "is"), ("it", "would", "be"), ("that", "would", "be"))
# What a place or a relation opens with, after "it is": read as "the one <them>".
_PLACE_WORDS = frozenset({"on", "in", "at", "near", "next", "by", "behind", "beside", "under", "below", "above",
                          "closer", "nearer", "closest", "nearest", "farther", "further", "to", "left", "right",
                          "between", "inside", "over", "nearby", "close", "far", "furthest", "farthest"})


def described(nlu, parsed, text: str, speaker: str, robot_name: str, agents, pending):
    """The parse of "it is <a place or a description>" as the answer it gives to the pending
    which-question; None when nothing is asked which one, the grammar took it as an answer, or the
    words are no such claim (a negation among them: "No, it is not pink")."""
    if pending is None or len(pending.candidates) < 2:
        return None
    if parsed.ok and (acts.is_reply(parsed.semantics) or corrections.claim_as_answer(parsed.semantics) is not None):
        return None
    description = _claimed(correction_words.said_words(text, robot_name))
    if description is None:
        return None
    reread = nlu.parse(" ".join(description), speaker, robot_name, agents)
    if not (reread.ok and acts.is_reply(reread.semantics)):
        return None
    return reread


def _claimed(words: list[str]) -> list[str] | None:
    """'it is next to the plate' -> 'the one next to the plate'; 'its the one near the cup' -> 'the one
    near the cup'; None for words that are no claim about "it" of that kind."""
    i = 0
    while i < len(words) and words[i] in _OPENERS:
        i += 1
    rest = next((words[i + len(it):] for it in _IT_IS if tuple(words[i:i + len(it)]) == it), None)
    if not rest or "not" in rest or "n't" in rest:
        return None
    if rest[0] in _PLACE_WORDS:
        return ["the", "one", *rest]
    if rest[0] in ("the", "one") and len(rest) > 2:
        return rest
    return None
