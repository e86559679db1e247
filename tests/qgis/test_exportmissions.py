"""``processing.run("ovp:exportmissions", ...)`` on the Waypoints of ovp:trajectories over the
sample campus: the files per zone and flight in every format, read back; heights; errors;
cancel."""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import pytest

from .helpers import Recorder, files, one_line_error, runner

# .helpers first: without qgis it skips this module (an error with OVP_REQUIRE_QGIS=1)
# isort: split
from qgis.core import QgsFeature, QgsGeometry, QgsVectorLayer

pytestmark = pytest.mark.qgis

ALG = "ovp:exportmissions"
EXT = {"kml": "kml", "wpml": "kmz", "plan": "plan", "wpl": "waypoints"}
GEOID_GRID = "/usr/share/proj/egm96_15.gtx"

run = runner(ALG)


@pytest.fixture(scope="module")
def waypoints(site, views):
    res = run({**site, "VIEWS": views, "DRONES": 2, "FLIGHTS": "TEMPORARY_OUTPUT",
               "WAYPOINTS": "TEMPORARY_OUTPUT"}, alg="ovp:trajectories")
    layer = res["WAYPOINTS"]
    assert res["FLIGHT_COUNT"] >= 2
    return layer


def _flights(layer) -> dict[tuple[int, int], list]:
    out: dict[tuple[int, int], list] = {}
    for f in layer.getFeatures():
        out.setdefault((f["zone"], f["flight"]), []).append(f)
    return {k: sorted(v, key=lambda f: f["sequence"]) for k, v in out.items()}


def test_parameters(plugin):
    from ovp_planner.processing.compat import FLAG_OPTIONAL
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    alg = registry.algorithmById(ALG)
    assert alg is not None and alg.name() == "exportmissions" and alg.displayName() == "Export missions"
    assert alg.group() == "Missions" and alg.groupId() == "missions"
    params = {p.name(): p for p in alg.parameterDefinitions()}
    flights = {p.name(): p for p in registry.algorithmById("ovp:planflights").parameterDefinitions()}
    for name in ("DRONE", "SPEED", "SHOT_TIME"):
        a, p = params[name], flights[name]
        assert (a.type(), a.description(), a.defaultValue(), int(a.flags())) == (
            p.type(), p.description(), p.defaultValue(), int(p.flags())
        ), name
    assert params["FORMATS"].allowMultiple() and params["FORMATS"].usesStaticStrings()
    assert params["FORMATS"].options() == ["kml", "wpml", "plan", "wpl"]
    assert params["FORMATS"].flags() & FLAG_OPTIONAL
    assert params["FIRMWARE"].options() == ["px4", "ardupilot"] and params["FIRMWARE"].defaultValue() == "px4"
    assert params["HEIGHT_REF"].options() == ["relative", "egm96", "wgs84"]
    assert params["HEIGHT_REF"].defaultValue() == "relative"
    assert params["VERTICAL_DATUM"].options() == ["unknown", "egm96", "wgs84"]
    # no default: an empty CAMERA is the DRONE's own camera, else the P1 (core.drones.default_camera)
    assert params["CAMERA"].defaultValue() is None and params["CAMERA"].flags() & FLAG_OPTIONAL
    assert "Custom" not in params["CAMERA"].options()
    assert {"P1", "M3E", "M4E", "M4TD", "M30T"} <= set(params["CAMERA"].options())
    assert params["GEOID"].flags() & FLAG_OPTIONAL
    assert params["MISSIONS"].type() == "folderDestination"
    assert {"MISSIONS", "FILE_COUNT"} <= {o.name() for o in alg.outputDefinitions()}
    help_text = alg.shortHelpString()
    for word in ("WAYPOINTS", "FORMATS", "FIRMWARE", "DRONE", "CAMERA", "SPEED", "SHOT_TIME", "HEIGHT_REF",
                 "VERTICAL_DATUM", "GEOID", "MISSIONS", "FILE_COUNT", "zone_<k>/z<k>_f<j>"):
        assert word in help_text, word


def test_every_format(waypoints, tmp_path):
    from ovp_planner.core.missions.kml import read_kml
    from ovp_planner.core.missions.qgc import read_plan_mission, read_wpl_mission
    from ovp_planner.core.missions.wpml import read_kmz

    fb = Recorder()
    out = tmp_path / "missions"
    res = run({"WAYPOINTS": waypoints, "FORMATS": ["kml", "wpml", "plan", "wpl"], "DRONE": "M300",
               "CAMERA": "P1", "MISSIONS": str(out)}, fb)
    assert Path(res["MISSIONS"]) == out
    flights = _flights(waypoints)
    expected = {f"zone_{z}/z{z}_f{j}.{e}" for z, j in flights for e in EXT.values()}
    expected |= {f"zone_{z}/zone_{z}.kml" for z, _ in flights} | {"site.kml"}
    assert files(out) == expected
    assert res["FILE_COUNT"] == len(expected) and type(res["FILE_COUNT"]) is int
    readers = {"plan": read_plan_mission, "waypoints": read_wpl_mission, "kmz": read_kmz}
    for (z, j), wps in flights.items():
        photos = [w for w in wps if w["action"] == "photo"]
        for ext, read in readers.items():
            m = read(out / f"zone_{z}" / f"z{z}_f{j}.{ext}")
            assert m.photos == len(photos), (ext, z, j)
            views = [it for it in m.items if it.photo]
            # photo heights above the take-off point: the layer's z less the take-off's
            z0 = wps[0]["z_m"]
            for it, w in zip(views, photos):
                assert it.height == pytest.approx(w["z_m"] - z0, abs=0.05), ext
                assert it.gimbal_pitch_deg == pytest.approx(w["pitch_deg"], abs=0.05), ext
        kml = read_kml(out / f"zone_{z}" / f"z{z}_f{j}.kml")
        assert len(kml) == 1 and kml[0].photos == len(photos)
        assert len(kml[0].items) == len(wps)
    site = read_kml(out / "site.kml")
    assert len(site) == len(flights)
    with zipfile.ZipFile(out / "zone_1" / "z1_f1.kmz") as kmz:
        assert {"wpmz/template.kml", "wpmz/waylines.wpml"} <= set(kmz.namelist())
    assert max(fb.progress) == 100
    assert any("mission files" in m for m in fb.infos)


def test_defaults_for_a_px4_quad(waypoints, tmp_path):
    """Empty FORMATS: every format the drone can fly, so no DJI WPML for QUAD."""
    out = tmp_path / "m"
    res = run({"WAYPOINTS": waypoints, "DRONE": "QUAD", "FIRMWARE": "ardupilot", "MISSIONS": str(out)})
    exts = {Path(p).suffix for p in files(out)}
    assert exts == {".kml", ".plan", ".waypoints"}
    assert res["FILE_COUNT"] == len(files(out))
    from ovp_planner.core.missions.qgc import read_wpl

    rows = read_wpl(next(out.rglob("z1_f1.waypoints")))
    assert rows and all("lat" in r for r in rows)


def test_absolute_heights_with_geoid(waypoints, tmp_path):
    """Ellipsoidal (WGS84) site heights written as EGM96 heights: H = h - N, N from the grid."""
    if not os.path.exists(GEOID_GRID):
        pytest.skip(f"{GEOID_GRID} (proj-data) is not installed")
    from ovp_planner.core.missions.geoid import load_geoid
    from ovp_planner.core.missions.qgc import read_plan

    rel, ell = tmp_path / "rel", tmp_path / "ell"
    run({"WAYPOINTS": waypoints, "FORMATS": ["plan"], "MISSIONS": str(rel)})
    run({"WAYPOINTS": waypoints, "FORMATS": ["plan"], "HEIGHT_REF": "egm96", "VERTICAL_DATUM": "wgs84",
         "GEOID": GEOID_GRID, "MISSIONS": str(ell)})
    a = read_plan(rel / "zone_1" / "z1_f1.plan")
    b = read_plan(ell / "zone_1" / "z1_f1.plan")
    assert len(a) == len(b)
    first = next(f for f in waypoints.getFeatures() if (f["zone"], f["flight"], f["sequence"]) == (1, 1, 0))
    z0 = first["z_m"]
    wps = [x for x in b if x.get("lat") is not None and x.get("alt") is not None]
    assert wps
    geoid = load_geoid(GEOID_GRID)
    n = float(geoid.height([wps[0]["lat"]], [wps[0]["lon"]])[0])
    assert 0 < abs(n) < 100
    # an absolute waypoint sits at the site height - N, not at its height above the take-off
    w_rel = next(x for x in a if x.get("alt") is not None and x.get("lat") is not None)
    assert wps[0]["alt"] == pytest.approx(w_rel["alt"] + z0 - n, abs=0.5)


def _error(params: dict) -> str:
    return one_line_error(run, params)


def test_error_wpml_for_a_quad(waypoints, tmp_path):
    out = tmp_path / "m"
    msg = _error({"WAYPOINTS": waypoints, "FORMATS": ["wpml"], "DRONE": "QUAD", "MISSIONS": str(out)})
    assert "QUAD" in msg
    assert not out.exists() or not files(out)


def test_error_absolute_heights_without_datum(waypoints, tmp_path):
    out = tmp_path / "m"
    msg = _error({"WAYPOINTS": waypoints, "HEIGHT_REF": "egm96", "GEOID": GEOID_GRID, "MISSIONS": str(out)})
    assert msg.startswith("HEIGHT_REF egm96: the vertical datum") and "relative" in msg
    assert not out.exists() or not files(out)


def test_error_missing_geoid(waypoints, tmp_path):
    msg = _error({"WAYPOINTS": waypoints, "HEIGHT_REF": "wgs84", "VERTICAL_DATUM": "egm96",
                  "GEOID": str(tmp_path / "nope.gtx"), "MISSIONS": str(tmp_path / "m")})
    assert msg.startswith("GEOID ") and "no such file" in msg


def test_error_not_a_waypoints_layer(plugin, tmp_path):
    layer = QgsVectorLayer("PointZ?crs=EPSG:32649&field=zone:integer", "pts", "memory")
    f = QgsFeature(layer.fields())
    f.setGeometry(QgsGeometry.fromWkt("POINT Z(800900 2494650 10)"))
    f.setAttributes([1])
    assert layer.dataProvider().addFeatures([f])[0]
    msg = _error({"WAYPOINTS": layer, "MISSIONS": str(tmp_path / "m")})
    assert msg == ("WAYPOINTS: the layer has no field 'flight'; give the Waypoints layer of "
                   "ovp:trajectories or ovp:planflights")


def test_cancel_writes_nothing(waypoints, tmp_path):
    fb = Recorder()
    fb.cancel()
    out = tmp_path / "m"
    res = run({"WAYPOINTS": waypoints, "MISSIONS": str(out)}, fb)
    assert res == {}
    assert not out.exists() or not files(out)
    assert any("Cancelled" in m for m in fb.infos)
