"""`language.read`: a command's text → the wire `Parse` (thesis §5.1–5.2)."""

from __future__ import annotations

from typing import Optional

from bridge.messages import Parse

from .annotate import annotations, behaviors
from .sdc import read_sdcs
from .vocabulary import Vocabulary, load


def read(text: str, command_id: str, vocabulary: Optional[Vocabulary] = None) -> Parse:
    """SDCs, annotations and behaviors of `text`; raises WireError for input not worth parsing.

    Text with nothing to follow ("blah blah") gives a Parse with no SDCs and the reason in
    `warnings`.
    """
    if not isinstance(command_id, str) or not command_id.strip():
        raise ValueError(f"command_id must be a non-empty string, got {command_id!r}")
    vocab = vocabulary or load()
    reading = read_sdcs(text, vocab)
    return Parse(command_id=command_id, text=text, sdcs=reading.sdcs,
                 annotations=annotations(reading.sdcs, command_id, vocab),
                 behaviors=behaviors(reading.sdcs, vocab), warnings=reading.warnings)
