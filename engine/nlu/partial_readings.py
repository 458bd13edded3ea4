"""The parts of an utterance that may be read alone when it does not parse as a whole (issue 27.4):
the words kept and the spans left out, largest reading first. A span is a fragment said before
the command ("right so, grab the knife"), one said after it ("... nice and easy like"), a clause
after a boundary ("... and then do the thing with the fork"), the words after the command's last
noun ("grab the blue block ever so delicately"), or an aside between commas ("grab the spoon, the
shiny one i mean, and put it on the plate"). Every word is either kept or in a span left out, so
what the robot leaves out it can say (engine/language/partly_understood.py)."""

from __future__ import annotations

from typing import Callable, NamedTuple, Sequence

#: Words a clause or an aside begins after: where a part of an utterance ends.
BOUNDARIES = frozenset({",", ";", ":", "and", "then", "but", "so", "because", "since", "until", "till", "unless",
                        "while", "or", "though", "although"})
SHORTEST = 2  # the fewest words a reading keeps ("grab it")


class Partial(NamedTuple):
    """A reading of part of the words: those at the indices not `removed` (spans, in order)."""

    words: tuple[str, ...]
    removed: tuple[tuple[int, int], ...]  # (start, end) of each span left out

    @property
    def kept(self) -> tuple[str, ...]:
        out = set(i for s, e in self.removed for i in range(s, e))
        return tuple(w for i, w in enumerate(self.words) if i not in out)

    @property
    def left_out(self) -> tuple[tuple[str, ...], ...]:
        return tuple(self.words[s:e] for s, e in self.removed)

    @property
    def text(self) -> str:
        """The words kept as a sentence to parse: no comma first or last, none said twice."""
        kept = [w for w in self.kept]
        while kept and kept[0] in BOUNDARIES:
            kept = kept[1:]
        while kept and kept[-1] in BOUNDARIES:
            kept = kept[:-1]
        return " ".join(w for i, w in enumerate(kept) if not (w == "," and kept[i - 1] == ",")).replace(" ,", ",")


def partials(words: Sequence[str], ends_a_noun: Callable[[str], bool],
             opens_a_command: Callable[[str], bool]) -> list[Partial]:
    """The readings of part of `words` worth trying, the most words kept first (of as many, in the
    order made), none twice; none keeps fewer than SHORTEST words that are not boundaries. A fragment
    said first is left out only before a word that `opens_a_command`, and only when it is no command
    itself (its first word opens none); words are cut after a word that
    `ends_a_noun` (not "one" after "the": "the one nearest the edge" describes a thing as a whole)."""
    ws = tuple(words)
    n = len(ws)
    spans: list[tuple[tuple[int, int], ...]] = []
    for i, w in enumerate(ws):
        if w in BOUNDARIES and i >= SHORTEST:  # a clause after the command: "... and then do the thing"
            spans.append(((i, n),))
        if i >= SHORTEST and w not in BOUNDARIES and ends_a_noun(ws[i - 1]) and ws[i - 2:i] != ("the", "one"):
            spans.append(((i, n),))  # the words after its last noun: "grab the blue block ever so delicately"
        if w in BOUNDARIES and 0 < i < n - SHORTEST and opens_a_command(ws[i + 1]) and not opens_a_command(ws[0]):
            spans.append(((0, i + 1),))  # a fragment said first, not a command: "right so, grab the knife"
    first_verb = next((i for i, w in enumerate(ws) if opens_a_command(w)), None)
    if first_verb:  # "hmm lemme think grab the knife"
        spans.append(((0, first_verb),))
    commas = [i for i, w in enumerate(ws) if w == ","]
    for a, b in zip(commas, commas[1:]):  # an aside between commas: "grab the spoon, the shiny one i mean, and ..."
        spans.append(((a, b),))
    if first_verb:
        spans += [((0, first_verb), s) for (s,) in list(spans) if s[1] == n and s[0] > first_verb]
    seen: set[tuple[str, ...]] = set()
    out: list[Partial] = []
    for removed in spans:
        partial = Partial(ws, removed)
        kept = partial.kept
        if kept in seen or sum(w not in BOUNDARIES for w in kept) < SHORTEST:
            continue
        seen.add(kept)
        out.append(partial)
    return sorted(out, key=lambda p: -len(p.kept))  # a stable sort: of as many words, in the order made
