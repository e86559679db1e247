"""CityJSON (1.0, 1.1, 2.0) as a rough-model source: the buildings of a 3D city model.

What is read
    Every ``Building`` city object is one building of the model, with its id.  Its geometry is
    its own or that of its ``BuildingPart`` children (and ``BuildingInstallation`` children,
    chimneys and dormers, which are obstacles too); other city objects (terrain, roads,
    vegetation) are left out and counted in a note.  ``MultiSurface``, ``CompositeSurface``,
    ``Solid``, ``MultiSolid`` and ``CompositeSolid`` geometries are read alike (the exterior
    shell of each solid); geometry templates are not.  Vertices go through ``transform``
    (scale, then translate) when the file has one.

CRS
    ``metadata.referenceSystem`` (``https://www.opengis.net/def/crs/EPSG/0/7415``,
    ``urn:ogc:def:crs:EPSG::7415`` or ``EPSG:7415``), or the ``crs`` argument
    (``--cityjson-crs``), which wins over the file's.  The frame is the CRS's horizontal part
    (:func:`~.geo.choose_frame`); heights stay in its vertical datum (e.g. NAP height of
    EPSG:7415 = RD New + NAP), which a note names.

LoD rule (per building)
    Each object takes its highest LoD at or below ``lod`` (all LoDs when ``lod`` is None).
    LoDs are compared as numbers ("1.2" < "1.3" < "2" < "2.2").  A building whose parts have a
    geometry at least as detailed as its own is represented by its parts, otherwise by its own
    geometry.  A building without any geometry at or below ``lod`` is skipped and reported.

Ground
    The lowest vertex of each building, or with a DTM the median DTM cell under its footprint.
    Between buildings the ground grid interpolates the buildings' grounds linearly (the nearest
    building's beyond them), or is the DTM.

Two models (``as_``)
    * ``"mesh"`` (the default): the file's surfaces, triangulated, as they are (ground surfaces
      left out, the ground grid's mesh added), with the building of each face from the city
      object it came from, and the highest surface per cell (``top``) for the safe zone and
      the obstacle model.  Exact, and the right model for views on LoD2 roofs.
    * ``"boxes"``: one box per part (or per building without parts): its footprint is the plan
      union of the part's surfaces, its top the part's highest vertex (the roof of LoD1.x,
      the ridge of LoD2, so never below the real roof), its bottom the building's ground, or
      the part's own lowest vertex for a part raised 2 m or more above it (a bridge, an
      overhang).
"""

from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass, field

import numpy as np
import shapely
from pyproj import CRS

from .config import SiteOptions, tol
from .errors import InputError
from .geo import LocalFrame, choose_frame, horizontal_crs, parse_crs
from .grid import Grid, rasterize_triangles_max
from .progress import as_progress
from .roughmodel import (
    GROUND,
    Building,
    FeatureReport,
    RoughModel,
    Tier,
    _assemble,
    _check_overlap,
    _ground_mesh,
    _polygonal,
    _raster_cell_m,
    _resample,
    ground_boxes,
)
from .sources import Raster

__all__ = [
    "VERSIONS",
    "MODEL_KINDS",
    "DEFAULT_KIND",
    "CityJSON",
    "read_cityjson",
    "reference_system",
    "lod_number",
    "triangulate_surfaces",
    "from_cityjson",
]

#: the CityJSON versions read (``version`` "X.Y", or "X.Y.Z" of the same X.Y)
VERSIONS = ("1.0", "1.1", "2.0")
#: what ``--cityjson-as`` may ask for, and its default
MODEL_KINDS = ("mesh", "boxes")
DEFAULT_KIND = "mesh"
#: children that belong to their building's model
PART_TYPES = ("BuildingPart", "BuildingInstallation")
#: nesting depth of the surfaces in ``boundaries``: surfaces, shells, solids
_DEPTH = {"MultiSurface": 0, "CompositeSurface": 0, "Solid": 1, "MultiSolid": 2, "CompositeSolid": 2}
#: a part whose lowest vertex is this much (m) above its building's ground keeps its own bottom
RAISED_PART = 2.0
#: faces facing down within this (m) of their part's lowest vertex are its floor: not in the mesh
_FLOOR_TOL = 0.05


@dataclass
class CityJSON:
    """A parsed CityJSON file.

    Attributes
    ----------
    name : str
        the path, for messages
    version : str
    vertices : (n, 3) float
        real-world coordinates (``transform`` applied)
    objects : dict
        the ``CityObjects``
    crs : pyproj.CRS or None
        from ``metadata.referenceSystem``
    """

    name: str
    version: str
    vertices: np.ndarray
    objects: dict
    crs: CRS | None = None
    notes: list[str] = field(default_factory=list)


def _label(path: str) -> str:
    return f"CityJSON {os.path.basename(path)!r}"


def reference_system(value, what: str) -> CRS:
    """The CRS of a ``referenceSystem`` value: an OGC URL or URN, ``EPSG:n``, or anything
    :func:`~.geo.parse_crs` takes."""
    text = str(value).strip()
    # OGC's URL and URN forms name the authority and code last; PROJ reads them too, but not
    # every PROJ a QGIS ships does, so they become "AUTH:code" here.
    m = re.search(r"/def/crs/([A-Za-z]+)/[^/]*/([\w.]+)/?$", text) or re.search(
        r"^urn:ogc:def:crs:([A-Za-z]+):[^:]*:([\w.]+)$", text, re.IGNORECASE
    )
    if m:
        text = f"{m.group(1).upper()}:{m.group(2)}"
    return parse_crs(text, what)


def lod_number(lod) -> float:
    """A CityJSON ``lod`` ("1.2", "2", 2, 1.3) as a number; NaN when it is none."""
    if isinstance(lod, bool):
        return math.nan
    if isinstance(lod, (int, float)):
        return float(lod)
    m = re.search(r"\d+(?:\.\d+)?", str(lod or ""))
    return float(m.group(0)) if m else math.nan


def _lod_text(lod) -> str:
    v = lod_number(lod)
    return f"{v:g}" if np.isfinite(v) else str(lod)


def read_cityjson(path: str) -> CityJSON:
    """Read and check a CityJSON file (type, version, vertices, transform, CRS).

    Raises :class:`InputError` (one line naming the file) for a missing or unreadable file,
    malformed JSON, another type (e.g. a ``CityJSONFeature`` line) or an unknown version.
    """
    label = _label(path)
    if not os.path.isfile(path):
        raise InputError(f"{label} does not exist; give the path of a .json or .city.json file (--cityjson)")
    try:
        with open(path, encoding="utf-8-sig") as f:
            doc = json.load(f)
    except json.JSONDecodeError as exc:
        raise InputError(
            f"{label} is not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg}); give a CityJSON file"
        ) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{label} cannot be read ({exc}); give a CityJSON file") from None
    if not isinstance(doc, dict) or doc.get("type") != "CityJSON":
        kind = doc.get("type") if isinstance(doc, dict) else type(doc).__name__
        raise InputError(f"{label} is not a CityJSON file (type {kind!r}, not 'CityJSON'); give a CityJSON file")
    version = str(doc.get("version", ""))
    if ".".join(version.split(".")[:2]) not in VERSIONS:
        raise InputError(
            f"{label}: CityJSON version {version!r} is not supported; give CityJSON "
            f"{', '.join(VERSIONS[:-1])} or {VERSIONS[-1]} (cjio's upgrade converts older files)"
        )
    objects = doc.get("CityObjects")
    if not isinstance(objects, dict):
        raise InputError(f"{label} has no CityObjects; give a CityJSON file with buildings")
    try:
        vertices = np.asarray(doc.get("vertices", []), dtype=float).reshape(-1, 3)
        tr = doc.get("transform")
        if tr is not None:
            vertices = vertices * np.asarray(tr["scale"], dtype=float) + np.asarray(tr["translate"], dtype=float)
    except (ValueError, TypeError, KeyError) as exc:
        raise InputError(f"{label}: malformed vertices or transform ({exc}); fix the file") from None
    crs = None
    meta = doc.get("metadata") or {}
    rs = meta.get("referenceSystem") if isinstance(meta, dict) else None
    if rs:
        crs = reference_system(rs, f"{label} metadata.referenceSystem")
    return CityJSON(path, version, vertices, objects, crs)


# ---------------------------------------------------------------------------------------------
# geometry


def _exterior_surfaces(geom: dict):
    """``(surface, semantic type or None, shell number)`` of a geometry's exterior shells."""
    depth = _DEPTH[geom["type"]]
    b = geom.get("boundaries") or []
    sem = geom.get("semantics") or {}
    types = [s.get("type") if isinstance(s, dict) else None for s in sem.get("surfaces") or []]
    values = sem.get("values")
    if depth == 0:
        shells = [(b, values)]
    elif depth == 1:
        # only the exterior shell: the interior ones are cavities, not what a drone meets
        shells = [(b[0], values[0] if values else None)] if b else []
    else:
        shells = [(s[0], values[k][0] if values and values[k] else None) for k, s in enumerate(b) if s]
    for n, (surfaces, vals) in enumerate(shells):
        for k, surface in enumerate(surfaces):
            v = vals[k] if isinstance(vals, list) and k < len(vals) else None
            t = types[v] if isinstance(v, int) and 0 <= v < len(types) else None
            yield surface, t, n


def _clean_ring(ring) -> np.ndarray:
    """A ring's vertex indices without a closing repeat or consecutive duplicates."""
    r = np.asarray(ring, dtype=np.int64).ravel()
    if len(r) > 1:
        r = r[r != np.roll(r, 1)]
    return r


def _plane_basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit ``u, w : (m, 3)`` with ``u x w = normal``: plan coordinates in each surface's plane."""
    a = np.where(np.abs(normal[:, [0]]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    u = np.cross(normal, a)
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return u, np.cross(normal, u)


def _newell(P: np.ndarray) -> np.ndarray:
    """Unnormalised Newell normals ``(m, 3)`` of rings ``P : (m, n, 3)`` (twice the vector area)."""
    Q = P - P.mean(axis=1, keepdims=True)
    return np.cross(Q, np.roll(Q, -1, axis=1)).sum(axis=1)


def triangulate_surfaces(vertices: np.ndarray, surfaces: list) -> tuple[np.ndarray, np.ndarray]:
    """Triangles of planar 3D polygons with holes, wound like their exterior rings.

    Parameters
    ----------
    vertices : (n, 3) float
    surfaces : list of list of (k,) int
        per surface its rings (exterior first, then holes) as vertex indices

    Returns
    -------
    triangles : (t, 3) int
        vertex indices; each triangle's normal points like its surface's (Newell) normal,
        which CityJSON orients outward
    surface : (t,) int
        the surface of each triangle

    Convex rings without holes (most of a city model's walls and roofs) are fanned, all rings
    of one length at once; the others go through earcut, one surface at a time.  Degenerate
    rings and triangles are dropped.
    """
    import mapbox_earcut

    V = np.asarray(vertices, dtype=float)
    by_len: dict[int, list] = {}
    complex_: list = []
    for s, rings in enumerate(surfaces):
        clean = [_clean_ring(r) for r in rings]
        if not clean or len(clean[0]) < 3:
            continue
        holes = [r for r in clean[1:] if len(r) >= 3]
        if holes:
            complex_.append((s, [clean[0], *holes]))
        else:
            by_len.setdefault(len(clean[0]), []).append((s, clean[0]))
    tris, owner = [], []
    # each surface's normal from its exterior ring (the triangles' own may point either way)
    ring_n = np.zeros((len(surfaces), 3))
    for n, items in by_len.items():
        sid = np.array([s for s, _ in items], dtype=np.int64)
        R = np.vstack([r for _, r in items])
        P = V[R]
        N = _newell(P)
        norm = np.linalg.norm(N, axis=1)
        ok = norm > 1e-12
        sid, R, P, N = sid[ok], R[ok], P[ok], N[ok] / norm[ok, None]
        ring_n[sid] = N
        if n == 3:
            tris.append(R)
            owner.append(sid)
            continue
        u, w = _plane_basis(N)
        Q = P - P.mean(axis=1, keepdims=True)
        xy = np.stack([np.einsum("mnk,mk->mn", Q, u), np.einsum("mnk,mk->mn", Q, w)], axis=-1)
        e = np.roll(xy, -1, axis=1) - xy
        turn = e[:, :, 0] * np.roll(e, -1, axis=1)[:, :, 1] - e[:, :, 1] * np.roll(e, -1, axis=1)[:, :, 0]
        scale = np.einsum("mnk,mnk->mn", e, e).max(axis=1)
        # counter-clockwise about the normal by construction: convex when no turn is clockwise
        convex = (turn >= -1e-9 * scale[:, None]).all(axis=1)
        if convex.any():
            k = np.arange(1, n - 1)
            Rc = R[convex]
            fan = np.stack([np.repeat(Rc[:, :1], n - 2, axis=1), Rc[:, k], Rc[:, k + 1]], axis=-1)
            tris.append(fan.reshape(-1, 3))
            owner.append(np.repeat(sid[convex], n - 2))
        for j in np.nonzero(~convex)[0]:
            complex_.append((int(sid[j]), [R[j]]))
    for s, rings in complex_:
        idx = np.concatenate(rings)
        P = V[idx]
        N = _newell(V[rings[0]][None])[0]
        nn = np.linalg.norm(N)
        if nn <= 1e-12:
            continue
        ring_n[s] = N
        u, w = _plane_basis((N / nn)[None])
        Q = P - P.mean(axis=0)
        xy = np.column_stack([Q @ u[0], Q @ w[0]])
        ends = np.cumsum([len(r) for r in rings]).astype(np.uint32)
        t = np.asarray(mapbox_earcut.triangulate_float64(xy, ends), dtype=np.int64).reshape(-1, 3)
        if len(t):
            tris.append(idx[t])
            owner.append(np.full(len(t), s, dtype=np.int64))
    if not tris:
        return np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    T = np.vstack(tris).astype(np.int64)
    S = np.concatenate(owner)
    # Wind every triangle like its surface: earcut's winding is its own, and a fan of a ring
    # with collinear points leaves slivers that are dropped here.
    tri = V[T]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area2 = np.linalg.norm(cross, axis=1)
    keep = area2 > 1e-10
    T, S, cross = T[keep], S[keep], cross[keep]
    flip = np.einsum("ij,ij->i", cross, ring_n[S]) < 0
    T[flip] = T[flip][:, [0, 2, 1]]
    return T, S


# ---------------------------------------------------------------------------------------------
# buildings


@dataclass
class _Member:
    """One object's chosen geometry: surfaces (rings of vertex indices) and their types."""

    oid: str
    lod: str
    surfaces: list
    semantic: list
    shell: list


def _geometries(obj: dict, lod: float | None, oid: str, report: FeatureReport) -> list[tuple[float, dict]]:
    out = []
    for g in obj.get("geometry") or []:
        if not isinstance(g, dict):
            continue
        if g.get("type") == "GeometryInstance":
            report.add("geometry template not read", oid)
            continue
        if g.get("type") not in _DEPTH:
            continue
        v = lod_number(g.get("lod"))
        if not np.isfinite(v):
            report.add("geometry without a LoD not read", oid)
            continue
        if lod is None or v <= lod + 1e-9:
            out.append((v, g))
    return out


def _best(geoms: list[tuple[float, dict]]):
    if not geoms:
        return None
    top = max(v for v, _ in geoms)
    return top, [g for v, g in geoms if v == top][0]


def _member(oid: str, geom: dict, label: str) -> _Member:
    surfaces, semantic, shell = [], [], []
    try:
        for surface, t, n in _exterior_surfaces(geom):
            surfaces.append(surface)
            semantic.append(t)
            shell.append(n)
    except (TypeError, IndexError, KeyError) as exc:
        raise InputError(f"{label}: malformed boundaries of {oid!r} ({type(exc).__name__}: {exc}); fix the file") from None
    return _Member(oid, _lod_text(geom.get("lod")), surfaces, semantic, shell)


def _children(objects: dict) -> dict[str, list[str]]:
    """Children of every object, from ``children`` and from the children's ``parents``."""
    kids: dict[str, list[str]] = {}
    for oid, obj in objects.items():
        for c in obj.get("children") or []:
            kids.setdefault(oid, []).append(c)
        for p in obj.get("parents") or []:
            kids.setdefault(p, []).append(oid)
    return {k: list(dict.fromkeys(v)) for k, v in kids.items()}


def _parts(oid: str, objects: dict, kids: dict, seen: set) -> list[str]:
    out = []
    for c in kids.get(oid, []):
        if c in seen or c not in objects:
            continue
        seen.add(c)
        if objects[c].get("type") in PART_TYPES:
            out.append(c)
            out.extend(_parts(c, objects, kids, seen))
    return out


def _select(city: CityJSON, lod: float | None, report: FeatureReport) -> list[tuple[str, list[_Member]]]:
    """The buildings and the geometry each is represented by (the module's LoD rule)."""
    label = _label(city.name)
    objects = city.objects
    kids = _children(objects)
    out = []
    for oid, obj in objects.items():
        if not isinstance(obj, dict) or obj.get("type") != "Building":
            continue
        own = _best(_geometries(obj, lod, oid, report))
        parts, installs = [], []
        for pid in _parts(oid, objects, kids, {oid}):
            best = _best(_geometries(objects[pid], lod, pid, report))
            if best is not None:
                (parts if objects[pid].get("type") == "BuildingPart" else installs).append((pid, best))
        part_lod = max((b[0] for _, b in parts), default=None)
        if part_lod is not None and (own is None or part_lod >= own[0]):
            members = [_member(pid, g, label) for pid, (_, g) in parts]
        elif own is not None:
            members = [_member(oid, own[1], label)]
        else:
            members = []
        members += [_member(pid, g, label) for pid, (_, g) in installs]
        if not members:
            report.add("skipped: no geometry" + (f" at LoD <= {lod:g}" if lod is not None else ""), oid)
            continue
        out.append((oid, members))
    return out


def _other_objects(objects: dict) -> dict[str, int]:
    skip = {"Building", *PART_TYPES}
    counts: dict[str, int] = {}
    for obj in objects.values():
        t = obj.get("type") if isinstance(obj, dict) else None
        if t not in skip:
            counts[str(t)] = counts.get(str(t), 0) + 1
    return counts


def _available_lods(objects: dict) -> list[str]:
    vals = {
        lod_number(g.get("lod"))
        for o in objects.values()
        if isinstance(o, dict) and o.get("type") in ("Building", *PART_TYPES)
        for g in o.get("geometry") or []
        if isinstance(g, dict) and g.get("type") in _DEPTH
    }
    return [f"{v:g}" for v in sorted(v for v in vals if np.isfinite(v))]


def _ground_grid(points: np.ndarray, values: np.ndarray, bounds, cell: float) -> Grid:
    """Ground between buildings: linear between their grounds at ``points : (n, 2)``, the
    nearest one's beyond them; flat when they agree within 5 cm."""
    from scipy.interpolate import griddata

    if len(values) < 3 or np.ptp(values) < 0.05:
        return Grid.constant(float(np.median(values)), bounds)
    g = Grid.empty(bounds, cell)
    xc, yc = g.centers()
    X, Y = np.meshgrid(xc, yc)
    try:
        z = griddata(points, values, (X, Y), method="linear")
    except Exception:  # noqa: BLE001 (Qhull: all points collinear)
        z = np.full(X.shape, np.nan)
    out = ~np.isfinite(z)
    if out.any():
        z[out] = griddata(points, values, (X[out], Y[out]), method="nearest")
    return Grid(z, g.x0, g.y0, g.cell)


def from_cityjson(
    path: str,
    crs=None,
    lod: float | None = None,
    as_: str | None = None,
    dtm: Raster | None = None,
    options: SiteOptions | None = None,
    progress=None,
    pad: float | None = None,
) -> RoughModel:
    """A rough model (kind ``"mesh"`` or ``"boxes"``) from the buildings of a CityJSON file.

    Parameters
    ----------
    path : str
    crs : str or pyproj.CRS, optional
        CRS of the vertices; wins over ``metadata.referenceSystem`` (one of the two is needed)
    lod : float, optional
        highest LoD to use (default: the highest each building has)
    as_ : {"mesh", "boxes"}, optional
        the model (default :data:`DEFAULT_KIND`)
    dtm : Raster, optional
        the ground (default: the lowest vertex of each building)
    options : SiteOptions
    pad : float, optional
        ground kept beyond the buildings (m; default ``options.ground_pad``): the model's
        extent and, for a mesh, the area its obstacle model covers
    """
    opts = options or SiteOptions()
    prog = as_progress(progress)
    kind = as_ or DEFAULT_KIND
    if kind not in MODEL_KINDS:
        raise InputError(f"--cityjson-as must be {' or '.join(MODEL_KINDS)}, got {kind!r}")
    if lod is not None and not (np.isfinite(lod) and lod >= 0):
        raise InputError(f"--lod must be a number >= 0 (e.g. 1.2 or 2.2), got {lod!r}")
    city = read_cityjson(path)
    label = _label(path)
    report = FeatureReport()
    if crs is not None and str(crs).strip():
        given = reference_system(crs, "--cityjson-crs")
        if city.crs is not None and given != city.crs:
            report.notes.append(f"{label}: --cityjson-crs {given.name} replaces the file's {city.crs.name}")
        src_crs = given
    elif city.crs is not None:
        src_crs = city.crs
    else:
        raise InputError(f"{label} has no CRS (metadata.referenceSystem); give --cityjson-crs CRS (e.g. EPSG:7415)")
    prog(0.05)

    selected = _select(city, lod, report)
    if not selected:
        lods = _available_lods(city.objects)
        if lod is not None and lods:
            raise InputError(
                f"{label} has no building geometry at LoD <= {lod:g} (it has LoD {', '.join(lods)}); "
                f"give --lod {lods[0]} or more"
            )
        others = _other_objects(city.objects)
        found = ", ".join(f"{n} {t}" for t, n in others.items()) or "no city objects"
        raise InputError(f"{label} has no Building with a geometry (found {found}); give a file with buildings")
    others = _other_objects(city.objects)
    if others:
        report.notes.append(
            f"{label}: left out {sum(others.values())} city objects that are not buildings "
            f"({', '.join(f'{n} {t}' for t, n in sorted(others.items()))})"
        )

    # ---- every surface of every chosen geometry, triangulated at once
    surfaces, member_of, semantic, shell_of = [], [], [], []
    members: list[_Member] = []
    member_building: list[int] = []
    n_shell = 0
    for bi, (_, ms) in enumerate(selected):
        for m in ms:
            mi = len(members)
            members.append(m)
            member_building.append(bi)
            surfaces += m.surfaces
            member_of += [mi] * len(m.surfaces)
            semantic += m.semantic
            shell_of += [n_shell + s for s in m.shell]
            n_shell += (max(m.shell) + 1) if m.shell else 0
    V_all = city.vertices
    try:
        T, S = triangulate_surfaces(V_all, surfaces)
    except IndexError:
        raise InputError(f"{label}: a surface names a vertex that the file does not have; fix the file") from None
    prog(0.3)
    member_of = np.asarray(member_of, dtype=np.int64)
    shell_of = np.asarray(shell_of, dtype=np.int64)
    tri_member = member_of[S]
    tri_building = np.asarray(member_building, dtype=np.int64)[tri_member]
    has = np.bincount(tri_building, minlength=len(selected)) > 0
    for bi in np.nonzero(~has)[0]:
        report.add("skipped: no usable surface", selected[bi][0])

    # ---- the local frame: the CRS's horizontal part, origin at the median ground
    used = np.unique(T)
    if not len(used):
        raise InputError(f"{label} has no Building with a usable surface; give a file with buildings")
    remap = np.full(len(V_all), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    T = remap[T]
    P = V_all[used]
    frame0 = choose_frame(src_crs, (P[:, 0].min(), P[:, 1].min(), P[:, 0].max(), P[:, 1].max()))
    L = frame0.from_crs(src_crs, P[:, 0], P[:, 1], P[:, 2])

    # Turn any shell wound inward (a common fault): its signed volume, measured from a point
    # on the plane of its lowest vertex so that a shell without a floor is measured right too.
    tri = L[T]
    tri_shell = shell_of[S]
    low = np.full(n_shell, np.inf)
    np.minimum.at(low, tri_shell, tri[:, :, 2].min(axis=1))
    ref = np.zeros((n_shell, 3))
    np.add.at(ref, tri_shell, tri.mean(axis=1))
    ref /= np.maximum(np.bincount(tri_shell, minlength=n_shell), 1)[:, None]
    ref[:, 2] = np.where(np.isfinite(low), low, 0.0)
    q = tri - ref[tri_shell][:, None, :]
    vol = np.zeros(n_shell)
    np.add.at(vol, tri_shell, np.einsum("ij,ij->i", q[:, 0], np.cross(q[:, 1], q[:, 2])))
    inward = vol[tri_shell] < 0
    T[inward] = T[inward][:, [0, 2, 1]]
    tri = L[T]
    prog(0.4)

    # ---- per member: plan footprint, lowest and highest vertex
    n_m = len(members)
    zmin = np.full(n_m, np.inf)
    zmax = np.full(n_m, -np.inf)
    np.minimum.at(zmin, tri_member, tri[:, :, 2].min(axis=1))
    np.maximum.at(zmax, tri_member, tri[:, :, 2].max(axis=1))
    plan = shapely.polygons(tri[:, :, :2])
    flat = shapely.area(plan) > 1e-6
    order = np.argsort(tri_member[flat], kind="stable")
    polys, mem = plan[flat][order], tri_member[flat][order]
    cuts = np.searchsorted(mem, np.arange(n_m + 1))
    footprint = np.full(n_m, None, dtype=object)
    for mi in range(n_m):
        if cuts[mi + 1] > cuts[mi]:
            # millimetre snapping merges the triangles of one roof without slivers between them
            g = _polygonal(shapely.make_valid(shapely.union_all(polys[cuts[mi] : cuts[mi + 1]], grid_size=1e-3)))
            if g is not None:
                parts = [p for p in shapely.get_parts(g) if p.area >= 1e-3]
                footprint[mi] = shapely.union_all(parts) if parts else None

    # ---- grounds (absolute), then the final frame with the median ground as origin height
    n_b = len(selected)
    mb = np.asarray(member_building, dtype=np.int64)
    b_low = np.full(n_b, np.inf)
    np.minimum.at(b_low, mb, zmin)
    b_fp = []
    for bi in range(n_b):
        fps = [footprint[mi] for mi in np.nonzero(mb == bi)[0] if footprint[mi] is not None]
        b_fp.append(shapely.union_all(fps, grid_size=1e-3) if fps else None)
    ok_b = np.array([f is not None and f.area >= tol.area and np.isfinite(b_low[k]) for k, f in enumerate(b_fp)])
    for bi in np.nonzero(~ok_b & has)[0]:
        report.add("skipped: no footprint in plan", selected[bi][0])
    if not ok_b.any():
        raise InputError(f"{label} has no Building with a footprint in plan; give a file with buildings")
    ground_b = b_low.copy()
    if dtm is not None:
        union = shapely.union_all([b_fp[k] for k in np.nonzero(ok_b)[0]])
        _check_overlap(dtm, frame0, union, label, "DTM")
        for bi in np.nonzero(ok_b)[0]:
            src = frame0.geometry_to_crs(dtm.crs, b_fp[bi])
            rr, cc = dtm.footprint_mask(src)
            vals = dtm.data[rr, cc]
            vals = vals[np.isfinite(vals)]
            if not vals.size:
                p = src.representative_point()
                vals = dtm.sample([p.x], [p.y])
            if np.isfinite(vals).any():
                ground_b[bi] = float(np.nanmedian(vals))
    oz = round(float(np.median(ground_b[ok_b])), 1)
    frame = LocalFrame(frame0.crs, (frame0.origin[0], frame0.origin[1], oz))
    L[:, 2] -= oz
    tri = L[T]
    zmin, zmax, b_low, ground_b = zmin - oz, zmax - oz, b_low - oz, ground_b - oz
    prog(0.55)

    # ---- extent and ground grid
    keep_idx = np.nonzero(ok_b)[0]
    bounds = shapely.total_bounds(np.array([b_fp[k] for k in keep_idx], dtype=object))
    p = float(opts.ground_pad if pad is None else pad)
    extent = shapely.box(bounds[0] - p, bounds[1] - p, bounds[2] + p, bounds[3] + p)
    if dtm is not None:
        cell = max(_raster_cell_m(dtm, frame), opts.grid_cell)
        ground = _resample(dtm, frame, Grid.empty(extent.bounds, cell))
        ground = ground.filled() if np.isfinite(ground.z).any() else Grid.constant(float(np.median(ground_b[ok_b])), extent.bounds)
    else:
        pts = np.array([shapely.get_coordinates(b_fp[k].representative_point())[0] for k in keep_idx])
        # as coarse as the ground mesh (5 m): a surface through the buildings' grounds has
        # no finer detail, and a city-wide grid of 1 m would cost seconds and gigabytes
        ground = _ground_grid(pts, ground_b[keep_idx], extent.bounds, max(opts.grid_cell, 5.0))

    # ---- buildings and their boxes
    buildings: list[Building] = []
    new_index = np.full(n_b, GROUND, dtype=np.int64)
    for bi in keep_idx:
        oid, ms = selected[bi]
        g = float(ground_b[bi])
        tiers = []
        lods = []
        for mi in np.nonzero(mb == bi)[0]:
            if footprint[mi] is None:
                continue
            bottom = float(zmin[mi]) if zmin[mi] > g + RAISED_PART else g
            tiers.append(Tier(footprint[mi], bottom, float(zmax[mi])))
            lods.append(members[mi].lod)
        top = max(t.z_top for t in tiers)
        lod_used = max(lods, key=lod_number)
        new_index[bi] = len(buildings)
        buildings.append(Building(str(oid), b_fp[bi], g, top - g, tiers, f"cityjson:LoD{lod_used}"))
    prog(0.7)

    vd = None
    if src_crs.is_compound:
        vd = next((s.name for s in src_crs.sub_crs_list if s.is_vertical), None)
        if vd:
            report.notes.append(f"{label}: heights in {vd} (the vertical part of {src_crs.name})")
    sources = {
        "cityjson": path,
        "version": city.version,
        "lod": "highest" if lod is None else f"{lod:g}",
        "lods_used": sorted({b.source.split("LoD")[-1] for b in buildings}, key=lod_number),
        "as": kind,
        "crs": src_crs.name,
        "crs_from": "--cityjson-crs" if crs is not None and str(crs).strip() else "metadata.referenceSystem",
        "horizontal_crs": horizontal_crs(src_crs).name,
        "vertical_datum": vd,
        "dtm": dtm.name if dtm is not None else None,
    }

    if kind == "boxes":
        # as for footprints, boxes on the ground reach down to the lowest ground under them
        ground_boxes(buildings, ground)
        V, F, ids = _assemble(buildings, ground, extent)
        prog(1.0)
        return RoughModel(frame, "boxes", V, F, ids, buildings, ground, extent, None, report, sources)

    # ---- the mesh: the surfaces as they are, less the floors, plus the ground
    fb = new_index[tri_building]
    tri_sem = np.asarray(semantic, dtype=object)[S]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    nz = cross[:, 2] / np.maximum(np.linalg.norm(cross, axis=1), 1e-30)
    floor = (tri_sem == "GroundSurface") | (
        (nz < -0.99) & (tri[:, :, 2].max(axis=1) <= zmin[tri_member] + _FLOOR_TOL)
    )
    keep = (fb != GROUND) & ~floor
    gv, gf = _ground_mesh(ground, extent)
    V = np.vstack([L, gv])
    F = np.vstack([T[keep], gf + len(L)]).astype(np.int64)
    ids = np.concatenate([fb[keep], np.full(len(gf), GROUND, dtype=np.int64)])
    # drop the vertices only skipped buildings used
    used = np.unique(F)
    remap = np.full(len(V), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    V, F = V[used], remap[F]
    prog(0.8)
    # The highest surface per cell: the ground grid, raised by the buildings' faces (the
    # ground mesh follows the ground grid, and rasterising it would take most of the time).
    top = Grid.empty(extent.bounds, opts.grid_cell)
    xc, yc = top.centers()
    X, Y = np.meshgrid(xc, yc)
    top.z[:] = ground.height_at(X.ravel(), Y.ravel()).reshape(X.shape)
    rasterize_triangles_max(V, F[ids != GROUND], top)
    prog(1.0)
    return RoughModel(frame, "mesh", V, F, ids, buildings, ground, extent, top, report, sources)
