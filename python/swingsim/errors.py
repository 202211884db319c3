"""The exceptions of `swingsim`: each carries the message the `swingsim` command line prints
for the same input, on one line."""

from __future__ import annotations

import os
from typing import Optional


class SwingsimError(Exception):
    """Every failure of a `swingsim` call."""


class InputError(SwingsimError, ValueError):
    """Bad input: a setting out of range, an unknown shaft, timings that are not a swing's (the
    command line exits with 2)."""


class ModelError(InputError):
    """A model or shaft file that cannot be read or is invalid.

    `file` is the file and `path` the JSON path of the offending value (`$` for the whole
    file; for a bend profile, the column)."""

    def __init__(self, message: str, file: "os.PathLike[str] | str", path: str) -> None:
        super().__init__(message)
        self.file = os.fspath(file)
        self.path = path


class RunError(SwingsimError, RuntimeError):
    """A run that failed: no feasible swing, an impact or flight that failed (the command line
    exits with 1)."""


class SwingError(RunError):
    """A swing that failed while it was flown (no impact, the integration failed).

    `time_s` is the simulated time at which it failed (the time limit for no impact), or
    `None` when it has none."""

    def __init__(self, message: str, time_s: Optional[float]) -> None:
        super().__init__(message)
        self.time_s = time_s
