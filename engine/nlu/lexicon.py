"""Loading the CCG lexicon data file into NLTK tokens, once, and per-utterance sub-lexicons."""

from __future__ import annotations

import functools
import tomllib
from collections import defaultdict
import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

from nltk.ccg.lexicon import CCGLexicon, Token, augParseCategory
from nltk.sem.logic import ConstantExpression, Expression, Variable

from engine.nlu import build_cache, dictionary, morphology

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
    unknown_noun_frames: tuple[str, ...] = ()  # besides a noun: a noun before a noun ("the conference room")
    unknown_adjective_frames: tuple[str, ...] = ()
    unknown_adverb_frames: tuple[str, ...] = ()
    max_unknown_words: int = 4  # unknown words of any kind (max_unknown bounds those tried as verbs)
    degree_modifiers: tuple[tuple[str, ...], ...] = ()  # word sequences dropped before parsing, longest first
    conjunctions: tuple[str, ...] = ()  # entry keys that split an utterance into commands
    degree_directions: tuple[str, ...] = ()  # directions a degree word is written on ("left_a_bit")
    manner_words: tuple[tuple[str, ...], ...] = ()  # how to act ("quickly"): dropped before parsing, said to be left out
    vocatives: tuple[str, ...] = ()  # words besides its name that address the robot ("Hi robot.")
    fillers: tuple[str, ...] = ()  # disfluencies ("um", "uh"), dropped wherever they are said
    asides: tuple[str, ...] = ()  # said between commas, dropped there ("find the, you know, the spoon")
    measure_alone: str = ""  # what a measure said alone is read as ("twenty degrees": "more")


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
    placement_words: tuple[str, ...] = ()  # the words of [placements] ("north of", "to the left of")
    placement_relations: dict[str, str] = field(default_factory=dict)  # each of those words -> its relation
    predicate_words: tuple[str, ...] = ()  # the words of [predicates] ("next to", "behind"): where a thing is
    degrees: dict[tuple[str, ...], str] = field(default_factory=dict)  # degree words -> degree name
    max_phrase: int = 1
    # Entries tried only when an utterance does not parse without them (a noun modified by a
    # phrase: "the cup on the plate" would otherwise compete with "put the cup on the plate").
    later: dict[str, list[Token]] = field(default_factory=lambda: defaultdict(list))
    closed_class: frozenset[str] = frozenset()  # every function word (see [closed_class])
    standalone: frozenset[str] = frozenset()  # the closed class's adverbs: each complete alone
    function_words: tuple[str, ...] = ()  # the closed class and politeness, sorted: what a typo of one is matched to
    adjectives: frozenset[str] = frozenset()  # the noun modifiers of [adjectives] ("red", "left")
    sizes: dict[str, tuple[str, bool, str]] = field(default_factory=dict)  # word -> (measure, more, degree)
    shapes: dict[str, str] = field(default_factory=dict)  # word (joined by "_") -> its shape's class ("square" -> "cubic")
    adjunct_openers: tuple[tuple[str, ...], ...] = ()  # words that open a phrase that may be set aside
    instrument_prefixes: tuple[tuple[str, ...], ...] = ()  # "use your": "use your left hand to ..."
    particles: frozenset[str] = frozenset()  # said last, set aside like an adjunct ("throw it away")
    confusables: dict[str, tuple[str, ...]] = field(default_factory=dict)  # "its" typed for "it is", see [confusables]
    sound_alikes: dict[str, tuple[str, ...]] = field(default_factory=dict)  # "were" typed for "where", see [sound_alikes]
    contraction_letters: dict[str, tuple[str, ...]] = field(default_factory=dict)  # "ill" -> i will: "il'l", "ill'"
    # (words said before a number, numbers, units): a measure ("another five feet"), see [measures]
    measure_words: tuple[tuple[tuple[str, ...], ...], tuple[tuple[str, ...], ...], frozenset[str]] = ((), (), frozenset())
    words: tuple[str, ...] = ()  # every single word of the phrases, sorted
    phrases_start: frozenset[str] = frozenset()  # the first words of multi-word phrases ("look" of "look at")
    phrases_begun: frozenset[tuple[str, str]] = frozenset()  # their first two words (("look", "at"))
    verb_words: frozenset[str] = frozenset()  # the first words of the verbs' phrases
    colours: frozenset[str] = frozenset()  # the colour words (the phrases marked colour_np)
    vp_takers: frozenset[str] = frozenset()  # keys with an entry that takes a command after it ("can you")
    _categories: dict[str, object] = field(default_factory=dict, repr=False, compare=False)  # read, by their text
    _meanings: dict[str, Expression] = field(default_factory=dict, repr=False, compare=False)  # read, by their text

    def category(self, text: str) -> object:
        """Parse a category string against the lexicon's primitives (once for each string: NLTK
        reads one in a fraction of a millisecond, through its regex guard)."""
        cat = self._categories.get(text)
        if cat is None:
            cat, _ = augParseCategory(text, set(self.settings.primitives), {})
            self._categories[text] = cat
        return cat

    def semantics(self, text: str) -> Expression:
        """Read a semantics string (once for each string: the lexicon's 2,500 entries hold about
        700 distinct ones, and NLTK reads each through its timed regex guard, several times a
        variable: most of an engine's first utterance, 2026-12-24). Expressions are immutable."""
        sem = self._meanings.get(text)
        if sem is None:
            sem = self._meanings[text] = Expression.fromstring(text)
        return sem

    def add(self, words: str, category: object, semantics: Expression | str, tail: str | None = None,
            tier: int = 0) -> str:
        """Add an entry for a (possibly multi-word) phrase; returns its entry key. Tier 1: tried
        only when the utterance does not parse with tier 0 alone."""
        parts = tuple(words.lower().split())
        key = "_".join(parts)
        sem = self.semantics(semantics) if isinstance(semantics, str) else semantics
        cat = self.category(category) if isinstance(category, str) else category
        token = Token(key, cat, sem)
        table = self.entries if tier == 0 else self.later
        if not any(str(t) == str(token) for t in table[key]):
            table[key].append(token)
        self.phrases[parts] = key
        self.max_phrase = max(self.max_phrase, len(parts))
        if tail:
            self.tails[key] = tail
        return key

    def knows(self, key: str) -> bool:
        return bool(self.entries.get(key)) or bool(self.later.get(key))

    def is_function_word(self, word: str) -> bool:
        return word in self.closed_class

    def word_kind(self, word: str) -> str:
        """'verb', 'modifier' or 'noun' for a content word of the lexicon; '' for any other word."""
        if self.is_function_word(word):
            return ""
        if word in self.verb_words:
            return "verb"
        categories = {str(t.categ()) for t in self.entries.get(word, ())}
        return "modifier" if "(N/N)" in categories else "noun" if "N" in categories else ""

    def has_later(self, keys: list[str]) -> bool:
        """Whether any of the keys has an entry of tier 1."""
        return any(self.later.get(k) for k in keys)

    def sub_lexicon(self, keys: list[str], extra: dict[str, list[Token]], tier: int = 0) -> CCGLexicon:
        """A CCG lexicon holding only the entries of one utterance (keeps the chart small)."""
        entries: dict[str, list[Token]] = defaultdict(list)
        for key in keys:
            own, more, later = self.entries.get(key, ()), extra.get(key, ()), self.later.get(key, ()) if tier else ()
            # the lexicon's own list when nothing is added to it: the chart only reads it
            entries[key] = [*own, *more, *later] if more or later or not own else own
        return CCGLexicon("S", list(self.settings.primitives), {}, entries)

    def vocabulary(self) -> tuple[str, ...]:
        """Every single word the lexicon knows, in a fixed order (what a misspelling is matched to)."""
        return self.words

    def frame_tokens(self, word: str, verb_position: bool = True) -> list[Token]:
        """Candidate tokens for an unknown word: verb frames in order, then a noun. Out of a verb's
        position an English word that is more than a verb takes only its other kinds' frames."""
        return list(_frame_tokens(self, word, verb_position))

    def takes_a_verb_after(self, key: str) -> bool:
        """Whether an entry of the key takes a command after it ("can you", "will", "how to")."""
        return key in self.vp_takers

    def verb_phrases(self, action: str) -> list[str]:
        """Every phrase the lexicon names an action with, once each, in the order listed."""
        return list(dict.fromkeys(self.action_words.get(action, ())))

    def base_verb(self, action: str) -> str:
        """The first word listed for an action, or the action name itself."""
        words = self.action_words.get(action)
        return words[0] if words else action


def _frame_tokens(lexicon: Lexicon, word: str, verb_position: bool = True) -> tuple[Token, ...]:
    """Build (and memoise) the candidate tokens of an unknown word, by the kinds of English word
    it is (engine/nlu/dictionary.py): a verb the verb frames, a noun a noun and a modifier of one
    ("the conference room"), an adjective a modifier and a property, an adverb a modifier of the
    command; a word of no kind ("qwerty") the verb frames and a noun, as a word to teach."""
    cached = _FRAME_CACHE.get((id(lexicon), word, verb_position))
    if cached is not None:
        return cached
    if word in lexicon.settings.discourse_markers:  # "Hmm.", said alone: a hesitation, never a verb to learn
        return ()
    s = lexicon.settings
    kinds = dictionary.kinds(word)
    frames: list[str] = []
    if not kinds or kinds == {dictionary.VERB} or dictionary.VERB in kinds and verb_position:
        frames += s.unknown_word_frames
    if dictionary.VERB in kinds and dictionary.is_participle(word):  # "the chipped plate", "the cup is broken"
        kinds = kinds | {dictionary.ADJ}
    for kind, kind_frames in ((dictionary.NOUN, s.unknown_noun_frames), (dictionary.ADJ, s.unknown_adjective_frames),
                              (dictionary.ADV, s.unknown_adverb_frames)):
        if kind in kinds:
            frames += [f for f in kind_frames if f not in frames]
    name = ConstantExpression(Variable(word))
    tokens = []
    for frame in frames:
        cat, sem = lexicon.frames[frame]
        tokens.append(Token(word, cat, sem.replace(Variable(ACTION), name)))
    if s.unknown_word_noun and (not kinds or dictionary.NOUN in kinds):
        noun_sem = _NOUN_SEMANTICS.replace(Variable(NOUN), name)
        tokens.append(Token(word, lexicon.category("N"), noun_sem))
    result = tuple(tokens)
    if len(_FRAME_CACHE) > 4096:
        _FRAME_CACHE.clear()
    _FRAME_CACHE[(id(lexicon), word, verb_position)] = result
    return result


def role_of_unknown(token: Token) -> str:
    """What an unknown word's token made of it: 'verb', 'noun', 'property' or 'left_out' (a
    modifier or an adverb whose meaning the robot lacks: the command is done without it, and
    that is said)."""
    cat = str(token.categ())
    if cat in ("N", "NP"):
        return "noun"
    if cat == "Pred":
        return "property"
    if cat in _LEFT_OUT_CATEGORIES:
        return "left_out"
    return "verb"


_LEFT_OUT_CATEGORIES = frozenset({"(N/N)", "((S\\NP)\\(S\\NP))", "((S\\NP)/(S\\NP))"})


_FRAME_CACHE: dict[tuple[int, str, bool], tuple[Token, ...]] = {}
_NOUN_SEMANTICS = Expression.fromstring(f"\\x.{NOUN}(x)")  # an unknown noun's, its name put in for NOUN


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
        unknown_noun_frames=tuple(raw.get("unknown_noun_frames", ())),
        unknown_adjective_frames=tuple(raw.get("unknown_adjective_frames", ())),
        unknown_adverb_frames=tuple(raw.get("unknown_adverb_frames", ())),
        max_unknown_words=int(raw.get("max_unknown_words", 4)),
        degree_modifiers=tuple(sorted((tuple(d.split()) for d in raw.get("degree_modifiers", ())), key=len, reverse=True)),
        conjunctions=tuple("_".join(c.split()) for c in raw.get("conjunctions", ())),
        degree_directions=tuple(raw.get("degree_directions", ())),
        manner_words=tuple(sorted((tuple(m.split()) for m in raw.get("manner_words", ())), key=len, reverse=True)),
        vocatives=tuple(raw.get("vocatives", ())),
        fillers=tuple(raw.get("fillers", ())),
        asides=tuple(raw.get("asides", ())),
        measure_alone=str(raw.get("measure_alone", "")),
    )


def _bare_np(adjective: str) -> str:
    """A noun phrase said without its article: "pick up blue cup", "long silver knife"."""
    return f"\\N P.exists x.((N(x) & {adjective}(x) & definite(x)) & P(x))"


def _noun_np(noun: str) -> str:
    return f"\\P.exists x.(({noun}(x) & definite(x)) & P(x))"


def from_data(data: dict) -> Lexicon:
    """Build a lexicon from the parsed TOML data."""
    lex = Lexicon(
        settings=_settings(data["settings"]),
        contractions={k.lower(): tuple(v.lower().split()) for k, v in sorted(data.get("contractions", {}).items())},
    )
    for name, frame in sorted(data.get("frames", {}).items()):
        lex.frames[name] = (lex.category(frame["category"]), lex.semantics(frame["semantics"]))
    for verb in data.get("verb", []):
        action = verb["action"]
        lex.action_words.setdefault(action, []).extend(verb["words"])
        for words in verb["words"]:
            for frame in verb["frames"]:
                cat, sem = lex.frames[frame]
                lex.add(words, cat, sem.replace(Variable(ACTION), ConstantExpression(Variable(action))))
    listed = {"_".join(w.split()) for verb in data.get("verb", []) for w in verb["words"]}
    for verb in data.get("verb", []):  # "grabbed", "picking up": the same frames as the listed word
        action = ConstantExpression(Variable(verb["action"]))
        for words in verb["words"]:
            for form in morphology.verb_forms(words):
                if "_".join(form.split()) in listed:
                    continue
                for frame in verb["frames"]:
                    cat, sem = lex.frames[frame]
                    lex.add(form, cat, sem.replace(Variable(ACTION), action))
    for noun in data.get("nouns", {}).get("words", []):
        prop = "_".join(noun.lower().split())
        lex.add(noun, "N", f"\\x.{prop}(x)")
        if prop not in lex.settings.vacuous_properties:
            lex.add(noun, "NP", _noun_np(prop))  # a bare noun: "also consider blue block ..."
            # and with its modifiers: "blue block by itself and right in front of you" (reference family)
            lex.add(noun, "NP/(N\\N)", f"\\M P.exists x.((M(\\y.{prop}(y))(x) & definite(x)) & P(x))", tier=1)
        for plural in morphology.plurals(noun):
            if not lex.knows("_".join(plural.split())):
                lex.add(plural, "N", f"\\x.({prop}(x) & plural(x))")
                if prop not in lex.settings.vacuous_properties:  # a bare plural: "narrow the search to blocks"
                    lex.add(plural, "NP", f"\\P.exists x.(({prop}(x) & plural(x) & definite(x)) & P(x))", tier=1)
    lex.adjectives = frozenset(data.get("adjectives", {}).get("words", []))
    for adj in data.get("adjectives", {}).get("words", []):
        lex.add(adj, "N/N", f"\\N x.(N(x) & {adj}(x))")
        lex.add(adj, "Pred", f"\\x.hasProperty(x,{adj})", tier=1)
        lex.add(adj, "NP/N", _bare_np(adj), tier=1)
    _add_sizes(lex, data.get("sizes", {}))
    _add_shapes(lex, data.get("shapes", {}))
    _add_predicates(lex, data.get("predicates", {}))
    _add_positions(lex, data.get("positions", {}), data.get("rows", {}))
    numbers = data.get("numbers", {})
    for said in (numbers.get("words", []), numbers.get("digits", [])):
        for number, word in enumerate(said, start=2):
            lex.add(word, "N/N", f"\\N x.(N(x) & count_{number}(x))")  # "the two cups"
            lex.add(word, "NP/N", f"\\N P.exists x.((N(x) & every(x) & count_{number}(x) & indefinite(x)) & P(x))")
            # its noun left out, that of the thing it is said of: "one block with two in front of it"
            lex.add(word, "NP", f"\\P.exists x.((every(x) & count_{number}(x) & indefinite(x)) & P(x))", tier=1)
            # (plurals) "two of the blocks", "three of them": that many of the kind, or of the group spoken of
            lex.add(f"{word} of the", "NP/N", f"\\N P.exists x.((N(x) & every(x) & anyOf(x) & count_{number}(x) & definite(x)) & P(x))")
            lex.add(f"{word} of them", "NP", f"\\P.exists x.((inFocus(x) & plural(x) & anyOf(x) & count_{number}(x)) & P(x))")
    for direction, words in sorted(data.get("directions", {}).items()):
        for w in words:
            lex.add(w, "Dir", direction)
    for relation, words in sorted(data.get("relations", {}).items()):
        lex.relation_words[relation] = list(words)
        for w in words:
            lex.add(w, "Rel", f"\\x y.{relation}(x,y)")
    lex.placement_relations = {w: p for p, words in sorted(data.get("placements", {}).items()) for w in words}
    lex.placement_words = tuple(lex.placement_relations)
    for placement, words in sorted(data.get("placements", {}).items()):
        for w in words:
            lex.add(w, "Place/NP", f"\\Q F.Q(\\y.F({placement},y))")
    for degree, words in sorted(data.get("degrees", {}).items()):
        for w in words:
            lex.degrees[tuple(w.lower().split())] = degree
    for phrase in data.get("phrase", []):
        for words in phrase["words"]:
            semantics = phrase["semantics"].replace("COLOUR", words) if phrase.get("colour_np") else phrase["semantics"]
            lex.colours |= {words} if phrase.get("colour_np") else set()
            lex.add(words, phrase["category"], semantics, phrase.get("tail"), int(phrase.get("tier", 0)))
    for conjunction in lex.settings.conjunctions:
        lex.phrases[tuple(conjunction.split("_"))] = conjunction
        lex.max_phrase = max(lex.max_phrase, len(conjunction.split("_")))
    for goal in data.get("goal", []):
        for words in goal["words"]:
            lex.add(words, "S\\NP", f"\\a.pursueGoal({goal['name']})")
    _add_noun_modifiers(lex)
    _add_held_participles(lex, data.get("verb", []))
    lex.phrases_start = frozenset(p[0] for p in lex.phrases if len(p) > 1)
    lex.phrases_begun = frozenset(p[:2] for p in lex.phrases if len(p) > 1)
    lex.words = tuple(sorted({w for phrase in lex.phrases for w in phrase if w.isalpha()}))
    lex.verb_words = frozenset(w.split()[0] for words in lex.action_words.values() for w in words)
    _add_joined_verbs(lex)
    lex.vp_takers = frozenset(k for table in (lex.entries, lex.later) for k, tokens in table.items()
                              if any(str(t.categ()).endswith("/(S\\NP))") for t in tokens))
    closed = data.get("closed_class", {})
    lex.closed_class = frozenset(w for words in closed.values() for w in words)
    lex.standalone = frozenset(closed.get("adverbs", ()))
    # a typo is matched to the words of the grammar's own classes, not to the adverbs ("spon" is no "soon")
    typed = frozenset(w for kind, words in closed.items() if kind != "adverbs" for w in words)
    lex.function_words = tuple(sorted(w for w in typed | set(lex.settings.politeness) if w.isalpha()))
    adjuncts = data.get("adjuncts", {})
    lex.adjunct_openers = tuple(tuple(o.split()) for o in (*adjuncts.get("openers", ()), *adjuncts.get("time_openers", ())))
    lex.particles = frozenset(adjuncts.get("particles", ()))
    lex.confusables = {k.lower(): tuple(v.lower().split()) for k, v in sorted(data.get("confusables", {}).items())}
    lex.sound_alikes = {k.lower(): tuple(v.lower().split()) for k, v in sorted(data.get("sound_alikes", {}).items())}
    _add_apostrophes_left_out(lex)
    measures = data.get("measures", {})
    lex.measure_words = (tuple(sorted((tuple(w.split()) for w in measures.get("before", ())), key=len, reverse=True)),
                         tuple(sorted((tuple(w.split()) for w in measures.get("numbers", ())), key=len, reverse=True)),
                         frozenset(measures.get("units", ())))
    lex.instrument_prefixes = tuple(tuple(o.split()) for o in adjuncts.get("instrument_prefixes", ()))
    return lex


def _add_apostrophes_left_out(lex: Lexicon) -> None:
    """Every contraction typed without its apostrophe ("dont", "thats", "wont", "shed"): read as
    the contraction when the letters are no English word, like the contraction itself; when they
    are one the lexicon does not know ("wont", "cant", "shed", "ill"), a homograph, taken for the
    contraction only in a reading of an utterance that does not parse as said ([confusables])."""
    for contraction, expansion in list(lex.contractions.items()):
        joined = contraction.replace("'", "")
        if "'" in contraction:
            lex.contraction_letters.setdefault(joined, expansion)
        if "'" not in contraction or joined in lex.contractions or joined in lex.confusables or lex.knows(joined) \
                or lex.is_function_word(joined):
            continue
        if dictionary.is_english(joined):
            lex.confusables[joined] = expansion
        else:
            lex.contractions[joined] = expansion


def _add_joined_verbs(lex: Lexicon) -> None:
    """A two-word verb written as one ("pickup", "putdown"): read as its two words, like a
    contraction, unless the lexicon knows the joined word."""
    for phrases in lex.action_words.values():
        for phrase in phrases:
            parts = tuple(phrase.split())
            joined = "".join(parts)
            if len(parts) == 2 and joined.isalpha() and not lex.knows(joined) and joined not in lex.contractions:
                lex.contractions[joined] = parts


def _add_shapes(lex: Lexicon, shapes: dict) -> None:
    """Shape words, each a modifier ("the square block") and a predicate ("the block is square"),
    grounded in the dimensions by their shape's class (engine/nlu/shapes.py)."""
    for shape, words in sorted(shapes.items()):
        for word in words:
            prop = "_".join(word.split())  # "cube shaped": cube_shaped(x), said back as it was said
            lex.shapes[prop] = shape
            lex.adjectives |= {prop}
            lex.add(word, "N/N", f"\\N x.(N(x) & {prop}(x))")
            lex.add(word, "Pred", f"\\x.hasProperty(x,{prop})", tier=1)
            lex.add(word, "NP/N", _bare_np(prop), tier=1)


def _add_sizes(lex: Lexicon, sizes: dict) -> None:
    """Size words with their comparatives and superlatives (lemminflect's), each a modifier
    ("the bigger cup"), a noun ("the biggest") and a predicate ("the cup is big")."""
    for word, spec in sorted(sizes.items()):
        forms = [(word, "positive")] + [(f, "comparative") for f in morphology.comparative(word)]
        forms += [(f, "superlative") for f in morphology.superlative(word)]
        for form, degree in forms:
            lex.sizes[form] = (spec["measure"], bool(spec["more"]), degree)
            lex.add(form, "N/N", f"\\N x.(N(x) & {form}(x))")
            lex.add(form, "N", f"\\x.{form}(x)")
            lex.add(form, "Pred", f"\\x.hasProperty(x,{form})", tier=1)
            lex.add(form, "NP/N", _bare_np(form), tier=1)
            if spec["measure"] == "distance" and degree != "positive":  # "the block closer to me" (reference family)
                lex.add(form, "N\\N", f"\\N x.(N(x) & {form}(x))", tier=1)
            if degree != "positive":  # "the biggest of the blocks", "the larger of the two cups": the most of them
                lex.add(f"{form} of", "N/NP", f"\\Q x.({form}(x) & Q(\\y.part(among,x,y)))", tier=1)
            if degree == "comparative":  # "taller than the cup": than(taller,x,Y), a modifier too (reference family)
                lex.add(f"{form} than", "Pred/NP", f"\\Q x.Q(\\y.than({form},x,y))", tier=1)
            if degree == "comparative" and form == morphology.comparative(word)[0]:  # "the more narrow cup": narrower
                lex.add(f"more {word}", "N/N", f"\\N x.(N(x) & {form}(x))", tier=1)
                lex.add(f"more {word}", "Pred", f"\\x.hasProperty(x,{form})", tier=1)
                lex.add(f"more {word} than", "Pred/NP", f"\\Q x.Q(\\y.than({form},x,y))", tier=1)
            if degree == "superlative":
                _add_superlative_phrases(lex, word, form, spec["measure"] == "distance",
                                         first=form == morphology.superlative(word)[0])


def _add_superlative_phrases(lex: Lexicon, word: str, form: str, distance: bool, first: bool) -> None:
    """A superlative as people build it before a noun: "the most distant block" (most + the plain
    word: `first`, once per word), "the furthest most block", "the very biggest cup"; and the one
    after the most: "the next to farthest block", "the second to smallest cup" (rank 2, as "the
    second farthest" is). Of a distance, with its direction too: "the furthest away block"."""
    phrases = [f"{form} most", f"very {form}", f"most {form}"]
    if first:
        phrases += [f"most {word}", f"very most {word}"] + ([f"most {word} away"] if distance else [])
    if distance:
        phrases += [f"{form} away", f"{form} out", f"{form} most away"]
    for phrase in phrases:
        lex.add(phrase, "N/N", f"\\N x.(N(x) & {form}(x))", tier=1)
    if distance:  # "the block furthest most from you"
        lex.add(f"{form} most from", "(N\\N)/NP", f"\\Q N x.(N(x) & {form}(x) & Q(\\y.anchor(from,x,y)))", tier=1)
        lex.add(f"{form} most to", "(N\\N)/NP", f"\\Q N x.(N(x) & {form}(x) & Q(\\y.anchor(from,x,y)))", tier=1)
    for before in ("next to", "second to", "next"):
        for phrase in (form, *(p for p in phrases if not p.startswith("very"))):
            lex.add(f"{before} {phrase}", "N/N", f"\\N x.(N(x) & {form}(x) & rank_2(x))", tier=1)


_POSITION_PREPOSITIONS = ("at the", "in the", "on the", "towards the", "near the", "at", "in", "on")


def _add_positions(lex: Lexicon, positions: dict, rows: dict) -> None:
    """Positions in a layout, in the robot's view as "left" is (engine/nlu/positions.py): "the top
    right block", "the block at the top left", "in the bottom right corner", "the top right" and,
    as the answer to "which one?", "top right"; rows: "the block in the first row"."""
    for measure, words in sorted(positions.items()):
        said = f"most({measure},x,self)"
        for word in words:
            for w in (word, f"{word} corner", f"{word} one", f"{word} side", f"{word} end"):
                lex.add(w, "NP", f"\\P.exists x.(({said} & definite(x)) & P(x))", tier=1)  # an answer: "top right"
                lex.add(w, "N", f"\\x.{said}", tier=1)  # "the top right"
            for w in (word, f"{word} corner"):
                lex.add(w, "N/N", f"\\N x.(N(x) & {said})", tier=1)
            for preposition in _POSITION_PREPOSITIONS:
                for w in (word, f"{word} corner", f"{word} side", f"{word} end"):
                    lex.add(f"{preposition} {w}", "N\\N", f"\\N x.(N(x) & {said})", tier=1)
    for which, words in sorted(rows.items()):
        for word in words:
            for w in (word, *(f"{p} {word}" for p in _POSITION_PREPOSITIONS), f"from the {word}"):
                lex.add(w, "N\\N", f"\\N x.(N(x) & row({which},x,self))", tier=1)


def _add_predicates(lex: Lexicon, predicates: dict) -> None:
    """A relation to a thing, as a predicate ("next to the cup"): related(next_to,x,Y)."""
    lex.predicate_words = tuple(sorted({w for words in predicates.values() for w in words}))
    for relation, words in sorted(predicates.items()):
        for w in words:
            lex.add(w, "Pred/NP", f"\\Q x.Q(\\y.related({relation},x,y))", tier=1)
            # said last, its object the thing asked about: "what is the cup on?" (questions family)
            lex.add(w, "Strand", f"\\x.related({relation},x,what)", tier=1)


def _add_noun_modifiers(lex: Lexicon) -> None:
    """Every predicate also modifies a noun, after it ("the spoon beside the cup", "the one in
    your hand"). Predicates, the copula and what takes them are tier 1, tried only when the
    plain entries do not parse: "put the cup on the plate" keeps its placement, and the words a
    command is said in cost no more than they did."""
    pred, pred_np = lex.category("Pred"), lex.category("Pred/NP")
    for key, tokens in sorted(lex.later.items()):
        for t in list(tokens):
            if t.categ() == pred and "holding" in str(t.semantics()):  # "the one in your hand"
                lex.later[key].append(Token(key, lex.category("N\\N"),
                                            Expression.fromstring(f"\\N x.(N(x) & ({t.semantics()})(x))")))
            elif t.categ() == pred_np:
                lex.later[key].append(Token(key, lex.category("(N\\N)/NP"),
                                            Expression.fromstring(f"\\Q N x.(N(x) & ({t.semantics()})(Q)(x))")))





HELD_BY_GRASPING = "graspObject"  # the action whose result a participle before a noun names: "the held cup"


def _add_held_participles(lex: Lexicon, verbs: list[dict]) -> None:
    """'Describe the held object', 'point at the grabbed cup': a participle of a verb of grasping
    before a noun names what the robot holds (the grasp's result), as "the one in your hand" does.
    Tier 1, as the other modifiers."""
    words = sorted({w for verb in verbs if verb["action"] == HELD_BY_GRASPING for w in verb["words"] if " " not in w})
    for participle in sorted({p for w in words for p in morphology.participles(w)}):
        lex.add(participle, "N/N", "\\N x.(N(x) & holding(self,x))", tier=1)


@functools.lru_cache(maxsize=4)
def load(path: str | None = None) -> Lexicon:
    """Load (and cache) the lexicon data file; the default is engine/nlu/lexicon.toml. The built
    lexicon is kept in the build cache (engine/nlu/build_cache.py) under a key of the file, the
    code that builds it and the libraries it is built with, so a cold start reads it instead of
    parsing some 2,500 categories and semantics again (seconds on a loaded machine)."""
    source = Path(path or DEFAULT_PATH)
    lexicon = build_cache.cached("lexicon", _build_key(source), lambda: _build(source))
    dictionary.load()  # the lemma tables, with the lexicon: never on the first unknown word someone says
    return lexicon


def _build(source: Path) -> Lexicon:
    with open(source, "rb") as f:
        return from_data(tomllib.load(f))


def _build_key(source: Path) -> str:
    from importlib import metadata

    builders = (Path(__file__), Path(morphology.__file__))
    return build_cache.key_of(source, *builders, metadata.version("nltk"), metadata.version("lemminflect"))


def without_verbs(lexicon: Lexicon, taught: frozenset[str]) -> Lexicon:
    """The lexicon with no verb phrase that is, or begins with, one of the `taught` phrases (nor
    their forms): the verbs of actions the person taught under those names, read as the lesson
    read them, as verbs to learn ("stack" and "stack up" with `stack` taught as its own action,
    though the lexicon has them as putObject)."""
    cached = _WITHOUT_CACHE.get((id(lexicon), taught))
    if cached is not None:
        return cached
    phrases = {p for words in lexicon.action_words.values() for p in words
               if any(p == t or p.startswith(t + " ") for t in taught)}
    keys = {"_".join(f.split()) for p in phrases for f in (p, *morphology.verb_forms(p))}
    entries = defaultdict(list, {k: v for k, v in lexicon.entries.items() if k not in keys})
    later = defaultdict(list, {k: v for k, v in lexicon.later.items() if k not in keys})
    kept = {p: k for p, k in lexicon.phrases.items() if k not in keys}
    action_words = {a: [p for p in ws if p not in phrases] for a, ws in lexicon.action_words.items()}
    verb_words = frozenset(p.split()[0] for ws in action_words.values() for p in ws)
    result = dataclasses.replace(lexicon, entries=entries, later=later, phrases=kept, action_words=action_words,
                                 verb_words=verb_words)
    _WITHOUT_CACHE[(id(lexicon), taught)] = result
    return result


_WITHOUT_CACHE: dict[tuple[int, frozenset[str]], Lexicon] = {}
