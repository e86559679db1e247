"""processing/qgis_io.py: QGIS layers -> core data and core layers -> sinks, value by value."""

from __future__ import annotations

import math
import os

import pytest

try:
    from qgis.core import QgsFeature, QgsGeometry, QgsRasterLayer, QgsVectorLayer
except ImportError:
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise
    pytest.skip("qgis is not importable (OVP_REQUIRE_QGIS=1 makes this an error)", allow_module_level=True)

pytestmark = pytest.mark.qgis


def test_parse_xyz():
    from ovp_planner.core.errors import InputError
    from ovp_planner.processing.qgis_io import parse_xyz

    assert parse_xyz("800950.5,2494700,8.25", "O") == (800950.5, 2494700.0, 8.25)
    assert parse_xyz(" 1 ; 2 ", "O") == (1.0, 2.0, 0.0)
    assert parse_xyz("", "O") is None and parse_xyz(None, "O") is None
    for bad in ("1", "1,2,3,4", "x,y,z", "1,nan,2"):
        with pytest.raises(InputError, match=r"^MESH_ORIGIN: expected X,Y,Z"):
            parse_xyz(bad, "MESH_ORIGIN")


def test_sink_columns_and_field_types():
    from ovp_planner.processing.compat import FIELD_DOUBLE, FIELD_INT, FIELD_STRING
    from ovp_planner.processing.qgis_io import qgs_fields, sink_columns

    cols = sink_columns({"fid": ["a", "b"], "n": [1, 2], "h": [1, 2.5], "s": [None, "x"], "e": [None, None]})
    assert list(cols) == ["src_fid", "n", "h", "s", "e"]  # GeoPackage reserves a text 'fid'
    assert list(sink_columns({"fid": [1, 2]})) == ["fid"]
    assert list(sink_columns({"a": [1]}, rename={"a": "b"})) == ["b"]
    fields = qgs_fields(cols)
    assert [fields.field(i).type() for i in range(fields.count())] == [
        FIELD_STRING, FIELD_INT, FIELD_DOUBLE, FIELD_STRING, FIELD_STRING
    ]


def test_polygonal():
    import shapely
    from ovp_planner.processing.qgis_io import polygonal

    box = shapely.box(0, 0, 1, 1)
    gc = shapely.GeometryCollection([box, shapely.LineString([(2, 2), (3, 3)]), shapely.box(5, 5, 6, 6)])
    out = polygonal(gc)
    assert out.geom_type == "MultiPolygon" and out.area == pytest.approx(2.0)
    assert polygonal(box) is box
    assert polygonal(shapely.GeometryCollection([shapely.Point(0, 0)])) is None
    assert polygonal(None) is None and polygonal(shapely.Polygon()) is None


def test_footprints_from_source_values(qgis_app):
    from ovp_planner.processing.qgis_io import footprints_from_source
    from qgis.core import QgsProcessingContext, QgsProcessingUtils

    layer = QgsVectorLayer("Polygon?crs=EPSG:32649&field=height:double&field=name:string", "blocks", "memory")
    feats = []
    for wkt, h, name in [("POLYGON((0 0,10 0,10 10,0 10,0 0))", 12.5, "a"), (None, None, None)]:
        f = QgsFeature(layer.fields())
        if wkt:
            f.setGeometry(QgsGeometry.fromWkt(wkt))
        f.setAttributes([h, name])
        feats.append(f)
    assert layer.dataProvider().addFeatures(feats)[0]
    context = QgsProcessingContext()
    source = QgsProcessingUtils.variantToSource(layer, context)
    fp = footprints_from_source(source, "blocks")
    assert fp.name == "blocks" and len(fp) == 2
    assert fp.ids == [str(f.id()) for f in layer.getFeatures()]
    assert fp.attributes == {"height": [12.5, None], "name": ["a", None]}  # NULL -> None
    assert fp.geometries[0].area == pytest.approx(100.0) and fp.geometries[1] is None
    assert fp.crs.to_epsg() == 32649


def test_raster_from_layer_nodata_scale_and_crs(qgis_app, tmp_path, keep_layers):
    import numpy as np
    from osgeo import gdal, osr
    from ovp_planner.processing.qgis_io import raster_from_layer

    path = str(tmp_path / "scaled.tif")
    ds = gdal.GetDriverByName("GTiff").Create(path, 3, 2, 1, gdal.GDT_Int16)
    ds.SetGeoTransform((800000.0, 2.0, 0.0, 2494000.0, 0.0, -2.0))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32649)
    ds.SetProjection(srs.ExportToWkt())
    band = ds.GetRasterBand(1)
    band.WriteArray(np.array([[0, 10, -9999], [20, 30, 40]], dtype=np.int16))
    band.SetNoDataValue(-9999)
    band.SetScale(0.5)
    band.SetOffset(100.0)
    ds = band = None
    layer = keep_layers(QgsRasterLayer(path, "scaled"))
    assert layer.isValid()
    r = raster_from_layer(layer)
    assert r.name == "scaled"
    assert r.geotransform == (800000.0, 2.0, 0.0, 2494000.0, 0.0, -2.0)
    assert r.crs.to_epsg() == 32649
    assert r.data[0, 0] == 100.0 and r.data[0, 1] == 105.0 and r.data[1, 2] == 120.0
    assert math.isnan(r.data[0, 2])


def test_processing_error_renders_placeholders_as_parameter_names():
    from ovp_planner.core.errors import InputError
    from ovp_planner.processing.qgis_io import processing_error

    exc = processing_error(InputError("GSD 0.25 cm needs 3.0 m; give a coarser {gsd}\nor a smaller {margin}",
                                      param="gsd"))
    assert str(exc) == "GSD 0.25 cm needs 3.0 m; give a coarser GSD; or a smaller MARGIN"
    # the parameter of an option whose Processing name is not its NAME, and a negated flag
    assert str(processing_error(InputError("give {footprints} or {mesh}, not both"))) == "give INPUT or MESH, not both"
    assert str(processing_error(InputError("{sensor_mm} and {no_substitution}"))) == (
        "SENSOR_W_MM/SENSOR_H_MM and SUBSTITUTION=false")
    # a core error that is not an InputError (the Dask workers died) is rendered too
    from ovp_planner.core.parallel import WorkerLost

    assert str(processing_error(WorkerLost("rerun, or give {workers} 0"))) == "rerun, or give WORKERS 0"
    # other exceptions are not rewritten
    assert "{gsd}" in str(processing_error(ValueError("{gsd}")))


def test_no_cli_flag_table_is_left():
    """The regex rewriting of CLI flags into parameter names is gone: core messages carry
    placeholders (core/options.py)."""
    from ovp_planner.processing import qgis_io

    assert not hasattr(qgis_io, "parameter_names") and not hasattr(qgis_io, "CLI_FLAG_PARAMETERS")
