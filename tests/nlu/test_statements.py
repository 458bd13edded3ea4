"""What people tell the robot rather than ask of it (issue 27.3/27.6, the statements helper):
prohibitions kept as rules it respects until they are lifted, whose things are (kept and used
for "my cup"), kinds described, acknowledgements with nothing asked. Each kept thing is an
event of the journal, so it survives `replay --check` and reading a journal without a decider."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine import subsystems
from engine.dialogue import memory, rules
from schemas import events
from tests.nlu.corpus import Table


def _after(table: Table, text: str) -> tuple[list[str], list[tuple[str, tuple[str, ...]]]]:
    """What the robot said to one line and the primitives it asked the world for."""
    mark = len(table.journal.entries)
    table.line(text)
    return table.said(mark), table.requested(mark)


def _read(table: Table):
    """The journal folded with the projections alone (no parser, no decider), as `state` reads it."""
    registry = subsystems.reading()
    return registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in table.journal.entries))


def test_a_prohibition_is_kept_respected_and_lifted_and_survives_replay():
    table = Table()
    said, _ = _after(table, "Please do not touch the red block.")
    assert said == ["Ok, I will not touch the red block until you say I may."]
    said, done = _after(table, "Grab the red block.")
    assert done == [] and len(said) == 1 and said[0].startswith("I will not grasp the red block: you told me not to")
    said, done = _after(table, "Grab the blue block.")  # another thing is not forbidden
    assert ("graspObject", ("blue_block",)) in done
    said, _ = _after(table, "You may touch the red block again.")
    assert said == ["Ok, I may touch the red block again."]
    assert [type(e.record) for e in table.journal.entries].count(events.RuleLifted) == 1
    assert table.replays()


def test_a_rule_about_a_place_forbids_placing_there_and_nothing_else():
    table = Table.after("Never put anything on the plate.")
    said, done = _after(table, "Put the cup on the plate.")
    assert done == [] and len(said) == 1 and said[0].startswith("I will not put the cup on the plate: you told me")
    said, done = _after(table, "Grab the plate.")
    assert ("graspObject", ("plate",)) in done
    assert table.replays()


def test_a_rule_is_read_from_the_journal_without_a_decider():
    table = Table.after("Don't use the cup.", "Don't break anything.")
    kept = _read(table)["dialogue"].rules
    assert [(r.action, r.args) for _, r in kept] == [("use", ("cup",)), ("break", ("anything",))]
    assert memory.state_view(_read(table)["dialogue"])["rules"] == ["not use the cup", "not break anything"]


def test_a_verb_the_robot_has_no_action_for_forbids_none_of_its_requests():
    table = Table.after("Don't break anything.")
    _, done = _after(table, "Grab the knife.")
    assert ("graspObject", ("knife",)) in done


def test_a_permission_that_lifts_no_rule_is_the_request_itself():
    table = Table()
    _, done = _after(table, "You can grab the knife.")
    assert ("graspObject", ("knife",)) in done


def test_whose_a_thing_is_is_kept_and_picks_my_block_of_two():
    table = Table()
    said, _ = _after(table, "The red block is mine.")
    assert said == ["Ok, the red block is yours."]
    _, done = _after(table, "Point at my block.")
    assert done[-1] == ("pointTo", ("red_block",))
    said, _ = _after(table, "Is the blue block mine?")
    assert said == ["Nobody told me whose the blue block is."]
    assert dict(_read(table)["dialogue"].owners) == {"red_block": "human"}
    assert table.replays()


def test_a_kind_described_keeps_what_it_can_use_and_names_what_it_left_out():
    table = Table()
    said, _ = _after(table, "A mug is a mostly white object with a smooth finish.")
    [reply] = said
    assert reply.startswith("I take it that a mug is a white object, leaving out ")
    assert all(word in reply for word in ("mostly", "smooth", "finish"))
    assert [str(c.claim) for c in _read(table)["dialogue"].told] == ["describes(mug,white_object)"]


def test_a_sentence_yes_with_nothing_asked_is_taken_and_a_bare_yes_is_told_nothing_was_asked():
    table = Table()
    assert _after(table, "That's fine.")[0] == ["Ok."]
    assert _after(table, "Yes.")[0] == ["I did not ask anything."]


_ARGS = st.sampled_from(["cup", "knife", "plate", rules.ANYTHING])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(st.tuples(st.just("keep"), st.sampled_from(["use", "touch", "look"]), _ARGS),
                          st.tuples(st.just("lift"), st.integers(0, 12))), max_size=12))
def test_the_rules_folded_are_those_kept_and_not_lifted_in_the_order_kept(steps):
    value, expected = memory.initial(), []
    for seq, step in enumerate(steps, 1):
        if step[0] == "keep":
            value = memory.FOLDS[events.RuleKept](value, seq, 0, events.RuleKept(
                cause=0, speaker="human", action=step[1], args=(step[2],)))
            expected.append(seq)
        else:
            value = memory.FOLDS[events.RuleLifted](value, seq, 0, events.RuleLifted(cause=0, speaker="human", rule=step[1]))
            expected = [s for s in expected if s != step[1]]
    assert [s for s, _ in value.rules] == expected
