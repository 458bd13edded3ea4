"""The names of the claims the robot records as facts over constants (`schemas.terms.fact`, no
argument taken for a variable): what a person says they see, that there are so many of a kind,
what they told about a thing, and how they describe a kind. The engine states them
(engine/dialogue/perception.py, descriptions.py, engine/language/counted.py) and the upcaster
reads an old journal's text form of them (`replay.upcast`) by these names."""

from __future__ import annotations

SEES = "sees"  # sees(speaker, number | some, kind)
THERE = "there"  # there(number | some, kind, where)
TOLD = "told"  # told(about, said)
DESCRIBES = "describes"  # describes(kind_words, kept | said)
FACT_CLAIMS = (SEES, THERE, TOLD, DESCRIBES)
