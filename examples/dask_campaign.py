#!/usr/bin/env python3
"""Spread the shards of an ElektRail campaign over a dask.distributed cluster.

    python examples/dask_campaign.py [SCENARIO.toml] --out DIR \
        [--scheduler ADDRESS] [--shards N] [--workers 2] [--elektrail PATH]

Each dask task runs one shard of the CLI,
``elektrail campaign SCENARIO --shard K/N --out WORK/shard-K --resume --threads 1 --quiet``,
then this script merges the shard directories with ``elektrail merge``: the
merged DIR is byte-for-byte what a single ``elektrail campaign SCENARIO --out
DIR`` writes (every sample's seed comes from the master seed and its index).

* No --scheduler: a LocalCluster of --workers single-threaded worker processes.
* --scheduler tcp://host:8786: an existing cluster (dask-scheduler/dask-worker,
  dask-jobqueue, Kubernetes, ...). The elektrail binary, the scenario file and
  the work directory must then be reachable under the same paths from every
  worker (a shared file system), since each task runs the CLI there.
* Tasks use --resume, so a task that dask reruns (a worker lost) continues the
  shard's chunks instead of repeating or double-counting them.
* No SCENARIO (or "-"): the built-in default scenario.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path


def find_elektrail(given):
    if given:
        return str(Path(given).resolve())
    env = os.environ.get("ELEKTRAIL_BIN")
    if env:
        return env
    here = Path(__file__).resolve().parent.parent / "target" / "release" / "elektrail"
    if here.exists():
        return str(here)
    found = shutil.which("elektrail")
    if found:
        return found
    sys.exit("error: elektrail binary not found: build it (cargo build --release) or pass --elektrail PATH")


def run_shard(elektrail, scenario, work, k, n, threads):
    """One dask task: shard k of n, in its own directory. Returns (k, seconds, stdout)."""
    out = Path(work) / f"shard-{k}-of-{n}"
    cmd = [elektrail, "campaign"]
    if scenario:
        cmd.append(scenario)
    cmd += ["--out", str(out), "--shard", f"{k}/{n}", "--resume", "--threads", str(threads), "--quiet"]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"shard {k}/{n} failed (exit {p.returncode}): {p.stderr.strip()}")
    return k, time.monotonic() - t0, p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenario", nargs="?", default=None, help="scenario TOML (default: the built-in one)")
    ap.add_argument("--out", required=True, help="merged output directory")
    ap.add_argument("--scheduler", default=None, help="address of a running dask scheduler (default: a LocalCluster)")
    ap.add_argument("--shards", type=int, default=None, help="number of shards (default: 2 x workers)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    ap.add_argument("--threads-per-shard", type=int, default=1, help="--threads of each shard's CLI (default 1)")
    ap.add_argument("--work", default=None, help="directory for the shard outputs (default: OUT.shards)")
    ap.add_argument("--elektrail", default=None, help="path of the elektrail binary")
    a = ap.parse_args()
    if a.shards is not None and a.shards < 1:
        ap.error(f"--shards {a.shards}: must be >= 1 (omit it for 2 x workers)")

    from dask.distributed import Client, LocalCluster

    elektrail = find_elektrail(a.elektrail)
    scenario = None if a.scenario in (None, "-") else str(Path(a.scenario).resolve())
    out = Path(a.out).resolve()
    work = Path(a.work).resolve() if a.work else out.with_name(out.name + ".shards")
    work.mkdir(parents=True, exist_ok=True)

    if a.scheduler:
        client = Client(a.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        n_workers = max(1, len(client.scheduler_info()["workers"]))
        n = a.shards if a.shards is not None else 2 * n_workers
        print(f"{n} shards on {n_workers} dask workers ({a.scheduler or 'LocalCluster'})", flush=True)
        t0 = time.monotonic()
        futures = client.map(run_shard, [elektrail] * n, [scenario] * n, [str(work)] * n,
                             range(1, n + 1), [n] * n, [a.threads_per_shard] * n, pure=False)
        for k, secs, _ in client.gather(futures):
            print(f"  shard {k}/{n} done in {secs:.1f} s", flush=True)
        print(f"all shards in {time.monotonic() - t0:.1f} s", flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    dirs = [str(work / f"shard-{k}-of-{n}") for k in range(1, n + 1)]
    p = subprocess.run([elektrail, "merge", *dirs, "--out", str(out)], capture_output=True, text=True)
    sys.stdout.write(p.stdout)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        sys.exit(p.returncode)


if __name__ == "__main__":
    main()
