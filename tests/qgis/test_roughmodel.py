"""``processing.run("ovp:roughmodel", ...)`` on the embedded campus, errors and cancel."""

from __future__ import annotations

import os

import pytest

from .helpers import (
    X0,
    Y0,
    AlwaysCancelled,
    CancelMidway,
    Recorder,
    memory_layer,
    one_line_error,
    pre_cancelled,
    runner,
    square,
)

# .helpers first: without qgis it skips this module (an error with OVP_REQUIRE_QGIS=1)
# isort: split
from qgis.core import QgsFeature, QgsGeometry, QgsProcessingException, QgsVectorLayer, QgsWkbTypes

pytestmark = pytest.mark.qgis

ALG = "ovp:roughmodel"
#: the sample tower (campus_buildings: "office tower", 55 m)
TOWER_HEIGHT = 55.0

run = runner(ALG)


def features(layer) -> list[dict]:
    """Attributes (plus ``_geom``) of every feature of a result layer or path."""
    if isinstance(layer, str):
        layer = QgsVectorLayer(layer, "result", "ogr")
    assert layer.isValid()
    names = [f.name() for f in layer.fields()]
    out = []
    for f in layer.getFeatures():
        row = dict(zip(names, f.attributes()))
        row["_geom"] = QgsGeometry(f.geometry())
        out.append(row)
    return out


def _tower_fid(footprints: QgsVectorLayer) -> str:
    ids = [f.id() for f in footprints.getFeatures() if f["name"] == "office tower"]
    assert len(ids) == 1
    return str(ids[0])


def footprints_layer(name: str, crs: str | None, fields: str, rows: list[tuple]) -> QgsVectorLayer:
    """A polygon memory layer (``fields``: ``name:type ...``); ``rows`` are ``(wkt, *attributes)``."""
    uri = "Polygon" + (f"?crs={crs}" if crs else "?") + "".join(f"&field={f}" for f in fields.split())
    return memory_layer(uri, name, rows)


# ---------------------------------------------------------------------------------------------
# sample site


def test_footprints_with_height_field(ovp_plugin, campus_layers, tmp_path):
    fp = campus_layers["footprints"]
    fb = Recorder()
    out = {k: str(tmp_path / f"{k}.gpkg") for k in ("BUILDINGS", "SAFE_ZONE")}
    res = run({"INPUT": fp, "HEIGHT_FIELD": "height", **out, "MESH_OUTPUT": str(tmp_path / "m.ply")}, fb)

    assert res["BUILDINGS"] == out["BUILDINGS"] and res["SAFE_ZONE"] == out["SAFE_ZONE"]
    assert res["BUILDING_COUNT"] == 18
    b = QgsVectorLayer(out["BUILDINGS"], "b", "ogr")
    assert b.featureCount() == 18
    assert b.crs().authid() == "EPSG:32649"  # WGS84 input -> its UTM zone
    assert QgsWkbTypes.flatType(b.wkbType()) == QgsWkbTypes.MultiPolygon
    rows = {r["feature_id"]: r for r in features(b)}
    assert set(rows) == {str(f.id()) for f in fp.getFeatures()}
    tower = rows[_tower_fid(fp)]
    assert tower["height_m"] == pytest.approx(TOWER_HEIGHT, abs=0.5)
    assert tower["source"] == "attribute:height"
    assert tower["top_m"] - tower["ground_m"] == pytest.approx(tower["height_m"], abs=1e-3)
    # a 32 x 40 m footprint: its area survives WGS84 -> UTM
    assert tower["_geom"].area() == pytest.approx(32 * 40, rel=0.01)
    heights = sorted(r["height_m"] for r in rows.values())
    assert heights[0] == pytest.approx(4.0) and heights[-1] == pytest.approx(55.0)

    z = QgsVectorLayer(out["SAFE_ZONE"], "z", "ogr")
    zone = features(z)
    assert len(zone) == 18
    assert {r["margin_m"] for r in zone} == {5.0}
    tz = [r for r in zone if r["building"] == tower["feature_id"]]
    assert len(tz) == 1
    assert tz[0]["top_m"] == pytest.approx(tower["top_m"] + 5.0, abs=1e-3)
    assert tz[0]["_geom"].area() > tower["_geom"].area() + 5.0 * tower["_geom"].length()
    assert tz[0]["_geom"].contains(tower["_geom"])

    assert os.path.getsize(res["MESH_OUTPUT"]) > 0
    assert max(fb.progress) == 100
    assert fb.progress == sorted(fb.progress), "progress never goes back"
    assert any("18 buildings" in m for m in fb.infos)


def test_footprints_with_dsm_and_dtm(ovp_plugin, campus_layers):
    fp = campus_layers["footprints"]
    fb = Recorder()
    res = run(
        {
            "INPUT": fp,
            "DSM": campus_layers["dsm"],
            "DTM": campus_layers["dtm"],
            "BUILDINGS": "TEMPORARY_OUTPUT",
            "SAFE_ZONE": "TEMPORARY_OUTPUT",
        },
        fb,
    )
    rows = {r["feature_id"]: r for r in features(res["BUILDINGS"])}
    assert len(rows) == 18
    tower = rows[_tower_fid(fp)]
    assert tower["height_m"] == pytest.approx(TOWER_HEIGHT, abs=0.5)
    assert tower["source"] == "dsm"
    # ground from the DTM: the sample ground is 8 m - 0.01 x + 0.006 y around the centre
    assert 6.0 < tower["ground_m"] < 10.0
    # one feature per building, plus the DSM's obstacle bands (building empty): the DSM cells
    # above the ground that the boxes do not hold
    zone = features(res["SAFE_ZONE"])
    owned = [r for r in zone if r["building"]]
    assert len(owned) == 18 and {r["building"] for r in owned} == set(rows)
    assert all(r["building"] in ("", None) for r in zone if r not in owned)
    assert max(fb.progress) == 100
    assert "MESH_OUTPUT" not in res


def test_dsm_only(ovp_plugin, campus_layers, tmp_path):
    import trimesh

    fb = Recorder()
    mesh_path = str(tmp_path / "new_folder" / "dsm_model.ply")  # created by the algorithm
    res = run(
        {"DSM": campus_layers["dsm"], "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT",
         "MESH_OUTPUT": mesh_path},
        fb,
    )
    objects = features(res["BUILDINGS"])
    assert res["BUILDING_COUNT"] == len(objects) > 0
    assert {r["source"] for r in objects} == {"surface"}
    assert max(r["height_m"] for r in objects) == pytest.approx(TOWER_HEIGHT, abs=1.0)
    zone = features(res["SAFE_ZONE"])
    assert zone and all(r["_geom"].area() > 0 for r in zone)
    assert max(r["top_m"] for r in zone) >= max(r["top_m"] for r in objects) + 5.0 - 0.01
    assert QgsWkbTypes.flatType(res["SAFE_ZONE"].wkbType()) == QgsWkbTypes.MultiPolygon
    mesh = trimesh.load(mesh_path, force="mesh")
    assert len(mesh.faces) > 1000
    assert mesh.extents[2] == pytest.approx(
        max(r["top_m"] for r in objects) - min(r["ground_m"] for r in objects), abs=3.0
    )
    assert res["MESH_OUTPUT"] == mesh_path
    assert max(fb.progress) == 100
    assert any("add the origin" in m for m in fb.infos)


def test_mesh_with_metadata(ovp_plugin, campus, tmp_path):
    import trimesh

    fb = Recorder()
    mesh_path = str(tmp_path / "mesh_model.ply")
    res = run(
        {"MESH": campus["mesh"], "MESH_METADATA": campus["mesh_metadata"],
         "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT", "MESH_OUTPUT": mesh_path},
        fb,
    )
    objects = features(res["BUILDINGS"])
    assert len(objects) >= 5
    assert res["BUILDINGS"].crs().authid() == "EPSG:32649"
    assert max(r["height_m"] for r in objects) == pytest.approx(TOWER_HEIGHT, abs=1.0)
    assert res["SAFE_ZONE"].featureCount() > 0
    out = trimesh.load(mesh_path, force="mesh")
    src = trimesh.load(campus["mesh"], force="mesh")
    assert len(out.faces) == len(src.faces)
    assert max(fb.progress) == 100


def test_mesh_with_crs_and_origin_as_strings(ovp_plugin, campus):
    """qgis_process passes every value as a string: CRS, origin and numbers included."""
    import re

    with open(campus["mesh_metadata"], encoding="utf-8") as f:
        xml = f.read()
    srs = re.search(r"<SRS>(.*)</SRS>", xml).group(1)
    origin = re.search(r"<SRSOrigin>(.*)</SRSOrigin>", xml).group(1)
    res = run(
        {"MESH": campus["mesh"], "MESH_CRS": srs, "MESH_ORIGIN": origin, "MARGIN": "2.5",
         "MIN_AGL": "15", "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"}
    )
    assert max(r["height_m"] for r in features(res["BUILDINGS"])) == pytest.approx(TOWER_HEIGHT, abs=1.0)
    assert {r["margin_m"] for r in features(res["SAFE_ZONE"])} == {2.5}


def test_string_parameters_like_qgis_process(ovp_plugin, campus):
    res = run(
        {"INPUT": campus["footprints"], "HEIGHT_FIELD": "height", "MARGIN": "7.5", "MIN_AGL": "12",
         "TIERS": "false", "STOREY_HEIGHT": "3", "BUILDINGS": "TEMPORARY_OUTPUT",
         "SAFE_ZONE": "TEMPORARY_OUTPUT"}
    )
    assert res["BUILDINGS"].featureCount() == 18
    zone = features(res["SAFE_ZONE"])
    assert {r["margin_m"] for r in zone} == {7.5}
    assert {r["margin_v_m"] for r in zone} == {7.5}


# ---------------------------------------------------------------------------------------------
# per-feature rule and height fields


def test_missing_height_is_skipped_or_defaulted(ovp_plugin):
    rows = [(square(X0, Y0), 12.0), (square(X0 + 40, Y0), 20.0), (square(X0 + 80, Y0), None)]
    layer = footprints_layer("partial_heights", "EPSG:32649", "height:double", rows)
    missing_id = str([f.id() for f in layer.getFeatures()][2])

    fb = Recorder()
    res = run({"INPUT": layer, "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"}, fb)
    built = features(res["BUILDINGS"])
    assert sorted(r["height_m"] for r in built) == [12.0, 20.0]
    assert missing_id not in {r["feature_id"] for r in built}
    skipped = [w for w in fb.warnings if "skipped: no height" in w]
    assert skipped == [f"1 feature(s) skipped: no height: ids {missing_id}"]

    fb = Recorder()
    res = run(
        {"INPUT": layer, "DEFAULT_HEIGHT": 9.0, "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"},
        fb,
    )
    by_id = {r["feature_id"]: r for r in features(res["BUILDINGS"])}
    assert len(by_id) == 3
    assert by_id[missing_id]["height_m"] == 9.0
    assert by_id[missing_id]["source"] == "default"
    assert any("given the default height" in w and missing_id in w for w in fb.warnings)


def test_storey_field_uses_storey_height(ovp_plugin):
    layer = footprints_layer("storeys", "EPSG:32649", "levels:integer", [(square(X0, Y0), 4)])
    res = run(
        {"INPUT": layer, "STOREY_HEIGHT": "3.5", "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"}
    )
    (row,) = features(res["BUILDINGS"])
    assert row["height_m"] == pytest.approx(14.0)
    assert row["source"] == "attribute:levels"


@pytest.mark.parametrize(
    ("geometry_type", "wkt", "area"),
    [
        ("MultiPolygonZM", f"MULTIPOLYGON ZM ((({X0} {Y0} 5 1,{X0 + 20} {Y0} 5 1,{X0 + 20} {Y0 + 10} 5 1,"
         f"{X0} {Y0 + 10} 5 1,{X0} {Y0} 5 1)))", 200.0),
        ("CurvePolygon", f"CURVEPOLYGON (CIRCULARSTRING ({X0} {Y0},{X0 + 20} {Y0},{X0} {Y0}))", 314.159),
    ],
)
def test_z_m_and_curved_footprints(ovp_plugin, geometry_type, wkt, area):
    """Z and M values are dropped or kept as shapely allows; curves are segmentized."""
    layer = QgsVectorLayer(f"{geometry_type}?crs=EPSG:32649&field=height:double", "odd_geometries", "memory")
    f = QgsFeature(layer.fields())
    geom = QgsGeometry.fromWkt(wkt)
    assert not geom.isNull(), wkt
    f.setGeometry(geom)
    f.setAttributes([18.0])
    assert layer.dataProvider().addFeatures([f])[0]
    res = run({"INPUT": layer, "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"})
    (row,) = features(res["BUILDINGS"])
    assert row["height_m"] == 18.0
    assert row["_geom"].area() == pytest.approx(area, rel=0.01)


def test_selected_features_only(ovp_plugin, campus_layers):
    from qgis.core import QgsProcessingFeatureSourceDefinition, QgsProject

    fp = campus_layers["footprints"]
    fid = int(_tower_fid(fp))
    fp.selectByIds([fid])
    # A source definition names a layer of the project (the toolbox's "Selected features only").
    QgsProject.instance().addMapLayer(fp, False)
    src = QgsProcessingFeatureSourceDefinition(fp.id(), True)
    res = run({"INPUT": src, "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"})
    (row,) = features(res["BUILDINGS"])
    assert row["feature_id"] == str(fid)
    assert row["height_m"] == pytest.approx(TOWER_HEIGHT, abs=0.5)


# ---------------------------------------------------------------------------------------------
# one-line errors


def _error(params: dict) -> str:
    return one_line_error(run, {"BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT", **params},
                          no_cli_flags=False)


def test_error_layer_without_crs(ovp_plugin):
    from qgis.core import QgsCoordinateReferenceSystem

    layer = footprints_layer("nocrs_footprints", None, "height:double", [(square(0, 0), 10.0)])
    # QGIS may give a new layer its default CRS (settings); a layer without one has none.
    layer.setCrs(QgsCoordinateReferenceSystem())
    assert not layer.crs().isValid()
    msg = _error({"INPUT": layer})
    assert msg.startswith("nocrs_footprints: ")
    assert "no CRS" in msg


def test_error_no_height_field_and_no_dsm(ovp_plugin):
    layer = footprints_layer("noheight_footprints", "EPSG:32649", "name:string", [(square(X0, Y0), "a")])
    msg = _error({"INPUT": layer})
    assert msg.startswith("noheight_footprints: ")
    assert "no height field" in msg and "DSM" in msg


def test_error_empty_layer(ovp_plugin):
    layer = footprints_layer("empty_footprints", "EPSG:32649", "height:double", [])
    msg = _error({"INPUT": layer})
    assert msg.startswith("empty_footprints: ")
    assert "no features" in msg


def test_error_unknown_height_field(ovp_plugin, campus_layers):
    msg = _error({"INPUT": campus_layers["footprints"], "HEIGHT_FIELD": "storeys_typo"})
    assert msg.startswith("campus: ") and "storeys_typo" in msg


def test_error_no_input_at_all(ovp_plugin):
    assert "no site input" in _error({})


def test_error_footprints_and_mesh(ovp_plugin, campus, campus_layers):
    msg = _error({"INPUT": campus_layers["footprints"], "MESH": campus["mesh"],
                  "MESH_METADATA": campus["mesh_metadata"]})
    assert "not both" in msg


def test_error_bad_mesh_origin(ovp_plugin, campus):
    msg = _error({"MESH": campus["mesh"], "MESH_CRS": "EPSG:32649", "MESH_ORIGIN": "1,2,three"})
    assert msg.startswith("MESH_ORIGIN must be comma-separated numbers X,Y,Z")


def test_error_mesh_without_georeference(ovp_plugin, campus):
    msg = _error({"MESH": campus["mesh"]})
    assert "has no CRS" in msg and "campus.obj" in msg


def test_error_unsupported_mesh_format(ovp_plugin, campus):
    # QGIS itself checks the file filter of MESH before the algorithm runs.
    with pytest.raises(QgsProcessingException, match="Incorrect parameter value for MESH"):
        run({"MESH": campus["mesh_metadata"], "MESH_CRS": "EPSG:32649", "MESH_ORIGIN": "0,0,0",
             "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"})


# ---------------------------------------------------------------------------------------------
# CityJSON (the shared 3DBAG / Den Haag samples)


def _cityjson(name: str) -> str:
    from pathlib import Path

    d = Path(os.environ.get("OVP_SHARED", Path(__file__).resolve().parents[2].parent / "shared")) / "data" / "cityjson"
    if not (d / name).is_file():
        if os.environ.get("CI"):
            pytest.fail(f"shared data missing in CI: {d}")
        pytest.skip(f"no shared data at {d}")
    return str(d / name)


def _building_ids(path: str) -> list[str]:
    import json

    with open(path, encoding="utf-8") as f:
        objects = json.load(f)["CityObjects"]
    return [k for k, o in objects.items() if o["type"] == "Building"]


@pytest.mark.parametrize("kind", ["mesh", "boxes"])
def test_cityjson_den_haag(ovp_plugin, tmp_path, kind):
    path = _cityjson("DH_01_subs.city.json")
    fb = Recorder()
    res = run(
        {"CITYJSON": path, "CITYJSON_CRS": "EPSG:7415", "CITYJSON_AS": kind,
         "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT", "MESH_OUTPUT": str(tmp_path / "m.ply")},
        fb,
    )
    rows = features(res["BUILDINGS"])
    assert res["BUILDING_COUNT"] == 4 and sorted(r["feature_id"] for r in rows) == sorted(_building_ids(path))
    assert res["BUILDINGS"].crs().authid() == "EPSG:28992"  # the horizontal part of RD New + NAP
    # each building's parts are its tiers; the highest reaches the ridge (AbsoluteRidgeHeight 14.739 m NAP)
    assert sorted(r["tiers"] for r in rows) == [1, 2, 3, 3]
    assert max(r["top_m"] for r in rows) == pytest.approx(14.739, abs=0.01)
    assert {r["source"] for r in rows} == {"cityjson:LoD2"}
    assert res["SAFE_ZONE"].featureCount() > 0 and os.path.getsize(res["MESH_OUTPUT"]) > 0
    assert any("NAP height" in m for m in fb.infos + fb.warnings)
    if kind == "mesh":
        assert any("CityJSON: obstacles other than" in w for w in fb.warnings)


def test_cityjson_lod_and_crs_as_strings(ovp_plugin):
    """qgis_process passes every value as a string: LOD 1.2 gives the LoD1.2 boxes."""
    path = _cityjson("multi_lod.json")
    res = run({"CITYJSON": path, "CITYJSON_CRS": "EPSG:7415", "LOD": "1.2", "CITYJSON_AS": "boxes",
               "BUILDINGS": "TEMPORARY_OUTPUT", "SAFE_ZONE": "TEMPORARY_OUTPUT"})
    rows = features(res["BUILDINGS"])
    assert sorted(r["feature_id"] for r in rows) == sorted(_building_ids(path)) and len(rows) == 10
    assert {r["source"] for r in rows} == {"cityjson:LoD1.2"}


def test_cityjson_errors(ovp_plugin, campus_layers):
    path = _cityjson("multi_lod.json")
    msg = _error({"CITYJSON": path})
    assert "has no CRS" in msg and "CITYJSON_CRS" in msg and "--" not in msg
    msg = _error({"CITYJSON": path, "CITYJSON_CRS": "EPSG:7415", "LOD": "1"})
    assert "LoD <= 1" in msg and "give LOD 1.2 or more" in msg
    msg = _error({"CITYJSON": path, "CITYJSON_CRS": "EPSG:7415", "INPUT": campus_layers["footprints"]})
    assert "give CITYJSON or INPUT, not both" in msg  # the rule the CLI checks too (core.options.RULES)
    msg = _error({"CITYJSON": path, "CITYJSON_CRS": "EPSG:7415", "DSM": campus_layers["dsm"]})
    assert "CITYJSON_AS boxes" in msg
    assert "needs CITYJSON" in _error({"LOD": "2", "INPUT": campus_layers["footprints"]})


# ---------------------------------------------------------------------------------------------
# cancel: like QGIS's own algorithms, a cancelled run stops without raising; it returns no
# outputs and writes nothing.


@pytest.mark.parametrize("make_feedback", [AlwaysCancelled, pre_cancelled, CancelMidway])
def test_cancel_stops_without_outputs(ovp_plugin, campus_layers, tmp_path, make_feedback):
    fb = make_feedback()
    out = {k: str(tmp_path / f"{k}.gpkg") for k in ("BUILDINGS", "SAFE_ZONE")}
    mesh = tmp_path / "m.ply"
    res = run(
        {"INPUT": campus_layers["footprints"], "DSM": campus_layers["dsm"], **out, "MESH_OUTPUT": str(mesh)},
        fb,
    )
    assert res == {}
    assert not any(os.path.exists(p) for p in out.values())
    assert not mesh.exists()
    assert fb.progress == [] or max(fb.progress) < 100
    assert any("Cancelled" in m for m in fb.infos)
