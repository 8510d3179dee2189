"""Hypothesis strategies for what an attacker puts on a key: payloads a receiver must refuse.

Built from one valid document of the key's message: JSON-ish garbage (random bytes, truncated
JSON, nesting, bare values), one field given the wrong type or a boundary number (NaN, ±Infinity,
1e999, integers past 2^53), a bad name where a name goes, a list made huge or a required field
removed, or a wrong schema tag. `refused(decode)` keeps only what the key's decoder refuses,
so every payload drawn is input the receiver must report, never one it may fold.
"""

from __future__ import annotations

import json
import math

from hypothesis import strategies as st

from bridge.schema import MAX_INT, MAX_LIST, MAX_STRING, WireError

BAD_NAMES = ["*", "**", "$*", "/", "a/b", "'", "`", "??", "", " ", "\U0010ffff", "\u202epolicy", "cone\x00",
             "cone\n", " cone", "\u200b", "x" * 129, "cone/**", "#", "{}"]
NOT_A_NUMBER = ["7", "", None, [], {}, True, False, [1.0], {"x": 1}]
BOUNDARY = [math.nan, math.inf, -math.inf, MAX_INT + 1, -MAX_INT - 1, 2 ** 64, 10 ** 30]


def paths(doc, prefix=()):
    """Every (path, value) inside a JSON document, depth first (the document itself excluded)."""
    items = doc.items() if isinstance(doc, dict) else enumerate(doc) if isinstance(doc, list) else ()
    for key, value in items:
        yield prefix + (key,), value
        yield from paths(value, prefix + (key,))


def field_name(path) -> str:
    """A path as the schema names it: `detections[0].label`."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def replaced(doc, path, value):
    """A copy of `doc` with the value at `path` replaced by `value`, or removed when `value` is KeyError."""
    doc = json.loads(json.dumps(doc))
    node = doc
    for p in path[:-1]:
        node = node[p]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return doc


def wrong_values(value):
    """Values of the wrong type (or past the bounds) for a field that holds `value`."""
    if isinstance(value, bool):
        return st.sampled_from(["yes", None, [], {}, 2])
    if isinstance(value, (int, float)):
        return st.sampled_from(NOT_A_NUMBER + BOUNDARY) | st.integers(MAX_INT + 1, 2 ** 200)
    if isinstance(value, str):
        return st.sampled_from(BAD_NAMES + [3, 2.5, [], {}, True]) | st.integers(MAX_STRING + 1, MAX_STRING + 100).map(lambda n: "\u00e9" * n)
    if isinstance(value, list):
        huge = st.integers(MAX_LIST + 1, MAX_LIST + 10).map(lambda n: [0] * n)
        return st.sampled_from(["list", 3, {}, True, [None], [[[]]]]) | huge
    return st.sampled_from([[], "dict", 3, None, True, [{}]])


@st.composite
def field_mutation(draw, doc):
    """(payload, field name): one field of `doc` replaced by a wrong value, or removed."""
    path, value = draw(st.sampled_from(list(paths(doc))))
    bad = draw(st.just(KeyError) | wrong_values(value)) if isinstance(path[-1], str) else draw(wrong_values(value))
    return json.dumps(replaced(doc, path, bad), allow_nan=True).encode(), field_name(path)


@st.composite
def garbage(draw, doc):
    """(payload, None): bytes no field of which can be blamed."""
    text = json.dumps(doc)
    kind = draw(st.sampled_from(["bytes", "truncated", "nested", "bare", "schema", "raw number"]))
    if kind == "bytes":
        return b"\xff" + draw(st.binary(max_size=64)), None
    if kind == "truncated":
        return text[:draw(st.integers(1, len(text) - 1))].encode(), None
    if kind == "nested":
        depth = draw(st.integers(500, 5000))
        return ("{" + '"a":[' * depth + "]" * depth + "}").encode(), None
    if kind == "bare":
        return json.dumps(draw(st.sampled_from([[1, 2], "text", 3.5, None, True, []]))).encode(), None
    if kind == "schema":
        bad = draw(st.sampled_from(["langmap.map/1", "langmap.nothing/9", "", 3, None, "x" * 5000]))
        return json.dumps({**doc, "schema": bad}).encode(), "schema"
    # a number no float holds, written raw: json.dumps cannot write it
    path, value = draw(st.sampled_from([(p, v) for p, v in paths(doc) if isinstance(v, (int, float))
                                        and not isinstance(v, bool)] or [(("schema",), "")]))
    marker = "987654.123456789"
    return (json.dumps(replaced(doc, path, float(marker))).replace(marker, draw(st.sampled_from(
        ["1e999", "-1e999", "1" + "0" * 400, "NaN"])))).encode(), field_name(path)


def refused(decode):
    """A predicate on (payload, field): True when `decode` raises WireError on the payload."""
    def check(drawn):
        try:
            decode(drawn[0])
        except WireError:
            return True
        return False
    return check


def bad_payloads(doc, decode):
    """(payload, field or None) pairs that `decode` refuses, built from the valid `doc`."""
    return (field_mutation(doc) | garbage(doc)).filter(refused(decode))
