"""Built data kept between processes, so that an engine's cold start reads what an earlier process
built (the lexicon's tokens, lemminflect's tables: seconds on a loaded machine) instead of building
it again. A cache file is named by a key of everything its content is made from (the library's
version, the data file's bytes, the builder's source), so a change to any of them builds a new one:
a cache is never stale, only missing. A cache that cannot be read or written is built as if missing.

The directory: $TEACHBUS_CACHE_DIR, else $XDG_CACHE_HOME/teachbus, else ~/.cache/teachbus."""

from __future__ import annotations

import hashlib
import os
import pickle
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from engine.fold import gc_paused

T = TypeVar("T")


def cache_dir() -> Path:
    if os.environ.get("TEACHBUS_CACHE_DIR"):
        return Path(os.environ["TEACHBUS_CACHE_DIR"])
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]) / "teachbus"
    return Path.home() / ".cache" / "teachbus"


def key_of(*parts: str | bytes | Path) -> str:
    """A digest of the parts (a Path stands for its file's bytes)."""
    digest = hashlib.sha256()
    for part in parts:
        data = part.read_bytes() if isinstance(part, Path) else part.encode() if isinstance(part, str) else part
        digest.update(len(data).to_bytes(8, "little"))
        digest.update(data)
    return digest.hexdigest()[:32]


def cached(name: str, key: str, build: Callable[[], T]) -> T:
    """The value built by `build`, read from the cache file of `name` and `key` when there is one."""
    path = cache_dir() / f"{name}-{key}.pickle"
    try:
        with open(path, "rb") as f, gc_paused():  # ~10^5 objects made: a lexicon read in 35 ms, not 290
            return pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError, IndexError, TypeError, ValueError):
        pass
    value = build()
    _write(path, value)
    return value


def _write(path: Path, value: object) -> None:
    """Written whole or not at all (a temporary file renamed): processes started together may
    build the same cache, and none ever reads half of one."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as f:
                pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
            os.replace(temporary, path)
        except BaseException:
            os.unlink(temporary)
            raise
    except OSError:
        pass  # a read-only home: built again next time, nothing lost
