"""The build cache (engine/nlu/build_cache.py): a lexicon read back is the lexicon built, a changed
lexicon file is never served an older build, and a damaged cache file is built again."""

from __future__ import annotations

from pathlib import Path

import pytest

from engine.nlu import build_cache, lexicon, morphology


@pytest.fixture
def cache(tmp_path, monkeypatch) -> Path:
    monkeypatch.setenv("TEACHBUS_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _shape(lex: lexicon.Lexicon) -> tuple:
    tokens = lambda table: sorted((k, [str(t) for t in v]) for k, v in table.items())  # noqa: E731
    return (tokens(lex.entries), tokens(lex.later), sorted(lex.phrases.items()), lex.contractions, lex.sizes,
            lex.words, lex.settings)


def test_a_lexicon_read_from_the_cache_is_the_one_built(cache):
    source = lexicon.DEFAULT_PATH
    key = lexicon._build_key(source)
    built = build_cache.cached("lexicon", key, lambda: lexicon._build(source))
    assert list(cache.glob("lexicon-*.pickle"))
    read = build_cache.cached("lexicon", key, lambda: pytest.fail("built again though cached"))
    assert _shape(read) == _shape(built)
    assert [str(t.categ()) for t in read.entries["pick_up"]] == [str(t.categ()) for t in built.entries["pick_up"]]


def test_a_changed_lexicon_file_is_built_again(cache, tmp_path):
    original = tmp_path / "lexicon.toml"
    original.write_bytes(lexicon.DEFAULT_PATH.read_bytes())
    assert not lexicon.load(str(original)).knows("zorbify")
    changed = tmp_path / "changed" / "lexicon.toml"
    changed.parent.mkdir()
    text = lexicon.DEFAULT_PATH.read_text()
    changed.write_text(text.replace('[nouns]\nwords = [', '[nouns]\nwords = ["zorbify", ', 1))
    assert '"zorbify"' in changed.read_text(), "the test's edit of the lexicon did not apply"
    assert lexicon._build_key(changed) != lexicon._build_key(original)
    assert lexicon.load(str(changed)).knows("zorbify")
    assert len(list(cache.glob("lexicon-*.pickle"))) == 2


def test_a_damaged_cache_file_is_built_again(cache):
    key = "k" * 32
    cache.mkdir(parents=True)
    (cache / f"numbers-{key}.pickle").write_bytes(b"\x80\x05not a pickle")
    assert build_cache.cached("numbers", key, lambda: [1, 2, 3]) == [1, 2, 3]
    assert build_cache.cached("numbers", key, lambda: pytest.fail("built again though cached")) == [1, 2, 3]


def test_an_unwritable_cache_dir_still_builds(tmp_path, monkeypatch):
    blocker = tmp_path / "a file"
    blocker.write_text("")
    monkeypatch.setenv("TEACHBUS_CACHE_DIR", str(blocker / "cache"))
    assert build_cache.cached("numbers", "k" * 32, lambda: (4, 5)) == (4, 5)


def test_lemminflect_tables_are_keyed_by_the_library_and_its_files():
    import lemminflect

    key = morphology._tables_key(lemminflect)
    assert key == morphology._tables_key(lemminflect)
    assert morphology.plurals("knife") == ("knives",)
    assert morphology.lemminflect_module().getAllLemmas("threw")["VERB"] == ("throw",)
