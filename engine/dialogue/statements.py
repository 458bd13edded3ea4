"""A statement about the world over any subject (issue 27.3; docs/language/statements.md): what a person
tells the robot in a task dialogue that the grammar does not take whole and no remark's form fits: "The
code for crate 3 is 2580", "some of these belong in the sink", "the switch near the door might be off",
"all three of the jars should be empty", "one of them needs to be put away". Kept as the person's belief
(`claim_judged` believed, told(<subject>,<the rest>)) and said so in one sentence, from the robot's side:
"I take your word that the code for crate 3 is 2580; I cannot see that for myself." — never "I did not
understand 'code'", nor "What should I do with a code?".

The grammar (`subject_and_verb`), after discourse markers and advice ("keep in mind that"):
    S       -> Subject Verb Rest
    Subject -> Quant [Num] of NP            "one of them", "all three of the jars", "none of those"
             | Det Word{1,7}                 "the code for crate 3", "the second drawer from the top"
    Verb    -> an auxiliary, a modal or the copula ("is", "are", "might", "needs", "has", "should"), or a
               finite verb by lemminflect's tables after a word of the subject that is no determiner or
               preposition ("holds", "belong" after a plural subject)
Only a sentence (no question mark, no second sentence) whose subject holds no clause word (if, when, you,
I, what, ...) is taken; a subject the robot is (I, you) is the remarks' (engine/dialogue/remarks.py).
"""

from __future__ import annotations

from engine.dialogue import descriptions, remarks

QUANTIFIERS = frozenset({"one", "some", "all", "none", "both", "each", "either", "neither", "many", "most", "few",
                         "several", "any", "two", "three", "four", "five", "six", "half", "lots", "plenty"})
NUMBERS = frozenset({"two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"})
DETERMINERS = remarks.DETERMINERS | {"every", "each", "no", "some", "any", "another", "other"}
# Words that make a verb of the statement: the copula, the auxiliaries and modals, and verbs of needing.
VERBS = remarks.AUXILIARIES - {"not"} | {"needs", "need", "has", "have", "belongs", "belong", "goes", "go", "seems",
                                        "seem", "looks", "look", "contains", "contain", "holds", "hold"}
PREPOSITIONS = frozenset({"of", "for", "on", "in", "at", "near", "by", "from", "to", "with", "under", "behind", "above",
                          "below", "beside", "inside", "next", "over", "between", "into", "onto", "across"})
# A word that opens a clause or names the robot or the speaker: no subject of a statement about the world.
NOT_IN_A_SUBJECT = frozenset({"if", "when", "whenever", "then", "because", "so", "while", "until", "unless", "you",
                              "i", "me", "we", "us", "what", "which", "who", "where", "how", "why", "please", "and",
                              "or", "but", "your", "my", "yourself", "myself"})
_MAX_SUBJECT = 8
_PRONOUNS = frozenset({"these", "those", "this", "that"})  # "some of these belong ...": the subject itself


def subject_and_verb(ws: list[str]) -> int | None:
    """Where the verb of a statement about the world is in its words (lowercased), or None when the
    words do not open with such a subject and its verb."""
    if len(ws) < 3 or ws[0] in NOT_IN_A_SUBJECT:
        return None
    if ws[0] in QUANTIFIERS:
        at = 1 + (ws[1] in NUMBERS)
        if at >= len(ws) or ws[at] != "of":  # "one of them", "all three of the jars"
            return None
        start = at + 1
    elif ws[0] in DETERMINERS:
        start = 1
    else:
        return None
    for i in range(start + 1, min(len(ws), start + _MAX_SUBJECT + 1)):
        if ws[i] in NOT_IN_A_SUBJECT or ws[i] == "that":  # "the one that is red": a description, no statement
            return None
        if ws[i] in VERBS:
            return i if i + 1 < len(ws) else None
        if ws[i - 1] in DETERMINERS - _PRONOUNS or ws[i - 1] in PREPOSITIONS:
            continue  # "the forks", "of the top": a noun, not a verb
        if remarks._finite(ws[i], "they" if _plural(ws[:i]) else "it"):
            return i if i + 1 < len(ws) else None
    return None


def _plural(subject: list[str]) -> bool:
    """Whether a subject is plural: a quantifier of a group, a number, or a head noun in -s."""
    return subject[0] in QUANTIFIERS - {"one", "each", "either", "neither", "none"} or any(
        w in NUMBERS for w in subject) or subject[-1] in ("these", "those", "them") or (
        subject[-1].endswith("s") and not subject[-1].endswith("ss"))


def told(seq: int, speaker: str, text: str) -> list | None:
    """The events of a statement about the world over any subject (a belief kept and said), or None
    when the words are no such statement."""
    stripped = text.strip()
    if stripped.endswith("?") or remarks._SENTENCE_END.search(stripped.rstrip(".!?")):
        return None
    said = remarks.said_words(text)
    ws = remarks._without_advice(remarks._body([w.lower() for w in said]))
    at = subject_and_verb(ws)
    if at is None:
        return None
    kept = said[len(said) - len(ws):]
    mine = remarks._from_my_side(ws, kept)
    mine[0] = mine[0].lower()
    return descriptions.told(seq, speaker, [w for w in ws[:at] if w not in DETERMINERS], ws[at:], mine)
