"""``qgis_process`` end to end: a fresh profile, the plugin from QGIS_PLUGINPATH, string params.

Debian's ``/usr/bin/qgis_process`` wrapper is broken (``--noversioncheck``), so the binary
``qgis_process.bin`` is called directly.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sysconfig
from pathlib import Path

import pytest

try:
    import qgis.core  # noqa: F401 (only to decide between skip and fail)
except ImportError:
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise
    pytest.skip("qgis is not importable (OVP_REQUIRE_QGIS=1 makes this an error)", allow_module_level=True)

pytestmark = pytest.mark.qgis

QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
TIMEOUT = 600

if not os.path.exists(QGIS_PROCESS):
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise RuntimeError(f"{QGIS_PROCESS} not found (OVP_REQUIRE_QGIS=1)")
    pytest.skip("qgis_process.bin is not installed", allow_module_level=True)


def _repo_root() -> Path:
    import ovp_planner

    return Path(ovp_planner.__file__).resolve().parent


@pytest.fixture(scope="module")
def qp(tmp_path_factory):
    """Runs qgis_process with a fresh profile in which ``ovp_planner`` is enabled."""
    root = tmp_path_factory.mktemp("qgis_process")
    profile = root / "profile"
    plugins = root / "plugins"
    profile.mkdir()
    plugins.mkdir()
    (plugins / "ovp_planner").symlink_to(_repo_root(), target_is_directory=True)
    # Nothing of the pytest-qgis session (its profile, options path) leaks into the child.
    env = {k: v for k, v in os.environ.items() if not k.startswith("QGIS_")}
    env.update(
        QGIS_CUSTOM_CONFIG_PATH=str(profile),
        QGIS_PLUGINPATH=str(plugins),
        PYTHONPATH=sysconfig.get_paths()["purelib"],
        QT_QPA_PLATFORM="offscreen",
    )

    def caller(extra_env: dict[str, str]):
        def call(*args: str) -> subprocess.CompletedProcess:
            return subprocess.run(
                [QGIS_PROCESS, *args], env={**env, **extra_env}, cwd=str(root), capture_output=True,
                text=True, timeout=TIMEOUT,
            )

        call.with_env = lambda **more: caller({**extra_env, **more})
        return call

    call = caller({})
    enabled = call("plugins", "enable", "ovp_planner")
    assert enabled.returncode == 0, enabled.stdout + enabled.stderr
    ini = (profile / "profiles" / "default" / "QGIS" / "QGIS3.ini").read_text(encoding="utf-8")
    assert "ovp_planner=true" in ini
    return call


def _no_heights_geojson(path: Path) -> str:
    """One WGS84 footprint near the sample site, with a name and no height."""
    lon, lat = 113.9300, 22.5300
    d = 0.0002
    ring = [[lon, lat], [lon + d, lat], [lon + d, lat + d], [lon, lat + d], [lon, lat]]
    fc = {
        "type": "FeatureCollection",
        "features": [
            {"type": "Feature", "properties": {"name": "hall"}, "geometry": {"type": "Polygon", "coordinates": [ring]}}
        ],
    }
    path.write_text(json.dumps(fc), encoding="utf-8")
    return str(path)


def _count(path: str) -> int:
    from osgeo import ogr

    ds = ogr.Open(path)
    assert ds is not None, path
    try:
        return ds.GetLayer(0).GetFeatureCount()
    finally:
        ds = None  # noqa: F841


def test_plugins_lists_ovp_planner(qp):
    res = qp("plugins")
    assert res.returncode == 0, res.stderr
    line = [ln for ln in res.stdout.splitlines() if "ovp_planner" in ln]
    assert line, res.stdout
    assert "*" in line[0], "ovp_planner is listed but not enabled"


def test_help_lists_parameters(qp):
    res = qp("help", "ovp:roughmodel")
    assert res.returncode == 0, res.stderr
    for name in ("INPUT", "HEIGHT_FIELD", "DSM", "DTM", "MESH", "MESH_ORIGIN", "CITYJSON", "CITYJSON_CRS",
                 "LOD", "CITYJSON_AS", "MARGIN", "MIN_AGL", "BUILDINGS", "SAFE_ZONE", "MESH_OUTPUT"):
        assert name in res.stdout
    assert "Per-feature rule" in res.stdout


def test_run_footprints_json(qp, campus, tmp_path):
    import trimesh

    out = {"BUILDINGS": tmp_path / "b.gpkg", "SAFE_ZONE": tmp_path / "s.gpkg", "MESH_OUTPUT": tmp_path / "m.ply"}
    res = qp(
        "--json", "run", "ovp:roughmodel", "--",
        f"INPUT={campus['footprints']}", "HEIGHT_FIELD=height", "MARGIN=6",
        *(f"{k}={v}" for k, v in out.items()),
    )
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    results = doc["results"]
    assert results["BUILDING_COUNT"] == 18
    for key, path in out.items():
        assert Path(results[key]).resolve() == path.resolve()
        assert path.is_file() and path.stat().st_size > 0
    assert _count(str(out["BUILDINGS"])) == 18
    assert _count(str(out["SAFE_ZONE"])) == 18
    mesh = trimesh.load(str(out["MESH_OUTPUT"]), force="mesh")
    assert len(mesh.faces) > 100
    # the strings arrived as numbers and a field name
    assert doc["inputs"]["MARGIN"] in ("6", 6, 6.0)
    assert "Traceback" not in res.stderr


def test_run_dsm_only_text_mode(qp, campus, tmp_path):
    b, s = tmp_path / "b.gpkg", tmp_path / "s.gpkg"
    res = qp("run", "ovp:roughmodel", "--", f"DSM={campus['dsm']}", f"DTM={campus['dtm']}",
             f"BUILDINGS={b}", f"SAFE_ZONE={s}")
    assert res.returncode == 0, res.stderr
    assert "100" in res.stdout and "BUILDING_COUNT" in res.stdout
    assert _count(str(b)) > 0 and _count(str(s)) > 0


def test_run_cityjson_boxes(qp, tmp_path):
    """CITYJSON, CITYJSON_CRS, LOD and CITYJSON_AS as qgis_process strings (the Den Haag sample)."""
    shared = Path(os.environ.get("OVP_SHARED", _repo_root().parent / "shared"))
    src = shared / "data" / "cityjson" / "DH_01_subs.city.json"
    if not src.is_file():
        if os.environ.get("CI"):
            pytest.fail(f"shared data missing in CI: {src}")
        pytest.skip(f"no shared data at {src}")
    b, s = tmp_path / "b.gpkg", tmp_path / "s.gpkg"
    res = qp("--json", "run", "ovp:roughmodel", "--", f"CITYJSON={src}", "CITYJSON_CRS=EPSG:7415", "LOD=2",
             "CITYJSON_AS=boxes", f"BUILDINGS={b}", f"SAFE_ZONE={s}")
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["results"]["BUILDING_COUNT"] == 4
    assert _count(str(b)) == 4 and _count(str(s)) > 0


@pytest.mark.parametrize("json_mode", [False, True], ids=["text", "json"])
def test_run_failure_is_one_error_line(qp, tmp_path, json_mode):
    src = _no_heights_geojson(tmp_path / "hall_footprints.geojson")
    res = qp(
        *(["--json"] if json_mode else []), "run", "ovp:roughmodel", "--",
        f"INPUT={src}", f"BUILDINGS={tmp_path / 'b.gpkg'}", f"SAFE_ZONE={tmp_path / 's.gpkg'}",
    )
    assert res.returncode == 1
    assert "Traceback" not in res.stderr and "Traceback" not in res.stdout
    # the core's message, on one line, naming the layer (qgis_process names it after the file)
    ours = [ln for ln in res.stderr.splitlines() if "hall_footprints: " in ln]
    assert ours, res.stderr
    message = ours[0].split("hall_footprints: ", 1)[1]
    assert "no height field" in message and "DSM" in message
    assert all(ln.endswith(message) for ln in ours)
    if json_mode:
        assert res.stdout.strip() == ""  # --json prints nothing on failure
    else:
        errors = [ln for ln in res.stderr.splitlines() if ln.startswith("ERROR:")]
        assert errors == [f"ERROR:\thall_footprints: {message}"], res.stderr
    assert not (tmp_path / "b.gpkg").exists()


def test_misbound_wheels_load_no_algorithm(qp):
    """Without the RTLD_DEEPBIND preload (processing/native.py) the pip wheels of shapely and
    pyproj bind to QGIS's GEOS/PROJ inside qgis_process; the provider must then refuse to load
    its algorithm rather than compute with broken geometry, and say so in one stderr line (the
    plugin registers no provider then).  (The process may still crash at exit: that is the
    mis-bound library, which is why the preload exists.)"""
    res = qp.with_env(OVP_NO_DEEPBIND="1")("list")
    assert "OVP Planner algorithms are not loaded" in res.stderr and "GEOS" in res.stderr, res.stdout + res.stderr
    assert "ovp:roughmodel" not in res.stdout
    ok = qp("list")
    assert ok.returncode == 0, ok.stderr
    assert "ovp:roughmodel" in ok.stdout and "ovp:planviews" in ok.stdout


# ---------------------------------------------------------------------------------------------
# ovp:planviews

#: fast settings for the tiny site (a few seconds): 20 m away, sparse views and points
FAST_VIEWS = ("DISTANCE=20", "OVERLAP=0.6", "VIEW_SPACING=1", "CONSTRAINT_SPACING=4",
              "EVALUATION_SPACING=3", "GROUND_MARGIN=5")


def _tiny_site_gpkg(path: Path) -> str:
    """Three boxes (20 x 20 m, 12/20/8 m high) in UTM 49N near the sample site, as a GeoPackage."""
    from osgeo import ogr, osr

    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32649)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    layer = ds.CreateLayer("tiny_site", srs, ogr.wkbPolygon)
    layer.CreateField(ogr.FieldDefn("height", ogr.OFTReal))
    x0, y0 = 800900.0, 2494650.0
    for x, y, h in ((x0, y0, 12.0), (x0 + 40, y0, 20.0), (x0, y0 + 40, 8.0)):
        f = ogr.Feature(layer.GetLayerDefn())
        f.SetGeometry(ogr.CreateGeometryFromWkt(
            f"POLYGON(({x} {y},{x + 20} {y},{x + 20} {y + 20},{x} {y + 20},{x} {y}))"
        ))
        f.SetField("height", h)
        layer.CreateFeature(f)
    ds = None  # noqa: F841 (closes the file)
    return str(path)


def test_help_lists_planviews_parameters(qp):
    res = qp("help", "ovp:planviews")
    assert res.returncode == 0, res.stderr
    for name in ("INPUT", "HEIGHT_FIELD", "DSM", "MARGIN", "CAMERA", "GSD", "DISTANCE", "OVERLAP",
                 "TH", "DMAX", "MEMORY_BUDGET", "WORKERS", "FOCAL_MM", "VIEWS", "INITIAL_VIEWS", "MODEL_POINTS",
                 "EVALUATION_POINTS", "REPORT", "VIEW_COUNT", "LEVEL_I_PERCENT"):
        assert name in res.stdout, name
    assert "independent evaluation points" in res.stdout


def test_run_planviews_tiny_site(qp, tmp_path):
    src = _tiny_site_gpkg(tmp_path / "tiny_site.gpkg")
    out = {k: tmp_path / f"{k.lower()}.gpkg" for k in ("VIEWS", "INITIAL_VIEWS", "MODEL_POINTS")}
    report = tmp_path / "report.json"
    res = qp(
        "--json", "run", "ovp:planviews", "--", f"INPUT={src}", "HEIGHT_FIELD=height", "CAMERA=P1",
        *FAST_VIEWS, *(f"{k}={v}" for k, v in out.items()), f"REPORT={report}",
    )
    assert res.returncode == 0, res.stderr
    results = json.loads(res.stdout)["results"]
    assert results["VIEW_COUNT"] > 0
    for key, path in out.items():
        assert Path(results[key]).resolve() == path.resolve()
        assert path.is_file() and path.stat().st_size > 0
    assert _count(str(out["VIEWS"])) == results["VIEW_COUNT"]
    assert _count(str(out["INITIAL_VIEWS"])) >= results["VIEW_COUNT"]
    from osgeo import ogr

    ds = ogr.Open(str(out["VIEWS"]))
    try:
        assert ds.GetLayer(0).GetGeomType() == ogr.wkbPoint25D
    finally:
        ds = None  # noqa: F841
    doc = json.loads(report.read_text(encoding="utf-8"))
    assert doc["counts"]["views"] == results["VIEW_COUNT"]
    assert results["LEVEL_I_PERCENT"] == doc["levels"]["I"]["percent"]
    assert "EVALUATION_POINTS" not in results or not results["EVALUATION_POINTS"]
    assert "Traceback" not in res.stderr


def test_run_planviews_on_dask_workers_gives_the_in_process_plan(qp, tmp_path):
    """WORKERS=2 starts Dask workers from qgis_process (not a Python executable) and gives the
    plan that WORKERS=0 gives in QGIS's own process."""
    pytest.importorskip("distributed")
    src = _tiny_site_gpkg(tmp_path / "tiny_site.gpkg")
    docs = {}
    for workers in (0, 2):
        report = tmp_path / f"report{workers}.json"
        res = qp(
            "--json", "run", "ovp:planviews", "--", f"INPUT={src}", "HEIGHT_FIELD=height", "CAMERA=P1",
            *FAST_VIEWS, f"WORKERS={workers}", f"VIEWS={tmp_path / f'views{workers}.gpkg'}",
            f"INITIAL_VIEWS={tmp_path / f'init{workers}.gpkg'}", f"MODEL_POINTS={tmp_path / f'mp{workers}.gpkg'}",
            f"REPORT={report}",
        )
        assert res.returncode == 0, res.stderr
        docs[workers] = json.loads(report.read_text(encoding="utf-8"))
    assert docs[0]["engine"] == {"engine": "in-process"}
    assert docs[2]["engine"]["engine"] == "dask" and docs[2]["engine"]["workers"] == 2
    for key in ("counts", "levels", "levels_constraint"):
        assert docs[0][key] == docs[2][key], key


def _wgs84_area(path: Path, pad: float) -> list[tuple[float, float]]:
    """The tiny site's bounding box ``pad`` m larger, as a WGS84 GeoJSON polygon at ``path``;
    returns its ring in UTM 49N, the vertices as the site's frame reprojects them."""
    from pyproj import Transformer

    x0, y0 = 800900.0 - pad, 2494650.0 - pad
    x1, y1 = 800960.0 + pad, 2494710.0 + pad
    to_wgs84 = Transformer.from_crs("EPSG:32649", "EPSG:4326", always_xy=True)
    ring = [to_wgs84.transform(x, y) for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0))]
    fc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[list(p) for p in ring]]}}
    ]}
    path.write_text(json.dumps(fc), encoding="utf-8")
    to_utm = Transformer.from_crs("EPSG:4326", "EPSG:32649", always_xy=True)
    return [to_utm.transform(*p) for p in json.loads(path.read_text(encoding="utf-8"))["features"][0]
            ["geometry"]["coordinates"][0]]


def test_run_planflights_tiny_site(qp, tmp_path):
    """With FLIGHT_AREA a WGS84 file given as a path (smaller than the default area, the
    footprints + 21 m): every waypoint lies inside it, and the report has the safety audit."""
    import shapely

    src = _tiny_site_gpkg(tmp_path / "tiny_site.gpkg")
    ring = _wgs84_area(tmp_path / "flight_area.geojson", 15.0)
    out = {k: tmp_path / f"{k.lower()}.gpkg" for k in ("ZONES_OUT", "SUBZONES", "FLIGHTS", "WAYPOINTS", "VIEWS")}
    report = tmp_path / "report.json"
    res = qp(
        "--json", "run", "ovp:planflights", "--", f"INPUT={src}", "HEIGHT_FIELD=height", "CAMERA=P1",
        "DRONES=2", "DRONE=P4RTK", *FAST_VIEWS, *(f"{k}={v}" for k, v in out.items()),
        f"FLIGHT_AREA={tmp_path / 'flight_area.geojson'}", f"REPORT={report}",
    )
    assert res.returncode == 0, res.stderr
    results = json.loads(res.stdout)["results"]
    assert results["FLIGHT_COUNT"] >= 2
    assert _count(str(out["ZONES_OUT"])) == 2
    assert _count(str(out["FLIGHTS"])) == results["FLIGHT_COUNT"]
    from osgeo import ogr

    ds = ogr.Open(str(out["FLIGHTS"]))
    try:
        assert ds.GetLayer(0).GetGeomType() == ogr.wkbLineString25D
    finally:
        ds = None  # noqa: F841
    area = shapely.Polygon(ring)
    ds = ogr.Open(str(out["WAYPOINTS"]))
    try:
        layer = ds.GetLayer(0)
        assert layer.GetSpatialRef().GetAuthorityCode(None) == "32649"
        pts = [shapely.Point(f.GetGeometryRef().GetX(), f.GetGeometryRef().GetY()) for f in layer]
    finally:
        ds = None  # noqa: F841
    assert pts and max(area.distance(p) for p in pts) <= 1e-6
    doc = json.loads(report.read_text(encoding="utf-8"))
    assert doc["safety"]["ok"] and doc["safety"]["share_outside_extent"] == 0.0
    assert doc["site"]["obstacles"]["flight_area_m2"] == pytest.approx(area.area, rel=1e-6)
    assert "Traceback" not in res.stderr


def test_help_lists_fullpipeline_site_parameters(qp):
    res = qp("help", "ovp:fullpipeline")
    assert res.returncode == 0, res.stderr
    for name in ("INPUT", "MARGIN", "MIN_AGL", "FLIGHT_AREA", "EXTENT_BUFFER", "CAMERA", "DRONES",
                 "FORMATS", "MISSIONS", "REPORT"):
        assert name in res.stdout, name
    assert "safety audit" in res.stdout


def test_run_planviews_error_names_the_parameter(qp, tmp_path):
    src = _tiny_site_gpkg(tmp_path / "tiny_site.gpkg")
    views = tmp_path / "views.gpkg"
    res = qp("run", "ovp:planviews", "--", f"INPUT={src}", "OVERLAP=1.5", f"VIEWS={views}",
             f"INITIAL_VIEWS={tmp_path / 'i.gpkg'}", f"MODEL_POINTS={tmp_path / 'm.gpkg'}")
    assert res.returncode == 1
    errors = [ln for ln in res.stderr.splitlines() if ln.startswith("ERROR:")]
    assert errors == ["ERROR:\tOVERLAP must be in (0, 1), got 1.5"], res.stderr
    assert "Traceback" not in res.stderr
    assert not views.exists()


# ---------------------------------------------------------------------------------------------
# ovp:zones, ovp:trajectories, ovp:exportmissions: chained through files, as a planner would


@pytest.fixture(scope="module")
def tiny_views(qp, tmp_path_factory) -> dict[str, str]:
    """The tiny site and its optimised views, written by ``ovp:planviews`` through qgis_process."""
    root = tmp_path_factory.mktemp("tiny_views")
    src = _tiny_site_gpkg(root / "tiny_site.gpkg")
    views = root / "views.gpkg"
    res = qp("run", "ovp:planviews", "--", f"INPUT={src}", "HEIGHT_FIELD=height", *FAST_VIEWS,
             f"VIEWS={views}", f"INITIAL_VIEWS={root / 'i.gpkg'}", f"MODEL_POINTS={root / 'm.gpkg'}")
    assert res.returncode == 0, res.stderr
    return {"site": src, "views": str(views)}


def test_help_lists_zones_and_export_parameters(qp):
    res = qp("help", "ovp:zones")
    assert res.returncode == 0, res.stderr
    for name in ("INPUT", "VIEWS", "DRONES", "DRONE", "ZONES", "SPEED", "SHOT_TIME", "SUBZONE_AREA",
                 "ZONES_OUT", "SUBZONES", "VIEWS_OUT", "ZONE_COUNT"):
        assert name in res.stdout, name
    res = qp("help", "ovp:exportmissions")
    assert res.returncode == 0, res.stderr
    for name in ("WAYPOINTS", "FORMATS", "FIRMWARE", "DRONE", "CAMERA", "SPEED", "SHOT_TIME", "HEIGHT_REF",
                 "VERTICAL_DATUM", "GEOID", "MISSIONS", "FILE_COUNT"):
        assert name in res.stdout, name
    listed = qp("list")
    for alg in ("ovp:zones", "ovp:trajectories", "ovp:exportmissions", "ovp:fullpipeline"):
        assert alg in listed.stdout, alg


def test_run_zones_tiny_site(qp, tiny_views, tmp_path):
    out = {k: tmp_path / f"{k.lower()}.gpkg" for k in ("ZONES_OUT", "SUBZONES", "VIEWS_OUT")}
    res = qp("--json", "run", "ovp:zones", "--", f"INPUT={tiny_views['site']}", "HEIGHT_FIELD=height",
             f"VIEWS={tiny_views['views']}", "DRONES=2", "DRONE=P4RTK", "SUBZONE_AREA=500",
             *(f"{k}={v}" for k, v in out.items()))
    assert res.returncode == 0, res.stderr
    results = json.loads(res.stdout)["results"]
    assert results["ZONE_COUNT"] == 2
    assert _count(str(out["ZONES_OUT"])) == 2
    assert _count(str(out["SUBZONES"])) >= 2  # 1200 m2 of roofs, at most 500 per sub-zone
    assert _count(str(out["VIEWS_OUT"])) == _count(tiny_views["views"])
    from osgeo import ogr

    ds = ogr.Open(str(out["VIEWS_OUT"]))
    try:
        layer = ds.GetLayer(0)
        assert {f.GetField("zone") for f in layer} == {1, 2}
    finally:
        ds = None  # noqa: F841
    assert "Traceback" not in res.stderr


def test_run_zones_error_is_one_line(qp, tiny_views, tmp_path):
    res = qp("run", "ovp:zones", "--", f"INPUT={tiny_views['site']}", "HEIGHT_FIELD=height",
             f"VIEWS={tiny_views['views']}", "DRONES=0", f"ZONES_OUT={tmp_path / 'z.gpkg'}",
             f"SUBZONES={tmp_path / 's.gpkg'}", f"VIEWS_OUT={tmp_path / 'v.gpkg'}")
    assert res.returncode == 1
    errors = [ln for ln in res.stderr.splitlines() if ln.startswith("ERROR:")]
    assert errors == ["ERROR:\tDRONES must be >= 1, got 0"], res.stderr
    assert not (tmp_path / "z.gpkg").exists()


def test_run_trajectories_then_exportmissions(qp, tiny_views, tmp_path):
    wps = tmp_path / "waypoints.gpkg"
    res = qp("--json", "run", "ovp:trajectories", "--", f"INPUT={tiny_views['site']}", "HEIGHT_FIELD=height",
             f"VIEWS={tiny_views['views']}", "DRONES=2", "DRONE=QUAD", f"FLIGHTS={tmp_path / 'f.gpkg'}",
             f"WAYPOINTS={wps}")
    assert res.returncode == 0, res.stderr
    n_flights = json.loads(res.stdout)["results"]["FLIGHT_COUNT"]
    assert n_flights >= 2 and _count(str(tmp_path / "f.gpkg")) == n_flights
    missions = tmp_path / "missions"
    # several formats: the parameter repeated (qgis_process makes a list of it)
    res = qp("--json", "run", "ovp:exportmissions", "--", f"WAYPOINTS={wps}", "FORMATS=plan", "FORMATS=wpl",
             "FIRMWARE=ardupilot", "DRONE=QUAD", f"MISSIONS={missions}")
    assert res.returncode == 0, res.stderr
    results = json.loads(res.stdout)["results"]
    files = sorted(p.relative_to(missions).as_posix() for p in missions.rglob("*") if p.is_file())
    assert results["FILE_COUNT"] == len(files) == 2 * n_flights
    assert Path(results["MISSIONS"]).resolve() == missions.resolve()
    assert {Path(f).suffix for f in files} == {".plan", ".waypoints"}
    assert all(re.fullmatch(r"zone_(\d+)/z\1_f\d+\.(plan|waypoints)", f) for f in files)
    from ovp_planner.core.missions.qgc import read_plan, validate_plan

    plan = next(missions.rglob("*.plan"))
    assert read_plan(plan)
    assert validate_plan(json.loads(plan.read_text(encoding="utf-8"))) == []
    # a format the drone cannot fly: one line, nothing written
    bad = tmp_path / "bad"
    res = qp("run", "ovp:exportmissions", "--", f"WAYPOINTS={wps}", "FORMATS=wpml", "DRONE=QUAD",
             f"MISSIONS={bad}")
    assert res.returncode == 1
    errors = [ln for ln in res.stderr.splitlines() if ln.startswith("ERROR:")]
    assert len(errors) == 1 and "QUAD" in errors[0], res.stderr
    assert not bad.exists() or not any(bad.rglob("*.kmz"))
    assert "Traceback" not in res.stderr


def test_run_evaluate_missions_and_views(qp, tiny_views, tmp_path):
    """ovp:evaluate through qgis_process (string parameters): the missions written by
    ovp:exportmissions and the views layer they were made from score alike."""
    wps = tmp_path / "waypoints.gpkg"
    res = qp("run", "ovp:trajectories", "--", f"INPUT={tiny_views['site']}", "HEIGHT_FIELD=height",
             f"VIEWS={tiny_views['views']}", "DRONE=QUAD", f"FLIGHTS={tmp_path / 'f.gpkg'}", f"WAYPOINTS={wps}")
    assert res.returncode == 0, res.stderr
    missions = tmp_path / "missions"
    res = qp("run", "ovp:exportmissions", "--", f"WAYPOINTS={wps}", "FORMATS=plan", "DRONE=QUAD", f"MISSIONS={missions}")
    assert res.returncode == 0, res.stderr
    site = (f"INPUT={tiny_views['site']}", "HEIGHT_FIELD=height", *(p for p in FAST_VIEWS if p.split("=")[0] in
                                                                   ("DISTANCE", "EVALUATION_SPACING", "GROUND_MARGIN")))
    report = tmp_path / "evaluate.json"
    res = qp("--json", "run", "ovp:evaluate", "--", *site, f"MISSION_FOLDER={missions}",
             f"EVALUATION_POINTS={tmp_path / 'ep.gpkg'}", f"HOLES={tmp_path / 'holes.gpkg'}", f"REPORT={report}")
    assert res.returncode == 0, res.stderr
    from_missions = json.loads(res.stdout)["results"]
    assert from_missions["PHOTO_COUNT"] == _count(tiny_views["views"])
    assert from_missions["AUDIT_OK"] is True
    assert _count(str(tmp_path / "ep.gpkg")) == json.loads(report.read_text())["counts"]["evaluation_points"]
    res = qp("--json", "run", "ovp:evaluate", "--", *site, f"POSES={tiny_views['views']}",
             f"EVALUATION_POINTS={tmp_path / 'ep2.gpkg'}")
    assert res.returncode == 0, res.stderr
    from_views = json.loads(res.stdout)["results"]
    assert abs(from_views["LEVEL_I_PERCENT"] - from_missions["LEVEL_I_PERCENT"]) <= 0.2
    # a file of no mission format: one error line
    bad = tmp_path / "notes.waypoints"
    bad.write_text("not a mission\n")
    res = qp("run", "ovp:evaluate", "--", *site, f"MISSION={bad}")
    assert res.returncode == 1
    errors = [ln for ln in res.stderr.splitlines() if ln.startswith("ERROR:")]
    assert len(errors) == 1 and "notes.waypoints" in errors[0], res.stderr
