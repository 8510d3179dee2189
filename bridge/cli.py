"""The `langmap` console script: one subcommand per command of the command line.

Each subcommand lives in the package that owns it, in a module exposing
`configure(parser)` and `run(args) -> int`; this dispatcher imports only the chosen one,
so `langmap --help` is instant and a package's heavy imports load only when used.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys

from . import keys
from .access import DEFAULT_ACCESS

# benchmark name → (module, one-line help)
BENCHES: dict[str, tuple[str, str]] = {
    "language": ("language.bench", "parser accuracy per field on the annotated fixtures and a held-out part"),
    "mapper": ("mapper.bench", "observation-update latency vs bare GTSAM ISAM2, 10-200 particles"),
    "corpus": ("policy.experiments.table4", "thesis Table 4.1/4.2: direction following on office-floor corpora"),
    "table7.4": ("policy.experiments.table7", "thesis Table 7.4: hydrant/cone worlds, ours vs known map vs thesis"),
    "table7.5": ("policy.experiments.table7", "thesis Table 7.5: kitchen down the hallway, with and without language"),
    "perception": ("policy.experiments.perception", "Table 7.4 rows and 7.5 with detector misses and false detections"),
    "hallways": ("policy.experiments.hallways", "directions as people write them in hallway worlds: trained on "
                                                "generated ones, tested on held-out and hand-written ones"),
    "ch8": ("policy.experiments.ch8", "thesis Ch. 8: Table 8.1's constrained commands in held-out towns, "
                                      "with constraints ignored and with the known map"),
    "soak": ("policy.experiments.soak", "20,000 observations into a 100-particle mapper, or --system: "
                                        "the whole loop for --commands directions; latency and memory"),
    "fleet": ("policy.experiments.fleet", "N robots following directions at once through one router: latency, success"),
    "dialogue": ("policy.experiments.dialogue", "questions when the words do not decide: Table 7.4 rows with the "
                                                "oracle answering, nobody answering, and without dialogue"),
    "loop": ("policy.experiments.loop", "per-stage timing of the decision loop against its floors"),
    "startup": ("policy.experiments.startup", "whole-process start-up of parse, say and demo (median of runs)"),
}

# name → (module, one-line help)
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "mapper": ("mapper.daemon", "run the mapper daemon: the distribution of semantic maps"),
    "language": ("language.peer", "run the language peer: directions → SDCs and annotations"),
    "policy": ("policy.peer", "run the belief-space policy peer"),
    "robot-sim": ("bridge.sim.peer", "run a simulated robot in a world file"),
    "oracle": ("bridge.sim.oracle", "answer the policy's questions from a world file's goal (a simulated person)"),
    "router": ("bridge.router", "run a Zenoh router a fleet of robots connects through, each confined to its keys"),
    "say": ("bridge.client", "send a direction to the robot (a Zenoh put on its command key)"),
    "watch": ("bridge.client", "print the map-distribution stream, one line per update"),
    "status": ("bridge.client", "list the live peers of a robot and the mapper's summary"),
    "console": ("bridge.console.server", "serve the live operator console: the belief in a browser, directions sent from it"),
    "record": ("bridge.recording", "record everything on a robot's wire to an MCAP file"),
    "replay": ("bridge.recording", "publish an MCAP recording back onto the wire, at its timing or faster"),
    "parse": ("language.cli", "parse a direction into SDCs and annotations"),
    "follow": ("policy.runs.follow", "follow a direction through a world, every part as a Zenoh peer"),
    "train": ("policy.learning.train", "learn policy weights from demonstration corpora (DAgger)"),
    "train-costmaps": ("policy.costmaps.train", "learn cost maps per path constraint and mode from town "
                                                "demonstrations (thesis Ch. 8, MMP)"),
    "eval": ("policy.learning.evaluate", "evaluate a policy model on corpora"),
    "bench": ("", "run a named benchmark: " + ", ".join(BENCHES)),
    "worlds": ("bridge.sim.worlds.generate", "generate world files (hydrant-cone, office-kitchen, ...)"),
    "render": ("bridge.sim.render", "draw a world, a map distribution or a run as a PNG"),
    "demo": ("policy.runs.demo", "the embedded default run: the hydrant behind the cone"),
}
PEER_FLAGS_HELP = "Zenoh: --listen/--connect override configs/zenoh.json5 (repeatable)"


def add_wire_arguments(parser: argparse.ArgumentParser) -> None:
    """Flags every subcommand shares: which robot, which Zenoh configuration."""
    wire = parser.add_argument_group("wire", PEER_FLAGS_HELP)
    wire.add_argument("--robot", default=keys.DEFAULT_ROBOT, help="robot id in key expressions (default %(default)s)")
    wire.add_argument("--config", default=None, help="Zenoh json5 config (default configs/zenoh.json5)")
    wire.add_argument("--listen", action="append", default=None, metavar="ENDPOINT",
                      help="endpoint to listen on, e.g. tcp/127.0.0.1:7447")
    wire.add_argument("--connect", action="append", default=None, metavar="ENDPOINT",
                      help="endpoint to connect to, e.g. tcp/127.0.0.1:7447")
    access = parser.add_argument_group("access control", "off unless --user is given (see configs/access.yaml)")
    access.add_argument("--user", default=None, help="this peer's user name, e.g. mapper, robot, operator")
    access.add_argument("--password-file", default=None, help="file holding this peer's password")
    access.add_argument("--credentials", default=None, metavar="FILE",
                        help="'user:password' lines of every peer allowed to connect")
    access.add_argument("--access", default=str(DEFAULT_ACCESS), metavar="YAML",
                        help="who may write which key (default configs/access.yaml); 'off' behind "
                             "`langmap router --fleet-credentials`, which confines each robot to its keys")
    tls = parser.add_argument_group("TLS", "mutual TLS on every link, on top of access control; "
                                           "endpoints then are tls/HOST:PORT")
    tls.add_argument("--tls-cert", default=None, metavar="PEM", help="this peer's certificate")
    tls.add_argument("--tls-key", default=None, metavar="PEM", help="its private key")
    tls.add_argument("--tls-ca", default=None, metavar="PEM", help="the CA every peer's certificate must chain to")
    parser.add_argument("--log-level", default="WARNING", choices=["DEBUG", "INFO", "WARNING", "ERROR"])


def top_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="langmap",
        description="Follow natural-language directions through unknown environments: language is a "
                    "sensor for a distribution of semantic maps, and a learned belief-space policy acts on it.",
        epilog="Run 'langmap COMMAND --help' for a command's options.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (_, text) in SUBCOMMANDS.items():
        sub.add_parser(name, help=text, add_help=False)
    return parser


def command_parser(name: str, text: str, module) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=f"langmap {name}", description=text)
    module.configure(parser, name.split()[-1])
    add_wire_arguments(parser)
    return parser


def bench_help() -> str:
    rows = "\n".join(f"  {name:<10} {text}" for name, (_, text) in BENCHES.items())
    return f"usage: langmap bench NAME [options]\n\nbenchmarks:\n{rows}\n"


def load(module_name: str):
    """Import a subcommand's module; None when the package that owns it has not landed yet."""
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name and module_name.startswith(exc.name):
            return None
        raise


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] not in SUBCOMMANDS:
        parser = top_parser()
        if not argv or argv[0] in ("-h", "--help"):
            parser.print_help()
            return 0 if argv else 2
        parser.parse_args(argv)  # reports the unknown command and exits 2
        return 2
    name, rest = argv[0], argv[1:]
    module_name, text = SUBCOMMANDS[name]
    if name == "bench":
        if not rest or rest[0] not in BENCHES:
            asked = rest[:1] in (["-h"], ["--help"])
            print(bench_help(), file=sys.stdout if asked else sys.stderr)
            return 0 if asked else 2
        name, rest = f"bench {rest[0]}", rest[1:]
        module_name, text = BENCHES[name.split()[1]]
    module = load(module_name)
    if module is None:
        print(f"langmap {name}: not implemented yet", file=sys.stderr)
        return 2
    args = command_parser(name, text, module).parse_args(rest)
    args.command = name
    try:
        keys.check_robot(args.robot)
    except ValueError as exc:
        print(f"langmap {name}: --robot: {exc}", file=sys.stderr)
        return 2
    logging.basicConfig(level=args.log_level, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    try:
        return int(module.run(args) or 0)
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
