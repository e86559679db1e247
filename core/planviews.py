"""View planning end to end: model points -> initial views -> visibility -> optimisation ->
evaluation on independent points (paper sections 2, 3.2 and 3.3)."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from .camera import Camera
from .errors import InputError
from .evaluate import level_table, levels
from .optimize import OptimizeOptions, OptimizeResult, optimize_views
from .progress import as_progress
from .reconstructability import ReconParams, Visibility, point_h
from .sampling import SURFACES, SurfacePoints, constraint_points, evaluation_points, model_points
from .site import Site
from .viewpoints import ViewOptions, Views, camera_axes, initial_views
from .visibility import Occluder, compute_visibility

__all__ = ["ViewPlanOptions", "ViewPlan", "plan_views", "estimate_pairs", "Visibility"]

# Bytes per stored visibility pair: point/view ids, ray (3 float32), distance, cosine, plus the
# sort and by-view index built from them.
_BYTES_PER_PAIR = 64


@dataclass(frozen=True)
class ViewPlanOptions:
    """Parameters of view planning (defaults: the paper's test site 1 with a DJI P1)."""

    camera: Camera
    #: target ground sampling distance (m/px); ignored when ``distance`` is given
    gsd: float | None = 0.01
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
    #: constraint points on open ground about this far apart (m); None = constraint_spacing
    ground_constraint_spacing: float | None = 4.0
    #: evaluation points: one per this spacing squared (m)
    evaluation_spacing: float = 1.5
    #: ground within this plan distance of a building is sampled (m)
    ground_margin: float = 20.0
    #: memory the visibility may take (GB), checked by an estimate before allocating
    max_memory_gb: float = 8.0
    views: ViewOptions = field(default_factory=ViewOptions)
    optimize: OptimizeOptions | None = None

    def resolved_distance(self) -> float:
        if self.distance is not None:
            if not self.distance > 0:
                raise InputError(f"--distance must be > 0 m, got {self.distance}")
            return float(self.distance)
        if self.gsd is None or not self.gsd > 0:
            raise InputError(f"--gsd must be > 0 m/px, got {self.gsd}")
        return self.camera.distance_for_gsd(self.gsd)


@dataclass
class ViewPlan:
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


def estimate_pairs(views: Views, pts: SurfacePoints, camera: Camera, d_max: float, samples: int = 64, seed: int = 0) -> int:
    """Visibility pairs before occlusion, extrapolated from a sample of views (no ray casting)."""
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
    return f"--gsd {opts.gsd:g}" if opts.distance is None and opts.gsd is not None else f"--distance {d:g}"


def plan_views(site: Site, options: ViewPlanOptions, progress=None) -> ViewPlan:
    """Optimised views for a site; see :class:`ViewPlanOptions`."""
    opts = options
    prog = as_progress(progress)
    cam = opts.camera
    d = opts.resolved_distance()
    disk = float(cam.disk_size(d, opts.overlap))
    zone = site.zone
    if d <= zone.margin:
        raise InputError(
            f"GSD {cam.gsd_at(d) * 100:.2f} cm needs a viewing distance of {d:.1f} m, inside the "
            f"safe-flying zone's {zone.margin:.1f} m margin; give a coarser --gsd or a smaller --margin"
        )
    max_agl = opts.views.max_agl if opts.views is not None else None
    if max_agl is not None and d > 4.0 * max_agl + zone.margin:
        # nadir views far above the ceiling, and the facade views farther out than any site reaches
        raise InputError(
            f"at {_gsd_text(cam, d, opts)} the camera is {d:,.0f} m away, above --max-agl {max_agl:g}; give a finer "
            "--gsd (or --distance), or raise --max-agl"
        )
    d_max = float(opts.d_max) if opts.d_max is not None else 2.0 * d
    if not d_max > 0:
        raise InputError(f"--dmax must be > 0 m, got {d_max}")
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
    t = time.perf_counter()
    init = initial_views(mp, zone, cam, d, occ.occluded, opts.views, prog.sub(0.05, 0.12))
    timings["initial_views"] = time.perf_counter() - t
    if len(init) == 0:
        raise InputError(
            f"no valid initial view: every view at {d:.1f} m is inside the safe-flying zone, above "
            "the maximum height or outside the gimbal range; change --gsd/--distance or --margin"
        )

    est = estimate_pairs(init, cp, cam, d_max, seed=int(seeds[3]))
    need_gb = est * _BYTES_PER_PAIR / 1e9
    if need_gb > opts.max_memory_gb:
        raise InputError(
            f"view budget too large: about {est / 1e6:.0f} M visibility pairs ({len(init)} views x "
            f"{len(cp)} constraint points) need about {need_gb:.1f} GB, more than the "
            f"{opts.max_memory_gb:g} GB allowed; use a coarser --gsd or --overlap, a larger "
            "--constraint-spacing, or raise --max-memory-gb"
        )

    t = time.perf_counter()
    vis = compute_visibility(init, cp, cam, d_max, occ, params.max_normal_angle, progress=prog.sub(0.12, 0.4))
    timings["visibility"] = time.perf_counter() - t
    t = time.perf_counter()
    res = optimize_views(vis, params, init.position, init.direction, opts.optimize, prog.sub(0.4, 0.9))
    timings["optimize"] = time.perf_counter() - t
    final = init.subset(np.nonzero(res.active)[0])
    if len(final) == 0:
        raise InputError(
            f"no view is left after the optimisation at {_gsd_text(cam, d, opts)} ({d:.1f} m): no constraint point can "
            f"reach --th {params.t_h:g}; give a finer --gsd, a lower --th or a larger --dmax"
        )

    t = time.perf_counter()
    all_final = np.ones(len(final), dtype=bool)
    vis_e = compute_visibility(final, ep, cam, d_max, occ, params.max_normal_angle, progress=prog.sub(0.9, 0.97))
    h_eval = point_h(vis_e, all_final, params)
    vis_m = compute_visibility(final, mp, cam, d_max, occ, params.max_normal_angle)
    h_model = point_h(vis_m, all_final, params)
    timings["evaluate"] = time.perf_counter() - t
    unseen = float(np.mean(h_eval <= 0.0)) if len(h_eval) else 1.0
    if unseen > MAX_UNSEEN:
        raise InputError(
            f"{100 * unseen:.1f} % of the evaluation points are unseen (more than {100 * MAX_UNSEEN:g} %) with "
            f"{len(final)} views at {_gsd_text(cam, d, opts)} ({d:.1f} m away, --max-agl "
            f"{f'{max_agl:g}' if max_agl is not None else 'none'}, --margin {zone.margin:g}); give a finer --gsd, a "
            "smaller --margin or a higher --max-agl"
        )
    prog(1.0)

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
            "visibility_pairs": int(vis.nnz),
            "excluded_constraint_points": int(res.excluded.sum()),
        },
        "initial_views": init.stats,
        "optimize": res.stats,
        "levels": level_table(h_eval, params.t_h),
        "levels_by_surface": level_table(h_eval, params.t_h, surf[ep.surface])["by_group"],
        "levels_constraint": level_table(res.h, params.t_h),
        "levels_constraint_by_surface": level_table(res.h, params.t_h, surf[cp.surface])["by_group"],
        "timings_s": {k: round(v, 3) for k, v in timings.items()},
    }
    return ViewPlan(d, disk, params, mp, init, final, cp, ep, res, h_model, h_eval, report)




def reevaluate(site: Site, plan: ViewPlan, views: Views, camera: Camera) -> ViewPlan:
    """``plan`` with ``views`` (e.g. the views as flown, moved to keep drones apart) and every
    level figure measured again on them; the planned figures stay in ``report["planned"]``."""
    import dataclasses

    if len(views) != len(plan.views):
        raise InputError(f"re-evaluation needs the same {len(plan.views)} views, got {len(views)}")
    params = plan.params
    occ = Occluder(site.model.vertices, site.model.faces)
    every = np.ones(len(views), dtype=bool)
    h = {}
    for key, pts in (("evaluation", plan.evaluation), ("model", plan.model_points), ("constraint", plan.constraint)):
        vis = compute_visibility(views, pts, camera, params.d_max, occ, params.max_normal_angle)
        h[key] = point_h(vis, every, params)
    surf = np.asarray(SURFACES, dtype=object)
    report = dict(plan.report)
    report["planned"] = {k: plan.report[k] for k in ("levels", "levels_by_surface", "levels_constraint", "levels_constraint_by_surface")}
    report["levels"] = level_table(h["evaluation"], params.t_h)
    report["levels_by_surface"] = level_table(h["evaluation"], params.t_h, surf[plan.evaluation.surface])["by_group"]
    report["levels_constraint"] = level_table(h["constraint"], params.t_h)
    report["levels_constraint_by_surface"] = level_table(h["constraint"], params.t_h, surf[plan.constraint.surface])["by_group"]
    return dataclasses.replace(plan, views=views, h_model=h["model"], h_evaluation=h["evaluation"], report=report)


def _points_z(model, xyz: np.ndarray) -> list:
    """PointZ geometries in the frame's projected CRS (absolute heights)."""
    import shapely

    ox, oy, oz = model.frame.origin
    return list(shapely.points(xyz + np.array([ox, oy, oz])))


def views_layer(model, views: Views):
    """Views as PointZ with ``heading_deg``, ``pitch_deg``, ``z_m`` and the model point aimed at."""
    from .site import Layer

    # columns as arrays: the layer is written in bulk
    cols = {
        "view_id": np.arange(len(views), dtype=np.int64),
        # rounding may turn 359.9996 into 360.0: wrap after rounding
        "heading_deg": np.round(np.asarray(views.heading_deg, dtype=float), 3) % 360.0,
        "pitch_deg": np.round(np.asarray(views.pitch_deg, dtype=float), 3),
        "z_m": np.round(views.position[:, 2] + model.frame.origin[2], 3),
        "target": np.asarray(views.target, dtype=np.int64),
    }
    return Layer(_points_z(model, views.position), cols, model.frame.crs.to_wkt())


def points_layer(model, pts: SurfacePoints, h: np.ndarray, t_h: float):
    """Surface points as PointZ with ``h``, ``level`` (I..VI) and ``surface``."""
    from .evaluate import LEVELS
    from .site import Layer

    lev = levels(h, t_h)
    cols = {
        "h": np.round(np.asarray(h, dtype=float), 4),
        "level": np.asarray(LEVELS, dtype=object)[lev],
        "surface": np.asarray(SURFACES, dtype=object)[pts.surface],
        "building": np.asarray(pts.building, dtype=np.int64),
    }
    return Layer(_points_z(model, pts.points), cols, model.frame.crs.to_wkt())


__all__ += ["views_layer", "points_layer"]
