"""numba kernels of the sampling and optimisation loops (imported only when numba is there)."""

from __future__ import annotations

import math

import numba
import numpy as np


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
def view_min_h(indptr_v, pair_ids, pair_point, h, guard, v):
    """r(v): the least h over the guarded points that view ``v`` sees (inf if none)."""
    m = np.inf
    for e in range(indptr_v[v], indptr_v[v + 1]):
        p = pair_point[pair_ids[e]]
        if guard[p] and h[p] < m:
            m = h[p]
    return m


@numba.njit(cache=True, nogil=True, fastmath=True)
def _frustum_view(v, P, N, pos, fwd, right, up, tx, ty, d2max, cos_max, cell_start, cell_pts, gx0, gy0, gcell, gnx, gny, out_p, out_d, out_r, out_c, k):
    """Pairs of view ``v`` with the points in its FOV, d_max and normal cone; fills from ``k``."""
    px, py, pz = pos[v, 0], pos[v, 1], pos[v, 2]
    cx = int((px - gx0) // gcell)
    cy = int((py - gy0) // gcell)
    n = 0
    for iy in range(max(cy - 1, 0), min(cy + 2, gny)):
        for ix in range(max(cx - 1, 0), min(cx + 2, gnx)):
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
def frustum_pairs(P, N, pos, fwd, right, up, tx, ty, d_max, cos_max, cell_start, cell_pts, gx0, gy0, gcell, gnx, gny):
    """All (point, view) pairs that pass distance, FOV and normal tests, grouped by view.

    Two passes (count, then fill) over a grid of ``gcell >= d_max`` cells, parallel over
    views.  Returns point ids, view ids, distances, unit rays point->view and normal cosines.
    """
    nv = pos.shape[0]
    d2max = d_max * d_max
    counts = np.zeros(nv, dtype=np.int64)
    e_p = np.zeros(0, dtype=np.int64)
    e_d = np.zeros(0, dtype=np.float32)
    e_r = np.zeros((0, 3), dtype=np.float32)
    e_c = np.zeros(0, dtype=np.float32)
    for v in numba.prange(nv):
        counts[v] = _frustum_view(v, P, N, pos, fwd, right, up, tx, ty, d2max, cos_max, cell_start, cell_pts,
                                  gx0, gy0, gcell, gnx, gny, e_p, e_d, e_r, e_c, 0)
    offs = np.zeros(nv + 1, dtype=np.int64)
    for v in range(nv):
        offs[v + 1] = offs[v] + counts[v]
    total = offs[nv]
    out_p = np.empty(total, dtype=np.int64)
    out_d = np.empty(total, dtype=np.float32)
    out_r = np.empty((total, 3), dtype=np.float32)
    out_c = np.empty(total, dtype=np.float32)
    for v in numba.prange(nv):
        _frustum_view(v, P, N, pos, fwd, right, up, tx, ty, d2max, cos_max, cell_start, cell_pts,
                      gx0, gy0, gcell, gnx, gny, out_p, out_d, out_r, out_c, offs[v])
    out_v = np.empty(total, dtype=np.int64)
    for v in numba.prange(nv):
        for e in range(offs[v], offs[v + 1]):
            out_v[e] = v
    return out_p, out_v, out_d, out_r, out_c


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


@numba.njit(cache=True, nogil=True, fastmath=True)
def _loss(indptr, ray, w2, cn, table, p, e):
    """Sum of q(p, v, u) over the other pairs of p for the pair ``e`` = (p, v): p's loss without v.

    ``w2`` is 0 for the pairs of removed views (and for pairs at or beyond d_max), ``cn`` the
    cosines clamped at 0, so those pairs add exactly 0 and the loops need no branch: the
    compiler vectorises them.
    """
    we = w2[e]
    if we <= 0.0:
        return 0.0
    x = np.float64(ray[e, 0])
    y = np.float64(ray[e, 1])
    z = np.float64(ray[e, 2])
    ce = cn[e]
    if ce <= 0.0:
        return 0.0
    s = 0.0
    for f in range(indptr[p], e):
        dot = x * ray[f, 0] + y * ray[f, 1] + z * ray[f, 2]
        s += _w13(dot, table) * min(we, w2[f]) * min(ce, cn[f])
    for f in range(e + 1, indptr[p + 1]):
        dot = x * ray[f, 0] + y * ray[f, 1] + z * ray[f, 2]
        s += _w13(dot, table) * min(we, w2[f]) * min(ce, cn[f])
    return s


@numba.njit(cache=True, nogil=True)
def pair_weights(view, dist, cos_normal, active, d_max):
    """``(w2, cn)`` per pair: 1 - dist / d_max (0 for inactive views and at or beyond d_max)
    and the cosine clamped at 0, the inputs of :func:`_loss`."""
    n = len(view)
    w2 = np.empty(n)
    cn = np.empty(n)
    inv = 1.0 / d_max
    for e in range(n):
        c = np.float64(cos_normal[e])
        w = 1.0 - dist[e] * inv
        w2[e] = w if active[view[e]] and dist[e] < d_max and c > 0 else 0.0
        cn[e] = c if c > 0 else 0.0
    return w2, cn


@numba.njit(cache=True, nogil=True)
def remove_chunk(hk, hv, size, indptr, ray, w2, cn, indptr_v, pair_ids, pair_point,
                 h, guard, active, table, t_h, stop_active, n_active, max_tries, counts, buf):
    """Step 1 of the optimiser (see ``optimize.remove_redundant``) until the heap is empty,
    ``n_active < stop_active`` (time to compact the visibility) or ``max_tries`` removals were
    tried (time to report progress).  The heap ``hk, hv`` (keys -r(v), view ids) of ``size``
    entries, ``h``, ``active`` and ``counts`` (tried, removed, requeued) are updated in place;
    returns ``(size, n_active)``.  A removal stops at the first point that would fall to
    ``h <= t_h`` (rolled back); a removal that stands zeroes the view's ``w2``."""
    tries = 0
    while size > 0 and n_active >= stop_active and tries < max_tries:
        key, v, size = heap_pop(hk, hv, size)
        r = view_min_h(indptr_v, pair_ids, pair_point, h, guard, v)
        # h only falls, so a key can only be too high: re-queue with the current value.
        if r < -key - 1e-9:
            size = heap_push(hk, hv, size, -r, v)
            counts[2] += 1
            continue
        counts[0] += 1
        tries += 1
        a = indptr_v[v]
        m = indptr_v[v + 1] - a
        ok = True
        for t in range(m):
            e = pair_ids[a + t]
            p = pair_point[e]
            s = _loss(indptr, ray, w2, cn, table, p, e)
            buf[t] = s
            if guard[p] and h[p] - s <= t_h:
                ok = False
                break
        if not ok:
            continue  # rollback: keep v for good
        for t in range(m):
            e = pair_ids[a + t]
            h[pair_point[e]] -= buf[t]
            w2[e] = 0.0
        active[v] = False
        n_active -= 1
        counts[1] += 1
    return size, n_active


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
