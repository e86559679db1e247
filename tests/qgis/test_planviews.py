"""``processing.run("ovp:planviews", ...)``: the sample campus end to end (once, ~30 s), then
cheap errors, cancel and options on a tiny site of three boxes."""

from __future__ import annotations

import json
import os
import time
from types import SimpleNamespace

import pytest

from .helpers import (
    AlwaysCancelled,
    CancelMidway,
    Recorder,
    one_line_error,
    pre_cancelled,
    runner,
    temporary,
    tiny_site,
)

# .helpers first: without qgis it skips this module (an error with OVP_REQUIRE_QGIS=1)
# isort: split
from qgis.core import QgsRasterLayer, QgsVectorLayer, QgsWkbTypes

pytestmark = pytest.mark.qgis

ALG = "ovp:planviews"
#: the sample tower (campus_buildings: "office tower", 55 m) and the sample ground (about 8 m)
TOWER_HEIGHT = 55.0
GROUND = 8.0
SINKS = ("VIEWS", "INITIAL_VIEWS", "MODEL_POINTS")
LEVELS = {"I", "II", "III", "IV", "V", "VI"}

run = runner(ALG)


def features(layer) -> list[dict]:
    """Attributes (plus ``_z`` and ``_type``) of every feature of a result layer or path."""
    if isinstance(layer, str):
        layer = QgsVectorLayer(layer, "result", "ogr")
    assert layer.isValid()
    names = [f.name() for f in layer.fields()]
    out = []
    for f in layer.getFeatures():
        row = dict(zip(names, f.attributes()))
        geom = f.geometry()
        row["_type"] = geom.wkbType()
        row["_z"] = geom.constGet().z()
        out.append(row)
    return out


# ---------------------------------------------------------------------------------------------
# parameters


def test_parameters_share_the_site_parameters_of_roughmodel(plugin):
    from ovp_planner.processing.compat import FLAG_ADVANCED, FLAG_OPTIONAL
    from ovp_planner.processing.site_params import SiteParameterNames
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    alg = registry.algorithmById(ALG)
    assert alg is not None and alg.displayName() == "Plan optimised views"
    assert alg.group() == "Views" and alg.groupId() == "views"
    rough = registry.algorithmById("ovp:roughmodel")
    params = {p.name(): p for p in alg.parameterDefinitions()}
    for name in SiteParameterNames.SITE_PARAMETERS:
        a, b = params[name], rough.parameterDefinition(name)
        assert (a.type(), a.description(), a.defaultValue(), int(a.flags())) == (
            b.type(), b.description(), b.defaultValue(), int(b.flags())
        ), name
    view_params = {
        "CAMERA": None, "GSD": 0.01, "DISTANCE": None, "OVERLAP": 0.85, "TH": 3.0, "DMAX": None,
        "SEED": 0, "VIEW_SPACING": 0.5, "CONSTRAINT_SPACING": 2.0, "EVALUATION_SPACING": 1.5,
        "GROUND_MARGIN": 20.0, "MAX_AGL": 200.0, "MEMORY_BUDGET": None, "WORKERS": None, "SUBSTITUTION": True,
        "OPTIMIZE_ROUNDS": 2, "RESEED_ROUNDS": 2,
        "FOCAL_MM": 35.0, "SENSOR_W_MM": 35.9, "SENSOR_H_MM": 24.0, "IMAGE_W_PX": 8192,
        "IMAGE_H_PX": 5460,
    }
    for name, default in view_params.items():
        assert params[name].defaultValue() == default, name
    assert params["CAMERA"].options() == ["P1", "FC6310R", "PSDK102S", "IXM-RS150F", "M3E", "M3T", "M30T", "M3D", "M3TD",
                                          "M4E", "M4T", "M4D", "M4TD", "Custom"]
    assert params["CAMERA"].usesStaticStrings()
    optional = {n for n, p in params.items() if p.flags() & FLAG_OPTIONAL}
    assert {"DISTANCE", "DMAX", "EVALUATION_POINTS", "REPORT", "MEMORY_BUDGET", "WORKERS"} <= optional
    assert not {"GSD", "OVERLAP", "TH", "VIEWS", "INITIAL_VIEWS", "MODEL_POINTS"} & optional
    advanced = {n for n, p in params.items() if p.flags() & FLAG_ADVANCED}
    assert {"VIEW_SPACING", "CONSTRAINT_SPACING", "EVALUATION_SPACING", "GROUND_MARGIN", "MAX_AGL",
            "MEMORY_BUDGET", "WORKERS", "SUBSTITUTION", "OPTIMIZE_ROUNDS", "RESEED_ROUNDS", "FOCAL_MM", "SENSOR_W_MM",
            "SENSOR_H_MM", "IMAGE_W_PX", "IMAGE_H_PX"} <= advanced
    assert not {"CAMERA", "GSD", "DISTANCE", "OVERLAP", "TH", "DMAX", "SEED"} & advanced
    assert params["REPORT"].defaultFileExtension() == "json"
    outputs = {o.name() for o in alg.outputDefinitions()}
    assert {*SINKS, "EVALUATION_POINTS", "REPORT", "VIEW_COUNT", "LEVEL_I_PERCENT"} <= outputs
    help_text = alg.shortHelpString()
    for word in ("independent evaluation points", "I-VI", "heading_deg", "pitch_deg", "30 s", "DISTANCE"):
        assert word in help_text
    assert type(alg.createInstance()) is type(alg)


# ---------------------------------------------------------------------------------------------
# the sample campus, once


@pytest.fixture(scope="module")
def campus_run(plugin, campus, tmp_path_factory, layer_disposer):
    out = tmp_path_factory.mktemp("planviews")
    footprints = QgsVectorLayer(campus["footprints"], "campus", "ogr")
    dtm = QgsRasterLayer(campus["dtm"], "campus_dtm")
    assert footprints.isValid() and dtm.isValid()
    paths = {k: str(out / f"{k.lower()}.gpkg") for k in (*SINKS, "EVALUATION_POINTS")}
    paths["REPORT"] = str(out / "report" / "report.json")  # the folder is created
    fb = Recorder()
    t0 = time.perf_counter()
    try:
        res = run(
            {"INPUT": footprints, "HEIGHT_FIELD": "height", "DTM": dtm, "CAMERA": "P1", "GSD": 0.01,
             "OVERLAP": 0.85, **paths},
            fb,
        )
    finally:
        layer_disposer(footprints, dtm)
    seconds = time.perf_counter() - t0
    with open(paths["REPORT"], encoding="utf-8") as f:
        report = json.load(f)
    return SimpleNamespace(
        res=res, fb=fb, paths=paths, report=report, seconds=seconds,
        views=features(paths["VIEWS"]),
    )


def test_campus_outputs(campus_run):
    res, paths = campus_run.res, campus_run.paths
    for key, path in paths.items():
        assert res[key] == path and os.path.getsize(path) > 0
    assert 300 <= res["VIEW_COUNT"] <= 2000, res["VIEW_COUNT"]
    assert len(campus_run.views) == res["VIEW_COUNT"]
    counts = campus_run.report["counts"]
    assert counts["views"] == res["VIEW_COUNT"]
    for key, count in (("INITIAL_VIEWS", counts["initial_views"]), ("MODEL_POINTS", counts["model_points"]),
                       ("EVALUATION_POINTS", counts["evaluation_points"])):
        layer = QgsVectorLayer(paths[key], key, "ogr")
        assert layer.featureCount() == count, key
        assert layer.wkbType() == QgsWkbTypes.PointZ, key
        assert layer.crs().authid() == "EPSG:32649", key  # WGS84 footprints -> their UTM zone
    assert counts["initial_views"] > res["VIEW_COUNT"]
    points = features(paths["MODEL_POINTS"])
    assert {p["level"] for p in points} <= LEVELS
    assert {p["surface"] for p in points} == {"roof", "facade", "ground"}
    assert all(p["h"] >= 0 for p in points)


def test_campus_views_are_pointz_with_absolute_heights(campus_run):
    views = campus_run.views
    layer = QgsVectorLayer(campus_run.paths["VIEWS"], "views", "ogr")
    assert layer.wkbType() == QgsWkbTypes.PointZ
    assert layer.crs().authid() == "EPSG:32649"
    assert [f.name() for f in layer.fields() if f.name() != "fid"] == [
        "view_id", "heading_deg", "pitch_deg", "z_m", "target"
    ]
    bad = [v["heading_deg"] for v in views if not 0.0 <= v["heading_deg"] < 360.0]
    assert not bad, bad[:10]
    assert all(-90.0 - 1e-6 <= v["pitch_deg"] <= 30.0 + 1e-6 for v in views)
    assert all(v["_z"] == pytest.approx(v["z_m"], abs=1e-3) for v in views)
    distance = campus_run.report["distance_m"]
    assert distance == pytest.approx(80.0, abs=0.5)  # 1 cm with the P1's 35 mm and 4.38 um
    nadir = [v for v in views if v["pitch_deg"] < -89.0]
    assert nadir, "no nadir view"
    # absolute heights: the tower's roof views are its top plus the viewing distance
    assert max(v["_z"] for v in nadir) > TOWER_HEIGHT + GROUND
    assert max(v["_z"] for v in nadir) == pytest.approx(TOWER_HEIGHT + GROUND + distance, abs=5.0)
    # nothing below the minimum height above ground (10 m) over the ~8 m ground
    assert min(v["_z"] for v in views) > GROUND + 10.0 - 3.0
    assert len({(round(v["heading_deg"]), round(v["pitch_deg"])) for v in views}) > 10  # obliques too


def test_campus_coverage_and_report(campus_run):
    res, report = campus_run.res, campus_run.report
    assert res["LEVEL_I_PERCENT"] >= 97.0
    assert res["LEVEL_I_PERCENT"] == report["levels"]["I"]["percent"]
    assert type(res["LEVEL_I_PERCENT"]) is float and type(res["VIEW_COUNT"]) is int
    for key in ("counts", "levels", "levels_by_surface", "levels_constraint", "timings_s"):
        assert key in report, key
    assert set(report["levels_by_surface"]) == {"facade", "ground", "roof"}
    assert report["levels"]["total"] == report["counts"]["evaluation_points"]
    assert report["camera"] == "P1" and report["gsd_m"] == pytest.approx(0.01, abs=1e-4)
    assert {"visibility", "optimize", "evaluate"} <= set(report["timings_s"])


def test_campus_feedback(campus_run):
    fb = campus_run.fb
    assert max(fb.progress) == 100
    assert fb.progress == sorted(fb.progress), "progress never goes back"
    assert any("18 buildings" in m for m in fb.infos)
    assert any("independent evaluation points" in m for m in fb.infos)
    assert any("constraint points" in m for m in fb.infos)
    assert len(fb.console) == 2  # evaluation and constraint level tables
    for table in fb.console:
        assert all(word in table for word in ("all", "roof", "facade", "ground", "percent", "VI"))
    assert not any("Traceback" in m for m in fb.infos + fb.warnings)
    print(f"campus run: {campus_run.seconds:.1f} s, {campus_run.res['VIEW_COUNT']} views, "
          f"level I {campus_run.res['LEVEL_I_PERCENT']} %")


# ---------------------------------------------------------------------------------------------
# a tiny site: three boxes in UTM 49N

#: fast settings for the tiny site (a few seconds): 20 m away, sparse views and points
FAST = {"DISTANCE": 20, "OVERLAP": 0.6, "VIEW_SPACING": 1.0, "CONSTRAINT_SPACING": 4,
        "EVALUATION_SPACING": 3, "GROUND_MARGIN": 5}


@pytest.fixture
def tiny(plugin):
    return tiny_site()


def _error(params: dict) -> str:
    return one_line_error(run, {**temporary(SINKS), **params})


def test_error_overlap_out_of_range(tiny):
    msg = _error({"INPUT": tiny, "OVERLAP": 1.5})
    assert msg == "OVERLAP must be in (0, 1), got 1.5"


def test_error_distance_inside_the_safety_margin(tiny):
    msg = _error({"INPUT": tiny, "DISTANCE": 3, "MARGIN": 5})
    assert "safe-flying zone" in msg
    assert "DISTANCE" in msg or "GSD" in msg
    assert "MARGIN" in msg and "3.0 m" in msg


def test_error_custom_camera_focal_length(tiny):
    msg = _error({"INPUT": tiny, "CAMERA": "Custom", "FOCAL_MM": 0})
    assert msg == "FOCAL_MM must be > 0 mm, got 0"  # the option's range, checked by the core


def test_error_gsd_and_dmax_name_their_parameters(tiny):
    assert _error({"INPUT": tiny, "GSD": 0}).startswith("GSD must be > 0")
    assert _error({"INPUT": tiny, **FAST, "DMAX": 0}).startswith("DMAX must be > 0")


def test_error_memory_budget_names_the_parameter(tiny):
    msg = _error({"INPUT": tiny, **FAST, "MEMORY_BUDGET": 0.01, "CONSTRAINT_SPACING": 0.5})
    assert msg.startswith("MEMORY_BUDGET 0.01 GB is too small") and msg.endswith("give a larger MEMORY_BUDGET"), msg



def test_error_no_site_input(plugin):
    assert "no site input" in _error({"DISTANCE": 20})


def test_custom_camera_and_optional_outputs(tiny, tmp_path):
    """A custom camera (the FC6310R's numbers) plans views; skipped optional outputs are absent."""
    fb = Recorder()
    res = run(
        {"INPUT": tiny, **FAST, "CAMERA": "Custom", "FOCAL_MM": "8.8", "SENSOR_W_MM": "13.2",
         "SENSOR_H_MM": "8.8", "IMAGE_W_PX": "5472", "IMAGE_H_PX": "3648", "SEED": "3",
         "SUBSTITUTION": "false", **temporary(SINKS)},
        fb,
    )
    assert "EVALUATION_POINTS" not in res and "REPORT" not in res
    assert res["VIEW_COUNT"] == res["VIEWS"].featureCount() > 0
    assert 0.0 <= res["LEVEL_I_PERCENT"] <= 100.0
    assert any("(custom, GSD" in m for m in fb.infos)
    assert max(fb.progress) == 100
    views = features(res["VIEWS"])
    assert all(v["_type"] == QgsWkbTypes.PointZ for v in views)
    # views stand outside the 5 m safety margin, 20 m (up to x1.15) from their points
    assert all(v["_z"] > 10.0 - 1e-6 for v in views)


# ---------------------------------------------------------------------------------------------
# cancel: a cancelled run returns {} and writes nothing (CancelMidway: past 30 %, inside the
# visibility, after the site was built)


@pytest.mark.parametrize("make_feedback", [AlwaysCancelled, pre_cancelled, CancelMidway])
def test_cancel_stops_without_outputs(tiny, tmp_path, make_feedback):
    fb = make_feedback()
    out = {k: str(tmp_path / f"{k}.gpkg") for k in (*SINKS, "EVALUATION_POINTS")}
    report = tmp_path / "report.json"
    res = run({"INPUT": tiny, **FAST, **out, "REPORT": str(report)}, fb)
    assert res == {}
    assert not any(os.path.exists(p) for p in out.values())
    assert not report.exists()
    assert fb.progress == [] or max(fb.progress) < 100
    if make_feedback is CancelMidway:
        assert max(fb.progress) > 30 and any("model with 3 buildings" in m for m in fb.infos)
    assert any("Cancelled" in m for m in fb.infos)


def test_reseed_rounds_reach_the_optimiser(tiny, tmp_path):
    """RESEED_ROUNDS (a string, as qgis_process passes it) is the optimiser's reseed rounds: 0
    runs none, the default 2 never keeps more views."""
    reports = {}
    for rounds in ("0", "2"):
        report = tmp_path / f"report_{rounds}.json"
        res = run({"INPUT": tiny, **FAST, "RESEED_ROUNDS": rounds, "REPORT": str(report), **temporary(SINKS)})
        reports[rounds] = (res["VIEW_COUNT"], json.loads(report.read_text())["optimize"])
    assert reports["0"][1]["reseed_removed"] == 0 and "reseed_s" not in reports["0"][1]
    assert "reseed_s" in reports["2"][1]
    assert reports["2"][0] == reports["0"][0] - reports["2"][1]["reseed_removed"]


def test_optimize_rounds_reach_the_optimiser(tiny, tmp_path):
    """OPTIMIZE_ROUNDS (a string, as qgis_process passes it) is the optimiser's rounds: 0 runs
    steps 1 and 2 once, the default 2 may remove more views and never keeps more."""
    reports = {}
    for rounds in ("0", "2"):
        report = tmp_path / f"report_{rounds}.json"
        res = run({"INPUT": tiny, **FAST, "OPTIMIZE_ROUNDS": rounds, "REPORT": str(report), **temporary(SINKS)})
        reports[rounds] = (res["VIEW_COUNT"], json.loads(report.read_text())["optimize"])
    assert reports["0"][1].get("rounds", 0) == 0 and not reports["0"][1].get("removed_in_rounds")
    assert reports["2"][0] <= reports["0"][0]
