"""The checks before a session (`engine.cli.preflight`) answer any input with lines or a
`UserError`, never another exception (property tests)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from engine.cli import preflight
from engine.cli.reading import UserError


@settings(max_examples=200, deadline=None)
@given(data=st.binary(max_size=600) | st.text(max_size=600).map(str.encode))
def test_any_script_file_gives_lines_or_a_message(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("scripts") / "s.txt"
    path.write_bytes(data)
    try:
        lines = preflight.check_script(path)
    except UserError as err:
        assert str(path) in str(err)
        return
    assert all(line.kind in ("say", "act") for line in lines)


@settings(max_examples=50, deadline=None)
@given(before=st.integers(0, 3), length=st.integers(preflight.MAX_LINE_CHARS + 1, preflight.MAX_LINE_CHARS + 50))
def test_a_line_over_the_bound_is_refused_with_its_number(tmp_path_factory, before, length):
    path = tmp_path_factory.mktemp("scripts") / "long.txt"
    path.write_text("human: hello\n" * before + "human: " + "a" * (length - 7) + "\n")
    try:
        preflight.check_script(path)
    except UserError as err:
        assert f"line {before + 1}: {length:,} characters" in str(err)
    else:
        raise AssertionError("a line over the bound was accepted")


@settings(max_examples=300, deadline=None)
@given(endpoint=st.text(max_size=40) | st.from_regex(r"\A(tcp|udp|tls|quic|ws)/[a-z0-9.\[\]:]{0,20}\Z"))
def test_any_endpoint_is_parsed_or_refused_in_words(endpoint):
    try:
        proto, host, port = preflight.parse_endpoint(endpoint, "--connect")
    except UserError as err:
        assert str(err).startswith("--connect ")
        return
    assert 0 <= port <= 65535 and proto


@settings(max_examples=200, deadline=None)
@given(number=st.integers(-2, 30), rest=st.text(max_size=80), text=st.text(max_size=200))
def test_an_asl_error_gets_a_column_whatever_the_text(number, rest, text):
    located = preflight.located(f"line {number}: {rest}", text)
    if number >= 0:
        assert located.startswith(f"line {number}, column ")
        assert int(located.split("column ")[1].split(":")[0]) >= 1
