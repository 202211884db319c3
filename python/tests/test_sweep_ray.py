"""Sweeps as Ray tasks against `swingsim sweep`: the same result lines, and a driver killed
part-way leaves a results file whose rerun runs only the rest."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")

import swingsim.sweep  # noqa: E402

# Twelve cheap jobs: the rigid club (a fraction of a second each) for golfers of eleven
# strengths and both goals, and one job the CLI refuses, whose error line must match too.
JOBS = [
    {"id": f"rigid-{k:02}", "shaft": "rigid", "strength": 0.8 + 0.05 * k,
     "goal": "carry" if k % 3 == 0 else "clubhead"}
    for k in range(11)
] + [{"id": "wood", "shaft": "wood"}]


@pytest.fixture(scope="module")
def cluster():
    ray.init(
        num_cpus=2,
        runtime_env={"env_vars": {"RAYON_NUM_THREADS": "1"}},
        include_dashboard=False,
        logging_level="warning",
    )
    yield ray.get_runtime_context().gcs_address
    ray.shutdown()


@pytest.fixture(scope="module")
def study(tmp_path_factory, cli):
    """The jobs file, and the CLI's results for it, sorted by id."""
    root = tmp_path_factory.mktemp("sweep")
    (root / "jobs.jsonl").write_text("".join(json.dumps(j) + "\n" for j in JOBS))
    done = cli.run("sweep", "jobs.jsonl", "--out", "cli.jsonl", cwd=root)
    assert done.returncode == 0, done.stderr
    return root, sorted_lines(root / "cli.jsonl")


def sorted_lines(path: Path) -> list:
    lines = path.read_bytes().splitlines(keepends=True)
    return sorted(lines, key=lambda line: json.loads(line)["id"])


def test_ray_gives_the_cli_s_lines(cluster, study, monkeypatch):
    root, expected = study
    monkeypatch.chdir(root)
    summary = swingsim.sweep.run("jobs.jsonl", "ray.jsonl", progress=False)
    assert (summary.jobs, summary.ran, summary.failed, summary.skipped) == (12, 12, 1, 0)
    assert sorted_lines(root / "ray.jsonl") == expected
    again = swingsim.sweep.run("jobs.jsonl", "ray.jsonl", progress=False)
    assert (again.ran, again.skipped) == (0, 12)
    assert sorted_lines(root / "ray.jsonl") == expected


def test_a_killed_sweep_finishes_the_rest_on_rerun(cluster, study):
    root, expected = study
    out = root / "killed.jsonl"
    driver = subprocess.Popen(
        [sys.executable, "-m", "swingsim.sweep", "jobs.jsonl", "--out", out.name,
         "--address", cluster],
        cwd=root, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
    )
    deadline = time.monotonic() + 120
    while not (out.exists() and out.read_bytes().count(b"\n") >= 3):
        assert driver.poll() is None, driver.stderr.read().decode()
        assert time.monotonic() < deadline, "no result lines within two minutes"
        time.sleep(0.02)
    os.kill(driver.pid, signal.SIGKILL)
    driver.wait()
    before = out.read_bytes()
    finished = before.count(b"\n")
    assert 3 <= finished < len(JOBS), "the driver was killed after the last job"
    rerun = subprocess.run(
        [sys.executable, "-m", "swingsim.sweep", "jobs.jsonl", "--out", out.name,
         "--address", cluster],
        cwd=root, capture_output=True, text=True, check=False,
    )
    assert rerun.returncode == 0, rerun.stderr
    complete = before[: before.rfind(b"\n") + 1]
    after = out.read_bytes()
    # The finished lines stay as they were, and only the others were run.
    assert after.startswith(complete)
    assert f"{len(JOBS) - finished} ran" in rerun.stdout and f"{finished} skipped" in rerun.stdout
    assert sorted_lines(out) == expected
