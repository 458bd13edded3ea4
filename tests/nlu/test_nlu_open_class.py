"""Open-class words the lexicon lacks, known by their kind of English word (engine/nlu/dictionary.py):
an English verb in command position is a command whose action the robot lacks (never "not
understood"), an unknown noun a thing it cannot find, an unknown adjective or adverb left out and
said, a two-word verb written as one, a measure its moves do not take, a mistyped function word."""

from __future__ import annotations

import functools

from hypothesis import given, settings, strategies as st

from engine.nlu import dictionary, parse
from engine.nlu.lexicon import load
from tests.nlu.corpus import Table, reply_class


@functools.lru_cache(maxsize=1)
def _english_verbs() -> tuple[tuple[str, ...], ...]:
    """Every verb of lemminflect's inflection table the lexicon does not know, with its forms
    (the table is the library's own data; its attribute is the one way to list it)."""
    from lemminflect import Inflections

    lexicon = load()
    table = Inflections().infl_dict
    out = []
    for lemma, forms in sorted(table.items()):
        if "VB" not in forms or not lemma.isalpha() or not lemma.islower():
            continue
        said = tuple(dict.fromkeys(f for tag in ("VB", "VBD", "VBZ", "VBG") for f in forms.get(tag, ()) if f.isalpha()))
        if not any(lexicon.knows(f) or lexicon.is_function_word(f) or f in lexicon.phrases_start
                   or f in lexicon.contractions or f in lexicon.confusables or _read_otherwise(lexicon, f)
                   for f in said):
            out.append(said)
    return tuple(out)


def _read_otherwise(lexicon, word: str) -> bool:
    """A verb that people also type for another word the lexicon reads: a sound-alike ("hear" for
    "here", "buy" for "by") or a hesitation with a letter held ("err" for "er")."""
    held = "".join(c for i, c in enumerate(word) if i == 0 or c != word[i - 1])
    return word in lexicon.sound_alikes or word in lexicon.settings.fillers or held in lexicon.settings.fillers


FRAMES = ("{} the cup", "{} the cup onto the plate", "{} it away", "{} to the plate", "{} the knife with the spoon",
          "please {} the red block", "{}")


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_any_english_verb_in_command_position_is_a_command_never_not_understood(data):
    forms = data.draw(st.sampled_from(_english_verbs()))
    verb = data.draw(st.sampled_from(forms))
    said = data.draw(st.sampled_from(FRAMES)).format(verb)
    result = parse(said, "human")
    assert result.ok, (said, result.error)
    # taken for a verb, or read as typed for a known word, or (an adverb as well: "fast") left out and said
    assert verb in result.inferred_verbs or result.corrected or verb in result.ignored_words, (said, result.text_form)


def test_an_unknown_noun_is_a_thing_not_a_verb():
    result = parse("grab the doorway", "human")
    assert result.ok and "doorway" in result.unknown_words and not result.inferred_verbs
    assert "doorway(X)" in result.text_form
    table = Table()
    table.say("Point at the lampshade.")
    assert table.settle() and reply_class(table.said()[-1]) == "failed" and "lampshade" in table.said()[-1]


def test_an_unknown_adjective_or_adverb_is_left_out_of_what_is_done_and_said():
    for said, left_out in (("grab the glossy cup", "glossy"), ("grab the cup pronto", "pronto"),
                           ("point at the dented plate", "dented")):
        result = parse(said, "human")
        assert result.ok and left_out in result.ignored_words and left_out not in result.text_form, said
    table = Table()
    table.say("Grab the glossy cup.")
    assert table.settle()
    assert table.requested() == [("graspObject", ("cup",))]
    assert any("leaving out 'glossy'" in s and "what 'glossy' means" in s for s in table.said())


def test_an_english_verb_said_alone_says_how_to_teach_it_and_a_made_up_word_is_named():
    table = Table()
    table.say("Hop.")
    assert table.settle()
    assert table.said()[-1] == "I do not know how to hop yet. You can teach me: say 'I will teach you how to hop'."
    table.say("Blorf.")
    assert table.settle() and table.said()[-1].startswith("I don't know the word 'blorf'")


def test_a_two_word_verb_written_as_one_or_hyphenated_is_the_verb():
    lexicon = load()
    for phrases in lexicon.action_words.values():
        for phrase in phrases:
            first, *rest = phrase.split()
            if len(rest) != 1 or lexicon.knows(first + rest[0]):
                continue
            spaced = parse(f"{phrase} the cup", "human").text_form
            assert parse(f"{first}{rest[0]} the cup", "human").text_form == spaced, phrase
            assert parse(f"{first}-{rest[0]} the cup", "human").text_form == spaced, phrase


@given(st.sampled_from(("five", "ninety", "forty five", "a couple of", "12", "another three")),
       st.sampled_from(("degrees", "feet", "steps", "centimetres", "inches")))
@settings(max_examples=25, deadline=None)
def test_a_measure_is_taken_out_of_the_command_and_said(number, unit):
    result = parse(f"look left {number} {unit}", "human")
    assert result.ok and f"{number} {unit}" in result.ignored_words
    assert result.text_form == parse("look left", "human").text_form


def test_a_measure_a_known_action_does_not_take_is_refused_with_its_reason():
    table = Table()
    for line in ("Grab the knife.", "Move it up."):
        table.say(line)
        assert table.settle()
    mark = len(table.requested())
    table.say("Move it up eight centimetres.")  # a look said with one is done (tests/nlu/test_nlu_motion.py)
    assert table.settle()
    assert table.requested()[mark:] == []
    assert reply_class(table.said()[-1]) == "refused" and "'eight centimetres'" in table.said()[-1]


def test_a_mistyped_function_word_is_corrected_and_not_said_back():
    for typo, meant in (("plese grab the knife", "grab the knife"), ("give mee the cup", "give me the cup"),
                        ("dont grab the knife", "do not grab the knife"), ("grab thee cup", "grab the cup")):
        result = parse(typo, "human")
        assert result.ok and result.text_form == parse(meant, "human").text_form, typo
        assert result.corrected == [], typo


def test_an_english_word_is_never_corrected_to_another_content_word():
    for word in ("kettle", "hall", "shelf", "mop"):
        assert dictionary.is_english(word)
        result = parse(f"grab the {word}", "human")
        assert result.ok and f"{word}(X)" in result.text_form, result.text_form


@functools.lru_cache(maxsize=1)
def _verbs_that_are_no_adverbs() -> tuple[tuple[str, ...], ...]:
    return tuple(forms for forms in _english_verbs() if "ADV" not in dictionary.kinds(forms[0]))


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_an_english_verb_with_a_path_or_a_bare_noun_is_a_command(data):
    # a verb that is an adverb as well ("fast through the doorway") has a reading as a manner with
    # no verb: the test above covers such words
    verb = data.draw(st.sampled_from(_verbs_that_are_no_adverbs()))[0]
    said = data.draw(st.sampled_from(("{} through the doorway", "{} along the table", "{} down the ramp",
                                      "{} water into the cup"))).format(verb)
    result = parse(said, "human")
    assert result.ok and (verb in result.inferred_verbs or result.corrected), (said, result.error)


def test_a_condition_of_seeing_a_thing_is_looking_for_it_first_and_it_is_that_thing():
    for said in ("if you see the knife, grab it", "when you spot the knife then grab it"):
        result = parse(said, "human")
        assert result.ok and len(result.parts) == 2, said
        assert "findObject(self,X) ∧ knife(X)" in str(result.parts[0]), result.text_form
        assert "graspObject(self,X) ∧ inFocus(X)" in str(result.parts[1]), result.text_form
    table = Table()
    table.say("If you find the plate, point at it.")
    assert table.settle()
    assert [name for name, _ in table.requested()] == ["findObject", "pointTo"]
    assert table.requested()[-1] == ("pointTo", ("plate",))
