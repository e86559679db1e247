"""QGIS API spellings that differ between 3.22 and newer releases, in one place.

QGIS 3.22 only has the class-scoped enums (``QgsProcessing.SourceType.TypeVectorPolygon``,
``QgsProcessingParameterNumber.Type.Double``, ...).  From about 3.30/3.36 on they moved to
``Qgis.*`` (``Qgis.ProcessingSourceType.VectorPolygon``, ``Qgis.WkbType.MultiPolygon``) and the
old names are only kept as monkey-patched aliases, which QGIS 4 drops.  Every constant here
tries the new spelling first and falls back to the 3.22 one, so the algorithms never spell an
enum themselves.
"""

from __future__ import annotations

from qgis.core import (
    Qgis,
    QgsCoordinateReferenceSystem,
    QgsFeatureSink,
    QgsProcessing,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)

__all__ = [
    "QGIS_VERSION_INT",
    "SOURCE_VECTOR_POLYGON",
    "SOURCE_VECTOR_POINT",
    "SOURCE_VECTOR_LINE",
    "NUMBER_DOUBLE",
    "NUMBER_INTEGER",
    "FILE_BEHAVIOR_FILE",
    "FILE_BEHAVIOR_FOLDER",
    "SOURCE_FILE",
    "FLAG_ADVANCED",
    "FLAG_OPTIONAL",
    "FAST_INSERT",
    "WKB_MULTIPOLYGON",
    "WKB_POINTZ",
    "WKB_LINESTRINGZ",
    "WKT_PREFERRED",
    "LOG_WARNING",
    "FIELD_STRING",
    "FIELD_INT",
    "FIELD_DOUBLE",
    "set_advanced",
]


def _new_or_old(new_owner, new_enum: str, new_member: str, old):
    """``new_owner.new_enum.new_member`` when this QGIS has it, else ``old``."""
    enum = getattr(new_owner, new_enum, None)
    member = getattr(enum, new_member, None) if enum is not None else None
    return member if member is not None else old


try:
    QGIS_VERSION_INT: int = Qgis.versionInt()
except AttributeError:  # before 3.12
    QGIS_VERSION_INT = Qgis.QGIS_VERSION_INT

SOURCE_VECTOR_POLYGON = _new_or_old(
    Qgis, "ProcessingSourceType", "VectorPolygon", QgsProcessing.SourceType.TypeVectorPolygon
)
SOURCE_VECTOR_POINT = _new_or_old(
    Qgis, "ProcessingSourceType", "VectorPoint", QgsProcessing.SourceType.TypeVectorPoint
)
SOURCE_VECTOR_LINE = _new_or_old(
    Qgis, "ProcessingSourceType", "VectorLine", QgsProcessing.SourceType.TypeVectorLine
)
NUMBER_DOUBLE = _new_or_old(
    Qgis, "ProcessingNumberParameterType", "Double", QgsProcessingParameterNumber.Type.Double
)
NUMBER_INTEGER = _new_or_old(
    Qgis, "ProcessingNumberParameterType", "Integer", QgsProcessingParameterNumber.Type.Integer
)
FILE_BEHAVIOR_FILE = _new_or_old(
    Qgis, "ProcessingFileParameterBehavior", "File", QgsProcessingParameterFile.Behavior.File
)
FILE_BEHAVIOR_FOLDER = _new_or_old(
    Qgis, "ProcessingFileParameterBehavior", "Folder", QgsProcessingParameterFile.Behavior.Folder
)
SOURCE_FILE = _new_or_old(Qgis, "ProcessingSourceType", "File", QgsProcessing.SourceType.TypeFile)
FLAG_ADVANCED = _new_or_old(
    Qgis, "ProcessingParameterFlag", "Advanced", QgsProcessingParameterDefinition.Flag.FlagAdvanced
)
FLAG_OPTIONAL = _new_or_old(
    Qgis, "ProcessingParameterFlag", "Optional", QgsProcessingParameterDefinition.Flag.FlagOptional
)
FAST_INSERT = _new_or_old(QgsFeatureSink, "Flag", "FastInsert", QgsFeatureSink.FastInsert)
WKB_MULTIPOLYGON = _new_or_old(Qgis, "WkbType", "MultiPolygon", QgsWkbTypes.Type.MultiPolygon)
WKB_POINTZ = _new_or_old(Qgis, "WkbType", "PointZ", QgsWkbTypes.Type.PointZ)
WKB_LINESTRINGZ = _new_or_old(Qgis, "WkbType", "LineStringZ", QgsWkbTypes.Type.LineStringZ)
WKT_PREFERRED = _new_or_old(
    Qgis, "CrsWktVariant", "Preferred",
    QgsCoordinateReferenceSystem.WktVariant.WKT_PREFERRED,
)
LOG_WARNING = _new_or_old(Qgis, "MessageLevel", "Warning", Qgis.Warning)

# QgsField takes QMetaType from 3.38 on; QVariant types are deprecated there and gone with Qt 6.
if QGIS_VERSION_INT >= 33800:
    from qgis.PyQt.QtCore import QMetaType

    FIELD_STRING = QMetaType.Type.QString
    FIELD_INT = QMetaType.Type.Int
    FIELD_DOUBLE = QMetaType.Type.Double
else:
    from qgis.PyQt.QtCore import QVariant

    FIELD_STRING = QVariant.String
    FIELD_INT = QVariant.Int
    FIELD_DOUBLE = QVariant.Double


def set_advanced(param: QgsProcessingParameterDefinition) -> QgsProcessingParameterDefinition:
    """Mark a parameter as advanced (collapsed in the dialog); returns it."""
    param.setFlags(param.flags() | FLAG_ADVANCED)
    return param
