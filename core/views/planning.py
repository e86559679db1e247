"""View planning end to end: model points -> initial views -> visibility -> optimisation ->
evaluation on independent points (paper sections 2, 3.2 and 3.3)."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from ..camera import DEFAULT_GSD_M, Camera
from ..errors import InputError
from ..progress import as_progress
from ..site.build import Site
from .levels import level_table, levels
from .optimize import OptimizeOptions, OptimizeResult, optimize_views
from .reconstructability import ReconParams, Visibility, point_h
from .sampling import SURFACES, SurfacePoints, constraint_points, evaluation_points, model_points
from .viewpoints import ViewOptions, Views, camera_axes, initial_views
from .visibility import Occluder, compute_visibility

__all__ = ["ViewPlanOptions", "ViewPlan", "PreparedViews", "ViewZones", "prepare_views", "plan_views",
           "estimate_pairs", "Visibility"]

# Bytes per stored visibility pair: point/view ids, ray (3 float32), distance, cosine, plus the
# sort and by-view index built from them.
_BYTES_PER_PAIR = 64


@dataclass(frozen=True)
class ViewPlanOptions:
    """Parameters of view planning (defaults: the paper's test site 1 with a DJI P1)."""

    camera: Camera
    #: target ground sampling distance (m/px); ignored when ``distance`` is given
    gsd: float | None = DEFAULT_GSD_M
    #: viewing distance (m); default from ``gsd``
    distance: float | None = None
    #: image overlap for the Poisson-disk size (eq. 6)
    overlap: float = 0.85
    #: reconstructability threshold t_h
    t_h: float = 3.0
    #: farthest distance that counts in w2 and visibility (m); default 2·d
    d_max: float | None = None
    seed: int = 0
    #: initial views at this fraction of the disk size D (1 = the paper's density)
    spacing_factor: float = 0.5
    #: constraint points about this far apart (m)
    constraint_spacing: float = 2.0
    #: constraint points on open ground about this far apart (m); None = constraint_spacing.
    #: Coarser ground plans faster but leaves more ground between its points below t_h: at 4 m
    #: the sample campus's ground reached 99.4 % level I (99.8 % at 2 m) and, with the
    #: optimiser's rounds, the campus as a whole fell below a plain greedy's level I (bench/greedy.py)
    ground_constraint_spacing: float | None = None
    #: evaluation points: one per this spacing squared (m)
    evaluation_spacing: float = 1.5
    #: ground within this plan distance of a building is sampled (m)
    ground_margin: float = 20.0
    #: memory the whole run may take (GB); None = 60 % of the RAM.  A zone whose visibility
    #: (estimated before allocating) exceeds its share is split into parts
    max_memory_gb: float | None = None
    #: a part's optimiser may also keep views made for model points this far (m) outside it
    #: (0: only its own; see :func:`plan_parts`)
    halo: float = 0.0
    #: a zone with more visibility pairs than this (estimated before occlusion) is split into
    #: parts planned on their own: the optimiser's time grows faster than a part's size, so
    #: bounded parts keep the time linear in the site's area (None: zones are not split for it)
    part_pairs: int | None = 20_000_000
    views: ViewOptions = field(default_factory=ViewOptions)
    optimize: OptimizeOptions | None = None
    #: focus areas: a polygon layer (:class:`~..site.sources.Footprints`, in its CRS) whose
    #: features may set their points' own ``t_h`` and their views' ``gsd_m``
    #: (:mod:`.focus`); None: the plan's settings everywhere
    focus: object | None = None

    def resolved_distance(self) -> float:
        """The viewing distance (m): ``distance`` when given, else the camera's distance for
        ``gsd``.

        Returns
        -------
        float

        Raises
        ------
        InputError
            a ``distance`` or (without one) a ``gsd`` that is not > 0

        Examples
        --------
        >>> from ovp_planner.core.camera import camera_preset
        >>> round(ViewPlanOptions(camera_preset("M3E"), gsd=0.05).resolved_distance(), 1)
        187.0
        >>> ViewPlanOptions(camera_preset("M3E"), gsd=0.05, distance=30.0).resolved_distance()
        30.0
        """
        if self.distance is not None:
            if not self.distance > 0:
                raise InputError(f"{{distance}} must be > 0 m, got {self.distance}", param="distance")
            return float(self.distance)
        if self.gsd is None or not self.gsd > 0:
            raise InputError(f"{{gsd}} must be > 0 m/px, got {self.gsd}", param="gsd")
        return self.camera.distance_for_gsd(self.gsd)


@dataclass
class ViewPlan:
    """What :func:`plan_views` made.

    Attributes
    ----------
    distance, disk : float
        viewing distance and Poisson-disk size (m)
    params : ReconParams
    model_points : SurfacePoints
        the points the initial views aim at
    initial : Views
        the candidate views (zoned and reachable) the optimiser chose from
    views : Views
        the optimised views, a subset of ``initial``
    constraint, evaluation : SurfacePoints
        the optimiser's points and the independent points the levels are measured on
    result : OptimizeResult
        over ``initial`` and ``constraint``
    h_model, h_evaluation : (n,) float
        reconstructability of the model and evaluation points under ``views``
    report : dict
        counts, levels, timings, parts, zoning and engine of the run
    parts : list of shapely Polygon or MultiPolygon
        the plan polygons of the parts planned independently (one: the whole site)
    fixed : Views or None
        a supplementary plan's existing views: ``h_model``, ``h_evaluation``, ``result.h``
        and the levels are under ``views`` and these together
    """

    distance: float
    disk: float
    params: ReconParams
    model_points: SurfacePoints
    initial: Views
    views: Views
    constraint: SurfacePoints
    evaluation: SurfacePoints
    result: OptimizeResult
    h_model: np.ndarray
    h_evaluation: np.ndarray
    report: dict
    #: the plan polygons of the parts planned independently (one: the whole site)
    parts: list = field(default_factory=list)
    #: the views there already (a supplementary plan's existing photos), in every ``h`` and
    #: level above but not in ``views``; None for a plan of its own
    fixed: Views | None = None
    #: the focus areas in the local plan (None: none)
    focus: object | None = None


def estimate_pairs(views: Views, pts: SurfacePoints, camera: Camera, d_max: float, samples: int = 64, seed: int = 0) -> int:
    """Visibility pairs before occlusion, extrapolated from a sample of views (no ray casting).

    A pair is a point within ``d_max`` of a view and inside its field of view; the count over
    ``samples`` random views is scaled to all of them.  It sizes the memory a part's
    visibility takes before any is computed.

    Parameters
    ----------
    views : Views
    pts : SurfacePoints
        e.g. the constraint points
    camera : Camera
        its field of view
    d_max : float
        farthest distance that counts (m)
    samples : int
        views counted (all of them when there are fewer)
    seed : int
        of the sample

    Returns
    -------
    int
        0 without views or points

    Examples
    --------
    >>> import shapely
    >>> from ovp_planner.core.camera import camera_preset
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> options = ViewPlanOptions(camera_preset("M3E"), gsd=0.05)
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=options.resolved_distance())
    >>> prep = prepare_views(site, options)
    >>> estimate_pairs(prep.init, prep.cp, options.camera, prep.d_max) == prep.est_pairs
    True
    >>> estimate_pairs(prep.init, prep.cp, options.camera, prep.d_max, samples=4) > 0
    True
    >>> estimate_pairs(prep.init.subset([]), prep.cp, options.camera, prep.d_max)
    0
    """
    if len(views) == 0 or len(pts) == 0:
        return 0
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(views), size=min(samples, len(views)), replace=False)
    tree = cKDTree(pts.points)
    fwd, right, up = camera_axes(views.heading_deg[pick], views.pitch_deg[pick])
    tx, ty = math.tan(camera.hfov / 2), math.tan(camera.vfov / 2)
    total = 0
    for k, v in enumerate(pick):
        idx = np.asarray(tree.query_ball_point(views.position[v], d_max), dtype=np.int64)
        vec = pts.points[idx] - views.position[v]
        z = vec @ fwd[k]
        ok = (z > 0) & (np.abs(vec @ right[k]) <= z * tx) & (np.abs(vec @ up[k]) <= z * ty)
        total += int(ok.sum())
    return int(total * len(views) / len(pick))


#: a plan that leaves more of the evaluation points unseen than this is refused
MAX_UNSEEN = 0.5


def _gsd_text(cam, d: float, opts) -> str:
    return f"{{gsd}} {opts.gsd:g}" if opts.distance is None and opts.gsd is not None else f"{{distance}} {d:g}"


@dataclass
class PreparedViews:
    """The first step of view planning (:func:`prepare_views`): the site's points, its initial
    views and the parameters every part of the plan shares.

    Attributes
    ----------
    d, disk, d_max : float
        viewing distance, Poisson-disk size and farthest distance that counts (m)
    params : ReconParams
    mp, cp, ep : SurfacePoints
        model points (the initial views aim at them), constraint points (the optimiser's) and
        evaluation points (independent of both)
    init : Views
        the initial views, before any zoning (:class:`ViewZones`)
    est_pairs : int
        visibility pairs of the initial views before occlusion (:func:`estimate_pairs`)
    timings : dict
        seconds of ``sampling``, ``ray_scene`` and ``initial_views``
    occluder : Occluder
        the ray-casting scene of the whole site, built once and shared with the parts run in
        this process
    """

    d: float
    disk: float
    d_max: float
    params: ReconParams
    mp: SurfacePoints
    cp: SurfacePoints
    ep: SurfacePoints
    init: Views
    est_pairs: int
    timings: dict
    occluder: Occluder
    #: the focus areas (:class:`~.focus.FocusAreas`) and each constraint point's own ``t_h``
    #: (None without focus areas)
    focus: object | None = None
    t_h_constraint: np.ndarray | None = None


@dataclass
class ViewZones:
    """Zones the views are planned in, each on its own (:func:`plan_views`), and the candidate
    views to choose from.  The flights stage makes them
    (:func:`~ovp_planner.core.flights.planning.zone_site`, whose
    :class:`~ovp_planner.core.flights.planning.SiteZones` is one); view planning only reads them.

    Attributes
    ----------
    polygons : list of shapely Polygon or MultiPolygon
        zone ``i + 1`` is ``polygons[i]`` (local plan)
    views : Views
        the candidate views: the initial views of :func:`prepare_views` (e.g. moved into their
        zone's flight area, some left out)
    stats : dict
        counts for the report's ``zoning``
    seconds : float
        the time the zoning took (the report's ``timings_s["zoning"]`` adds it)
    """

    polygons: list
    views: Views
    stats: dict = field(default_factory=dict)
    seconds: float = 0.0


#: a supplementary plan's extra candidates (:func:`~.viewpoints.tilted_views`): this far from
#: the normal, at this many azimuths, for the model points within one disk of a constraint
#: point the existing photos leave at ``0 < h <= t_h``.  On the sample campus with every third photo
#: of ``ovp demo`` dropped, the new views were 55 % of the dropped ones with the initial views
#: alone and 41 % with these
SUPPLEMENT_TILT_DEG = 25.0
SUPPLEMENT_AZIMUTHS = 4


def prepare_views(site: Site, options: ViewPlanOptions, progress=None, fixed: Views | None = None) -> PreparedViews:
    """The initial-view step of :func:`plan_views`: model, constraint and evaluation points,
    the ray-casting scene and the initial views, each made once.

    A front-end that zones the site on the initial views (:func:`~ovp_planner.core.pipeline.plan_site`)
    makes them here, zones them, and hands both to :func:`plan_views` (``prepared``, ``zones``).

    Parameters
    ----------
    site : Site
    options : ViewPlanOptions
    progress : Progress or callable, optional
        taken to 12 % of its range; :func:`plan_views` (``prepared``) goes on from there
    fixed : Views, optional
        views there already (a supplementary plan): the model points near the constraint
        points they leave at ``h <= t_h`` get tilted candidates too
        (:data:`SUPPLEMENT_TILT_DEG`, ``stats["supplement_candidates"]`` of ``init``)

    Returns
    -------
    PreparedViews

    Raises
    ------
    InputError
        a viewing distance inside the safe zone's margin or far above ``max_agl``, a
        ``d_max`` not > 0, no surface to sample, or no valid initial view

    Examples
    --------
    One 20 m x 10 m building, 12 m high, seen with the M3E at 5 cm/px (187 m away):

    >>> import shapely
    >>> from ovp_planner.core.camera import camera_preset
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> options = ViewPlanOptions(camera_preset("M3E"), gsd=0.05)
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=options.resolved_distance())
    >>> prep = prepare_views(site, options)
    >>> round(prep.d, 1), round(prep.disk, 1), round(prep.d_max, 1)
    (187.0, 29.7, 374.0)
    >>> len(prep.mp), len(prep.cp), len(prep.ep), len(prep.init)
    (13, 697, 1507, 13)
    >>> sorted(prep.timings)
    ['initial_views', 'ray_scene', 'sampling']

    A GSD whose distance is inside the safe-flying zone's margin:

    >>> prepare_views(site, ViewPlanOptions(camera_preset("M3E"), gsd=0.001))
    Traceback (most recent call last):
        ...
    ovp_planner.core.errors.InputError: GSD 0.10 cm needs a viewing distance of 3.7 m, inside the safe-flying zone's 5.0 m margin; ...
    """
    opts = options
    prog = as_progress(progress)
    cam = opts.camera
    d = opts.resolved_distance()
    disk = float(cam.disk_size(d, opts.overlap))
    zone = site.zone
    if d <= zone.margin:
        raise InputError(
            f"GSD {cam.gsd_at(d) * 100:.2f} cm needs a viewing distance of {d:.1f} m, inside the "
            f"safe-flying zone's {zone.margin:.1f} m margin; give a coarser {{gsd}} or a smaller {{margin}}"
        , param="gsd")
    max_agl = opts.views.max_agl if opts.views is not None else None
    if max_agl is not None and d > 4.0 * max_agl + zone.margin:
        # nadir views far above the ceiling, and the facade views farther out than any site reaches
        raise InputError(
            f"at {_gsd_text(cam, d, opts)} the camera is {d:,.0f} m away, above {{max_agl}} {max_agl:g}; give a finer "
            "{gsd} (or {distance}), or raise {max_agl}"
        , param="max_agl")
    d_max = float(opts.d_max) if opts.d_max is not None else 2.0 * d
    if not d_max > 0:
        raise InputError(f"{{dmax}} must be > 0 m, got {d_max}", param="dmax")
    params = ReconParams(d_max=d_max, t_h=opts.t_h)
    model = site.model
    timings: dict[str, float] = {}
    rng = np.random.default_rng(opts.seed)
    seeds = rng.integers(0, 2**32, size=4)

    t = time.perf_counter()
    mp = model_points(model, disk * opts.spacing_factor, np.random.default_rng(seeds[0]), opts.ground_margin)
    cp = constraint_points(
        model, opts.constraint_spacing, np.random.default_rng(seeds[1]), opts.ground_margin,
        opts.ground_constraint_spacing,
    )
    ep = evaluation_points(model, opts.evaluation_spacing, np.random.default_rng(seeds[2]), opts.ground_margin)
    timings["sampling"] = time.perf_counter() - t
    if len(mp) == 0:
        raise InputError("the rough model has no surface to sample; check its heights and extent")
    prog(0.05)

    t = time.perf_counter()
    occ = Occluder(model.vertices, model.faces)
    timings["ray_scene"] = time.perf_counter() - t
    focus, t_h_cp, d_mp = None, None, d
    if opts.focus is not None:
        from .focus import focus_areas, point_values

        focus = focus_areas(opts.focus, model.frame)
        t_h_cp = point_values(focus, cp.points[:, :2], "t_h", opts.t_h)
        gsd = point_values(focus, mp.points[:, :2], "gsd_m", np.nan)
        if np.isfinite(gsd).any():
            # the model points of an area with its own GSD are viewed from that GSD's distance
            d_mp = np.array([cam.distance_for_gsd(g) if np.isfinite(g) else d for g in gsd])
        if np.any(np.asarray(d_mp) <= zone.margin):
            raise InputError(f"a {{focus}} gsd_m needs a viewing distance of {float(d_mp.min()):.1f} m, inside the "
                             f"safe-flying zone's {zone.margin:.1f} m margin; give a coarser gsd_m", param="focus")
    t = time.perf_counter()
    init = initial_views(mp, zone, cam, d_mp, occ.occluded, opts.views, prog.sub(0.05, 0.12))
    timings["initial_views"] = time.perf_counter() - t
    if len(init) == 0:
        raise InputError(
            f"no valid initial view: every view at {d:.1f} m is inside the safe-flying zone, above "
            "the maximum height or outside the gimbal range; change {gsd}/{distance} or {margin}"
        , param="gsd")
    if fixed is not None and len(fixed):
        t = time.perf_counter()
        init = _supplement_candidates(site, opts, init, mp, cp, fixed, occ, params, d, disk)
        timings["supplement_candidates"] = time.perf_counter() - t
    est = estimate_pairs(init, cp, cam, d_max, seed=int(seeds[3]))
    return PreparedViews(d, disk, d_max, params, mp, cp, ep, init, est, timings, occ, focus, t_h_cp)


def _supplement_candidates(site, opts, init: Views, mp: SurfacePoints, cp: SurfacePoints, fixed: Views, occ,
                           params: ReconParams, d: float, disk: float) -> Views:
    """``init`` and tilted views of the model points within one ``disk`` of a constraint point
    that ``fixed`` leaves at ``0 < h <= t_h`` (see :data:`SUPPLEMENT_TILT_DEG`)."""
    from .viewpoints import tilted_views

    near = _near(fixed, cp, params.d_max)
    vis = compute_visibility(fixed.subset(near), cp, opts.camera, params.d_max, occ, params.max_normal_angle)
    h = point_h(vis, None, params)
    # only where the photos see the point already: a tilted view pairs with them there, while
    # a point no photo sees (a zone never flown) is planned from the initial views as in a plan
    # of its own (tilted candidates there cost visibility and step 1 time and pair with nothing)
    short = (h > 0) & (h <= params.t_h)
    stats = dict(init.stats)
    if short.any():
        hit = cKDTree(cp.points[short]).query(mp.points, distance_upper_bound=disk)[0] <= disk
        ids = np.flatnonzero(hit)
        extra = tilted_views(mp.subset(ids), site.zone, opts.camera, d, occ.occluded, opts.views,
                             SUPPLEMENT_TILT_DEG, SUPPLEMENT_AZIMUTHS)
        extra.target = ids[extra.target]
        init = init.concat(extra)
        stats["supplement_candidates"] = len(extra)
    init.stats = stats
    return init


@dataclass
class UnitShared:
    """What every part of a plan needs, sent once to each worker: the ray-casting scene (the
    whole site's model, so that a building of the next zone still blocks a view), the camera
    and the parameters."""

    vertices: np.ndarray
    faces: np.ndarray
    camera: Camera
    params: ReconParams
    optimize: OptimizeOptions | None = None
    #: the scene, when this process has one already (built on first use otherwise)
    scene: Occluder | None = field(default=None, repr=False, compare=False)

    def occluder(self) -> Occluder:
        if self.scene is None:
            self.scene = Occluder(self.vertices, self.faces)
        return self.scene

    def __getstate__(self):
        # the Embree scene stays behind: each worker builds its own once
        return {**self.__dict__, "scene": None}


@dataclass
class UnitTask:
    """One part of a plan: its candidate views and the constraint points it owns (global ids
    into the site's initial views and constraint points)."""

    name: str
    view_ids: np.ndarray
    views: Views
    point_ids: np.ndarray
    points: SurfacePoints
    #: views there already that can see the part's points (a supplementary plan): in every
    #: ``h``, never removed
    fixed: Views | None = None
    #: each point's own ``t_h`` (focus areas; None: the plan's)
    t_h: np.ndarray | None = None


@dataclass
class UnitResult:
    kept: np.ndarray
    step1: np.ndarray
    h: np.ndarray
    h_initial: np.ndarray
    excluded: np.ndarray
    stats: dict
    pairs: int
    seconds: dict
    peak_rss_mb: float


def optimise_unit(shared: UnitShared, task: UnitTask, progress=None) -> UnitResult:
    """Visibility and both optimisation steps of one part (runs in a worker or in-process)."""
    from ..parallel import peak_rss_mb

    prog = as_progress(progress)
    p = shared.params
    views, fixed = task.views, None
    if task.fixed is not None and len(task.fixed):
        # the existing views after the candidates: the ids of the candidates stay as they are
        views = views.concat(task.fixed)
        fixed = np.arange(len(views)) >= len(task.views)
    t = time.perf_counter()
    vis = compute_visibility(views, task.points, shared.camera, p.d_max, shared.occluder(), p.max_normal_angle,
                             progress=prog.sub(0.0, 0.3))
    t_vis = time.perf_counter() - t
    t = time.perf_counter()
    res = optimize_views(vis, p, views.position, views.direction, shared.optimize, prog.sub(0.3, 1.0), fixed=fixed,
                         t_h=task.t_h)
    t_opt = time.perf_counter() - t
    n = len(task.views)
    return UnitResult(
        task.view_ids[res.active[:n]], task.view_ids[res.step1[:n]], res.h, res.h_initial, res.excluded, res.stats,
        int(vis.nnz), {"visibility": t_vis, "optimize": t_opt}, peak_rss_mb(),
    )


@dataclass
class EvalTask:
    name: str
    views: Views
    points: SurfacePoints


def evaluate_unit(shared: UnitShared, task: EvalTask, progress=None) -> np.ndarray:
    """h of ``task.points`` under all of ``task.views`` (every view that can see them)."""
    p = shared.params
    vis = compute_visibility(task.views, task.points, shared.camera, p.d_max, shared.occluder(), p.max_normal_angle,
                             progress=progress)
    return point_h(vis, np.ones(len(task.views), dtype=bool), p)


def owners(xy: np.ndarray, polygons: list) -> np.ndarray:
    """Index of the polygon each plan point ``xy : (n, 2)`` falls in (on a shared border: the
    first; outside all: the nearest), so that each point has exactly one owner."""
    import shapely

    n = len(xy)
    out = np.full(n, -1, dtype=np.int64)
    if len(polygons) == 1:
        out[:] = 0
        return out
    for k, poly in enumerate(polygons):
        free = np.flatnonzero(out < 0)
        if len(free) == 0:
            break
        hit = shapely.intersects_xy(poly, xy[free, 0], xy[free, 1])
        out[free[hit]] = k
    free = np.flatnonzero(out < 0)
    if len(free):
        pts = shapely.points(xy[free])
        dist = np.stack([shapely.distance(poly, pts) for poly in polygons], axis=1)
        out[free] = np.argmin(dist, axis=1)
    return out


#: a part is not split below this many candidate views
_MIN_PART_VIEWS = 64
#: a worker's own memory besides its part (GB): interpreter, numba, the scene
_WORKER_BASE_GB = 0.45


#: the planner's own memory besides the arrays of the site (GB): interpreter, libraries, numba
_PROCESS_BASE_GB = 0.35


def _site_gb(site: Site, prep: PreparedViews) -> float:
    """Memory (GB) the site's arrays take in the planning process: the model, its points and
    initial views, twice over for the copies the parts and the layers make."""
    arrays = [site.model.vertices, site.model.faces]
    for pts in (prep.mp, prep.cp, prep.ep):
        arrays += [pts.points, pts.normals, pts.face, pts.building, pts.surface]
    v = prep.init
    arrays += [v.position, v.direction, v.heading_deg, v.pitch_deg, v.target]
    return _PROCESS_BASE_GB + 2.0 * sum(np.asarray(a).nbytes for a in arrays) / 1e9


def _split_part(poly, xy: np.ndarray):
    """Two halves of ``poly`` across its longer side, at the median of ``xy`` (the part's
    constraint points), so that each half holds about half the work."""
    import shapely

    x0, y0, x1, y1 = poly.bounds
    axis = 0 if (x1 - x0) >= (y1 - y0) else 1
    cut = float(np.median(xy[:, axis])) if len(xy) else ((x0 + x1) / 2 if axis == 0 else (y0 + y1) / 2)
    big = 1e7
    if axis == 0:
        lo, hi = shapely.box(-big, -big, cut, big), shapely.box(cut, -big, big, big)
    else:
        lo, hi = shapely.box(-big, -big, big, cut), shapely.box(-big, cut, big, big)
    return [poly.intersection(lo), poly.intersection(hi)]


def plan_parts(prep: PreparedViews, zones: list, camera: Camera, allowance_gb: float, budget_text: str,
               halo: float = 0.0, max_pairs: int | None = None) -> tuple[list[UnitTask], list[str], list]:
    """The zones (plan polygons), split until each part's visibility fits ``allowance_gb`` and
    (``max_pairs``) holds at most that many estimated pairs.

    Each constraint point belongs to exactly one part (:func:`owners`); a part's candidate
    views are the initial views made for the model points it holds (and, with ``halo`` > 0,
    for the model points within ``halo`` of it).
    """
    work = [(f"zone {i + 1}", poly) for i, poly in enumerate(zones)] if len(zones) > 1 else [("site", zones[0])]
    cp_xy = prep.cp.points[:, :2]
    tgt_xy = prep.mp.points[np.clip(prep.init.target, 0, None), :2]
    done: list[tuple[str, object]] = []
    while work:
        name, poly = work.pop(0)
        vids, pids = _members(poly, cp_xy, tgt_xy, halo)
        est = estimate_pairs(prep.init.subset(vids), prep.cp.subset(pids), camera, prep.d_max) if len(vids) else 0
        gb = est * _BYTES_PER_PAIR / 1e9
        big = max_pairs is not None and est > max_pairs
        if (gb > allowance_gb or big) and len(vids) > _MIN_PART_VIEWS:
            halves = _split_part(poly, cp_xy[pids])
            work[0:0] = [(f"{name}.{k + 1}", h) for k, h in enumerate(halves) if not h.is_empty]
            continue
        if gb > allowance_gb:
            raise InputError(
                f"{budget_text} is too small: a part of {name.split('.')[0]} with {len(vids)} views needs about "
                f"{gb:.2f} GB of visibility, and splitting it further would leave too few views; give a larger "
                f"{budget_text.split()[0]}", param="memory_budget"
            )
        done.append((name, poly))
    polys = [p for _, p in done]
    owner_p = owners(cp_xy, polys)
    owner_v = owners(tgt_xy, polys)
    tasks = []
    for k, (name, poly) in enumerate(done):
        pids = np.flatnonzero(owner_p == k)
        vids = np.flatnonzero(owner_v == k)
        if halo > 0:  # and the views made for model points within the halo
            vids = np.union1d(vids, _members(poly, cp_xy, tgt_xy, halo)[0])
        tasks.append(UnitTask(name, vids, prep.init.subset(vids), pids, prep.cp.subset(pids)))
    return tasks, [n for n, _ in done], polys


def _members(poly, cp_xy, tgt_xy, halo):
    """Candidate views and constraint points of one prospective part (for its estimate)."""
    import shapely

    pids = np.flatnonzero(shapely.intersects_xy(poly, cp_xy[:, 0], cp_xy[:, 1]))
    area = poly.buffer(halo) if halo > 0 else poly
    vids = np.flatnonzero(shapely.intersects_xy(area, tgt_xy[:, 0], tgt_xy[:, 1]))
    return vids, pids


def _merge(results: list[UnitResult], tasks: list[UnitTask], n_views: int, n_points: int) -> tuple[OptimizeResult, int]:
    """One :class:`OptimizeResult` over the site's initial views and constraint points from the
    parts' results (a view kept by two parts, with a halo, is one view)."""
    active = np.zeros(n_views, dtype=bool)
    step1 = np.zeros(n_views, dtype=bool)
    h = np.zeros(n_points)
    h0 = np.zeros(n_points)
    excluded = np.zeros(n_points, dtype=bool)
    for r, t in zip(results, tasks):
        active[r.kept] = True
        step1[r.step1] = True
        h[t.point_ids] = r.h
        h0[t.point_ids] = r.h_initial
        excluded[t.point_ids] = r.excluded
    pairs = sum(r.pairs for r in results)
    if len(results) == 1:
        return OptimizeResult(active, step1, h, h0, excluded, dict(results[0].stats)), pairs
    stats: dict = {}
    for r in results:
        for k, v in r.stats.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                stats[k] = stats.get(k, 0) + v
    for k, v in list(stats.items()):
        stats[k] = round(v, 3) if isinstance(v, float) else v
    stats["views"] = int(active.sum())
    stats["after_step1"] = int(step1.sum())
    stats["parts"] = len(results)
    return OptimizeResult(active, step1, h, h0, excluded, stats), pairs


def sweep_borders(res: OptimizeResult, task_points: list[np.ndarray], task_views: list[np.ndarray], views: Views,
                  cp: SurfacePoints, shared: UnitShared, t_h: np.ndarray | None = None, fixed: Views | None = None,
                  ) -> tuple[OptimizeResult, dict]:
    """Step 1 once more across the parts' borders, after they merge: the views each part kept
    for its own points, less those that the neighbour parts' views make redundant.

    A part chooses among the views made for its own model points and guards only its own
    constraint points, so along a border both parts keep views for the points there and the
    views of one never count for the other's points.  Here, part by part in order, the views the
    part kept that can see another part's constraint points (both within ``d_max`` in plan:
    visibility reaches ``d_max`` in 3D, never further in plan) are removable, the most
    redundant first (:func:`~.optimize.remove_redundant`), while every constraint point they
    see keeps ``h`` above the floor its part gave it (``t_h``, or a share of its initial ``h``;
    :func:`~.optimize.point_floor`), counting every view still kept within ``d_max`` of it, of
    any part.  One part at a time bounds the memory by a part's kept views, not the site's.

    Parameters
    ----------
    res : OptimizeResult
        the merged result over ``views`` (the site's initial views) and ``cp``
    task_points : list of (n_k,) int
        each part's constraint points (ids into ``cp``)
    task_views : list of (m_k,) int
        the views each part kept (ids into ``views``)
    views : Views
        the initial views ``res.active`` indexes
    cp : SurfacePoints
        the constraint points
    shared : UnitShared
        camera, params, occluder and optimiser options
    t_h : (n_points,) float, optional
        each point's threshold (focus areas), else ``shared.params.t_h``
    fixed : Views, optional
        views there already (a supplementary plan's photos): they count in every ``h`` and are
        never removed

    Returns
    -------
    OptimizeResult
        with the views removed here off ``active`` and ``h`` of the points they saw recomputed
    stats : dict
        ``removable`` (views near a border), ``removed``, ``points`` (constraint points checked,
        summed over the parts)
    """
    from .optimize import point_floor, remove_redundant

    p = shared.params
    reach = float(p.d_max)
    stats = {"removable": 0, "removed": 0, "points": 0}
    if len(task_points) < 2 or not res.active.any():
        return res, stats
    active = res.active.copy()
    h_out = res.h.copy()
    cp_xy = cp.points[:, :2]
    trees = [cKDTree(cp_xy[ids]) if len(ids) else None for ids in task_points]
    opts = shared.optimize or OptimizeOptions()
    th_all = None if t_h is None else np.asarray(t_h, dtype=np.float64)
    for k, own in enumerate(task_views):
        own = np.asarray(own, dtype=np.int64)
        own = own[active[own]]
        if not len(own):
            continue
        xy = views.position[own, :2]
        near = np.zeros(len(own), dtype=bool)
        for j, tree in enumerate(trees):
            if j != k and tree is not None:
                near |= tree.query(xy, distance_upper_bound=reach)[0] <= reach
        if not near.any():
            continue
        removable = own[near]
        # the points those views can see, and every view still kept that can see one of them
        pts = np.flatnonzero(cKDTree(views.position[removable, :2]).query(cp_xy, distance_upper_bound=reach)[0]
                             <= reach)
        kept = np.flatnonzero(active)
        near_pts = cKDTree(cp_xy[pts])
        cand = kept[near_pts.query(views.position[kept, :2], distance_upper_bound=reach)[0] <= reach]
        sub = views.subset(cand)
        n_fixed = 0
        if fixed is not None and len(fixed):
            there = fixed.subset(np.flatnonzero(near_pts.query(fixed.position[:, :2], distance_upper_bound=reach)[0]
                                                <= reach))
            sub, n_fixed = sub.concat(there), len(there)
        vis = compute_visibility(sub, cp.subset(pts), shared.camera, p.d_max, shared.occluder(), p.max_normal_angle)
        h = point_h(vis, None, p)
        th = p.t_h if th_all is None else th_all[pts]
        floor = point_floor(res.h_initial[pts], th, opts.keep_below)
        # what the parts promised holds already; a point below it (one no part's own views
        # lifted) keeps what it has
        floor = np.minimum(floor, np.nextafter(h, -np.inf))
        stay = np.concatenate([~np.isin(cand, removable), np.ones(n_fixed, dtype=bool)])
        left, h1, _ = remove_redundant(vis, p, h, ~res.excluded[pts], np.ones(len(stay), dtype=bool), floor=floor,
                                       fixed=stay)
        left = left[:len(cand)]
        active[cand[~left]] = False
        h_out[pts] = h1
        stats["removable"] += int(len(removable))
        stats["removed"] += int((~left).sum())
        stats["points"] += int(len(pts))
    return OptimizeResult(active, res.step1, h_out, res.h_initial, res.excluded, dict(res.stats)), stats


def _near(views: Views, pts: SurfacePoints, reach: float) -> np.ndarray:
    """Views within plan distance ``reach`` of the points' bounding box (every view that can
    see one of them at distance <= reach)."""
    if len(pts) == 0:
        return np.zeros(0, dtype=np.int64)
    lo = pts.points[:, :2].min(axis=0) - reach
    hi = pts.points[:, :2].max(axis=0) + reach
    xy = views.position[:, :2]
    return np.flatnonzero(np.all((xy >= lo) & (xy <= hi), axis=1))


def evaluate_parts(engine, shared: UnitShared, views: Views, sets: list[SurfacePoints], polys: list,
                   progress=None) -> list[np.ndarray]:
    """h of every point of each of ``sets`` under ``views``, computed per part (the points a
    part owns against the views that can reach them), in the points' order."""
    prog = as_progress(progress)
    tasks, slots, weights = [], [], []
    for si, pts in enumerate(sets):
        own = owners(pts.points[:, :2], polys)
        for k in range(len(polys)):
            idx = np.flatnonzero(own == k)
            if len(idx) == 0:
                continue
            sub = pts.subset(idx)
            vids = _near(views, sub, shared.params.d_max)
            tasks.append(EvalTask(f"part {k + 1}", views.subset(vids), sub))
            slots.append((si, idx))
            weights.append(float(len(idx)) * max(1, len(vids)) ** 0.5)
    out = [np.zeros(len(pts)) for pts in sets]
    if tasks:
        res = engine.map(evaluate_unit, shared, tasks, weights, prog, [t.name for t in tasks])
        for (si, idx), h in zip(slots, res):
            out[si][idx] = h
    return out


def plan_views(site: Site, options: ViewPlanOptions, progress=None, zones: ViewZones | None = None, engine=None,
               takeoffs=None, prepared: PreparedViews | None = None, fixed: Views | None = None) -> ViewPlan:
    """Optimised views for a site; see :class:`ViewPlanOptions`.

    The zones (``zones``) are planned independently (:func:`plan_parts`), each choosing among
    the candidate views they hold; without them the site is one zone and the candidates are
    the initial views.  Each zone is split further when its visibility would exceed its share
    of the memory budget.

    Reachability is settled before the optimisation: an initial view that no route from its
    zone's take-off area reaches inside the area the data covers (across water or a channel,
    :func:`~ovp_planner.core.site.routing.reach_mask`) is dropped and counted as
    ``unreachable`` with the other invalid initial views.

    Parameters
    ----------
    site : Site
    options : ViewPlanOptions
    progress : Progress or callable, optional
        0..100 over the whole plan (with ``prepared``: from where :func:`prepare_views` left it)
    zones : ViewZones, optional
        the zones and their candidate views
        (:func:`~ovp_planner.core.flights.planning.zone_site` on ``prepared.init``); used as
        given, neither zoned nor checked again
    engine : Engine, optional
        runs the parts (:class:`~ovp_planner.core.parallel.Engine`); default in-process
    takeoffs : list of (2,) float, optional
        the user's take-off points (local plan), one for all zones or one per zone
    prepared : PreparedViews, optional
        the points and initial views of :func:`prepare_views` for ``site`` and ``options``
        (made here without it); not modified
    fixed : Views, optional
        views there already (the photos of earlier flights, a supplementary plan): they count
        in every point's ``h`` and are never removed, and the optimiser adds to them only the
        candidates that points below ``t_h`` need (:func:`~.optimize.optimize_views`)

    Returns
    -------
    ViewPlan
        ``report["zoning"]`` holds ``zones.stats`` (None without zones); with ``fixed``,
        ``views`` holds the new views only (none when the fixed views leave nothing to add),
        the levels are those of both together and ``report["supplement"]`` holds the levels
        of the fixed views alone (``levels_existing``, ``levels_existing_by_surface``)

    Raises
    ------
    InputError
        those of :func:`prepare_views`; no initial view reachable from a take-off point, a
        memory budget too small for the site or for a part, no view left after the
        optimisation, or more than :data:`MAX_UNSEEN` of the evaluation points unseen

    Examples
    --------
    One building, the M3E at 5 cm/px, in-process (no engine given):

    >>> import shapely
    >>> from ovp_planner.core.camera import camera_preset
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> options = ViewPlanOptions(camera_preset("M3E"), gsd=0.05)
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=options.resolved_distance())
    >>> plan = plan_views(site, options)
    >>> len(plan.initial), len(plan.views), len(plan.parts), plan.report["zoning"]
    (13, 12, 1, None)
    >>> plan.report["counts"]["evaluation_points"], plan.report["levels"]["I"]["percent"]
    (1507, 74.78)
    >>> [p["part"] for p in plan.report["parts"]], plan.report["engine"]
    (['site'], {'engine': 'in-process'})
    """
    import dataclasses

    from ..parallel import RAM_SHARE, Engine, EngineOptions, peak_rss_mb, total_ram_gb

    opts = options
    prog = as_progress(progress)
    cam = opts.camera
    prep = prepared if prepared is not None else prepare_views(site, opts, prog, fixed=fixed)
    # this plan's own copy: the zoned, reachable candidates and the stages' times go into it
    prep = dataclasses.replace(prep, timings=dict(prep.timings))
    d, disk, d_max, params, mp, cp, ep, init = prep.d, prep.disk, prep.d_max, prep.params, prep.mp, prep.cp, prep.ep, prep.init
    zone = site.zone
    max_agl = opts.views.max_agl if opts.views is not None else None
    timings = prep.timings
    memory: dict[str, float] = {"prepare": peak_rss_mb()}
    own_engine = engine is None
    if own_engine:
        engine = Engine(EngineOptions(workers=0))
    try:
        t = time.perf_counter()
        zoning_stats = None
        if zones is not None:
            # zoned on the initial views (with their candidates moved into their zone's area)
            polygons, init, zoning_stats = list(zones.polygons), zones.views, zones.stats
        else:
            polygons = [site.model.extent]
        init = prep.init = _reachable(site, init, polygons, takeoffs)
        timings["zoning"] = (zones.seconds if zones is not None else 0.0) + time.perf_counter() - t
        budget = float(opts.max_memory_gb) if opts.max_memory_gb is not None else RAM_SHARE * total_ram_gb()
        base = _site_gb(site, prep)
        budget_text = f"{{memory_budget}} {budget:g} GB"

        def parts_for_engine():
            conc = engine.concurrency
            allowance = (budget - base) / conc - (_WORKER_BASE_GB if engine.client is not None else 0.0)
            if allowance <= 0:
                raise InputError(
                    f"{budget_text} is too small: the site itself takes about {base:.2f} GB; give a larger "
                    "{memory_budget}", param="memory_budget")
            return plan_parts(prep, polygons, cam, allowance, budget_text, opts.halo, opts.part_pairs)

        t = time.perf_counter()
        # the parts as one process would run them; a cluster (which holds a part per worker, so
        # less memory per part) starts only for a plan of several parts that gains from it
        tasks, names, polys = parts_for_engine()
        if engine.client is None:
            engine.ensure(prep.est_pairs, parts=len(tasks))
            if engine.client is not None:
                tasks, names, polys = parts_for_engine()
        if fixed is not None:
            for tk in tasks:  # each part gets the existing views that can see its points
                tk.fixed = fixed.subset(_near(fixed, tk.points, d_max))
        if prep.t_h_constraint is not None:
            for tk in tasks:
                tk.t_h = prep.t_h_constraint[tk.point_ids]
        timings["parts"] = time.perf_counter() - t
        # in-process parts reuse the scene of the initial views (workers build their own)
        shared = UnitShared(site.model.vertices, site.model.faces, cam, params, opts.optimize, prep.occluder)
        t = time.perf_counter()
        results = engine.map(optimise_unit, shared, tasks, [max(1.0, len(x.view_ids)) for x in tasks],
                             prog.sub(0.12, 0.9), names)
        timings["optimize_parts"] = time.perf_counter() - t
        res, pairs = _merge(results, tasks, len(init), len(cp))
        if len(tasks) > 1 and (opts.optimize or OptimizeOptions()).border_sweep:
            t = time.perf_counter()
            res, sweep = sweep_borders(res, [tk.point_ids for tk in tasks], [r.kept for r in results], init, cp, shared,
                                       prep.t_h_constraint, fixed)
            res.stats.update({"border_" + k: v for k, v in sweep.items()}, views=int(res.active.sum()))
            timings["border_sweep"] = time.perf_counter() - t
        memory["optimize"] = max([peak_rss_mb()] + [r.peak_rss_mb for r in results])
        timings["visibility"] = sum(r.seconds["visibility"] for r in results)
        timings["optimize"] = sum(r.seconds["optimize"] for r in results)
        final = init.subset(np.nonzero(res.active)[0])
        if len(final) == 0 and fixed is None:
            raise InputError(
                f"no view is left after the optimisation at {_gsd_text(cam, d, opts)} ({d:.1f} m): no constraint point can "
                f"reach {{th}} {params.t_h:g}; give a finer {{gsd}}, a lower {{th}} or a larger {{dmax}}"
            , param="th")
        t = time.perf_counter()
        flown = final if fixed is None else final.concat(fixed)
        h_eval, h_model = evaluate_parts(engine, shared, flown, [ep, mp], polys, prog.sub(0.9, 0.99))
        if fixed is not None:
            (h_existing,) = evaluate_parts(engine, shared, fixed, [ep], polys)
        timings["evaluate"] = time.perf_counter() - t
        memory["evaluate"] = peak_rss_mb()
        engine_info = engine.describe()
    finally:
        if own_engine:
            engine.close()
    unseen = float(np.mean(h_eval <= 0.0)) if len(h_eval) else 1.0
    if unseen > MAX_UNSEEN:
        # Views dropped as unreachable leave their points unseen: then the take-off is the
        # input to change first, and the message says so (issue 20: "says which").
        cut = int(init.stats.get("unreachable", 0) or 0)
        why = (f"; {cut} of the {cut + len(init)} initial views are cut off from the take-off by gaps in the data "
               "(unreachable): give a {takeoff} on their side, or" if cut else "; give")
        raise InputError(
            f"{100 * unseen:.1f} % of the evaluation points are unseen (more than {100 * MAX_UNSEEN:g} %) with "
            f"{len(flown)} views at {_gsd_text(cam, d, opts)} ({d:.1f} m away, {{max_agl}} "
            f"{f'{max_agl:g}' if max_agl is not None else 'none'}, {{margin}} {zone.margin:g}){why} a finer {{gsd}}, "
            "a smaller {margin} or a higher {max_agl}"
        , param="takeoff" if cut else "max_agl")
    prog(1.0)
    parts = [
        {"part": n, "initial_views": len(tk.view_ids), "constraint_points": len(tk.point_ids),
         # the part's views that the sweep over the borders left
         "views": int(res.active[r.kept].sum()),
         "visibility_pairs": r.pairs, "seconds": round(r.seconds["visibility"] + r.seconds["optimize"], 3),
         "peak_rss_mb": r.peak_rss_mb}
        for n, tk, r in zip(names, tasks, results)
    ]

    surf = np.asarray(SURFACES, dtype=object)
    report = {
        "camera": cam.name,
        "gsd_m": round(float(cam.gsd_at(d)), 5),
        "distance_m": round(d, 3),
        "overlap": opts.overlap,
        "disk_m": round(disk, 3),
        "view_spacing_m": round(disk * opts.spacing_factor, 3),
        "t_h": params.t_h,
        "d_max_m": round(d_max, 3),
        "seed": opts.seed,
        "counts": {
            "model_points": len(mp),
            "initial_views": len(init),
            "views": len(final),
            "constraint_points": len(cp),
            "evaluation_points": len(ep),
            "visibility_pairs": int(pairs),
            "estimated_pairs": int(prep.est_pairs),
            "excluded_constraint_points": int(res.excluded.sum()),
        },
        "initial_views": init.stats,
        "optimize": res.stats,
        "levels": level_table(h_eval, params.t_h),
        "levels_by_surface": level_table(h_eval, params.t_h, surf[ep.surface])["by_group"],
        "levels_constraint": level_table(res.h, params.t_h),
        "levels_constraint_by_surface": level_table(res.h, params.t_h, surf[cp.surface])["by_group"],
        "timings_s": {k: round(v, 3) for k, v in timings.items()},
        "parts": parts,
        "zoning": zoning_stats,
        "engine": engine_info,
        "peak_rss_mb": memory,
    }
    if prep.focus is not None:
        from .focus import focus_tables

        report["focus"] = focus_tables(prep.focus, ep, h_eval, params.t_h, surf[ep.surface])
    if fixed is not None:
        report["counts"]["existing_views"] = len(fixed)
        report["supplement"] = {
            "existing_views": len(fixed),
            "new_views": len(final),
            "levels_existing": level_table(h_existing, params.t_h),
            "levels_existing_by_surface": level_table(h_existing, params.t_h, surf[ep.surface])["by_group"],
        }
    return ViewPlan(d, disk, params, mp, init, final, cp, ep, res, h_model, h_eval, report, polys, fixed, prep.focus)




def _reachable(site: Site, init: Views, zones: list, takeoffs) -> Views:
    """``init`` less the views no flight from their zone's take-off area reaches, counted as
    ``unreachable`` in its stats (``init`` itself is not modified); an error when none is left."""
    import dataclasses

    from ..site.routing import reach_mask

    xy = init.position[:, :2]
    keep = reach_mask(site.zone, xy, owners(xy, zones), takeoffs)
    stats = {**init.stats, "unreachable": int((~keep).sum())}
    if not keep.any():
        raise InputError(
            f"none of the {len(init)} initial views can be reached from a take-off point: a gap in the data (water, "
            "a channel) cuts every view off from its zone's take-off area; give a {takeoff} on the views' side",
            param="takeoff")
    if keep.all():
        return dataclasses.replace(init, stats=stats)
    out = init.subset(np.flatnonzero(keep))
    out.stats = stats
    return out


def reevaluate(site: Site, plan: ViewPlan, views: Views, camera: Camera, engine=None) -> ViewPlan:
    """``plan`` with ``views`` (e.g. the views as flown, moved to keep drones apart) and every
    level figure measured again on them; the planned figures stay in ``report["planned"]``."""
    import dataclasses

    from ..parallel import Engine, EngineOptions

    if len(views) != len(plan.views):
        raise InputError(f"re-evaluation needs the same {len(plan.views)} views, got {len(views)}")
    params = plan.params
    shared = UnitShared(site.model.vertices, site.model.faces, camera, params)
    polys = plan.parts or [site.model.extent]
    own = engine is None
    engine = engine or Engine(EngineOptions(workers=0))
    flown = views if plan.fixed is None else views.concat(plan.fixed)
    try:
        h_e, h_m, h_c = evaluate_parts(engine, shared, flown, [plan.evaluation, plan.model_points, plan.constraint], polys)
    finally:
        if own:
            engine.close()
    h = {"evaluation": h_e, "model": h_m, "constraint": h_c}
    surf = np.asarray(SURFACES, dtype=object)
    report = dict(plan.report)
    report["planned"] = {k: plan.report[k] for k in ("levels", "levels_by_surface", "levels_constraint", "levels_constraint_by_surface")}
    report["levels"] = level_table(h["evaluation"], params.t_h)
    report["levels_by_surface"] = level_table(h["evaluation"], params.t_h, surf[plan.evaluation.surface])["by_group"]
    report["levels_constraint"] = level_table(h["constraint"], params.t_h)
    report["levels_constraint_by_surface"] = level_table(h["constraint"], params.t_h, surf[plan.constraint.surface])["by_group"]
    if plan.focus is not None:
        from .focus import focus_tables

        report["planned"]["focus"] = plan.report["focus"]
        report["focus"] = focus_tables(plan.focus, plan.evaluation, h["evaluation"], params.t_h,
                                       surf[plan.evaluation.surface])
    return dataclasses.replace(plan, views=views, h_model=h["model"], h_evaluation=h["evaluation"], report=report)


def _points_z(model, xyz: np.ndarray, coords: bool = False) -> np.ndarray:
    """PointZ geometries in the frame's projected CRS (absolute heights), or with ``coords``
    their ``(n, 3)`` coordinates."""
    import shapely

    ox, oy, oz = model.frame.origin
    p = np.asarray(xyz, dtype=np.float64) + np.array([ox, oy, oz])
    # an object array, not a list: the writer takes it as it is (a list costs 0.4 s per 400k)
    return p if coords else shapely.points(p)


def views_layer(model, views: Views, xyz: bool = False):
    """Views as PointZ with ``heading_deg``, ``pitch_deg``, ``z_m`` and the model point aimed at;
    ``xyz``: the geometries as ``(n, 3)`` coordinates (for :func:`~.io.write_layers`).

    Parameters
    ----------
    model : RoughModel
        whose frame the views are in
    views : Views
    xyz : bool
        the geometries as ``(n, 3)`` float coordinates instead of shapely points

    Returns
    -------
    Layer
        absolute positions in the frame's projected CRS; columns ``view_id``, ``heading_deg``
        (0..360), ``pitch_deg``, ``z_m`` (rounded to 0.001) and ``target``

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.roughmodel import from_footprints
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(0, 0, 20, 10)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> model = from_footprints(fp)
    >>> views = Views(np.array([[10.0, -20.0, 30.0], [10.0, 5.0, 40.0]]),
    ...               np.array([[0.0, 0.6, -0.8], [0.0, 0.0, -1.0]]), np.array([0.0, 359.9996]),
    ...               np.array([-53.13, -90.0]), np.array([4, -1]))
    >>> layer = views_layer(model, views)
    >>> list(layer.columns), len(layer.geometries), layer.geometries[0].has_z
    (['view_id', 'heading_deg', 'pitch_deg', 'z_m', 'target'], 2, True)
    >>> layer.columns["heading_deg"].tolist(), layer.columns["target"].tolist()
    ([0.0, 0.0], [4, -1])
    >>> views_layer(model, views, xyz=True).geometries.shape
    (2, 3)
    """
    from ..site.build import Layer

    # columns as arrays: the layer is written in bulk
    cols = {
        "view_id": np.arange(len(views), dtype=np.int64),
        # rounding may turn 359.9996 into 360.0: wrap after rounding
        "heading_deg": np.round(np.asarray(views.heading_deg, dtype=float), 3) % 360.0,
        "pitch_deg": np.round(np.asarray(views.pitch_deg, dtype=float), 3),
        "z_m": np.round(views.position[:, 2] + model.frame.origin[2], 3),
        "target": np.asarray(views.target, dtype=np.int64),
    }
    return Layer(_points_z(model, views.position, xyz), cols, model.frame.crs.to_wkt())


def points_layer(model, pts: SurfacePoints, h: np.ndarray, t_h: float, xyz: bool = False):
    """Surface points as PointZ with ``h``, ``level`` (I..VI) and ``surface``; ``xyz`` as in
    :func:`views_layer`.

    Parameters
    ----------
    model : RoughModel
        whose frame the points are in
    pts : SurfacePoints
    h : (n,) float
        reconstructability of each point
    t_h : float
        the threshold of level I (:func:`~.levels.levels`)
    xyz : bool
        the geometries as ``(n, 3)`` float coordinates instead of shapely points

    Returns
    -------
    Layer
        columns ``h`` (rounded to 0.0001), ``level``, ``surface`` (``SURFACES``' names) and
        ``building`` (-1 for ground)

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.roughmodel import from_footprints
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(0, 0, 20, 10)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> model = from_footprints(fp)
    >>> pts = evaluation_points(model, 3.0, np.random.default_rng(0), ground_margin=5.0)
    >>> h = np.where(pts.building >= 0, 3.5, 0.0)  # every building point at level I
    >>> layer = points_layer(model, pts, h, t_h=3.0)
    >>> list(layer.columns), len(layer.geometries) == len(pts)
    (['h', 'level', 'surface', 'building'], True)
    >>> sorted(set(layer.columns["level"])), sorted(set(layer.columns["surface"]))
    (['I', 'VI'], ['facade', 'ground', 'roof'])
    """
    from ..site.build import Layer
    from .levels import LEVELS

    lev = levels(h, t_h)
    cols = {
        "h": np.round(np.asarray(h, dtype=float), 4),
        "level": np.asarray(LEVELS, dtype=object)[lev],
        "surface": np.asarray(SURFACES, dtype=object)[pts.surface],
        "building": np.asarray(pts.building, dtype=np.int64),
    }
    return Layer(_points_z(model, pts.points, xyz), cols, model.frame.crs.to_wkt())


__all__ += ["views_layer", "points_layer"]
