"""Tiny plan folders (report.json + site.gpkg) in the layout of ``ovp plan``, for the report tests.

Two box buildings, a few hundred evaluation points on their roofs, facades and the ground, with
``h`` drawn from a seeded generator; optionally zones, flights, views and holes layers.
"""

from __future__ import annotations

import json
import os

import geopandas as gpd
import numpy as np
import shapely

CRS = "EPSG:32649"
X0, Y0, Z0 = 800000.0, 2490000.0, 5.0
#: (x0, y0, x1, y1, height) of the two buildings, local metres
BOXES = ((0.0, 0.0, 30.0, 20.0, 20.0), (45.0, 5.0, 60.0, 25.0, 12.0))


def _points(rng, n_per: int):
    """Roof, facade and ground points of the two boxes: xyz (n, 3), surface (n,), building (n,)."""
    xyz, surface, building = [], [], []
    for b, (x0, y0, x1, y1, hgt) in enumerate(BOXES):
        roof = np.column_stack([rng.uniform(x0, x1, n_per), rng.uniform(y0, y1, n_per), np.full(n_per, Z0 + hgt)])
        ring = shapely.box(x0, y0, x1, y1).exterior
        s = rng.uniform(0, ring.length, 2 * n_per)
        fxy = shapely.get_coordinates(shapely.line_interpolate_point(ring, s))
        facade = np.column_stack([fxy, Z0 + rng.uniform(0, hgt, 2 * n_per)])
        xyz += [roof, facade]
        surface += ["roof"] * n_per + ["facade"] * (2 * n_per)
        building += [b] * (3 * n_per)
    ground = np.column_stack([rng.uniform(-15, 75, n_per), rng.uniform(-15, 40, n_per), np.full(n_per, Z0)])
    keep = ~shapely.contains_xy(shapely.union_all([shapely.box(*b[:4]) for b in BOXES]), ground[:, 0], ground[:, 1])
    xyz.append(ground[keep])
    surface += ["ground"] * int(keep.sum())
    building += [-1] * int(keep.sum())
    xyz = np.vstack(xyz) + [X0, Y0, 0.0]
    return xyz, np.array(surface, dtype=object), np.array(building)


def write_plan(
    out: str,
    *,
    t_h: float = 3.0,
    seed: int = 0,
    photos: int = 60,
    n_per: int = 60,
    scale: float = 1.0,
    flights: bool = True,
    buildings: bool = True,
    holes: bool = False,
    report_extra: dict | None = None,
) -> str:
    """Write a plan folder into ``out`` and return it.

    ``h`` of the points is ``scale`` × a gamma draw around t_h = 3 with 5 % unseen (h = 0), so a
    larger ``scale`` makes a better plan; the points themselves depend on ``seed`` and
    ``n_per`` only.
    """
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(seed)
    xyz, surface, building = _points(rng, n_per)
    hrng = np.random.default_rng(1000 + int(100 * scale) + seed)
    h = scale * hrng.gamma(2.0, 2.0, len(xyz))
    h[hrng.random(len(xyz)) < 0.05] = 0.0
    gpkg = os.path.join(out, "site.gpkg")

    def write(name, gdf):
        gdf.to_file(gpkg, layer=name, driver="GPKG", engine="pyogrio")

    write("evaluation_points", gpd.GeoDataFrame(
        {"h": h, "level": np.full(len(h), "I"), "surface": surface, "building": building},
        geometry=shapely.points(xyz), crs=CRS))
    if buildings:
        polys = [shapely.affinity.translate(shapely.box(*b[:4]), X0, Y0) for b in BOXES]
        write("buildings", gpd.GeoDataFrame({"height_m": [b[4] for b in BOXES]}, geometry=polys, crs=CRS))
    zones = []
    if flights:
        zpolys = [shapely.box(X0 - 20, Y0 - 20, X0 + 38, Y0 + 45), shapely.box(X0 + 38, Y0 - 20, X0 + 80, Y0 + 45)]
        write("zones", gpd.GeoDataFrame({"zone": [1, 2], "area_m2": [p.area for p in zpolys]}, geometry=zpolys, crs=CRS))
        lines, fz = [], []
        for z, (tx, ty) in ((1, (X0 - 10, Y0 - 10)), (2, (X0 + 70, Y0 - 10))):
            path = np.array([[tx, ty, Z0], [tx, ty, Z0 + 40], [tx + 15, ty + 40, Z0 + 40], [tx, ty, Z0 + 40], [tx, ty, Z0]])
            lines.append(shapely.linestrings(path))
            fz.append(z)
            zones.append({"id": z, "area_m2": round(zpolys[z - 1].area, 1), "trajectory_length_m": 150.0 + z,
                          "flights_count": 1, "planned_time_min": 5.5 * z, "view_images": photos // 2,
                          "interpolated_images": 7, "recorded_images": photos // 2 + 7,
                          "flights": [{"id": 1, "length_m": 150.0 + z, "time_min": 5.5 * z}]})
        write("flights", gpd.GeoDataFrame({"zone": fz, "flight": [1, 1]}, geometry=lines, crs=CRS))
    vxy = np.column_stack([rng.uniform(-10, 70, photos) + X0, rng.uniform(-10, 35, photos) + Y0, np.full(photos, Z0 + 40)])
    write("views", gpd.GeoDataFrame({"view_id": np.arange(photos)}, geometry=shapely.points(vxy), crs=CRS))
    if holes:
        write("holes", gpd.GeoDataFrame({"points": [12]}, geometry=[shapely.box(X0 + 2, Y0 + 2, X0 + 8, Y0 + 6)], crs=CRS))
    report = {"t_h": t_h, "counts": {"views": photos, "evaluation_points": len(h)}, "zones": zones}
    report.update(report_extra or {})
    with open(os.path.join(out, "report.json"), "w", encoding="utf-8") as f:
        json.dump(report, f)
    return out
