"""The session's own keys: without an access file, the parts of a session still know each other.

The engine makes, when a session first starts on this machine, a certificate authority of its
own, a certificate for itself and one for each identity an adapter of the command line may take
(`IDENTITIES`), and the Zenoh configurations that use them: mutual TLS, so the engine checks each
adapter's certificate and each adapter the engine's, and the access rules of `engine.access` for
these identities (by the certificate's common name). All of it is written into a directory only
its user may read (0700, its files 0600), as Jupyter keeps its tokens:

    $TEACHBUS_RUNTIME_DIR/<session>/            (else $XDG_RUNTIME_DIR/teachbus/<session>/,
                                                 else ~/.local/share/teachbus/runtime/<session>/)
        ca.pem, ca-key.pem                      the session's authority (its key stays here: it
                                                 signs the engine's certificate again for a new host)
        engine.pem, engine-key.pem, engine.json5
        <identity>.pem, <identity>-key.pem, <identity>.json5

A process of another user reads none of it, so it can neither connect to the engine (the TLS
handshake wants a certificate of the session's authority) nor pose as the engine (an adapter
takes only a server certificate of that authority, for the name it connects to). `teachbus sim`
and any adapter started apart find the directory by the session's name; `teachbus run` keeps its
own in a fresh temporary directory, removed at its end. An engine started again on the same
session name (`--resume` after a crash) takes the keys it finds, so the adapters still running
reach it again; deleting the directory makes new ones.

`cryptography` makes the keys (EC P-256) and certificates: the well-kept library for X.509,
without shelling out to `openssl`.
"""

from __future__ import annotations

import datetime
import ipaddress
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

from engine import access

RUNTIME_ENV = "TEACHBUS_RUNTIME_DIR"
ENGINE = "engine"
VALID_DAYS = 30
RENEW_BEFORE = datetime.timedelta(days=1)  # keys this close to expiring are made anew
LOOPBACK_NAMES = ("localhost", "127.0.0.1", "::1")
TEACHER_SOURCES = ("teacher*", "console*", "tutor*")
SIM_SOURCES = ("sim*", "robot*")

# The identities an adapter of the command line takes (each a certificate's common name):
# the simulation alone, a teacher alone, the simulation with its script (one Zenoh session
# speaks for both: `teachbus run`, `teachbus sim --script`; it also reads the journal, for
# `run --foxglove`), and an observer that only reads the journal.
IDENTITIES = (
    access.Identity("sim", sources=SIM_SOURCES, kinds=access.SIM_KINDS, cert_common_name="sim"),
    access.Identity("teacher", sources=TEACHER_SOURCES, kinds=access.TEACHER_KINDS, cert_common_name="teacher"),
    access.Identity("script", sources=SIM_SOURCES + TEACHER_SOURCES, kinds=access.SIM_KINDS + access.TEACHER_KINDS,
                    read_journal=True, cert_common_name="script"),
    access.Identity("observer", read_journal=True, cert_common_name="observer"),
)


class SessionKeysError(RuntimeError):
    """The session's directory cannot be used: not ours, readable by others, or missing."""


def runtime_root() -> Path:
    """Where sessions keep their keys (see the module's docstring)."""
    if os.environ.get(RUNTIME_ENV):
        return Path(os.environ[RUNTIME_ENV])
    if os.environ.get("XDG_RUNTIME_DIR"):
        return Path(os.environ["XDG_RUNTIME_DIR"]) / "teachbus"
    return Path.home() / ".local" / "share" / "teachbus" / "runtime"


@dataclass(frozen=True)
class SessionKeys:
    """A session's directory of keys and the Zenoh configurations made from them."""

    session: str
    directory: Path

    def config(self, identity: str) -> Path:
        """The Zenoh configuration of `identity` (or of the engine: "engine")."""
        return self.directory / f"{identity}.json5"

    def access(self) -> access.Access:
        """The session as an access file would give it: its identities, their TLS files."""
        d = self.directory
        tls = {"root_ca_certificate": str(d / "ca.pem"), "listen_certificate": str(d / "engine.pem"),
               "listen_private_key": str(d / "engine-key.pem"), "enable_mtls": "true"}
        for ident in IDENTITIES:
            tls[f"{ident.name}_connect_certificate"] = str(d / f"{ident.name}.pem")
            tls[f"{ident.name}_connect_private_key"] = str(d / f"{ident.name}-key.pem")
        return access.Access(session=self.session, identities=IDENTITIES, tls=tls)


def _check_private(path: Path) -> None:
    """`path` must be a directory of this user that no one else may enter (as ssh asks of ~/.ssh)."""
    info = path.lstat()
    if not path.is_dir() or path.is_symlink():
        raise SessionKeysError(f"{path} is not a directory")
    if info.st_uid != os.getuid():
        raise SessionKeysError(f"{path} belongs to another user (uid {info.st_uid}): its keys cannot be trusted")
    if info.st_mode & 0o077:
        raise SessionKeysError(f"{path} may be read by others (mode {info.st_mode & 0o777:o}): "
                               f"`chmod 700 {path}`, or remove it to have new keys made")


def _private_root(root: Path) -> Path:
    root.mkdir(mode=0o700, parents=True, exist_ok=True)
    _check_private(root)
    return root


def find(session: str, root: Path | None = None) -> SessionKeys | None:
    """The keys of `session` if an engine made them on this machine (checked private), else None."""
    directory = (root or runtime_root()) / session
    if not (directory / "ca.pem").exists():
        return None
    _check_private(directory)
    keys = SessionKeys(session, directory)
    if str(directory / "ca.pem") not in keys.config(ENGINE).read_text():  # copied from elsewhere (another host)
        access.zenoh_files(keys.access(), directory, only_tls=True)  # the configurations name the files here
    return keys


def ensure(session: str, hosts: Iterable[str] = (), root: Path | None = None) -> SessionKeys:
    """The keys of `session`, made when there are none (or they expire within a day), with the
    engine's certificate valid for `hosts` besides the loopback names."""
    root = _private_root(root or runtime_root())
    names = tuple(sorted(set(LOOPBACK_NAMES) | {h for h in hosts if h and h not in ("0.0.0.0", "::")}))
    keys = find(session, root)
    if keys is None or _expiring(keys.directory / "ca.pem") or _expiring(keys.directory / "engine.pem"):
        return _make(session, root, names)
    if not set(names) <= _server_names(keys.directory / "engine.pem"):
        _write_engine_certificate(keys.directory, names)
    return keys


def _make(session: str, root: Path, names: tuple[str, ...]) -> SessionKeys:
    """New keys, written beside the final directory and moved into place at once, so that an
    adapter never reads half of them and two engines starting together keep one set."""
    from cryptography.hazmat.primitives.asymmetric import ec

    staging = Path(tempfile.mkdtemp(prefix=f".{session}-", dir=root))  # mode 0700
    try:
        ca_key = ec.generate_private_key(ec.SECP256R1())
        _write_key(staging / "ca-key.pem", ca_key)
        _write(staging / "ca.pem", _certificate(f"teachbus session {session}", ca_key, ca_key, authority=True))
        _write_engine_certificate(staging, names)
        ca_name = _subject_of(staging / "ca.pem")
        for ident in IDENTITIES:
            key = ec.generate_private_key(ec.SECP256R1())
            _write_key(staging / f"{ident.name}-key.pem", key)
            _write(staging / f"{ident.name}.pem", _certificate(ident.cert_common_name, key, ca_key, client=True, issuer=ca_name))
        keys = SessionKeys(session, root / session)
        # the configurations name the files where they will be once moved into place
        access.zenoh_files(keys.access(), staging, only_tls=True)
        if keys.directory.exists():  # expiring, or half made: replaced whole
            shutil.rmtree(keys.directory)
        try:
            os.rename(staging, keys.directory)
        except OSError:  # another engine made them first: its keys are as good
            if find(session, root) is None:
                raise
        return keys
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _write_engine_certificate(directory: Path, names: tuple[str, ...]) -> None:
    from cryptography.hazmat.primitives import serialization
    from cryptography.hazmat.primitives.asymmetric import ec

    ca_key = serialization.load_pem_private_key((directory / "ca-key.pem").read_bytes(), password=None)
    key = ec.generate_private_key(ec.SECP256R1())
    ca_name = _subject_of(directory / "ca.pem")
    _write_key(directory / "engine-key.pem", key)
    _write(directory / "engine.pem", _certificate(ENGINE, key, ca_key, server_names=names, issuer=ca_name))


def _certificate(common_name: str, key, ca_key, authority: bool = False, client: bool = False,
                 server_names: tuple[str, ...] = (), issuer=None) -> bytes:
    """A PEM certificate of `key` signed by `ca_key`: the authority itself, an adapter's (client
    authentication only, so it can never serve as the engine) or the engine's (for `server_names`)."""
    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID

    now = datetime.datetime.now(datetime.timezone.utc)
    subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, common_name)])
    builder = (x509.CertificateBuilder().subject_name(subject).issuer_name(issuer or subject)
               .public_key(key.public_key()).serial_number(x509.random_serial_number())
               .not_valid_before(now - datetime.timedelta(minutes=5))
               .not_valid_after(now + datetime.timedelta(days=VALID_DAYS))
               .add_extension(x509.BasicConstraints(ca=authority, path_length=0 if authority else None), critical=True))
    usage = dict(digital_signature=True, content_commitment=False, key_encipherment=False, data_encipherment=False,
                 key_agreement=False, key_cert_sign=authority, crl_sign=authority, encipher_only=False, decipher_only=False)
    builder = builder.add_extension(x509.KeyUsage(**usage), critical=True)
    if not authority:
        purpose = ExtendedKeyUsageOID.CLIENT_AUTH if client else ExtendedKeyUsageOID.SERVER_AUTH
        builder = builder.add_extension(x509.ExtendedKeyUsage([purpose]), critical=False)
    if server_names:
        builder = builder.add_extension(x509.SubjectAlternativeName([_general_name(n) for n in server_names]), critical=False)
    return builder.sign(ca_key, hashes.SHA256()).public_bytes(serialization.Encoding.PEM)


def _general_name(name: str):
    from cryptography import x509

    try:
        return x509.IPAddress(ipaddress.ip_address(name))
    except ValueError:
        return x509.DNSName(name)


def _load(path: Path):
    from cryptography import x509

    return x509.load_pem_x509_certificate(path.read_bytes())


def _subject_of(path: Path):
    return _load(path).subject


def _expiring(path: Path) -> bool:
    try:
        ends = _load(path).not_valid_after_utc
    except (OSError, ValueError):
        return True
    return ends - datetime.datetime.now(datetime.timezone.utc) < RENEW_BEFORE


def _server_names(path: Path) -> set[str]:
    from cryptography import x509

    try:
        names = _load(path).extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    except (OSError, ValueError, x509.ExtensionNotFound):
        return set()
    return {str(n.value) for n in names}


def _write_key(path: Path, key) -> None:
    from cryptography.hazmat.primitives import serialization

    _write(path, key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                   serialization.NoEncryption()))


def _write(path: Path, data: bytes) -> None:
    """Written readable by this user only from the first byte on, and put in place whole."""
    part = path.with_name(path.name + ".part")
    fd = os.open(part, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    os.replace(part, path)


def over_tls(endpoints: Iterable[str]) -> tuple[str, ...]:
    """`tcp/` endpoints as `tls/` at the same address: the session's keys are used over TLS."""
    return tuple("tls/" + e[4:] if e.lower().startswith("tcp/") else e for e in endpoints)


def hosts_of(endpoints: Iterable[str]) -> tuple[str, ...]:
    """The hosts named by endpoints such as tls/10.0.0.1:7447, for the engine's certificate."""
    hosts = []
    for endpoint in endpoints:
        address = endpoint.split("/", 1)[-1].split("#", 1)[0]
        host = address.rsplit(":", 1)[0] if ":" in address else address
        hosts.append(host.strip("[]"))
    return tuple(hosts)
