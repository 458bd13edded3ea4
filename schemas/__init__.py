"""Wire and journal types: inputs that arrive, events the engine concludes, logic terms.

Schema evolution (msgspec Structs): a new field gets a default, a field's type never
changes, a tag is never reused. `SCHEMA_VERSION` rises when an input's meaning or an event's
encoding changes; a journal of an earlier version (from 2) is read through `replay.upcast`, which turns
its records into today's types (upcasting, as event-sourcing libraries do).

Version 3 (2026-12-24): the contexts' ANOVA tables and goal scores are typed fields, no longer
JSON text; the network's node names travel in the journal (`network_activated.names`).

Version 4 (2026-12-24): a dialogue command is a `schemas.commands.Command` (a declared name and its
arguments as terms); what references resolved to, a follow-up's command and the task learner's
relations travel as terms and relations, no longer in their text form.

Version 5 (2026-12-24): the goal manager's goals, conditions, observations and facts travel as terms,
its bound steps as `schemas.scripts.Step`, an adapter's observers as predicates.

Version 6 (2026-12-25): a person's claim (`claim_judged.claim`) is a term, a goal's purpose a tele-operation's
or a taught step's (its condition a term) where it was a tag in text, and the task learner's plan a
`schemas.tasks.Plan`, no longer its indented text.

Version 7 (2026-12-25): seed 001's carrying steps (the goal-manager goal a context's step submits:
`context_step_chosen.step`, `context_preempted.step`, `carrying_updated.carrying.step`) are terms, no
longer their text parsed again to submit them and printed again to find their goal id.

Version 8 (2026-12-25): a script step's actor and arguments are terms (`schemas.scripts.Step`), no longer
text parsed again each time a goal runs the step; a condition a step is given (what `tellCan` says back)
travels as its predicate in the goal's frames.

Version 9 (2026-12-25): an adapter's capability advert (`inputs.Capabilities`) carries its primitives'
preconditions and effects and its observers' predicates as terms, no longer their text parsed where the
goal manager used them; `word_judged.command` is the command's term (its words, where a suggestion asked
about words, are `word_judged.reworded`), no longer `str(core)`.

Version 10 (2026-12-25): an observed report (`inputs.Observed`) carries its facts as predicates, no longer
their text parsed by the world's decider each time a report came; a knowledge input (`inputs.Knowledge`)
its scripts as `schemas.scripts.Script`s, read where they came from, no longer their text parsed by the
goal manager's decider.
"""

SCHEMA_VERSION = 10
