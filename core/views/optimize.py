"""View optimisation (paper section 3.3, eq. 8): fewest views, then the best ones.

Step 1 removes the view of maximum redundancy ``r(v)`` (eq. 3) again and again, rolling a
removal back when any constraint point it sees would drop to ``h <= t_h``; a view whose removal
was rolled back is final (``h`` only falls as views go, so it would fail again).  Points that
even all initial views cannot reconstruct (``h <= t_h`` from the start) are excluded from that
constraint and reported; they keep a share of what all views give them instead
(:attr:`OptimizeOptions.keep_below`), so that step 1 does not remove every view of a point
that is hard to reconstruct (a tree, a wall across water) until nothing sees it.  Step 2 visits every kept view and substitutes the neighbouring, similar initial view
(within ``neighbour_radius`` and ``neighbour_angle``) that raises the total ``H`` most while every
constraint point keeps ``h > t_h``.

Then (``rounds``) step 1 runs again on step 2's views and step 2 once more: a substitution
raises ``h`` around its new view, so some views step 1 had to keep are redundant now; step 2
always runs last.

Then (``reseed_rounds``) twice: every third kept view is dropped, views are added greedily
where the points fall short (:func:`add_views`), and steps 1 and 2 run again; a round stands when
it ends with fewer views and the points' margin above ``t_h`` holds.  Step 1 keeps the views its
removal order leaves last; adding into a thinned plan puts views where several points need them.

Both steps update ``h`` incrementally: removing or adding one view touches only the points it
sees, at ``O(sum of their view counts)``.
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

# numba is required; the Python loops below stay as the reference the tests hold the jitted loops
# to (they set ``kernels`` to None)
from .. import kernels
from ..errors import InputError
from ..progress import as_progress
from .reconstructability import (
    ReconParams,
    Visibility,
    addition_gain,
    pair_sum_kernel,
    point_h,
    removal_loss,
)

__all__ = ["OptimizeOptions", "OptimizeResult", "optimize_views", "add_views", "remove_redundant", "substitute_views"]


@dataclass(frozen=True)
class OptimizeOptions:
    #: run step 2 (substitution)
    substitute: bool = True
    #: neighbours of a view for step 2: within this distance (m) ...
    neighbour_radius: float = 8.0
    #: ... and this angle between viewing directions (degrees)
    neighbour_angle_deg: float = 30.0
    #: after step 2, run step 1 again on its views and step 2 again, up to this many times
    #: (0: the paper's single pass).  A substitution raises ``h`` around the new view, so views
    #: that step 1 had to keep become redundant: on the sample campus each round removes 2-4 %
    #: of the views at the same level I; a round that removes nothing ends the loop
    rounds: int = 2
    #: a constraint point that all initial views leave at ``0 < h <= t_h`` keeps ``h`` above this
    #: share of that initial ``h`` (0: no floor, the paper's exclusion).  Without it step 1
    #: removes such a point's views freely, and on a site where many points cannot reach
    #: ``t_h`` (a DSM's trees and walls along water at a coarse view spacing) most end unseen
    keep_below: float = 0.5
    #: after the parts of a site merge, run step 1 once more over the views near their borders
    #: (:func:`~.planning.sweep_borders`): each part keeps views for its own border points, and
    #: the neighbour's views make some of them redundant (the generated 150-building town in two
    #: parts, no reseed rounds: 66 of 1,406 views, level I 99.26 -> 99.18 %)
    border_sweep: bool = True
    #: after the rounds, this many times: drop every third kept view, add views again greedily
    #: where the points fall short (:func:`add_views`), then steps 1 and 2; kept when it ends
    #: with fewer views.  Step 1 removes views one at a time and stops at the first view each
    #: point needs, so the views it keeps are those the removal order left last; adding into
    #: the gaps of a thinned plan puts views where several points need them at once
    reseed_rounds: int = 2
    #: ... and kept only while the share of the constraint points at ``h > 1.25 t_h`` stays within
    #: this of what it was before the first (a plan that only just keeps every point above t_h
    #: loses level I on the points between them: on the small test site a second round saved
    #: 2 of 208 views and cost 1.3 points of level I on the evaluation points, its share fell 2.6
    #: points where the first round's fell 1.0)
    reseed_margin_loss: float = 0.02

    def __post_init__(self) -> None:
        if not (isinstance(self.rounds, (int, np.integer)) and self.rounds >= 0):
            raise InputError(f"{{optimize_rounds}} must be an integer >= 0, got {self.rounds!r}", param="optimize_rounds")
        if not (isinstance(self.reseed_rounds, (int, np.integer)) and self.reseed_rounds >= 0):
            raise InputError(f"{{reseed_rounds}} must be an integer >= 0, got {self.reseed_rounds!r}",
                             param="reseed_rounds")
        if not (0.0 <= float(self.keep_below) < 1.0):
            raise InputError(f"keep_below must be in [0, 1), got {self.keep_below!r}")


@dataclass
class OptimizeResult:
    """Outcome of the two steps.

    Attributes
    ----------
    active : (n_views,) bool
        the optimised views
    step1 : (n_views,) bool
        the views kept by step 1 (before substitution)
    h : (n_points,) float
        reconstructability of the constraint points under ``active``
    h_initial : (n_points,) float
        under all initial views
    excluded : (n_points,) bool
        points no initial view set can reconstruct (``h_initial <= t_h``); those with
        ``h_initial > 0`` kept ``h > keep_below · h_initial``
    """

    active: np.ndarray
    step1: np.ndarray
    h: np.ndarray
    h_initial: np.ndarray
    excluded: np.ndarray
    stats: dict = field(default_factory=dict)


def _floor(floor: np.ndarray | None, guard: np.ndarray, t_h: float) -> np.ndarray:
    """``(n_points,) float``: what each point's ``h`` must stay above; by default ``t_h`` on the
    guarded points and -inf (nothing) on the others."""
    if floor is not None:
        return np.ascontiguousarray(floor, dtype=np.float64)
    return np.where(np.asarray(guard, dtype=bool), float(t_h), -np.inf)


def point_floor(h0: np.ndarray, t_h, keep_below: float) -> np.ndarray:
    """``(n_points,) float``: the floors of :func:`optimize_views`: ``t_h`` where the initial
    ``h0 > t_h``, ``keep_below · h0`` where ``0 < h0 <= t_h`` (when ``keep_below > 0``), else
    -inf; ``t_h`` is one threshold or ``(n_points,)``, one per point."""
    h0 = np.asarray(h0, dtype=np.float64)
    low = np.where((h0 > 0) & (keep_below > 0), keep_below * h0, -np.inf)
    t = np.asarray(t_h, dtype=np.float64)  # one threshold, or one per point
    return np.where(h0 > t, t, low)


def _redundancy(vis: Visibility, v: int, h: np.ndarray, guard: np.ndarray) -> float:
    pts = vis.points_of(v)
    pts = pts[guard[pts]]
    return float(h[pts].min()) if len(pts) else math.inf


#: the pairs of removed views are dropped once fewer than this share of the views is left: the
#: loss loops walk every stored pair of a point, active or not, and after most views are gone
#: that is mostly dead weight (each rebuild is O(nnz), and their sizes fall geometrically)
_SHRINK = 0.6


class _Compacting:
    """The Python loop's visibility restricted to the active views, rebuilt at :data:`_SHRINK`."""

    def __init__(self, vis: Visibility, active: np.ndarray, shrink: float = _SHRINK) -> None:
        self.full = vis
        self.shrink = shrink
        self.vis = vis.subset_views(active) if not active.all() else vis
        self.at = int(active.sum())

    def update(self, active: np.ndarray, n_active: int) -> None:
        if n_active < self.shrink * self.at:
            self.vis = self.full.subset_views(active)
            self.at = n_active

    def redundancy(self, v: int, h: np.ndarray, guard: np.ndarray) -> float:
        return _redundancy(self.vis, v, h, guard)


def remove_redundant(
    vis: Visibility, params: ReconParams, h: np.ndarray, guard: np.ndarray, active: np.ndarray, progress=None,
    floor: np.ndarray | None = None, fixed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, dict]:
    """Step 1 (on copies): returns ``active``, ``h`` and counts.

    The views leave one at a time, the most redundant (highest r(v), eq. 3) first, each only
    when every point it sees keeps ``h`` above its floor.

    Parameters
    ----------
    vis : Visibility
    params : ReconParams
    h : (n_points,) float
        reconstructability under ``active``
    guard : (n_points,) bool
        marks the points that rank the views (r(v), eq. 3)
    active : (n_views,) bool
        the views to start from
    progress : Progress or callable, optional
    floor : (n_points,) float, optional
        what each point's ``h`` must stay above (default: ``t_h`` on ``guard``, -inf elsewhere)
    fixed : (n_views,) bool, optional
        views that are never removed (photos already taken): they stay in every ``h``

    Returns
    -------
    active : (n_views,) bool
        the views kept
    h : (n_points,) float
        reconstructability under them
    stats : dict
        counts: views ``tried``, ``removed``, ``requeued``

    Examples
    --------
    >>> import numpy as np
    >>> from ovp_planner.core.views.reconstructability import ReconParams, Visibility, point_h
    >>> az = np.radians(np.arange(8) * 45.0)  # 8 views around point 0, 45 degrees up
    >>> ray = np.column_stack([np.cos(az), np.sin(az), np.ones(8)])
    >>> vis = Visibility.from_pairs(8, 3, point=[0] * 8 + [1, 1, 2], view=list(range(8)) + [0, 2, 5],
    ...     ray=np.vstack([ray, ray[[0, 2, 5]]]), dist=np.full(11, 30.0), cos_normal=np.full(11, np.sqrt(0.5)))
    >>> params = ReconParams(d_max=60.0, t_h=1.0)
    >>> positions = np.column_stack([30 * np.cos(az), 30 * np.sin(az), np.full(8, 30.0)])
    >>> directions = -ray / np.sqrt(2)
    >>> h = point_h(vis, None, params)
    >>> active, h1, stats = remove_redundant(vis, params, h, h > params.t_h, np.ones(8, dtype=bool))
    >>> active.astype(int).tolist(), round(float(h1[0]), 3), stats["removed"]
    ([0, 0, 0, 0, 1, 1, 1, 1], 1.002, 4)

    With views 4-7 fixed (taken already), step 1 removes among the others only:

    >>> fixed = np.arange(8) >= 4
    >>> active, h1, stats = remove_redundant(vis, params, h, h > params.t_h, np.ones(8, dtype=bool), fixed=fixed)
    >>> active.astype(int).tolist(), stats["removed"]
    ([0, 0, 0, 0, 1, 1, 1, 1], 4)
    """
    active = active.copy()
    h = h.copy()
    floor = _floor(floor, guard, params.t_h)
    table, d_max = params.kernel_args()
    removable = active if fixed is None else active & ~np.asarray(fixed, dtype=bool)
    if kernels is not None:
        return _remove_jitted(vis, params, h, guard, active, progress, floor=floor, removable=removable)
    cv = _Compacting(vis, active)
    heap = [(-cv.redundancy(int(v), h, guard), int(v)) for v in np.nonzero(removable)[0]]
    heapq.heapify(heap)
    tried = removed = stale = 0
    n = len(heap)
    n_active = int(active.sum())
    while heap:
        key, v = heapq.heappop(heap)
        r = cv.redundancy(v, h, guard)
        # h only falls, so a key can only be too high: re-queue with the current value.
        if r < -key - 1e-9:
            heapq.heappush(heap, (-r, v))
            stale += 1
            continue
        tried += 1
        if progress is not None and tried % 64 == 0:
            progress(tried / n)
        pid = cv.vis.points_of(v)
        loss = pair_sum_kernel(*cv.vis.arrays(), pid, v, active, table, d_max)
        new = h[pid] - loss
        if np.any(new <= floor[pid]):
            continue  # rollback: keep v for good
        active[v] = False
        h[pid] = new
        removed += 1
        n_active -= 1
        cv.update(active, n_active)
    return active, h, {"tried": tried, "removed": removed, "requeued": stale}


def _threads() -> int:
    return kernels.threads()  # a function of its own, so tests can pin the count


def _remove_jitted(vis: Visibility, params: ReconParams, h: np.ndarray, guard: np.ndarray, active: np.ndarray,
                   progress=None, shrink: float = _SHRINK, floor: np.ndarray | None = None,
                   removable: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, dict]:
    """:func:`remove_redundant`'s loop in numba, in chunks: between chunks the pairs of removed
    views are dropped (see :data:`_SHRINK`) and progress reported; only ``removable`` views
    (default: every active one) enter the heap.
    The same removals, in the same order, as the Python loop."""
    k = kernels
    table, d_max = params.kernel_args()
    floor = _floor(floor, guard, params.t_h)
    guard = np.ascontiguousarray(guard, dtype=np.bool_)
    packed = k.step1_pairs(vis.ray, vis.dist, vis.cos_normal, vis.view, active, float(d_max))
    indptr, view = vis.indptr, vis.view
    if not active.all():
        packed, indptr, view = k.compact_step1(packed, indptr, view, active)
    indptr_v, pair_ids, view_points = k.by_view(indptr, view, vis.n_views)
    n = int(active.sum())
    ids = np.flatnonzero(active if removable is None else removable)
    hk, hv, size = k.heap_init(ids, indptr_v, view_points, h, guard)
    buf = np.empty(int(np.diff(indptr_v).max()) if vis.n_views else 0)
    counts = np.zeros(3, dtype=np.int64)
    n_active = at = n
    threads = _threads()
    while size > 0:
        stop = int(math.ceil(shrink * at)) if at > 1 else 0
        size, n_active = k.remove_chunk(hk, hv, size, indptr, packed, indptr_v, pair_ids, view_points, h, guard,
                                        floor, active, table, float(d_max), stop, n_active, 64, counts, buf, threads)
        if n_active < shrink * at:
            packed, indptr, view = k.compact_step1(packed, indptr, view, active)
            indptr_v, pair_ids, view_points = k.by_view(indptr, view, vis.n_views)
            at = n_active
        if progress is not None:
            progress(int(counts[0]) / max(n, 1))
    return active, h, {"tried": int(counts[0]), "removed": int(counts[1]), "requeued": int(counts[2])}


def substitute_views(
    vis: Visibility, params: ReconParams, h: np.ndarray, guard: np.ndarray, active: np.ndarray,
    positions: np.ndarray, directions: np.ndarray, options: OptimizeOptions, progress=None,
    floor: np.ndarray | None = None, fixed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, dict]:
    """Step 2: substitute each kept view by the neighbour that raises ``H`` (over ``guard``)
    most while every point keeps ``h > floor`` (see :func:`remove_redundant`).

    Parameters
    ----------
    vis : Visibility
    params : ReconParams
    h : (n_points,) float
        reconstructability under ``active``
    guard : (n_points,) bool
        the points whose ``h`` sums to ``H``
    active : (n_views,) bool
        the views kept by step 1
    positions, directions : (n_views, 3) float
        of all views: a view's neighbours lie within ``options.neighbour_radius`` and
        ``options.neighbour_angle_deg``
    options : OptimizeOptions
    progress : Progress or callable, optional
    floor : (n_points,) float, optional
        as in :func:`remove_redundant`
    fixed : (n_views,) bool, optional
        active views that are never substituted (photos already taken)

    Returns
    -------
    active : (n_views,) bool
    h : (n_points,) float
    stats : dict
        ``substituted`` (views swapped) and ``H_gain``

    Examples
    --------
    >>> import numpy as np
    >>> from ovp_planner.core.views.reconstructability import ReconParams, Visibility, point_h
    >>> az = np.radians(np.arange(8) * 45.0)  # 8 views around point 0, 45 degrees up
    >>> ray = np.column_stack([np.cos(az), np.sin(az), np.ones(8)])
    >>> vis = Visibility.from_pairs(8, 3, point=[0] * 8 + [1, 1, 2], view=list(range(8)) + [0, 2, 5],
    ...     ray=np.vstack([ray, ray[[0, 2, 5]]]), dist=np.full(11, 30.0), cos_normal=np.full(11, np.sqrt(0.5)))
    >>> params = ReconParams(d_max=60.0, t_h=1.0)
    >>> positions = np.column_stack([30 * np.cos(az), 30 * np.sin(az), np.full(8, 30.0)])
    >>> directions = -ray / np.sqrt(2)
    >>> h = point_h(vis, None, params)
    >>> guard = h > params.t_h
    >>> active, h1, _ = remove_redundant(vis, params, h, guard, np.ones(8, dtype=bool))
    >>> active2, h2, stats = substitute_views(vis, params, h1, guard, active, positions, directions,
    ...                                       OptimizeOptions())
    >>> int(active2.sum()), bool(h2[0] > params.t_h), sorted(stats)
    (4, True, ['H_gain', 'substituted'])
    """
    active = active.copy()
    h = h.copy()
    floor = _floor(floor, guard, params.t_h)
    tree = cKDTree(positions)
    cos_lim = math.cos(math.radians(options.neighbour_angle_deg))
    delta = np.zeros(len(h))
    # a fixed view is always active, so it is never a candidate either
    kept = np.nonzero(active if fixed is None else active & ~np.asarray(fixed, dtype=bool))[0]
    omega = []
    for v in kept:
        near = np.asarray(tree.query_ball_point(positions[v], options.neighbour_radius), dtype=np.int64)
        omega.append(near[(~active[near]) & (directions[near] @ directions[v] >= cos_lim)])
    if kernels is not None:
        return _substitute_jitted(vis, params, h, guard, active, kept, omega, progress, floor)
    # Only the kept views and their candidates matter from here on: drop every other pair.
    useful = active.copy()
    for near in omega:
        useful[near] = True
    vis = vis.subset_views(useful)
    swaps = 0
    gain_total = 0.0
    for k, v in enumerate(kept):
        if progress is not None and k % 32 == 0:
            progress(k / max(len(kept), 1))
        near = omega[k]
        near = near[~active[near]]  # an earlier swap may have taken one of them
        if len(near) == 0:
            continue
        pid_v, loss_v = removal_loss(vis, v, active, params)
        g_v = guard[pid_v]
        f_v = floor[pid_v]
        base = h[pid_v] - loss_v
        lost = float(loss_v[g_v].sum())
        active[v] = False
        best, best_gain, best_pid, best_vals = -1, lost + 1e-9, None, None
        for w in near:
            pid_w, gain_w = addition_gain(vis, w, active, params)
            delta[pid_w] = gain_w
            ok = np.all(base + delta[pid_v] > f_v)
            delta[pid_w] = 0.0
            if not ok:
                continue
            gsum = float(gain_w[guard[pid_w]].sum())
            if gsum > best_gain:
                best, best_gain, best_pid, best_vals = int(w), gsum, pid_w, gain_w
        if best < 0:
            active[v] = True
            continue
        h[pid_v] = base
        h[best_pid] += best_vals
        active[best] = True
        swaps += 1
        gain_total += best_gain - lost
    return active, h, {"substituted": swaps, "H_gain": round(gain_total, 3)}


def _substitute_jitted(vis: Visibility, params: ReconParams, h: np.ndarray, guard: np.ndarray, active: np.ndarray,
                       kept: np.ndarray, omega: list[np.ndarray], progress=None, floor: np.ndarray | None = None,
                       ) -> tuple[np.ndarray, np.ndarray, dict]:
    """:func:`substitute_views`'s loop in numba, the candidates of a view scored in parallel:
    the same substitutions, in the same order, as the Python loop."""
    k = kernels
    table, d_max = params.kernel_args()
    floor = _floor(floor, guard, params.t_h)
    guard = np.ascontiguousarray(guard, dtype=np.bool_)
    useful = active.copy()
    for near in omega:
        useful[near] = True
    packed = k.step1_pairs(vis.ray, vis.dist, vis.cos_normal, vis.view, useful, float(d_max))
    packed, indptr, view = k.compact_step1(packed, vis.indptr, vis.view, useful)
    cn = packed[:, 4].copy()
    indptr_v, pair_ids, view_points = k.by_view(indptr, view, vis.n_views)
    row, pair_at, nact = k.active_rows(packed, indptr, view, cn, active)
    near_ptr = np.zeros(len(kept) + 1, dtype=np.int64)
    np.cumsum([len(o) for o in omega], out=near_ptr[1:])
    near = np.concatenate(omega).astype(np.int64) if len(omega) else np.zeros(0, dtype=np.int64)
    widest = int(np.diff(indptr_v).max()) if vis.n_views else 0
    most = int(np.diff(near_ptr).max()) if len(kept) else 0
    gbuf = np.empty((max(most, 1), widest))
    stats = np.zeros(2)
    step = 32
    for k0 in range(0, len(kept), step):
        if progress is not None:
            progress(k0 / max(len(kept), 1))
        k.substitute_rows(k0, min(k0 + step, len(kept)), kept, near_ptr, near, indptr, nact, packed, row, pair_at, cn,
                          indptr_v, pair_ids, view_points, h, guard, floor, active, table, float(d_max), gbuf, stats)
    return active, h, {"substituted": int(stats[0]), "H_gain": round(float(stats[1]), 3)}


def add_views(vis: Visibility, params: ReconParams, h: np.ndarray, floor: np.ndarray, active: np.ndarray,
              candidates: np.ndarray) -> tuple[np.ndarray, np.ndarray, dict]:
    """The views a supplementary plan adds (on copies): from ``active`` (the views there
    already), the candidate that most reduces the points' shortfall below their floors
    (``sum max(0, floor - h)``, each point's gain capped at its own shortfall) joins, again
    and again, until none reduces it; then every candidate that sees a point still at
    ``h <= floor`` joins too (a point no active view sees gains nothing from one new view:
    a reconstructable point needs two), for step 1 to thin out.

    Step 1 alone, from all candidates, keeps the views the points' redundancy leaves last,
    not those that close the gaps between the views there already: on the sample campus with
    every third photo of a plan dropped, it kept 88 % as many new views as were dropped.

    Parameters
    ----------
    vis : Visibility
    params : ReconParams
    h : (n_points,) float
        reconstructability under ``active``
    floor : (n_points,) float
        what each point's ``h`` must rise above (-inf: nothing)
    active : (n_views,) bool
        the views there already
    candidates : (n_views,) bool
        the views that may join

    Returns
    -------
    active : (n_views,) bool
        with the views added
    h : (n_points,) float
        under them
    stats : dict
        ``greedy_added`` and ``added_for_unseen`` (the candidates of points no active view saw)

    Examples
    --------
    8 views around point 0 (``h = 2.79`` under all, 1.0 under four), views 0 and 4 there
    already: four more lift it above ``t_h = 1.5``:

    >>> import numpy as np
    >>> from ovp_planner.core.views.reconstructability import ReconParams, Visibility, point_h
    >>> az = np.radians(np.arange(8) * 45.0)
    >>> ray = np.column_stack([np.cos(az), np.sin(az), np.ones(8)])
    >>> vis = Visibility.from_pairs(8, 1, point=[0] * 8, view=list(range(8)), ray=ray, dist=np.full(8, 30.0),
    ...     cos_normal=np.full(8, np.sqrt(0.5)))
    >>> params = ReconParams(d_max=60.0, t_h=1.5)
    >>> there = np.isin(np.arange(8), [0, 4])
    >>> h = point_h(vis, there, params)
    >>> active, h1, stats = add_views(vis, params, h, np.array([1.5]), there, ~there)
    >>> int(active.sum() - there.sum()), bool(h1[0] > 1.5), stats["added_for_unseen"]
    (4, True, 0)
    """
    active = np.asarray(active, dtype=bool).copy()
    h = np.asarray(h, dtype=np.float64).copy()
    floor = np.asarray(floor, dtype=np.float64)
    # strictly above the floor, as step 1's rollback (h <= floor) has it
    need = np.where(np.isfinite(floor), floor + 1e-6, -np.inf)
    cands = np.flatnonzero(np.asarray(candidates, dtype=bool) & ~active)
    table, d_max = params.kernel_args()
    if kernels is not None:
        k = kernels
        everything = np.ones(vis.n_views, dtype=bool)
        packed = k.step1_pairs(vis.ray, vis.dist, vis.cos_normal, vis.view, everything, float(d_max))
        cn = packed[:, 4].copy()
        indptr_v, pair_ids, view_points = k.by_view(vis.indptr, vis.view, vis.n_views)
        row, pair_at, nact = k.active_rows(packed, vis.indptr, vis.view, cn, active)
        added, _ = k.add_greedy(cands, vis.indptr, nact, packed, row, pair_at, cn, vis.view, indptr_v, pair_ids,
                                view_points, h, need, active, table, float(d_max))
        n_added = len(added)
    else:
        n_added = 0
        while True:
            best, best_s = -1, 1e-12
            for w in cands:
                if active[w]:
                    continue
                pid, gain = addition_gain(vis, int(w), active, params)
                short = need[pid] - h[pid]
                sel = short > 0
                s = float(np.minimum(gain[sel], short[sel]).sum())
                if s > best_s:
                    best, best_s = int(w), s
            if best < 0:
                break
            pid, gain = addition_gain(vis, best, active, params)
            h[pid] += gain
            active[best] = True
            n_added += 1
    short = np.flatnonzero(h <= floor)
    extra = np.zeros(vis.n_views, dtype=bool)
    for p in short:
        extra[vis.view[vis.indptr[p]:vis.indptr[p + 1]]] = True
    extra &= np.asarray(candidates, dtype=bool) & ~active
    if extra.any():
        active |= extra
    # once more from scratch: the incremental sums drift by rounding
    h = point_h(vis, active, params)
    return active, h, {"greedy_added": int(n_added), "added_for_unseen": int(extra.sum())}


def optimize_views(
    vis: Visibility, params: ReconParams, positions: np.ndarray, directions: np.ndarray,
    options: OptimizeOptions | None = None, progress=None, fixed: np.ndarray | None = None,
    t_h: np.ndarray | None = None,
) -> OptimizeResult:
    """Both steps on a visibility of constraint points.

    Parameters
    ----------
    vis : Visibility
        initial views x constraint points
    params : ReconParams
        ``t_h`` is what every point that the initial views reconstruct keeps
    positions, directions : (n_views, 3) float
        of the initial views, for step 2's neighbourhoods
    options : OptimizeOptions, optional
    progress : Progress or callable, optional
    fixed : (n_views,) bool, optional
        views that are there already (the photos of an earlier flight): in every point's ``h``
        from start to end, never removed nor substituted; the optimiser chooses among the others
    t_h : (n_points,) float, optional
        each point's own threshold instead of ``params.t_h`` (focus areas)

    Returns
    -------
    OptimizeResult
        with ``fixed``: ``active`` and ``step1`` mark the other views kept (no fixed one), ``h``
        is under them and the fixed views together

    Examples
    --------
    8 views around point 0 (``h = 2.79``), two of them see point 1 (``h = 0.039``, below
    ``t_h``: excluded, but it keeps half its ``h``), one sees point 2:

    >>> import numpy as np
    >>> from ovp_planner.core.views.reconstructability import ReconParams, Visibility, point_h
    >>> az = np.radians(np.arange(8) * 45.0)  # 8 views around point 0, 45 degrees up
    >>> ray = np.column_stack([np.cos(az), np.sin(az), np.ones(8)])
    >>> vis = Visibility.from_pairs(8, 3, point=[0] * 8 + [1, 1, 2], view=list(range(8)) + [0, 2, 5],
    ...     ray=np.vstack([ray, ray[[0, 2, 5]]]), dist=np.full(11, 30.0), cos_normal=np.full(11, np.sqrt(0.5)))
    >>> params = ReconParams(d_max=60.0, t_h=1.0)
    >>> positions = np.column_stack([30 * np.cos(az), 30 * np.sin(az), np.full(8, 30.0)])
    >>> directions = -ray / np.sqrt(2)
    >>> result = optimize_views(vis, params, positions, directions)
    >>> result.active.astype(int).tolist(), result.h.round(3).tolist()
    ([1, 0, 1, 0, 0, 1, 1, 1], [1.046, 0.039, 0.0])
    >>> result.excluded.tolist(), result.stats["views"]
    ([False, True, True], 5)

    Views 0, 2 and 4 taken already (fixed): views 1 and 3 bring point 0 above ``t_h``:

    >>> fixed = np.isin(np.arange(8), [0, 2, 4])
    >>> result = optimize_views(vis, params, positions, directions, fixed=fixed)
    >>> result.active.astype(int).tolist(), result.stats["views"], result.stats["fixed_views"]
    ([0, 1, 0, 1, 0, 0, 0, 0], 2, 3)
    >>> bool(result.h[0] > params.t_h)
    True
    """
    opts = options or OptimizeOptions()
    prog = as_progress(progress)
    active = np.ones(vis.n_views, dtype=bool)
    fixed = None if fixed is None else np.asarray(fixed, dtype=bool)
    th = params.t_h if t_h is None else np.asarray(t_h, dtype=np.float64)
    t0 = time.perf_counter()
    h0 = point_h(vis, active, params)
    h0_s = time.perf_counter() - t0
    prog(0.05)
    excluded = h0 <= th
    guard = ~excluded
    floor = point_floor(h0, th, opts.keep_below)
    t0 = time.perf_counter()
    h_start, added = h0, {}
    if fixed is not None:
        # a supplement: what the fixed views lack, added to them, is where step 1 starts
        active, h_start, added = add_views(vis, params, point_h(vis, fixed, params), floor, fixed, ~fixed)
    step1, h1, s1 = remove_redundant(vis, params, h_start, guard, active, prog.sub(0.05, 0.8), floor, fixed)
    stats = {"initial_views": int(vis.n_views), "after_step1": int(step1.sum()), **added, **s1}
    stats["step1_s"] = round(time.perf_counter() - t0, 3)
    final, h2 = step1, h1
    if opts.substitute:
        t0 = time.perf_counter()
        rounds = int(opts.rounds)
        span = 0.2 / (2 * rounds + 1)  # progress: the substitutions and the re-runs of step 1
        swaps, gain, removed, done = 0, 0.0, 0, 0
        for k in range(rounds + 1):
            at = 0.8 + 2 * k * span
            final, h2, s2 = substitute_views(vis, params, h2, guard, final, positions, directions, opts,
                                             prog.sub(at, at + span), floor, fixed)
            swaps += s2["substituted"]
            gain += s2["H_gain"]
            if k == rounds or s2["substituted"] == 0:
                break  # the last round (or nothing moved, so step 1 would find nothing new)
            again, h3, sr = remove_redundant(vis, params, h2, guard, final, prog.sub(at + span, at + 2 * span), floor,
                                             fixed)
            done += 1
            if sr["removed"] == 0:
                break  # the substituted views stand: step 2 ran last
            removed += sr["removed"]
            final, h2 = again, h3
        stats.update({"substituted": swaps, "H_gain": round(gain, 3), "rounds": done, "removed_in_rounds": removed})
        stats["step2_s"] = round(time.perf_counter() - t0, 3)
    reseeded = 0
    th_g = np.broadcast_to(np.asarray(th, dtype=np.float64), h2.shape)[guard]

    def margin_share(h: np.ndarray) -> float:
        return float(np.mean(h[guard] > 1.25 * th_g)) if guard.any() else 1.0

    share0 = margin_share(h2)
    for k in range(int(opts.reseed_rounds)):
        t0 = time.perf_counter()
        movable = final if fixed is None else final & ~fixed
        ids = np.flatnonzero(movable)
        if len(ids) < 3:
            break
        thin = final.copy()
        thin[ids[np.arange(len(ids)) % 3 == k % 3]] = False
        cand = ~thin if fixed is None else ~thin & ~fixed
        again, h3, _ = add_views(vis, params, point_h(vis, thin, params), floor, thin, cand)
        again, h3, _ = remove_redundant(vis, params, h3, guard, again, None, floor, fixed)
        if opts.substitute:
            again, h3, _ = substitute_views(vis, params, h3, guard, again, positions, directions, opts, None, floor,
                                            fixed)
        if (int(again.sum()) < int(final.sum()) and np.all(h3[guard] > floor[guard])
                and margin_share(h3) >= share0 - opts.reseed_margin_loss):
            reseeded += int(final.sum()) - int(again.sum())
            final, h2 = again, h3
        stats["reseed_s"] = round(stats.get("reseed_s", 0.0) + time.perf_counter() - t0, 3)
    stats["reseed_removed"] = reseeded
    if fixed is not None:
        final, step1 = final & ~fixed, step1 & ~fixed
        stats["initial_views"] = int((~fixed).sum())
        stats["after_step1"] = int(step1.sum())
        stats["fixed_views"] = int(fixed.sum())
    stats["views"] = int(final.sum())
    stats["excluded_points"] = int(excluded.sum())
    stats["floored_points"] = int((excluded & (floor > -np.inf)).sum())
    stats["h_initial_s"] = round(h0_s, 3)
    stats["H"] = round(float(h2[guard].sum()), 3)
    prog(1.0)
    return OptimizeResult(final, step1, h2, h0, excluded, stats)
