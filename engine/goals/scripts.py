"""Action scripts: steps that each name their actor, conditions, effects, control elements.

Text form, in the spirit of DIARC's action script language (round-trips exactly):

    action pickUp(?actor,?object)
      args ?actor ?object
      effect did(pickUp(?actor,?object))
      ?actor.findObject(?object)
      ?actor.graspObject(?object)
      ?actor.moveObject(?object,up)
      if touching(?actor,?object)
        ?actor.look(up)
      else
        ?actor.look(down)
      end
      repeat
        ?actor.moveObject(?object,up)
      until moved(?object,up)
    end

`params` is the signature (the order a goal gives its arguments); `args` the order in which
learning met them (the seed's Learning State). Conditions: `pre`, `overall`; `effect`.
"""

from __future__ import annotations

from common.term_syntax import TermSyntaxError, parse_term
from schemas.terms import Predicate, Term
from schemas.scripts import IfElse, Node, RepeatUntil, Script, Step, node_text, steps_seed_form, to_text  # noqa: F401 - the text form's printer


class ScriptSyntaxError(ValueError):
    """Raised when a script's text is not well formed; the message names the line."""


# `if` and `repeat` nest at most this deep: deeper, a script is refused before the parser, the
# printer or the encoder recurses past Python's limit (where that limit falls depends on the
# caller's stack, so live and replay could differ).
MAX_NESTING = 32


# --- parsing -----------------------------------------------------------------------------
def parse_scripts(text: str) -> list[Script]:
    """All scripts in a text (a file may hold several)."""
    lines = [(n + 1, line.strip()) for n, line in enumerate(text.splitlines())]
    lines = [(n, line) for n, line in lines if line and not line.startswith("#")]
    scripts: list[Script] = []
    i = 0
    while i < len(lines):
        script, i = _parse_script(lines, i)
        scripts.append(script)
    return scripts


def parse_script(text: str) -> Script:
    scripts = parse_scripts(text)
    if len(scripts) != 1:
        raise ScriptSyntaxError(f"expected one script, found {len(scripts)}")
    return scripts[0]


def read_script(text: str) -> Script | str:
    """One script's text form as its Script, or why it is none ("line 3: ...", "nested too deeply")."""
    try:
        return parse_script(text)
    except ValueError as err:
        return str(err)
    except RecursionError:
        return "nested too deeply"


def _term(text: str, line: int) -> Term:
    try:
        return parse_term(text)
    except TermSyntaxError as err:
        raise ScriptSyntaxError(f"line {line}: {err}") from None


def _parse_script(lines: list[tuple[int, str]], i: int) -> tuple[Script, int]:
    n, head = lines[i]
    if not head.startswith("action "):
        raise ScriptSyntaxError(f"line {n}: expected 'action name(args)', got {head!r}")
    signature = parse_term(head[len("action "):]) if _ok_term(head[7:]) else None
    if not isinstance(signature, Predicate):
        raise ScriptSyntaxError(f"line {n}: the signature {head[7:]!r} is not name(args)")
    fields: dict[str, list] = {"args": [], "pre": [], "overall": [], "effect": []}
    i += 1
    while i < len(lines):
        n, line = lines[i]
        word, _, rest = line.partition(" ")
        if word == "args":
            fields["args"] = rest.split()
        elif word in ("pre", "overall", "effect"):
            fields[word].append(_term(rest, n))
        else:
            break
        i += 1
    body, i, closer = _parse_nodes(lines, i, ("end",))
    if closer != "end":
        raise ScriptSyntaxError(f"script {signature.name} has no closing 'end'")
    script = Script(
        name=signature.name,
        params=tuple(str(a) for a in signature.args),
        args=tuple(fields["args"]),
        pre=tuple(fields["pre"]),
        overall=tuple(fields["overall"]),
        effects=tuple(fields["effect"]),
        body=tuple(body),
    )
    return script, i + 1


def _ok_term(text: str) -> bool:
    try:
        parse_term(text)
        return True
    except TermSyntaxError:
        return False


def _parse_nodes(lines: list[tuple[int, str]], i: int, closers: tuple[str, ...],
                 depth: int = 0) -> tuple[list[Node], int, str]:
    """Nodes up to one of the closer keywords; returns them, the closer's index and its word."""
    if depth > MAX_NESTING:
        raise ScriptSyntaxError(f"line {lines[i - 1][0]}: 'if' and 'repeat' nest more than {MAX_NESTING} deep")
    nodes: list[Node] = []
    while i < len(lines):
        n, line = lines[i]
        word = line.split(" ", 1)[0]
        if word in closers:
            return nodes, i, word
        if word == "if":
            then, i, closer = _parse_nodes(lines, i + 1, ("else", "end"), depth + 1)
            otherwise: list[Node] = []
            if closer == "else":
                otherwise, i, closer = _parse_nodes(lines, i + 1, ("end",), depth + 1)
            nodes.append(IfElse(_term(line[3:], n), tuple(then), tuple(otherwise)))
            i += 1
        elif word == "repeat":
            body, i, closer = _parse_nodes(lines, i + 1, ("until",), depth + 1)
            if closer != "until":
                raise ScriptSyntaxError(f"line {n}: 'repeat' without 'until'")
            nodes.append(RepeatUntil(tuple(body), _term(lines[i][1][len("until "):], lines[i][0])))
            i += 1
        else:
            nodes.append(_parse_step(line, n))
            i += 1
    return nodes, i, ""


def _parse_step(line: str, n: int) -> Step:
    actor, dot, call = line.partition(".")
    if not dot or not actor:
        raise ScriptSyntaxError(f"line {n}: a step is written actor.name(args), got {line!r}")
    term = parse_term(call) if _ok_term(call) else None
    if not isinstance(term, Predicate):
        raise ScriptSyntaxError(f"line {n}: {call!r} is not name(args)")
    if not _ok_term(actor):
        raise ScriptSyntaxError(f"line {n}: the actor {actor!r} is not a name")
    return Step(actor=parse_term(actor), name=term.name, args=term.args)
