"""Loading the CCG lexicon data file into NLTK tokens, once, and per-utterance sub-lexicons."""

from __future__ import annotations

import functools
import tomllib
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from nltk.ccg.lexicon import CCGLexicon, Token, augParseCategory
from nltk.sem.logic import ConstantExpression, Expression, Variable

DEFAULT_PATH = Path(__file__).with_name("lexicon.toml")

#: Placeholders the frames use for a word's action name and a noun's property.
ACTION = "ACTION"
NOUN = "NOUN"


@dataclass(frozen=True)
class Settings:
    primitives: tuple[str, ...]
    max_chars: int
    max_tokens: int
    max_unknown: int
    vacuous_properties: tuple[str, ...]
    politeness: tuple[str, ...]
    discourse_markers: tuple[str, ...]
    unknown_word_frames: tuple[str, ...]
    unknown_word_noun: bool
    degree_modifiers: tuple[tuple[str, ...], ...] = ()  # word sequences dropped before parsing, longest first
    conjunctions: tuple[str, ...] = ()  # entry keys that split an utterance into commands
    degree_directions: tuple[str, ...] = ()  # directions a degree word is written on ("left_a_bit")
    manner_words: tuple[tuple[str, ...], ...] = ()  # how to act ("quickly"): dropped before parsing, said to be left out
    vocatives: tuple[str, ...] = ()  # words besides its name that address the robot ("Hi robot.")


@dataclass
class Lexicon:
    """The loaded lexicon: NLTK tokens per entry key and the multi-word phrase table."""

    settings: Settings
    contractions: dict[str, tuple[str, ...]]
    entries: dict[str, list[Token]] = field(default_factory=lambda: defaultdict(list))
    phrases: dict[tuple[str, ...], str] = field(default_factory=dict)
    tails: dict[str, str] = field(default_factory=dict)
    frames: dict[str, tuple[object, Expression]] = field(default_factory=dict)
    action_words: dict[str, list[str]] = field(default_factory=dict)
    relation_words: dict[str, list[str]] = field(default_factory=dict)
    degrees: dict[tuple[str, ...], str] = field(default_factory=dict)  # degree words -> degree name
    max_phrase: int = 1

    def category(self, text: str) -> object:
        """Parse a category string against the lexicon's primitives."""
        cat, _ = augParseCategory(text, set(self.settings.primitives), {})
        return cat

    def add(self, words: str, category: object, semantics: Expression | str, tail: str | None = None) -> str:
        """Add an entry for a (possibly multi-word) phrase; returns its entry key."""
        parts = tuple(words.lower().split())
        key = "_".join(parts)
        sem = Expression.fromstring(semantics) if isinstance(semantics, str) else semantics
        cat = self.category(category) if isinstance(category, str) else category
        token = Token(key, cat, sem)
        if not any(str(t) == str(token) for t in self.entries[key]):
            self.entries[key].append(token)
        self.phrases[parts] = key
        self.max_phrase = max(self.max_phrase, len(parts))
        if tail:
            self.tails[key] = tail
        return key

    def knows(self, key: str) -> bool:
        return key in self.entries and bool(self.entries[key])

    def sub_lexicon(self, keys: list[str], extra: dict[str, list[Token]]) -> CCGLexicon:
        """A CCG lexicon holding only the entries of one utterance (keeps the chart small)."""
        entries: dict[str, list[Token]] = defaultdict(list)
        for key in keys:
            entries[key] = list(self.entries.get(key, ())) + list(extra.get(key, ()))
        return CCGLexicon("S", list(self.settings.primitives), {}, entries)

    def frame_tokens(self, word: str) -> list[Token]:
        """Candidate tokens for an unknown word: verb frames in order, then a noun."""
        return list(_frame_tokens(self, word))

    def verb_phrases(self, action: str) -> list[str]:
        """Every phrase the lexicon names an action with, once each, in the order listed."""
        return list(dict.fromkeys(self.action_words.get(action, ())))

    def base_verb(self, action: str) -> str:
        """The first word listed for an action, or the action name itself."""
        words = self.action_words.get(action)
        return words[0] if words else action


def _frame_tokens(lexicon: Lexicon, word: str) -> tuple[Token, ...]:
    """Build (and memoise) the candidate tokens of an unknown word."""
    cached = _FRAME_CACHE.get((id(lexicon), word))
    if cached is not None:
        return cached
    if word in lexicon.settings.discourse_markers:  # "Hmm.", said alone: a hesitation, never a verb to learn
        return ()
    name = ConstantExpression(Variable(word))
    tokens = []
    for frame in lexicon.settings.unknown_word_frames:
        cat, sem = lexicon.frames[frame]
        tokens.append(Token(word, cat, sem.replace(Variable(ACTION), name)))
    if lexicon.settings.unknown_word_noun:
        noun_sem = Expression.fromstring(f"\\x.{NOUN}(x)").replace(Variable(NOUN), name)
        tokens.append(Token(word, lexicon.category("N"), noun_sem))
    result = tuple(tokens)
    if len(_FRAME_CACHE) > 4096:
        _FRAME_CACHE.clear()
    _FRAME_CACHE[(id(lexicon), word)] = result
    return result


_FRAME_CACHE: dict[tuple[int, str], tuple[Token, ...]] = {}


def _settings(raw: dict) -> Settings:
    return Settings(
        primitives=tuple(raw["primitives"]),
        max_chars=int(raw.get("max_chars", 2000)),
        max_tokens=int(raw.get("max_tokens", 40)),
        max_unknown=int(raw.get("max_unknown", 2)),
        vacuous_properties=tuple(raw.get("vacuous_properties", ())),
        politeness=tuple(raw.get("politeness", ())),
        discourse_markers=tuple(raw.get("discourse_markers", ())),
        unknown_word_frames=tuple(raw.get("unknown_word_frames", ())),
        unknown_word_noun=bool(raw.get("unknown_word_noun", True)),
        degree_modifiers=tuple(sorted((tuple(d.split()) for d in raw.get("degree_modifiers", ())), key=len, reverse=True)),
        conjunctions=tuple("_".join(c.split()) for c in raw.get("conjunctions", ())),
        degree_directions=tuple(raw.get("degree_directions", ())),
        manner_words=tuple(sorted((tuple(m.split()) for m in raw.get("manner_words", ())), key=len, reverse=True)),
        vocatives=tuple(raw.get("vocatives", ())),
    )


def _noun_np(noun: str) -> str:
    return f"\\P.exists x.(({noun}(x) & definite(x)) & P(x))"


def from_data(data: dict) -> Lexicon:
    """Build a lexicon from the parsed TOML data."""
    lex = Lexicon(
        settings=_settings(data["settings"]),
        contractions={k.lower(): tuple(v.lower().split()) for k, v in sorted(data.get("contractions", {}).items())},
    )
    for name, frame in sorted(data.get("frames", {}).items()):
        lex.frames[name] = (lex.category(frame["category"]), Expression.fromstring(frame["semantics"]))
    for verb in data.get("verb", []):
        action = verb["action"]
        lex.action_words.setdefault(action, []).extend(verb["words"])
        for words in verb["words"]:
            for frame in verb["frames"]:
                cat, sem = lex.frames[frame]
                lex.add(words, cat, sem.replace(Variable(ACTION), ConstantExpression(Variable(action))))
    for noun in data.get("nouns", {}).get("words", []):
        prop = "_".join(noun.lower().split())
        lex.add(noun, "N", f"\\x.{prop}(x)")
        if prop not in lex.settings.vacuous_properties:
            lex.add(noun, "NP", _noun_np(prop))  # a bare noun: "also consider blue block ..."
    for adj in data.get("adjectives", {}).get("words", []):
        lex.add(adj, "N/N", f"\\N x.(N(x) & {adj}(x))")
    for direction, words in sorted(data.get("directions", {}).items()):
        for w in words:
            lex.add(w, "Dir", direction)
    for relation, words in sorted(data.get("relations", {}).items()):
        lex.relation_words[relation] = list(words)
        for w in words:
            lex.add(w, "Rel", f"\\x y.{relation}(x,y)")
    for placement, words in sorted(data.get("placements", {}).items()):
        for w in words:
            lex.add(w, "Place/NP", f"\\Q F.Q(\\y.F({placement},y))")
    for degree, words in sorted(data.get("degrees", {}).items()):
        for w in words:
            lex.degrees[tuple(w.lower().split())] = degree
    for phrase in data.get("phrase", []):
        for words in phrase["words"]:
            semantics = phrase["semantics"].replace("COLOUR", words) if phrase.get("colour_np") else phrase["semantics"]
            lex.add(words, phrase["category"], semantics, phrase.get("tail"))
    for conjunction in lex.settings.conjunctions:
        lex.phrases[tuple(conjunction.split("_"))] = conjunction
        lex.max_phrase = max(lex.max_phrase, len(conjunction.split("_")))
    for goal in data.get("goal", []):
        for words in goal["words"]:
            lex.add(words, "S\\NP", f"\\a.pursueGoal({goal['name']})")
    return lex


@functools.lru_cache(maxsize=4)
def load(path: str | None = None) -> Lexicon:
    """Load (and cache) the lexicon data file; the default is engine/nlu/lexicon.toml."""
    with open(path or DEFAULT_PATH, "rb") as f:
        return from_data(tomllib.load(f))
