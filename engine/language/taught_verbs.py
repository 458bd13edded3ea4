"""A verb the person taught as an action of its own is that action's name, whatever else the
lexicon makes of it (issue 27.5): with `stack` taught, "stack up" and "stack the blocks" are the
lesson's `stack`, not the lexicon's putObject. The utterance is parsed again with those verbs
read as the lesson read them, verbs to learn, so the learned action gets its own arguments."""

from __future__ import annotations

from engine.language import aliases
from engine.wording import generate


def taught_in(state, text: str) -> frozenset[str]:
    """The verbs of learned actions said in `text` that the lexicon has as verbs of other actions."""
    from engine.nlu.lexicon import load  # the parser's data, for deciding only

    words = aliases.words_of(text)
    lexicon_phrases = {p for action, ps in load().action_words.items() for p in ps if action not in state.goals.scripts}
    said = set()
    for name in sorted(state.goals.scripts):
        phrase = generate.verb(name)
        if phrase in lexicon_phrases and _says(words, tuple(phrase.split())):
            said.add(phrase)
    return frozenset(said)


def parsed(state, nlu, text: str, speaker: str, robot_name: str, agents):
    """The parse of `text` with the taught verbs said read as the lesson's, when one is said, the
    lexicon's reading does not already name the learned action with the arguments it takes, and
    the lesson's reading parses; else the parse as the lexicon reads it."""
    plain = nlu.parse(text, speaker, robot_name, agents)
    taught = taught_in(state, text)
    if not taught or _names_the_lesson(state, plain, text):
        return plain
    again = nlu.parse(text, speaker, robot_name, agents, taught=taught)
    return again if again.ok else plain


def _names_the_lesson(state, parse, text: str) -> bool:
    """Whether the lexicon's reading is already the learned action with its own arguments: with
    'fetch' taught as "fetch me the blue block", "Fetch the green block." is pass's frame (the
    person the recipient), which the lesson was parsed with too."""
    if not parse.ok or parse.semantics is None:
        return False
    found = aliases.action_path(aliases.pointed(state, parse.semantics, text))
    if found is None or found[1].name not in state.goals.scripts:
        return False
    return len(state.goals.scripts[found[1].name].params) == found[1].arity


def _says(words: tuple[str, ...], phrase: tuple[str, ...]) -> bool:
    return any(words[i:i + len(phrase)] == phrase for i in range(len(words) - len(phrase) + 1))
