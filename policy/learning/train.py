"""`langmap train`: learn policy weights from demonstration corpora with DAgger (thesis Algorithm 2).

    langmap train --corpus my.corpus.yaml --out my-model.json
    langmap train --generate hydrant-cone:1H1C:behind:6 office-kitchen:3 --out model.json

`--generate` writes generated worlds and their shortest-path demonstrations (policy.learning.demonstrations)
to --corpus-dir and trains on them too. Baselines: --supervised (expert states only),
--no-language-prior, --known-map; --ablate drops a feature group (thesis Table 4.2).
"""

from __future__ import annotations

import sys
import tempfile
import time

from ..model import ModelError
from ..settings import settings
from .corpus import CorpusError, load_corpus
from . import rollouts
from .demonstrations import write_corpora
from .progress import Progress, quiet_argument, wanted
from .training import train


def configure(parser, command: str) -> None:
    parser.add_argument("--corpus", nargs="*", default=[], metavar="FILE", help="corpus files (docs/contracts.md, world and corpus files)")
    parser.add_argument("--generate", nargs="*", default=[], metavar="SPEC",
                        help="generated corpora, e.g. hydrant-cone:2H1C:behind:12 office-kitchen:6")
    parser.add_argument("--corpus-dir", default=None, help="where --generate writes (default: a temporary dir)")
    parser.add_argument("--first-seed", type=int, default=0, help="first world seed for --generate")
    parser.add_argument("--out", required=True, help="model file to write")
    parser.add_argument("--iterations", type=int, default=None, help="DAgger iterations (default configs/policy.yaml)")
    parser.add_argument("--supervised", action="store_true", help="baseline: train on the expert's states only")
    parser.add_argument("--no-language-prior", action="store_true", help="baseline: the mapper ignores annotations")
    parser.add_argument("--known-map", action="store_true", help="baseline: the simulator reveals everything")
    parser.add_argument("--ablate", nargs="*", default=[], metavar="GROUP",
                        help="feature groups to turn off: similarity geometric combinations stop verbs relations")
    rollouts.add_arguments(parser)
    quiet_argument(parser)


def run(args) -> int:
    paths = list(args.corpus)
    try:
        if args.generate:
            paths += [str(p) for p in write_corpora(args.generate, args.corpus_dir or tempfile.mkdtemp(prefix="langmap-"),
                                                    args.first_seed)]
        if not paths:
            print("langmap train: give --corpus FILE... or --generate SPEC...", file=sys.stderr)
            return 2
        corpora = [load_corpus(p) for p in paths]
    except (CorpusError, ValueError) as exc:
        print(f"langmap train: {exc}", file=sys.stderr)
        return 2
    iterations = args.iterations or int(settings("learning")["iterations"])
    command = "langmap train " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else "langmap train"
    started = time.monotonic()
    try:
        with Progress("train", wanted(args.quiet)) as progress:
            result = train(corpora, iterations, args.supervised, args.known_map, not args.no_language_prior,
                           args.ablate, progress=progress, workers=rollouts.from_args(args),
                           provenance={"command": command, "corpora": [str(p) for p in args.corpus] + args.generate})
    except (ModelError, ValueError) as exc:
        print(f"langmap train: {exc}", file=sys.stderr)
        return 2
    result.model.provenance["train_seconds"] = round(time.monotonic() - started, 1)
    result.model.provenance["final_hinge"] = round(result.reports[-1].hinge_after, 4)
    result.model.save(args.out)
    last = result.reports[-1]
    print(f"wrote {args.out}: {len(corpora)} corpora, {result.model.provenance['tasks']} SDCs, "
          f"{last.examples} examples, hinge {result.reports[0].hinge_before:.3f} → {last.hinge_after:.3f}, "
          f"last disagreement {last.disagreement:.0%}, the expert's action cheapest in {last.fit:.0%} of the last "
          f"iteration's states, {result.replayed} of {result.rollouts} rollouts replayed, "
          f"{time.monotonic() - started:.0f} s")
    return 0
