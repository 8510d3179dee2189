"""`langmap mapper`: the Zenoh shell around `Mapper` (DESIGN.md wire contract).

Subscribes to the robot's observations and the language annotations, publishes the
distribution after every update and answers map queries. All Zenoh work stays here and in
bridge.session; each handler decodes, folds under one lock and publishes — a bad message
raises, bridge.session reports it on `errors`, and the map is unchanged.
"""

from __future__ import annotations

import json
import logging
import threading

from bridge import keys
from bridge.messages import Annotations, Observation
from bridge.session import HUB_ENDPOINT, Peer

from .config import load_config
from .core import Mapper

log = logging.getLogger(__name__)


class MapperService:
    """The mapper on one Peer: handlers for both inputs and the map queryable."""

    def __init__(self, peer: Peer, config=None, seed: int = 0, language_prior: bool = True):
        config = load_config(config)
        config["language_prior"] = bool(language_prior)
        self.mapper = Mapper(config, seed)
        self.peer = peer
        self.closed = False
        self.lock = threading.Lock()
        robot = peer.robot
        self.out_key = keys.map_distribution(robot)
        peer.subscribe(keys.observations(robot), self.on_observation)
        peer.subscribe(keys.annotations(robot), self.on_annotations)
        peer.queryable(keys.map_query(robot), self.answer)
        peer.status("ready", particles=len(self.mapper.particles))

    def on_observation(self, key: str, payload: bytes) -> None:
        obs = Observation.from_json(payload)
        with self.lock:
            if self.closed or obs.seq == self.mapper.observation_seq:
                return   # the robot republishes its latest observation while idle
            dist = self.mapper.fold_observation(obs)
        self.peer.put(self.out_key, dist)

    def on_annotations(self, key: str, payload: bytes) -> None:
        annotations = Annotations.from_json(payload)
        with self.lock:
            if self.closed:
                return
            dist = self.mapper.fold_annotations(annotations)
        self.peer.put(self.out_key, dist)

    def answer(self, key: str, parameters: dict):
        """`langmap/<robot>/map`: the whole distribution, `label=<l>`, or `summary`."""
        unknown = set(parameters) - {"label", "summary"}
        if unknown:
            raise ValueError(f"parameters: unknown {', '.join(sorted(unknown))} (use label=<label> or summary)")
        with self.lock:
            if "summary" in parameters:
                return json.dumps(self.mapper.summary())
            if "label" in parameters:
                return json.dumps(self.mapper.label_view(parameters["label"]))
            return self.mapper.distribution()

    def close(self) -> None:
        """Stop folding (the Peer owns and later undeclares the subscriptions)."""
        with self.lock:
            if self.closed:
                return
            self.closed = True
        self.peer.status("stopped")


def serve(peer: Peer, config=None, seed: int = 0, language_prior: bool = True) -> MapperService:
    return MapperService(peer, config, seed, language_prior)


def configure(parser, command: str) -> None:
    parser.add_argument("--seed", type=int, default=0, help="random seed (default %(default)s)")
    parser.add_argument("--particles", type=int, default=None, help="map particles (default: configs/mapper.yaml)")
    parser.add_argument("--no-language-prior", action="store_true",
                        help="do not hypothesize from language (annotations only set command_id)")
    parser.add_argument("--map-config", default=None, metavar="YAML",
                        help="mapper parameters overriding configs/mapper.yaml")


def run(args) -> int:
    config = load_config(args.map_config)
    if args.particles is not None:
        config["particles"] = args.particles
    listen = args.listen if args.listen is not None else [HUB_ENDPOINT]
    with Peer.from_args("mapper", args, listen=listen) as peer:
        service = serve(peer, config, args.seed, not args.no_language_prior)
        print(f"mapper: {len(service.mapper.particles)} particles, listening on {', '.join(listen)}; "
              f"stream {service.out_key}; Ctrl-C to stop", flush=True)
        try:
            threading.Event().wait()
        except KeyboardInterrupt:
            pass
        finally:
            service.close()
    return 0
