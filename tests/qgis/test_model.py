"""The shipped Graphical Modeler model ``ovp:ovp_pipeline`` ("Plan a site (model)"): it loads, it
chains the ``ovp:`` algorithms in the pipeline's order, it is one of our provider's algorithms
(toolbox and ``qgis_process list``), and it runs end to end on a small site into mission files.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from .helpers import Recorder, files, runner, tiny_site

# .helpers first: without qgis it skips this module (an error with OVP_REQUIRE_QGIS=1)
# isort: split
from qgis.core import QgsApplication, QgsProcessingModelAlgorithm, QgsWkbTypes

from .test_qgis_process import _tiny_site_gpkg, qp  # noqa: F401 (qp: a fixture)

pytestmark = pytest.mark.qgis

ALG = "ovp:ovp_pipeline"
#: the chain: child id -> its ovp: algorithm, in the order the model runs them
CHAIN = {
    "roughmodel": "ovp:roughmodel",
    "planviews": "ovp:planviews",
    "zones": "ovp:zones",
    "trajectories": "ovp:trajectories",
    "exportmissions": "ovp:exportmissions",
}
#: the model's layer outputs (``<child id>:<output>``)
LAYERS = ("roughmodel:BUILDINGS", "roughmodel:SAFE_ZONE", "planviews:VIEWS", "zones:ZONES", "zones:SUBZONES",
          "trajectories:FLIGHTS", "trajectories:WAYPOINTS")
#: a coarse GSD for the tiny site (the P1 at 0.5 cm: 40 m away) and sparse views
FAST = {"CAMERA": "P1", "GSD": 0.005, "OVERLAP": 0.6}

run = runner(ALG)


def _model_file() -> Path:
    from ovp_planner.processing.models import MODELS_DIR

    return Path(MODELS_DIR) / "ovp_pipeline.model3"


def test_model_file_loads_and_chains_the_ovp_algorithms(plugin):
    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(str(_model_file()))
    assert model.name() == "Plan a site (model)" and model.group() == "OVP Planner"
    children = model.childAlgorithms()
    assert {cid: c.algorithmId() for cid, c in children.items()} == CHAIN
    assert all(c.algorithm() is not None for c in children.values())
    # each step waits for every step before it, and for no later one
    ids = list(CHAIN)
    for k, cid in enumerate(ids):
        assert model.dependsOnChildAlgorithms(cid) == set(ids[:k]), cid
    # the data flows through the layers: views -> zones -> trajectories -> export
    sources = {
        (cid, name): [(s.outputChildId(), s.outputName()) for s in srcs if s.outputChildId()]
        for cid, c in children.items() for name, srcs in c.parameterSources().items()
    }
    assert sources[("zones", "VIEWS")] == [("planviews", "VIEWS")]
    assert sources[("trajectories", "VIEWS")] == [("zones", "VIEWS_OUT")]
    assert sources[("trajectories", "ZONES")] == [("zones", "ZONES_OUT")]
    assert sources[("exportmissions", "WAYPOINTS")] == [("trajectories", "WAYPOINTS")]
    # every model input is a parameter of the algorithms that take it, same name
    params = {p.name() for p in model.parameterDefinitions() if not p.isDestination()}
    assert {"INPUT", "HEIGHT_FIELD", "DSM", "DTM", "CAMERA", "GSD", "DRONES", "DRONE", "FORMATS"} <= params
    ok, errors = model.validate()
    assert ok, errors


def test_model_is_an_algorithm_of_the_provider(plugin):
    from ovp_planner.processing.models import load_models

    registry = QgsApplication.processingRegistry()
    alg = registry.algorithmById(ALG)
    assert alg is not None, [a.id() for a in registry.providerById("ovp").algorithms()]
    assert alg.provider().id() == "ovp"
    assert alg.name() == "ovp_pipeline" and alg.displayName() == "Plan a site (model)"
    assert alg.group() == "OVP Planner"
    assert [m.name() for m in load_models()] == ["ovp_pipeline"]
    # an instance (what the toolbox runs) keeps the id
    assert alg.create().id() == ALG
    outputs = {p.name() for p in alg.destinationParameterDefinitions()}
    assert outputs == {*LAYERS, "exportmissions:MISSIONS"}


def test_a_broken_model_file_is_skipped_and_logged(plugin, tmp_path):
    from ovp_planner.processing.models import load_models

    shutil.copy(_model_file(), tmp_path / "good.model3")
    (tmp_path / "broken.model3").write_text("<!DOCTYPE model>\n<Option type=", encoding="utf-8")
    logged = []
    log = QgsApplication.messageLog()
    log.messageReceived.connect(lambda message, tag, level: logged.append(message))
    models = load_models(str(tmp_path))
    QgsApplication.processEvents()
    assert [m.name() for m in models] == ["good"]
    assert any("broken.model3" in m and "cannot be loaded" in m for m in logged), logged


def test_model_runs_end_to_end_into_mission_files(plugin, tmp_path):
    from ovp_planner.core.missions.read import read_missions

    out = tmp_path / "missions"
    fb = Recorder()
    res = run({"INPUT": tiny_site(), "HEIGHT_FIELD": "height", **FAST, "DRONES": 2, "DRONE": "M300",
               "exportmissions:MISSIONS": str(out)}, fb)
    assert res["roughmodel:BUILDINGS"].featureCount() == 3
    views = res["planviews:VIEWS"]
    assert views.wkbType() == QgsWkbTypes.PointZ and views.featureCount() > 10
    assert res["zones:ZONES"].featureCount() == 2
    waypoints = res["trajectories:WAYPOINTS"]
    photos = sum(1 for f in waypoints.getFeatures() if f["action"] == "photo")
    assert photos == views.featureCount()
    flights = {(f["zone"], f["flight"]) for f in res["trajectories:FLIGHTS"].getFeatures()}
    assert {z for z, _ in flights} == {1, 2}
    # P1 on the M300 and FORMATS empty: every format, one file per flight each
    expected = {f"zone_{z}/z{z}_f{j}.{e}" for z, j in flights for e in ("kml", "kmz", "plan", "waypoints")}
    expected |= {f"zone_{z}/zone_{z}.kml" for z, _ in flights} | {"site.kml"}
    assert Path(res["exportmissions:MISSIONS"]) == out and files(out) == expected
    missions = read_missions(out)
    assert sorted((m.zone, m.flight) for m in missions) == sorted(flights)
    # every view is photographed once, in the files as in the layer
    assert sum(1 for m in missions for it in m.items if it.photo and it.action == "view") == photos
    assert all(m.items[0].action == "takeoff" and m.items[-1].action == "land" for m in missions)
    assert any(m.startswith("safety: ") and m.endswith(" - ok") for m in fb.infos)


def test_model_outputs_default_to_temporary_layers(plugin, tmp_path):
    """Only the mission folder given: every layer output is a temporary layer (QGIS 3.22
    would otherwise refuse the run for each output left out)."""
    out = tmp_path / "m"
    res = run({"INPUT": tiny_site(), "HEIGHT_FIELD": "height", **FAST, "FORMATS": ["plan"],
               "exportmissions:MISSIONS": str(out)})
    assert all(res[name].isValid() for name in LAYERS)
    assert {Path(p).suffix for p in files(out)} == {".plan"}


def test_qgis_process_lists_and_runs_the_model(qp, tmp_path):  # noqa: F811 (the fixture)
    listed = qp("list")
    assert listed.returncode == 0, listed.stderr
    line = [ln for ln in listed.stdout.splitlines() if ALG in ln]
    assert line and "Plan a site (model)" in line[0], listed.stdout
    helped = qp("help", ALG)
    assert helped.returncode == 0, helped.stderr
    for name in ("INPUT", "GSD", "DRONES", "exportmissions:MISSIONS"):
        assert name in helped.stdout, name
    site = _tiny_site_gpkg(tmp_path / "tiny.gpkg")
    out = tmp_path / "missions"
    res = qp("run", ALG, "--", f"INPUT={site}", "HEIGHT_FIELD=height", "CAMERA=P1", "GSD=0.005",
             "OVERLAP=0.6", "DRONES=1", "DRONE=M300", "FORMATS=plan", f"exportmissions:MISSIONS={out}")
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    assert files(out) and {Path(p).suffix for p in files(out)} == {".plan"}
