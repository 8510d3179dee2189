"""`langmap parse TEXT [--json]`: a direction's SDCs, annotations and behaviors, offline.

Offline by default (the same `language.read` the peer runs); `--remote` asks a running
language peer instead, over the wire.
"""

from __future__ import annotations

import json
import sys

from bridge.client import request_parse
from bridge.messages import Parse
from bridge.schema import WireError
from bridge.session import Peer

from .gold import FIELDS
from .reading import read

EXTRA = ("ordinal", "distance", "side", "mode", "heading", "constraints")


def configure(parser, command: str) -> None:
    parser.add_argument("text", nargs="+", help='the direction, e.g. "go to the door after the water fountain"')
    parser.add_argument("--json", action="store_true", help="print the parse as JSON ({sdcs, annotations, ...})")
    parser.add_argument("--id", default="cli", help="command id to stamp on the parse (default %(default)s)")
    parser.add_argument("--remote", action="store_true",
                        help="ask the running language peer over Zenoh instead of parsing here")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds to wait with --remote")


def table(rows: list[list[str]]) -> str:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip() for r in rows)


def _cell(value) -> str:
    """One field for the table: "-" when absent, "2 block", "not into kitchen; left of building"."""
    if value is None or value == []:
        return "-"
    if isinstance(value, list):
        return "; ".join(("not " if c.negated else "") + " ".join(filter(None, (c.relation, c.landmark)))
                         for c in value)
    if hasattr(value, "unit"):
        return f"{value.value:g} {value.unit}"
    return str(value)


def render(parse: Parse) -> str:
    """The parse for people: one SDC per row, then entities, relations, behaviors, warnings."""
    lines = [f"direction: {parse.text}"]
    rows = [["#", *FIELDS, *EXTRA]] + [[str(i), *(_cell(getattr(s, f)) for f in FIELDS + EXTRA)]
                                       for i, s in enumerate(parse.sdcs)]
    lines.append(table(rows) if parse.sdcs else "no SDCs")
    labels = {e.ref: e.label for e in parse.annotations.entities}
    if parse.annotations.entities:
        lines.append("entities:  " + ", ".join(f"{e.ref} {e.label} ({e.kind})" for e in parse.annotations.entities))
        lines.append("relations: " + ", ".join(
            f"{labels[r.figure]} {r.relation} {labels[r.ground]}" if r.ground else f"{r.relation} {labels[r.figure]} (goal)"
            for r in parse.annotations.relations))
    for b in parse.behaviors:
        constraints = "; ".join(f"{c.kind} {c.relation or ''} {c.landmark or ''}".strip() for c in b.constraints)
        lines.append(f"behavior {b.sdc_index}: {b.action}" + (f" [{constraints}]" if constraints else ""))
    lines += [f"warning: {w}" for w in parse.warnings]
    return "\n".join(lines)


def _remote(args, text: str) -> Parse:
    with Peer.from_args("parse", args, token=False) as peer:
        return request_parse(peer, text, args.timeout)


def run(args) -> int:
    text = " ".join(args.text)
    try:
        parse = _remote(args, text) if args.remote else read(text, args.id)
    except (WireError, ValueError) as exc:
        print(f"langmap parse: {exc}", file=sys.stderr)
        return 2
    except TimeoutError as exc:
        print(f"langmap parse: {exc}", file=sys.stderr)
        return 1
    print(json.dumps(parse.to_dict(), indent=2) if args.json else render(parse))
    return 0 if parse.sdcs else 1
