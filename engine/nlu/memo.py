"""What the tokeniser works out from an utterance's text, kept while the same text is read again.

Deciding one utterance reads its words many times over (the parse, each reading tried after it,
the suggestions, the closings, the moves): each `TextMemo` keeps a pure function's result by its
arguments so that the words are worked out once. Every memo is emptied with the parser's cache
(`clear`, from `engine.nlu.parser.clear_cache`), so a cold parse in the benches is cold here too.
Values are kept per lexicon object (a test's own lexicon never sees another's words).
"""

from __future__ import annotations

from typing import Callable, Hashable

_MEMOS: list["TextMemo"] = []


class TextMemo:
    """A bounded memo of one function of (lexicon, text-like key): emptied whole when full."""

    def __init__(self, size: int) -> None:
        self._size = size
        self._kept: dict[Hashable, tuple[object, object]] = {}  # key -> (the lexicon it was made with, the value)
        _MEMOS.append(self)

    def get(self, lexicon: object, key: Hashable, make: Callable[[], object]) -> object:
        """The value kept for `key` with this lexicon, else `make()` kept and returned."""
        full_key = (id(lexicon), key)
        kept = self._kept.get(full_key)
        if kept is not None and kept[0] is lexicon:
            return kept[1]
        value = make()
        if len(self._kept) >= self._size:
            self._kept.clear()
        self._kept[full_key] = (lexicon, value)
        return value

    def clear(self) -> None:
        self._kept.clear()


def clear() -> None:
    """Empty every memo (the parser's cache is cleared: the next parse is a cold one)."""
    for memo in _MEMOS:
        memo.clear()
