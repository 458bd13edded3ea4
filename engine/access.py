"""Who may speak: the sources allowed per input kind, admission checks, and Zenoh access files.

Two layers, from the wire inwards:

1. Zenoh authentication and access control (`zenoh_files`): each identity (a Zenoh user
   with a password, or a TLS certificate's common name) may publish only on the keys
   `in/<kind>/<source>` of its kinds and its sources, and declare only the liveliness tokens
   `alive/<source>` of its sources; no identity may publish on `out/**` (acks and effects are
   the engine's), and each reads only `out/<source>/**` of its own sources (its acks and the
   effects addressed to it); only the identities given `read_journal` may subscribe to
   `events`. Zenoh enforces this in the engine's own session, so an unauthorised put never
   reaches the engine and nothing addressed to one adapter is sent to another. Each identity's
   own configuration listens nowhere: only the engine's session can reach an adapter.
2. The envelope's `source` cross-checked against the key (a key's source must be the
   envelope's: with layer 1 that binds the identity to its sources) and the kind (`SourcePolicy`):
   a teacher's source may send utterances but not action results, the simulation's the
   reverse, and a payload naming the `engine` source never comes from the bus. Where the
   transport tells the identity that published, it must be one allowed that source.
(Admission, a well-formed input that makes no sense in the current state, is each
subsystem's own rule: see `fold.Subsystem.admit`. An adapter advertising in another's
name is refused by the source policy.)

The access file (TOML, see `config/access.example.toml`) names the session and identities:

    [[identity]]
    name = "teacher"          # the Zenoh user name (or the certificate's common name)
    password = "..."          # or password_file = "..."
    sources = ["teacher"]     # envelope sources this identity may use
    kinds = ["utterance", "tutor_command"]
    read_journal = false      # may it subscribe to teachbus/<session>/events?
"""

from __future__ import annotations

import fnmatch
import json
import os
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

from schemas import inputs, keys

ENGINE_SOURCE = "engine"
TEACHER_KINDS = ("utterance", "tutor_command")
SIM_KINDS = ("action_result", "body_action", "capabilities", "observation_result", "observed", "percepts", "tick")
INTERNAL_KINDS = ("adapter_left", "knowledge")  # made by the engine itself, never taken from the bus


# --- 2. sources per kind -------------------------------------------------------------------
@dataclass(frozen=True)
class SourcePolicy:
    """Which envelope sources may send which kinds, and which identities may use a source.

    `roles` maps a source pattern (fnmatch: "teacher*", "sim") to the kinds it may send.
    `identities` maps an identity to the source patterns it may use; empty: not checked.
    A pattern with a wildcard admits at most `sources_per_pattern` sources, and a source named
    exactly is always admitted: one peer making up sources cannot lock out the named adapters
    (the engine's `max_sources` counts every source, so the quotas keep room for them)."""

    roles: dict[str, tuple[str, ...]]
    identities: dict[str, tuple[str, ...]] = field(default_factory=dict)
    sources_per_pattern: int = 64

    def check(self, kind: str, source: str, identity: str | None = None, record: inputs.Input | None = None,
              known: Mapping[str, object] = {}, waiting: Mapping[str, object] = {}) -> str | None:
        """None when `source` may send `kind` (as `identity`), else the reason it may not.
        `known` and `waiting` hold the sources the engine has taken inputs from."""
        body = record.body if record is not None else None
        if isinstance(body, inputs.Capabilities) and body.adapter != source:
            return f"source {source!r} may not advertise capabilities for adapter {body.adapter!r}"
        if source == ENGINE_SOURCE or kind in INTERNAL_KINDS:
            return f"{kind} inputs from source {source!r} are made by the engine itself, not taken from the bus"
        allowed = [p for p, kinds in sorted(self.roles.items()) if fnmatch.fnmatchcase(source, p) and kind in kinds]
        if not allowed:
            return f"source {source!r} may not send {kind} inputs"
        if source not in known and source not in waiting and source not in self.roles:
            full = self._full_patterns(allowed, known, waiting)
            if len(full) == len(allowed):
                return f"too many sources match {full[0]!r} (at most {self.sources_per_pattern}); {source!r} is not taken"
        if identity is not None and self.identities:
            patterns = self.identities.get(identity)
            if patterns is None:
                return f"identity {identity!r} may not send inputs"
            if not any(fnmatch.fnmatchcase(source, p) for p in patterns):
                return f"identity {identity!r} may not speak as source {source!r}"
        return None


    def _full_patterns(self, patterns: list[str], known: Mapping[str, object], waiting: Mapping[str, object]) -> list[str]:
        """The patterns among `patterns` whose quota of sources is taken."""
        sources = set(known) | set(waiting)
        return [p for p in patterns
                if sum(1 for s in sources if fnmatch.fnmatchcase(s, p)) >= self.sources_per_pattern]


# The served engine's rule without an access file: teachers speak, simulations report. The
# names our own adapters use are given exactly, so they are never crowded out.
DEFAULT_POLICY = SourcePolicy(roles={
    "teacher": TEACHER_KINDS,
    "console": TEACHER_KINDS,
    "sim": SIM_KINDS,
    "teacher*": TEACHER_KINDS,
    "console*": TEACHER_KINDS,
    "tutor*": ("tutor_command",),
    "sim*": SIM_KINDS,
    "robot*": SIM_KINDS,
})


# --- 1. the access file and the Zenoh configurations made from it ----------------------------
@dataclass(frozen=True)
class Identity:
    name: str
    password: str = ""
    sources: tuple[str, ...] = ()
    kinds: tuple[str, ...] = ()
    read_journal: bool = False
    cert_common_name: str = ""


@dataclass(frozen=True)
class Access:
    session: str
    identities: tuple[Identity, ...]
    engine_user: str = "engine"
    engine_password: str = ""
    tls: dict[str, str] = field(default_factory=dict)  # root_ca_certificate, listen_certificate, listen_private_key, ...

    def policy(self) -> SourcePolicy:
        roles: dict[str, tuple[str, ...]] = {}
        for ident in self.identities:
            for source in ident.sources:
                roles[source] = tuple(sorted(set(roles.get(source, ())) | set(ident.kinds)))
        ids = {i.name: i.sources for i in self.identities}
        ids.update({i.cert_common_name: i.sources for i in self.identities if i.cert_common_name})
        return SourcePolicy(roles=roles, identities=ids)


class AccessError(ValueError):
    """The access file is missing something or names something unknown."""


def _password(entry: dict, base: Path, what: str) -> str:
    if "password" in entry:
        return str(entry["password"])
    if "password_file" in entry:
        return (base / entry["password_file"]).read_text().strip()
    if "password_env" in entry:
        value = os.environ.get(entry["password_env"])
        if value is None:
            raise AccessError(f"{what}: the environment variable {entry['password_env']} is not set")
        return value
    return ""


def load(path: Path | str) -> Access:
    """Read an access file (TOML)."""
    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise AccessError(f"cannot read the access file {path}: {err}") from None
    base = path.parent
    idents = []
    for n, entry in enumerate(raw.get("identity", [])):
        if "name" not in entry:
            raise AccessError(f"{path}: identity {n + 1} has no name")
        kinds = tuple(entry.get("kinds", ()))
        unknown = sorted(set(kinds) - set(inputs.INPUT_KINDS))
        if unknown or set(kinds) & set(INTERNAL_KINDS):
            raise AccessError(f"{path}: identity {entry['name']!r} names kinds it cannot be given: {', '.join(unknown or sorted(set(kinds) & set(INTERNAL_KINDS)))}")
        idents.append(Identity(name=entry["name"], password=_password(entry, base, entry["name"]),
                               sources=tuple(entry.get("sources", (entry["name"],))), kinds=kinds,
                               read_journal=bool(entry.get("read_journal", False)),
                               cert_common_name=entry.get("cert_common_name", "")))
    engine = raw.get("engine", {})
    tls = {k: str(base / v) for k, v in raw.get("tls", {}).items()}
    return Access(session=raw.get("session", "default"), identities=tuple(idents),
                  engine_user=engine.get("user", "engine"), engine_password=_password(engine, base, "engine"), tls=tls)


def _rule(rule_id: str, messages: Iterable[str], flows: Iterable[str], key_exprs: Iterable[str]) -> dict:
    return {"id": rule_id, "permission": "allow", "messages": sorted(messages), "flows": sorted(flows),
            "key_exprs": sorted(key_exprs)}


def engine_acl(access: Access) -> dict:
    """The engine session's `access_control` section: default deny, then per identity."""
    s = access.session
    rules = [
        # every identity: watching tokens. Acks and effects are granted per identity below, and
        # only to be read: no identity is given `put` on out/**, so only the engine publishes there
        _rule("adapters-common-in", ["declare_subscriber", "declare_liveliness_subscriber", "liveliness_query"],
              ["ingress"], [keys.alive_key(s, "**")]),
        _rule("adapters-common-out", ["put", "liveliness_token", "declare_liveliness_subscriber", "declare_subscriber"],
              ["egress"], [keys.alive_key(s, "**"), keys.input_key(s, "**")]),
        _rule("knowledge", ["query", "reply", "declare_queryable"], ["ingress", "egress"], [keys.knowledge_key(s)]),
        # reading the journal: subscribing to it and being sent it, never publishing on it
        _rule("journal-subscribe", ["declare_subscriber"], ["ingress"], [keys.events_key(s)]),
        _rule("journal-read", ["put"], ["egress"], [keys.events_key(s)]),
    ]
    subjects = []
    policies = []
    for ident in access.identities:
        sid = f"id-{ident.name}"
        subject = {"id": sid, "usernames": [ident.name]}
        if ident.cert_common_name:
            subject = {"id": sid, "cert_common_names": [ident.cert_common_name]}
        subjects.append(subject)
        granted = ["adapters-common-in", "adapters-common-out", "knowledge"]
        sources = [_key_chunk(source) for source in ident.sources]
        if ident.kinds and sources:  # the only inputs this identity may publish: its kinds, as its sources
            rules.append(_rule(f"{sid}-in", ["put"], ["ingress"],
                               [keys.source_input_key(s, k, source) for k in ident.kinds for source in sources]))
            granted.append(f"{sid}-in")
        if sources:  # the liveliness tokens of the adapters it may be, and no others
            rules.append(_rule(f"{sid}-alive", ["liveliness_token"], ["ingress"],
                               [keys.alive_key(s, source) for source in sources]))
            granted.append(f"{sid}-alive")
            # what the engine addresses to its sources (acks, effects), and nothing addressed to another
            addressed = [keys.out_key(s, source, "**") for source in sources]
            rules.append(_rule(f"{sid}-out-subscribe", ["declare_subscriber"], ["ingress"], addressed))
            rules.append(_rule(f"{sid}-out-read", ["put"], ["egress"], addressed))
            granted += [f"{sid}-out-subscribe", f"{sid}-out-read"]
        if ident.read_journal:
            granted += ["journal-subscribe", "journal-read"]
        policies.append({"id": f"policy-{ident.name}", "subjects": [sid], "rules": granted})
    return {"enabled": True, "default_permission": "deny", "rules": rules, "subjects": subjects, "policies": policies}


def _key_chunk(pattern: str) -> str:
    """A source pattern (fnmatch) as a Zenoh key chunk: `*` within a chunk is `$*`."""
    if any(c in pattern for c in "?[]/#$"):
        raise AccessError(f"the source pattern {pattern!r} may use only '*' as a wildcard")
    return pattern.replace("*", "$*")


def zenoh_files(access: Access, out: Path | str, engine_listen: Iterable[str] = (),
                connect: Iterable[str] = (), only_tls: bool = False) -> dict[str, Path]:
    """Write the engine's Zenoh configuration (credentials dictionary, ACL, TLS) and one
    configuration per identity into `out`; returns {"engine": path, <identity>: path, ...}.
    With `only_tls` no link but TLS is opened (a peer without a certificate cannot connect)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    engine: dict = {"mode": "peer", "transport": {}, "access_control": engine_acl(access)}
    if access.engine_password or any(i.password for i in access.identities):
        dictionary = out / "credentials.txt"
        dictionary.write_text("".join(f"{i.name}:{i.password}\n" for i in access.identities if i.password))
        os.chmod(dictionary, 0o600)
        engine["transport"]["auth"] = {"usrpwd": {"user": access.engine_user, "password": access.engine_password,
                                                  "dictionary_file": str(dictionary)}}
    tls = _tls_section(access.tls, listen=True)
    if tls:
        engine["transport"]["link"] = _link(tls, only_tls)
    if engine_listen:
        engine["listen"] = {"endpoints": list(engine_listen)}
    written = {"engine": out / "engine.json5"}
    _write_private(written["engine"], engine)
    for ident in access.identities:
        # listening nowhere: no peer but the engine (connected to) can reach the adapter, so no
        # one else can hand it acks or effects
        conf: dict = {"mode": "peer", "listen": {"endpoints": []}, "transport": {}}
        if ident.password:
            conf["transport"]["auth"] = {"usrpwd": {"user": ident.name, "password": ident.password}}
        client_tls = _tls_section(access.tls, listen=False, name=ident.name)
        if client_tls:
            conf["transport"]["link"] = _link(client_tls, only_tls)
        if connect:
            conf["connect"] = {"endpoints": list(connect)}
        written[ident.name] = out / f"{ident.name}.json5"
        _write_private(written[ident.name], conf)
    return written


def _link(tls: dict, only_tls: bool) -> dict:
    return {"tls": tls, "protocols": ["tls"]} if only_tls else {"tls": tls}


def _write_private(path: Path, conf: dict) -> None:
    """A configuration holds passwords or the paths of private keys: its user's only (0600)."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(json.dumps(conf, indent=2, sort_keys=True))
    os.chmod(path, 0o600)


def _tls_section(tls: dict[str, str], listen: bool, name: str = "") -> dict:
    """Zenoh's transport/link/tls keys from the access file's [tls] paths (empty: no TLS)."""
    if not tls:
        return {}
    section: dict[str, object] = {}
    if "root_ca_certificate" in tls:
        section["root_ca_certificate"] = tls["root_ca_certificate"]
    if listen:
        for key in ("listen_certificate", "listen_private_key"):
            if key in tls:
                section[key] = tls[key]
        if "connect_certificate" in tls or tls.get("enable_mtls") == "true":
            section["enable_mtls"] = True
    else:
        for key in ("connect_certificate", "connect_private_key"):
            specific = tls.get(f"{name}_{key}")
            if specific or key in tls:
                section[key] = specific or tls[key]
        if "connect_certificate" in section:
            section["enable_mtls"] = True
    return section


def main(argv: list[str] | None = None) -> int:
    """python -m engine.access ACCESS.toml OUT_DIR [--listen EP] [--connect EP]"""
    import argparse

    p = argparse.ArgumentParser(prog="python -m engine.access", description="write Zenoh configurations from an access file")
    p.add_argument("access", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--listen", action="append", default=[])
    p.add_argument("--connect", action="append", default=[])
    args = p.parse_args(argv)
    if args.out.exists() and not args.out.is_dir():
        print(f"teachbus: {args.out} is a file: give the directory to write the Zenoh configurations into", file=sys.stderr)
        return 2
    try:
        written = zenoh_files(load(args.access), args.out, args.listen, args.connect)
    except AccessError as err:
        print(f"teachbus: {err}", file=sys.stderr)
        return 2
    except OSError as err:
        print(f"teachbus: cannot write into {args.out}: {err.strerror or err}", file=sys.stderr)
        return 2
    for name, path in written.items():
        print(f"{name}: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
