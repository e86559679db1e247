"""Zones, tours and flights end to end (`ovp plan`), and its one-line errors."""

import json

import fiona
import numpy as np
import pytest
import shapely
from ovp_planner.core.camera import camera_preset
from ovp_planner.core.drones import drone_preset
from ovp_planner.core.flights.planning import FlightPlanOptions, min_separation, plan_flights
from ovp_planner.core.site.routing import buildings_only
from ovp_planner.core.views.planning import ViewPlanOptions, plan_views

from .small_site import X0, Y0, small_site
from .test_cli import assert_cli_error, run


@pytest.fixture(scope="module")
def planned():
    site = small_site()
    vp = plan_views(site, ViewPlanOptions(camera=camera_preset("P1"), distance=25.0, seed=1))
    fp = plan_flights(site, vp.views, FlightPlanOptions(drone=drone_preset("P4RTK").with_(endurance_min=6.0, reserve_min=1.0), n_drones=2))
    return site, vp, fp


def test_zones_partition_and_flights_stay_inside(planned):
    site, vp, fp = planned
    zones = fp.zones.zones
    assert len(zones) == 2
    assert zones[0].polygon.intersection(zones[1].polygon).area == pytest.approx(0.0, abs=1e-6)
    xy = vp.views.position[:, :2]
    inside = np.array([shapely.contains_xy(z.polygon.buffer(1e-6), xy[:, 0], xy[:, 1]) for z in zones])
    assert (inside.sum(axis=0) >= 1).all()
    flown = np.concatenate([f.view_ids for f in fp.flights])
    assert sorted(flown) == list(range(len(vp.views)))  # every view flown once
    budget = drone_preset("P4RTK").with_(endurance_min=6.0, reserve_min=1.0).usable_s
    bz = buildings_only(site.zone)
    for f in fp.flights:
        poly = next(z.polygon for z in zones if z.id == f.zone)
        assert poly.buffer(1e-6).contains(shapely.LineString(f.path[:, :2]))
        assert f.time_s <= budget
        assert site.zone.segments_clear(f.path[1:-2], f.path[2:-1]).all()
        assert bz.segments_clear(f.path[[0, -2]], f.path[[1, -1]]).all()
    # drones of the two zones stay 2 x margin apart, by construction and as measured
    sep = fp.report["separation"]
    assert sep["ok"] and sep["guaranteed"] and sep["flights_outside_area"] == 0
    assert min_separation(fp.flights) >= 2 * site.zone.margin
    for f in fp.flights:
        assert fp.areas[f.zone].buffer(1e-6).covers(shapely.LineString(f.path[:, :2]))
    rep = fp.report["zones"]
    for z in rep:
        assert {"id", "area_m2", "drone", "subzones", "takeoff", "flights"} <= set(z)
        lon, lat, h = z["takeoff"]
        assert 113.8 < lon < 114.0 and 22.4 < lat < 22.6
        assert z["view_images"] == sum(f["view_images"] for f in z["flights"])


def test_views_read_back_from_a_layer_fly_the_same(planned):
    """Views as a views layer returns them (headings and pitches to 0.001 degree, positions a
    few ulp off after the CRS round trip) give the plan's flights, waypoint for waypoint: the
    tours are planned on the views as written (core.flights.planning.as_written), since the tour search
    is chaotic and one flipped comparison of near-equal costs reorders a flight (on the
    campus, tests/qgis/test_trajectories.py::test_same_flights_as_planflights, 15 % longer
    flights without it)."""
    from ovp_planner.core.views.viewpoints import Views, camera_axes

    site, vp, fp = planned
    v = vp.views
    heading = np.round(v.heading_deg, 3) % 360.0
    pitch = np.round(v.pitch_deg, 3)
    rng = np.random.default_rng(0)
    position = v.position + rng.uniform(-1e-9, 1e-9, v.position.shape)
    back = Views(position, camera_axes(heading, pitch)[0], heading, pitch, v.target)
    opts = FlightPlanOptions(drone=drone_preset("P4RTK").with_(endurance_min=6.0, reserve_min=1.0), n_drones=2)
    again = plan_flights(site, back, opts)
    assert [(f.zone, f.id, list(f.view_ids)) for f in again.flights] == [(f.zone, f.id, list(f.view_ids)) for f in fp.flights]
    for a, b in zip(again.flights, fp.flights):
        # to 0.1 mm: a view moved off a zone border moves along its viewing direction, which
        # the layer holds to 0.001 degree (1.7e-5 rad: 1e-5 m over a move of 0.6 m)
        assert np.abs(a.path - b.path).max() < 1e-4
    assert not np.array_equal(heading, v.heading_deg)  # the views did change



def _write(path, polys, crs="EPSG:32649", props=None, geom="Polygon"):
    schema = {"geometry": geom, "properties": {k: "float" for k in (props or {})}}
    with fiona.open(path, "w", driver="GeoJSON" if str(path).endswith("json") else "GPKG", crs=crs, schema=schema) as dst:
        for i, g in enumerate(polys):
            dst.write({"geometry": shapely.geometry.mapping(g), "properties": {k: v[i] for k, v in (props or {}).items()}})
    return str(path)


_ZONING = ("plan_zones", "make_zones", "user_zones", "flight_areas")


def _count_zoning(monkeypatch, planning) -> dict:
    """Calls of the zoning functions the flights stage uses, counted by name."""
    calls = dict.fromkeys(_ZONING, 0)

    def counted(name):
        real = getattr(planning, name)

        def call(*a, **k):
            calls[name] += 1
            return real(*a, **k)
        return call
    for name in _ZONING:
        monkeypatch.setattr(planning, name, counted(name))
    return calls


def test_plan_site_zones_once_and_the_flights_fly_those_zones(monkeypatch):
    """Zoning is a step (issue 22, 3): ``plan_site`` zones the initial views once
    (``zone_site``), plans the views in those zones and flies exactly them; ``plan_flights``
    given the zones neither zones nor checks them again, and alone it zones once."""
    from ovp_planner.core.flights import planning
    from ovp_planner.core.pipeline import plan_site

    calls = _count_zoning(monkeypatch, planning)
    made = []
    real_zone_site = planning.zone_site
    monkeypatch.setattr(planning, "zone_site", lambda *a, **k: made.append(real_zone_site(*a, **k)) or made[-1])
    site = small_site()
    fopts = FlightPlanOptions(drone=drone_preset("P4RTK").with_(endurance_min=6.0, reserve_min=1.0), n_drones=2)
    res = plan_site(site, ViewPlanOptions(camera=camera_preset("P1"), distance=25.0, seed=1), fopts)
    assert calls == {"plan_zones": 1, "make_zones": 1, "user_zones": 0, "flight_areas": 1}
    (zones,) = made
    fp, vp = res.flights, res.views
    assert len(zones.polygons) == 2 and vp.report["zoning"] == zones.stats
    # the views were planned zone by zone in those polygons, on the zones' candidates
    assert all(a is b for a, b in zip(vp.parts, zones.polygons, strict=True))
    assert vp.report["counts"]["initial_views"] + vp.initial.stats["unreachable"] == len(zones.views)
    # the flights fly the same polygons, sub-zones and flight areas
    assert all(z.polygon is p for z, p in zip(fp.zones.zones, zones.polygons, strict=True))
    assert [[s.polygon for s in z.subzones] for z in fp.zones.zones] == \
        [[s.polygon for s in z.subzones] for z in zones.plan.zones]
    assert fp.areas == zones.areas and fp.zones.region is zones.plan.region
    for f in fp.flights:
        assert zones.areas[f.zone].buffer(1e-6).covers(shapely.LineString(f.path[:, :2]))
    # the zoning moved the candidates into their areas: the flights move none
    sep = fp.report["separation"]
    assert sep["guaranteed"] and sep["moved_views"] == 0 and fp.views is None

    # given the zones, plan_flights makes and checks none, and flies the same flights
    def refused(*a, **k):
        raise AssertionError("zoned again")
    for name in _ZONING:
        monkeypatch.setattr(planning, name, refused)
    again = planning.plan_flights(site, vp.views, fopts, zones=zones)
    assert [(f.zone, f.id, f.path.tobytes()) for f in again.flights] == [(f.zone, f.id, f.path.tobytes()) for f in fp.flights]
    # alone, it zones once, on the views it flies
    monkeypatch.undo()
    calls = _count_zoning(monkeypatch, planning)
    alone = planning.plan_flights(site, vp.views, fopts)
    assert calls == {"plan_zones": 1, "make_zones": 1, "user_zones": 0, "flight_areas": 1}
    assert len(alone.zones.zones) == 2


@pytest.fixture(scope="module")
def small_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("small")
    site = small_site()
    polys = [shapely.affinity.translate(b.footprint, *site.model.frame.origin[:2]) for b in site.model.buildings]
    fp = _write(d / "small.gpkg", polys, props={"height": [20.0, 10.0]})
    ext = site.model.extent.bounds
    ox, oy = site.model.frame.origin[:2]
    midx = (ext[0] + ext[2]) / 2 + ox
    left = shapely.box(ext[0] + ox - 50, ext[1] + oy - 50, midx, ext[3] + oy + 50)
    right = shapely.box(midx, ext[1] + oy - 50, ext[2] + ox + 50, ext[3] + oy + 50)
    over = shapely.box(midx - 20, ext[1] + oy - 50, ext[2] + ox + 50, ext[3] + oy + 50)
    return {
        "fp": fp,
        "zones_ok": _write(d / "zones_ok.gpkg", [left, right]),
        "zones_overlap": _write(d / "zones_overlap.gpkg", [left, over]),
        "zones_gap": _write(d / "zones_gap.gpkg", [left]),
        "inside": f"{X0 + 5}, {Y0 + 5}",
    }


FAST = ["--distance", "25", "--ground-elevation", "5", "--margin", "3", "--min-agl", "5", "--drone", "P4RTK"]


def test_plan_cli_writes_zones_flights_waypoints(tmp_path, small_files):
    out = tmp_path / "plan"
    r = run("plan", "--footprints", small_files["fp"], *FAST, "--drones", "2", "--zones", small_files["zones_ok"], "--out", out, "-q")
    assert r.returncode == 0, r.stderr
    layers = set(fiona.listlayers(out / "site.gpkg"))
    assert {"zones", "subzones", "flights", "waypoints", "views"} <= layers
    with fiona.open(out / "site.gpkg", layer="zones") as src:
        zones = list(src)
    with fiona.open(out / "site.gpkg", layer="subzones") as src:
        subzones = list(src)
    # the zone styles label each zone and sub-zone with its planned flight time
    for z in zones:
        own = [s["properties"]["time_min"] for s in subzones if s["properties"]["zone"] == z["properties"]["zone"]]
        assert z["properties"]["time_min"] > 0 and abs(sum(own) - z["properties"]["time_min"]) < 0.2
    with fiona.open(out / "site.gpkg", layer="flights") as src:
        fl = list(src)
        assert {"zone", "subzone", "flight", "drone", "length_m", "time_min"} <= set(src.schema["properties"])
    assert fl and all(len(f.geometry["coordinates"][0]) == 3 for f in fl)
    with fiona.open(out / "site.gpkg", layer="waypoints") as src:
        actions = {f.properties["action"] for f in src}
        assert {"takeoff", "climb", "photo", "return", "land"} <= actions
    report = json.loads((out / "report.json").read_text())
    assert [z["id"] for z in report["zones"]] == [1, 2]
    for z in report["zones"]:
        for f in z["flights"]:
            assert {"id", "length_m", "time_min", "view_images", "interpolated_images"} <= set(f)


def _lonlat(site_xy):
    site = small_site()
    f = site.model.frame
    lon, lat, _ = f.to_wgs84([[site_xy[0] - f.origin[0], site_xy[1] - f.origin[1], 0.0]])[0]
    return f"{lon:.8f},{lat:.8f}"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--drones", "0"], "--drones must be >= 1, got 0"),
        (["--zones", "{zones_overlap}"], "zones 1 and 2 overlap by"),
        (["--zones", "{zones_gap}"], "views? lie in no zone"),
        (["--takeoff", "INSIDE"], "inside, under or next to a building"),
        (["--takeoff", "113.0,22.0"], "outside the site"),
        (["--endurance-min", "1.5", "--reserve-min", "1.4"], "endurance too short"),
        (["--drone", "X9"], "unknown --drone 'X9'"),
        (["--speed", "40"], r"speed 40(\.0)? m/s is outside"),
    ],
    ids=["zero-drones", "zones-overlap", "zones-gap", "takeoff-in-building", "takeoff-outside", "endurance", "drone", "speed"],
)
def test_plan_bad_inputs(tmp_path, small_files, args, message):
    args = [a.format(**small_files) if a != "INSIDE" else _lonlat((X0 + 5, Y0 + 5)) for a in args]
    out = tmp_path / "out"
    r = run("plan", "--footprints", small_files["fp"], *FAST, *args, "--out", out, "-q")
    assert_cli_error(r, message, out)


@pytest.mark.slow
@pytest.mark.parametrize("firmware", ["px4", "ardupilot"])
def test_plan_cli_writes_valid_mission_files(tmp_path, small_files, firmware):
    from ovp_planner.core.missions.qgc import validate_plan
    from pymavlink import mavwp

    out = tmp_path / "plan"
    r = run("plan", "--footprints", small_files["fp"], *FAST, "--drones", "2", "--formats", "plan,wpl",
            "--firmware", firmware, "--out", out, "-q")
    assert r.returncode == 0, r.stderr
    report = json.loads((out / "report.json").read_text())
    n_flights = sum(z["flights_count"] for z in report["zones"])
    plans = sorted((out / "missions").glob("zone_*/z*_f*.plan"))
    wpls = sorted((out / "missions").glob("zone_*/z*_f*.waypoints"))
    files = report["mission_files"]  # the files written (a count in older reports)
    assert len(plans) == len(wpls) == n_flights == (len(files) if isinstance(files, list) else files) // 2
    for p, w in zip(plans, wpls):
        data = json.loads(p.read_text())
        assert validate_plan(data) == []
        assert data["mission"]["firmwareType"] == (12 if firmware == "px4" else 3)
        loader = mavwp.MAVWPLoader()
        assert loader.load(str(w)) == len(data["mission"]["items"]) + 1  # + home


def test_unknown_mission_format(tmp_path, small_files):
    r = run("plan", "--footprints", small_files["fp"], *FAST, "--formats", "plan,kmz", "--out", tmp_path / "o", "-q")
    assert r.returncode == 1 and "--formats: kmz not" in r.stderr
