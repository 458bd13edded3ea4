"""Names and word kinds taught by talking (issue 27, engine/language/naming.py): kept as events,
replayed, used in later commands, a name in use asked about before it moves."""

from hypothesis import given, settings, strategies as st

from engine.language import projection
from schemas import events
from tests.nlu.corpus import Table


def test_a_name_is_kept_said_back_used_and_replayed():
    table = Table.after("Call the red block 'Rocky'.")
    named = table.records(events.ThingNamed)
    assert [(e.name, e.entity, e.confirmed) for e in named] == [("rocky", "red_block", True)]
    assert table.said()[-1] == "I will call the red block 'rocky'."
    mark = len(table.journal.entries)
    table.line("Grab Rocky.")
    assert table.requested(mark) == [("graspObject", ("red_block",))]
    assert table.replays()


def test_a_name_in_use_is_asked_about_and_moves_only_on_yes():
    table = Table.after("Call the red block Rocky.", "Call the blue block Rocky.")
    assert table.said()[-1].endswith("?")
    assert table.engine.state.language.naming.names == (("rocky", "red_block"),)
    table.line("No.")
    assert table.engine.state.language.naming.names == (("rocky", "red_block"),)
    table.line("Call the blue block Rocky.")
    table.line("Yes.")
    assert table.engine.state.language.naming.names == (("rocky", "blue_block"),)
    assert table.replays()


def test_a_word_with_its_kind_is_kept_and_said_with_what_it_cannot_do():
    table = Table.after("Mauve is a colour.", "In-a-row is a relation.")
    assert [(e.word, e.word_kind) for e in table.records(events.WordTaught)] == [("mauve", "colour"), ("in-a-row", "relation")]
    assert table.said()[-2] == "Now I know 'mauve' as a colour; nothing here is mauve."
    assert "cannot check it" in table.said()[-1]
    assert table.replays()


def test_sizes_that_tie_are_said_not_asked():
    table = Table.after("Is the large block to the right of the blue cup?")
    assert table.said()[-1] == "The blocks are both the same size, so neither is the large one."


_NAMES = st.text(alphabet="abcdefghijklmnopqrstuvwxyz", min_size=3, max_size=10)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(_NAMES, st.sampled_from(["red_block", "blue_block", "cup"])), max_size=8))
def test_the_fold_keeps_the_last_confirmed_entity_of_each_name(pairs):
    value = projection.Naming()
    for name, entity in pairs:
        value = projection.named(value, events.ThingNamed(cause=1, name=name, entity=entity))
    assert dict(value.names) == dict(pairs)
    assert [n for n, _ in value.names] == sorted(dict(pairs))


def test_a_named_thing_can_be_named_again_by_its_name():
    table = Table.after("Call the cup Goblet.", "Call Goblet 'Chalice'.")
    assert dict(table.engine.state.language.naming.names) == {"goblet": "cup", "chalice": "cup"}
