"""The real-site runs of the issue tracker on generated sites, end to end with the default
formats (on demand: `.venv/bin/python bench/sites.py [names]`):

* ``town-rd``      150 dense low-rise footprints, RD New, 3 drones, P1 at 8 mm, 5 m margin
* ``town-3857``    144 footprints in Web Mercator, 2 drones
* ``district``     a ~0.5 km² district (towers to 135 m on podiums, slabs, low-rise edge, 16 m
                   streets), UTM 51N, 4 drones

Each run's wall time, peak RSS, flights and the validators' verdict on every written file.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def _load(name: str):
    """A helper module of tests/core by its path (nothing goes on sys.path)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(f"ovp_bench_{name}", os.path.join(HERE, "..", "tests", "core", f"{name}.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


sites = _load("sites")
mission_checks = _load("mission_checks")

CASES = {
    "town-rd": (lambda: sites.town(150, seed=1), "EPSG:28992", ["--drones", "3", "--camera", "P1", "--gsd", "0.008", "--margin", "5"]),
    "town-3857": (lambda: sites.town(144, seed=2), "EPSG:3857", ["--drones", "2"]),
    "district": (lambda: sites.district(seed=3), "EPSG:32651", ["--drones", "4"]),
}


def run(name: str, work: str) -> dict:
    make, crs, args = CASES[name]
    fp = sites.write_layer(os.path.join(work, f"{name}.gpkg"), make(), crs)
    out = os.path.join(work, name)
    ovp = os.path.join(os.path.dirname(sys.executable), "ovp")
    t = time.perf_counter()
    p = subprocess.run(["/usr/bin/time", "-f", "%M", ovp, "plan", "--footprints", fp, *args, "--out", out, "-q"],
                       capture_output=True, text=True)
    wall = time.perf_counter() - t
    row = {"case": name, "rc": p.returncode, "wall_s": round(wall, 1)}
    try:
        row["peak_rss_mb"] = round(int(p.stderr.strip().splitlines()[-1]) / 1024.0)
    except (ValueError, IndexError):
        row["peak_rss_mb"] = None
    if p.returncode:
        row["error"] = p.stderr.strip().splitlines()[0] if p.stderr.strip() else "?"
        return row
    rep = json.load(open(os.path.join(out, "report.json")))
    row["views"] = rep["counts"]["views"]
    row["flights"] = sum(z["flights_count"] for z in rep["zones"])
    row["safety_ok"] = rep["safety"]["ok"]
    row["files"] = mission_checks.check_missions(out, schema=mission_checks.kml_schema())
    return row


def main(argv: list[str]) -> int:
    names = argv or list(CASES)
    with tempfile.TemporaryDirectory() as work:
        for n in names:
            print(json.dumps(run(n, work)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
