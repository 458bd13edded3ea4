"""Words as people type them, by the grammar of docs/language/spelling.md (issue 27.2): a
hesitation, an aside between commas, a word broken off and said again, or an ellipsis anywhere
in a command leaves its words as they were; a hesitation between two words of one kind repairs
the first; a particle after any noun phrase goes back to its verb; a verb slipped as typists do
is read as the verb, whichever letter slipped."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.language.sentences import split
from engine.nlu import dictionary, readings
from engine.nlu.lexicon import load
from engine.nlu.parser import parse
from engine.nlu.utterances import moved_particle, words

COMMANDS = ("grab the red block", "point at the white plate", "find the silver knife", "put the cup on the plate",
            "put the knife next to the blue block", "look at the cup", "grasp the knife and look up")
HESITATIONS = ("um", "uh", "ummm", "uhhh", "errr", "hmmmm", "er", "erm")
ASIDES = (", you know,", ", like,", ", i mean,", ", let me see,")


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(COMMANDS), st.integers(0, 12), st.sampled_from(HESITATIONS))
def test_a_hesitation_anywhere_leaves_the_words_as_they_were(command, at, sound):
    lexicon = load()
    ws = command.split()
    at %= len(ws) + 1
    said = " ".join(ws[:at] + [sound] + ws[at:])
    assert words(said, lexicon) == words(command, lexicon), said


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(COMMANDS), st.integers(1, 12), st.sampled_from(ASIDES))
def test_an_aside_between_commas_leaves_the_words_as_they_were(command, at, aside):
    lexicon = load()
    ws = command.split()
    at = 1 + at % len(ws)
    said = " ".join(ws[:at]) + aside + " " + " ".join(ws[at:])
    assert [w for w in words(said, lexicon) if w != ","] == words(command, lexicon), said


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(COMMANDS), st.integers(0, 12), st.integers(1, 3), st.sampled_from(("-", "- ", "... ", " ")))
def test_a_word_broken_off_and_said_again_is_said_once(command, at, letters, mark):
    lexicon = load()
    ws = command.split()
    word = ws[at % len(ws)]
    fragment = word[:min(letters, len(word) - 1)]
    if not fragment or mark == " " and (lexicon.knows(fragment) or lexicon.is_function_word(fragment) or len(fragment) < 2):
        return  # a fragment that is a word of its own ("a", "th") typed with a space is that word
    said = command.replace(word, fragment + mark + word, 1) if mark != "... " else command.replace(word, f"{word}... {word}", 1)
    assert len(split(said)) == 1, said
    assert [w for w in words(said, lexicon) if w != ","] == words(command, lexicon), said


def test_a_hesitation_between_two_words_of_one_kind_repairs_the_first():
    lexicon = load()
    assert words("grab the blue uh red block", lexicon) == words("grab the red block", lexicon)
    assert words("grab uh find the cup", lexicon) == words("find the cup", lexicon)
    assert words("point at the plate, er, the cup", lexicon) == words("point at the cup", lexicon)
    assert words("grab the big uh red block", lexicon) == words("grab the big red block", lexicon)  # a size and a colour stack


def test_an_ellipsis_before_a_capital_still_ends_a_sentence():
    assert split("Grab the cup... Then look up.") == ("Grab the cup...", "Then look up.")
    assert split("grab the... the knife") == ("grab the... the knife",)


NOUN_PHRASES = ("it", "the cup", "the blue cup", "the red one", "the cup next to the plate", "the block that is red",
                "the knife you are holding", "what you are holding", "the thing in your hand")


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(NOUN_PHRASES), st.sampled_from(("put down", "set down", "lay down", "pick up", "point out",
                                                       "track down")),
       st.sampled_from(("", " now", " please", " carefully")))
def test_a_particle_after_any_noun_phrase_is_read_as_its_verb_before_it(np, verb, after):
    v, particle = verb.split()
    shifted = parse(f"{v} {np} {particle}{after}", "human")
    action = _action(parse(f"{verb} it", "human").text_form)  # the verb phrase's own action ("put down": release)
    # its object is the whole noun phrase ("put the cup next to the plate down": that cup, put down, not
    # a placement next to the plate, which "put down the cup next to the plate" may be)
    assert shifted.ok and not shifted.unknown_words and _action(shifted.text_form) == action, (np, verb, shifted.error)


def _action(text_form: str) -> str:
    return text_form.split("(")[1].split(",")[-1]  # INSTRUCT(human,self,releaseObject(...: releaseObject


def test_every_particle_of_a_sequence_goes_back_to_its_verb():
    lexicon = load()
    assert moved_particle("point the knife out and then pick it up".split(), lexicon) == \
        "point out the knife and then pick up it".split()
    assert moved_particle("set the knife down on top of the plate".split(), lexicon) == \
        "set down the knife on top of the plate".split()


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(("grab the cup", "find the plate", "point at the knife", "release the knife", "locate the spoon",
                        "look at the red block")),
       st.integers(1, 10), st.sampled_from(("left out", "doubled", "swapped")))
def test_a_verb_slipped_as_typists_do_reads_as_the_verb_and_is_said_back(command, at, kind):
    lexicon = load()
    verb, rest = command.split(" ", 1)
    at = 1 + at % (len(verb) - 1)
    slipped = {"left out": verb[:at] + verb[at + 1:], "doubled": verb[:at] + verb[at] + verb[at:],
               "swapped": verb[:at] + verb[at + 1:at + 2] + verb[at] + verb[at + 2:]}[kind]
    if slipped == verb or dictionary.is_english(slipped) or not any(readings.a_sure_slip(lexicon, slipped, v)
                                                                    for v in lexicon.verb_words):
        return  # an English word ("gab") may be a verb of its own, to learn
    heard, meant = parse(f"{slipped} {rest}", "human"), parse(command, "human")
    assert heard.ok and heard.text_form == meant.text_form and heard.corrected and heard.corrected[0][0] == slipped, slipped


SOUNDING = ("put the knife next to the cup", "grab the cup and then point at the plate", "put the cup to the left of the plate",
            "where is the red block", "which block is red", "grab the cup then look up", "find the knife and the spoon",
            "put the knife by the cup", "point at the blue block", "grab the red block")


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(SOUNDING), st.integers(0, 10), st.data())
def test_a_word_typed_for_one_that_sounds_alike_reads_as_it(command, at, data):
    lexicon = load()
    typed_for = {}
    for said, meant in sorted(lexicon.sound_alikes.items()):
        if len(meant) == 1:
            typed_for.setdefault(meant[0], []).append(said)
    ws = command.split()
    places = [i for i, w in enumerate(ws) if w in typed_for]
    if not places:
        return
    i = places[at % len(places)]
    said = data.draw(st.sampled_from(typed_for[ws[i]]))
    heard, meant = parse(" ".join(ws[:i] + [said] + ws[i + 1:]), "human"), parse(command, "human")
    assert heard.ok and heard.text_form == meant.text_form, (said, command, heard.text_form or heard.error)
