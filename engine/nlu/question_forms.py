"""A question with words after it that change nothing of what is asked (issue 27.3; docs/language/
statements.md): "what can you see right now?", "what do you see at the moment?", "can you see something
close by?", "are you looking at a wall or an object": the time is now and the place is this table for
every answer the robot gives, so the question is read without them, and "looking at" (what is in the
robot's view) as "see".

    Q     -> Question Trail
    Trail -> right now | now | at the moment | at present | currently | at this point | at this time |
             anymore | any more | still | nearby | close by | around you | around here | in front of you |
             from where you are | from there | from here
Only a question (a wh-word or an auxiliary first) that did not parse as said is read so."""

from __future__ import annotations

TRAILS = tuple(tuple(t.split()) for t in sorted((
    "right now", "now", "at the moment", "at present", "currently", "at this point", "at this time", "anymore",
    "any more", "still", "nearby", "close by", "around you", "around here", "from where you are", "from there",
    "from here", "there", "here", "at all", "so far"), key=lambda t: -len(t.split())))
OPENERS = frozenset({"what", "which", "where", "who", "how", "is", "are", "do", "does", "did", "can", "could",
                     "will", "would", "have", "has"})
GUARD = frozenset(w for t in TRAILS for w in t) | {"looking", "right"}
_BEFORE_A_SIDE = frozenset({"the", "to", "on", "your", "my", "at", "far", "of", "my", "its", "their", "his", "her"})


def plainer(ws: list[str]) -> list[str] | None:
    """The question without its trailing words of time or place, "looking at" read as "see"; None when
    the words are no question or nothing changes."""
    if len(ws) < 3 or ws[0] not in OPENERS or not GUARD.intersection(ws):
        return None
    out = list(ws)
    trimmed = True
    while trimmed and len(out) > 2:
        trimmed = False
        for trail in TRAILS:
            if tuple(out[-len(trail):]) == trail and len(out) - len(trail) >= 2:
                out, trimmed = out[:-len(trail)], True
                break
    if out[-1] == "right" and out[-2] not in _BEFORE_A_SIDE and len(out) > 3:  # "right now", "now" dropped already
        out = out[:-1]
    if out[:4] == ["what", "are", "you", "looking"] and out[4:5] == ["at"]:  # "what are you looking at"
        out = ["what", "do", "you", "see", *out[5:]]
    elif out[:3] == ["are", "you", "looking"] and out[3:4] == ["at"]:  # "are you looking at a wall"
        out = ["do", "you", "see", *out[4:]]
    return out if out != ws else None
