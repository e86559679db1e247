"""The ``ovp`` command line.

Every command that reads a site shares one set of input flags (:func:`add_site_arguments`).
Errors are one line on stderr and a non-zero exit; outputs are written to a temporary folder
that replaces ``--out`` only when the whole command succeeded.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

from .config import SiteOptions
from .errors import Cancelled, OvpError
from .progress import Progress

__all__ = ["main", "build_parser", "add_site_arguments", "site_from_args"]

PROG = "ovp"


def _floats(n_allowed: tuple[int, ...], what: str):
    def parse(text: str) -> tuple[float, ...]:
        try:
            vals = tuple(float(v) for v in text.replace(" ", "").split(","))
        except ValueError:
            raise argparse.ArgumentTypeError(f"{what} must be comma-separated numbers, got {text!r}") from None
        if len(vals) not in n_allowed:
            raise argparse.ArgumentTypeError(f"{what} takes {' or '.join(map(str, n_allowed))} numbers, got {text!r}")
        return vals

    return parse


def add_site_arguments(p: argparse.ArgumentParser) -> None:
    """The site input flags shared by ``roughmodel``, ``views`` and ``plan``."""
    g = p.add_argument_group("site inputs (footprints [+ DSM/DTM], a DSM alone, a mesh, or CityJSON [+ DTM])")
    g.add_argument("--footprints", metavar="PATH", help="building footprints (any OGR vector: GPKG, GeoJSON, Shapefile)")
    g.add_argument("--layer", metavar="NAME", help="layer of a multi-layer footprint file")
    g.add_argument("--height-field", metavar="NAME", help="height attribute (default: detect height, HEIGHT, building:height, building:levels, ...)")
    g.add_argument("--default-height", type=float, metavar="M", help="height for footprints without one (default: skip them)")
    g.add_argument("--storey-height", type=float, default=3.0, metavar="M", help="metres per storey for level counts (default 3)")
    g.add_argument("--ground-elevation", type=float, metavar="M", help="ground height when there is no DTM (default 0, or from the DSM)")
    g.add_argument("--dsm", metavar="PATH", help="digital surface model raster: roofs per footprint, or a height-field model alone")
    g.add_argument("--dtm", metavar="PATH", help="digital terrain model raster: the ground")
    g.add_argument("--tiers", action="store_true", help="split footprints whose DSM roof has several levels into stacked boxes")
    g.add_argument("--mesh", metavar="PATH", help="rough model mesh (OBJ, PLY, GLB/glTF, STL)")
    g.add_argument("--mesh-crs", metavar="CRS", help="CRS of the mesh coordinates (e.g. EPSG:32649)")
    g.add_argument("--mesh-origin", type=_floats((3,), "--mesh-origin"), metavar="X,Y,Z", help="offset added to the mesh coordinates, in --mesh-crs")
    g.add_argument("--mesh-metadata", metavar="XML", help="ContextCapture-style metadata.xml with SRS and SRSOrigin")
    g.add_argument(
        "--mesh-similarity", type=_floats((5, 7), "--mesh-similarity"), metavar="S,RZ,TX,TY,TZ",
        help="similarity transform for BIM/CAD meshes: scale, rotation about z (deg), translation; "
        "or 7 numbers S,RX,RY,RZ,TX,TY,TZ",
    )
    g.add_argument("--mesh-up", choices=("auto", "z", "y"), default="auto", help="mesh up axis (auto: Y for glTF/GLB)")
    g.add_argument("--cityjson", metavar="PATH",
                   help="CityJSON 1.0/1.1/2.0 file: its Building objects (and their BuildingParts) are the rough model")
    g.add_argument("--cityjson-crs", metavar="CRS",
                   help="CRS of the CityJSON vertices when metadata.referenceSystem is missing (e.g. EPSG:7415); wins over the file's")
    g.add_argument("--lod", type=float, metavar="L",
                   help="CityJSON: per building the highest LoD <= L (e.g. 1.2, 2.2; default: the highest it has)")
    g.add_argument("--cityjson-as", choices=("mesh", "boxes"),
                   help="CityJSON model: mesh (default; the surfaces as they are) or boxes (one per building part, "
                        "up to its highest vertex)")
    z = p.add_argument_group("safe-flying zone")
    z.add_argument("--margin", type=float, default=5.0, metavar="M", help="horizontal dilation of the rough model (default 5)")
    z.add_argument("--margin-vertical", type=float, metavar="M", help="vertical dilation (default: --margin)")
    z.add_argument("--min-agl", type=float, default=10.0, metavar="M", help="minimum flying height above ground (default 10)")
    z.add_argument("--extent-buffer", type=float, metavar="M",
                   help="without a DSM or mesh, flights stay within M of the footprints (default: the viewing distance + margin + 1)")
    z.add_argument("--nodata-holes", choices=("highest", "nofly"), default="highest",
                   help="nodata holes inside a DSM or mesh: obstacles as high as the highest cell around them "
                        "(default), or no-fly columns")
    z.add_argument("--flight-area", metavar="PATH",
                   help="polygon layer of the allowed flight area (default: the area the data covers, less the margin); "
                        "where it reaches beyond the data, flights keep --min-agl above the highest known obstacle within 50 m")


def add_view_arguments(p: argparse.ArgumentParser) -> None:
    """Camera and view-planning flags of ``views`` and ``plan``."""
    c = p.add_argument_group("camera (a preset, or a custom camera by its parameters)")
    c.add_argument("--camera", metavar="NAME", help="preset: P1, FC6310R, PSDK102S, IXM-RS150F, M3E (default P1)")
    c.add_argument("--focal-mm", type=float, metavar="F", help="custom camera: focal length (mm)")
    c.add_argument("--sensor-mm", type=_floats((2,), "--sensor-mm"), metavar="W,H", help="custom camera: sensor size (mm)")
    c.add_argument("--image-px", type=_floats((2,), "--image-px"), metavar="W,H", help="custom camera: image size (pixels)")
    c.add_argument("--pitch-range", type=_floats((2,), "--pitch-range"), metavar="MIN,MAX", help="custom camera: gimbal pitch limits (deg, default -90,30)")
    v = p.add_argument_group("view planning")
    g = v.add_mutually_exclusive_group()
    g.add_argument("--gsd", type=float, metavar="M", help="target ground sampling distance in metres per pixel (default 0.01)")
    g.add_argument("--distance", type=float, metavar="M", help="viewing distance instead of a GSD (m)")
    v.add_argument("--overlap", type=float, default=0.85, metavar="F", help="image overlap for the Poisson-disk size, in (0, 1) (default 0.85)")
    v.add_argument("--th", type=float, default=3.0, metavar="T", help="reconstructability every constraint point needs (default 3.0)")
    v.add_argument("--dmax", type=float, metavar="M", help="farthest distance that counts (default 2 x viewing distance)")
    v.add_argument("--seed", type=int, default=0, metavar="N", help="random seed (default 0)")
    v.add_argument("--view-spacing", type=float, default=0.5, metavar="F", help="initial views at F x the disk size D (default 0.5; 1 = the paper's density)")
    v.add_argument("--constraint-spacing", type=float, default=2.0, metavar="M", help="spacing of the points the optimiser keeps reconstructable (default 2)")
    v.add_argument("--ground-constraint-spacing", type=float, metavar="M", help="spacing of constraint points on open ground (default: --constraint-spacing; 4 plans faster, with more ground below level I)")
    v.add_argument("--evaluation-spacing", type=float, default=1.5, metavar="M", help="spacing of the independent evaluation points (default 1.5)")
    v.add_argument("--ground-margin", type=float, default=20.0, metavar="M", help="sample ground within this distance of buildings (default 20)")
    v.add_argument("--max-agl", type=float, default=200.0, metavar="M", help="highest view above the ground (default 200)")
    v.add_argument("--no-substitution", action="store_true", help="skip the optimiser's step 2")
    v.add_argument("--optimize-rounds", type=int, default=2, metavar="N",
                   help="run step 1 again after step 2, then step 2, up to N times (default 2; 0 = one pass)")
    e = p.add_argument_group("zones in parallel (Dask distributed, the 'dask' extra)")
    e.add_argument("--workers", type=int, metavar="N",
                   help="Dask worker processes for the zones (default: a local cluster of one per core when Dask is "
                        "installed and the site is large; 0 = plan the zones one after another in this process)")
    e.add_argument("--threads-per-worker", type=int, metavar="N", help="threads of each worker (default 1)")
    e.add_argument("--scheduler", metavar="ADDRESS", help="use a running Dask scheduler (tcp://host:8786) instead of a local cluster")
    e.add_argument("--zone-halo", type=float, default=0.0, metavar="M",
                   help="a zone's optimiser may also keep views made for model points up to M outside it (default 0: "
                        "its own only; the next zones' views count for its border points once the zones are merged)")
    e.add_argument("--memory-budget", dest="memory_budget", type=float, metavar="GB",
                   help="memory the run may take (default 60 %% of the RAM); a zone whose visibility (estimated before "
                        "allocating) exceeds its share is split into smaller parts")


def add_flight_arguments(p: argparse.ArgumentParser) -> None:
    """Drone, zoning and flight flags of ``plan``."""
    f = p.add_argument_group("zones and flights")
    f.add_argument("--drones", type=int, default=1, metavar="N", help="number of drones = zones (default 1)")
    f.add_argument("--drone", default="M300", metavar="NAME", help="drone preset: P4RTK, M300, M350, M3E, QUAD (default M300)")
    f.add_argument("--zones", metavar="PATH", help="your own zone polygons (a vector layer) instead of automatic zones")
    f.add_argument("--takeoff", metavar="PATH|LON,LAT", help="take-off point(s): a point layer (one per zone, or one for all) or LON,LAT")
    f.add_argument("--endurance-min", type=float, metavar="M", help="battery endurance in minutes (default from the drone preset)")
    f.add_argument("--reserve-min", type=float, metavar="M", help="battery reserve at landing in minutes (default from the preset)")
    f.add_argument("--speed", type=float, metavar="M/S", help="cruise speed (default from the preset, 5 m/s)")
    f.add_argument("--photo-interval", type=float, default=3.0, metavar="S", help="seconds between interpolated photos (default 3)")
    f.add_argument("--shot-time", type=float, default=2.0, metavar="S", help="hover per view for the shot (default 2)")
    f.add_argument("--subzone-area", type=float, default=20000.0, metavar="M2", help="building footprint per sub-zone (default 20000 m²)")
    add_mission_arguments(p)


def add_mission_arguments(p: argparse.ArgumentParser) -> None:
    """Mission-file flags of ``plan`` (formats, autopilot, height reference)."""
    m = p.add_argument_group("mission files")
    m.add_argument("--formats", default="auto", metavar="LIST",
                   help="mission formats, comma-separated: kml, wpml (DJI KMZ), plan (QGroundControl), wpl "
                        "(QGC WPL 110), or all; default auto = all the drone and camera can fly (wpml only for "
                        "DJI drone/payload presets)")
    m.add_argument("--firmware", default="px4", choices=("px4", "ardupilot"), help="autopilot of the .plan/.waypoints files (default px4)")
    m.add_argument("--height-ref", default="relative", choices=("relative", "egm96", "wgs84"),
                   help="heights in the mission files: relative to the take-off point's ground (default), egm96 "
                        "(orthometric/AMSL) or wgs84 (ellipsoidal; DJI WPML and KML only). Absolute heights need "
                        "the vertical datum of the site's heights and an EGM96 geoid grid")
    m.add_argument("--vertical-datum", choices=("egm96", "wgs84"),
                   help="datum of the site's heights (DSM/DTM/footprint/mesh); default: from a compound or 3D input CRS, else unknown")
    m.add_argument("--geoid", metavar="PATH",
                   help="EGM96 geoid grid (.gtx or GeoTIFF; default /usr/share/proj/egm96_15.gtx from Debian's proj-data)")


def mission_args(a: argparse.Namespace, inputs, camera_name: str):
    """The mission flags, checked before any planning (:func:`.missions.export.export_settings`)."""
    from .missions.export import export_settings, site_vertical_datum

    return export_settings(a.drone, camera_name, getattr(a, "formats", "auto"), a.firmware,
                           getattr(a, "height_ref", "relative"),
                           getattr(a, "vertical_datum", None) or site_vertical_datum(inputs), getattr(a, "geoid", None))


def write_flight_outputs(site, plan, fplan, fopts, out: str, settings, report: dict, timings: dict) -> None:
    """Layers zones, subzones, flights and waypoints, the mission files (``out/missions/...``, see
    :mod:`.missions.export`) and their entries in ``report``."""
    from .io import write_layers
    from .missions.export import missions_from_plan, write_missions
    from .plan import flights_layers, zones_layers

    zl, sl = zones_layers(site, fplan)
    fl, wl = flights_layers(site, plan.views, fplan, fopts.drone.name)
    write_layers(os.path.join(out, "site.gpkg"), {k: (v.geometries, v.columns, v.crs_wkt) for k, v in
                                                   {"zones": zl, "subzones": sl, "flights": fl, "waypoints": wl}.items()})
    speed = fopts.flight.speed or fopts.drone.cruise_speed
    missions = missions_from_plan(site, fplan, plan.views, speed, fopts.flight.shot_time_s, fopts.drone.name,
                                  settings.height_ref, settings.vertical_datum, settings.geoid)
    files = write_missions(missions, os.path.join(out, "missions"), settings.formats, settings.firmware,
                           settings.drone, settings.camera)
    report["mission_files"] = ["missions/" + f for f in files]
    report["missions"] = settings.summary()
    report.update(fplan.report)
    report["timings_s"].update(timings)


def flight_options_from_args(a: argparse.Namespace, site):
    from .drones import drone_preset
    from .errors import InputError
    from .plan import FlightPlanOptions
    from .trajectory import FlightOptions
    from .zones import ZoneOptions

    drone = drone_preset(a.drone)
    changes = {}
    if a.endurance_min is not None:
        changes["endurance_min"] = a.endurance_min
    if a.reserve_min is not None:
        changes["reserve_min"] = a.reserve_min
    if changes:
        drone = drone.with_(**changes)
    if a.drones < 1:
        raise InputError(f"number of drones must be >= 1, got {a.drones}; give --drones N")
    if not a.photo_interval > 0:
        raise InputError(f"--photo-interval must be > 0 s, got {a.photo_interval}")
    if a.speed is not None and not drone.min_speed <= a.speed <= drone.max_speed:
        raise InputError(f"--speed {a.speed:g} m/s is outside the {drone.name}'s range "
                         f"{drone.min_speed:g}-{drone.max_speed:g} m/s; give a speed in that range")
    frame = site.model.frame
    zones = None
    if a.zones:
        from .io import read_footprints

        layer = read_footprints(a.zones)
        zones = [frame.geometry_from_crs(layer.crs, g) for g in layer.geometries if g is not None]
    takeoffs = None
    if a.takeoff:
        takeoffs = _read_takeoffs(a.takeoff, frame)
    from .missions.export import flight_limits

    # A flight must fit one mission: the drone's waypoint limit and the autopilot's item limit.
    limits = flight_limits(drone, getattr(a, "firmware", "px4"))
    return FlightPlanOptions(
        drone=drone, n_drones=a.drones,
        flight=FlightOptions(speed=a.speed, photo_interval_s=a.photo_interval, shot_time_s=a.shot_time, **limits),
        zones=ZoneOptions(subzone_building_area=a.subzone_area), user_zones=zones, takeoffs=takeoffs, seed=a.seed,
    )


def _read_takeoffs(text: str, frame) -> list:
    from .errors import InputError

    parts = text.replace(" ", "").split(",")
    if len(parts) == 2 and not os.path.exists(text):
        try:
            lon, lat = float(parts[0]), float(parts[1])
        except ValueError:
            raise InputError(f"--takeoff {text!r}: give LON,LAT in degrees or a point layer") from None
        if not (-180 <= lon <= 180 and -90 <= lat <= 90):
            raise InputError(f"--takeoff {text!r}: LON,LAT out of range")
        return [frame.from_wgs84([lon], [lat])[0, :2]]
    import fiona
    import shapely

    from .geo import parse_crs

    if not os.path.exists(text):
        raise InputError(f"--takeoff {text!r} is neither LON,LAT nor an existing point layer")
    try:
        with fiona.open(text) as src:
            crs = parse_crs(src.crs_wkt, f"take-off layer {text!r}")
            pts = [shapely.geometry.shape(f.geometry) for f in src if f.geometry is not None]
    except fiona.errors.FionaError as exc:
        raise InputError(f"take-off layer {text!r} cannot be read ({exc})") from None
    pts = [p for p in pts if p.geom_type == "Point"]
    if not pts:
        raise InputError(f"take-off layer {text!r} has no points")
    return [frame.from_crs(crs, [p.x], [p.y])[0, :2] for p in pts]


def camera_from_args(a: argparse.Namespace):
    from .camera import Camera, camera_preset
    from .errors import InputError

    custom = [a.focal_mm is not None, a.sensor_mm is not None, a.image_px is not None]
    if any(custom):
        if not all(custom):
            raise InputError("a custom camera needs --focal-mm, --sensor-mm and --image-px together")
        if a.camera:
            raise InputError("give --camera NAME or a custom camera (--focal-mm ...), not both")
        pitch = a.pitch_range or (-90.0, 30.0)
        return Camera.custom(a.focal_mm, sensor_mm=a.sensor_mm, image_px=tuple(int(v) for v in a.image_px), pitch=pitch)
    return camera_preset(a.camera or "P1")


def plan_options_from_args(a: argparse.Namespace):
    from .optimize import OptimizeOptions
    from .planviews import ViewPlanOptions
    from .viewpoints import ViewOptions

    return ViewPlanOptions(
        camera=camera_from_args(a),
        gsd=(a.gsd if a.gsd is not None else 0.01) if a.distance is None else None,
        distance=a.distance,
        overlap=a.overlap,
        t_h=a.th,
        d_max=a.dmax,
        seed=a.seed,
        spacing_factor=a.view_spacing,
        constraint_spacing=a.constraint_spacing,
        ground_constraint_spacing=a.ground_constraint_spacing,
        evaluation_spacing=a.evaluation_spacing,
        ground_margin=a.ground_margin,
        max_memory_gb=a.memory_budget,
        halo=a.zone_halo,
        views=ViewOptions(max_agl=a.max_agl),
        optimize=OptimizeOptions(substitute=not a.no_substitution, rounds=a.optimize_rounds),
    )


def engine_options_from_args(a: argparse.Namespace):
    from .errors import InputError
    from .parallel import EngineOptions

    if a.memory_budget is not None and not a.memory_budget > 0:
        raise InputError(f"--memory-budget must be > 0 GB, got {a.memory_budget:g}")
    if not a.zone_halo >= 0:
        raise InputError(f"--zone-halo must be >= 0 m, got {a.zone_halo:g}")
    opts = EngineOptions(workers=a.workers, threads_per_worker=a.threads_per_worker, scheduler=a.scheduler)
    opts.check()
    return opts


def add_output_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (must not exist unless --overwrite)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing output folder")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar, no summary")


def options_from_args(a: argparse.Namespace) -> SiteOptions:
    return SiteOptions(
        height_field=a.height_field,
        default_height=a.default_height,
        storey_height=a.storey_height,
        ground_elevation=a.ground_elevation,
        tiers=a.tiers,
        margin=a.margin,
        margin_vertical=a.margin_vertical,
        min_agl=a.min_agl,
        mesh_up=a.mesh_up,
        extent_buffer=a.extent_buffer,
        nodata_holes=a.nodata_holes,
    )


def site_from_args(a: argparse.Namespace):
    """Read the inputs named by the site flags into :class:`~.site.SiteInputs`."""
    from .errors import InputError
    from .io import read_footprints, read_raster
    from .roughmodel import similarity_matrix
    from .site import SiteInputs

    cityjson = getattr(a, "cityjson", None)
    if not (a.footprints or a.dsm or a.mesh or cityjson):
        raise InputError("no site input: give --footprints PATH, --dsm PATH, --mesh PATH or --cityjson PATH")
    if a.footprints and a.mesh:
        raise InputError("give --footprints or --mesh, not both")
    if cityjson and (a.footprints or a.mesh):
        raise InputError(f"give --cityjson or {'--footprints' if a.footprints else '--mesh'}, not both")
    for flag in ("cityjson_crs", "lod", "cityjson_as"):
        if getattr(a, flag, None) is not None and not cityjson:
            raise InputError(f"--{flag.replace('_', '-')} needs --cityjson PATH")
    if cityjson and a.dsm and getattr(a, "cityjson_as", None) != "boxes":
        raise InputError("a DSM with CityJSON adds obstacles to boxes only: give --cityjson-as boxes, or leave out --dsm")
    if cityjson and not os.path.isfile(cityjson):
        raise InputError(f"CityJSON {cityjson!r} does not exist; give the path of a .json or .city.json file (--cityjson)")
    if a.mesh and not (a.mesh_metadata or a.mesh_crs):
        raise InputError(f"mesh {a.mesh!r} has no CRS: give --mesh-crs CRS with --mesh-origin X,Y,Z, or --mesh-metadata XML")
    if a.mesh_metadata and a.mesh_origin:
        raise InputError("give --mesh-origin or --mesh-metadata, not both")
    for flag in ("mesh_crs", "mesh_origin", "mesh_metadata", "mesh_similarity"):
        if getattr(a, flag) is not None and not a.mesh:
            raise InputError(f"--{flag.replace('_', '-')} needs --mesh PATH")
    sim = None
    if a.mesh_similarity is not None:
        v = a.mesh_similarity
        sim = similarity_matrix(v[0], (0.0, 0.0, v[1]), v[2:5]) if len(v) == 5 else similarity_matrix(v[0], v[1:4], v[4:7])
    fp = read_footprints(a.footprints, a.layer) if a.footprints else None
    dsm = read_raster(a.dsm, "DSM") if a.dsm else None
    dtm = read_raster(a.dtm, "DTM") if a.dtm else None
    if a.mesh and not os.path.isfile(a.mesh):
        raise InputError(f"mesh {a.mesh!r} does not exist")
    if a.mesh_metadata and not os.path.isfile(a.mesh_metadata):
        raise InputError(f"mesh metadata {a.mesh_metadata!r} does not exist")
    area = None
    if a.flight_area:
        if not os.path.exists(a.flight_area):
            raise InputError(f"--flight-area {a.flight_area!r} does not exist; give a polygon layer")
        area = read_footprints(a.flight_area)
    return SiteInputs(
        footprints=fp, dsm=dsm, dtm=dtm, mesh=a.mesh, mesh_crs=a.mesh_crs,
        mesh_origin=a.mesh_origin, mesh_metadata=a.mesh_metadata, mesh_similarity=sim, flight_area=area,
        cityjson=cityjson, cityjson_crs=getattr(a, "cityjson_crs", None), lod=getattr(a, "lod", None),
        cityjson_as=getattr(a, "cityjson_as", None),
    )


class _Bar:
    """A tqdm bar over 0..100 percent, bound to the core's progress callback."""

    def __init__(self, quiet: bool, desc: str) -> None:
        self.bar = None
        if not quiet:
            try:
                from tqdm import tqdm

                self.bar = tqdm(
                    total=100, desc=desc, unit="%", leave=False, disable=None, mininterval=0.5,
                    bar_format="{l_bar}{bar}| {elapsed}",
                )
            except ImportError:
                self.bar = None

    def __call__(self, percent: float) -> None:
        if self.bar is not None:
            self.bar.n = round(percent, 1)
            self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def write_site(site, out: str, timings: dict) -> dict:
    """``out/model/rough_model.ply``, ``out/model/georef.json``, ``out/site.gpkg``; returns the report part."""
    import numpy as np

    from .io import write_json, write_layers
    from .site import buildings_layer, extent_layer, safe_zone_layer

    t = time.perf_counter()
    model = site.model
    os.makedirs(os.path.join(out, "model"), exist_ok=True)
    mesh = model.mesh.copy()
    mesh.face_attributes["building"] = np.asarray(model.face_building, dtype=np.int32)
    mesh.export(os.path.join(out, "model", "rough_model.ply"), file_type="ply", include_attributes=True)
    georef = model.frame.to_dict()
    georef["vertical"] = "z = height in the inputs' vertical datum minus origin[2]"
    write_json(os.path.join(out, "model", "georef.json"), georef)
    b = buildings_layer(model)
    z = safe_zone_layer(site)
    layers = {"buildings": (b.geometries, b.columns, b.crs_wkt), "safe_zone": (z.geometries, z.columns, z.crs_wkt)}
    e = extent_layer(site)
    if e is not None:
        layers["flight_extent"] = (e.geometries, e.columns, e.crs_wkt)
    write_layers(os.path.join(out, "site.gpkg"), layers)
    timings["write"] = round(time.perf_counter() - t, 3)
    return {
        "model": model.summary(),
        "sources": model.sources,
        "per_feature": model.report.to_dict(),
        "safe_zone": {
            "kind": site.zone.kind,
            "margin_m": site.zone.margin,
            "margin_vertical_m": site.zone.margin_v,
            "min_agl_m": site.zone.min_agl,
            "features": len(z.geometries),
        },
        "obstacles": site.obstacles.summary() if site.obstacles is not None else None,
        "georef": {k: georef[k] for k in ("crs_epsg", "crs_name", "origin", "origin_wgs84")},
    }


def write_views(plan, site, out: str) -> None:
    """Layers ``model_points``, ``initial_views``, ``views`` and ``evaluation_points`` in site.gpkg."""
    from .io import write_layers
    from .planviews import points_layer, views_layer

    model = site.model
    # coordinates, not shapely points: the writer makes their WKB in bulk
    layers = {
        "model_points": points_layer(model, plan.model_points, plan.h_model, plan.params.t_h, xyz=True),
        "initial_views": views_layer(model, plan.initial, xyz=True),
        "views": views_layer(model, plan.views, xyz=True),
        "evaluation_points": points_layer(model, plan.evaluation, plan.h_evaluation, plan.params.t_h, xyz=True),
    }
    write_layers(os.path.join(out, "site.gpkg"), {k: (v.geometries, v.columns, v.crs_wkt) for k, v in layers.items()})


def _run_views(site, options, bar, tmp: str, timings: dict, fopts=None, engine=None):
    """Plan the views (and with ``fopts`` the flights), write the site and view layers.

    Returns ``(report, view plan, flight plan or None)``; views the flight planner moved to keep
    drones apart are the ones written and evaluated.
    """
    from .pipeline import plan_site

    result = plan_site(site, options, fopts, Progress(bar).sub(0.1, 1.0), engine_options=engine)
    plan, fplan = result.views, result.flights
    timings.update(result.timings)
    # the view layers first: the largest layer goes fastest into a new file
    t = time.perf_counter()
    write_views(plan, site, tmp)
    timings["write_views"] = round(time.perf_counter() - t, 3)
    report = write_site(site, tmp, timings)
    out = dict(plan.report)
    out["timings_s"] = {**plan.report["timings_s"], **timings}
    out["site"] = report
    return out, plan, fplan


def cmd_views(a: argparse.Namespace) -> int:
    from .io import atomic_output_dir, check_output_dir, write_json
    from .site import build_site

    check_output_dir(a.out, a.overwrite)
    options = plan_options_from_args(a)
    options.resolved_distance()
    engine = engine_options_from_args(a)  # the engine flags are checked before any planning
    timings: dict[str, float] = {}
    bar = _Bar(a.quiet, "views")
    try:
        t = time.perf_counter()
        inputs = site_from_args(a)
        site = build_site(inputs, options_from_args(a), Progress(bar).sub(0.0, 0.1), options.resolved_distance())
        timings["rough_model"] = round(time.perf_counter() - t, 3)
        with atomic_output_dir(a.out, a.overwrite) as tmp:
            report, plan, _ = _run_views(site, options, bar, tmp, timings, engine=engine)
            write_json(os.path.join(tmp, "report.json"), report)
    finally:
        bar.close()
    if not a.quiet:
        _summary(site, a.out, plan)
    return 0


def cmd_plan(a: argparse.Namespace) -> int:
    from .io import atomic_output_dir, check_output_dir, write_json
    from .site import build_site

    check_output_dir(a.out, a.overwrite)
    options = plan_options_from_args(a)
    options.resolved_distance()
    engine = engine_options_from_args(a)  # the engine flags are checked before any planning
    timings: dict[str, float] = {}
    bar = _Bar(a.quiet, "plan")
    try:
        t = time.perf_counter()
        inputs = site_from_args(a)
        margs = mission_args(a, inputs, options.camera.name)
        site = build_site(inputs, options_from_args(a), Progress(bar).sub(0.0, 0.05), options.resolved_distance())
        timings["rough_model"] = round(time.perf_counter() - t, 3)
        fopts = flight_options_from_args(a, site)
        with atomic_output_dir(a.out, a.overwrite) as tmp:
            report, plan, fplan = _run_views(site, options, bar, tmp, timings, fopts, engine)
            write_flight_outputs(site, plan, fplan, fopts, tmp, margs, report, timings)
            write_json(os.path.join(tmp, "report.json"), report)
    finally:
        bar.close()
    if not a.quiet:
        _summary(site, a.out, plan)
        _zone_lines(fplan)
    return 0


def _zone_lines(fplan) -> None:
    from .audit import audit_line

    if "safety" in fplan.report:
        sys.stderr.write(audit_line(fplan.report["safety"]) + "\n")
    sep = fplan.report.get("separation", {})
    if sep.get("min_between_drones_m") is not None:
        line = f"drones at least {sep['min_between_drones_m']:.1f} m apart (2 x margin = {sep['required_m']:.1f} m)"
        if sep.get("moved_views"):
            line += f"; {sep['moved_views']} views moved inward by at most {sep['max_move_m']:.1f} m"
        sys.stderr.write(line + "\n")
        if not sep.get("guaranteed", True):
            sys.stderr.write("ovp: warning: the drones' paths are not kept 2 x margin apart (shared or border take-off "
                             "points); fly those zones one after the other\n")
    if fplan.report.get("unreachable_views"):
        sys.stderr.write(f"ovp: warning: {fplan.report['unreachable_views']} views no flight can reach (under an overhang "
                         "with no open sky within reach) were left out\n")
    for z in fplan.report["zones"]:
        sys.stderr.write(
            f"zone {z['id']}: {z['area_m2'] / 1e6:.3f} km², {z['flights_count']} flights, "
            f"{z['trajectory_length_m'] / 1000:.1f} km, {z['planned_time_min']:.0f} min, {z['view_images']} view + "
            f"{z['interpolated_images']} interpolated images\n"
        )


def cmd_roughmodel(a: argparse.Namespace) -> int:
    from .io import atomic_output_dir, check_output_dir, write_json
    from .site import build_site

    check_output_dir(a.out, a.overwrite)
    timings: dict[str, float] = {}
    bar = _Bar(a.quiet, "rough model")
    try:
        t = time.perf_counter()
        inputs = site_from_args(a)
        timings["read"] = round(time.perf_counter() - t, 3)
        t = time.perf_counter()
        site = build_site(inputs, options_from_args(a), Progress(bar))
        timings["rough_model"] = round(time.perf_counter() - t, 3)
        with atomic_output_dir(a.out, a.overwrite) as tmp:
            report = write_site(site, tmp, timings)
            report["timings_s"] = timings
            write_json(os.path.join(tmp, "report.json"), report)
    finally:
        bar.close()
    if not a.quiet:
        _summary(site, a.out)
    return 0


def _summary(site, out: str, plan=None) -> None:
    s = site.model.summary()
    h = s["height_m"]
    lines = [
        f"rough model: {s['kind']}, {s['buildings']} buildings, {s['faces']} faces"
        + (f", heights {h['min']:.1f}-{h['max']:.1f} m" if h["min"] is not None else ""),
        f"frame: {site.model.frame.crs.name}, origin {site.model.frame.origin}",
        f"safe zone: margin {site.zone.margin} m, vertical {site.zone.margin_v} m, min AGL {site.zone.min_agl} m",
        *site.model.report.lines(),
        *(site.obstacles.notes if site.obstacles is not None else []),
    ]
    if plan is not None:
        from .evaluate import format_level_table

        c = plan.report["counts"]
        lines += [
            f"views: {c['views']} of {c['initial_views']} initial views "
            f"({plan.report['camera']}, GSD {plan.report['gsd_m'] * 100:.2f} cm at {plan.distance:.1f} m)",
            "levels on the evaluation points:",
            format_level_table({**plan.report["levels"], "by_group": plan.report["levels_by_surface"]}),
            "levels on the optimiser's constraint points:",
            format_level_table({**plan.report["levels_constraint"], "by_group": plan.report["levels_constraint_by_surface"]}),
        ]
    lines.append(f"wrote {out}")
    sys.stderr.write("\n".join(lines) + "\n")


def cmd_sample(a: argparse.Namespace) -> int:
    from .io import atomic_output_dir
    from .sample import write_campus

    with atomic_output_dir(a.out, a.overwrite) as tmp:
        paths = write_campus(tmp)
    if not a.quiet:
        for kind, p in paths.items():
            sys.stderr.write(f"{kind}: {os.path.join(a.out, os.path.basename(p))}\n")
    return 0


def cmd_demo(a: argparse.Namespace) -> int:
    """The sample campus end to end: sample files, rough model (footprints, DSM, DTM), safe zone,
    optimised views, two zones (two M300s), tours and flights per battery."""
    from .camera import camera_preset
    from .drones import drone_preset
    from .io import atomic_output_dir, check_output_dir, read_footprints, read_raster, write_json
    from .missions.export import export_settings, flight_limits
    from .plan import FlightPlanOptions
    from .planviews import ViewPlanOptions
    from .sample import write_campus
    from .site import SiteInputs, build_site
    from .trajectory import FlightOptions

    check_output_dir(a.out, a.overwrite)
    timings: dict[str, float] = {}
    bar = _Bar(a.quiet, "demo")
    try:
        with atomic_output_dir(a.out, a.overwrite) as tmp:
            t = time.perf_counter()
            paths = write_campus(os.path.join(tmp, "sample"))
            timings["sample"] = round(time.perf_counter() - t, 3)
            t = time.perf_counter()
            # the DSM too: its trees are obstacles the footprints do not show, and the flights
            # keep the margin from them (without it they pass 2.3 m from the crowns)
            inputs = SiteInputs(footprints=read_footprints(paths["footprints"]), dsm=read_raster(paths["dsm"], "DSM"),
                                dtm=read_raster(paths["dtm"], "DTM"))
            site = build_site(inputs, SiteOptions(), Progress(bar).sub(0.0, 0.1))
            timings["rough_model"] = round(time.perf_counter() - t, 3)
            final = os.path.abspath(a.out)
            site.model.sources = {k: v.replace(tmp, final) if isinstance(v, str) else v for k, v in site.model.sources.items()}
            drone = drone_preset("M300")
            fopts = FlightPlanOptions(drone=drone, n_drones=2, flight=FlightOptions(**flight_limits(drone, "px4")))
            report, plan, fplan = _run_views(site, ViewPlanOptions(camera=camera_preset("P1")), bar, tmp, timings, fopts)
            write_flight_outputs(site, plan, fplan, fopts, tmp, export_settings("M300", "P1"), report, timings)
            report["pipeline"] = ["sample", "rough_model", "safe_zone", "views", "zones", "tours", "flights"]
            write_json(os.path.join(tmp, "report.json"), report)
    finally:
        bar.close()
    if not a.quiet:
        _summary(site, a.out, plan)
        _zone_lines(fplan)
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=PROG,
        description="OVP Planner: plan UAV photogrammetry flights by Optimized Views Photogrammetry.",
    )
    from importlib.metadata import PackageNotFoundError, version

    try:
        ver = version("ovp-planner")
    except PackageNotFoundError:
        ver = "unknown"
    p.add_argument("--version", action="version", version=f"%(prog)s {ver}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    r = sub.add_parser(
        "roughmodel", help="rough model and safe-flying zone of a site",
        description="Build the rough model (2.5D boxes, height field or mesh) and the safe-flying "
        "zone. Writes OUT/model/rough_model.ply, OUT/model/georef.json, OUT/site.gpkg (layers "
        "buildings, safe_zone) and OUT/report.json.",
    )
    add_site_arguments(r)
    add_output_arguments(r)
    r.set_defaults(func=cmd_roughmodel)

    v = sub.add_parser(
        "views", help="optimised views of a site (OVP view planning)",
        description="Rough model, model points, initial views, visibility, reconstructability and "
        "the two-step optimisation; coverage measured on independent evaluation points. Writes "
        "what roughmodel writes plus site.gpkg layers model_points, initial_views, views, "
        "evaluation_points, and report.json with counts, level tables and timings.",
    )
    add_site_arguments(v)
    add_view_arguments(v)
    add_output_arguments(v)
    v.set_defaults(func=cmd_views)

    pl = sub.add_parser(
        "plan", help="views, zones, sub-zones, tours and flights per battery",
        description="Everything `views` does, then zones per drone (balanced by flight time) and "
        "sub-zones by building area, clusters and tours (eq. 9), collision-free flights per "
        "battery with explicit take-off, transit and return legs. Adds site.gpkg layers zones, "
        "subzones, flights (LineStringZ) and waypoints (PointZ), zones[] to report.json, and "
        "mission files: OUT/missions/zone_<k>/flight_<j>.{kmz,plan,waypoints,kml} (DJI WPML, "
        "QGroundControl for PX4 or ArduPilot, QGC WPL 110, KML), OUT/missions/zone_<k>/zone_<k>.kml "
        "(the zone's drone) and OUT/missions/site.kml.",
    )
    add_site_arguments(pl)
    add_view_arguments(pl)
    add_flight_arguments(pl)
    add_output_arguments(pl)
    pl.set_defaults(func=cmd_plan)
    __import__(f"{__package__}.cli_baseline", fromlist=["add_parser"]).add_parser(sub)

    s = sub.add_parser(
        "sample", help="write the embedded sample campus",
        description="Write the sample campus (footprints GeoJSON, DSM/DTM GeoTIFF, OBJ mesh with metadata.xml) to OUT.",
    )
    add_output_arguments(s)
    s.set_defaults(func=cmd_sample)

    d = sub.add_parser(
        "demo", help="plan the sample campus end to end",
        description="Run the pipeline on the embedded sample campus (footprints, DSM with its trees as "
        "obstacles, DTM; DJI P1, 1 cm GSD, 85%% overlap, two M300 drones): OUT/sample/ (inputs), OUT/model/, OUT/site.gpkg "
        "(buildings, safe_zone, model_points, initial_views, views, evaluation_points, zones, "
        "subzones, flights, waypoints), OUT/missions/zone_<k>/flight_<j>.{kmz,plan,waypoints,kml} "
        "(DJI WPML for M300 + P1, PX4 .plan, WPL 110, KML; heights relative to the take-off point), "
        "OUT/missions/zone_<k>/zone_<k>.kml, OUT/missions/site.kml, OUT/report.json.",
    )
    add_output_arguments(d)
    d.set_defaults(func=cmd_demo)
    __import__(f"{__package__}.cli_evaluate", fromlist=["add_parser"]).add_parser(sub)  # ovp evaluate (core/score.py)
    from .cli_compare import add_parser as add_compare_parser  # ovp compare (core/report.py)

    add_compare_parser(sub)
    return p


class _Terminated(BaseException):
    """SIGTERM, raised where the process is, so that open output folders are cleaned up."""


def _on_sigterm(signum, frame):
    raise _Terminated()


def main(argv: list[str] | None = None) -> int:
    import signal
    import threading

    parser = build_parser()
    args = parser.parse_args(argv)
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        return int(args.func(args) or 0)
    except _Terminated:
        sys.stderr.write(f"{PROG}: terminated; nothing was written\n")
        return 143
    except Cancelled:
        sys.stderr.write(f"{PROG}: cancelled\n")
        return 130
    except KeyboardInterrupt:
        sys.stderr.write(f"{PROG}: cancelled\n")
        return 130
    except OvpError as exc:
        msg = " ".join(str(exc).split())
        sys.stderr.write(f"{PROG}: error: {msg}\n")
        return 1
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
