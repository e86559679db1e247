"""numba kernels of the sampling and optimisation loops (imported only when numba is there)."""

from __future__ import annotations

import math

import numba
import numpy as np

#: two points conflict in the Poisson disk only when their normals' dot product exceeds this
#: (:func:`ovp_planner.core.views.sampling.poisson_disk`): perpendicular faces (two walls at a
#: corner, a wall and the ground) come out of a reprojection with dot products of +-1e-10,
#: whose sign would otherwise decide which samples survive
SAME_SIDE_DOT = 1e-6


def threads() -> int:
    """How many threads the parallel kernels may use (numba's setting, ``NUMBA_NUM_THREADS``)."""
    return int(numba.get_num_threads())


@numba.njit(cache=True, nogil=True)
def greedy_mis(order, indptr, nbr):
    """Greedy maximal independent set visiting nodes in ``order``; sorted kept indices."""
    n = order.shape[0]
    removed = np.zeros(n, dtype=np.bool_)
    keep = np.empty(n, dtype=np.int64)
    k = 0
    for j in range(n):
        i = order[j]
        if removed[i]:
            continue
        keep[k] = i
        k += 1
        for e in range(indptr[i], indptr[i + 1]):
            removed[nbr[e]] = True
    return np.sort(keep[:k])


@numba.njit(cache=True, nogil=True)
def poisson_darts(P, N, order, radius, sorted_idx, cell_keys, cell_start, lo, ny, nz):
    """Greedy Poisson-disk subset by dart throwing in ``order`` over a hash grid of cell size
    ``radius``: a point is kept when no kept point on the same side of the surface (normals
    at an acute angle) is within ``radius``; the same set as the greedy maximal independent
    set of that conflict graph visited in ``order`` (:func:`greedy_mis`), without the graph.
    ``sorted_idx`` lists the points by cell; ``cell_keys``/``cell_start`` give each occupied
    cell's run.  Returns the kept indices, sorted."""
    n = order.shape[0]
    kept = np.zeros(n, dtype=np.bool_)
    r2 = radius * radius
    nk = cell_keys.shape[0]
    for jj in range(n):
        i = order[jj]
        cx = np.int64(math.floor((P[i, 0] - lo[0]) / radius))
        cy = np.int64(math.floor((P[i, 1] - lo[1]) / radius))
        cz = np.int64(math.floor((P[i, 2] - lo[2]) / radius))
        free = True
        for dx in range(-1, 2):
            if not free:
                break
            for dy in range(-1, 2):
                if not free:
                    break
                for dz in range(-1, 2):
                    x, y, z = cx + dx, cy + dy, cz + dz
                    if y < 0 or y >= ny or z < 0 or z >= nz or x < 0:
                        continue
                    key = (x * ny + y) * nz + z
                    c = np.searchsorted(cell_keys, key)
                    if c >= nk or cell_keys[c] != key:
                        continue
                    for e in range(cell_start[c], cell_start[c + 1]):
                        j = sorted_idx[e]
                        if not kept[j]:
                            continue
                        ddx = P[i, 0] - P[j, 0]
                        ddy = P[i, 1] - P[j, 1]
                        ddz = P[i, 2] - P[j, 2]
                        if ddx * ddx + ddy * ddy + ddz * ddz <= r2 and (
                            N[i, 0] * N[j, 0] + N[i, 1] * N[j, 1] + N[i, 2] * N[j, 2] > SAME_SIDE_DOT
                        ):
                            free = False
                            break
                    if not free:
                        break
        if free:
            kept[i] = True
    return np.flatnonzero(kept)


@numba.njit(cache=True, nogil=True, fastmath=True)
def _frustum_view(v, P, N, pos, fwd, right, up, tx, ty, d_max, cos_max, cell_start, cell_pts, gx0, gy0, gcell, gnx, gny, out_p, out_d, out_r, out_c, k):
    """Pairs of view ``v`` with the points in its FOV, d_max and normal cone; fills from ``k``.

    Only the grid cells under the view's pyramid (apex at the view, base at depth d_max, which
    holds every point within d_max inside the FOV) are searched."""
    px, py, pz = pos[v, 0], pos[v, 1], pos[v, 2]
    d2max = d_max * d_max
    xlo = xhi = px
    ylo = yhi = py
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            cx = px + d_max * (fwd[v, 0] + sx * tx * right[v, 0] + sy * ty * up[v, 0])
            cy = py + d_max * (fwd[v, 1] + sx * tx * right[v, 1] + sy * ty * up[v, 1])
            xlo = min(xlo, cx)
            xhi = max(xhi, cx)
            ylo = min(ylo, cy)
            yhi = max(yhi, cy)
    xlo = max(xlo, px - d_max)
    xhi = min(xhi, px + d_max)
    ylo = max(ylo, py - d_max)
    yhi = min(yhi, py + d_max)
    ix0 = max(int((xlo - gx0) // gcell), 0)
    ix1 = min(int((xhi - gx0) // gcell), gnx - 1)
    iy0 = max(int((ylo - gy0) // gcell), 0)
    iy1 = min(int((yhi - gy0) // gcell), gny - 1)
    n = 0
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * gnx + ix
            for e in range(cell_start[c], cell_start[c + 1]):
                p = cell_pts[e]
                dx = P[p, 0] - px
                dy = P[p, 1] - py
                dz = P[p, 2] - pz
                d2 = dx * dx + dy * dy + dz * dz
                if d2 > d2max or d2 == 0.0:
                    continue
                z = dx * fwd[v, 0] + dy * fwd[v, 1] + dz * fwd[v, 2]
                if z <= 0.0:
                    continue
                x = dx * right[v, 0] + dy * right[v, 1] + dz * right[v, 2]
                if abs(x) > z * tx:
                    continue
                y = dx * up[v, 0] + dy * up[v, 1] + dz * up[v, 2]
                if abs(y) > z * ty:
                    continue
                d = np.sqrt(d2)
                # the ray runs from the point to the camera: minus (dx, dy, dz)
                cn = -(dx * N[p, 0] + dy * N[p, 1] + dz * N[p, 2]) / d
                if cn < cos_max:
                    continue
                if out_p.shape[0] > 0:
                    out_p[k + n] = p
                    out_d[k + n] = d
                    out_r[k + n, 0] = -dx / d
                    out_r[k + n, 1] = -dy / d
                    out_r[k + n, 2] = -dz / d
                    out_c[k + n] = cn
                n += 1
    return n


@numba.njit(cache=True, nogil=True, parallel=True)
def frustum_pairs(P, N, pos, fwd, right, up, tx, ty, d_max, cos_max, cell_start, cell_pts, gx0, gy0, gcell, gnx, gny, nt):
    """All (point, view) pairs that pass distance, FOV and normal tests, grouped by view.

    Two passes (count, then fill) over a grid of cells, parallel over views.  Returns point
    ids, view ids, distances, unit rays point->view and normal cosines.
    """
    nv = pos.shape[0]
    counts = np.zeros(nv, dtype=np.int64)
    e_p = np.zeros(0, dtype=np.int64)
    e_d = np.zeros(0, dtype=np.float32)
    e_r = np.zeros((0, 3), dtype=np.float32)
    e_c = np.zeros(0, dtype=np.float32)
    # views dealt round-robin to the ``nt`` parts: neighbours (alike in work) go apart
    for c in numba.prange(nt):
        for v in range(c, nv, nt):
            counts[v] = _frustum_view(v, P, N, pos, fwd, right, up, tx, ty, d_max, cos_max, cell_start, cell_pts,
                                      gx0, gy0, gcell, gnx, gny, e_p, e_d, e_r, e_c, 0)
    offs = np.zeros(nv + 1, dtype=np.int64)
    for v in range(nv):
        offs[v + 1] = offs[v] + counts[v]
    total = offs[nv]
    out_p = np.empty(total, dtype=np.int64)
    out_d = np.empty(total, dtype=np.float32)
    out_r = np.empty((total, 3), dtype=np.float32)
    out_c = np.empty(total, dtype=np.float32)
    for c in numba.prange(nt):
        for v in range(c, nv, nt):
            _frustum_view(v, P, N, pos, fwd, right, up, tx, ty, d_max, cos_max, cell_start, cell_pts,
                          gx0, gy0, gcell, gnx, gny, out_p, out_d, out_r, out_c, offs[v])
    out_v = np.empty(total, dtype=np.int64)
    for v in numba.prange(nv):
        for e in range(offs[v], offs[v + 1]):
            out_v[e] = v
    return out_p, out_v, out_d, out_r, out_c


@numba.njit(cache=True, nogil=True, parallel=True)
def ray_starts(P, pi, ray, dist, off, a, b):
    """Origins ``P[pi] + off * ray`` and lengths ``dist - 2 off`` of the occlusion rays of the
    pairs ``a:b`` (float32, as Embree takes them)."""
    n = b - a
    origin = np.empty((n, 3), dtype=np.float32)
    tmax = np.empty(n, dtype=np.float32)
    for i in numba.prange(n):
        e = a + i
        p = pi[e]
        for c in range(3):
            origin[i, c] = P[p, c] + off * ray[e, c]
        tmax[i] = dist[e] - 2.0 * off
    return origin, tmax


@numba.njit(cache=True, nogil=True)
def pairs_to_csr(pi, vi, dist, ray, cosn, keep, n_points):
    """The kept pairs by point (a stable counting sort: views keep their order within a point):
    ``indptr, view (int32), ray, dist, cos_normal`` of :class:`~.reconstructability.Visibility`."""
    indptr = np.zeros(n_points + 1, dtype=np.int64)
    for e in range(len(pi)):
        if keep[e]:
            indptr[pi[e] + 1] += 1
    for p in range(n_points):
        indptr[p + 1] += indptr[p]
    nnz = indptr[n_points]
    view = np.empty(nnz, dtype=np.int32)
    r = np.empty((nnz, 3), dtype=np.float32)
    d = np.empty(nnz, dtype=np.float32)
    c = np.empty(nnz, dtype=np.float32)
    at = indptr[:-1].copy()
    for e in range(len(pi)):
        if keep[e]:
            k = at[pi[e]]
            at[pi[e]] += 1
            view[k] = vi[e]
            r[k, 0] = ray[e, 0]
            r[k, 1] = ray[e, 1]
            r[k, 2] = ray[e, 2]
            d[k] = dist[e]
            c[k] = cosn[e]
    return indptr, view, r, d, c


@numba.njit(cache=True, nogil=True, inline="always")
def _before(hk, hv, i, j):
    """Heap order of entries i, j: by key, ties by view id (as Python's heapq on tuples)."""
    return hk[i] < hk[j] or (hk[i] == hk[j] and hv[i] < hv[j])


@numba.njit(cache=True, nogil=True)
def heap_push(hk, hv, size, key, v):
    i = size
    hk[i] = key
    hv[i] = v
    while i > 0:
        parent = (i - 1) // 2
        if _before(hk, hv, i, parent):
            hk[i], hk[parent] = hk[parent], hk[i]
            hv[i], hv[parent] = hv[parent], hv[i]
            i = parent
        else:
            break
    return size + 1


@numba.njit(cache=True, nogil=True)
def heap_pop(hk, hv, size):
    """Remove the first entry; returns (key, view, new size)."""
    key, v = hk[0], hv[0]
    size -= 1
    hk[0], hv[0] = hk[size], hv[size]
    i = 0
    while True:
        a, b, m = 2 * i + 1, 2 * i + 2, i
        if a < size and _before(hk, hv, a, m):
            m = a
        if b < size and _before(hk, hv, b, m):
            m = b
        if m == i:
            break
        hk[i], hk[m] = hk[m], hk[i]
        hv[i], hv[m] = hv[m], hv[i]
        i = m
    return key, v, size


@numba.njit(cache=True, nogil=True, fastmath=True)
def _w13(dot, table):
    n = table.shape[0] - 1
    x = 0.5 - 0.5 * dot
    x = min(max(x, 0.0), 1.0)
    f = math.sqrt(x) * n  # the table is uniform in sin(alpha / 2)
    i = min(int(f), n - 1)
    return table[i] + (f - i) * (table[i + 1] - table[i])


#: columns of the packed pairs of step 1: the ray (x, y, z), the distance and the clamped cosine
STEP1_COLUMNS = 5


@numba.njit(cache=True, nogil=True)
def step1_pairs(ray, dist, cos_normal, view, active, d_max):
    """``(nnz, 5) float32`` rows ``x, y, z, dist, cn`` for :func:`remove_chunk`.

    One row per pair, so that a point's pairs are one contiguous stream (the loss loop is
    memory-bound: five separate arrays ran 10-20 % slower).  ``cn`` is the normal cosine, set to
    0 for pairs that cannot give q > 0 (inactive view, at or beyond ``d_max``, back-facing): a
    pair with ``cn = 0`` adds exactly 0 to every sum, so the loops need no branch.
    """
    n = len(view)
    out = np.empty((n, STEP1_COLUMNS), dtype=np.float32)
    for e in range(n):
        out[e, 0] = ray[e, 0]
        out[e, 1] = ray[e, 1]
        out[e, 2] = ray[e, 2]
        out[e, 3] = dist[e]
        c = cos_normal[e]
        out[e, 4] = c if active[view[e]] and dist[e] < d_max and c > 0 else 0.0
    return out


@numba.njit(cache=True, nogil=True)
def compact_step1(packed, indptr, view, active):
    """The pairs of the active views only: ``(packed, indptr, view)`` with the same order."""
    n_points = len(indptr) - 1
    keep = 0
    for e in range(len(view)):
        if active[view[e]]:
            keep += 1
    out = np.empty((keep, STEP1_COLUMNS), dtype=np.float32)
    out_view = np.empty(keep, dtype=view.dtype)
    out_indptr = np.zeros(n_points + 1, dtype=np.int64)
    k = 0
    for p in range(n_points):
        for e in range(indptr[p], indptr[p + 1]):
            if active[view[e]]:
                for c in range(STEP1_COLUMNS):
                    out[k, c] = packed[e, c]
                out_view[k] = view[e]
                k += 1
        out_indptr[p + 1] = k
    return out, out_indptr, out_view


@numba.njit(cache=True, nogil=True)
def by_view(indptr, view, n_views):
    """``(indptr_v, pair_ids, view_points)``: the pairs grouped by view (ascending within a
    view) and the point of each, in that grouping, so that walking a view is sequential."""
    pair_ids = counting_order(view, n_views)
    indptr_v = np.zeros(n_views + 1, dtype=np.int64)
    for e in range(len(view)):
        indptr_v[view[e] + 1] += 1
    for v in range(n_views):
        indptr_v[v + 1] += indptr_v[v]
    point = np.empty(len(view), dtype=np.int64)
    for p in range(len(indptr) - 1):
        for e in range(indptr[p], indptr[p + 1]):
            point[e] = p
    view_points = np.empty(len(view), dtype=np.int64)
    for t in range(len(view)):
        view_points[t] = point[pair_ids[t]]
    return indptr_v, pair_ids, view_points


@numba.njit(cache=True, nogil=True)
def _view_min(indptr_v, view_points, h, guard, v):
    m = np.inf
    for t in range(indptr_v[v], indptr_v[v + 1]):
        p = view_points[t]
        if guard[p] and h[p] < m:
            m = h[p]
    return m


@numba.njit(cache=True, nogil=True)
def heap_init(ids, indptr_v, view_points, h, guard):
    """The heap of step 1 over the views ``ids``: keys -r(v), ties by view id."""
    n = len(ids)
    hk = np.empty(n + 1)
    hv = np.empty(n + 1, dtype=np.int64)
    size = 0
    for v in ids:
        size = heap_push(hk, hv, size, -_view_min(indptr_v, view_points, h, guard, v), v)
    return hk, hv, size


@numba.njit(cache=True, nogil=True, fastmath=True, inline="always")
def _couples(packed, table, inv_d_max, r, ce, lo, hi):
    """Sum of q over the couples of the row ``r`` with the rows ``lo:hi`` (of one point), ``ce``
    standing for r's cosine: one branch-free loop (rows with ``cn = 0`` add exactly 0)."""
    if ce <= 0.0:
        return 0.0
    x = np.float64(packed[r, 0])
    y = np.float64(packed[r, 1])
    z = np.float64(packed[r, 2])
    we = 1.0 - packed[r, 3] * inv_d_max
    s = 0.0
    for f in range(lo, hi):
        dot = x * packed[f, 0] + y * packed[f, 1] + z * packed[f, 2]
        s += _w13(dot, table) * min(we, 1.0 - packed[f, 3] * inv_d_max) * min(ce, np.float64(packed[f, 4]))
    return s


@numba.njit(cache=True, nogil=True, fastmath=True, inline="always")
def _self_q(packed, table, inv_d_max, r, ce):
    """q of the row ``r``'s couple with itself (what a sum that includes r counts for it)."""
    x = np.float64(packed[r, 0])
    y = np.float64(packed[r, 1])
    z = np.float64(packed[r, 2])
    return _w13(x * x + y * y + z * z, table) * (1.0 - packed[r, 3] * inv_d_max) * ce


@numba.njit(cache=True, nogil=True, fastmath=True)
def _pair_sum(indptr, packed, table, inv_d_max, p, e, ce):
    """Sum of q over the couples of the pair ``e`` (of point ``p``) with each of p's pairs, ``e``
    included, ``ce`` standing for e's cosine (pairs with ``cn = 0``, of removed views, add
    exactly 0)."""
    return _couples(packed, table, inv_d_max, e, ce, indptr[p], indptr[p + 1])


@numba.njit(cache=True, nogil=True, fastmath=True)
def _loss(indptr, packed, table, inv_d_max, p, e):
    """p's loss without the active view of pair ``e`` = (p, v): the sum of q(p, v, u) over the
    other active views, i.e. :func:`_pair_sum` less e's couple with itself."""
    ce = np.float64(packed[e, 4])
    if ce <= 0.0:
        return 0.0
    return _pair_sum(indptr, packed, table, inv_d_max, p, e, ce) - _self_q(packed, table, inv_d_max, e, ce)


@numba.njit(cache=True, nogil=True)
def _split(a, m, indptr, view_points, bounds):
    """``bounds`` (nt + 1,): the view's points ``a:a + m`` cut into parts of about equal work
    (the pairs of their points), as the parts run in parallel."""
    nt = len(bounds) - 1
    total = 0
    for t in range(m):
        p = view_points[a + t]
        total += indptr[p + 1] - indptr[p]
    bounds[0] = 0
    c = 1
    run = 0
    for t in range(m):
        if c == nt:
            break
        p = view_points[a + t]
        run += indptr[p + 1] - indptr[p]
        while c < nt and run * nt >= total * c:
            bounds[c] = t + 1
            c += 1
    for k in range(c, nt + 1):
        bounds[k] = m


@numba.njit(cache=True, nogil=True)
def _losses(lo, hi, a, indptr, packed, pair_ids, view_points, h, floor, table, inv_d_max, buf, failed):
    """The losses of the view's points ``lo:hi`` (from ``a``) into ``buf``; stops at the first
    point that would fall to ``h <= floor`` (its own floor: ``t_h``, a share of what all views
    give it, or -inf), or when another part found one (``failed``)."""
    for t in range(lo, hi):
        if failed[0]:
            return
        p = view_points[a + t]
        s = _loss(indptr, packed, table, inv_d_max, p, pair_ids[a + t])
        buf[t] = s
        if h[p] - s <= floor[p]:
            failed[0] = True
            return


@numba.njit(cache=True, nogil=True, parallel=True)
def remove_chunk(hk, hv, size, indptr, packed, indptr_v, pair_ids, view_points,
                 h, guard, floor, active, table, d_max, stop_active, n_active, max_tries, counts, buf, threads):
    """Step 1 of the optimiser (see ``optimize.remove_redundant``) until the heap is empty,
    ``n_active < stop_active`` (time to compact the pairs) or ``max_tries`` removals were tried
    (time to report progress).  The heap ``hk, hv`` (keys -r(v), view ids) of ``size``
    entries, ``h``, ``active``, ``packed`` and ``counts`` (tried, removed, requeued) are updated
    in place; returns ``(size, n_active)``.

    ``guard`` marks the points whose ``h`` ranks the views (r(v), eq. 3); ``floor`` is what each
    point's ``h`` must stay above (-inf: none).
    A removal's losses are shared among ``threads`` threads (a removal is about 0.5 ms of
    work, and the views must go one at a time); whichever part finds a point that would fall to
    ``h <= floor`` stops all parts and the removal is rolled back.  Which point is found first
    does not matter: one is enough, so the outcome is that of the serial loop.  A removal that
    stands zeroes its pairs' ``cn``.
    """
    tries = 0
    inv = 1.0 / d_max
    failed = np.zeros(1, dtype=np.bool_)
    bounds = np.empty(max(threads, 1) + 1, dtype=np.int64)
    while size > 0 and n_active >= stop_active and tries < max_tries:
        key, v, size = heap_pop(hk, hv, size)
        r = _view_min(indptr_v, view_points, h, guard, v)
        # h only falls, so a key can only be too high: re-queue with the current value.
        if r < -key - 1e-9:
            size = heap_push(hk, hv, size, -r, v)
            counts[2] += 1
            continue
        counts[0] += 1
        tries += 1
        a = indptr_v[v]
        m = indptr_v[v + 1] - a
        failed[0] = False
        if threads <= 1 or m < 64:
            _losses(0, m, a, indptr, packed, pair_ids, view_points, h, floor, table, inv, buf, failed)
        else:
            _split(a, m, indptr, view_points, bounds)
            for c in numba.prange(threads):
                _losses(bounds[c], bounds[c + 1], a, indptr, packed, pair_ids, view_points, h, floor, table, inv,
                        buf, failed)
        if failed[0]:
            continue  # rollback: keep v for good
        for t in range(m):
            h[view_points[a + t]] -= buf[t]
            packed[pair_ids[a + t], 4] = 0.0
        active[v] = False
        n_active -= 1
        counts[1] += 1
    return size, n_active


@numba.njit(cache=True, nogil=True)
def active_rows(packed, indptr, view, cn, active):
    """Reorder ``packed`` in place so that each point's rows of active views with ``cn > 0``
    come first (in their order); returns ``(row, pair_at, nact)``."""
    n = len(view)
    row = np.empty(n, dtype=np.int64)
    pair_at = np.empty(n, dtype=np.int64)
    nact = np.zeros(len(indptr) - 1, dtype=np.int64)
    for p in range(len(indptr) - 1):
        k = indptr[p]
        for e in range(indptr[p], indptr[p + 1]):
            if active[view[e]] and cn[e] > 0.0:
                pair_at[k] = e
                k += 1
        nact[p] = k - indptr[p]
        for e in range(indptr[p], indptr[p + 1]):
            if not (active[view[e]] and cn[e] > 0.0):
                pair_at[k] = e
                k += 1
    out = np.empty_like(packed)
    for r in range(n):
        e = pair_at[r]
        row[e] = r
        for c in range(STEP1_COLUMNS):
            out[r, c] = packed[e, c]
    packed[:] = out
    return row, pair_at, nact


@numba.njit(cache=True, nogil=True)
def _swap_rows(packed, row, pair_at, r, d):
    if r == d:
        return
    for c in range(STEP1_COLUMNS):
        tmp = packed[r, c]
        packed[r, c] = packed[d, c]
        packed[d, c] = tmp
    e = pair_at[r]
    f = pair_at[d]
    pair_at[r] = f
    row[f] = r
    pair_at[d] = e
    row[e] = d


@numba.njit(cache=True, nogil=True)
def set_active_rows(packed, row, pair_at, nact, indptr, cn, indptr_v, pair_ids, view_points, v, on):
    """View ``v`` joins (``on``) or leaves the active rows of its points."""
    for t in range(indptr_v[v], indptr_v[v + 1]):
        e = pair_ids[t]
        if cn[e] <= 0.0:
            continue  # never among the active rows: adds nothing
        p = view_points[t]
        if on:
            _swap_rows(packed, row, pair_at, row[e], indptr[p] + nact[p])
            nact[p] += 1
        else:
            nact[p] -= 1
            _swap_rows(packed, row, pair_at, row[e], indptr[p] + nact[p])


@numba.njit(cache=True, nogil=True, fastmath=True)
def _row_sum(indptr, nact, packed, table, inv_d_max, p, r, ce):
    """:func:`_pair_sum` over p's active rows only, for the pair at row ``r``."""
    return _couples(packed, table, inv_d_max, r, ce, indptr[p], indptr[p] + nact[p])


@numba.njit(cache=True, nogil=True, fastmath=True)
def _row_loss(indptr, nact, packed, table, inv_d_max, p, r):
    """:func:`_loss` over p's active rows, for the active pair at row ``r``."""
    ce = np.float64(packed[r, 4])
    if ce <= 0.0 or r >= indptr[p] + nact[p]:
        return 0.0
    return _row_sum(indptr, nact, packed, table, inv_d_max, p, r, ce) - _self_q(packed, table, inv_d_max, r, ce)


@numba.njit(cache=True, nogil=True)
def _row_candidate(w, a_v, m_v, indptr, nact, packed, row, cn, indptr_v, pair_ids, view_points, guard, floor, base,
                   table, inv, out):
    """Gains of the inactive view ``w`` at its points into ``out``; returns the guarded gain
    sum, or -inf when some point of the view being replaced (``base`` at its ``m_v`` points
    from ``a_v``) would stay at ``h <= floor``."""
    a = indptr_v[w]
    m = indptr_v[w + 1] - a
    total = 0.0
    for t in range(m):
        e = pair_ids[a + t]
        p = view_points[a + t]
        g = _row_sum(indptr, nact, packed, table, inv, p, row[e], np.float64(cn[e]))
        out[t] = g
        if guard[p]:
            total += g
    j = 0
    for i in range(m_v):
        p = view_points[a_v + i]
        if floor[p] == -np.inf:
            continue
        while j < m and view_points[a + j] < p:
            j += 1
        gain = out[j] if j < m and view_points[a + j] == p else 0.0
        if base[i] + gain <= floor[p]:
            return -np.inf
    return total


@numba.njit(cache=True, nogil=True, parallel=True)
def substitute_rows(k0, k1, kept, near_ptr, near, indptr, nact, packed, row, pair_at, cn, indptr_v, pair_ids,
                    view_points, h, guard, floor, active, table, d_max, gbuf, stats):
    """Step 2 of the optimiser (see ``optimize.substitute_views``) for the kept views
    ``kept[k0:k1]``; ``near[near_ptr[k]:near_ptr[k + 1]]`` are the candidates of ``kept[k]``.
    The view's losses and then its candidates' gains are computed in parallel, the first
    candidate with the largest sum wins, so the outcome is that of the serial loop (up to the
    order of the sums, which the swaps of rows change: the last bits).  ``h``, ``active`` and the
    active rows (:func:`active_rows`) are updated in place; ``stats`` accumulates (swaps, H gain).

    On the generated 150-building town this takes 0.73 s where the same loop over all of a
    point's pairs (inactive ones adding zeros) took 1.16 s, with the same substitutions."""
    inv = 1.0 / d_max
    cand = np.empty(near.shape[0] if near.shape[0] > 0 else 1, dtype=np.int64)
    score = np.empty(cand.shape[0])
    base = np.empty(gbuf.shape[1])
    loss = np.empty(gbuf.shape[1])
    for k in range(k0, k1):
        v = kept[k]
        nc = 0
        for t in range(near_ptr[k], near_ptr[k + 1]):
            if not active[near[t]]:  # an earlier swap may have taken it
                cand[nc] = near[t]
                nc += 1
        if nc == 0:
            continue
        a_v = indptr_v[v]
        m_v = indptr_v[v + 1] - a_v
        for t in numba.prange(m_v):
            p = view_points[a_v + t]
            s = _row_loss(indptr, nact, packed, table, inv, p, row[pair_ids[a_v + t]])
            loss[t] = s
            base[t] = h[p] - s
        lost = 0.0
        for t in range(m_v):
            if guard[view_points[a_v + t]]:
                lost += loss[t]
        active[v] = False
        set_active_rows(packed, row, pair_at, nact, indptr, cn, indptr_v, pair_ids, view_points, v, False)
        for c in numba.prange(nc):
            score[c] = _row_candidate(cand[c], a_v, m_v, indptr, nact, packed, row, cn, indptr_v, pair_ids,
                                      view_points, guard, floor, base, table, inv, gbuf[c])
        best = -1
        best_gain = lost + 1e-9
        for c in range(nc):
            if score[c] > best_gain:
                best = c
                best_gain = score[c]
        if best < 0:
            active[v] = True
            set_active_rows(packed, row, pair_at, nact, indptr, cn, indptr_v, pair_ids, view_points, v, True)
            continue
        w = cand[best]
        for t in range(m_v):
            h[view_points[a_v + t]] = base[t]
        a = indptr_v[w]
        for t in range(indptr_v[w + 1] - a):
            h[view_points[a + t]] += gbuf[best, t]
        active[w] = True
        set_active_rows(packed, row, pair_at, nact, indptr, cn, indptr_v, pair_ids, view_points, w, True)
        stats[0] += 1
        stats[1] += best_gain - lost


@numba.njit(cache=True, nogil=True, fastmath=True)
def _shortfall_gain(w, indptr, nact, packed, row, cn, indptr_v, pair_ids, view_points, h, need, table, inv):
    """What adding the inactive view ``w`` gives the points still short of ``need``: the sum
    over its points of ``min(gain, need - h)`` (a point at ``h >= need`` counts 0)."""
    a = indptr_v[w]
    s = 0.0
    for t in range(indptr_v[w + 1] - a):
        p = view_points[a + t]
        d = need[p] - h[p]
        if d <= 0.0:
            continue
        e = pair_ids[a + t]
        g = _row_sum(indptr, nact, packed, table, inv, p, row[e], np.float64(cn[e]))
        s += min(g, d)
    return s


@numba.njit(cache=True, nogil=True, parallel=True)
def add_greedy(cands, indptr, nact, packed, row, pair_at, cn, view, indptr_v, pair_ids, view_points, h, need, active,
               table, d_max):
    """Greedy addition for a supplementary plan: the candidate view that most reduces the
    points' shortfall ``sum max(0, need - h)`` (each point's gain capped at its shortfall) is
    added, again and again, until no candidate reduces it.  The gains of a view are those of
    step 2 (q with every active view at each point, on the active rows of :func:`active_rows`;
    a point seen by no active view gains nothing from one view alone: the caller settles those).
    The active rows, ``h`` and ``active`` are updated in place; only the candidates that see a
    point the added view changed are scored again, in parallel, so the result is that of the
    serial loop (ties: the first candidate).  Returns the added views in order and how many
    points each lifted to ``need``."""
    inv = 1.0 / d_max
    nc = cands.shape[0]
    score = np.zeros(nc)
    stale = np.ones(nc, dtype=np.bool_)
    pos = np.full(active.shape[0], -1, dtype=np.int64)
    for c in range(nc):
        pos[cands[c]] = c
    added = np.empty(nc, dtype=np.int64)
    lifted = np.zeros(nc, dtype=np.int64)
    n_added = 0
    idx = np.empty(nc, dtype=np.int64)
    while True:
        m = 0
        for c in range(nc):
            if stale[c]:
                idx[m] = c
                m += 1
                stale[c] = False
        for i in numba.prange(m):
            c = idx[i]
            w = cands[c]
            score[c] = -1.0 if active[w] else _shortfall_gain(w, indptr, nact, packed, row, cn, indptr_v, pair_ids,
                                                                 view_points, h, need, table, inv)
        best = -1
        best_s = 1e-12
        for c in range(nc):
            if score[c] > best_s:
                best = c
                best_s = score[c]
        if best < 0:
            break
        w = cands[best]
        a = indptr_v[w]
        k = indptr_v[w + 1] - a
        gains = np.empty(k)
        for t in range(k):
            e = pair_ids[a + t]
            gains[t] = _row_sum(indptr, nact, packed, table, inv, view_points[a + t], row[e], np.float64(cn[e]))
        for t in range(k):
            p = view_points[a + t]
            if need[p] - h[p] > 0.0:
                # the candidates that see a point still short are scored again
                for f in range(indptr[p], indptr[p + 1]):
                    c = pos[view[f]]
                    if c >= 0:
                        stale[c] = True
            was = need[p] - h[p] > 0.0
            h[p] += gains[t]
            if was and need[p] - h[p] <= 0.0:
                lifted[n_added] += 1
        set_active_rows(packed, row, pair_at, nact, indptr, cn, indptr_v, pair_ids, view_points, w, True)
        active[w] = True
        score[best] = -1.0
        added[n_added] = w
        n_added += 1
    return added[:n_added], lifted[:n_added]


@numba.njit(cache=True, nogil=True)
def counting_order(keys, n):
    """The stable ``argsort`` of ``keys`` (ints in ``[0, n)``) in O(len + n): a counting sort."""
    start = np.zeros(n + 1, dtype=np.int64)
    for k in keys:
        start[k + 1] += 1
    for i in range(n):
        start[i + 1] += start[i]
    order = np.empty(len(keys), dtype=np.int64)
    for e in range(len(keys)):
        k = keys[e]
        order[start[k]] = e
        start[k] += 1
    return order
