"""The Python test scripts' tally of checks: each check prints a line
("ok   what" or "FAIL what") at once, and the failed ones are kept so that
the script can end with a non-zero status."""
from __future__ import annotations


class Checks:
    def __init__(self) -> None:
        self.failures: list[str] = []

    def __call__(self, ok: bool, what: str) -> None:
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            self.failures.append(what)
