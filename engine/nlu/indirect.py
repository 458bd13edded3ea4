"""A question asked indirectly, as the direct question it stands for (the questions family of
issue 27.3): "tell me what you see" -> "what do you see", "can you tell me where the cup is" ->
"where is the cup", "I want to know what you were doing" -> "what were you doing". The words of
an indirect question keep the order of a statement; the direct one puts its auxiliary first."""

from __future__ import annotations

ASKING = (("can", "you", "tell", "me"), ("could", "you", "tell", "me"), ("would", "you", "tell", "me"),
          ("tell", "me"), ("i", "want", "to", "know"), ("i", "would", "like", "to", "know"), ("i", "wonder"),
          ("do", "you", "know"), ("let", "me", "know"), ("show", "me"), ("explain",))
WH = frozenset({"what", "which", "where", "who", "why", "how", "whether", "if"})
AUXILIARIES = frozenset({"am", "are", "is", "was", "were", "have", "has", "had", "can", "could", "will", "would",
                         "did", "do", "does", "should"})
COPULAS = ("is", "are", "was", "were")
SUBJECTS = frozenset({"you", "i", "we", "it", "he", "she", "they"})


def direct(ws: list[str]) -> list[str] | None:
    """The direct question an indirect one stands for, or None when the words are not one."""
    rest = _after_asking(ws)
    if rest is None or not rest or rest[0] not in WH:
        return None
    wh_end = _wh_phrase_end(rest)
    wh, clause = rest[:wh_end], rest[wh_end:]
    if wh[0] in ("whether", "if"):  # "tell me whether the cup is red" -> "is the cup red"
        wh = []
    if not clause:
        return None
    if clause[0] in AUXILIARIES or (wh and clause[0] not in SUBJECTS and not _has_copula(clause)):
        return wh + clause  # "tell me what is on the plate": the order is already a question's
    if clause[0] in SUBJECTS:
        subject, after = clause[:1], clause[1:]
        if after and after[0] in AUXILIARIES:  # "what you were doing" -> "what were you doing"
            return wh + after[:1] + subject + after[1:] + (["do"] if after[0] in ("did", "do", "does") and
                                                          len(after) == 1 else [])
        if after:  # "what you see" -> "what do you see"
            return wh + ["do"] + subject + after
        return None
    i = next((k for k, w in enumerate(clause) if w in COPULAS), None)  # "where the cup is" -> "where is the cup"
    return None if i is None else wh + [clause[i]] + clause[:i] + clause[i + 1:]


def _after_asking(ws: list[str]) -> list[str] | None:
    for asking in sorted(ASKING, key=len, reverse=True):
        if tuple(ws[: len(asking)]) == asking:
            return ws[len(asking):]
    return None


def _wh_phrase_end(ws: list[str]) -> int:
    """Where the wh-phrase ends: 'what', 'which block', 'how many blocks', 'what colour'."""
    if ws[0] == "how" and len(ws) > 1 and ws[1] in ("many", "much"):
        return min(len(ws), 3)
    if ws[0] in ("which", "what") and len(ws) > 1 and ws[1] not in AUXILIARIES and ws[1] not in SUBJECTS \
            and ws[1] not in ("the", "a", "an", "this", "that", "my", "your"):
        return 2  # "which block is ...", "what colour the cup is"
    return 1


def _has_copula(clause: list[str]) -> bool:
    return any(w in COPULAS for w in clause[1:])
