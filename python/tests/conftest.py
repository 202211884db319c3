"""Shared by the tests: the `swingsim` command line the bindings are checked against, and a
bitwise comparison of JSON-like values."""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _cli_path() -> Path:
    given = os.environ.get("SWINGSIM_CLI")
    if given:
        # Resolved now: some tests run the command from another directory.
        return Path(given).resolve()
    targets = [Path(os.environ["CARGO_TARGET_DIR"]).resolve()] if "CARGO_TARGET_DIR" in os.environ else []
    targets.append(REPO / "target")
    for target in targets:
        for profile in ("release", "debug"):
            candidate = target / profile / "swingsim"
            if candidate.is_file():
                return candidate
    found = shutil.which("swingsim")
    if found:
        return Path(found)
    raise RuntimeError(
        "no swingsim binary: build it (cargo build -p runtime --bin swingsim) or set SWINGSIM_CLI"
    )


class Cli:
    """Runs `swingsim` in the repository, as the README does."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def run(self, *args: str, cwd: Path = REPO) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.path), *args], cwd=cwd, capture_output=True, text=True, check=False
        )

    def json(self, *args: str, cwd: Path = REPO):
        done = self.run(*args, "--json", cwd=cwd)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)

    def json_lines(self, *args: str, cwd: Path = REPO):
        done = self.run(*args, "--json", cwd=cwd)
        assert done.returncode == 0, done.stderr
        return [json.loads(line) for line in done.stdout.splitlines()]

    def error(self, *args: str, cwd: Path = REPO) -> str:
        """The message of a failing command (without `error: `)."""
        done = self.run(*args, cwd=cwd)
        assert done.returncode != 0, done.stdout
        line = done.stderr.strip().splitlines()[-1]
        assert line.startswith("error: "), done.stderr
        return line[len("error: ") :]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_cli_path())


def assert_bitwise(actual, expected, where: str = "$") -> None:
    """Equal values, floats bit for bit (-0.0 is not 0.0), dicts as sets of keys."""
    if isinstance(expected, float):
        assert isinstance(actual, float), f"{where}: {actual!r} is not a float"
        same = actual.hex() == expected.hex() or (math.isnan(actual) and math.isnan(expected))
        assert same, f"{where}: {actual!r} != {expected!r}"
    elif isinstance(expected, dict):
        assert isinstance(actual, dict), f"{where}: {type(actual).__name__} is not a dict"
        assert sorted(actual) == sorted(expected), f"{where}: keys differ"
        for key, value in expected.items():
            assert_bitwise(actual[key], value, f"{where}.{key}")
    elif isinstance(expected, list):
        assert isinstance(actual, list) and len(actual) == len(expected), f"{where}: length"
        for k, (a, e) in enumerate(zip(actual, expected)):
            assert_bitwise(a, e, f"{where}[{k}]")
    else:
        assert type(actual) is type(expected) and actual == expected, f"{where}: {actual!r}"


def without_series(swing: dict) -> dict:
    return {k: v for k, v in swing.items() if k != "series"}
