"""`langmap bench table7.4` / `table7.5`: the thesis' simulated experiments, ours beside theirs.

Thesis §7.4: hydrant/cone open-room worlds (Table 7.4, the sensing-range sweep of
Fig 7.9) and the kitchen down the hallway (Table 7.5). Each run is one
`policy.runs.episode.run_episode`: the same mapper, language, policy and simulator cores as
`langmap follow`, in one process without Zenoh, so hundreds of runs finish in minutes, each
scored by `policy.runs.record.reached` as `follow` and `langmap eval` score theirs.
The thesis' published numbers are printed beside ours as reference data only.
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from dataclasses import dataclass, replace
from typing import Optional, Union

from bridge.sim import detector
from bridge.sim.answering import Oracle
from bridge.sim.config import load_config as sim_config
from bridge.sim.worlds import hydrant_cone, office_kitchen
from bridge.sim.worlds.hydrant_cone import COMMANDS

from ..decision import Policy
from ..questions import Dialogue
from ..learning import rollouts
from ..learning.progress import Progress, quiet_argument, wanted
from ..learning.rollouts import Workers
from ..runs.episode import run_episode
from ..runs.record import SUCCESS_RADIUS_M, Run, Step, reached, score_against

KITCHEN_COMMAND = "go to the kitchen that is down the hallway"
ENVIRONMENTS = 10  # thesis §7.4: "for each configuration, we sample ten environments"
SWEEP_RANGES = (2.0, 3.0, 5.0, 10.0, 15.0, 20.0)  # thesis Fig 7.9
SWEEP_SCENARIOS = (("1H1C", "behind"), ("2H1C", "nearest"))


@dataclass(frozen=True)
class Row:
    """One condition of Table 7.4, with the thesis' published results (reference data only)."""

    world: str
    range: float
    relation: Optional[str]
    thesis_success_known: float
    thesis_success_ours: float
    thesis_distance_known: tuple[float, float]  # mean, standard deviation (m)
    thesis_distance_ours: tuple[float, float]


# Thesis Table 7.4, "Direction following performance in simulation", as published.
THESIS_TABLE_7_4 = (
    Row("1H1C", 3.0, None, 100.0, 93.9, (8.8, 1.7), (16.8, 7.9)),
    Row("1H1C", 3.0, "behind", 100.0, 98.3, (8.8, 1.7), (13.4, 7.0)),
    Row("1H2C", 3.0, None, 100.0, 100.0, (11.2, 1.4), (32.5, 18.5)),
    Row("1H2C", 3.0, "behind", 100.0, 99.5, (11.2, 1.4), (40.0, 29.7)),
    Row("2H1C", 3.0, None, 100.0, 54.4, (10.5, 1.8), (21.6, 10.3)),
    Row("2H1C", 3.0, "behind", 100.0, 67.4, (10.4, 1.8), (18.7, 10.2)),
    Row("2H1C", 5.0, "nearest", 100.0, 46.2, (9.2, 1.5), (12.1, 5.8)),
)

# Thesis Table 7.5 (simulation, 10 trials), as published: distance (m) and time (s), mean and sd.
THESIS_TABLE_7_5 = {
    "known map": {"distance": (12.9, 0.1), "time": (18.3, 3.5)},
    "with language": {"distance": (16.6, 6.9), "time": (82.8, 10.6)},
    "without language": {"distance": (25.3, 13.0), "time": (85.6, 17.8)},
}


def configure(parser, command: str) -> None:
    parser.description = (f"{parser.description}. Runs in-process with policy.runs.episode.run_episode (the same "
                          "cores as `langmap follow`, no Zenoh) so hundreds of runs take minutes; "
                          "the thesis' published numbers are shown as reference.")
    default_runs = 100 if command == "table7.4" else 10
    parser.add_argument("--runs", type=int, default=default_runs,
                        help=f"runs per condition (default %(default)s; the thesis ran "
                             f"{'about 100' if command == 'table7.4' else '10'})")
    if command == "table7.4":
        parser.add_argument("--sweep-runs", type=int, default=None,
                            help="runs per point of the Fig 7.9 range sweep (default: --runs / 5, at least 5; 0 skips it)")
        parser.add_argument("--plot", default="fig7_9.png", help="where to write the Fig 7.9 sweep (PNG)")
    add_trial_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print the results as one JSON object")
    detector.add_arguments(parser)
    parser.add_argument("--no-detector-model", action="store_true",
                        help="the mapper assumes a perfect detector whatever the simulated one does")


def add_trial_arguments(parser) -> None:
    """What every bench over hydrant-cone and kitchen trials shares: workers, seeds, model, bound."""
    rollouts.add_arguments(parser)
    quiet_argument(parser)
    parser.add_argument("--seed", type=int, default=0,
                        help="first seed: the environments are seeds SEED..SEED+9, run i's noise seed is SEED+i")
    parser.add_argument("--model", default=None, help="policy model file (default: the packaged model)")
    parser.add_argument("--max-steps", type=int, default=None,
                        help="decision bound per run (default: episode.max_steps of configs/policy.yaml)")


# ---------------------------------------------------------------- one run

@dataclass(frozen=True)
class Trial:
    """One episode to run: which world, which command, which condition."""

    generator: str          # "hydrant-cone" or "office-kitchen"
    config: str             # "1H2C", ... (hydrant-cone) or "" (office-kitchen)
    range: Optional[float]  # sensing range override (m)
    relation: Optional[str]
    text: str
    env_seed: int
    run_seed: int
    known_map: bool = False
    language_prior: bool = True
    model: Optional[str] = None
    max_steps: Optional[int] = None  # None: configs/policy.yaml
    faults: tuple = ()               # the simulated detector's faults, (field, value) pairs (sensor.noise.faults)
    detector_model: bool = True      # the mapper expects those faults (False: it assumes a perfect detector)
    dialogue: Optional[str] = None   # the policy may ask (policy/questions.py): "oracle" answers, "silent" nobody


def make_world(trial: Trial):
    """The trial's generated world (goal chosen by the generator per the command's meaning)."""

    if trial.generator == "hydrant-cone":
        world = hydrant_cone.generate(trial.config, seed=trial.env_seed, sensor_range=trial.range,
                                      relation=trial.relation)
    else:
        world = office_kitchen.generate(seed=trial.env_seed, sensor_range=trial.range)
    return detector.with_faults(world, dict(trial.faults))


def detector_fields(args) -> dict:
    """The Trial fields for the detector flags (`--miss-rate`, `--false-rate`, `--confusion`)."""
    return {"faults": tuple(sorted(detector.faults_from_args(args).items())),
            "detector_model": not getattr(args, "no_detector_model", False)}


@dataclass(frozen=True)
class Crash:
    """A trial whose episode raised: it counts as a failure and keeps its error."""

    trial: str
    error: str


Result = Union[Run, Crash]


def run_trial(trial: Trial) -> Result:
    """Run one episode in this process and score it (`score_trial`).

    A run that raises counts as a failure and keeps its error, so one bad episode
    neither hides in the averages nor stops the bench.
    """

    world = make_world(trial)
    mapper_config = {"detector": detector.characterization(world, sim_config())} if trial.detector_model else None
    try:
        run = run_episode(world, trial.text, _policy(trial.model), mapper_config, seed=trial.run_seed,
                          known_map=trial.known_map, language_prior=trial.language_prior,
                          max_steps=trial.max_steps, dialogue=Dialogue() if trial.dialogue else None,
                          oracle=Oracle(world) if trial.dialogue == "oracle" else None)
    except Exception as exc:  # noqa: BLE001 - reported per run, see the docstring
        return Crash(f"{world.name} run seed {trial.run_seed}{' known map' if trial.known_map else ''}",
                     f"{type(exc).__name__}: {exc}")
    return score_trial(run, world)


def score_trial(run: Run, world) -> Run:
    """Score the run against the world's goal as thesis §7.3 does (`record.reached`), and keep
    of it what the tables need: the distributions stay in the worker process."""
    scored = score_against(run, world)
    return replace(scored, parse=None, final_distribution=None, places=None,
                   steps=[Step(s.action, None, s.pose) for s in scored.steps])


_POLICIES: dict = {}


def _policy(model):
    """One policy per worker process and model file (loading it is the slow part)."""
    if model not in _POLICIES:
        _POLICIES[model] = Policy(model)
    return _POLICIES[model]


def run_groups(groups: dict[str, list[Trial]], workers: Workers, label: str, progress: bool = True
               ) -> dict[str, list[Result]]:
    """Every trial of every group through one set of `workers` (each loads the policy once);
    results come back per group, in order, with a progress bar when `progress`."""
    names = [name for name, trials in groups.items() for _ in trials]
    flat = [trial for trials in groups.values() for trial in trials]
    results: dict[str, list[Result]] = {name: [] for name in groups}
    with Progress(label, progress, len(flat)) as bar, workers.open() as backend:
        for name, result in zip(names, backend.map(_run_trial, flat)):
            results[name].append(result)
            bar.stage(name)
            bar.step(isinstance(result, Run) and bool(reached(result)))
    return results


def _run_trial(_context, trial: Trial) -> Result:
    return run_trial(trial)


# ---------------------------------------------------------------- statistics

def summarize(results: list[Result]) -> dict:
    """Success rate (%) over all runs; mean/sd of distance and decisions over the runs that did
    not crash; the crashed runs (counted as failures) by name and error."""
    def mean_sd(values):
        return [round(statistics.fmean(values), 2), round(statistics.pstdev(values), 2)] if values else [None, None]

    n = len(results)
    ran = [r for r in results if isinstance(r, Run)]
    return {"runs": n,
            "success": round(100.0 * sum(bool(reached(r)) for r in ran) / n, 1) if n else None,
            "distance": mean_sd([r.distance for r in ran]),
            "decisions": mean_sd([r.decisions for r in ran]),
            "crashed": [f"{r.trial}: {r.error}" for r in results if isinstance(r, Crash)]}


def _pm(pair) -> str:
    return "-" if pair[0] is None else f"{pair[0]:.1f} ± {pair[1]:.1f}"


def _pct(value) -> str:
    return "-" if value is None else f"{value:.1f}"


def crash_notes(summaries: list[dict]) -> list[str]:
    """Footnotes naming every run that raised (each counted as a failure above)."""
    crashed = [c for s in summaries for c in s["crashed"]]
    if not crashed:
        return []
    return [f"{len(crashed)} run(s) raised an error and count as failures:"] + [f"  {c}" for c in crashed[:10]] + \
        ([f"  ... and {len(crashed) - 10} more (see --json)"] if len(crashed) > 10 else [])


# ---------------------------------------------------------------- Table 7.4 and Fig 7.9

def hydrant_trials(world: str, rng: float, relation, runs: int, known_map: bool, args) -> list[Trial]:
    """`runs` episodes over the thesis' ten sampled environments (run i in environment i mod 10)."""
    return [Trial("hydrant-cone", world, rng, relation, COMMANDS[relation], env_seed=args.seed + i % ENVIRONMENTS,
                  run_seed=args.seed + i, known_map=known_map, model=args.model, max_steps=args.max_steps,
                  **detector_fields(args))
            for i in range(runs)]


def table_7_4(args, sweep_runs: int) -> dict:
    """Every row of Table 7.4 and, with `sweep_runs`, the Fig 7.9 sweep: one pool for all runs."""
    groups: dict[str, list[Trial]] = {}
    for row in THESIS_TABLE_7_4:
        _add_hydrant_groups(groups, ("row", row.world, row.range, row.relation), args.runs, args)
    sweep = [(world, relation, rng) for world, relation in SWEEP_SCENARIOS for rng in SWEEP_RANGES] if sweep_runs else []
    for world, relation, rng in sweep:
        _add_hydrant_groups(groups, ("sweep", world, rng, relation), sweep_runs, args)
    results = run_groups(groups, rollouts.from_args(args), "table7.4", wanted(args.quiet, args.json))

    def measured(key):
        return {"ours": summarize(results[_group(key, "ours")]), "known": summarize(results[_group(key, "known")])}

    rows = [{"world": row.world, "range": row.range, "relation": row.relation, "text": COMMANDS[row.relation],
             **measured(("row", row.world, row.range, row.relation)),
             "thesis": {"success_known": row.thesis_success_known, "success_ours": row.thesis_success_ours,
                        "distance_known": list(row.thesis_distance_known),
                        "distance_ours": list(row.thesis_distance_ours)}}
            for row in THESIS_TABLE_7_4]
    points = [{"world": world, "relation": relation, "range": rng, **measured(("sweep", world, rng, relation))}
              for world, relation, rng in sweep]
    return {"rows": rows, "sweep": points}


def _add_hydrant_groups(groups: dict, key: tuple, runs: int, args) -> None:
    """Ours (`runs` runs) and the known-map baseline (thesis §7.4: ten runs, one per environment)."""
    _, world, rng, relation = key
    groups[_group(key, "ours")] = hydrant_trials(world, rng, relation, runs, False, args)
    groups[_group(key, "known")] = hydrant_trials(world, rng, relation, min(runs, ENVIRONMENTS), True, args)


def _group(key: tuple, condition: str) -> str:
    """A group's name, as the progress bar shows it: "sweep 2H1C 5 m nearest, known map"."""
    part, world, rng, relation = key
    return f"{'sweep ' if part == 'sweep' else ''}{world} {rng:g} m {relation or 'null'}, " \
           f"{'ours' if condition == 'ours' else 'known map'}"


def plot_sweep(points: list[dict], path: str) -> None:
    """Fig 7.9's layout: distance and success against sensing range, one line per scenario and map."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_d, ax_s) = plt.subplots(1, 2, figsize=(10, 4))
    for world, relation in SWEEP_SCENARIOS:
        pts = [p for p in points if p["world"] == world and p["relation"] == relation]
        ranges = [p["range"] for p in pts]
        for cond, style in (("ours", "-o"), ("known", "--s")):
            label = f"{world} '{relation}' {'no prior map (ours)' if cond == 'ours' else 'known map'}"
            ax_d.errorbar(ranges, [p[cond]["distance"][0] for p in pts], yerr=[p[cond]["distance"][1] for p in pts],
                          fmt=style, capsize=3, label=label)
            ax_s.plot(ranges, [p[cond]["success"] for p in pts], style, label=label)
    ax_d.set(xlabel="sensing range (m)", ylabel="distance traveled (m)", title="Distance")
    ax_s.set(xlabel="sensing range (m)", ylabel="success rate (%)", title="Success (stop within 1.5 m)", ylim=(0, 105))
    ax_s.legend(fontsize=7, loc="lower right")
    fig.suptitle("langmap, thesis Fig 7.9 layout: performance vs sensing range")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def format_7_4(result: dict) -> str:
    head = (f"{'World':<6} {'Range':>5} {'Relation':<9} | {'Success %':^31} | {'Distance (m)':^55}\n"
            f"{'':<6} {'(m)':>5} {'':<9} | {'Known':>7} {'Ours':>7} {'Th.Known':>8} {'Th.Ours':>7} | "
            f"{'Known':>12} {'Ours':>12} {'Th.Known':>12} {'Th.Ours':>13}")
    lines = [head, "-" * len(head.splitlines()[1])]
    for r in result["rows"]:
        t = r["thesis"]
        lines.append(f"{r['world']:<6} {r['range']:>5.1f} {r['relation'] or 'null':<9} | "
                     f"{_pct(r['known']['success']):>7} {_pct(r['ours']['success']):>7} "
                     f"{t['success_known']:>8.1f} {t['success_ours']:>7.1f} | "
                     f"{_pm(r['known']['distance']):>12} {_pm(r['ours']['distance']):>12} "
                     f"{_pm(t['distance_known']):>12} {_pm(t['distance_ours']):>13}")
    lines.append(f"Th.* = published in the thesis, Table 7.4 (reference only). Ours: {result['runs']} runs per row "
                 f"over {min(result['runs'], ENVIRONMENTS)} sampled environments; known map: one run per environment. "
                 f"Success = stopped within {SUCCESS_RADIUS_M} m of the intended hydrant.")
    lines += crash_notes([r[c] for r in result["rows"] for c in ("ours", "known")] +
                         [p[c] for p in result.get("sweep", []) for c in ("ours", "known")])
    return "\n".join(lines)


# ---------------------------------------------------------------- Table 7.5

CONDITIONS_7_5 = (("known map", True, True), ("with language", False, True), ("without language", False, False))


def table_7_5(args) -> dict:
    groups = {name: [Trial("office-kitchen", "", None, None, KITCHEN_COMMAND, env_seed=args.seed + i % ENVIRONMENTS,
                           run_seed=args.seed + i, known_map=known_map, language_prior=language_prior,
                           model=args.model, max_steps=args.max_steps, **detector_fields(args))
                     for i in range(args.runs)]
              for name, known_map, language_prior in CONDITIONS_7_5}
    results = run_groups(groups, rollouts.from_args(args), "table7.5", wanted(args.quiet, args.json))
    return {"rows": [{"algorithm": name, **summarize(results[name]), "thesis": THESIS_TABLE_7_5[name]}
                     for name, _, _ in CONDITIONS_7_5]}


def format_7_5(result: dict) -> str:
    head = (f"{'Algorithm':<17} | {'Success %':>9} {'Distance (m)':>13} {'Decisions':>12} | "
            f"{'Th.Distance':>12} {'Th.Time (s)':>12}")
    lines = [head, "-" * len(head)]
    for r in result["rows"]:
        lines.append(f"{r['algorithm']:<17} | {_pct(r['success']):>9} {_pm(r['distance']):>13} "
                     f"{_pm(r['decisions']):>12} | {_pm(r['thesis']['distance']):>12} {_pm(r['thesis']['time']):>12}")
    lines.append(f'Command: "{KITCHEN_COMMAND}". Th.* = published in the thesis, Table 7.5 (reference only; its time '
                 f"is simulated seconds, ours counts decisions). {result['runs']} runs per condition.")
    lines += crash_notes(result["rows"])
    return "\n".join(lines)


# ---------------------------------------------------------------- the command

def refused(args) -> bool:
    """Whether the trial flags cannot run (saying why on stderr): the bench then exits 2."""
    if args.runs < 1 or args.jobs < 1 or (args.max_steps is not None and args.max_steps < 1):
        print(f"langmap {args.command}: --runs, --jobs and --max-steps must be at least 1", file=sys.stderr)
        return True
    try:
        rollouts.from_args(args)
        detector.faults_from_args(args)
    except (rollouts.BackendError, ValueError) as exc:
        print(f"langmap {args.command}: {exc}", file=sys.stderr)
        return True
    return False


def run(args) -> int:
    if refused(args):
        return 2
    started = time.monotonic()
    if args.command.endswith("table7.4"):
        sweep_runs = args.sweep_runs if args.sweep_runs is not None else max(5, args.runs // 5)
        result = table_7_4(args, max(0, sweep_runs))
        if result["sweep"]:
            plot_sweep(result["sweep"], args.plot)
            result.update(sweep_runs=sweep_runs, plot=args.plot)
        text = format_7_4
    else:
        result = table_7_5(args)
        text = format_7_5
    result.update(runs=args.runs, seed=args.seed, wall_time_s=round(time.monotonic() - started, 1))
    if args.json:
        print(json.dumps(result))
    else:
        print(text(result))
        if result.get("plot"):
            print(f"Fig 7.9 sweep ({result['sweep_runs']} runs per point): {result['plot']}")
        print(f"wall time {result['wall_time_s']:.0f} s")
    return 0
