"""nltk imported without scipy.stats, which its package `__init__` pulls in for nothing langmap uses.

`import nltk` runs nltk's `__init__`, which imports its collocation and scoring modules, which
import `scipy.stats` (0.6 s of a 1 s import) for Fisher's exact test and the incomplete beta
function. nltk guards each of those imports and falls back when scipy is missing; langmap only
reads WordNet. So scipy.stats is hidden while nltk is imported, and restored at once for anyone
else (a process that already has scipy.stats keeps it, and nltk uses it).
"""

from __future__ import annotations

import sys


def nltk_without_scipy_stats():
    """The nltk package, imported with scipy.stats hidden unless it is already loaded."""
    hide = "scipy.stats" not in sys.modules
    if hide:
        sys.modules["scipy.stats"] = None      # an import of it now raises ImportError
    try:
        import nltk
    finally:
        if hide and sys.modules.get("scipy.stats", 0) is None:
            del sys.modules["scipy.stats"]
    return nltk
