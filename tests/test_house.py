"""The house rule of the wire: bridge/session.py alone imports zenoh and holds a Zenoh session.

Every other module, tests included, goes through `bridge.session.Peer`, so the wire's rules
(callbacks only enqueue, puts wait for a reader, replies decoded to bytes) live in one place.
"""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("bridge", "mapper", "language", "policy", "tests")
THE_WIRE = ROOT / "bridge" / "session.py"


def violations(source: str, name: str) -> list[str]:
    """`name:line: what` for each zenoh import and each `.session` attribute in `source`."""
    found = []
    for node in ast.walk(ast.parse(source, name)):
        if isinstance(node, ast.Import):
            modules = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            modules = [node.module or ""] if node.level == 0 else []
        else:
            modules = []
        found += [(node.lineno, f"imports {m}") for m in modules if m.split(".")[0] == "zenoh"]
        # `bridge.session` the module is fine; any other object's `.session` is a Zenoh session
        if isinstance(node, ast.Attribute) and node.attr == "session" \
                and not (isinstance(node.value, ast.Name) and node.value.id == "bridge"):
            found.append((node.lineno, "uses .session"))
    return [f"{name}:{line}: {what}" for line, what in sorted(found)]


def test_the_checker_names_the_file_and_line_of_each_breach():
    source = "import os\nimport zenoh.handlers\nfrom zenoh import Config\nx = peer.session.get('k')\n" \
             "import bridge.session\ny = bridge.session.Peer\nfrom . import zenoh_helpers\n"
    assert violations(source, "m.py") == ["m.py:2: imports zenoh.handlers", "m.py:3: imports zenoh",
                                          "m.py:4: uses .session"]


def test_only_bridge_session_touches_zenoh():
    found = []
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            if path != THE_WIRE:
                found += violations(path.read_text(), str(path.relative_to(ROOT)))
    assert not found, "go through bridge.session.Peer instead:\n" + "\n".join(found)
