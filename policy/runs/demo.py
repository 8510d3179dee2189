"""`langmap demo` (what `make demo` runs): the hydrant behind one of two cones (thesis §7.3, Fig 7.6).

It generates the thesis' two-cone one-hydrant world (1H2C) with a fixed seed, follows
"go to the hydrant behind the cone" with every part a Zenoh peer in this process (the
same code as `langmap follow`), prints the story of the run and writes demo.png.
"""

from __future__ import annotations

import importlib
import json
import sys
import threading

from bridge.sim.worlds import hydrant_cone

from .follow import FollowError, add_run_arguments, follow_world
from .record import outcome, reached
from .story import summary, tell

DEMO_TEXT = "go to the hydrant behind the cone"
DEMO_WORLD = "1H2C"    # thesis Table 7.2/7.4 row 3: two cones, one hydrant
DEMO_RANGE = 3.0       # m, the thesis' 1H2C sensing range
# World seed 3: the first cone the robot sees hides no hydrant, so the run shows the thesis'
# Fig 7.6 behaviour (hypotheses behind both cones, the wrong one ruled out, the hydrant found
# behind the other), and its 35 m / 8 decisions sit near the middle of world seeds 1-10 with
# the shipped model (6.8-249 m, median about 30 m). Over many worlds: `langmap bench table7.4`.
DEMO_SEED = 3


def configure(parser, command: str) -> None:
    parser.add_argument("--out", default="demo.png", help="picture of the run (default %(default)s)")
    parser.add_argument("--world-seed", type=int, default=DEMO_SEED,
                        help="seed of the generated world (default %(default)s)")
    parser.add_argument("--range", type=float, default=DEMO_RANGE, help="sensing range in m (default %(default)s)")
    add_run_arguments(parser)


def demo_world(seed: int = DEMO_SEED, sensor_range: float = DEMO_RANGE):
    return hydrant_cone.generate(DEMO_WORLD, seed=seed, sensor_range=sensor_range, relation="behind")


def run(args) -> int:
    # the picture's module (matplotlib, half a second) loads while the peers wait on each other
    threading.Thread(target=importlib.import_module, args=(f"{__package__}.picture",), daemon=True).start()
    try:
        world = demo_world(args.world_seed, args.range)
        result, sim = follow_world(world, DEMO_TEXT, robot=args.robot, seed=args.seed, model=args.model,
                                   known_map=args.known_map, language_prior=not args.no_language_prior,
                                   max_steps=args.max_steps, timeout=args.timeout, config=args.config)
    except (FollowError, ValueError, OSError) as exc:  # a missing peer, a bad model file, ...
        print(f"langmap demo: {exc}", file=sys.stderr)
        return 1
    from .picture import draw_run

    draw_run(world, result, args.out)
    if args.json:
        print(json.dumps({**outcome(result), "picture": args.out}))
        return 0
    print(f"World: {DEMO_WORLD} (seed {args.world_seed}), sensing range {args.range:g} m; "
          "every part ran as a Zenoh peer in this process.")
    print("\n".join(tell(result)))
    print(summary(result))
    print(f"The hydrant was {'REACHED' if reached(result) else 'NOT reached'}. Picture: {args.out}")
    return 0
