"""A read-only table of words, each with its forms by tag ({"VERB": ("throw",)}), packed into one
sorted block of bytes and read by binary search: lemminflect's lemma and inflection tables (about
100,000 words) held as 3 MB of bytes instead of 50 MB of dicts, tuples and strings, so an engine
that readies its language before it is alive does not hold the difference for its whole life.

It answers `get` (the one call lemminflect makes of its tables), `[]`, `in` and `len` as the dict
it was packed from did, with the tags and forms in the same order (its words iterate sorted by
their bytes): a packed table and its dict give the same answers."""

from __future__ import annotations

import functools
from collections.abc import Iterator, Mapping

FIELD, TAGS, FORMS, LINE = b"\x1f", b"\x1e", b"\x1d", b"\n"
SEPARATORS = (FIELD, TAGS, FORMS, LINE)
Forms = dict[str, tuple[str, ...]]


class PackedTable(Mapping[str, Forms]):
    """word -> {tag: forms}; each `get` or `[]` returns a new dict (a caller may change it)."""

    def __init__(self, table: Mapping[str, Forms]):
        lines = [_line(word, table[word]) for word in sorted(table, key=str.encode)]
        self._data = LINE.join(lines)
        self._size = len(lines)
        self._find = functools.lru_cache(maxsize=4096)(self._search)

    def __getitem__(self, word: str) -> Forms:
        found = self._find(word)
        if found is None:
            raise KeyError(word)
        return {tag: forms for tag, forms in found}

    def __contains__(self, word: object) -> bool:
        return isinstance(word, str) and self._find(word) is not None

    def __len__(self) -> int:
        return self._size

    def __iter__(self) -> Iterator[str]:
        for line in self._data.split(LINE) if self._data else ():
            yield line.split(FIELD, 1)[0].decode()

    def __reduce__(self):
        return _unpacked, (self._data, self._size)

    def _search(self, word: str) -> tuple[tuple[str, tuple[str, ...]], ...] | None:
        """The word's line, decoded, by binary search over the lines (sorted by their bytes)."""
        data, key = self._data, word.encode()
        lo, hi = 0, len(data)
        while lo < hi:
            mid = (lo + hi) // 2
            start = data.rfind(LINE, 0, mid) + 1
            end = data.find(LINE, start)
            end = len(data) if end < 0 else end
            head, _, rest = data[start:end].partition(FIELD)
            if head == key:
                return _decoded(rest)
            if head < key:
                lo = end + 1
            else:
                hi = start
        return None


def _line(word: str, forms: Forms) -> bytes:
    if not forms:
        raise ValueError(f"{word!r} has no forms: a packed table keeps only words with some")
    spelled = [word, *forms, *(f for fs in forms.values() for f in fs)]
    if any(sep in s.encode() for s in spelled for sep in SEPARATORS) or any(not f for fs in forms.values() for f in fs):
        raise ValueError(f"{word!r}: a word, tag or form is empty or holds a separator byte")
    tags = TAGS.join(tag.encode() + FIELD + FORMS.join(f.encode() for f in fs) for tag, fs in forms.items())
    return word.encode() + FIELD + tags


def _decoded(rest: bytes) -> tuple[tuple[str, tuple[str, ...]], ...]:
    out = []
    for entry in rest.split(TAGS):
        tag, _, spelled = entry.partition(FIELD)
        out.append((tag.decode(), tuple(f.decode() for f in spelled.split(FORMS)) if spelled else ()))
    return tuple(out)


def _unpacked(data: bytes, size: int) -> PackedTable:
    """A table from its packed bytes, as pickle reads it back (no sorting, no packing again)."""
    table = PackedTable.__new__(PackedTable)
    table._data, table._size = data, size
    table._find = functools.lru_cache(maxsize=4096)(table._search)
    return table
