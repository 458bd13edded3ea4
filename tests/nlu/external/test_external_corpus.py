"""The external corpus's harness works: its data loads, the split is a function of the words, a case's
expectation is judged as written, and a small sample runs on the table.

No share is asserted here: the share as expected is a figure (`make bench`, tests/nlu/external/bench.py).
"""

from __future__ import annotations

import tomllib

import pytest
from hypothesis import given, strategies as st

from tests.nlu.external import harness

GRASP_RED = (("graspObject", ("red_block",)),)


@pytest.fixture(scope="module")
def cases() -> list[harness.Case]:
    return harness.load()


def test_every_source_is_cited_and_every_case_is_well_formed(cases):
    assert len(cases) >= 400
    assert len({c.source for c in cases}) >= 5
    for case in cases:
        assert case.original.strip() and case.said.strip(), case
        assert case.family in harness.FAMILIES and case.expectations, case
    per_source = [(c.source, harness.normalised(c.original), c.before) for c in cases]
    assert len(per_source) == len(set(per_source)), "an utterance is listed twice in one context of one source"


def test_the_fresh_sample_is_large_and_from_sources_the_earlier_ones_do_not_use(cases):
    fresh = [c for c in cases if c.sample == "fresh"]
    assert len(fresh) >= 250 and len({c.source for c in fresh}) >= 3
    repositories = {}
    for path in sorted(harness.DATA.glob("*.toml")):
        with open(path, "rb") as f:
            data = tomllib.load(f)
        repositories.setdefault(data.get("sample", "earlier"), set()).add(data["source"].split()[0])
    assert not repositories["fresh"] & repositories["earlier"]


def test_a_file_names_its_sample_or_is_of_the_earlier_ones(tmp_path):
    path = tmp_path / "new.toml"
    body = '[[group]]\nname = "g"\ncases = [["Grab the cup.", "", "plain", "understood graspObject:cup"]]\n'
    path.write_text('source = "x"\nkind = "y"\n' + body)
    assert [c.sample for c in harness.load_file(path)] == ["earlier"]
    path.write_text('source = "x"\nkind = "y"\nsample = "fresh"\n' + body)
    assert [c.sample for c in harness.load_file(path)] == ["fresh"]
    path.write_text('source = "x"\nkind = "y"\nsample = "third"\n' + body)
    with pytest.raises(ValueError, match="not a sample"):
        harness.load_file(path)


def test_both_halves_are_large(cases):
    halves = [c.half for c in cases]
    assert min(halves.count("tuning"), halves.count("reporting")) >= 0.4 * len(cases)


ENGLISH = st.text(st.characters(min_codepoint=32, max_codepoint=126), min_size=1, max_size=60)


@given(ENGLISH, st.lists(ENGLISH, max_size=5))
def test_the_half_is_a_function_of_the_words_alone(text, others):
    before = harness.half(text)
    for other in others:  # adding utterances never moves another one
        harness.half(other)
    assert harness.half(text) == before
    assert harness.half(f"  {text.upper()}?! ") == before  # case, spacing and punctuation are not the words


def test_a_bad_expectation_or_family_is_refused_with_its_reason(tmp_path):
    with pytest.raises(ValueError, match="not a reply class"):
        harness.parse_expectation("understod graspObject")
    path = tmp_path / "bad.toml"
    path.write_text('source = "x"\nkind = "y"\n[[group]]\nname = "g"\ncases = [["Hi.", "", "greetings", "social"]]\n')
    with pytest.raises(ValueError, match="not a family"):
        harness.load_file(path)
    path.write_text('[[group]]\nname = "g"\ncases = [["Hi.", "", "plain", "social"]]\n')
    with pytest.raises(ValueError, match="source"):
        harness.load_file(path)


@pytest.mark.parametrize("expectation, reply_class, requested, expected", [
    ("understood graspObject:red_block", "understood", GRASP_RED, True),
    ("understood graspObject:blue_block", "understood", GRASP_RED, False),  # the wrong block is not understanding
    ("understood graspObject", "understood", (("findObject", ("red_block",)),) + GRASP_RED, True),  # looking first
    ("understood findObject", "understood", (("findObject", ("cup",)),), True),
    ("understood", "understood", (("findObject", ("cup",)),), False),  # a find alone is an action
    ("question | understood graspObject", "question", (), True),
    ("understood graspObject", "refused", GRASP_RED, False),
    ("placeObject:cup:plate", None, (("placeObject", ("cup", "plate")),), None),
])
def test_an_expectation_is_judged_as_written(expectation, reply_class, requested, expected):
    if reply_class is None:  # an expectation names a reply class first
        with pytest.raises(ValueError):
            harness.parse_expectation(expectation)
        return
    assert harness.matches(harness.parse_expectation(expectation), reply_class, requested) is expected


def test_a_sample_runs_on_the_table_and_is_judged(cases):
    said_right = harness.Case("test", "g", "Grab the red block.", "Grab the red block.", "plain",
                              harness.parse_expectation("understood graspObject:red_block"), ())
    wrong_arg = said_right._replace(expectations=harness.parse_expectation("understood graspObject:cup"))
    sample = [said_right, wrong_arg] + [c for c in cases if c.half == "tuning"][::97]
    outcomes = harness.run(sample)
    assert [o.as_expected for o in outcomes[:2]] == [True, False]
    for o in outcomes:
        assert not o.ran.problem, harness.describe(o)
        assert o.ran.replies, harness.describe(o)
    text = harness.report(outcomes, failures=True)
    assert text.startswith(f"{harness.share(outcomes):.1%} of {len(outcomes)} utterances as expected")
    assert "'Grab the red block.' [test: g]: expected understood graspObject:cup; got understood graspObject:red_block" in text


@pytest.mark.parametrize("sample", harness.SAMPLES)
def test_the_reporting_half_is_a_figure_not_a_list(capsys, sample):
    with pytest.raises(SystemExit):
        harness.main(["--sample", sample, "--half", "reporting", "--failures"])
    assert "not listed" in capsys.readouterr().err


def test_the_bench_takes_each_utterances_best_time_over_the_runs_that_all_measured_it():
    from tests.nlu.external import bench

    def run(own: dict, external: dict) -> dict:
        return {"corpus": {"decide_ms": own, "as_expected": 1.0},
                "external": {key: {"half": half, "family": "plain", "as_expected": ok, "decide_ms": ms}
                             for key, (half, ok, ms) in external.items()}}

    first = run({"a": 1.0, "b": 4.0}, {"x": ("tuning", True, 3.0), "y": ("reporting", False, 9.0)})
    second = run({"a": 0.5, "b": 5.0}, {"x": ("tuning", True, 2.0)})  # 'y' added to the data meanwhile: left out
    figures = bench.summary([first, second])
    assert figures["own_p99_ms"] == 4.0 and figures["external_p99_ms"] == 2.0 and figures["p99_ms"] == 4.0
    assert (figures["tuning_utterances"], figures["tuning_as_expected"], figures["reporting_utterances"]) == (1, 1.0, 0)


def test_the_bench_reports_the_fresh_sample_apart_from_the_earlier_halves():
    from tests.nlu.external import bench

    def entry(half: str, family: str, ok: bool, ms: float = 1.0) -> dict:
        return {"half": half, "family": family, "as_expected": ok, "decide_ms": ms}

    external = {"old|g|a": entry("tuning", "plain", True), "old|g|b": entry("reporting", "plain", False, 2.0),
                "new|g|c": entry("reporting", "plural", True), "new|g|d": entry("reporting", "plural", False, 9.0),
                "new|g|e": entry("reporting", "typo", True), "new|g|f": entry("tuning", "typo", False)}
    run = {"corpus": {"decide_ms": {"a": 1.0}, "as_expected": 1.0}, "external": external}
    figures = bench.summary([run], samples={"old": "earlier", "new": "fresh"})
    assert (figures["tuning_utterances"], figures["reporting_utterances"], figures["reporting_as_expected"]) == (1, 1, 0.0)
    assert (figures["fresh_reporting_utterances"], figures["fresh_reporting_as_expected"]) == (3, 0.6667)
    assert (figures["fresh_tuning_utterances"], figures["fresh_tuning_as_expected"]) == (1, 0.0)
    assert figures["fresh_reporting_by_family"] == {"plural": [1, 2], "typo": [1, 1]}
    assert (figures["p99_ms"], figures["earlier_p99_ms"]) == (9.0, 2.0)  # the fresh sample's slowest left out


def test_the_bench_puts_the_ratio_to_the_previous_commit_beside_each_time():
    from tests.nlu.external import bench

    figure = {"new_p99_ms": 4.0, "previous_p99_ms": 5.0, "new_own_p99_ms": 3.0, "previous_own_p99_ms": 2.0,
              "new_external_p99_ms_by_source": {"shrdlu": 6.0, "scout": 1.0},
              "previous_external_p99_ms_by_source": {"shrdlu": 3.0, "scout": 0.0},
              "new_tuning_as_expected": 0.9, "previous_tuning_as_expected": 0.8, "new_reporting_p99_ms": 1.0}
    assert bench.ratios(figure) == {"ratio_p99_ms": 0.8, "ratio_own_p99_ms": 1.5,
                                    "ratio_external_p99_ms_by_source": {"shrdlu": 2.0}}
