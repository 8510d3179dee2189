"""`langmap router`: zenoh's own router mode, the one point a fleet of robots connects through.

Configured from `configs/router.json5`. With `--fleet-credentials`, each `user:password` line is
one robot: its id is its user name, every peer of that robot authenticates as it, and the
router's ACL (bridge.access.fleet_section) lets each robot send and receive only under
`langmap/<robot>/` (docs/reliability.md, "A fleet"). The robots' peers run in client mode
(`--config configs/client.json5`), so the router sees, and filters, everything they say.
"""

from __future__ import annotations

import secrets
import signal
import sys
import threading

from .access import credential_users, fleet_section
from .config import config_path
from .session import Credentials, Peer, tls_from_args

DEFAULT_CONFIG = config_path("router.json5")


def open_router(listen=None, fleet_credentials=None, config=None, tls=None) -> Peer:
    """The router as a tokenless Peer; with `fleet_credentials`, authenticated and isolating robots."""
    credentials = access = None
    if fleet_credentials:
        robots = credential_users(fleet_credentials)
        # the router only accepts connections: its own name and password are never presented
        credentials = Credentials("router", secrets.token_hex(16), str(fleet_credentials))
        access = fleet_section(robots)
    return Peer("router", config=config or DEFAULT_CONFIG, listen=listen, connect=[], credentials=credentials,
                access=access, token=False, tls=tls)


def configure(parser, command: str) -> None:
    parser.add_argument("--fleet-credentials", default=None, metavar="FILE",
                        help="'robot:password' lines: each robot id a user confined to langmap/<robot>/")


def run(args) -> int:
    done = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: done.set())
    try:
        router = open_router(args.listen, args.fleet_credentials, args.config, tls_from_args(args))
    except (OSError, ValueError) as exc:
        print(f"langmap router: {exc}", file=sys.stderr)
        return 2
    with router:
        print(f"router: listening on {', '.join(args.listen or ['configs/router.json5'])}"
              + (f"; robots confined to their keys ({args.fleet_credentials})" if args.fleet_credentials else ""),
              flush=True)
        try:
            done.wait()
        except KeyboardInterrupt:
            pass
    return 0
