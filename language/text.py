"""Checking and tokenizing a direction before parsing (bad input is refused, never guessed at).

A direction is refused with a `WireError` naming the reason when it is empty, too long,
or holds control characters; otherwise it becomes lower-case word tokens with the
punctuation that ends clauses (parentheses too) kept as its own token.
"""

from __future__ import annotations

import re
import unicodedata

from bridge.schema import WireError

from .vocabulary import Vocabulary

CLAUSE_PUNCTUATION = frozenset(",;.!?:()")   # a parenthesis sets off a clause of its own
SENTENCE_END = frozenset(";.!?:")
# ordinals in digits ("3rd"), numbers with decimals ("2.5", apart from a unit: "5m"), words
_TOKEN = re.compile(r"\d+(?:st|nd|rd|th)(?![^\W_])|\d+(?:\.\d+)?|[^\W\d_]+(?:'[^\W\d_]+)?|[,;.!?:()]")
_ALLOWED_CONTROLS = frozenset("\t\n\r")


def check(text: object, vocabulary: Vocabulary) -> str:
    """`text` itself if it is a direction worth parsing, else raise WireError("text", why)."""
    if isinstance(text, (bytes, bytearray)):
        try:
            text = bytes(text).decode("utf-8")
        except UnicodeDecodeError as exc:
            raise WireError("text", f"is not UTF-8 ({exc.reason} at byte {exc.start})") from None
    if not isinstance(text, str):
        raise WireError("text", f"must be a string, got {type(text).__name__}")
    if not text.strip():
        raise WireError("text", "is empty: say where to go, e.g. 'go to the kitchen'")
    if len(text) > vocabulary.max_chars:
        raise WireError("text", f"is {len(text)} characters, more than the {vocabulary.max_chars} allowed")
    for i, ch in enumerate(text):
        category = unicodedata.category(ch)
        if category == "Cc" and ch not in _ALLOWED_CONTROLS:
            raise WireError("text", f"holds the control character U+{ord(ch):04X} at position {i}")
        if category == "Cs":  # a lone surrogate: bytes that were not UTF-8 (e.g. from argv)
            raise WireError("text", f"is not UTF-8 (undecodable byte at position {i})")
    return text


def tokens(text: str, vocabulary: Vocabulary) -> list[str]:
    """Lower-case word tokens and clause punctuation, contractions and variants rewritten."""
    text = unicodedata.normalize("NFKC", text).lower().replace("\u2019", "'").replace("`", "'")
    found = _TOKEN.findall(text)
    out: list[str] = []
    i = 0
    while i < len(found):
        got = vocabulary.rewrites.match(found, i)
        out.extend(got[0] if got else (found[i],))
        i += got[1] if got else 1
    return out
