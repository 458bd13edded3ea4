"""A journal's `lexicon_version` follows the lexicon's content: a lexicon changed while the process
runs (a person editing it between sessions) is named by its new version, not an earlier one."""

from engine.cli.explain import lexicon_version


def test_a_changed_lexicon_is_named_by_its_new_version(tmp_path):
    lexicon = tmp_path / "lexicon.toml"
    lexicon.write_text('[settings]\nversion = "3"\n')
    first = lexicon_version(lexicon)
    lexicon.write_text('[settings]\nversion = "4"\n')
    second = lexicon_version(lexicon)
    assert first.startswith("3 (sha256:") and second.startswith("4 (sha256:")
    assert first.split("(")[1] != second.split("(")[1]
    lexicon.write_text('[settings]\nversion = "3"\n')
    assert lexicon_version(lexicon) == first


def test_a_lexicon_that_is_no_toml_is_named_by_its_hash_alone(tmp_path):
    lexicon = tmp_path / "lexicon.toml"
    lexicon.write_text("[settings\nversion = ")
    assert lexicon_version(lexicon).startswith("sha256:")
    assert lexicon_version(tmp_path / "missing.toml") == ""
