"""Generated bad payloads for the fuzz tests: every way an input can be wrong.

`generate(rng, n)` yields (key, payload, expectation) with expectation "rejected" (an
`InputRejected` naming the reason must answer it) or "replied" (a well-formed utterance about
an object nobody knows: the robot must answer it in words).
"""

from __future__ import annotations

import json
import random

from schemas import SCHEMA_VERSION, inputs, keys

SESSION = "default"
KINDS = list(inputs.INPUT_KINDS)
WEIRD_KEYS = ["in/zap", "in/utterance/extra", "in/", "in/Utterance", "in/tick/**", "in/percepts/x/y"]
SCRIPTS = ["把刀递给我", "اعطني السكين", "Дай мне нож", "ナイフを渡して", "🔪➡️🙋", "चाकू दो", "Δώσε μου το μαχαίρι",
           "\u202eevil bidi\u202c", "zero\u200bwidth", "tab\tand\nnewline"]
UNKNOWN_OBJECTS = ["zorblax", "obj_99999", "the_thing", "flux-capacitor", "x" * 100]


def key(kind: str) -> str:
    return keys.input_key(SESSION, kind.removeprefix("in/"))


def envelope(source, input_id, body, **extra) -> dict:
    out = {"source": source, "input_id": input_id, "body": body, "time_ns": 0, "v": SCHEMA_VERSION}
    out.update(extra)
    return out


def _json(value) -> bytes:
    return json.dumps(value, ensure_ascii=False, allow_nan=True).encode()


def _random_json(rng: random.Random, depth: int = 0):
    pick = rng.randrange(8 if depth < 4 else 5)
    if pick == 0:
        return rng.randint(-2**70, 2**70)
    if pick == 1:
        return rng.random() * 10 ** rng.randint(-5, 300)
    if pick == 2:
        return "".join(chr(rng.randint(32, 0x2FFF)) for _ in range(rng.randint(0, 40)))
    if pick == 3:
        return rng.choice([None, True, False])
    if pick == 4:
        return []
    if pick == 5:
        return [_random_json(rng, depth + 1) for _ in range(rng.randint(0, 5))]
    return {rng.choice(["source", "input_id", "body", "kind", "v", "time_ns", "x", ""]): _random_json(rng, depth + 1)
            for _ in range(rng.randint(0, 5))}


def _body(rng: random.Random, kind: str) -> dict:
    """A body of `kind` that is well formed."""
    pose = [0.1, 0.2, 0.3, 1.0, 0.0, 0.0, 0.0]
    if kind == "utterance":
        return {"kind": kind, "speaker": "human", "text": "Look up."}
    if kind == "percepts":
        return {"kind": kind, "objects": [{"id": "knife", "type": "knife", "colour": "silver", "size": [0.2, 0.02, 0.02], "pose": pose}]}
    if kind == "action_result":
        return {"kind": kind, "request_id": rng.randint(1, 50), "ok": True}
    if kind == "observation_result":
        return {"kind": kind, "request_id": rng.randint(1, 50), "holds": True}
    if kind == "capabilities":
        return {"kind": kind, "adapter": "sim"}
    if kind == "adapter_left":
        return {"kind": kind, "adapter": "sim"}
    if kind == "tutor_command":
        return {"kind": kind, "command": "explore_and_reach", "args": ["stone1"]}
    if kind == "knowledge":
        return {"kind": kind, "origin": "x", "scripts": ["nonsense"]}
    return {"kind": kind}


def generate(rng: random.Random, n: int, max_input_bytes: int = 256 * 1024):
    """n (key, payload, expectation) triples, of every category, in a seeded random order."""
    makers = [_random_bytes, _wrong_shape, _unknown_tag, _wrong_version, _huge_string, _deep, _nan_pose,
              _unknown_request, _other_script, _long_utterance, _unknown_object, _wrong_source, _wrong_key,
              _spoofed_engine, _bad_names, _over_limit, _bad_ids]
    for i in range(n):
        maker = makers[i % len(makers)] if i < len(makers) * 4 else rng.choice(makers)
        k, payload, expect = maker(rng, i, max_input_bytes)
        yield k, payload, expect


def _random_bytes(rng, i, limit):
    return key(rng.choice(KINDS)), rng.randbytes(rng.randint(0, 2000)), "rejected"


def _wrong_shape(rng, i, limit):
    return key(rng.choice(KINDS)), _json(_random_json(rng)), "rejected"


def _unknown_tag(rng, i, limit):
    tag = rng.choice(["zap", "utterance2", "UTTERANCE", "", "tick ", "percept"])
    return key(rng.choice(KINDS)), _json(envelope("teacher", 1, {"kind": tag, "text": "hi"})), "rejected"


def _wrong_version(rng, i, limit):
    kind = rng.choice(KINDS)
    return key(kind), _json(envelope("teacher" if kind == "utterance" else "sim", 1, _body(rng, kind),
                                     v=rng.choice([0, SCHEMA_VERSION - 1, 99, -1, SCHEMA_VERSION + 1]))), "rejected"


def _huge_string(rng, i, limit):
    field = rng.choice(["source", "speaker", "text"])
    big = "é" * rng.randint(5000, 60000)
    body = {"kind": "utterance", "speaker": big if field == "speaker" else "human", "text": big if field == "text" else "hi"}
    return key("utterance"), _json(envelope(big if field == "source" else "teacher", 1, body)), "rejected"


def _deep(rng, i, limit):
    depth = rng.choice([200, 2000, 20000, 100000])
    inner = "[" * depth + "]" * depth if rng.random() < 0.5 else '{"a":' * depth + "1" + "}" * depth
    payload = ('{"source":"teacher","input_id":1,"body":{"kind":"utterance","speaker":"human","text":' + inner + "}}").encode()
    return key("utterance"), payload[: limit - 1], "rejected"


def _nan_pose(rng, i, limit):
    bad = rng.choice(["NaN", "Infinity", "-Infinity", "1e400", "-1e999", "1e5"])
    pose = "[0.1," + bad + ",0.3,1,0,0,0]"
    payload = ('{"source":"sim","input_id":1,"body":{"kind":"percepts","objects":[{"id":"knife","type":"knife",'
               '"colour":"silver","size":[0.2,0.02,0.02],"pose":' + pose + "}]}}").encode()
    return key("percepts"), payload, "rejected"


def _unknown_request(rng, i, limit):
    kind = rng.choice(["action_result", "observation_result"])
    body = _body(rng, kind)
    body["request_id"] = rng.randint(10_000, 2**40)
    return key(kind), _json(envelope("sim-fuzz", i + 1, body)), "rejected"


def _other_script(rng, i, limit):
    text = rng.choice(SCRIPTS) * rng.randint(1, 20)
    return key("utterance"), _json(envelope("teacher-fuzz", i + 1, {"kind": "utterance", "speaker": "human", "text": text[:4000]})), "replied"


def _long_utterance(rng, i, limit):
    text = rng.choice(SCRIPTS + ["Pass me the knife "]) * 6000
    text = text[: 100_000]
    return key("utterance"), _json(envelope("teacher-fuzz", i + 1, {"kind": "utterance", "speaker": "human", "text": text})), "rejected"


def _unknown_object(rng, i, limit):
    verb = rng.choice(["Pick up", "Pass me", "Find", "Where is"])
    text = f"{verb} the {rng.choice(UNKNOWN_OBJECTS)}"
    return key("utterance"), _json(envelope("teacher-fuzz", i + 1, {"kind": "utterance", "speaker": "human", "text": text})), "replied"


def _wrong_source(rng, i, limit):
    kind = rng.choice([k for k in KINDS if k not in ("adapter_left", "knowledge")])
    source = rng.choice(["mallory", "eve", "teacher" if kind not in ("utterance", "tutor_command") else "sim"])
    return key(kind), _json(envelope(source, rng.randint(1, 10**6), _body(rng, kind))), "rejected"


def _wrong_key(rng, i, limit):
    kind = rng.choice(KINDS)
    if rng.random() < 0.5:  # a good input on another kind's key
        other = rng.choice([k for k in KINDS if k != kind])
        return key(other), _json(envelope("teacher", 1, _body(rng, kind))), "rejected"
    return key(rng.choice(WEIRD_KEYS)), _json(envelope("teacher", 1, _body(rng, "utterance"))), "rejected"


def _spoofed_engine(rng, i, limit):
    kind = rng.choice(["adapter_left", "knowledge", "utterance", "tick"])
    return key(kind), _json(envelope("engine", rng.randint(1, 10**6), _body(rng, kind))), "rejected"


def _bad_names(rng, i, limit):
    name = rng.choice(["knife(X)", "a b", "ñ", "x,y", "", "?" * 200, "sim\x00"])
    body = {"kind": "percepts", "objects": [{"id": name, "type": "knife", "colour": "silver", "size": [0.2, 0.02, 0.02],
                                             "pose": [0.1, 0.2, 0.3, 1, 0, 0, 0]}]}
    return key("percepts"), _json(envelope("sim", 1, body)), "rejected"


def _over_limit(rng, i, limit):
    text = "a" * (limit + rng.randint(1, 5000))
    return key("utterance"), _json(envelope("teacher", 1, {"kind": "utterance", "speaker": "human", "text": text})), "rejected"


def _bad_ids(rng, i, limit):
    input_id = rng.choice([0, -5, 2**64, 1.5, "7", None, True])
    return key("tick"), _json(envelope("sim", input_id, {"kind": "tick"})), "rejected"
