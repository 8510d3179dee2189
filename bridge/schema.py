"""Typed, validated decoding of JSON payloads into dataclasses.

Every receiver validates what it reads (DESIGN.md: types, required fields, finite
numbers, sane sizes). Messages are declared once as dataclasses; this module walks
their type hints so that each message needs no hand-written validator, and every
failure raises one error type naming the offending field ("detections[3].x").
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import types
import typing
from typing import Any, Union

MAX_PAYLOAD_BYTES = 8 * 1024 * 1024  # a 100-particle, 800-place distribution fits well inside
MAX_LIST = 100_000
MAX_STRING = 4096


class WireError(ValueError):
    """A payload that does not satisfy its schema. `field` names where (dotted path)."""

    def __init__(self, field: str, reason: str):
        self.field = field or "<payload>"
        self.reason = reason
        super().__init__(f"{self.field}: {reason}")

    def __reduce__(self):  # picklable, so a worker process can hand it back (bench pools)
        return (type(self), (self.field, self.reason))


def parse_json(payload: bytes | str) -> Any:
    """Bytes → JSON value, refusing oversized, non-UTF-8 and non-JSON input."""
    if len(payload) > MAX_PAYLOAD_BYTES:
        raise WireError("", f"payload of {len(payload)} bytes exceeds the {MAX_PAYLOAD_BYTES}-byte limit")
    if isinstance(payload, (bytes, bytearray, memoryview)):
        try:
            payload = bytes(payload).decode("utf-8")
        except UnicodeDecodeError as exc:
            raise WireError("", f"payload is not UTF-8 ({exc.reason} at byte {exc.start})") from None

    try:
        # NaN/Infinity parse to floats here so that `decode` can name the field holding them.
        return json.loads(payload, parse_constant=float)
    except json.JSONDecodeError as exc:
        raise WireError("", f"payload is not JSON ({exc.msg} at line {exc.lineno} column {exc.colno})") from None
    except RecursionError:
        raise WireError("", "payload is nested too deeply") from None


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def decode(tp: Any, value: Any, path: str = "") -> Any:
    """Check `value` against the type hint `tp` and build it (dataclasses recursively)."""
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        args = typing.get_args(tp)
        if value is None:
            if type(None) in args:
                return None
            raise WireError(path, "is required and may not be null")
        non_null = [a for a in args if a is not type(None)]
        errors = []
        for arg in non_null:
            try:
                return decode(arg, value, path)
            except WireError as exc:
                errors.append(exc)
        raise errors[0]
    if origin is typing.Literal:
        allowed = typing.get_args(tp)
        if value not in allowed:
            raise WireError(path, f"must be one of {', '.join(map(repr, allowed))}, got {value!r}")
        return value
    if origin is list:
        if not isinstance(value, list):
            raise WireError(path, f"must be a list, got {type(value).__name__}")
        if len(value) > MAX_LIST:
            raise WireError(path, f"has {len(value)} items, more than the {MAX_LIST} allowed")
        (item_tp,) = typing.get_args(tp) or (Any,)
        return [decode(item_tp, v, f"{path}[{i}]") for i, v in enumerate(value)]
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(value, list) or len(value) != len(args):
            raise WireError(path, f"must be a list of {len(args)} items")
        return tuple(decode(a, v, f"{path}[{i}]") for i, (a, v) in enumerate(zip(args, value)))
    if origin is dict:
        if not isinstance(value, dict):
            raise WireError(path, f"must be an object, got {type(value).__name__}")
        _, val_tp = typing.get_args(tp) or (str, Any)
        return {str(k): decode(val_tp, v, f"{path}.{k}") for k, v in value.items()}
    if tp is Any:
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise WireError(path, f"must be true or false, got {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise WireError(path, f"must be an integer, got {value!r}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise WireError(path, f"must be a number, got {value!r}")
        if not math.isfinite(value):
            raise WireError(path, f"must be a finite number, got {value!r}")
        return float(value)
    if tp is str:
        if not isinstance(value, str):
            raise WireError(path, f"must be a string, got {type(value).__name__}")
        if len(value) > MAX_STRING:
            raise WireError(path, f"is {len(value)} characters, more than the {MAX_STRING} allowed")
        return value
    if dataclasses.is_dataclass(tp):
        return _decode_dataclass(tp, value, path)
    raise TypeError(f"schema type {tp!r} at {path} is not supported")


@functools.cache
def _schema_of(cls: type) -> tuple[tuple[str, Any, bool], ...]:
    """(name, type hint, required) per init field; resolving hints is costly, so once per class."""
    hints = typing.get_type_hints(cls)
    return tuple((f.name, hints[f.name], f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING)
                 for f in dataclasses.fields(cls) if f.init)


def _decode_dataclass(cls: type, value: Any, path: str) -> Any:
    if not isinstance(value, dict):
        raise WireError(path, f"must be an object ({_type_name(cls)}), got {type(value).__name__}")
    kwargs = {}
    for name, hint, required in _schema_of(cls):
        sub = f"{path}.{name}" if path else name
        if name not in value:
            if required:
                raise WireError(sub, "is required")
            continue
        kwargs[name] = decode(hint, value[name], sub)
    obj = cls(**kwargs)
    check = getattr(obj, "validate", None)
    if check is not None:
        try:
            check()
        except WireError as exc:
            raise WireError(f"{path}.{exc.field}" if path else exc.field, exc.reason) from None
    return obj


def encode(obj: Any) -> Any:
    """Dataclass → plain JSON value (tuples as lists)."""
    if dataclasses.is_dataclass(obj):
        return {f.name: encode(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, (list, tuple)):
        return [encode(v) for v in obj]
    if isinstance(obj, dict):
        return {k: encode(v) for k, v in obj.items()}
    if isinstance(obj, float) and not math.isfinite(obj):
        raise WireError("", f"refusing to encode the non-finite number {obj!r}")
    return obj


class Message:
    """Mixin for top-level messages: a `SCHEMA` tag and JSON round trip with validation."""

    SCHEMA: typing.ClassVar[str] = ""

    def to_dict(self) -> dict:
        return {"schema": self.SCHEMA, **encode(self)}

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), separators=(",", ":"), allow_nan=False)

    @classmethod
    def from_dict(cls, data: Any):
        if not isinstance(data, dict):
            raise WireError("", f"message must be a JSON object, got {type(data).__name__}")
        tag = data.get("schema")
        if tag != cls.SCHEMA:
            raise WireError("schema", f"expected {cls.SCHEMA!r}, got {tag!r}")
        return decode(cls, {k: v for k, v in data.items() if k != "schema"})

    @classmethod
    def from_json(cls, payload: bytes | str):
        return cls.from_dict(parse_json(payload))
