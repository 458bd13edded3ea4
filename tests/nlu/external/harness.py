"""Utterances that people wrote for other robots and agents (tests/nlu/external/*.toml), run on our table.

Each data file is one public source: its `source` (where the words are, verbatim) and `kind`, then
groups of cases, each group with the `before` lines that give the utterance a fair context (said
first on a fresh handover table, as tests/nlu/corpus.py does). A case is
[original, said, family, expectation]: the source's words; the words said here when the scene's
objects were substituted for ones our scenes lack ("" when none were); the family of issue 27 it
belongs to; and what a person would count as the robot understanding it, written before it was
ever run: reply classes (corpus.CLASSES) with the primitives asked of the world (a primitive may
name its first arguments, 'graspObject:red_block'), alternatives split by "|". Looking for a thing
first (a findObject followed by another primitive) is ignored when matching, as a person would.

The cases are split into a tuning half and a reporting half by a salted hash of the original's
normalised words (`half`), so adding utterances never moves others. The grammar and dialogue
work tunes on the tuning half only; the reporting half is a figure, never a list of failures to fix.

A data file may say which sample of people's words it belongs to (`sample`, SAMPLES): the files
without one are the earlier samples, whose halves are the figures the work has been measured by;
`sample = "fresh"` marks a sample collected later from sources the earlier ones do not use (issue
27.7), whose halves are reported apart ("fresh"), so that the earlier halves stay comparable and the
fresh reporting half says how the mechanisms fare on words they were never fitted to.

`python -m tests.nlu.external.harness [--sample earlier|fresh] [--half tuning|reporting] [--failures]`
prints the share as expected by family (failures are listed for a tuning half only).
"""

from __future__ import annotations

import argparse
import hashlib
import re
import tomllib
from collections import Counter
from pathlib import Path
from typing import NamedTuple

from tests.nlu import corpus

DATA = Path(__file__).parent
SALT = b"teachbus issue 27 external corpus"
HALVES = ("tuning", "reporting")
FAMILIES = ("split_particle", "modified_np", "plural", "copula_yn", "wh", "past", "size", "function_words",
            "disfluency", "typo", "correction", "closing", "role_swap", "full_hand", "adjunct", "plain")
IGNORED_PRIMITIVES = frozenset({"findObject"})
SAMPLES = ("earlier", "fresh")  # a data file's `sample`; "earlier" when it names none


class Expectation(NamedTuple):
    reply_class: str
    primitives: tuple[str, ...]  # 'graspObject' or 'graspObject:red_block' (the first arguments, when they matter)


class Case(NamedTuple):
    source: str  # the data file's stem
    group: str
    original: str
    said: str  # what is said on our table (the original unless a substitution was recorded)
    family: str
    expectations: tuple[Expectation, ...]
    before: tuple[str, ...]
    after: tuple[str, ...] = ()  # lines done after the utterance (the human taking what is handed); their replies count
    sample: str = "earlier"  # the data file's sample (SAMPLES)

    @property
    def half(self) -> str:
        return half(self.original)


class Outcome(NamedTuple):
    case: Case
    ran: "Ran"

    @property
    def as_expected(self) -> bool:
        return not self.ran.problem and matches(self.case.expectations, self.ran.reply_class, self.ran.requested)


def normalised(text: str) -> str:
    return " ".join(re.findall(r"[\w']+", text.casefold()))


def half(text: str) -> str:
    """'tuning' or 'reporting': the parity of a salted blake2b of the normalised words."""
    digest = hashlib.blake2b(normalised(text).encode(), key=SALT, digest_size=8).digest()
    return HALVES[digest[-1] % 2]


def parse_expectation(text: str) -> tuple[Expectation, ...]:
    out = []
    for alternative in text.split("|"):
        reply_class, *primitives = alternative.split()
        if reply_class not in corpus.CLASSES:
            raise ValueError(f"{text!r}: {reply_class!r} is not a reply class ({', '.join(corpus.CLASSES)})")
        out.append(Expectation(reply_class, tuple(primitives)))
    return tuple(out)


def matches(expectations: tuple[Expectation, ...], reply_class: str,
            requested: tuple[tuple[str, tuple[str, ...]], ...]) -> bool:
    done = [r for i, r in enumerate(requested) if not _looking_first(i, requested)]
    return any(reply_class == e.reply_class and len(done) == len(e.primitives)
               and all(_is(wanted, got) for wanted, got in zip(e.primitives, done)) for e in expectations)


def _looking_first(i: int, requested: tuple[tuple[str, tuple[str, ...]], ...]) -> bool:
    """A findObject the robot did on its way to another primitive (a person does not count it)."""
    return requested[i][0] in IGNORED_PRIMITIVES and any(r[0] not in IGNORED_PRIMITIVES for r in requested[i + 1:])


def _is(wanted: str, got: tuple[str, tuple[str, ...]]) -> bool:
    name, *args = wanted.split(":")
    return name == got[0] and tuple(args) == got[1][:len(args)]


def load_file(path: Path) -> list[Case]:
    with open(path, "rb") as f:
        data = tomllib.load(f)
    if not data.get("source") or not data.get("kind"):
        raise ValueError(f"{path}: every data file names its `source` and `kind`")
    sample = data.get("sample", SAMPLES[0])
    if sample not in SAMPLES:
        raise ValueError(f"{path}: {sample!r} is not a sample ({', '.join(SAMPLES)})")
    cases = []
    for group in data["group"]:
        before, after = tuple(group.get("before", ())), tuple(group.get("after", ()))
        for original, said, family, expectation in group["cases"]:
            if family not in FAMILIES:
                raise ValueError(f"{path}: {original!r}: {family!r} is not a family ({', '.join(FAMILIES)})")
            cases.append(Case(path.stem, group["name"], original, said or original, family,
                              parse_expectation(expectation), before, after, sample))
    return cases


def load(directory: Path = DATA) -> list[Case]:
    return [case for path in sorted(directory.glob("*.toml")) for case in load_file(path)]


def sample_of_sources(cases: list[Case]) -> dict[str, str]:
    """source (a data file's stem) -> its sample."""
    return {c.source: c.sample for c in cases}


def part(cases: list[Case], sample: str, half_name: str) -> list[Case]:
    """The cases of one sample's one half, in the data's order."""
    return [c for c in cases if c.sample == sample and c.half == half_name]


def part_name(sample: str, half_name: str) -> str:
    """'tuning half', 'fresh reporting half': the earlier sample's halves keep their old names."""
    return f"{half_name} half" if sample == SAMPLES[0] else f"{sample} {half_name} half"


class Ran(NamedTuple):
    """What the robot did with one utterance: its replies, their one class, the requests to the world."""
    replies: tuple[str, ...]
    reply_class: str  # '' when it got no reply or replies of several classes
    requested: tuple[tuple[str, tuple[str, ...]], ...]  # (primitive, args) in order
    decide_ms: float  # parse + resolve + decide: the engine accepting the utterance
    problem: str = ""


def run_case(case: Case, cold: bool = False) -> Outcome:
    """A fresh handover table, the case's `before` lines, then what is said; never raises."""
    try:
        table = corpus.Table()
        mark, decide_ms, settled = corpus.said_on(table, case.before, case.said, case.after, cold)
        replies = tuple(table.said(mark))
        classes = {corpus.reply_class(r) for r in replies if not corpus._NOTE.match(r)}
        ran = Ran(replies, classes.pop() if len(classes) == 1 else "", tuple(table.requested(mark)), decide_ms,
                  _own_fault(table.journal.entries[mark:]) or ("" if settled else "the engine did not settle"))
    except Exception as exc:  # noqa: BLE001 - a traceback is an outcome the harness reports
        ran = Ran((), "", (), 0.0, f"{type(exc).__name__}: {exc}")
    return Outcome(case, ran)


def _own_fault(entries) -> str:
    """corpus.own_fault, or "" when the corpus is an older tree's that has none: the bench times that tree's engine
    with this harness (timing.py), and without it every utterance there raised and was timed as 0 ms."""
    fault = getattr(corpus, "own_fault", None)
    return fault(entries) if fault is not None else ""


def run(cases: list[Case], cold: bool = False) -> list[Outcome]:
    return [run_case(c, cold=cold) for c in cases]


def share(outcomes: list[Outcome]) -> float:
    return sum(o.as_expected for o in outcomes) / len(outcomes) if outcomes else 0.0


def by_family(outcomes: list[Outcome]) -> dict[str, tuple[int, int]]:
    """family -> (as expected, cases), in FAMILIES order."""
    counts = {f: [0, 0] for f in FAMILIES}
    for o in outcomes:
        counts[o.case.family][0] += o.as_expected
        counts[o.case.family][1] += 1
    return {f: (n, total) for f, (n, total) in counts.items() if total}


def describe(o: Outcome) -> str:
    said = "" if o.case.said == o.case.original else f" (said {o.case.said!r})"
    got = o.ran.reply_class or ("several" if o.ran.replies else "silence")
    done = " ".join(":".join((name, *args)) for name, args in o.ran.requested)
    wanted = " | ".join(" ".join((e.reply_class, *e.primitives)) for e in o.case.expectations)
    return (f"{o.case.original!r}{said} [{o.case.source}: {o.case.group}]: expected {wanted}; got {got} "
            f"{done} {list(o.ran.replies)} {o.ran.problem}".rstrip())


def report(outcomes: list[Outcome], failures: bool = False) -> str:
    lines = [f"{share(outcomes):.1%} of {len(outcomes)} utterances as expected"]
    for family, (n, total) in by_family(outcomes).items():
        lines.append(f"  {family:<15} {n:>3} of {total:<3}")
    if failures:
        for o in outcomes:
            if not o.as_expected:
                lines.append(f"  [{o.case.family}] {describe(o)}")
    return "\n".join(lines)


def tuning_note(outcomes: list[Outcome], examples: int = 6) -> str:
    """Markdown for the grammar and dialogue work: the earlier sample's tuning half's failures by family, a few each."""
    tuning = [o for o in outcomes if o.case.half == "tuning" and o.case.sample == SAMPLES[0]]
    lines = [f"# The external corpus's tuning half: {sum(o.as_expected for o in tuning)} of {len(tuning)} as expected",
             "", "Run it: `.venv/bin/python -m tests.nlu.external.harness --half tuning --failures`.", ""]
    unknown = Counter(word for o in tuning if not o.as_expected for reply in o.ran.replies
                      if reply.startswith("I did not understand '") for word in re.findall(r"'([^']+)'", reply)
                      if " " not in word)
    lines += ["Words said back as not understood in this half's failures, most frequent first: "
              + ", ".join(f"{word} {n}" for word, n in unknown.most_common(40)), ""]
    for family, (n, total) in by_family(tuning).items():
        failed = [o for o in tuning if o.case.family == family and not o.as_expected]
        if not failed:
            continue
        lines += [f"## {family}: {total - n} of {total} not as expected", ""]
        lines += [f"- {describe(o)}" for o in failed[:examples]]
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sample", choices=SAMPLES, default=SAMPLES[0],
                        help="the earlier samples (the default) or the fresh one, reported apart")
    parser.add_argument("--half", choices=HALVES, default="tuning")
    parser.add_argument("--failures", action="store_true", help="list the cases not as expected (a tuning half only)")
    parser.add_argument("--markdown", action="store_true", help="the tuning half's failures by family, as markdown")
    args = parser.parse_args(argv)
    if args.failures and args.half == "reporting":
        parser.error("the reporting half's failures are not listed: it is a figure, not a list to fix")
    cases = load()
    if args.markdown:
        print(tuning_note(run(part(cases, SAMPLES[0], "tuning"))))
        return 0
    print(f"{part_name(args.sample, args.half)}:\n"
          + report(run(part(cases, args.sample, args.half)), failures=args.failures))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
