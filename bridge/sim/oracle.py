"""`langmap oracle`: a simulated person on the wire, answering the policy's questions.

The shell of `answering.Oracle`: each `langmap.question/1` on the question key is answered on the
answer key from the world file's goal, the object the direction means; a question it cannot tell
(no goal, no option near it) is left for the policy's wait to run out.
"""

from __future__ import annotations

import sys

from bridge import keys
from bridge.messages import Answer, Question
from bridge.session import Peer, StopSignal

from .answering import Oracle
from .world import World, load_world


class OracleServer:
    """Answers questions on a Peer; `.answered` lists (question_id, text) in order."""

    def __init__(self, peer: Peer, world: World):
        self.peer, self.oracle = peer, Oracle(world)
        self.answered: list[tuple[str, str]] = []
        peer.subscribe(keys.question(peer.robot), self._on_question)

    def _on_question(self, key: str, payload: bytes) -> None:
        question = Question.from_json(payload)      # a WireError is reported on errors by the Peer
        text = self.oracle(question)
        if text is None:
            self.peer.status("no_answer", question_id=question.question_id, command_id=question.command_id)
            return
        self.peer.put(keys.answer(self.peer.robot),
                      Answer(question_id=question.question_id, text=text, command_id=question.command_id))
        self.answered.append((question.question_id, text))


def serve(peer: Peer, world: World) -> OracleServer:
    return OracleServer(peer, world)


def configure(parser, command: str) -> None:
    parser.add_argument("--world", required=True, help="world file (YAML) whose goal is the object meant")


def run(args) -> int:
    try:
        world = load_world(args.world)
    except ValueError as exc:
        print(f"langmap oracle: {exc}", file=sys.stderr)
        return 2
    stop = StopSignal()
    with Peer.from_args("oracle", args) as peer:
        serve(peer, world)
        print(f"oracle: answering {keys.question(args.robot)} on {keys.answer(args.robot)} "
              f"from world {world.name!r}'s goal", flush=True)
        stop.wait()
    return 0
