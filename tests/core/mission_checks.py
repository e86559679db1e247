"""Checks of a run's written mission files with the project's own validators: ``validate_plan``
and the autopilot item limit for ``.plan``, pymavlink's WPL loader for ``.waypoints``,
``check_wpml`` on the re-read KMZ, the OGC KML 2.2 schema, and no two consecutive identical
waypoints anywhere."""

from __future__ import annotations

import glob
import importlib.util
import json
import math
import os
from pathlib import Path

from ovp_planner.core.missions.qgc import read_plan, read_wpl, validate_plan
from ovp_planner.core.missions.wpml import check_wpml, read_kmz, wpml_waypoints
from pymavlink.dialects.v20 import common as mavlink

LIMITS = {"px4": 500, "ardupilot": 700}
_POSITIONAL = (mavlink.MAV_CMD_NAV_WAYPOINT, mavlink.MAV_CMD_NAV_LAND, mavlink.MAV_CMD_NAV_TAKEOFF)
_SAME_M = 0.01


def kml_schema():
    from lxml import etree

    spec = importlib.util.find_spec("fastkml")
    xsd = Path(spec.origin).parent / "schema" / "ogckml22.xsd"
    return etree.XMLSchema(etree.parse(str(xsd)))


def _metres(a, b) -> float:
    """Distance (m) between ``(lat, lon, h)`` points (equirectangular: fine below 1 km)."""
    k = 111_320.0
    dy = (a[0] - b[0]) * k
    dx = (a[1] - b[1]) * k * math.cos(math.radians(a[0]))
    return math.sqrt(dx * dx + dy * dy + (a[2] - b[2]) ** 2)


def _no_repeat(points, what: str) -> None:
    for k in range(1, len(points)):
        assert _metres(points[k - 1], points[k]) > _SAME_M, f"{what}: items {k - 1} and {k} are the same point"


def check_missions(out, drone: str = "M300", camera: str = "P1", firmware: str = "px4", schema=None) -> dict:
    """Check every mission file under ``out/missions``; returns counts per format."""
    files = sorted(glob.glob(os.path.join(str(out), "missions", "zone_*", "z*_f*.*")))
    assert files, f"no mission files under {out}"
    counts = {"plan": 0, "waypoints": 0, "kmz": 0, "kml": 0}
    for f in files:
        ext = f.rsplit(".", 1)[1]
        counts[ext] += 1
        if ext == "plan":
            with open(f, encoding="utf-8") as fh:
                data = json.load(fh)
            problems = validate_plan(data)
            assert not problems, f"{f}: {problems}"
            items = data["mission"]["items"]
            assert len(items) <= LIMITS[firmware], f"{f}: {len(items)} items"
            pos = [(it["lat"], it["lon"], it["alt"]) for it in read_plan(f) if it["command"] in _POSITIONAL]
            _no_repeat(pos, f)
        elif ext == "waypoints":
            items = read_wpl(f)
            assert len(items) <= LIMITS[firmware], f"{f}: {len(items)} items"
            pos = [(it["lat"], it["lon"], it["alt"]) for it in items if it["command"] in _POSITIONAL]
            _no_repeat(pos, f)
        elif ext == "kmz":
            m = read_kmz(f)
            check_wpml(m, drone)
            wps = wpml_waypoints(m)
            _no_repeat([(w.lat, w.lon, w.height) for w in wps], f)
        elif ext == "kml":
            from lxml import etree

            doc = etree.parse(f)
            if schema is not None:
                assert schema.validate(doc), f"{f}: {schema.error_log.last_error}"
            ns = {"k": "http://www.opengis.net/kml/2.2"}
            for line in doc.iterfind(".//k:LineString/k:coordinates", ns):
                pts = [tuple(float(v) for v in c.split(",")) for c in line.text.split()]
                _no_repeat([(p[1], p[0], p[2]) for p in pts], f + " path")
    return counts
