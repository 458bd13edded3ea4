"""Which of the robot's size words an English adjective it lacks means (docs/language/descriptions.md
section 6): "the slimmest spoon" is the thinnest, "the huge block" the large one, "a fatter cup" a
thicker one, "the lanky one" the tall one. WordNet's adjective clusters say it: a satellite sense is
similar to one head ("slim" to "thin"), a head is its own ("broad" is "wide"); the first head of the
word's most frequent senses that is a size word is taken, in the degree said (lemminflect's forms).
A word none of whose heads is a size word ("heavy", "shiny") means no size: it is left out as before."""

from __future__ import annotations

import functools

from engine.nlu import dictionary, morphology, wordnet

DEGREES = {"comparative": morphology.comparative, "superlative": morphology.superlative}


@functools.lru_cache(maxsize=1024)
def size_word_meant(word: str, sizes: frozenset[str]) -> str | None:
    """The size word (one of `sizes`, in every degree) that `word` means, in the degree it is said in;
    None when it is no adjective, is a size word already, or WordNet gives it no size word's sense."""
    if word in sizes or dictionary.ADJ not in dictionary.kinds(word) or not wordnet.available():
        return None
    lemma = dictionary.lemma(word, dictionary.ADJ)
    degree = next((d for d, forms in DEGREES.items() if word != lemma and word in forms(lemma)), "positive")
    for head in wordnet.adjective_heads(lemma):
        if head in sizes:
            said = (head,) if degree == "positive" else DEGREES[degree](head)
            return next((f for f in said if f in sizes), None)
    return None
