"""Natural-language understanding: CCG parsing to semantics, and GH-POWER reference resolution.

Parsing (``parse``) uses NLTK's CCG chart with lambda semantics, driven by the data file
``lexicon.toml``. Verbs map to action names at parse time through the lexicon's synonyms
(grab/grasp -> graspObject), so the pre-resolution form already carries the action name:

    "grab the knife" (Sam)  ->  INSTRUCT(Sam,self,graspObject(self,X) ∧ knife(X) ∧ definite(X))
    after resolve()         ->  INSTRUCT(Sam,self,graspObject(self,object_0))

Canonical form: ``ACT(speaker, self, core ∧ reference conjuncts)`` with ACT one of
INSTRUCT (imperatives and dialogue commands), STATEMENT (the speaker's own actions:
will(...), beginAction(...)) and REPLY (an answer to a question; its core is the bare
variable). Reference conjuncts are unary: the referent's properties and one givenness
marker (inFocus, activated, familiar, definite, indefinite). I/me are the speaker's id and
you is ``self`` directly. An unknown word is tried with the verb frames of the lexicon
(and as a noun); the reading that spans the utterance names it a verb.
"""

from engine.nlu.parser import ParseResult, parse, parse_with
from engine.nlu.references import (
    ReferenceState,
    Resolution,
    add_agent,
    advertise_vision,
    answer,
    bind,
    observe_agents,
    observe_deeds,
    observe_objects,
    resolve,
    settle,
)

__all__ = [
    "ParseResult",
    "ReferenceState",
    "Resolution",
    "add_agent",
    "advertise_vision",
    "answer",
    "bind",
    "observe_agents",
    "observe_deeds",
    "observe_objects",
    "parse",
    "parse_with",
    "resolve",
    "settle",
]
