"""The planner at a git commit against the working tree, side by side in one run.

    make bench-compare REF=<commit> [ARGS="..."]
    .venv/bin/python bench/compare.py --ref <commit> [--cases campus,town,district-quarter]
        [--repeat N] [--extra "OVP PLAN FLAGS"] [--json PATH] [--work DIR] [--no-warmup]

for example ``make bench-compare REF=HEAD ARGS="--cases campus --extra '--workers 0'"``: the
committed planner against the uncommitted changes.  A value of ``--extra`` that starts with
``-`` needs a space inside it or the form ``--extra=--workers=0``: argparse reads
``--extra --workers=0`` as two options.

REF is checked out in a detached git worktree under a temporary folder (removed at the end).  Each
tree is imported as ``ovp_planner`` through a shim folder holding only an ``ovp_planner`` symlink
to it, given as PYTHONPATH to a subprocess per run: no repository root goes on sys.path, where its
``processing/`` would shadow QGIS's, and PYTHONPATH comes before the venv's editable install (a
meta-path finder appended after the path finder), which a probe subprocess checks before any run.

Cases (``--cases``, comma separated; default all), their inputs written once by the working tree
and planned by both trees:

* ``campus``: the sample campus of ``ovp demo`` (footprints, DSM, DTM), ``--drones 1``;
* ``town``: a generated town of 150 buildings, as bench/economy.py (UTM 51N), ``--drones 2``;
* ``district-quarter``: a quarter of bench/city.py's Qingdao-like district with city.py's flags
  (6 drones, 2 Dask workers, every format); a few minutes a run.

Every case runs ref, cur, ref, cur, ... (``--repeat N`` pairs, numbered from 1) so that the
machine's drift hits both trees alike.  Before them each tree plans a tiny town once, untimed
(``--no-warmup`` skips it): numba caches kernels per source file, a fresh worktree has none, and
its first run would otherwise pay the JIT compilation (about 30 s here).  Each run counts the
numba cache files its tree gained while it ran, and the table names a run that compiled.

Per run:

* wall seconds;
* peak RSS of the whole process tree (the planner and its Dask workers), summed from /proc every
  0.2 s: shared pages count in every process that maps them, and a peak shorter than 0.2 s can
  be missed;
* the child's ``ru_maxrss`` from ``os.wait4``: exact, but of the largest single process among it
  and its reaped descendants, not a sum;
* from the run's report.json: the stage times (``timings_s``), the planner's own peak RSS per
  stage (``peak_rss_mb``), views, photos (``counts.photos``, else one per view, as ``ovp
  compare`` counts them), recorded images (the views' and the interpolated ones of the flights),
  flight time, evaluation points and level I overall and per surface group (``levels``,
  ``levels_by_surface``: facade, roof, ground).

A table per case shows ref, cur and cur/ref for times and memory (medians over a tree's runs),
cur - ref for the outcome (a tree's first run; a note if its runs differ); ``--json PATH``
writes every run.  The output starts with the command line and both trees' commits, so that a
figure quoted from it can cite them.
"""

from __future__ import annotations

import argparse
import datetime
import importlib.util
import json
import os
import platform
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.realpath(os.path.join(HERE, ".."))

#: what every run executes: the planner's command line of the tree on PYTHONPATH
RUN_CODE = "import sys; from ovp_planner.core import cli; sys.exit(cli.main(sys.argv[1:]))"
#: where the subprocess finds ovp_planner (and its cli) and what its sys.path holds
#: (the cli is a package from 672a7f9 on, a module before: a REF from before that still runs)
PROBE_CODE = ("import json, sys, importlib, ovp_planner, ovp_planner.core.cli as c; "
              "c = importlib.import_module('ovp_planner.core.cli.app') if hasattr(c, '__path__') else c; "
              "print(json.dumps({'init': ovp_planner.__file__, 'cli': c.__file__, 'path': sys.path}))")
#: tree RSS sampling period (s)
POLL_S = 0.2
PAGE = os.sysconf("SC_PAGE_SIZE")


@dataclass
class Tree:
    """One side of the comparison: a source tree and the shim that makes it ``ovp_planner``."""

    name: str  # "ref" or "cur"
    root: str  # realpath of the tree
    shim: str  # folder holding only the symlink ovp_planner -> root
    label: str  # commit and state, for the header


def _load(rel: str, name: str) -> ModuleType:
    """A helper module of this repository by its path (nothing goes on sys.path)."""
    spec = importlib.util.spec_from_file_location(f"ovp_compare_{name}", os.path.join(REPO, rel))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# ---- cases: each writes its inputs under work once and returns its `ovp plan` site flags ----

def case_campus(work: str) -> list[str]:
    from ovp_planner.core.site.sample_campus import write_campus

    paths = write_campus(os.path.join(work, "campus"))
    return ["--footprints", paths["footprints"], "--dsm", paths["dsm"], "--dtm", paths["dtm"], "--drones", "1"]


def case_town(work: str) -> list[str]:
    # the town of bench/economy.py site_flags("town")
    sites = _load("tests/core/sites.py", "sites")
    path = sites.write_geojson(os.path.join(work, "town.geojson"), sites.town(150, seed=1), "EPSG:32651")
    return ["--footprints", path, "--height-field", "height", "--drones", "2"]


def case_district_quarter(work: str) -> list[str]:
    city = _load("bench/city.py", "city")
    path = city.write_district(os.path.join(work, "city-0.25.gpkg"), 0.25)
    # bench/city.py main()'s plan flags at its defaults (--drones 6, --workers 2), less its
    # --overwrite, which every run here adds
    return ["--footprints", path, "--drones", "6", "--camera", "P1", "--gsd", "0.01", "--overlap", "0.85",
            "--margin", "10", "--formats", "all", "--workers", "2"]


def case_warmup(work: str) -> list[str]:
    # small enough to take seconds once numba's cache is warm, yet through every stage, so that
    # each tree's kernels are compiled and cached before anything is timed
    sites = _load("tests/core/sites.py", "sites")
    path = sites.write_geojson(os.path.join(work, "warmup.geojson"), sites.town(8, seed=1), "EPSG:32651")
    return ["--footprints", path, "--height-field", "height", "--drones", "1"]


CASES: dict[str, Callable[[str], list[str]]] = {
    "campus": case_campus, "town": case_town, "district-quarter": case_district_quarter}


# ---- the trees ----

def git(*args: str) -> str:
    r = subprocess.run(["git", "-C", REPO, *args], capture_output=True, text=True)
    if r.returncode:
        raise SystemExit(f"git {' '.join(args)} failed: {r.stderr.strip()}")
    return r.stdout.rstrip("\n")  # not strip(): porcelain lines start with a blank status column


def numba_written(root: str, since: float) -> int:
    """How many numba cache files (``__pycache__/*.nbc``) of ``root`` were written after
    ``since``: a run that wrote some paid numba's JIT compilation in its time."""
    n = 0
    for top, dirs, files in os.walk(root):
        # the venv, builds and dot folders hold no kernel of this tree
        dirs[:] = [d for d in dirs if not d.startswith(".") and d not in ("build", "dist", "node_modules")]
        if os.path.basename(top) == "__pycache__":
            for name in files:
                if name.endswith(".nbc"):
                    try:
                        n += os.stat(os.path.join(top, name)).st_mtime >= since
                    except OSError:
                        pass
    return n


def make_shim(shim: str, root: str) -> None:
    os.makedirs(shim)
    os.symlink(root, os.path.join(shim, "ovp_planner"))


def child_env(tree: Tree) -> dict[str, str]:
    # the shim first; an inherited PYTHONPATH (e.g. QGIS's python folder) after it
    old = os.environ.get("PYTHONPATH")
    return {**os.environ, "PYTHONPATH": tree.shim + (os.pathsep + old if old else "")}


def python_cmd() -> list[str]:
    # -P (3.11+): `python -c` would put its cwd on sys.path; runs also start in a scratch cwd
    return [sys.executable, *(["-P"] if sys.version_info >= (3, 11) else [])]


def verify(tree: Tree, cwd: str, others: list[str]) -> None:
    """Abort unless a subprocess set up as the runs are imports ``ovp_planner`` (and its cli)
    through ``tree``'s shim from ``tree``'s files, with no repository root on sys.path."""
    r = subprocess.run([*python_cmd(), "-c", PROBE_CODE], env=child_env(tree), cwd=cwd,
                       capture_output=True, text=True)
    if r.returncode:
        raise SystemExit(f"{tree.name}: `import ovp_planner` failed in the subprocess:\n{r.stderr.strip()}")
    got = json.loads(r.stdout.strip().splitlines()[-1])
    shim_pkg = os.path.join(tree.shim, "ovp_planner") + os.sep
    for key in ("init", "cli"):
        if not got[key]:  # a namespace package: some folder named ovp_planner without __init__.py
            raise SystemExit(f"{tree.name}: ovp_planner has no __init__.py in the subprocess; aborting")
        # under the shim: found through PYTHONPATH, not the editable install (which maps to
        # the working tree, so for cur only this tells the two apart) ...
        if not os.path.abspath(got[key]).startswith(shim_pkg):
            raise SystemExit(f"{tree.name}: ovp_planner came from {got[key]}, not through PYTHONPATH "
                             f"{tree.shim}: the editable install or another path came first; aborting")
        # ... and resolving into the intended tree
        if not os.path.realpath(got[key]).startswith(tree.root + os.sep):
            raise SystemExit(f"{tree.name}: ovp_planner resolves to {os.path.realpath(got[key])}, "
                             f"outside {tree.root}; aborting")
    roots = {os.path.realpath(p) for p in got["path"] if p}
    bad = roots & {tree.root, *others}
    if bad:
        raise SystemExit(f"{tree.name}: a repository root is on the subprocess's sys.path ({', '.join(sorted(bad))}), "
                         f"where its processing/ would shadow QGIS's; aborting")
    print(f"{tree.name}: ovp_planner -> {os.path.realpath(got['init'])} (through {tree.shim})", flush=True)


# ---- one run ----

def _tree_rss(root: int) -> int:
    """Summed RSS (bytes) of ``root`` and its descendants, from /proc/<pid>/stat."""
    parent, rss = {}, {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat", "rb") as f:
                stat = f.read()
        except OSError:  # gone since listdir
            continue
        # the command name may hold spaces and parentheses: the fields follow its last ")"
        fields = stat[stat.rfind(b")") + 2:].split()
        pid = int(name)
        parent[pid], rss[pid] = int(fields[1]), int(fields[21]) * PAGE
    total, todo = 0, [root]
    kids: dict[int, list[int]] = {}
    for pid, ppid in parent.items():
        kids.setdefault(ppid, []).append(pid)
    while todo:
        pid = todo.pop()
        total += rss.get(pid, 0)
        todo.extend(kids.get(pid, ()))
    return total


class TreeRss:
    """Peak summed RSS (MB) of a process tree, sampled every POLL_S in a thread."""

    def __init__(self, pid: int) -> None:
        self.pid, self.peak = pid, 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        # signals go to the main thread, so that they interrupt its wait4 (PEP 475 retries a
        # call only after the handler ran, and only the main thread runs Python's handlers)
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
        while True:
            self.peak = max(self.peak, _tree_rss(self.pid))
            if self._stop.wait(POLL_S):
                return

    def stop(self) -> float:
        self._stop.set()
        self._thread.join()
        return self.peak / 2**20


def run_once(tree: Tree, case: str, rep: int, flags: list[str], extra: list[str], work: str) -> dict:
    """One ``ovp plan`` of ``tree``: its times, memory and outcome."""
    out = os.path.join(work, "out", f"{case}_{tree.name}_{rep}")
    log = out + ".log"
    os.makedirs(os.path.dirname(out), exist_ok=True)
    argv = ["plan", *flags, "--out", out, "-q", "--overwrite", *extra]
    row: dict = {"case": case, "tree": tree.name, "rep": rep, "argv": argv}
    t, t_wall = time.perf_counter(), time.time()
    with open(log, "w", encoding="utf-8") as f:
        # output to a file, not a pipe: nothing reads a pipe while wait4 blocks; a session of
        # its own so that an interrupt can end the run's whole tree (its Dask workers too)
        p = subprocess.Popen([*python_cmd(), "-c", RUN_CODE, *argv], env=child_env(tree),
                             cwd=work, stdout=f, stderr=subprocess.STDOUT, start_new_session=True)
        mem = TreeRss(p.pid)
        try:
            _, status, usage = os.wait4(p.pid, 0)
        except BaseException:  # an interrupt: end the run's tree, not only wait4
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            p.wait()
            mem.stop()
            raise
    wall = time.perf_counter() - t
    # reaped here, not by Popen: tell it the exit code so that it never waits for the pid again
    p.returncode = os.waitstatus_to_exitcode(status)
    row.update({"rc": p.returncode, "wall_s": round(wall, 2), "tree_peak_rss_mb": round(mem.stop(), 1),
                "child_maxrss_mb": round(usage.ru_maxrss / 1024, 1),  # KiB on Linux
                "numba_compiled": numba_written(tree.root, t_wall - 1.0)})  # 1 s: mtime granularity
    report = os.path.join(out, "report.json")
    if p.returncode or not os.path.exists(report):
        with open(log, encoding="utf-8", errors="replace") as f:
            row["error"] = f.read()[-3000:].strip() or "?"
        return row
    with open(report, encoding="utf-8") as f:
        r = json.load(f)
    counts = r.get("counts", {})
    zones = [z for z in r.get("zones") or [] if isinstance(z, dict)]
    by = r.get("levels_by_surface", {})
    row.update({
        "stages_s": r.get("timings_s", {}),
        "report_peak_rss_mb": r.get("peak_rss_mb") or {},
        "views": counts.get("views"),
        # photos as `ovp compare` counts them (report._zone_totals): counts.photos where a plan
        # has several heads per station, else one per view
        "photos": counts.get("photos", counts.get("views")),
        # what the flights record: the views' photos and the interpolated ones between them
        "recorded_images": sum(int(z.get("recorded_images", 0)) for z in zones) if zones else None,
        "flight_min": round(sum(float(z.get("planned_time_min", 0.0)) for z in zones), 2) if zones else None,
        "evaluation_points": counts.get("evaluation_points"),
        "level_I_pct": r.get("levels", {}).get("I", {}).get("percent"),
        **{f"{s}_level_I_pct": by[s]["I"]["percent"] for s in ("facade", "roof", "ground") if s in by},
    })
    return row


# ---- the table ----

def _median(rows: list[dict], get: Callable[[dict], object]) -> float | None:
    vals = [v for v in (get(r) for r in rows) if isinstance(v, (int, float))]
    return statistics.median(vals) if vals else None


def _first(rows: list[dict], key: str) -> tuple[object, bool]:
    """The outcome of a tree's first run and whether its other runs agree."""
    vals = [r.get(key) for r in rows]
    return (vals[0] if vals else None), len(set(map(json.dumps, vals))) <= 1


def _keys(rows: list[dict], field: str) -> list[str]:
    seen: dict[str, None] = {}
    for r in rows:
        seen.update(dict.fromkeys(r.get(field) or {}))
    return list(seen)


def table(case: str, runs: list[dict]) -> str:
    ref = [r for r in runs if r["tree"] == "ref" and r["rc"] == 0]
    cur = [r for r in runs if r["tree"] == "cur" and r["rc"] == 0]
    n = max(len([r for r in runs if r["tree"] == t]) for t in ("ref", "cur"))
    lines = [f"== {case}: {n} run(s) per tree, times and memory the median; ref {len(ref)} ok, cur {len(cur)} ok",
             f"{'metric':34} {'ref':>10} {'cur':>10} {'cur/ref':>8} {'cur-ref':>9}"]

    def ratio_row(label: str, get: Callable[[dict], object], fmt: str, least: float = 0.0) -> None:
        a, b = _median(ref, get), _median(cur, get)
        # no ratio of a stage of milliseconds: it would be noise
        ratio = f"{b / a:.2f}" if a and a >= least and b is not None else "-"
        lines.append(f"{label:34} {_fmt(a, fmt):>10} {_fmt(b, fmt):>10} {ratio:>8} {'':>9}")

    ratio_row("wall s", lambda r: r.get("wall_s"), ".1f")
    ratio_row("peak RSS tree MB (/proc sum)", lambda r: r.get("tree_peak_rss_mb"), ".0f")
    ratio_row("peak RSS child MB (wait4 maxrss)", lambda r: r.get("child_maxrss_mb"), ".0f")
    for k in _keys(ref + cur, "report_peak_rss_mb"):
        ratio_row(f"planner peak RSS MB {k}", lambda r, k=k: (r.get("report_peak_rss_mb") or {}).get(k), ".0f")
    for k in _keys(ref + cur, "stages_s"):
        ratio_row(f"stage {k} s", lambda r, k=k: (r.get("stages_s") or {}).get(k), ".2f", 0.05)
    notes = []
    for key, label, fmt in (("views", "views", "d"), ("photos", "photos", "d"),
                            ("recorded_images", "recorded images", "d"), ("flight_min", "flight min", ".1f"),
                            ("evaluation_points", "evaluation points", "d"),
                            ("level_I_pct", "level I %", ".2f"), ("facade_level_I_pct", "level I facade %", ".2f"),
                            ("roof_level_I_pct", "level I roof %", ".2f"), ("ground_level_I_pct", "level I ground %", ".2f")):
        (a, same_a), (b, same_b) = _first(ref, key), _first(cur, key)
        if a is None and b is None:
            continue
        diff = f"{b - a:+{fmt}}" if isinstance(a, (int, float)) and isinstance(b, (int, float)) else "-"
        lines.append(f"{label:34} {_fmt(a, fmt):>10} {_fmt(b, fmt):>10} {'':>8} {diff:>9}")
        if not (same_a and same_b):
            notes.append(f"{label} differs between runs of one tree (first run shown)")
    (pa, _), (pb, _) = _first(ref, "evaluation_points"), _first(cur, "evaluation_points")
    if pa is not None and pb is not None and pa != pb:
        notes.append("the trees were scored on different evaluation point sets: levels are not comparable")
    if any(r.get("tree_peak_rss_mb", 0) < r.get("child_maxrss_mb", 0) for r in ref + cur):
        notes.append("a /proc sum below the child's maxrss: the 0.2 s sampling missed a short peak "
                     "(maxrss is exact, for the largest single process)")
    notes.append("stages nest: plan_views holds sampling..evaluate; optimize_parts holds visibility and "
                 "optimize, which are summed over parts (worker seconds with Dask)")
    for r in runs:
        if r.get("numba_compiled"):
            notes.append(f"{r['tree']} run {r['rep']} compiled {r['numba_compiled']} numba kernel(s) "
                         f"(a cold cache): its times include the JIT")
        if r["rc"]:
            last = r.get("error", "?").splitlines()[-1]
            notes.append(f"{r['tree']} run {r['rep']} failed (rc {r['rc']}): {last}")
    return "\n".join([*lines, *(f"  note: {x}" for x in notes)])


def _fmt(v: object, fmt: str) -> str:
    if v is None:
        return "-"
    if fmt == "d":
        return f"{round(v):d}" if isinstance(v, (int, float)) else str(v)
    return format(v, fmt)


# ---- main ----

def main(argv: list[str] | None = None) -> int:
    # the command line as typed (for the header), or the argv of a call from Python
    command = shlex.join([sys.executable, *sys.argv] if argv is None else ["bench/compare.py", *argv])
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--ref", default="HEAD", help="the commit to compare the working tree against (default HEAD)")
    p.add_argument("--cases", default=",".join(CASES), help=f"comma separated, of {', '.join(CASES)} (default all)")
    p.add_argument("--repeat", type=int, default=1, metavar="N", help="ref, cur pairs per case (default 1)")
    p.add_argument("--extra", default="", metavar="ARGS", help="ovp plan flags appended to every run, e.g. '--workers 0'")
    p.add_argument("--json", metavar="PATH", help="also write every run here")
    p.add_argument("--work", metavar="DIR", help="inputs, outputs and logs here, kept (default: a temporary folder, removed)")
    p.add_argument("--no-warmup", action="store_true", help="skip the untimed tiny plan per tree that fills numba's cache")
    a = p.parse_args(argv)
    cases = [c.strip() for c in a.cases.split(",") if c.strip()]
    unknown = [c for c in cases if c not in CASES]
    if unknown or not cases:
        p.error(f"unknown case(s) {', '.join(unknown) or '(none given)'}; give some of {', '.join(CASES)}")
    if a.repeat < 1:
        p.error("--repeat must be at least 1")
    extra = shlex.split(a.extra)

    def terminate(signum: int, frame: object) -> None:
        raise SystemExit(f"ended by signal {signum}")

    # a kill (a CI time limit) unwinds as an interrupt does: the run's tree ended, the worktree
    # removed (the default action would leave both)
    signal.signal(signal.SIGTERM, terminate)

    sha = git("rev-parse", "--verify", f"{a.ref}^{{commit}}")
    head = git("rev-parse", "HEAD")
    dirty = git("status", "--porcelain", "--untracked-files=no").splitlines()
    started = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    header = [f"command: {command}", f"cwd: {os.getcwd()}", f"started: {started}",
              f"machine: {platform.node()}, {os.cpu_count()} CPUs, Python {platform.python_version()}",
              f"ref: {a.ref} = {sha}",
              f"cur: working tree {REPO} at {head}" + (f" + uncommitted: {', '.join(x[3:] for x in dirty)}" if dirty else " (clean)"),
              f"cases: {', '.join(cases)}; repeat {a.repeat}; extra: {shlex.join(extra) or '(none)'}"]
    print("\n".join(header), flush=True)

    tmp = tempfile.mkdtemp(prefix="ovp-compare-")
    work = os.path.abspath(a.work) if a.work else os.path.join(tmp, "work")
    os.makedirs(work, exist_ok=True)
    wt = os.path.join(tmp, "ref")
    runs: list[dict] = []
    warm: list[dict] = []
    tables: dict[str, str] = {}
    try:
        git("worktree", "add", "--detach", wt, sha)
        trees = [Tree("ref", os.path.realpath(wt), os.path.join(tmp, "shim_ref"), f"{a.ref} = {sha[:10]}"),
                 Tree("cur", REPO, os.path.join(tmp, "shim_cur"), "working tree")]
        for t in trees:
            make_shim(t.shim, t.root)
        for t in trees:
            verify(t, work, [x.root for x in trees])
        if not a.no_warmup:
            flags = case_warmup(work)
            for t in trees:
                row = run_once(t, "warmup", 0, flags, extra, work)
                warm.append(row)
                print(f"warmup {t.name}: rc {row['rc']}, {row['wall_s']:.1f} s, "
                      f"{row['numba_compiled']} numba kernel(s) compiled", flush=True)
                if row["rc"]:
                    raise SystemExit(f"the warm-up plan of {t.name} failed:\n{row['error']}")
        for case in cases:
            flags = CASES[case](work)  # written once, planned by both trees
            case_runs = []
            for rep in range(1, a.repeat + 1):
                for t in trees:  # ref, cur, ref, cur, ...: drift hits both
                    row = run_once(t, case, rep, flags, extra, work)
                    case_runs.append(row)
                    state = (f"{row['wall_s']:.1f} s, {row['tree_peak_rss_mb']:.0f} MB, {row['numba_compiled']} numba "
                             f"kernel(s) compiled" if row["rc"] == 0 else f"FAILED rc {row['rc']}")
                    print(f"{case} {t.name} run {rep}/{a.repeat}: {state}", flush=True)
            runs += case_runs
            tables[case] = table(case, case_runs)
            print("\n" + tables[case] + "\n", flush=True)
    finally:
        if os.path.isdir(wt):
            subprocess.run(["git", "-C", REPO, "worktree", "remove", "--force", wt], check=False)
        shutil.rmtree(tmp, ignore_errors=True)
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump({"command": command, "cwd": os.getcwd(), "started": started, "ref": a.ref, "ref_commit": sha,
                       "cur_head": head, "cur_uncommitted": [x[3:] for x in dirty], "cases": cases,
                       "repeat": a.repeat, "extra": extra, "warmup": warm, "runs": runs, "tables": tables}, f, indent=1)
        print(f"runs written to {a.json}")
    return 1 if any(r["rc"] for r in runs) else 0


if __name__ == "__main__":
    sys.exit(main())
