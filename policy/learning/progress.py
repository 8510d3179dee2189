"""Progress bars for long work (`train`, `eval`, `bench`): rollouts done, running success, ETA.

Drawn on stderr with tqdm, and only for a person watching: off with `--quiet`, under `--json`,
and whenever stdout or stderr is not a terminal (a log file or a pipe gets the results alone).
"""

from __future__ import annotations

import sys

from tqdm import tqdm


def wanted(quiet: bool = False, json: bool = False) -> bool:
    return not quiet and not json and sys.stdout.isatty() and sys.stderr.isatty()


class Progress:
    """One bar over `total` episodes; `step(success)` after each, `stage(text)` names what runs now."""

    def __init__(self, label: str, enabled: bool, total: int = 0):
        self.bar = tqdm(total=total, desc=label, unit="run", disable=not enabled, file=sys.stderr,
                        dynamic_ncols=True, leave=False)
        self.stage_text = ""
        self.done = 0
        self.successes = 0.0

    def add(self, total: int) -> None:
        """More episodes to come than the bar knew of (a phase whose size is known only once it starts)."""
        self.bar.total = (self.bar.total or 0) + int(total)
        self.bar.refresh()

    def stage(self, text: str) -> None:
        """A new stage (an iteration, a configuration): the running success rate starts over."""
        self.stage_text, self.done, self.successes = text, 0, 0.0
        self.bar.set_postfix_str(text, refresh=True)

    def step(self, success: float) -> None:
        self.done += 1
        self.successes += float(success)
        self.bar.set_postfix_str(f"{self.stage_text} success {self.successes / self.done:.0%}", refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def quiet_argument(parser) -> None:
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
