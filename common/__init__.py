"""What the engine and the adapters both use and neither owns, below both (above `schemas`):
`placing_geometry` (where an object can be set down), `relation_models` (seed 002's spatial relation
models and whether a relation holds under them) and `term_syntax` (a term's text read back)."""
