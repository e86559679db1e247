"""Generated sites of many shapes (deterministic): dense low-rise towns, courtyard blocks, towers
on podiums, in any CRS (projected, Web Mercator), written as GeoJSON footprints with heights."""

from __future__ import annotations

import json

import numpy as np
import shapely
from ovp_planner.core.geo import WGS84, parse_crs, transform_xy

#: site centres: Delft (RD New), Den Haag (Web Mercator), Qingdao (UTM 51N)
CENTRES = {
    "EPSG:28992": (84500.0, 447000.0),
    "EPSG:3857": (479000.0, 6815000.0),
    "EPSG:32651": (237000.0, 4000000.0),
}


def town(n_target: int = 150, seed: int = 0, street=(6.0, 12.0), heights=(5.0, 15.0), courtyards: float = 0.2):
    """Footprints ``(polygon, height)`` in local metres: blocks between streets, split into
    attached lots (party walls), some blocks closed around a courtyard."""
    rng = np.random.default_rng(seed)
    out: list[tuple[object, float]] = []
    y = 0.0
    while len(out) < n_target:
        x = 0.0
        bh = rng.uniform(30, 60)
        for _ in range(6):
            bw = rng.uniform(40, 90)
            if rng.random() < courtyards:
                depth = rng.uniform(9, 12)
                ring = shapely.box(x, y, x + bw, y + bh).difference(shapely.box(x + depth, y + depth, x + bw - depth, y + bh - depth))
                out.append((ring, float(rng.uniform(*heights))))
            else:
                cuts = np.sort(rng.uniform(x, x + bw, int(rng.integers(2, 6))))
                edges = np.concatenate([[x], cuts, [x + bw]])
                for a, b in zip(edges[:-1], edges[1:]):
                    if b - a < 5:
                        continue
                    d = rng.uniform(10, min(18, bh / 2))
                    out.append((shapely.box(a, y, b, y + d), float(rng.uniform(*heights))))
                    out.append((shapely.box(a, y + bh - d, b, y + bh), float(rng.uniform(*heights))))
            x += bw + rng.uniform(*street)
        y += bh + rng.uniform(*street)
    return out[:n_target]


def district(seed: int = 0, size: float = 700.0):
    """A ~0.5 km² district: towers to 135 m on podiums in the core, mid-rise slabs, low-rise edge,
    16 m streets."""
    rng = np.random.default_rng(seed)
    out = []
    c = size / 2
    step = 70.0
    for i in range(int(size // step)):
        for j in range(int(size // step)):
            x, y = i * step, j * step
            r = np.hypot(x + step / 2 - c, y + step / 2 - c) / c
            w = step - 16.0
            if r < 0.35:  # tower on a podium
                out.append((shapely.box(x, y, x + w, y + w), float(rng.uniform(10, 16))))
                t0 = rng.uniform(8, 14)
                out.append((shapely.box(x + t0, y + t0, x + w - t0, y + w - t0), float(rng.uniform(60, 135))))
            elif r < 0.7:  # two slabs
                out.append((shapely.box(x, y, x + w, y + 16), float(rng.uniform(20, 45))))
                out.append((shapely.box(x, y + w - 16, x + w, y + w), float(rng.uniform(20, 45))))
            else:  # low-rise
                for k in range(3):
                    out.append((shapely.box(x + k * w / 3, y, x + (k + 1) * w / 3 - 2, y + 14), float(rng.uniform(6, 12))))
    return out


def write_geojson(path, buildings, crs: str, tags=None) -> str:
    """GeoJSON (RFC 7946: WGS84) of ``buildings`` placed at the centre for ``crs``; ``tags(i,
    height)`` gives each feature's properties (default ``{"height": h}``)."""
    cx, cy = CENTRES[crs]
    src = parse_crs(crs)
    feats = []
    for i, (poly, h) in enumerate(buildings):
        def to_ll(c):
            lon, lat = transform_xy(src, WGS84, c[:, 0] + cx, c[:, 1] + cy)
            return np.column_stack([lon, lat])

        g = shapely.transform(poly, to_ll)
        props = tags(i, h) if tags else {"height": round(h, 2)}
        feats.append({"type": "Feature", "id": i + 1, "properties": props, "geometry": shapely.geometry.mapping(g)})
    with open(path, "w", encoding="utf-8") as f:
        json.dump({"type": "FeatureCollection", "features": feats}, f)
    return str(path)


def write_layer(path, buildings, crs: str, tags=None) -> str:
    """A GeoPackage layer in ``crs`` itself (projected or Web Mercator coordinates)."""
    import geopandas as gpd

    cx, cy = CENTRES[crs]
    geoms = [shapely.transform(p, lambda c: c + [cx, cy]) for p, _ in buildings]
    props = [tags(i, h) if tags else {"height": round(h, 2)} for i, (_, h) in enumerate(buildings)]
    cols = {k: [p.get(k) for p in props] for k in sorted({k for p in props for k in p})}
    gpd.GeoDataFrame(cols, geometry=geoms, crs=crs).to_file(path, driver="GPKG", engine="fiona")
    return str(path)
