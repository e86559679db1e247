"""A real Dask cluster, not a LocalCluster: `dask scheduler` and `dask worker` processes of the
installed package (tests/core/installed.py) on loopback, and `ovp plan --scheduler` against them.

The plan on the cluster is byte-identical to the plan in-process; a worker killed mid-run still
gives the same files (its zone re-runs on the other worker) or one error line and no output; a
worker with another ovp-planner version is refused at connect, in one line naming both versions.
"""

from __future__ import annotations

import filecmp
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
from ovp_planner.core.parallel import have_dask

from . import installed as inst
from . import sites

pytestmark = [pytest.mark.slow, pytest.mark.skipif(not have_dask(), reason="Dask distributed is not installed")]

#: a quick plan (coarse points, 50 m views) of a generated town of 50 buildings on two drones:
#: two zones of about 10 s each on one worker
TOWN = dict(n_target=50, seed=1)
QUICK = ["--distance", "50", "--overlap", "0.8", "--constraint-spacing", "6", "--evaluation-spacing", "6",
         "--drones", "2", "--seed", "7", "--formats", "kml,wpml,plan,wpl", "-q"]
#: every wait on the cluster's processes is bounded
START_TIMEOUT = 120
PLAN_TIMEOUT = 900
#: what a worker started with it reports as its ovp-planner version
FAKE_VERSION = "0.0.0+other"
FAKE_PRELOAD = f'''"""Dask worker preload: this worker claims ovp-planner {FAKE_VERSION}."""
from importlib import metadata

_real = metadata.version


def _version(name):
    return {FAKE_VERSION!r} if name == "ovp-planner" else _real(name)


metadata.version = _version
'''


@pytest.fixture(scope="session")
def venv(request, tmp_path_factory) -> inst.Installed:
    return inst.installed_venv(request.config, tmp_path_factory)


class Cluster:
    """`dask scheduler` (random free port on 127.0.0.1, no dashboard) and `dask worker`s, each
    in its own process group (the nanny and its worker process)."""

    def __init__(self, venv: inst.Installed, root: Path) -> None:
        self.venv = venv
        self.root = root
        self.procs: list[subprocess.Popen] = []
        self.client = None
        self.address = ""

    def _spawn(self, name: str, args: list) -> subprocess.Popen:
        log = open(self.root / f"{name}.log", "w")
        env = self.venv.env(NUMBA_NUM_THREADS="1", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
        p = subprocess.Popen([str(self.venv.bin / "dask"), *map(str, args)], stdout=log, stderr=subprocess.STDOUT,
                             cwd=self.root, env=env, start_new_session=True)
        log.close()
        self.procs.append(p)
        return p

    def logs(self) -> str:
        return "\n".join(f"--- {p.name}\n{p.read_text()[-3000:]}" for p in sorted(self.root.glob("*.log")))

    def start(self, workers: list[str | None]) -> Cluster:
        """One worker per entry of ``workers`` (a preload file, or None)."""
        from distributed import Client

        sched = self.root / "scheduler.json"
        self._spawn("scheduler", ["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--scheduler-file", sched])
        t0 = time.monotonic()
        while not self.address:
            assert time.monotonic() - t0 < START_TIMEOUT, f"the scheduler did not start\n{self.logs()}"
            assert self.procs[0].poll() is None, f"the scheduler exited\n{self.logs()}"
            try:
                self.address = json.loads(sched.read_text())["address"]
            except (OSError, ValueError, KeyError):
                time.sleep(0.2)
        assert self.address.startswith("tcp://127.0.0.1:")
        for i, preload in enumerate(workers):
            args = ["worker", self.address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
                    "--host", "127.0.0.1", "--memory-limit", "0", "--name", f"w{i}"]
            self._spawn(f"worker{i}", args + (["--preload", preload] if preload else []))
        self.client = Client(self.address, timeout=START_TIMEOUT)
        try:
            self.client.wait_for_workers(len(workers), timeout=START_TIMEOUT)
        except TimeoutError:
            pytest.fail(f"the workers did not connect\n{self.logs()}")
        # worker address -> its process (the nanny's child), to kill
        self.pids = self.client.run(os.getpid)
        return self

    def kill_worker(self, address: str) -> None:
        """SIGKILL the `dask worker` of ``address``: its nanny and its worker process."""
        os.killpg(os.getpgid(self.pids[address]), signal.SIGKILL)

    def stop(self) -> None:
        if self.client is not None:
            try:
                self.client.close(timeout=10)
            except Exception:  # the scheduler may be gone already
                pass
            self.client = None
        for p in reversed(self.procs):
            for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
                if p.poll() is not None:
                    break
                try:
                    os.killpg(p.pid, sig)
                except ProcessLookupError:
                    break
                try:
                    p.wait(timeout=wait)
                except subprocess.TimeoutExpired:
                    continue
        # a worker process whose nanny died first, in the same process group
        for p in self.procs:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass


@pytest.fixture
def cluster(venv, tmp_path_factory):
    """``cluster([None, None])`` starts a scheduler and two workers; all stop after the test."""
    made: list[Cluster] = []

    def start(workers: list[str | None]) -> Cluster:
        c = Cluster(venv, tmp_path_factory.mktemp("cluster"))
        made.append(c)
        return c.start(workers)

    yield start
    for c in made:
        c.stop()


@pytest.fixture(scope="module")
def town(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("town")
    return Path(sites.write_layer(d / "town.gpkg", sites.town(**TOWN), "EPSG:32651"))


def _args(town: Path, out: Path, *more) -> list:
    return ["ovp", "plan", "--footprints", town, *QUICK, *more, "--out", out]


def _files(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


@pytest.fixture(scope="module")
def serial(venv, town, tmp_path_factory) -> Path:
    """The same plan in one process (``--workers 0``), from the installed package."""
    out = tmp_path_factory.mktemp("serial") / "out"
    venv.run(*_args(town, out, "--workers", "0"), cwd=out.parent, timeout=PLAN_TIMEOUT, check=True)
    r = json.loads((out / "report.json").read_text())
    assert r["engine"] == {"engine": "in-process"}
    assert len(r["parts"]) >= 2, "the town must plan as several parts"
    return out


def _same_missions(a: Path, b: Path) -> None:
    files = _files(a / "missions")
    assert len(files) >= 8 and files == _files(b / "missions")
    for f in files:
        assert filecmp.cmp(a / "missions" / f, b / "missions" / f, shallow=False), f


def test_a_plan_on_a_real_cluster_is_byte_identical_to_the_plan_in_process(venv, town, serial, cluster, tmp_path):
    c = cluster([None, None])
    out = tmp_path / "cluster"
    p = venv.run(*_args(town, out, "--scheduler", c.address), cwd=tmp_path, timeout=PLAN_TIMEOUT)
    assert p.returncode == 0, f"{p.stderr}\n{c.logs()}"
    assert p.stderr.strip() == ""
    r = json.loads((out / "report.json").read_text())
    assert r["engine"] == {"engine": "dask", "workers": 2, "threads_per_worker": 1, "scheduler": c.address}
    _same_missions(serial, out)
    s = json.loads((serial / "report.json").read_text())
    for key in ("counts", "levels", "zones"):
        assert r[key] == s[key], key


def test_a_worker_killed_mid_run_gives_the_same_files_or_one_error_line(venv, town, serial, cluster, tmp_path):
    c = cluster([None, None])
    out = tmp_path / "killed"
    proc = subprocess.Popen([str(venv.bin / "ovp"), *map(str, _args(town, out, "--scheduler", c.address)[1:])],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path, env=venv.env())
    killed = None
    try:
        t0 = time.monotonic()
        busy_since = None
        while proc.poll() is None and time.monotonic() - t0 < PLAN_TIMEOUT and killed is None:
            # a worker the scheduler reports busy with one of the plan's parts (keys "ovp-...")
            busy = [w for w, keys in c.client.processing().items() if any(str(k).startswith("ovp-") for k in keys)]
            if busy:
                busy_since = busy_since or time.monotonic()
                # well into the part (its inputs arrived, its kernels compiled), not yet done
                if time.monotonic() - busy_since > 1.0:
                    c.kill_worker(busy[0])
                    killed = busy[0]
            time.sleep(0.2)
        _, err = proc.communicate(timeout=PLAN_TIMEOUT)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=30)
    assert killed is not None, f"no busy worker to kill (the run ended first: {proc.returncode})\n{err}"
    # the killed worker is gone for good (nanny and all): the run finished on the other one
    assert killed not in c.client.scheduler_info()["workers"]
    if proc.returncode == 0:
        assert err.strip() == ""
        _same_missions(serial, out)
    else:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("ovp: error:"), err
        assert not out.exists()
    assert {p.name for p in tmp_path.iterdir()} <= {"killed"}, "a partial output was left"


def test_a_worker_with_another_version_is_one_error_line_naming_both(venv, town, cluster, tmp_path):
    preload = tmp_path / "other_version.py"
    preload.write_text(FAKE_PRELOAD, encoding="utf-8")
    c = cluster([None, str(preload)])
    # the preload took: that worker reports the other version
    versions = c.client.run(lambda: __import__("importlib.metadata").metadata.version("ovp-planner"))
    assert sorted(versions.values())[0] == FAKE_VERSION
    mine = venv.run("ovp", "--version", cwd=tmp_path, timeout=120, check=True).stdout.split()[-1]
    assert mine != FAKE_VERSION
    out = tmp_path / "out"
    p = venv.run(*_args(town, out, "--scheduler", c.address), cwd=tmp_path, timeout=PLAN_TIMEOUT)
    assert p.returncode == 1, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    line = lines[0]
    assert line.startswith(f"ovp: error: --scheduler '{c.address}': the Dask worker tcp://127.0.0.1:"), line
    assert f"runs ovp-planner {FAKE_VERSION}, this client {mine}" in line, line
    assert not out.exists()
