"""The packed word table (engine/nlu/packed_table.py): whatever the dict it was packed from, the
table answers every look-up as the dict did, tags and forms in the same order, before and after
pickling; lemminflect answers the same through it as through its own dicts."""

from __future__ import annotations

import pickle

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.nlu import morphology
from engine.nlu.packed_table import PackedTable

# words as lemminflect's tables spell them: letters (accented too), spaces, apostrophes, hyphens, stops
spelling = st.text(st.sampled_from("abcdefghijklmnopqrstuvwxyzABCZéæ '-."), min_size=1, max_size=12)
tags = st.sampled_from(["VERB", "NOUN", "ADJ", "ADV", "AUX", "NN", "NNS", "VBD", "VBZ", "JJR"])
forms = st.dictionaries(tags, st.lists(spelling, min_size=1, max_size=3).map(tuple), min_size=1, max_size=4)
tables = st.dictionaries(spelling, forms, max_size=40)


@settings(max_examples=200, deadline=None)
@given(tables, st.lists(spelling, max_size=10))
def test_a_packed_table_answers_as_its_dict(table, asked):
    for packed in (PackedTable(table), pickle.loads(pickle.dumps(PackedTable(table)))):
        assert len(packed) == len(table)
        assert sorted(packed) == sorted(table)
        for word in [*table, *asked]:
            assert (word in packed) == (word in table)
            got = packed.get(word, {})
            assert got == table.get(word, {})
            assert list(got) == list(table.get(word, {}))  # the tags in their order: the first lemma is the one taken


def test_each_look_up_is_a_new_dict():
    packed = PackedTable({"threw": {"VERB": ("throw",)}})
    packed["threw"]["NOUN"] = ("throw",)
    assert packed["threw"] == {"VERB": ("throw",)}


def test_a_separator_in_a_word_is_refused():
    with pytest.raises(ValueError, match="separator"):
        PackedTable({"two\nlines": {"NOUN": ("x",)}})


def test_lemminflect_answers_through_the_packed_tables():
    import lemminflect

    module = morphology.lemminflect_module()
    assert isinstance(lemminflect.Lemmatizer().lemma_dict, PackedTable)
    assert module.getAllLemmas("threw") == {"VERB": ("throw",)}
    assert module.getAllLemmas("'d") == {"AUX": ("will", "have"), "VERB": ("will", "have")}
    assert module.getInflection("knife", tag="NNS") == ("knives",)
    assert module.getInflection("zorbify", tag="VBD") == ("zorbified",)  # not in the table: lemminflect's rules
    assert module.getAllLemmas("qwertyuiop") == {}
