"""Provision WordNet 3.0 for nltk from Debian's files.

No network hub is reachable, so `make` installs Debian's wordnet-base and
wordnet-sense-index and this module copies `/usr/share/wordnet` into an nltk data
directory (copies, not symlinks: nltk's path security refuses files that resolve
outside the corpus root) and writes the `lexnames` file Debian does not ship.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

DEBIAN_WORDNET = Path("/usr/share/wordnet")
DEFAULT_CACHE = Path(os.environ.get("LANGMAP_NLTK_DATA", Path.home() / ".cache" / "langmap" / "nltk_data"))
NEEDED = ("data.noun", "index.noun", "index.sense", "data.verb", "index.verb",
          "data.adj", "index.adj", "data.adv", "index.adv")
LEXNAMES = [
    "adj.all", "adj.pert", "adv.all", "noun.Tops", "noun.act", "noun.animal", "noun.artifact",
    "noun.attribute", "noun.body", "noun.cognition", "noun.communication", "noun.event",
    "noun.feeling", "noun.food", "noun.group", "noun.location", "noun.motive", "noun.object",
    "noun.person", "noun.phenomenon", "noun.plant", "noun.possession", "noun.process",
    "noun.quantity", "noun.relation", "noun.shape", "noun.state", "noun.substance", "noun.time",
    "verb.body", "verb.change", "verb.cognition", "verb.communication", "verb.competition",
    "verb.consumption", "verb.contact", "verb.creation", "verb.emotion", "verb.motion",
    "verb.perception", "verb.possession", "verb.social", "verb.stative", "verb.weather", "adj.ppl",
]
_POS = {"adj": 3, "adv": 4, "noun": 1, "verb": 2}


def lexnames_text() -> str:
    return "".join(f"{i:02d}\t{name}\t{_POS[name.split('.')[0]]}\n" for i, name in enumerate(LEXNAMES))


def provision(cache: Path = DEFAULT_CACHE, source: Path = DEBIAN_WORDNET) -> Path | None:
    """Copy Debian's WordNet into `cache`/corpora/wordnet; return `cache`, or None if no source."""
    target = cache / "corpora" / "wordnet"
    if all((target / name).is_file() for name in NEEDED + ("lexnames",)):
        return cache
    if not all((source / name).is_file() for name in NEEDED):
        return None
    target.mkdir(parents=True, exist_ok=True)
    for item in source.iterdir():
        if item.is_file():
            shutil.copyfile(item, target / item.name)
    (target / "lexnames").write_text(lexnames_text())
    return cache


def main() -> int:
    cache = provision()
    if cache is None:
        print(f"WordNet: no Debian WordNet under {DEBIAN_WORDNET}; install wordnet-base and "
              "wordnet-sense-index. langmap will fall back to string matching.", file=sys.stderr)
        return 1
    print(f"WordNet: ready in {cache}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
