"""Wire and journal types: inputs that arrive, events the engine concludes, logic terms.

Schema evolution (msgspec Structs): a new field gets a default, a field's type never
changes, a tag is never reused. `SCHEMA_VERSION` rises when an input's meaning or an event's
encoding changes; a journal of the version before is read through `replay.upcast`, which turns
its records into today's types (upcasting, as event-sourcing libraries do).

Version 3 (2026-12-24): the contexts' ANOVA tables and goal scores are typed fields, no longer
JSON text; the network's node names travel in the journal (`network_activated.names`).
"""

SCHEMA_VERSION = 3
