"""``ovp:fullpipeline`` in real QGIS: the same footprints (with heights) given in UTM, in
EPSG:4326 and in EPSG:3857 (reprojected by ``native:reprojectlayer``) write the same mission
files: as many waypoints, each within 5 cm, gimbal angles within 0.1 degree.

The core side (``ovp plan`` on geopandas ``to_crs`` copies) is tests/core/test_crs_invariance.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from .helpers import X0, Y0, memory_layer, runner, square, temporary

# .helpers first: without qgis it skips this module (an error with OVP_REQUIRE_QGIS=1)
# isort: split
from qgis.core import QgsCoordinateReferenceSystem

pytestmark = pytest.mark.qgis

SINKS = ("ZONES_OUT", "SUBZONES", "FLIGHTS", "WAYPOINTS", "VIEWS")
#: fast views for the tiny site, as in test_planviews.py
FAST = {"DISTANCE": 20, "OVERLAP": 0.6, "VIEW_SPACING": 1.0, "CONSTRAINT_SPACING": 4,
        "EVALUATION_SPACING": 3, "GROUND_MARGIN": 5}
UTM = "EPSG:32649"
M_PER_DEG_LAT = 110_760.0  # WGS84 near 22.5 N


def turned_square(x: float, y: float, size: float, degrees: float) -> str:
    """A square turned about its corner, so that not every wall runs along a grid axis."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    pts = [(x + c * u - s * v, y + s * u + c * v) for u, v in ((0, 0), (size, 0), (size, size), (0, size), (0, 0))]
    return "POLYGON((" + ",".join(f"{px:.3f} {py:.3f}" for px, py in pts) + "))"


def footprints():
    rows = [(square(X0, Y0), 12.0), (square(X0 + 40, Y0), 20.0), (turned_square(X0, Y0 + 40, 18.0, 30.0), 8.0)]
    return memory_layer(f"Polygon?crs={UTM}&field=height:double", "crs_site", rows)


def waypoints(missions) -> np.ndarray:
    rows = []
    for m in sorted(missions, key=lambda m: (m.zone, m.flight)):
        for it in m.items:
            rows.append((it.lat, it.lon, it.height,
                         np.nan if it.gimbal_pitch_deg is None else it.gimbal_pitch_deg,
                         np.nan if it.heading_deg is None else it.heading_deg))
    return np.array(rows, dtype=float)


@pytest.fixture(scope="module")
def planned(plugin, tmp_path_factory) -> dict:
    """crs -> (the missions read back, the run's results)."""
    from ovp_planner.core.missions.read import read_missions

    root = tmp_path_factory.mktemp("crs")
    layer = footprints()
    run = runner("ovp:fullpipeline")
    out = {}
    for crs in (UTM, "EPSG:4326", "EPSG:3857"):
        if crs == UTM:
            source = layer
        else:
            source = run({"INPUT": layer, "TARGET_CRS": QgsCoordinateReferenceSystem(crs),
                          "OUTPUT": "TEMPORARY_OUTPUT"}, alg="native:reprojectlayer")["OUTPUT"]
            assert source.crs().authid() == crs and source.featureCount() == 3
        folder = root / crs.replace(":", "")
        res = run({"INPUT": source, "HEIGHT_FIELD": "height", **FAST, "DRONES": 2, "DRONE": "M300",
                   "CAMERA": "P1", "FORMATS": ["plan", "kml", "wpml"], **temporary(SINKS),
                   "MISSIONS": str(folder)})
        out[crs] = (read_missions(folder), res)
    return out


@pytest.mark.parametrize("crs", ["EPSG:4326", "EPSG:3857"])
def test_same_missions_in_every_crs(planned, crs):
    (ref, ref_res), (got, got_res) = planned[UTM], planned[crs]
    # the site's frame is UTM whatever the input: Web Mercator's metres are not taken as true
    assert got_res["WAYPOINTS"].crs().authid() == ref_res["WAYPOINTS"].crs().authid() == UTM
    assert got_res["FILE_COUNT"] == ref_res["FILE_COUNT"]
    assert [(m.zone, m.flight, len(m.items)) for m in got] == [(m.zone, m.flight, len(m.items)) for m in ref]
    a, b = waypoints(ref), waypoints(got)
    assert len(a) > 20 and np.isfinite(a[:, 3]).any()
    north = (b[:, 0] - a[:, 0]) * M_PER_DEG_LAT
    east = (b[:, 1] - a[:, 1]) * M_PER_DEG_LAT * np.cos(np.radians(a[:, 0]))
    assert np.hypot(north, east).max() <= 0.05
    assert np.abs(b[:, 2] - a[:, 2]).max() <= 0.05
    assert np.array_equal(np.isnan(a[:, 3:]), np.isnan(b[:, 3:]))
    assert np.nanmax(np.abs(b[:, 3] - a[:, 3]), initial=0.0) <= 0.1
    heading = (b[:, 4] - a[:, 4] + 180.0) % 360.0 - 180.0
    assert np.nanmax(np.abs(heading), initial=0.0) <= 0.1
