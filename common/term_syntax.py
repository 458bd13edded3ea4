"""A term's text form read back: `parse_term(str(t)) == t` for every term of `schemas.terms`.

    pass(self,human,object_0)        a predicate over constants
    did(pickUp(?actor,?object))      nested predicates, script variables start with '?'
    grab(self,X) ∧ knife(X)          a conjunction (the ASCII `&` is accepted too)

Bad text raises `TermSyntaxError`, whose message names the position; `try_parse_term` gives None.
"""

from __future__ import annotations

import functools
import re
from typing import Iterator

from schemas.terms import AND, Predicate, Term, atom


class TermSyntaxError(ValueError):
    """Raised when a text is not a well-formed term; the message names the position."""


_TOKEN = re.compile(r"\s*(?:(?P<name>\??[A-Za-z0-9_][A-Za-z0-9_.\-]*)|(?P<punct>[(),∧&]))")


@functools.lru_cache(maxsize=4096)
def parse_term(text: str) -> Term:
    """Parse the text form of a term; raises TermSyntaxError with the position on bad input.
    Memoised: terms are immutable, and the goal manager and the answers read the same facts and
    steps again on every input."""
    parser = _Parser(text)
    term = parser.conjunction()
    parser.expect_end()
    return term


def try_parse_term(text: str) -> Term | None:
    try:
        return parse_term(text)
    except TermSyntaxError:
        return None


class _Parser:
    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens = list(self._tokenize(text))
        self.i = 0

    def _tokenize(self, text: str) -> Iterator[tuple[str, str, int]]:
        pos = 0
        while pos < len(text):
            if text[pos].isspace():
                pos += 1
                continue
            m = _TOKEN.match(text, pos)
            if not m:
                raise TermSyntaxError(f"unexpected {text[pos]!r} at position {pos} in {text!r}")
            kind = "name" if m.group("name") else "punct"
            value = m.group(kind)
            yield kind, "∧" if value == "&" else value, m.start(kind)
            pos = m.end()

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self) -> tuple[str, str, int]:
        tok = self.peek()
        if tok is None:
            raise TermSyntaxError(f"unexpected end of {self.text!r}")
        self.i += 1
        return tok

    def expect(self, value: str) -> None:
        kind, got, pos = self.take()
        if got != value:
            raise TermSyntaxError(f"expected {value!r} at position {pos} in {self.text!r}, got {got!r}")

    def expect_end(self) -> None:
        tok = self.peek()
        if tok is not None:
            raise TermSyntaxError(f"unexpected {tok[1]!r} at position {tok[2]} in {self.text!r}")

    def conjunction(self) -> Term:
        parts = [self.term()]
        while (tok := self.peek()) is not None and tok[1] == "∧":
            self.take()
            parts.append(self.term())
        return parts[0] if len(parts) == 1 else Predicate(AND, tuple(parts))

    def term(self) -> Term:
        kind, value, pos = self.take()
        if kind != "name":
            raise TermSyntaxError(f"expected a name at position {pos} in {self.text!r}, got {value!r}")
        tok = self.peek()
        if tok is None or tok[1] != "(":
            return atom(value)
        if value.startswith("?"):
            raise TermSyntaxError(f"a variable cannot take arguments at position {pos} in {self.text!r}")
        self.take()
        args: list[Term] = []
        if (tok := self.peek()) is not None and tok[1] == ")":
            self.take()
            return Predicate(value, ())
        while True:
            args.append(self.conjunction())
            _, sep, sep_pos = self.take()
            if sep == ")":
                return Predicate(value, tuple(args))
            if sep != ",":
                raise TermSyntaxError(f"expected ',' or ')' at position {sep_pos} in {self.text!r}")
