"""QGIS layers <-> core data, shared by every OVP Processing algorithm.

The single adapter between QGIS and the QGIS-free core: vector features become shapely
geometries (through WKB) and plain attribute lists, rasters are read with ``osgeo.gdal`` into
numpy, and core :class:`~ovp_planner.core.site.Layer` results are written to Processing feature
sinks.  No fiona/rasterio here: inside QGIS their pip wheels bind to the host GDAL.
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsFeature,
    QgsFeatureSource,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPoint,
    QgsProcessingAlgorithm,
    QgsProcessingContext,
    QgsProcessingException,
    QgsRasterLayer,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QVariant

from ..core.errors import Cancelled, InputError, OvpError
from ..core.progress import Progress
from ..core.sources import Footprints, Raster
from .compat import (
    FAST_INSERT,
    FIELD_DOUBLE,
    FIELD_INT,
    FIELD_STRING,
    WKB_LINESTRINGZ,
    WKB_MULTIPOLYGON,
    WKB_POINTZ,
    WKT_PREFERRED,
)

if TYPE_CHECKING:  # numpy is imported where it is used, after the provider checked it
    import numpy as np

__all__ = [
    "crs_wkt",
    "qgs_crs",
    "footprints_from_source",
    "geometries_from_source",
    "point_columns",
    "views_from_source",
    "waypoints_from_source",
    "raster_from_layer",
    "parse_xyz",
    "qgs_fields",
    "sink_columns",
    "polygonal",
    "write_layer",
    "write_json",
    "progress_for",
    "one_line",
    "CLI_FLAG_PARAMETERS",
    "parameter_names",
    "processing_error",
]


# ---------------------------------------------------------------------------------------------
# CRS


def crs_wkt(crs: QgsCoordinateReferenceSystem | None) -> str:
    """WKT of a QGIS CRS; ``""`` when it is missing or invalid (the core then raises its error)."""
    if crs is None or not crs.isValid():
        return ""
    return crs.toWkt(WKT_PREFERRED)


def qgs_crs(wkt: str) -> QgsCoordinateReferenceSystem:
    """A QGIS CRS from WKT (pyproj's WKT2 included)."""
    return QgsCoordinateReferenceSystem.fromWkt(wkt)


# ---------------------------------------------------------------------------------------------
# vectors


def _plain(value):
    """A QGIS attribute value as a plain Python value (NULL -> None)."""
    if value is None:
        return None
    if isinstance(value, QVariant):
        return None if value.isNull() else value.value()
    if isinstance(value, (bool, int, float, str)):
        return value
    # QDate, QDateTime, QByteArray, lists, ...: the core only parses numbers and strings.
    try:
        return str(value)
    except Exception:  # noqa: BLE001 (exotic types from providers)
        return None


def _shapely(geom: QgsGeometry):
    """A QGIS geometry as a 2D/3D shapely geometry without M and curves; ``None`` when empty."""
    import shapely

    if geom is None or geom.isNull() or geom.isEmpty():
        return None
    g = QgsGeometry(geom)
    if QgsWkbTypes.isCurvedType(g.wkbType()):
        g.convertToStraightSegment()
    if QgsWkbTypes.hasM(g.wkbType()):
        g.get().dropMValue()
    try:
        return shapely.from_wkb(bytes(g.asWkb()))
    except shapely.errors.GEOSException:
        return None


def footprints_from_source(
    source: QgsFeatureSource,
    name: str,
    is_canceled: Callable[[], bool] | None = None,
) -> Footprints:
    """Footprints from a Processing feature source.

    Geometries go through WKB into shapely, attributes into ``dict[field] -> list``, ids are
    the QGIS feature ids, and the CRS is the source's WKT (``""`` without a valid CRS, so the
    core raises its one-line "no CRS" error naming ``name``).
    """
    import numpy as np

    fields = [f.name() for f in source.fields()]
    attrs: dict[str, list] = {f: [] for f in fields}
    geoms, ids = [], []
    for k, feat in enumerate(source.getFeatures()):
        if is_canceled is not None and k % 1000 == 0 and is_canceled():
            raise Cancelled()
        geoms.append(_shapely(feat.geometry()))
        ids.append(str(feat.id()))
        values = feat.attributes()
        for i, f in enumerate(fields):
            attrs[f].append(_plain(values[i]) if i < len(values) else None)
    garr = np.empty(len(geoms), dtype=object)
    garr[:] = geoms
    return Footprints(garr, ids, attrs, crs_wkt(source.sourceCrs()), name=name)


def geometries_from_source(
    source: QgsFeatureSource,
    is_canceled: Callable[[], bool] | None = None,
) -> tuple[list, str]:
    """The shapely geometries (empty ones left out) and CRS WKT of a Processing feature source.

    The WKT is ``""`` without a valid CRS (``core.geo.parse_crs`` then raises its error).
    """
    geoms = []
    for k, feat in enumerate(source.getFeatures()):
        if is_canceled is not None and k % 1000 == 0 and is_canceled():
            raise Cancelled()
        g = _shapely(feat.geometry())
        if g is not None:
            geoms.append(g)
    return geoms, crs_wkt(source.sourceCrs())


def point_columns(
    source: QgsFeatureSource,
    fields: Sequence[str],
    name: str,
    hint: str,
    is_canceled: Callable[[], bool] | None = None,
) -> tuple[np.ndarray, dict[str, list], str]:
    """Coordinates and attributes of a point layer.

    Parameters
    ----------
    source : QgsFeatureSource
        single points (a multipoint of one part counts as one)
    fields : sequence of str
        fields that must exist; their values are returned
    name : str
        the parameter, for the messages
    hint : str
        what to give instead, ending the "no field" message (e.g. "give the Waypoints layer of
        ovp:trajectories")

    Returns
    -------
    xyz : (n, 3) float
        in the source's CRS; z is NaN where a geometry has none
    columns : dict of str -> list
        ``fields``' values per feature (``None`` for NULL)
    crs_wkt : str
        the source's CRS (``""`` without a valid one)
    """
    import numpy as np

    names = [f.name() for f in source.fields()]
    missing = [f for f in fields if f not in names]
    if missing:
        raise InputError(f"{name}: the layer has no field {missing[0]!r}; {hint}")
    index = [names.index(f) for f in fields]
    rows: list[tuple[float, float, float]] = []
    columns: dict[str, list] = {f: [] for f in fields}
    for k, feat in enumerate(source.getFeatures()):
        if is_canceled is not None and k % 1000 == 0 and is_canceled():
            raise Cancelled()
        geom = _shapely(feat.geometry())
        parts = [] if geom is None else [p for p in getattr(geom, "geoms", [geom]) if not p.is_empty]
        if len(parts) != 1 or parts[0].geom_type != "Point":
            raise InputError(
                f"{name}: feature {feat.id()} is not a single point; give one point per feature"
            )
        c = parts[0].coords[0]
        rows.append((c[0], c[1], c[2] if len(c) > 2 else math.nan))
        values = feat.attributes()
        for f, i in zip(fields, index):
            columns[f].append(_plain(values[i]))
    xyz = np.array(rows, dtype=float).reshape(-1, 3)
    return xyz, columns, crs_wkt(source.sourceCrs())


def _numbers(values: list, name: str, field: str, integer: bool = False) -> np.ndarray:
    """Field values as floats (or ints); a NULL or non-number is a one-line error."""
    import numpy as np

    out = np.empty(len(values), dtype=np.int64 if integer else float)
    for k, v in enumerate(values):
        try:
            x = float(v)
        except (TypeError, ValueError):
            x = math.nan
        if not math.isfinite(x) or (integer and x != round(x)):
            what = "an integer" if integer else "a number"
            raise InputError(f"{name}: feature {k + 1} has {field} = {v!r}, not {what}")
        out[k] = round(x) if integer else x
    return out


def views_from_source(
    source: QgsFeatureSource,
    frame,
    name: str = "VIEWS",
    is_canceled: Callable[[], bool] | None = None,
):
    """Camera stations of a views layer (``ovp:planviews``/``ovp:planflights``) in a site frame.

    The layer's points (any CRS; their Z, else the ``z_m`` field, the absolute height in the
    site's vertical datum) move into ``frame`` (a core ``LocalFrame``); ``heading_deg``
    (clockwise from north) and ``pitch_deg`` (negative down) give the unit viewing
    direction (``core.viewpoints.camera_axes``).  ``target`` is kept when the layer has it.

    Returns
    -------
    views : core Views
        ``n`` views in feature order, local coordinates
    view_ids : (n,) int
        the layer's ``view_id`` per view (0..n-1 without the field), unique
    """
    import numpy as np

    from ..core.geo import parse_crs
    from ..core.viewpoints import Views, camera_axes

    hint = "give the Optimised views layer of ovp:planviews or ovp:planflights"
    names = {f.name() for f in source.fields()}
    extra = [f for f in ("z_m", "view_id", "target") if f in names]
    xyz, cols, wkt = point_columns(source, ["heading_deg", "pitch_deg", *extra], name, hint, is_canceled)
    n = len(xyz)
    if n == 0:
        raise InputError(f"{name}: the layer has no views; {hint}")
    crs = parse_crs(wkt, name)
    z = xyz[:, 2]
    if np.isnan(z).any():
        if "z_m" not in cols:
            raise InputError(f"{name}: the points have no Z and the layer has no z_m field; {hint}")
        z = _numbers(cols["z_m"], name, "z_m")
    heading = _numbers(cols["heading_deg"], name, "heading_deg") % 360.0
    pitch = _numbers(cols["pitch_deg"], name, "pitch_deg")
    if (np.abs(pitch) > 90.0).any():
        k = int(np.flatnonzero(np.abs(pitch) > 90.0)[0])
        raise InputError(f"{name}: feature {k + 1} has pitch_deg = {pitch[k]:g}, outside -90..90")
    if "view_id" in cols:
        ids = _numbers(cols["view_id"], name, "view_id", integer=True)
        uniq, first, counts = np.unique(ids, return_index=True, return_counts=True)
        if (counts > 1).any():
            raise InputError(
                f"{name}: view_id {int(uniq[counts > 1][0])} is used by several views; give each "
                f"view its own view_id or delete the field"
            )
    else:
        ids = np.arange(n, dtype=np.int64)
    target = (
        np.array([-1 if v is None else int(v) for v in cols["target"]], dtype=np.int64)
        if "target" in cols
        else np.full(n, -1, dtype=np.int64)
    )
    position = frame.from_crs(crs, xyz[:, 0], xyz[:, 1], z)
    direction, _, _ = camera_axes(heading, pitch)
    return Views(position, direction, heading, pitch, target), ids


#: the fields of a Waypoints layer (``ovp:planflights``/``ovp:trajectories``) a mission needs
WAYPOINT_FIELDS = ("zone", "flight", "sequence", "action", "heading_deg", "pitch_deg")


def waypoints_from_source(
    source: QgsFeatureSource,
    name: str = "WAYPOINTS",
    is_canceled: Callable[[], bool] | None = None,
) -> dict:
    """The columns of a Waypoints layer for ``core.missions.export.missions_from_waypoints``.

    Returns ``x``, ``y`` (in the layer's CRS), ``z`` (the points' Z, else the ``z_m`` field:
    absolute heights in the site's vertical datum) and the :data:`WAYPOINT_FIELDS` as
    ``(n,)`` arrays, plus ``crs`` (the layer's pyproj CRS, whose vertical part may tell the
    datum of the heights).
    """
    import numpy as np

    from ..core.geo import parse_crs

    hint = "give the Waypoints layer of ovp:trajectories or ovp:planflights"
    names = {f.name() for f in source.fields()}
    extra = ["z_m"] if "z_m" in names else []
    xyz, cols, wkt = point_columns(source, [*WAYPOINT_FIELDS, *extra], name, hint, is_canceled)
    if len(xyz) == 0:
        raise InputError(f"{name}: the layer has no waypoints; {hint}")
    crs = parse_crs(wkt, name)
    z = xyz[:, 2]
    if np.isnan(z).any():
        if not extra:
            raise InputError(f"{name}: the points have no Z and the layer has no z_m field; {hint}")
        z = _numbers(cols["z_m"], name, "z_m")
    out = {"x": np.asarray(xyz[:, 0], dtype=float), "y": np.asarray(xyz[:, 1], dtype=float), "z": z, "crs": crs}
    for f in ("zone", "flight", "sequence"):
        out[f] = _numbers(cols[f], name, f, integer=True)
    out["action"] = np.array(["" if v is None else str(v) for v in cols["action"]], dtype=object)
    # Heading and pitch matter only at photo waypoints; NULL elsewhere is fine.
    for f in ("heading_deg", "pitch_deg"):
        out[f] = np.array([math.nan if v is None else float(v) for v in cols[f]], dtype=float)
    photo = np.isin(out["action"], ("photo", "view"))
    for f in ("heading_deg", "pitch_deg"):
        bad = np.flatnonzero(photo & ~np.isfinite(out[f]))
        if len(bad):
            raise InputError(f"{name}: photo waypoint {int(bad[0]) + 1} has no {f}; {hint}")
    return out


# ---------------------------------------------------------------------------------------------
# rasters


def raster_from_layer(layer: QgsRasterLayer, name: str | None = None) -> Raster:
    """Band 1 of a GDAL raster layer as a core :class:`Raster` (nodata and scale applied).

    The CRS is the layer's when QGIS has a valid one (so a CRS assigned in QGIS wins), else the
    file's; ``""`` when neither has one, so the core raises its one-line error.
    """
    import numpy as np
    from osgeo import gdal

    label = name or layer.name()
    if layer.providerType() != "gdal":
        raise InputError(
            f"{label}: only file rasters read by GDAL are supported, not {layer.providerType()!r} layers"
        )
    try:
        ds = gdal.Open(layer.source())
    except RuntimeError as exc:  # when GDAL exceptions are enabled
        raise InputError(f"{label}: GDAL cannot open {layer.source()!r} ({exc})") from None
    if ds is None:
        raise InputError(f"{label}: GDAL cannot open {layer.source()!r}")
    try:
        band = ds.GetRasterBand(1)
        data = band.ReadAsArray()
        if data is None:
            raise InputError(f"{label}: band 1 of {layer.source()!r} cannot be read")
        arr = np.asarray(data, dtype=float)
        nodata = band.GetNoDataValue()
        if nodata is not None and math.isfinite(nodata):
            arr[arr == nodata] = np.nan
        scale, offset = band.GetScale(), band.GetOffset()
        if scale not in (None, 1.0) or offset not in (None, 0.0):
            arr = arr * (1.0 if scale is None else scale) + (0.0 if offset is None else offset)
        gt = ds.GetGeoTransform()
        wkt = crs_wkt(layer.crs()) or (ds.GetProjection() or "")
    finally:
        ds = None  # noqa: F841 (closes the dataset)
    return Raster.from_array(arr, gt, wkt, None, name=label)


# ---------------------------------------------------------------------------------------------
# parameters


_XYZ_SPLIT = re.compile(r"[,;\s]+")


def parse_xyz(text: str, what: str) -> tuple[float, float, float] | None:
    """``"X,Y,Z"`` (commas, semicolons or spaces; Z optional, 0) as floats; ``None`` if blank."""
    text = (text or "").strip()
    if not text:
        return None
    parts = [p for p in _XYZ_SPLIT.split(text) if p]
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        vals = []
    if len(vals) not in (2, 3) or not all(math.isfinite(v) for v in vals):
        raise InputError(f"{what}: expected X,Y,Z (numbers, e.g. 800950,2494700,8), got {text!r}")
    return (vals[0], vals[1], vals[2] if len(vals) == 3 else 0.0)


# ---------------------------------------------------------------------------------------------
# sinks


def _native(value):
    """numpy scalars -> Python scalars, NaN -> None."""
    if value is None:
        return None
    if hasattr(value, "item"):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _field_type(values: list):
    kinds = set()
    for v in values:
        v = _native(v)
        if v is None:
            continue
        if isinstance(v, bool) or isinstance(v, int):
            kinds.add(int)
        elif isinstance(v, float):
            kinds.add(float)
        else:
            kinds.add(str)
    if kinds == {int}:
        return FIELD_INT
    if kinds and kinds <= {int, float}:
        return FIELD_DOUBLE
    return FIELD_STRING


def qgs_fields(columns: dict[str, list]) -> QgsFields:
    """QGIS fields for core columns: str -> String, int -> Int, float -> Double."""
    fields = QgsFields()
    for name, values in columns.items():
        fields.append(QgsField(name, _field_type(values)))
    return fields


def sink_columns(columns: dict[str, list], rename: dict[str, str] | None = None) -> dict[str, list]:
    """Columns safe for any sink format, renamed by ``rename``.

    GeoPackage (the default Processing output) reserves ``fid`` for its integer primary key:
    a non-integer ``fid`` column fails with "Wrong field type for fid", so one left after
    ``rename`` becomes ``src_fid``.
    """
    out: dict[str, list] = {}
    for name, values in columns.items():
        new = (rename or {}).get(name, name)
        if new.lower() == "fid" and _field_type(values) != FIELD_INT:
            new = "src_fid"
        out[new] = values
    return out


def polygonal(geom):
    """The polygonal part of a shapely geometry as a (Multi)Polygon; ``None`` if it has none.

    Repaired geometries (``make_valid``) can be GeometryCollections with stray lines or points,
    which a polygon sink refuses.
    """
    import shapely

    if geom is None or geom.is_empty:
        return None
    if isinstance(geom, (shapely.Polygon, shapely.MultiPolygon)):
        return geom
    polys = [
        p
        for part in shapely.get_parts(geom)
        for p in shapely.get_parts(part)
        if isinstance(p, shapely.Polygon) and not p.is_empty
    ]
    if not polys:
        return None
    return polys[0] if len(polys) == 1 else shapely.MultiPolygon(polys)


def _qgs_geometry(geom, geometry_type) -> QgsGeometry | None:
    """A shapely geometry as the QGIS geometry of a sink of ``geometry_type``; ``None`` if none."""
    import shapely

    if geometry_type == WKB_POINTZ:
        if geom is None or geom.is_empty:
            return None
        x, y, *z = geom.coords[0]
        return QgsGeometry(QgsPoint(float(x), float(y), float(z[0]) if z else 0.0))
    if geometry_type == WKB_LINESTRINGZ:
        if geom is None or geom.is_empty or not isinstance(geom, shapely.LineString):
            return None
        g = QgsGeometry()
        g.fromWkb(shapely.to_wkb(shapely.force_3d(geom)))
        return g
    geom = polygonal(geom)
    if geom is None:
        return None
    g = QgsGeometry()
    g.fromWkb(shapely.to_wkb(geom))
    g.convertToMultiType()
    return g


def write_layer(
    alg: QgsProcessingAlgorithm,
    parameters: dict,
    param: str,
    context: QgsProcessingContext,
    layer,
    rename: dict[str, str] | None = None,
    geometry_type=WKB_MULTIPOLYGON,
    optional: bool = False,
) -> str | None:
    """Write a core ``Layer`` (shapely geometries, or a point layer's ``(n, 3)`` coordinates; columns;
    CRS WKT) to the sink ``param``.

    Columns are renamed by ``rename`` (see :func:`sink_columns`).  Returns the sink's
    destination id.  ``geometry_type`` is :data:`~.compat.WKB_MULTIPOLYGON` (polygonal parts
    only), :data:`~.compat.WKB_POINTZ` (absolute heights; a 2D point gets z = 0) or
    :data:`~.compat.WKB_LINESTRINGZ` (line strings, z = 0 when 2D); features
    without such a geometry are written without one.  An ``optional`` sink the user skipped
    is not written and gives ``None``.
    """
    columns = sink_columns(layer.columns, rename)
    fields = qgs_fields(columns)
    crs = qgs_crs(layer.crs_wkt)
    sink, dest_id = alg.parameterAsSink(parameters, param, context, fields, geometry_type, crs)
    if sink is None:
        if optional:
            return None
        raise QgsProcessingException(alg.invalidSinkError(parameters, param))
    names = list(columns)
    geometries = layer.geometries
    if getattr(geometries, "ndim", 1) == 2 and geometries.dtype != object:
        import shapely

        # a point layer given as its (n, 3) coordinates, the core's fast form (core.io.write_layers)
        geometries = shapely.points(geometries)
    for i, geom in enumerate(geometries):
        feat = QgsFeature(fields)
        g = _qgs_geometry(geom, geometry_type)
        if g is not None:
            feat.setGeometry(g)
        feat.setAttributes([_native(columns[n][i]) for n in names])
        if not sink.addFeature(feat, FAST_INSERT):
            err = sink.lastError() if hasattr(sink, "lastError") else ""
            raise QgsProcessingException(
                f"{param}: cannot write feature {i + 1} of {len(geometries)}"
                + (f" ({one_line(err)})" if err else "")
            )
    # Flush now: file sinks are closed when the last reference goes away.
    del sink
    return dest_id


def write_json(path: str, data: dict, param: str) -> str:
    """Write ``data`` as JSON to ``path`` (its folder created); returns ``path``.

    A file that cannot be written is a one-line ``QgsProcessingException`` naming ``param``.
    """
    try:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=2, allow_nan=False)
            f.write("\n")
    except OSError as exc:
        raise QgsProcessingException(
            f"{param} {path!r} cannot be written ({exc.strerror or exc})"
        ) from None
    return path


# ---------------------------------------------------------------------------------------------
# progress and errors


def progress_for(feedback) -> Progress:
    """A core :class:`Progress` bound to a Processing feedback (0..100, cancel)."""
    return Progress(feedback.setProgress, feedback.isCanceled)


def one_line(message: str) -> str:
    """A message on one line (core messages already are; this is the guarantee)."""
    parts = [p.strip() for p in str(message).splitlines() if p.strip()]
    return "; ".join(parts) if parts else "unknown error"


#: the ``ovp`` command-line flags that core messages name -> the Processing parameters that
#: set the same thing (flags without a parameter, such as ``--ground-elevation``, stay as
#: they are)
CLI_FLAG_PARAMETERS: dict[str, str] = {
    # site inputs
    "--footprints": "INPUT",
    "--height-field": "HEIGHT_FIELD",
    "--default-height": "DEFAULT_HEIGHT",
    "--storey-height": "STOREY_HEIGHT",
    "--dsm": "DSM",
    "--dtm": "DTM",
    "--tiers": "TIERS",
    "--mesh": "MESH",
    "--mesh-crs": "MESH_CRS",
    "--mesh-origin": "MESH_ORIGIN",
    "--mesh-metadata": "MESH_METADATA",
    "--cityjson": "CITYJSON",
    "--cityjson-crs": "CITYJSON_CRS",
    "--lod": "LOD",
    "--cityjson-as": "CITYJSON_AS",
    "--margin": "MARGIN",
    "--min-agl": "MIN_AGL",
    "--flight-area": "FLIGHT_AREA",
    "--extent-buffer": "EXTENT_BUFFER",
    # camera
    "--camera": "CAMERA",
    "--focal-mm": "FOCAL_MM",
    "--sensor-mm": "SENSOR_W_MM/SENSOR_H_MM",
    "--image-px": "IMAGE_W_PX/IMAGE_H_PX",
    # view planning
    "--gsd": "GSD",
    "--distance": "DISTANCE",
    "--overlap": "OVERLAP",
    "--th": "TH",
    "--dmax": "DMAX",
    "--seed": "SEED",
    "--view-spacing": "VIEW_SPACING",
    "--constraint-spacing": "CONSTRAINT_SPACING",
    "--evaluation-spacing": "EVALUATION_SPACING",
    "--ground-margin": "GROUND_MARGIN",
    "--max-agl": "MAX_AGL",
    "--memory-budget": "MEMORY_BUDGET",
    "--workers": "WORKERS",
    "--no-substitution": "SUBSTITUTION=false",
    "--optimize-rounds": "OPTIMIZE_ROUNDS",
    # zones and flights
    "--drones": "DRONES",
    "--drone": "DRONE",
    "--zones": "ZONES",
    "--takeoff": "TAKEOFF",
    "--endurance-min": "ENDURANCE_MIN",
    "--reserve-min": "RESERVE_MIN",
    "--speed": "SPEED",
    "--photo-interval": "PHOTO_INTERVAL",
    "--shot-time": "SHOT_TIME",
    "--subzone-area": "SUBZONE_AREA",
    # missions
    "--formats": "FORMATS",
    "--firmware": "FIRMWARE",
    "--height-ref": "HEIGHT_REF",
    "--vertical-datum": "VERTICAL_DATUM",
    "--geoid": "GEOID",
    # evaluation and comparison
    "--mission": "MISSION",
    "--views": "POSES",
    "--home-tolerance": "HOME_TOLERANCE",
    "--plans": "PLANS",
    "--names": "NAMES",
}

#: value placeholders the CLI's messages put after a flag ("--dsm PATH", "--mesh-origin X,Y,Z")
_METAVARS = (
    "NAME", "PATH", "CRS", "XML", "X,Y,Z", "M", "GB", "F", "N", "T", "W,H", "MIN,MAX", "PATH|LON,LAT",
    "M/S", "M2", "S", "MIN", "LIST", "L", "FILE|DIR", "DIR", "GPKG", "A,B,...",
)
_FLAG = re.compile(
    r"(?<![\w-])(--[a-z][a-z0-9-]*)"
    r"(?: (" + "|".join(re.escape(m) for m in sorted(_METAVARS, key=len, reverse=True)) + r"))?"
    r"(?![\w-])"
)


def parameter_names(message: str) -> str:
    """``message`` with the CLI flags it names replaced by the Processing parameter names.

    ``"give --height-field NAME or --dsm PATH"`` -> ``"give HEIGHT_FIELD or DSM"``;
    ``"--gsd/--distance"`` -> ``"GSD/DISTANCE"``.  Unknown flags are left as they are.
    """

    def swap(m: re.Match) -> str:
        name = CLI_FLAG_PARAMETERS.get(m.group(1))
        return m.group(0) if name is None else name

    return _FLAG.sub(swap, message)


def processing_error(exc: BaseException) -> QgsProcessingException:
    """The ``QgsProcessingException`` the user sees for a core or import error (one line).

    Core messages name the CLI's flags; they are given the parameter names instead
    (:func:`parameter_names`).
    """
    if isinstance(exc, ImportError):
        missing = getattr(exc, "name", None) or str(exc)
        return QgsProcessingException(
            f"the Python package {missing!r} is missing in QGIS's Python; install it "
            f"(see the plugin's About text) and restart QGIS"
        )
    if isinstance(exc, OvpError):
        return QgsProcessingException(parameter_names(one_line(str(exc))))
    return QgsProcessingException(one_line(f"{type(exc).__name__}: {exc}"))
