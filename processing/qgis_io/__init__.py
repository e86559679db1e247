"""QGIS layers <-> core data, shared by every OVP Processing algorithm.

The single adapter between QGIS and the QGIS-free core, in two halves: :mod:`.read` (vector
features -> shapely geometries and attribute lists, rasters -> numpy through ``osgeo.gdal``)
and :mod:`.write` (core layers -> Processing feature sinks, JSON reports); here the progress
bridge and the one-line Processing error of a core error.
"""

from __future__ import annotations

from qgis.core import QgsProcessingException

from ...core.errors import InputError, OvpError
from ...core.options import parameter_name, render
from ...core.progress import Progress
from .read import (
    WAYPOINT_FIELDS,
    crs_wkt,
    footprints_from_source,
    geometries_from_source,
    parse_xyz,
    point_columns,
    qgs_crs,
    raster_from_layer,
    views_from_source,
    waypoints_from_source,
)
from .write import one_line, polygonal, qgs_fields, sink_columns, write_json, write_layer

__all__ = [
    "crs_wkt",
    "qgs_crs",
    "footprints_from_source",
    "geometries_from_source",
    "point_columns",
    "views_from_source",
    "waypoints_from_source",
    "WAYPOINT_FIELDS",
    "raster_from_layer",
    "parse_xyz",
    "qgs_fields",
    "sink_columns",
    "polygonal",
    "write_layer",
    "write_json",
    "progress_for",
    "one_line",
    "processing_error",
]


# ---------------------------------------------------------------------------------------------
# progress and errors


def progress_for(feedback) -> Progress:
    """A core :class:`Progress` bound to a Processing feedback (0..100, cancel)."""
    return Progress(feedback.setProgress, feedback.isCanceled)


def processing_error(exc: BaseException) -> QgsProcessingException:
    """The ``QgsProcessingException`` the user sees for a core or import error (one line).

    Core messages name options as ``{name}`` placeholders; they are rendered as this
    front-end's parameter names (``{gsd}`` -> ``GSD``, :func:`core.options.parameter_name`).
    """
    if isinstance(exc, ImportError):
        missing = getattr(exc, "name", None) or str(exc)
        return QgsProcessingException(
            f"the Python package {missing!r} is missing in QGIS's Python; install it "
            f"(see the plugin's About text) and restart QGIS"
        )
    if isinstance(exc, OvpError):
        text = exc.render(parameter_name) if isinstance(exc, InputError) else render(str(exc), parameter_name)
        return QgsProcessingException(one_line(text))
    return QgsProcessingException(one_line(f"{type(exc).__name__}: {exc}"))
