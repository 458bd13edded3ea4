"""How a person teaches, asks for and offers an object, drawn from the utterance corpus: the
parser's table (tests/nlu/utterances.toml, by the meaning each line is parsed to) and the reply
corpus (tests/nlu/corpus.toml, the cases its "hand over, taught" group expects understood).

Each phrasing is a template with `{what}` for the object ("Hand me {what}.") and, for teaching,
`{verb}` for the verb phrase ("I will teach you how to {verb} {what}."). The lists are sorted, so
a seeded choice from them gives the same session in any process. Read-only use of the corpus:
the generator (`adapters.sim.generate`) draws its sessions' wording from here.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from functools import cache
from pathlib import Path

NLU_TESTS = Path(__file__).resolve().parents[2] / "tests" / "nlu"
UTTERANCES, CORPUS = NLU_TESTS / "utterances.toml", NLU_TESTS / "corpus.toml"
HANDOVER_GROUP = "hand over, taught"

_OBJECT = re.compile(r"∧ (\w+)\(X\) ∧ definite\(X\)")
_TAUGHT = re.compile(r"^(?P<head>.*\bhow (?:to|you) )(?P<verb>.+?) \{what\}(?P<tail>[.!]?)$")
_ASKED_WITH_VERB = re.compile(r"^(?P<verb>(?:pass|hand|give|bring|fetch) me) \{what\}[.!?]?$", re.IGNORECASE)


@dataclass(frozen=True)
class Phrasings:
    teach: tuple[str, ...]  # "I will teach you how to {verb} {what}."
    end: tuple[str, ...]  # "That is how you {verb} {what}."
    ask: tuple[str, ...]  # "Hand me {what}."
    offer: tuple[str, ...]  # "I will pass you {what}."
    verbs: tuple[str, ...]  # "pass me", "hand me", ...: what the robot is taught to do


@cache
def load() -> Phrasings:
    """The phrasings of the corpus as it is on disk; a clear error when the corpus is missing."""
    for path in (UTTERANCES, CORPUS):
        if not path.is_file():
            raise FileNotFoundError(f"the utterance corpus {path} is missing: the generator draws its phrasings from it")
    lines = _parsed_lines()
    understood = _understood_cases()
    teach = _teaching_templates([text for text, meaning in lines if "startActionLearning(" in meaning]
                                + [text for text in understood if " teach you how to " in text])
    end = _teaching_templates([text for text, meaning in lines if "endActionLearning(" in meaning]
                              + [text for text in understood if re.match(r"That(?: is|'s) how you ", text)])
    ask = sorted({_template(text, kind) for text, meaning in lines for kind in _kinds(meaning)
                  if meaning.startswith("INSTRUCT(human,self,pass(self,human,X)")} | set(_handover_asks()))
    offer = sorted({_template(text, kind) for text, meaning in lines for kind in _kinds(meaning)
                    if "will(pass(human,self,X))" in meaning})
    verbs = sorted({m["verb"].lower() for a in ask if (m := _ASKED_WITH_VERB.match(a))})  # "Hand me {what}." -> "hand me"
    return Phrasings(tuple(teach), tuple(end), tuple(a for a in ask if "{what}" in a),
                     tuple(o for o in offer if "{what}" in o), tuple(verbs))


def _parsed_lines() -> list[tuple[str, str]]:
    """(text, meaning) of the human's lines in the parser's table."""
    table = tomllib.loads(UTTERANCES.read_text())
    return [(u["text"], u["semantics"]) for u in table.get("utterance", ())
            if u.get("speaker", "human") == "human" and "semantics" in u]


def _understood_cases(group: str | None = None) -> list[str]:
    """The texts the reply corpus expects understood (in one group, or in any)."""
    corpus = tomllib.loads(CORPUS.read_text())
    return [case[0] for g in corpus.get("group", ()) if group is None or g.get("name") == group
            for case in g.get("cases", ()) if len(case) > 1 and case[1] == "understood"]


def _handover_asks() -> list[str]:
    """The requests the reply corpus expects understood once `pass` is taught (said about the cup)."""
    return [_template(text, "cup") for text in _understood_cases(HANDOVER_GROUP)]


def _kinds(meaning: str) -> list[str]:
    return _OBJECT.findall(meaning)[:1]


def _template(text: str, kind: str) -> str:
    """The text with its object ("the knife") as `{what}`; unchanged when it does not name it."""
    return re.sub(rf"\bthe {re.escape(kind)}\b", "{what}", text, count=1, flags=re.IGNORECASE)


def _teaching_templates(texts) -> list[str]:
    """'I will teach you how to pick up the knife.' -> 'I will teach you how to {verb} {what}.'"""
    out = set()
    for text in texts:
        for kind in re.findall(r"\bthe (\w+)\b", text)[-1:]:
            m = _TAUGHT.match(_template(text, kind))
            if m:
                out.add(m["head"] + "{verb} {what}" + m["tail"])
    return sorted(out)
