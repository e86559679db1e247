"""``processing.run("ovp:zones", ...)`` on the sample campus with coarse views (well under a
second per run): zones per drone, the user's zones, sub-zones, views in other CRSs, errors and
cancel."""

from __future__ import annotations

import os

import pytest

from .helpers import FAST, Recorder, memory_layer, one_line_error, polygons, runner, temporary

# .helpers first: without qgis it skips this module (an error with OVP_REQUIRE_QGIS=1)
# isort: split
from qgis.core import QgsGeometry, QgsVectorLayer, QgsWkbTypes

pytestmark = pytest.mark.qgis

ALG = "ovp:zones"
SINKS = ("ZONES_OUT", "SUBZONES", "VIEWS_OUT")

run = runner(ALG)


@pytest.fixture(scope="module")
def views(views):
    """The campus views of conftest.py, as many as these tests expect."""
    assert 100 < views.featureCount() < 1000
    return views


def shp(geometry: QgsGeometry):
    import shapely

    return shapely.from_wkb(bytes(geometry.asWkb()))


def _box(x0, y0, x1, y1) -> str:
    return f"POLYGON(({x0} {y0},{x1} {y0},{x1} {y1},{x0} {y1},{x0} {y0}))"


def _zones_by_id(layer) -> dict:
    return {f["zone"]: shp(f.geometry()) for f in layer.getFeatures()}


def _check_partition(res, views, n_zones):
    """Zones disjoint, sub-zones partition their zone, every view inside its zone and sub-zone."""
    import shapely

    zones = _zones_by_id(res["ZONES_OUT"])
    assert sorted(zones) == list(range(1, n_zones + 1))
    ids = sorted(zones)
    for i in ids:
        for j in ids:
            if i < j:
                assert zones[i].intersection(zones[j]).area < 1.0, f"zones {i} and {j} overlap"
    subs = {(f["zone"], f["subzone"]): (shp(f.geometry()), f) for f in res["SUBZONES"].getFeatures()}
    for zid, zone in zones.items():
        parts = [g for (z, _), (g, _) in subs.items() if z == zid]
        assert parts, f"zone {zid} has no sub-zone"
        assert shapely.union_all(parts).symmetric_difference(zone).area < 1.0
        assert sum(p.area for p in parts) == pytest.approx(zone.area, rel=1e-6)
    out = {f["view_id"]: f for f in res["VIEWS_OUT"].getFeatures()}
    src = {f["view_id"]: f for f in views.getFeatures()}
    assert set(out) == set(src), "the views changed"
    for vid, f in out.items():
        p = shapely.Point(f.geometry().constGet().x(), f.geometry().constGet().y())
        assert zones[f["zone"]].distance(p) < 1e-6, f"view {vid} is outside its zone"
        assert subs[(f["zone"], f["subzone"])][0].distance(p) < 1e-6
        s = src[vid]
        assert (f["heading_deg"], f["pitch_deg"]) == (pytest.approx(s["heading_deg"]), pytest.approx(s["pitch_deg"]))
        assert f.geometry().constGet().z() == pytest.approx(s.geometry().constGet().z(), abs=1e-3)
    zf = {f["zone"]: f for f in res["ZONES_OUT"].getFeatures()}
    for zid in zones:
        assert zf[zid]["views"] == sum(1 for f in out.values() if f["zone"] == zid)
    return zones, subs, out


def test_parameters(plugin):
    from ovp_planner.processing.compat import FLAG_ADVANCED, FLAG_OPTIONAL
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    alg = registry.algorithmById(ALG)
    assert alg is not None and alg.name() == "zones"
    assert alg.displayName() == "Zones and sub-zones for drones"
    assert alg.group() == "Flights" and alg.groupId() == "flights"
    params = {p.name(): p for p in alg.parameterDefinitions()}
    flights = {p.name(): p for p in registry.algorithmById("ovp:planflights").parameterDefinitions()}
    for name in ("INPUT", "HEIGHT_FIELD", "DSM", "MESH", "MARGIN", "MIN_AGL", "DRONES", "DRONE",
                 "ZONES", "SPEED", "SHOT_TIME", "SUBZONE_AREA"):
        a, p = params[name], flights[name]
        assert (a.type(), a.description(), a.defaultValue(), int(a.flags())) == (
            p.type(), p.description(), p.defaultValue(), int(p.flags())
        ), name
    assert not {"TAKEOFF", "ENDURANCE_MIN", "PHOTO_INTERVAL", "CAMERA", "GSD"} & set(params)
    assert not params["VIEWS"].flags() & FLAG_OPTIONAL
    assert params["ZONES"].flags() & FLAG_OPTIONAL and params["SUBZONE_AREA"].flags() & FLAG_ADVANCED
    outputs = {o.name() for o in alg.outputDefinitions()}
    assert {*SINKS, "ZONE_COUNT"} <= outputs
    help_text = alg.shortHelpString()
    for word in ("VIEWS", "DRONES", "DRONE", "ZONES", "SPEED", "SHOT_TIME", "SUBZONE_AREA", "ZONE_COUNT",
                 "heading_deg", "subzone"):
        assert word in help_text, word


def test_three_drones(site, views, tmp_path):
    fb = Recorder()
    out = {k: str(tmp_path / f"{k}.gpkg") for k in SINKS}
    res = run({**site, "VIEWS": views, "DRONES": 3, **out}, fb)
    assert res["ZONE_COUNT"] == 3 and type(res["ZONE_COUNT"]) is int
    layers = {k: QgsVectorLayer(res[k], k, "ogr") for k in SINKS}
    try:
        assert layers["ZONES_OUT"].crs().authid() == "EPSG:32649"
        assert layers["VIEWS_OUT"].wkbType() == QgsWkbTypes.PointZ
        zones, subs, out_views = _check_partition(layers, views, 3)
        # the planflights columns, each zone with a third of the work within a few views' worth
        fields = [f.name() for f in layers["ZONES_OUT"].fields()]
        for name in ("zone", "area_m2", "drone", "subzones", "flights"):
            assert name in fields, name
        work = [f["work_min"] for f in layers["ZONES_OUT"].getFeatures()]
        assert max(work) - min(work) < 0.1 * sum(work)
        assert {f["drone"] for f in layers["ZONES_OUT"].getFeatures()} == {"DJI Matrice 300 RTK"}
        assert {f["label"] for f in layers["SUBZONES"].getFeatures()} == {f"{z}-{s}" for z, s in subs}
    finally:
        from qgis.core import QgsProject

        for layer in layers.values():
            QgsProject.instance().addMapLayer(layer, False)
            QgsProject.instance().removeMapLayer(layer.id())
    assert max(fb.progress) == 100 and fb.progress == sorted(fb.progress)
    assert sum(1 for m in fb.infos if m.startswith("Zone ")) == 3


def test_planflights_zones_are_kept_by_zones(site):
    """ovp:planflights zones the site before it plans the views (each zone on its own); given
    its views and its zones, ovp:zones keeps those zones as drawn, with the same sub-zones."""
    pf = run({**site, **FAST, "DRONES": 2, "DRONE": "P4RTK", "CAMERA": "P1",
              **{k: "TEMPORARY_OUTPUT" for k in ("ZONES_OUT", "SUBZONES", "FLIGHTS", "WAYPOINTS", "VIEWS")}},
             alg="ovp:planflights")
    res = run({**site, "VIEWS": pf["VIEWS"], "ZONES": pf["ZONES_OUT"], "DRONES": 2, "DRONE": "P4RTK",
               **temporary(SINKS)})
    ours, theirs = _zones_by_id(res["ZONES_OUT"]), _zones_by_id(pf["ZONES_OUT"])
    assert sorted(ours) == sorted(theirs) == [1, 2]
    for zid in ours:
        assert ours[zid].symmetric_difference(theirs[zid]).area < 0.01
    assert res["SUBZONES"].featureCount() == pf["SUBZONES"].featureCount()


def test_user_zones_and_small_subzones(site, views):
    """Two drawn zones (WGS84, split at the campus' middle longitude) are kept as drawn; 3000 m2
    of buildings per sub-zone gives several sub-zones per zone; DRONES is not used."""
    import shapely

    ext = views.extent()
    from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsProject

    tr = QgsCoordinateTransform(QgsCoordinateReferenceSystem("EPSG:32649"),
                                QgsCoordinateReferenceSystem("EPSG:4326"), QgsProject.instance())
    box = tr.transformBoundingBox(ext.buffered(50))
    mid = (box.xMinimum() + box.xMaximum()) / 2
    west = _box(box.xMinimum(), box.yMinimum(), mid, box.yMaximum())
    east = _box(mid, box.yMinimum(), box.xMaximum(), box.yMaximum())
    res = run({**site, "VIEWS": views, "DRONES": 5, "ZONES": polygons("EPSG:4326", west, east),
               "SUBZONE_AREA": 3000, **temporary(SINKS)})
    assert res["ZONE_COUNT"] == 2
    zones, subs, _ = _check_partition(res, views, 2)
    # kept as drawn: the shared edge runs the whole height of the boxes
    shared = zones[1].boundary.intersection(zones[2].boundary).length
    assert shared > ext.height() + 100
    for z in (1, 2):
        assert sum(1 for (zid, _) in subs if zid == z) >= 2
    for _, f in subs.values():
        assert f["building_area_m2"] <= 3000 + 1
    assert shapely.union_all(list(zones.values())).area > 0


def test_views_in_wgs84_without_z(site, views):
    """The same views as 2D points in WGS84 (heights in z_m) give the same zones."""
    import processing

    flat = processing.run("native:dropmzvalues", {"INPUT": views, "DROP_Z_VALUES": True, "OUTPUT": "memory:"})["OUTPUT"]
    wgs = processing.run("native:reprojectlayer", {"INPUT": flat, "TARGET_CRS": "EPSG:4326",
                                                   "OUTPUT": "memory:"})["OUTPUT"]
    assert not QgsWkbTypes.hasZ(wgs.wkbType())
    a = run({**site, "VIEWS": views, "DRONES": 2, **temporary(SINKS)})
    b = run({**site, "VIEWS": wgs, "DRONES": 2, **temporary(SINKS)})
    za, zb = _zones_by_id(a["ZONES_OUT"]), _zones_by_id(b["ZONES_OUT"])
    for zid in za:
        assert za[zid].symmetric_difference(zb[zid]).area < 0.5
    zs = {f["view_id"]: f for f in b["VIEWS_OUT"].getFeatures()}
    for f in a["VIEWS_OUT"].getFeatures():
        g = zs[f["view_id"]]
        assert g.geometry().constGet().z() == pytest.approx(f.geometry().constGet().z(), abs=1e-3)
        assert g["zone"] == f["zone"]


def _error(params: dict) -> str:
    return one_line_error(run, {**temporary(SINKS), **params})


def _points(crs: str, fields: str, rows) -> QgsVectorLayer:
    """Views: PointZ with ``fields`` (``&field=...``); ``rows`` are ``((x, y, z), attributes)``."""
    return memory_layer(f"PointZ?crs={crs}{fields}", "views",
                        [(f"POINT Z({x} {y} {z})", *attrs) for (x, y, z), attrs in rows])


def test_error_views_without_heading(site, views):
    ext = views.extent().center()
    layer = _points("EPSG:32649", "&field=pitch_deg:double", [((ext.x(), ext.y(), 30.0), [-45.0])])
    msg = _error({**site, "VIEWS": layer})
    assert msg.startswith("VIEWS: the layer has no field 'heading_deg'") and "ovp:planviews" in msg


def test_error_bad_pitch_and_repeated_view_id(site, views):
    c = views.extent().center()
    fields = "&field=heading_deg:double&field=pitch_deg:double&field=view_id:integer"
    bad = _points("EPSG:32649", fields, [((c.x(), c.y(), 30.0), [10.0, -120.0, 0])])
    assert _error({**site, "VIEWS": bad}) == "VIEWS: feature 1 has pitch_deg = -120, outside -90..90"
    twice = _points("EPSG:32649", fields, [((c.x(), c.y(), 30.0), [10.0, -45.0, 7]),
                                           ((c.x() + 5, c.y(), 30.0), [10.0, -45.0, 7])])
    assert _error({**site, "VIEWS": twice}).startswith("VIEWS: view_id 7 is used by several views")


def test_error_too_many_drones(site, views):
    c = views.extent().center()
    fields = "&field=heading_deg:double&field=pitch_deg:double"
    two = _points("EPSG:32649", fields, [((c.x(), c.y(), 30.0), [0.0, -90.0]), ((c.x() + 9, c.y(), 30.0), [0.0, -90.0])])
    msg = _error({**site, "VIEWS": two, "DRONES": 3})
    assert "3 zones for 2 views" in msg and "drones" in msg


def test_error_overlapping_user_zones(site, views):
    e = views.extent()
    a = _box(e.xMinimum() - 10, e.yMinimum() - 10, e.center().x() + 20, e.yMaximum() + 10)
    b = _box(e.center().x() - 20, e.yMinimum() - 10, e.xMaximum() + 10, e.yMaximum() + 10)
    msg = _error({**site, "VIEWS": views, "ZONES": polygons("EPSG:32649", a, b)})
    assert msg.startswith("zones 1 and 2 overlap by") and "disjoint" in msg


def test_cancel_stops_without_outputs(site, views, tmp_path):
    fb = Recorder()
    fb.cancel()
    out = {k: str(tmp_path / f"{k}.gpkg") for k in SINKS}
    res = run({**site, "VIEWS": views, "DRONES": 2, **out}, fb)
    assert res == {}
    assert not any(os.path.exists(p) for p in out.values())
    assert any("Cancelled" in m for m in fb.infos)
