"""What the engine and the adapters both use and neither owns, below both (above `schemas`):
`placing_geometry` (where an object can be set down) and `term_syntax` (a term's text read back)."""
