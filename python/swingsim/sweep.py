"""Sweeps on a Ray cluster: the jobs of a `swingsim sweep` file run as Ray tasks, one task a
job, on a local Ray when no address is given. Each result line is the one `swingsim sweep`
writes for the job, appended to the results file as its task finishes, so the results file
is the command line's, and a rerun (of either) skips the ids already in it.

    python -m swingsim.sweep JOBS.jsonl --out RESULTS.jsonl [--address ray://HEAD:10001]

Relative paths in the jobs (shaft and model files) are the driver's: each task runs in the
driver's working directory when its machine has one of that name, as on one machine or a
shared file system.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass
from typing import Optional, Tuple

from . import _native
from .errors import SwingsimError

# Tasks in flight per CPU of the cluster: enough to keep every CPU busy while the driver
# writes lines, few enough that a study of a million jobs is not a million pending tasks.
IN_FLIGHT_PER_CPU = 4


@dataclass(frozen=True)
class Summary:
    """What a sweep did: its jobs, how many ran (and failed), how many were skipped as
    already in the results file, its wall time and the CPUs of the cluster."""

    jobs: int
    ran: int
    failed: int
    skipped: int
    wall_s: float
    cpus: int

    def __str__(self) -> str:
        rate = self.ran / max(self.wall_s, sys.float_info.min)
        return (
            f"{self.jobs} jobs: {self.ran} ran ({self.failed} failed), {self.skipped} skipped "
            f"in {self.wall_s:.1f} s: {rate:.2f} optimisations per second on {self.cpus} CPU(s)"
        )


def _run_job(cwd: str, jobs: str, line: int, job_id: str, spec: str) -> Tuple[str, bool]:
    if os.path.isdir(cwd):
        os.chdir(cwd)
    return _native.sweep_job(jobs, line, job_id, spec)


def run(
    jobs: "os.PathLike[str] | str",
    out: "os.PathLike[str] | str",
    *,
    address: Optional[str] = None,
    num_cpus: Optional[int] = None,
    progress: bool = True,
) -> Summary:
    """Runs the jobs of the file `jobs` not yet in the results file `out` as Ray tasks and
    appends each one's result line to `out` as it finishes.

    `address` is a Ray cluster's (`ray://HEAD:10001`, or `auto`); without one, the Ray
    already initialised in this process, else a local Ray with `num_cpus` CPUs (all by
    default). Each task takes one CPU and runs its optimisation on one thread. A bad jobs or
    results file raises `InputError` before any job runs; a job that fails gives an error
    line, as with `swingsim sweep`."""
    import ray

    jobs, out = os.fspath(jobs), os.fspath(out)
    entries = _native.sweep_jobs(jobs)
    done = set(_native.sweep_finished(jobs, out))
    pending = [e for e in entries if e[1] not in done]
    started = not ray.is_initialized()
    if started:
        options = {"num_cpus": num_cpus} if address is None else {}
        ray.init(
            address=address,
            runtime_env={"env_vars": {"RAYON_NUM_THREADS": "1"}},
            include_dashboard=False,
            logging_level="warning",
            **options,
        )
    try:
        cpus = int(ray.cluster_resources().get("CPU", 1))
        task = ray.remote(num_cpus=1)(_run_job)
        failed = 0
        clock = time.monotonic()
        with open(out, "ab", buffering=0) as results, _bar(len(pending), progress) as bar:
            queue = iter(pending)
            in_flight = []
            window = max(1, IN_FLIGHT_PER_CPU * cpus)
            while True:
                for line, job_id, spec in queue:
                    in_flight.append(task.remote(os.getcwd(), jobs, line, job_id, spec))
                    if len(in_flight) >= window:
                        break
                if not in_flight:
                    break
                ready, in_flight = ray.wait(in_flight, num_returns=1)
                for ref in ready:
                    text, bad = ray.get(ref)
                    # One write a line: a driver killed at any moment leaves whole lines, or
                    # a partial last one that the next run removes.
                    results.write((text + "\n").encode("utf-8"))
                    failed += bad
                    bar.update(1)
        wall = time.monotonic() - clock
    finally:
        if started:
            ray.shutdown()
    return Summary(len(entries), len(pending), failed, len(entries) - len(pending), wall, cpus)


class _NoBar:
    def __enter__(self) -> "_NoBar":
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def update(self, n: int) -> None:
        return None


def _bar(total: int, shown: bool):
    if not shown:
        return _NoBar()
    try:
        from tqdm import tqdm
    except ImportError:
        return _NoBar()
    return tqdm(total=total, unit="job", file=sys.stderr)


def main(argv: Optional[list] = None) -> int:
    """`python -m swingsim.sweep JOBS --out RESULTS [--address ADDRESS] [--num-cpus N]`."""
    parser = argparse.ArgumentParser(
        prog="python -m swingsim.sweep",
        description="Run a swingsim sweep's jobs as Ray tasks; results as `swingsim sweep`'s.",
    )
    parser.add_argument("jobs", help="the jobs file (one JSON object a line, as swingsim sweep)")
    parser.add_argument("--out", required=True, help="the results file, appended to")
    parser.add_argument("--address", help="a Ray cluster (ray://HEAD:10001); default: local")
    parser.add_argument("--num-cpus", type=int, help="CPUs of a local Ray (default: all)")
    args = parser.parse_args(argv)
    try:
        summary = run(args.jobs, args.out, address=args.address, num_cpus=args.num_cpus)
    except SwingsimError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2 if isinstance(e, ValueError) else 1
    print(summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
