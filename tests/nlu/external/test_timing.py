"""The bench's timing of every corpus (timing.py, bench.py): an utterance whose run raised is reported
apart, never timed as 0 ms, and the check draws come out as figures only, never as lines."""

from __future__ import annotations

import json

import pytest

from tests.nlu import corpus
from tests.nlu.external import bench, harness, timing

RAISES = "Grab the cup."


@pytest.fixture
def a_raising_engine(monkeypatch):
    """The table raises on one utterance, as an older tree's engine raised on words it lacked."""
    said_on = corpus.said_on

    def raising(table, before, text, after, cold=False):
        if text == RAISES:
            raise RuntimeError("the engine broke")
        return said_on(table, before, text, after, cold)

    monkeypatch.setattr(corpus, "said_on", raising)


def test_an_utterance_that_raised_is_reported_apart_not_timed_as_zero(monkeypatch, a_raising_engine):
    own = [corpus.Case("g", "Grab the red block.", "understood", ("graspObject",), ()),
           corpus.Case("g", RAISES, "understood", ("graspObject",), ())]
    grab = harness.Case("src", "g", "Grab the red block.", "Grab the red block.", "plain",
                        harness.parse_expectation("understood graspObject:red_block"), ())
    external = [grab, grab._replace(original=RAISES, said=RAISES)]
    monkeypatch.setattr(corpus, "load", lambda: own)
    monkeypatch.setattr(harness, "load", lambda: external)

    measured = timing.measure(rounds=2)

    assert list(measured["corpus"]["decide_ms"]) == ["g|Grab the red block."]
    assert measured["corpus"]["decide_ms"]["g|Grab the red block."] > 0
    assert measured["corpus"]["raised"] == {f"g|{RAISES}": "RuntimeError: the engine broke"}
    timed, broke = measured["external"]["src|g|Grab the red block."], measured["external"][f"src|g|{RAISES}"]
    assert timed["decide_ms"] > 0 and "raised" not in timed
    assert broke["decide_ms"] is None and broke["raised"] == "RuntimeError: the engine broke"

    figures = bench.summary([measured], samples={"src": "earlier"})
    assert (figures["own_raised"], figures["external_raised"]) == (1, 1)
    assert figures["p99_ms"] == pytest.approx(max(timed["decide_ms"], measured["corpus"]["decide_ms"]["g|Grab the red block."]), abs=1e-3)
    both = figures["tuning_utterances"] + figures["reporting_utterances"]
    assert both == 2  # the one that raised counts in its half's share, as not as expected


def test_an_utterance_that_raised_in_any_round_has_no_best_time():
    assert timing.best([[1.0, 2.0, None], [0.5, None, 3.0]]) == [0.5, None, None]


def test_the_check_draws_are_figures_by_source_never_lines(tmp_path, a_raising_engine):
    (tmp_path / "one-check.toml").write_text(
        'source = "a test"\nkind = "test"\n[[group]]\nname = "g"\ncases = [\n'
        '  ["Grab the red block.", "", "plain", "understood graspObject:red_block"],\n'
        '  ["Grab the red block.", "", "plain", "refused"],\n'
        f'  ["{RAISES}", "", "plain", "understood graspObject"],\n]\n')
    (tmp_path / "two-check.toml").write_text('source = "a test"\nkind = "test"\n[[group]]\nname = "g"\ncases = [\n'
                                             '  ["Lift the plate.", "", "no_such_family", "understood"],\n]\n')

    figures = timing.unseen_figures(tmp_path)

    assert figures == {"by_source": {"one-check": [1, 3]}, "unreadable": ["two-check.toml"]}
    printed = json.dumps(bench._unseen([figures]))
    assert "Grab" not in printed and "Lift" not in printed and "family" not in printed
    assert bench._unseen([figures])["unseen_as_expected"] == 1 and bench._unseen([figures])["unseen_utterances"] == 3
