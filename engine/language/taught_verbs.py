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
    """The parse of `text` with the taught verbs said read as the lesson's, when one is said and
    that reading parses; else the parse as the lexicon reads it."""
    taught = taught_in(state, text)
    if taught:
        again = nlu.parse(text, speaker, robot_name, agents, taught=taught)
        if again.ok:
            return again
    return nlu.parse(text, speaker, robot_name, agents)


def _says(words: tuple[str, ...], phrase: tuple[str, ...]) -> bool:
    return any(words[i:i + len(phrase)] == phrase for i in range(len(words) - len(phrase) + 1))
