""""No, the drawer opens by pulling the handle.": a no said before how a thing is, works or is
used, which the grammar cannot read. The person corrects what the robot takes to be so, not
the last command: the explanation is taken as the person's belief (`claim_judged`, judged
`believed`) and said back in one sentence, without the no ("I take your word that the drawer
opens by pulling the handle; I cannot see that for myself.").

An explanation is, after the no, a statement of one copula ("the cup is for drinking") or a
subject and its finite verb ("the cabinet opens ...", "you open it by ..."), as
`engine.dialogue.remarks` reads a remark; a request said that way ("no, I want the cup") is
none, and stays the grammar's.
"""

from __future__ import annotations

from engine.dialogue import descriptions, remarks

NO = frozenset({"no", "nope", "nah", "actually", "incorrect", "wrong"})
# Said between the no and the explanation, changing nothing of it.
ASIDE = frozenset({"no", "nope", "well", "oh", "sorry", "actually", "see", "look", "listen"})


def told(seq: int, speaker: str, text: str) -> list | None:
    """The events of a no and its explanation, or None when the words are none."""
    said = remarks.said_words(text)
    if not said or said[0].lower() not in NO:
        return None
    n = 1
    while n < len(said) and said[n].lower() in ASIDE:
        n += 1
    rest = " ".join(said[n:])
    if not rest:
        return None
    described = descriptions.statement(seq, speaker, rest)
    if described is not None:  # "No, the cup is for drinking."
        return described
    remark = remarks.from_my_side(rest)
    if remark is None:
        return None
    subject, predicate = remark
    return descriptions.told(seq, speaker, [w.lower() for w in subject if w.lower() not in ("the", "a", "an")],
                             [w.lower() for w in predicate], subject + predicate)
