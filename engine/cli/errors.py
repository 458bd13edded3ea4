"""The one place that turns the errors a user can cause into a `teachbus: <message>` line.

`describe` knows the error types by name and module, so that nothing heavy is imported just to
recognise one; an error it does not know is a bug and keeps its traceback (`main.main`)."""

from __future__ import annotations

import errno

# (module, class name): how its message reads. `{}` is the error's own text.
_KNOWN: dict[tuple[str, str], str] = {
    ("engine.cli.reading", "UserError"): "{}",
    ("engine.app", "SettingsUnreadable"): "{}",
    ("replay.reader", "JournalVersionMismatch"): "{}",
    ("replay.reader", "JournalNotFound"): "{}",
    ("replay.reader", "JournalDamaged"): "{}",
    ("adapters.session_script", "ScriptError"): "the session script: {}",
    ("engine.goals.scripts", "ScriptSyntaxError"): "the action scripts: {}",
    ("adapters.sim.scene", "SceneError"): "{}",
    ("engine.access", "AccessError"): "{}",
    ("engine.session_keys", "SessionKeysError"): "{}",
    ("engine.cli.session", "EngineDidNotStart"): "{}",
}


def describe(err: BaseException) -> str | None:
    """The line for `err`, or None when it is not one a user causes."""
    for cls in type(err).__mro__:
        template = _KNOWN.get((cls.__module__, cls.__name__))
        if template is not None:
            return template.format(err)
    if isinstance(err, OSError):
        return _os_error(err)
    return None


def _os_error(err: OSError) -> str:
    where = f" {err.filename}" if err.filename else ""
    if err.errno == errno.ENOSPC:
        return (f"the disk is full (writing{where or ' the journal'}); what was journaled before is kept: "
                "free some space and continue with --resume")
    if err.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        return f"no permission to write{where}: choose another --log directory"
    if err.errno == errno.EADDRINUSE:
        return f"the port is in use{where}: choose another port, or stop what listens there"
    if err.filename:
        return f"cannot use {err.filename}: {err.strerror or err}"
    return str(err.strerror or err)
