"""The one grammar of names on the wire: labels, identifiers and robot ids (docs/contracts.md, "Names").

A name one peer accepts is a name every other peer can use: a label reaches the policy's word
similarity, a place id its planner, a robot id the key space. So every receiver checks names
here, through the schema's typed fields (`Label`, `Ident`, `RobotId`), never its own way:

- a **label** (what a thing is called: "fire hydrant", "café's door", "t-shirt", "门") is 1-128
  characters, starting with a letter or digit, then letters, digits, combining marks, spaces,
  hyphens, underscores and apostrophes (' and ’). Control, format (bidi) and symbol characters
  are refused, so every label has a word in it;
- an **identifier** (place ids, node ids, entity refs, command ids, status events) is 1-64
  ASCII letters, digits, '_', '-', '.' or ':', starting with a letter or digit;
- a **robot id** (and a component name: one key chunk each) is 1-64 ASCII letters, digits, '_'
  or '-', starting with a letter or digit: no '/', '*', '$' or '?' leaks into a key expression.
"""

from __future__ import annotations

import functools
import re
import unicodedata
from typing import Annotated

from .schema import Grammar

MAX_LABEL = 128
MAX_IDENT = 64
_LABEL_PUNCTUATION = frozenset(" -_'\u2019")
_IDENT = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.:\-]{0,63}")
_ROBOT = re.compile(r"[A-Za-z0-9][A-Za-z0-9_\-]{0,63}")


def is_label(value: str) -> bool:
    return 0 < len(value) <= MAX_LABEL and _label_characters(value)


@functools.lru_cache(maxsize=65536)   # labels repeat: a map holds a few distinct ones thousands of times
def _label_characters(value: str) -> bool:
    return value[0].isalnum() and all(c.isalnum() or c in _LABEL_PUNCTUATION or unicodedata.category(c)[0] == "M"
                                      for c in value)


def is_ident(value: str) -> bool:
    return _IDENT.fullmatch(value) is not None


def is_robot_id(value: str) -> bool:
    return _ROBOT.fullmatch(value) is not None


LABEL = Grammar("label", is_label, f"must be a label: 1-{MAX_LABEL} letters, digits, spaces, hyphens, "
                                   "underscores or apostrophes, starting with a letter or digit")
IDENT = Grammar("identifier", is_ident, f"must be an identifier: 1-{MAX_IDENT} ASCII letters, digits, "
                                        "'_', '-', '.' or ':', starting with a letter or digit")
ROBOT_ID = Grammar("robot id", is_robot_id, "must be 1-64 ASCII letters, digits, '_' or '-', "
                                            "starting with a letter or digit")

Label = Annotated[str, LABEL]
Ident = Annotated[str, IDENT]
RobotId = Annotated[str, ROBOT_ID]
