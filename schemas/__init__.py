"""Wire and journal types: inputs that arrive, events the engine concludes, logic terms.

Schema evolution (msgspec Structs): a new field gets a default, a field's type never
changes, a tag is never reused. `SCHEMA_VERSION` rises when an input's meaning changes.
"""

SCHEMA_VERSION = 2
