"""The parsed form of a line, for tests that compare two phrasings of one meaning."""

from __future__ import annotations

from engine.nlu import parse


def form(text: str) -> str:
    """The text form of the line's reading; the test fails when it has none."""
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    return r.text_form
