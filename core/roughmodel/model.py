"""Rough models (paper section 3.1): one result type from four kinds of input.

* footprints with heights -> 2.5D boxes (:func:`from_footprints`)
* footprints + DSM (+ DTM) -> boxes with roofs and ground from the rasters, optionally tiered
  (:func:`from_footprints` with ``dsm=``)
* a DSM alone -> a 2.5D height-field surface (:func:`from_dsm`) whose elevated objects are
  not known to be buildings (source :data:`DSM_OBJECT`: trees count too)
* an ingested mesh (OBJ, PLY, GLB/glTF, STL) -> the mesh (:func:`from_mesh`)

Every result is a :class:`RoughModel`: a triangle mesh in the local frame with a building id
per face (``-1`` for ground), the georeference, the buildings and the ground.

Per-feature rule
    A footprint without a usable geometry (none, not polygonal, or under ``tol.area`` after
    repair) is skipped.  A footprint without a height (missing attribute, or fewer than
    ``min_cells`` valid DSM cells) gets ``default_height`` when one is given and is skipped
    otherwise.  Invalid rings are repaired with ``make_valid``.  Each case is counted in
    :class:`FeatureReport` with the first feature ids.  Problems of a whole input (empty, no
    CRS, no heights at all, rasters that miss the footprints) raise :class:`InputError`.

Pit rule (:func:`pit_mask`)
    Drone DSMs have outlier pits: single cells or small clusters far below their surroundings
    (matching noise, e.g. -15 m).  A DSM cell lower by more than ``pit_depth`` (3 m) than the
    ``pit_percentile``-th percentile (20) of its ``pit_window`` x ``pit_window`` neighbourhood
    (7 x 7 cells) is a pit, and is nodata for the ground and roof estimates from a DSM
    (:func:`estimate_ground`, the ground ring and the roof cells of a footprint; a height
    field's surface keeps its cells).  Nodata and
    cells beyond the raster count as high in the window, so that a pit by a hole or at the
    edge is still found; a pit must also lie ``pit_depth`` below the median of the window's
    valid cells, so that a few valid cells among nodata are not pits.  A low percentile, not
    the median, is what keeps ground by a tall wall, in a narrow street or in a courtyard:
    ground only needs a fifth of its window (10 cells) within ``pit_depth`` of it.  A slope
    never makes a pit (a cell on a plane is its window's median), so sloping ground is kept.
    With the defaults clusters of up to 9 cells (3 x 3) are found.  A street or a ditch
    narrower than 2 cells is nodata too, and so, where the window is one-sided (the raster's
    edge, a nodata hole), are a ground strip along a wall and ground falling towards the edge
    by more than about ``pit_depth / 2`` per cell: both can only raise the ground estimate.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import shapely
from pyproj import CRS
from scipy import ndimage

from .config import SiteOptions, tol
from .errors import InputError
from .geo import LocalFrame, choose_frame, parse_crs
from .grid import Grid, cells_to_polygons, rasterize_triangles_max
from .heights import HEIGHT_FIELDS, LEVEL_FIELDS, attribute_heights
from .progress import Progress, as_progress
from .sources import Footprints, Raster

__all__ = [
    "DSM_OBJECT",
    "Tier",
    "Building",
    "FeatureReport",
    "RoughModel",
    "from_footprints",
    "from_dsm",
    "estimate_ground",
    "pit_mask",
    "from_mesh",
    "read_mesh_metadata",
    "similarity_matrix",
]

GROUND = -1
#: source of the objects of a DSM-only model: elevated areas of the DSM (buildings, trees,
#: cranes alike) that no footprint or mesh says are buildings
DSM_OBJECT = "surface"


@dataclass(frozen=True)
class Tier:
    """A box: plan polygon (local) between two local heights."""

    polygon: object
    z_bottom: float
    z_top: float


@dataclass
class Building:
    """One building (or elevated object) of the rough model.

    ``ground`` and the tiers' heights are local z; ``height`` is top above ground (m).
    ``source`` says where the height came from: ``"dsm"``, ``"dsm-tiers"``,
    ``"attribute:<field>"`` or ``"default"`` for a footprint, ``"mesh"`` for an object of a
    mesh, :data:`DSM_OBJECT` for an elevated object of a DSM alone.
    """

    id: str
    footprint: object
    ground: float
    height: float
    tiers: list[Tier]
    source: str

    @property
    def top(self) -> float:
        return max(t.z_top for t in self.tiers)

    @property
    def is_building(self) -> bool:
        """Whether footprints or a mesh say this is a building (a DSM object may be a tree)."""
        return self.source != DSM_OBJECT


@dataclass
class FeatureReport:
    """Per-feature problems: rule -> feature ids, plus whole-run notes."""

    issues: dict[str, list[str]] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    #: where each building's height came from (``attribute:<field>``, ``dsm``, ``default``, ...)
    sources: dict[str, list[str]] = field(default_factory=dict)

    def add(self, rule: str, fid) -> None:
        self.issues.setdefault(rule, []).append(str(fid))

    def count(self, rule: str) -> int:
        return len(self.issues.get(rule, []))

    def lines(self, first: int = 5) -> list[str]:
        out = []
        for rule, ids in self.issues.items():
            more = f", ... ({len(ids) - first} more)" if len(ids) > first else ""
            out.append(f"{len(ids)} feature(s) {rule}: ids {', '.join(ids[:first])}{more}")
        if len(self.sources) > 1:
            out.append("heights: " + ", ".join(f"{len(v)} from {k}" for k, v in self.sources.items()))
        return out + list(self.notes)

    def to_dict(self, first: int = 20) -> dict:
        return {
            "issues": {k: {"count": len(v), "first_ids": v[:first]} for k, v in self.issues.items()},
            "height_sources": {k: {"count": len(v), "first_ids": v[:first]} for k, v in self.sources.items()},
            "notes": list(self.notes),
        }


@dataclass
class RoughModel:
    """A rough model in the local frame.

    Attributes
    ----------
    frame : LocalFrame
    kind : str
        ``"boxes"``, ``"heightfield"`` or ``"mesh"``
    vertices : (n, 3) float
    faces : (m, 3) int
    face_building : (m,) int
        index into ``buildings``, ``-1`` for ground
    buildings : list of Building
    ground : Grid
        ground heights (local z)
    extent : shapely.Polygon
        the site's plan extent (local)
    top : Grid or None
        highest surface per cell, for height-field safe zones (``None`` for boxes)
    report : FeatureReport
    sources : dict
        what went in (paths or layer names, fields used)
    """

    frame: LocalFrame
    kind: str
    vertices: np.ndarray
    faces: np.ndarray
    face_building: np.ndarray
    buildings: list[Building]
    ground: Grid
    extent: object
    top: Grid | None = None
    report: FeatureReport = field(default_factory=FeatureReport)
    sources: dict = field(default_factory=dict)

    @cached_property
    def mesh(self):
        """The model as a :class:`trimesh.Trimesh` (not merged, face order kept)."""
        import trimesh

        return trimesh.Trimesh(self.vertices, self.faces, process=False)

    def summary(self) -> dict:
        h = np.array([b.height for b in self.buildings]) if self.buildings else np.zeros(0)
        return {
            "kind": self.kind,
            "buildings": len(self.buildings),
            "faces": int(len(self.faces)),
            "vertices": int(len(self.vertices)),
            "height_m": {
                "min": float(h.min()) if h.size else None,
                "median": float(np.median(h)) if h.size else None,
                "max": float(h.max()) if h.size else None,
            },
            "extent_m2": float(self.extent.area),
        }


# ---------------------------------------------------------------------------------------------
# geometry helpers


def _polygonal(geom):
    """The polygonal part of a geometry (after ``make_valid``), or ``None``."""
    if geom is None or geom.is_empty:
        return None
    if isinstance(geom, (shapely.Polygon, shapely.MultiPolygon)):
        return geom
    if isinstance(geom, shapely.GeometryCollection):
        parts = [g for g in shapely.get_parts(geom) if isinstance(g, (shapely.Polygon, shapely.MultiPolygon))]
        if not parts:
            return None
        return shapely.union_all(parts)
    return None


def _clean_footprints(fp: Footprints, frame: LocalFrame, report: FeatureReport) -> tuple[list[int], list]:
    """Valid local footprints: indices into ``fp`` and polygons (repaired, 2D)."""
    geoms = fp.geometries
    has = np.array([g is not None and not g.is_empty for g in geoms])
    local = np.full(len(geoms), None, dtype=object)
    if has.any():
        g2 = shapely.force_2d(np.asarray(list(geoms[has]), dtype=object))
        local[has] = frame.geometry_from_crs(fp.crs, g2)
    keep_idx, keep_geom = [], []
    valid = shapely.is_valid(local[has]) if has.any() else np.zeros(0, bool)
    valid_full = np.zeros(len(geoms), dtype=bool)
    valid_full[has] = valid
    for i, g in enumerate(local):
        fid = fp.ids[i]
        if g is None:
            report.add("skipped: no geometry", fid)
            continue
        if not isinstance(g, (shapely.Polygon, shapely.MultiPolygon)):
            report.add("skipped: not a polygon", fid)
            continue
        if not valid_full[i]:
            g = _polygonal(shapely.make_valid(g))
            report.add("repaired: invalid rings", fid)
            if g is None:
                report.add("skipped: degenerate polygon", fid)
                continue
        # Drop slivers that repair may leave, then require a usable area.
        parts = [p for p in shapely.get_parts(g) if p.area >= tol.area]
        if not parts:
            report.add("skipped: degenerate polygon", fid)
            continue
        g = parts[0] if len(parts) == 1 else shapely.MultiPolygon(parts)
        keep_idx.append(i)
        keep_geom.append(g)
    return keep_idx, keep_geom


def _raster_outline_local(r: Raster, frame: LocalFrame):
    """The raster's valid-data bounding box, densified and moved into the local frame."""
    rows, cols = np.nonzero(np.isfinite(r.data))
    x0, dx, _, y0, _, dy = r.geotransform
    xs = x0 + np.array([cols.min(), cols.max() + 1]) * dx
    ys = y0 + np.array([rows.min(), rows.max() + 1]) * dy
    box = shapely.box(xs.min(), ys.min(), xs.max(), ys.max())
    box = shapely.segmentize(box, max(box.length / 400.0, 1e-9))
    return frame.geometry_from_crs(r.crs, box)


def _check_overlap(r: Raster | None, frame: LocalFrame, footprints_union, fp_name: str, what: str):
    if r is None:
        return None
    outline = _raster_outline_local(r, frame)
    if not outline.intersects(footprints_union):
        raise InputError(
            f"{what} {r.name!r} does not overlap the footprints of {fp_name!r}; check that both "
            "have the right CRS and cover the same site"
        )
    return outline


def _resample(r: Raster, frame: LocalFrame, grid: Grid) -> Grid:
    """Nearest-cell values of a raster at the centres of a local grid (NaN outside)."""
    xc, yc = grid.centers()
    X, Y = np.meshgrid(xc, yc)
    pts = frame.to_crs(r.crs, np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)]))
    vals = r.sample(pts[:, 0], pts[:, 1]) - frame.origin[2]
    return Grid(vals.reshape(X.shape), grid.x0, grid.y0, grid.cell)


def _raster_cell_m(r: Raster, frame: LocalFrame) -> float:
    """Cell size of a raster in metres (geographic rasters included)."""
    x0, dx, _, y0, _, dy = r.geotransform
    rows, cols = r.shape
    cx, cy = x0 + cols / 2 * dx, y0 + rows / 2 * dy
    p = frame.from_crs(r.crs, [cx, cx + dx, cx], [cy, cy, cy + dy])
    return float(max(np.hypot(*(p[1, :2] - p[0, :2])), np.hypot(*(p[2, :2] - p[0, :2]))))


def pit_mask(z: np.ndarray, options: SiteOptions | None = None) -> np.ndarray:
    """Outlier pits of a surface grid (the module's pit rule).

    Parameters
    ----------
    z : (ny, nx) float
        surface heights, NaN where nodata
    options : SiteOptions, optional
        ``pit_depth`` (<= 0 turns the rule off), ``pit_window``, ``pit_percentile``

    Returns
    -------
    pit : (ny, nx) bool
        cells more than ``pit_depth`` below the ``pit_percentile``-th percentile of their
        window (nodata and cells beyond the grid counting as high) and below the median of
        the window's valid cells; never a nodata cell
    """
    opts = options or SiteOptions()
    z = np.asarray(z, dtype=float)
    valid = np.isfinite(z)
    if not opts.pit_depth > 0 or not valid.any():
        return np.zeros(z.shape, dtype=bool)
    h = max(int(opts.pit_window) // 2, 1)
    w = 2 * h + 1
    ny, nx = z.shape
    # The k-th smallest value of a window exceeds z + depth exactly when at most k of its
    # cells are <= z + depth: counting those over the w² shifts is exact, lets nodata (NaN
    # compares false) and the grid's edge count as high without a fill value, and is several
    # times faster than a rank filter.
    pad = np.pad(z, h, constant_values=np.nan)
    thr = z + float(opts.pit_depth)
    near = np.zeros(z.shape, dtype=np.int32)
    for dr in range(w):
        for dc in range(w):
            near += pad[dr : dr + ny, dc : dc + nx] <= thr
    # Nodata counting as high keeps a 3 x 3 pit at the raster's edge or by a hole a pit; the
    # median of the valid cells keeps a few valid cells among nodata from being pits.
    ones = np.ones(w, dtype=np.int32)
    count = ndimage.correlate1d(valid.astype(np.int32), ones, axis=0, mode="constant")
    count = ndimage.correlate1d(count, ones, axis=1, mode="constant")
    k = int(w * w * float(opts.pit_percentile) // 100.0)
    return valid & (near <= np.minimum(k, count // 2))


def _without_pits(z: np.ndarray, opts: SiteOptions) -> np.ndarray:
    """``z`` with the pits of the pit rule set to NaN (a copy)."""
    out = np.array(z, dtype=float)
    out[pit_mask(out, opts)] = np.nan
    return out


def _dsm_without_pits(dsm: Raster, area, opts: SiteOptions) -> np.ndarray:
    """``(rows, cols)`` values of ``dsm`` with the pits in ``area`` (DSM CRS) as NaN (a copy).

    The rule runs on the raster's window around ``area`` only, plus half a pit window so that
    the cells at the area's edge see their whole neighbourhood: a DSM tile may be far larger
    than the site.
    """
    out = dsm.data.copy()
    h = max(int(opts.pit_window) // 2, 1)
    ny, nx = out.shape
    minx, miny, maxx, maxy = area.bounds
    x0, dx, _, y0, _, dy = dsm.geotransform
    rows = np.sort(np.floor((np.array([miny, maxy]) - y0) / dy).astype(np.int64))
    cols = np.sort(np.floor((np.array([minx, maxx]) - x0) / dx).astype(np.int64))
    r0, r1 = int(np.clip(rows[0], 0, ny)), int(np.clip(rows[1] + 1, 0, ny))
    c0, c1 = int(np.clip(cols[0], 0, nx)), int(np.clip(cols[1] + 1, 0, nx))
    if r1 <= r0 or c1 <= c0:
        return out
    pr0, pr1, pc0, pc1 = max(r0 - h, 0), min(r1 + h, ny), max(c0 - h, 0), min(c1 + h, nx)
    pits = pit_mask(dsm.data[pr0:pr1, pc0:pc1], opts)[r0 - pr0 : r1 - pr0, c0 - pc0 : c1 - pc0]
    out[r0:r1, c0:c1][pits] = np.nan
    return out


def estimate_ground(top: Grid, radius_m: float = 40.0, options: SiteOptions | None = None) -> Grid:
    """Bare-earth estimate from a surface grid: a morphological opening wider than buildings.

    Pits (the module's pit rule) are nodata first, filled from their nearest valid cell.  The
    minimum over a disk of ``radius_m`` removes buildings narrower than the disk; the
    following maximum restores the terrain's shape; a median smooths what remains.
    """
    z = Grid(_without_pits(top.z, options or SiteOptions()), top.x0, top.y0, top.cell).filled().z
    r = max(int(round(radius_m / top.cell)), 1)
    # Work on a coarser grid: the opening of a 40 m disk needs no 1 m detail.
    step = max(1, r // 8)
    zc = z[::step, ::step] if step > 1 else z
    rc = max(r // step, 1)
    yy, xx = np.mgrid[-rc : rc + 1, -rc : rc + 1]
    disk = xx**2 + yy**2 <= rc**2
    opened = ndimage.grey_opening(zc, footprint=disk, mode="nearest")
    opened = ndimage.median_filter(opened, size=3, mode="nearest")
    if step > 1:
        zoom = (z.shape[0] / opened.shape[0], z.shape[1] / opened.shape[1])
        opened = ndimage.zoom(opened, zoom, order=1, mode="nearest")[: z.shape[0], : z.shape[1]]
    out = np.minimum(opened, z)
    return Grid(out, top.x0, top.y0, top.cell)


# ---------------------------------------------------------------------------------------------
# mesh assembly


def _extrude(polygon, z0: float, z1: float, with_bottom: bool) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    verts, faces = [], []
    offset = 0
    for part in shapely.get_parts(polygon):
        m = trimesh.creation.extrude_polygon(part, height=z1 - z0)
        v = np.asarray(m.vertices, dtype=float).copy()
        v[:, 2] += z0
        f = np.asarray(m.faces, dtype=np.int64)
        if not with_bottom:
            fn = np.asarray(m.face_normals)
            fz = v[f][:, :, 2].max(axis=1)
            f = f[~((fn[:, 2] < -0.99) & (fz <= z0 + 1e-6))]
        verts.append(v)
        faces.append(f + offset)
        offset += len(v)
    if not verts:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    return np.vstack(verts), np.vstack(faces)


def _grid_mesh(grid: Grid, label: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Triangles joining the centres of a grid's valid cells, with a label per face."""
    ny, nx = grid.z.shape
    xc, yc = grid.centers()
    X, Y = np.meshgrid(xc, yc)
    V = np.column_stack([X.ravel(), Y.ravel(), grid.z.ravel()])
    if ny < 2 or nx < 2:
        return V[:0], np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    idx = np.arange(ny * nx).reshape(ny, nx)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c, d = idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    valid = np.isfinite(grid.z.ravel())
    ok = valid[a] & valid[b] & valid[c] & valid[d]
    a, b, c, d = a[ok], b[ok], c[ok], d[ok]
    faces = np.vstack([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    if label is None:
        lab = np.full(len(faces), GROUND, dtype=np.int64)
    else:
        lv = label.ravel()
        # A quad belongs to the object of its highest corner, so walls go with their roof.
        corners = np.column_stack([a, b, c, d])
        top_corner = corners[np.arange(len(a)), np.argmax(V[corners, 2], axis=1)]
        lab = np.concatenate([lv[top_corner], lv[top_corner]])
    used = np.unique(faces)
    remap = np.full(len(V), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return V[used], remap[faces], lab


def _ground_mesh(ground: Grid, extent) -> tuple[np.ndarray, np.ndarray]:
    """The ground under the site's extent: two triangles, or a grid of at least 5 m."""
    minx, miny, maxx, maxy = extent.bounds
    cell = 1e12 if ground.is_constant else max(ground.cell, 5.0)
    nx = max(int(np.ceil((maxx - minx) / cell)), 1)
    ny = max(int(np.ceil((maxy - miny) / cell)), 1)
    X, Y = np.meshgrid(np.linspace(minx, maxx, nx + 1), np.linspace(miny, maxy, ny + 1))
    V = np.column_stack([X.ravel(), Y.ravel(), ground.height_at(X.ravel(), Y.ravel())])
    idx = np.arange((ny + 1) * (nx + 1)).reshape(ny + 1, nx + 1)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c, d = idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    F = np.vstack([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    return V, F.astype(np.int64)


def _assemble(buildings: list[Building], ground: Grid, extent) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    verts, faces, ids = [], [], []
    offset = 0
    gv, gf = _ground_mesh(ground, extent)
    verts.append(gv)
    faces.append(gf)
    ids.append(np.full(len(gf), GROUND, dtype=np.int64))
    offset = len(gv)
    for bi, b in enumerate(buildings):
        for t in b.tiers:
            on_ground = t.z_bottom <= b.ground + 1e-6
            # A box standing on the ground needs no floor; the ground mesh closes it.
            v, f = _extrude(t.polygon, t.z_bottom, t.z_top, with_bottom=not on_ground)
            verts.append(v)
            faces.append(f + offset)
            ids.append(np.full(len(f), bi, dtype=np.int64))
            offset += len(v)
    return np.vstack(verts), np.vstack(faces).astype(np.int64), np.concatenate(ids)


# ---------------------------------------------------------------------------------------------
# footprints (+ DSM / DTM)


def _robust_cells(values: np.ndarray) -> np.ndarray:
    """Valid values without outliers (trees over roofs, cranes, noise): a MAD cut."""
    v = values[np.isfinite(values)]
    if v.size < 4:
        return v
    med = np.median(v)
    mad = 1.4826 * np.median(np.abs(v - med))
    return v[np.abs(v - med) <= max(3.0 * mad, 1.0)]


def _levels(values: np.ndarray, opts: SiteOptions) -> list[float]:
    """Clear roof levels (ascending) of one footprint's DSM cells (local z)."""
    v = np.sort(values)
    if v.size < 8:
        return [float(np.percentile(v, opts.roof_percentile))] if v.size else []
    # Split the sorted heights at gaps wider than tier_gap / 2 ...
    gaps = np.nonzero(np.diff(v) > opts.tier_gap / 2.0)[0]
    groups = np.split(v, gaps + 1)
    levels = []
    for g in groups:
        if g.size >= opts.tier_min_fraction * v.size:
            levels.append((float(np.median(g)), g.size))
    if not levels:
        return [float(np.percentile(v, opts.roof_percentile))]
    # ... and merge levels closer than tier_gap, weighted by cell count.
    merged = [list(levels[0])]
    for z, n in levels[1:]:
        if z - merged[-1][0] < opts.tier_gap:
            pz, pn = merged[-1]
            merged[-1] = [(pz * pn + z * n) / (pn + n), pn + n]
        else:
            merged.append([z, n])
    return [m[0] for m in merged]


def _tiers_from_cells(fid, footprint, ground, rows, cols, zvals, dsm: Raster, frame, opts, report) -> list[Tier] | None:
    # No outlier cut here: a tower on a podium is exactly what a MAD cut would remove.
    levels = _levels(zvals[np.isfinite(zvals)], opts)
    if len(levels) < 2:
        return None
    tiers = [Tier(footprint, ground, levels[0])]
    r_cell = dsm.cell
    x0, dx, _, y0, _, dy = dsm.geotransform
    for k in range(1, len(levels)):
        cut = (levels[k - 1] + levels[k]) / 2.0
        sel = zvals >= cut
        if sel.sum() * abs(dx * dy) < opts.tier_min_area * 0.5:
            break
        cx = x0 + (cols[sel] + 0.5) * dx
        cy = y0 + (rows[sel] + 0.5) * dy
        boxes = shapely.box(cx - r_cell / 2, cy - r_cell / 2, cx + r_cell / 2, cy + r_cell / 2)
        poly = shapely.coverage_union_all(boxes)
        poly = frame.geometry_from_crs(dsm.crs, poly)
        # An opening by one cell removes single-cell speckle before the tier becomes a box.
        cell_m = _raster_cell_m(dsm, frame)
        poly = poly.buffer(-cell_m * 0.6, join_style="mitre").buffer(cell_m * 0.6, join_style="mitre")
        poly = _polygonal(shapely.make_valid(poly.intersection(footprint)))
        if poly is None:
            break
        parts = [p for p in shapely.get_parts(poly) if p.area >= opts.tier_min_area]
        if not parts:
            break
        poly = shapely.simplify(shapely.union_all(parts), cell_m * 0.5)
        poly = _polygonal(shapely.make_valid(poly))
        if poly is None:
            break
        tiers.append(Tier(poly, levels[k - 1], levels[k]))
    if len(tiers) < 2:
        return None
    report.add("tiered", fid)
    return tiers


def ground_boxes(buildings: list[Building], ground: Grid) -> None:
    """On sloping ground a box based at its building's ground would float over the low side:
    every tier that stands on the ground reaches down to the lowest ground under its footprint
    (in place)."""
    for b in buildings:
        ring = shapely.segmentize(shapely.boundary(b.footprint), max(ground.cell, 1.0))
        xy = shapely.get_coordinates(ring)
        low = float(np.min(ground.height_at(xy[:, 0], xy[:, 1]))) if len(xy) else b.ground
        if low < b.ground:
            b.tiers = [Tier(t.polygon, low - 0.05, t.z_top) if t.z_bottom <= b.ground + 1e-6 else t for t in b.tiers]


def from_footprints(
    footprints: Footprints,
    dsm: Raster | None = None,
    dtm: Raster | None = None,
    options: SiteOptions | None = None,
    progress=None,
) -> RoughModel:
    """2.5D boxes from footprints, with heights from attributes or from a DSM (+ DTM).

    Parameters
    ----------
    footprints : Footprints
    dsm, dtm : Raster, optional
        surface and terrain models; any CRS (reconciled through the local frame)
    options : SiteOptions
    progress : Progress or callable, optional
    """
    opts = options or SiteOptions()
    prog: Progress = as_progress(progress)
    fp = footprints
    report = FeatureReport()
    frame0 = choose_frame(fp.crs, fp.bounds())

    attr = attribute_heights(fp.attributes, len(fp), opts.height_field, opts.storey_height, fp.name)
    if dsm is None:
        if attr.field is None:
            raise InputError(
                f"{fp.name}: no height field (looked for {', '.join(HEIGHT_FIELDS[:4])}, "
                f"{LEVEL_FIELDS[0]}, ...) and no DSM; give --height-field NAME or --dsm PATH"
            )
    idx, polys = _clean_footprints(fp, frame0, report)
    prog(0.1)
    if not idx:
        raise InputError(f"{fp.name}: no feature has a usable polygon footprint")
    union = shapely.union_all(polys)
    _check_overlap(dsm, frame0, union, fp.name, "DSM")
    _check_overlap(dtm, frame0, union, fp.name, "DTM")
    if dsm is None and not np.isfinite(attr.height[idx]).any() and opts.default_height is None:
        raise InputError(
            f"{fp.name}: every height in field{'s' if len(attr.fields) > 1 else ''} "
            f"{', '.join(repr(f) for f in attr.fields)} is missing or not positive; fix the "
            "field, name another with --height-field, or give --dsm"
        )

    # ---- ground per footprint (absolute heights first; the origin height comes from them)
    n = len(idx)
    ground_abs = np.full(n, np.nan)
    if dsm is not None:
        # DSM values with the pits as nodata, for the ground rings and the roofs alike
        near = shapely.box(*union.bounds).buffer(opts.ground_ring + 1.0, join_style="mitre")
        dsm_z = _dsm_without_pits(dsm, frame0.geometry_to_crs(dsm.crs, near), opts)
    if dtm is not None:
        for k, poly in enumerate(polys):
            src = frame0.geometry_to_crs(dtm.crs, poly)
            rr, cc = dtm.footprint_mask(src)
            vals = dtm.data[rr, cc]
            vals = vals[np.isfinite(vals)]
            if vals.size == 0:
                p = src.representative_point()
                vals = dtm.sample([p.x], [p.y])
            ground_abs[k] = float(np.nanmedian(vals)) if np.isfinite(vals).any() else np.nan
    elif dsm is not None:
        # Ground from the DSM cells in a ring around each footprint, leaving out other
        # footprints and anything standing higher than object_height above the ring's low
        # cells (cars, hedges, trees); where no ring is left (a tower on a podium, a wing
        # between wings), a morphological ground estimate of the DSM.
        others = union.buffer(1.0)
        cell = max(_raster_cell_m(dsm, frame0), opts.grid_cell)
        bounds = shapely.box(*union.bounds).buffer(opts.ground_pad).bounds
        dsm_ground = estimate_ground(_resample(dsm, frame0, Grid.empty(bounds, cell)), options=opts)
        for k, poly in enumerate(polys):
            ring = poly.buffer(opts.ground_ring).difference(others)
            vals = np.zeros(0)
            if not ring.is_empty:
                rr, cc = dsm.footprint_mask(frame0.geometry_to_crs(dsm.crs, ring))
                vals = dsm_z[rr, cc]
                vals = vals[np.isfinite(vals)]
            if vals.size >= opts.min_cells:
                vals = vals[vals <= np.percentile(vals, 10) + opts.object_height]
                ground_abs[k] = float(np.median(vals))
            else:
                c = poly.representative_point()
                ground_abs[k] = float(dsm_ground.height_at([c.x], [c.y])[0]) + frame0.origin[2]
    if not np.isfinite(ground_abs).all():
        if np.isfinite(ground_abs).any():
            fill = float(np.nanmedian(ground_abs))
        elif opts.ground_elevation is not None:
            fill = float(opts.ground_elevation)
        else:
            fill = 0.0
            if dtm is None and dsm is None:
                report.notes.append(
                    "ground at 0 m: no DTM and no --ground-elevation, heights are above that ground"
                )
        ground_abs = np.where(np.isfinite(ground_abs), ground_abs, fill)
    prog(0.3)

    origin_z = float(np.median(ground_abs))
    frame = LocalFrame(frame0.crs, (frame0.origin[0], frame0.origin[1], round(origin_z, 1)))
    ground_local = ground_abs - frame.origin[2]

    # ---- heights and tiers
    buildings: list[Building] = []
    for k, (i, poly) in enumerate(zip(idx, polys)):
        if k % 64 == 0:
            prog(0.3 + 0.5 * k / n)
        fid = fp.ids[i]
        g = float(ground_local[k])
        top = math.nan
        source = ""
        tiers = None
        if dsm is not None:
            src = frame.geometry_to_crs(dsm.crs, poly)
            cell = dsm.cell
            inner = src.buffer(-cell)
            rr, cc = dsm.footprint_mask(inner) if not inner.is_empty else (np.zeros(0, int),) * 2
            if rr.size < opts.min_cells:
                rr, cc = dsm.footprint_mask(src)
            z = dsm_z[rr, cc] - frame.origin[2]
            okz = np.isfinite(z)
            rr, cc, z = rr[okz], cc[okz], z[okz]
            if z.size >= opts.min_cells:
                robust = _robust_cells(z)
                top = float(np.percentile(robust, opts.roof_percentile))
                source = "dsm"
                if opts.tiers:
                    tiers = _tiers_from_cells(fid, poly, g, rr, cc, z, dsm, frame, opts, report)
                    if tiers is not None:
                        top = tiers[-1].z_top
                        source = "dsm-tiers"
            if not np.isfinite(top) or top - g < 0.5:
                report.add("with too few DSM cells above ground", fid)
                top = math.nan
        if not np.isfinite(top) and np.isfinite(attr.height[i]):
            top = g + float(attr.height[i])
            source = f"attribute:{attr.source[i]}"
        if not np.isfinite(top):
            if opts.default_height is not None:
                top = g + float(opts.default_height)
                source = "default"
                report.add("given the default height", fid)
            else:
                report.add("skipped: no height", fid)
                continue
        bottom = g + float(attr.min_height[i]) if not tiers else g
        if bottom >= top:
            bottom = g
        if tiers is None:
            tiers = [Tier(poly, bottom, top)]
        buildings.append(Building(str(fid), poly, g, top - g, tiers, source))
        report.sources.setdefault(source, []).append(str(fid))
    if not buildings:
        raise InputError(f"{fp.name}: no footprint got a height; see the per-feature report")
    prog(0.8)

    # ---- ground grid and extent
    bmin = shapely.total_bounds(np.array([b.footprint for b in buildings], dtype=object))
    pad = opts.ground_pad
    extent = shapely.box(bmin[0] - pad, bmin[1] - pad, bmin[2] + pad, bmin[3] + pad)
    if dtm is not None:
        cell = max(_raster_cell_m(dtm, frame), opts.grid_cell)
        ground = _resample(dtm, frame, Grid.empty(extent.bounds, cell))
        if not np.isfinite(ground.z).any():
            ground = Grid.constant(float(np.median(ground_local)), extent.bounds)
        else:
            ground = ground.filled()
    elif dsm is not None:
        # the estimate made for the footprints' grounds, moved to the final origin height
        ground = Grid(dsm_ground.z - (frame.origin[2] - frame0.origin[2]), dsm_ground.x0, dsm_ground.y0, dsm_ground.cell)
    else:
        ground = Grid.constant(float(np.median(ground_local)), extent.bounds)

    ground_boxes(buildings, ground)
    V, F, ids = _assemble(buildings, ground, extent)
    prog(1.0)
    sources = {
        "footprints": fp.name,
        "height_field": attr.field,
        "dsm": dsm.name if dsm is not None else None,
        "dtm": dtm.name if dtm is not None else None,
    }
    return RoughModel(frame, "boxes", V, F, ids, buildings, ground, extent, None, report, sources)


# ---------------------------------------------------------------------------------------------
# height fields (DSM alone, meshes)


def _objects_from_surface(
    top: Grid, ground: Grid, frame: LocalFrame, opts: SiteOptions, report: FeatureReport, source: str
):
    """Elevated connected objects of a surface grid as buildings of ``source``, with a label grid."""
    ndsm = top.z - ground.z
    elevated = np.isfinite(ndsm) & (ndsm > opts.object_height)
    elevated = ndimage.binary_opening(elevated, structure=np.ones((2, 2), bool))
    labels, count = ndimage.label(elevated)
    buildings = []
    label_to_b = np.full(count + 1, GROUND, dtype=np.int64)
    min_cells = max(int(np.ceil(tol.area * 4 / top.cell**2)), 2)
    sizes = ndimage.sum_labels(np.ones_like(labels), labels, index=np.arange(1, count + 1)) if count else []
    slices = ndimage.find_objects(labels)
    for lab in range(1, count + 1):
        if sizes[lab - 1] < min_cells:
            continue
        sl = slices[lab - 1]
        m = labels[sl] == lab
        sub = Grid(top.z[sl], top.x0 + sl[1].start * top.cell, top.y0 + sl[0].start * top.cell, top.cell)
        poly = cells_to_polygons(m, sub)
        poly = _polygonal(shapely.simplify(poly, top.cell * 0.5)) or poly
        heights = top.z[sl][m]
        g = float(np.median(ground.z[sl][m]))
        t = float(np.percentile(heights, 90))
        bi = len(buildings)
        label_to_b[lab] = bi
        buildings.append(Building(f"obj{lab}", poly, g, t - g, [Tier(poly, g, t)], source))
    return buildings, label_to_b[labels]


def from_dsm(dsm: Raster, dtm: Raster | None = None, options: SiteOptions | None = None, progress=None) -> RoughModel:
    """A 2.5D height-field rough model from a DSM (+ DTM) without footprints.

    The DSM is resampled onto a local grid of ``max(grid_cell, DSM cell)`` and its cell
    centres are joined by triangles: the simplified surface.  Connected areas higher than
    ``object_height`` above the ground become the buildings of the model, with source
    :data:`DSM_OBJECT`: elevated objects that nothing says are buildings (trees are too).
    """
    opts = options or SiteOptions()
    prog = as_progress(progress)
    frame0 = choose_frame(dsm.crs, dsm.bounds())
    outline = _raster_outline_local(dsm, frame0)
    if dtm is not None:
        _check_overlap(dtm, frame0, outline, dsm.name, "DTM")
    cell = max(opts.grid_cell, _raster_cell_m(dsm, frame0))
    top = _resample(dsm, frame0, Grid.empty(outline.bounds, cell))
    prog(0.3)
    if dtm is not None:
        ground = _resample(dtm, frame0, Grid(top.z.copy(), top.x0, top.y0, top.cell))
        ground = ground.filled() if np.isfinite(ground.z).any() else estimate_ground(top, options=opts)
    else:
        ground = estimate_ground(top, options=opts)
    origin_z = round(float(np.nanmedian(ground.z)), 1)
    frame = LocalFrame(frame0.crs, (frame0.origin[0], frame0.origin[1], origin_z))
    top = Grid(top.z - origin_z, top.x0, top.y0, top.cell)
    ground = Grid(ground.z - origin_z, ground.x0, ground.y0, ground.cell)
    prog(0.5)
    report = FeatureReport()
    buildings, label = _objects_from_surface(top, ground, frame, opts, report, DSM_OBJECT)
    prog(0.8)
    V, F, ids = _grid_mesh(top, label)
    if len(F) == 0:
        raise InputError(f"{dsm.name}: fewer than 2x2 valid cells; give a DSM that covers the site")
    extent = shapely.box(*top.bounds()).intersection(outline.buffer(cell))
    prog(1.0)
    return RoughModel(
        frame, "heightfield", V, F, ids, buildings, ground, extent, top, report,
        {"dsm": dsm.name, "dtm": dtm.name if dtm is not None else None},
    )


def read_mesh_metadata(path: str) -> tuple[CRS, tuple[float, float, float]]:
    """CRS and origin from a ContextCapture-style ``metadata.xml`` (``SRS`` + ``SRSOrigin``).

    ``SRS`` may be ``EPSG:n``, WKT, or ``ENU:lat,lon`` (a local tangent plane, represented by
    a transverse Mercator centred there; its scale error is below 1e-8 within 1 km).
    """
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise InputError(f"mesh metadata {path!r} cannot be read ({exc})") from None
    srs = root.findtext(".//SRS")
    if not srs:
        raise InputError(f"mesh metadata {path!r} has no <SRS>; add one or give --mesh-crs")
    srs = srs.strip()
    if srs.upper().startswith("ENU:"):
        try:
            lat, lon = (float(v) for v in srs[4:].split(","))
        except ValueError:
            raise InputError(f"mesh metadata {path!r}: bad ENU origin {srs!r}") from None
        crs = CRS.from_proj4(f"+proj=tmerc +lat_0={lat} +lon_0={lon} +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs")
    else:
        crs = parse_crs(srs, f"mesh metadata {path!r}")
    text = root.findtext(".//SRSOrigin") or "0,0,0"
    try:
        vals = [float(v) for v in text.replace(" ", ",").split(",") if v]
        origin = (vals + [0.0, 0.0, 0.0])[:3]
    except ValueError:
        raise InputError(f"mesh metadata {path!r}: bad <SRSOrigin> {text!r}") from None
    return crs, tuple(origin)


def similarity_matrix(scale: float = 1.0, rotation_deg=(0.0, 0.0, 0.0), translation=(0.0, 0.0, 0.0)) -> np.ndarray:
    """4x4 similarity transform: scale, then rotations about x, y, z (degrees), then translation."""
    rx, ry, rz = (math.radians(float(a)) for a in rotation_deg)
    cx, sx, cy, sy, cz, sz = math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry), math.cos(rz), math.sin(rz)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    M = np.eye(4)
    M[:3, :3] = Rz @ Ry @ Rx * float(scale)
    M[:3, 3] = np.asarray(translation, dtype=float)
    return M


def _check_in_area(crs, V: np.ndarray, label: str) -> None:
    """A one-line error when the mesh's plan bounds fall outside the CRS's area of use."""
    aou = getattr(crs, "area_of_use", None)
    if aou is None:
        return
    from .geo import WGS84, transform_xy

    lo, hi = V[:, :2].min(axis=0), V[:, :2].max(axis=0)
    with np.errstate(all="ignore"):
        lon, lat = transform_xy(crs, WGS84, np.array([lo[0], hi[0]]), np.array([lo[1], hi[1]]))
    pad = 0.5  # degrees: projected CRSs are used a little beyond their nominal area
    ok = np.all(np.isfinite(lon)) and np.all(np.isfinite(lat))
    ok = ok and aou.west - pad <= lon.min() and lon.max() <= aou.east + pad
    ok = ok and aou.south - pad <= lat.min() and lat.max() <= aou.north + pad
    if not ok:
        raise InputError(
            f"mesh {label!r}: its coordinates ({lo[0]:.0f}, {lo[1]:.0f}) .. ({hi[0]:.0f}, {hi[1]:.0f}) lie outside "
            f"the area of {crs.name}; a mesh in local coordinates needs --mesh-origin X,Y,Z or --mesh-metadata XML"
        )


def from_mesh(
    mesh,
    crs=None,
    origin=None,
    metadata: str | None = None,
    similarity: np.ndarray | None = None,
    options: SiteOptions | None = None,
    progress=None,
    name: str | None = None,
) -> RoughModel:
    """A rough model from a mesh file (OBJ, PLY, GLB/glTF, STL) or a ``trimesh.Trimesh``.

    The mesh's coordinates become CRS coordinates by ``similarity`` (a 4x4 matrix, for BIM/CAD
    models), then by adding ``origin`` (``X, Y, Z`` in ``crs``) — or CRS and origin come from a
    ContextCapture ``metadata.xml``.  Y-up formats (glTF/GLB, or ``mesh_up="y"``) are turned
    Z-up first.
    """
    import trimesh

    opts = options or SiteOptions()
    prog = as_progress(progress)
    label = name or (mesh if isinstance(mesh, str) else "mesh")
    if metadata is not None:
        mcrs, morigin = read_mesh_metadata(metadata)
        crs = crs or mcrs
        origin = origin if origin is not None else morigin
    if crs is None:
        raise InputError(
            f"mesh {label!r} has no CRS: give --mesh-crs CRS with --mesh-origin X,Y,Z, or --mesh-metadata XML"
        )
    crs = parse_crs(crs, f"mesh {label!r}")
    if crs.is_geographic:
        raise InputError(f"mesh {label!r}: CRS {crs.name} is geographic; mesh coordinates must be metric")
    # Without an origin the mesh is taken to be in CRS coordinates already (an OBJ exported
    # in UTM); a mesh in local metres then lands far outside the CRS's area, which is checked
    # below once the vertices are known.
    implicit_origin = origin is None and similarity is None
    if origin is None:
        origin = (0.0, 0.0, 0.0)
    up = opts.mesh_up
    if isinstance(mesh, str):
        if not os.path.isfile(mesh):
            raise InputError(f"mesh {mesh!r} does not exist")
        if up == "auto":
            up = "y" if mesh.lower().endswith((".glb", ".gltf")) else "z"
        try:
            loaded = trimesh.load(mesh, force="mesh", process=False)
        except Exception as exc:  # trimesh raises many types for broken files
            raise InputError(f"mesh {mesh!r} cannot be read ({type(exc).__name__}: {exc})") from None
        tm = loaded
    else:
        tm = mesh
        up = "z" if up == "auto" else up
    if not hasattr(tm, "faces") or len(tm.faces) == 0:
        raise InputError(f"mesh {label!r} has no triangles")
    V = np.asarray(tm.vertices, dtype=float).copy()
    F = np.asarray(tm.faces, dtype=np.int64)
    if up == "y":
        V = np.column_stack([V[:, 0], -V[:, 2], V[:, 1]])
    elif up != "z":
        raise InputError(f"mesh up axis must be 'z', 'y' or 'auto', got {up!r}")
    if similarity is not None:
        M = np.asarray(similarity, dtype=float)
        V = V @ M[:3, :3].T + M[:3, 3]
    V = V + np.asarray(origin, dtype=float)
    if implicit_origin:
        _check_in_area(crs, V, label)
    prog(0.2)

    frame0 = choose_frame(crs, (V[:, 0].min(), V[:, 1].min(), V[:, 0].max(), V[:, 1].max()))
    local = frame0.from_crs(crs, V[:, 0], V[:, 1], V[:, 2])
    bounds = (local[:, 0].min(), local[:, 1].min(), local[:, 0].max(), local[:, 1].max())
    cell = opts.grid_cell
    top = Grid.empty(bounds, cell)
    rasterize_triangles_max(local, F, top)
    prog(0.5)
    ground = estimate_ground(top, options=opts)
    origin_z = round(float(np.nanmedian(ground.z)), 1)
    frame = LocalFrame(frame0.crs, (frame0.origin[0], frame0.origin[1], frame0.origin[2] + origin_z))
    local[:, 2] -= origin_z
    top = Grid(top.z - origin_z, top.x0, top.y0, top.cell)
    ground = Grid(ground.z - origin_z, ground.x0, ground.y0, ground.cell)
    report = FeatureReport()
    buildings, labels = _objects_from_surface(top, ground, frame, opts, report, "mesh")
    # A face belongs to the object under its centroid unless it lies on the ground.
    cen = local[F].mean(axis=1)
    r, c, _ = top.index(cen[:, 0], cen[:, 1])
    ids = labels[r, c]
    ids = np.where(cen[:, 2] > ground.z[r, c] + 1.0, ids, GROUND)
    extent = shapely.box(*bounds)
    prog(1.0)
    return RoughModel(frame, "mesh", local, F, ids, buildings, ground, extent, top, report, {"mesh": label})
