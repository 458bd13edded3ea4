"""A verb the person taught as an action of its own is that action's name, whatever else the
lexicon makes of it (issue 27.5): with `stack` taught, "stack up" and "stack the blocks" are the
lesson's `stack`, not the lexicon's putObject. The utterance is parsed again with those verbs
read as the lesson read them, verbs to learn, so the learned action gets its own arguments."""

from __future__ import annotations

import functools

from engine.language import aliases
from engine.wording import generate


def taught_in(state, text: str) -> frozenset[str]:
    """The verbs of learned actions said in `text` that the lexicon has as verbs of other actions."""
    scripts = state.goals.scripts
    if not scripts:  # most utterances: nothing taught
        return frozenset()
    words = aliases.words_of(text)
    said = set()
    for name in sorted(scripts):
        phrase = generate.verb(name)
        if any(a not in scripts for a in _actions_of_phrase().get(phrase, ())) and _says(words, tuple(phrase.split())):
            said.add(phrase)
    return frozenset(said)


@functools.lru_cache(maxsize=1)
def _actions_of_phrase() -> dict[str, tuple[str, ...]]:
    """Each lexicon verb phrase -> the actions it is a verb of (the lexicon loaded once)."""
    from engine.nlu.lexicon import load  # the parser's data, for deciding only

    out: dict[str, list[str]] = {}
    for action, phrases in load().action_words.items():
        for phrase in phrases:
            out.setdefault(phrase, []).append(action)
    return {phrase: tuple(actions) for phrase, actions in out.items()}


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
