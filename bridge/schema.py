"""Typed, validated decoding of JSON payloads into dataclasses.

Every receiver validates what it reads (types, required fields, finite
numbers, sane sizes). Messages are declared once as dataclasses; this module turns
their type hints into checking constructors (built once per hint, so a payload's values
are not walked through `typing` one by one), and every failure raises one error type
naming the offending field ("detections[3].x").

A dataclass with a `wire_key(value)` static method is interned: within one message, JSON
objects with equal keys (or the very same object) decode once and share the result (a map
distribution's particles mostly hold the same observed nodes); its `from_wire_key(key)` may
build a plainly valid one without the generic walk.
"""

from __future__ import annotations

import dataclasses
import functools
import gc
import json
import math
import threading
import types
import typing
from typing import Any, Callable, Iterable, Optional, Union

MAX_PAYLOAD_BYTES = 8 * 1024 * 1024  # a 100-particle, 800-place distribution fits well inside
MAX_LIST = 100_000
MAX_STRING = 4096
MAX_INT = 2**53 - 1   # what every JSON reader holds exactly: a larger seq would compare wrong somewhere

Decoder = Callable[[Any, str, dict], Any]   # (JSON value, field path, intern memo) -> value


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
    except ValueError as exc:   # an integer of more digits than Python converts
        raise WireError("", f"payload is not acceptable JSON ({exc})") from None


class _GcPause:
    """Cyclic GC held off while a large message is built or read (nested and threads share it).

    Decoding a map distribution allocates tens of thousands of tuples and dataclasses, none in a
    cycle; every 700 allocations trigger a collection, and every 100th of them traverses the
    whole heap, which made a decode take 12-60 ms instead of 12 (bench loop). Collections are
    deferred, not skipped: the first allocation after the last pause ends runs one collection of
    what the burst allocated (about 1 ms for a 3300-node distribution) instead of dozens."""

    def __init__(self):
        self._lock = threading.Lock()
        self._depth, self._was_enabled = 0, False

    def __enter__(self):
        with self._lock:
            if self._depth == 0:
                self._was_enabled = gc.isenabled()
                gc.disable()
            self._depth += 1

    def __exit__(self, *exc):
        with self._lock:
            self._depth -= 1
            if self._depth == 0 and self._was_enabled:
                gc.enable()


gc_paused = _GcPause()


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


class Grammar:
    """A string type with a rule, used as `Annotated[str, Grammar(...)]` (bridge/names.py): the
    decoder refuses a string that `ok` rejects, naming the field and the rule."""

    def __init__(self, name: str, ok: Callable[[str], bool], rule: str):
        self.name, self.ok, self.rule = name, ok, rule

    def check(self, value: Any, path: str) -> str:
        if not isinstance(value, str):
            raise WireError(path, f"must be a string ({self.name}), got {type(value).__name__}")
        if not self.ok(value):
            raise WireError(path, f"{self.rule}, got {_excerpt(value)}")
        return value

    def __repr__(self) -> str:
        return f"Grammar({self.name!r})"


def _excerpt(value: str, limit: int = 40) -> str:
    """A refused string shown safely: repr escapes control and bidi characters."""
    return repr(value[:limit]) + ("..." if len(value) > limit else "")


def decode(tp: Any, value: Any, path: str = "", memo: Optional[dict] = None) -> Any:
    """Check `value` against the type hint `tp` and build it (dataclasses recursively).

    `memo` holds the interned objects of one message (a fresh one when None)."""
    return decoder(tp)(value, path, {} if memo is None else memo)


@functools.cache
def decoder(tp: Any) -> Decoder:
    """The checking constructor for the type hint `tp`, built once per hint."""
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        base, *extras = typing.get_args(tp)
        grammar = next((e for e in extras if isinstance(e, Grammar)), None)
        if grammar is None or base is not str:
            raise TypeError(f"schema type {tp!r} is not supported")
        return lambda value, path, memo: grammar.check(value, path)
    if origin in (Union, types.UnionType):
        return _union(typing.get_args(tp))
    if origin is typing.Literal:
        return _literal(typing.get_args(tp))
    if origin is list:
        (item_tp,) = typing.get_args(tp) or (Any,)
        return _list(item_tp)
    if origin is tuple:
        return _tuple(typing.get_args(tp))
    if origin is dict:
        _, val_tp = typing.get_args(tp) or (str, Any)
        return _dict(val_tp)
    if tp in _SCALARS:
        return _SCALARS[tp]
    if dataclasses.is_dataclass(tp):
        return _dataclass(tp)
    raise TypeError(f"schema type {tp!r} is not supported")


def _union(args: tuple) -> Decoder:
    nullable = type(None) in args
    options = [decoder(a) for a in args if a is not type(None)]

    def dec(value, path, memo):
        if value is None:
            if nullable:
                return None
            raise WireError(path, "is required and may not be null")
        first = None
        for option in options:
            try:
                return option(value, path, memo)
            except WireError as exc:
                first = first or exc
        raise first
    return dec


def _literal(allowed: tuple) -> Decoder:
    def dec(value, path, memo):
        if value not in allowed:
            raise WireError(path, f"must be one of {', '.join(map(repr, allowed))}, got {value!r}")
        return value
    return dec


def _list(item_tp: Any) -> Decoder:
    item = decoder(item_tp)

    def dec(value, path, memo):
        if not isinstance(value, list):
            raise WireError(path, f"must be a list, got {type(value).__name__}")
        if len(value) > MAX_LIST:
            raise WireError(path, f"has {len(value)} items, more than the {MAX_LIST} allowed")
        return [item(v, f"{path}[{i}]", memo) for i, v in enumerate(value)]
    return dec


def _tuple(args: tuple) -> Decoder:
    items = [decoder(a) for a in args]

    def dec(value, path, memo):
        if not isinstance(value, list) or len(value) != len(items):
            raise WireError(path, f"must be a list of {len(items)} items")
        return tuple([item(v, f"{path}[{i}]", memo) for i, (item, v) in enumerate(zip(items, value))])
    return dec


def _dict(val_tp: Any) -> Decoder:
    item = decoder(val_tp)

    def dec(value, path, memo):
        if not isinstance(value, dict):
            raise WireError(path, f"must be an object, got {type(value).__name__}")
        return {str(k): item(v, f"{path}.{k}", memo) for k, v in value.items()}
    return dec


def _any(value, path, memo):
    return value


def _bool(value, path, memo):
    if not isinstance(value, bool):
        raise WireError(path, f"must be true or false, got {value!r}")
    return value


def _int(value, path, memo):
    if isinstance(value, bool) or not isinstance(value, int):
        raise WireError(path, f"must be an integer, got {repr(value)[:40]}")
    if not -MAX_INT <= value <= MAX_INT:
        raise WireError(path, f"must be an integer within ±(2^53 - 1), got one of {len(str(abs(value)))} digits")
    return value


def _float(value, path, memo):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise WireError(path, f"must be a number, got {value!r}")
    try:
        finite = math.isfinite(value)
    except OverflowError:   # an integer too large for a float
        raise WireError(path, "is too large a number") from None
    if not finite:
        raise WireError(path, f"must be a finite number, got {value!r}")
    return float(value)


def _str(value, path, memo):
    if not isinstance(value, str):
        raise WireError(path, f"must be a string, got {type(value).__name__}")
    if len(value) > MAX_STRING:
        raise WireError(path, f"is {len(value)} characters, more than the {MAX_STRING} allowed")
    return value


_SCALARS: dict[Any, Decoder] = {Any: _any, bool: _bool, int: _int, float: _float, str: _str}


@functools.cache
def schema_of(cls: type) -> tuple[tuple[str, Any, bool], ...]:
    """(name, type hint, required) per init field; resolving hints is costly, so once per class."""
    hints = typing.get_type_hints(cls, include_extras=True)
    return tuple((f.name, hints[f.name], f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING)
                 for f in dataclasses.fields(cls) if f.init)


def _dataclass(cls: type) -> Decoder:
    key_of = getattr(cls, "wire_key", None)
    fields: list = []   # (name, decoder, required), resolved at the first use (a hint may name this class)

    def build(value, path, memo):
        if isinstance(value, cls):   # built and checked already by a specialised decoder (never from JSON)
            return value
        if not isinstance(value, dict):
            raise WireError(path, f"must be an object ({_type_name(cls)}), got {type(value).__name__}")
        if not fields:
            fields.extend((name, decoder(hint), required) for name, hint, required in schema_of(cls))
        kwargs = {}
        for name, dec, required in fields:
            sub = f"{path}.{name}" if path else name
            if name not in value:
                if required:
                    raise WireError(sub, "is required")
                continue
            kwargs[name] = dec(value[name], sub, memo)
        obj = cls(**kwargs)
        check = getattr(obj, "validate", None)
        if check is not None:
            try:
                check()
            except WireError as exc:
                raise WireError(f"{path}.{exc.field}" if path else exc.field, exc.reason) from None
        return obj

    if key_of is None:
        return build

    made_of = getattr(cls, "from_wire_key", None)

    def interned(value, path, memo):
        """The same JSON object, or one with an equal `wire_key`, decodes once per message.
        `from_wire_key(key)` may build it straight from the key (None: it cannot vouch for it)."""
        shared = memo.setdefault(cls, {})
        obj = shared.get(id(value))
        if obj is not None:
            return obj
        key = key_of(value)
        obj = None if key is None else shared.get(key)
        if obj is None:
            obj = made_of(key) if key is not None and made_of is not None else None
            if obj is None:
                obj = build(value, path, memo)
            if key is not None:
                shared[key] = obj
        shared[id(value)] = obj   # `value` lives in the message being decoded, so its id stays unique
        return obj
    return interned


@functools.cache
def _field_names(cls: type) -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(cls))


def encode(obj: Any) -> Any:
    """Dataclass → plain JSON value (tuples as lists)."""
    kind = type(obj)
    if kind is float:
        if not math.isfinite(obj):
            raise WireError("", f"refusing to encode the non-finite number {obj!r}")
        return obj
    if kind in _PLAIN:
        return obj
    if isinstance(obj, (list, tuple)):
        return [encode(v) for v in obj]
    if isinstance(obj, dict):
        return {k: encode(v) for k, v in obj.items()}
    if dataclasses.is_dataclass(obj):
        return {name: encode(getattr(obj, name)) for name in _field_names(kind)}
    if isinstance(obj, float) and not math.isfinite(obj):
        raise WireError("", f"refusing to encode the non-finite number {obj!r}")
    return obj


_PLAIN = (str, int, bool, type(None))


def _fields(obj: Any) -> dict:
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {name: getattr(obj, name) for name in _field_names(type(obj))}
    raise TypeError(f"{type(obj).__name__} is not JSON serializable")


def dumps(value: Any) -> str:
    """A value (dataclasses included) as the wire writes it: compact separators, no NaN; the
    text of `dumps(encode(value))`, written by json's C encoder in one pass."""
    try:
        return json.dumps(value, separators=(",", ":"), allow_nan=False, default=_fields)
    except ValueError as exc:
        if "Out of range float" not in str(exc):
            raise
        raise WireError("", f"refusing to encode a non-finite number ({exc})") from None


def dumps_fields(head: Iterable[tuple[str, str]], obj: Any, texts: dict[str, str]) -> str:
    """JSON text of the object `head` + `obj`'s fields, a field's text taken from `texts` when
    there (ready-made, e.g. cached), else encoded; byte-identical to `dumps` of the whole."""
    items = list(head) + [(name, texts[name] if name in texts else dumps(getattr(obj, name)))
                          for name in _field_names(type(obj))]
    return "{" + ",".join(f"{dumps(name)}:{text}" for name, text in items) + "}"


class Message:
    """Mixin for top-level messages: a `SCHEMA` tag and JSON round trip with validation."""

    SCHEMA: typing.ClassVar[str] = ""

    def to_dict(self) -> dict:
        return {"schema": self.SCHEMA, **encode(self)}

    def to_json(self) -> str:
        return dumps({"schema": self.SCHEMA, **_fields(self)})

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
