"""Shared pieces of the ``processing.run`` tests: the qgis guard, a recording feedback, a runner,
the one-line error check, cancelling feedbacks, coarse campus views and small memory layers.

Import it before any qgis import (``from .helpers import ...``, then ``# isort: split``):
without an importable ``qgis`` it skips the importing test module, unless
``OVP_REQUIRE_QGIS=1``, where the import error fails it (see test_guard.py).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

try:
    from qgis.core import (
        QgsFeature,
        QgsGeometry,
        QgsProcessingException,
        QgsProcessingFeedback,
        QgsVectorLayer,
    )
except ImportError:
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise
    pytest.skip("qgis is not importable (OVP_REQUIRE_QGIS=1 makes this an error)", allow_module_level=True)

#: coarse views for the campus: 40 m away, sparse views and points (about 230 views, < 1 s)
FAST = {"DISTANCE": 40, "OVERLAP": 0.5, "VIEW_SPACING": 1.0, "CONSTRAINT_SPACING": 8,
        "EVALUATION_SPACING": 8, "GROUND_MARGIN": 5}

#: the corner of the tiny site (UTM 49N squares near the sample campus)
X0, Y0 = 800900.0, 2494650.0


class Recorder(QgsProcessingFeedback):
    """A feedback that keeps progress values, warnings, infos and console infos (tables)."""

    def __init__(self):
        super().__init__()
        self.progress: list[float] = []
        self.warnings: list[str] = []
        self.infos: list[str] = []
        self.console: list[str] = []
        self.progressChanged.connect(self.progress.append)

    def pushWarning(self, text):  # noqa: N802 (QGIS's name)
        self.warnings.append(text)
        super().pushWarning(text)

    def pushInfo(self, text):  # noqa: N802 (QGIS's name)
        self.infos.append(text)
        super().pushInfo(text)

    def pushConsoleInfo(self, text):  # noqa: N802 (QGIS's name)
        self.console.append(text)
        super().pushConsoleInfo(text)


class AlwaysCancelled(Recorder):
    def isCanceled(self):  # noqa: N802 (QGIS's name)
        return True


class CancelMidway(Recorder):
    """Cancels once progress passes ``PERCENT`` %."""

    PERCENT = 30

    def __init__(self):
        super().__init__()
        self.progressChanged.connect(lambda p: self.cancel() if p > self.PERCENT else None)


class CancelInViews(CancelMidway):
    """Cancels once progress passes 30 %: inside the view planning of ovp:planflights and
    ovp:fullpipeline."""


def pre_cancelled() -> Recorder:
    """A :class:`Recorder` cancelled before the run starts."""
    fb = Recorder()
    fb.cancel()
    return fb


def runner(default_alg: str):
    """``run(params, feedback=None, alg=default_alg)``: ``processing.run`` of ``alg``, with a
    fresh :class:`Recorder` when no feedback is given."""

    def run(params: dict, feedback: QgsProcessingFeedback | None = None, alg: str = default_alg) -> dict:
        import processing

        return processing.run(alg, params, feedback=feedback or Recorder())

    return run


def one_line_error(run, params: dict, *, no_cli_flags: bool = True) -> str:
    """The message of the QgsProcessingException ``run(params)`` raises, checked to be one line
    without a traceback (and, with ``no_cli_flags``, without a leaked CLI flag ``--``)."""
    with pytest.raises(QgsProcessingException) as info:
        run(params)
    msg = str(info.value)
    assert msg and "\n" not in msg, f"not one line: {msg!r}"
    assert "Traceback" not in msg, msg
    if no_cli_flags:
        assert "--" not in msg, f"a CLI flag leaked into the message: {msg!r}"
    return msg


def temporary(sinks) -> dict:
    """Every sink of ``sinks`` to a temporary layer."""
    return {k: "TEMPORARY_OUTPUT" for k in sinks}


def files(folder: Path) -> set[str]:
    """The files below ``folder``, as POSIX paths relative to it."""
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}


def square(x: float, y: float, size: float = 20.0) -> str:
    return f"POLYGON(({x} {y},{x + size} {y},{x + size} {y + size},{x} {y + size},{x} {y}))"


def memory_layer(uri: str, name: str, rows) -> QgsVectorLayer:
    """A memory layer of ``uri`` (``Point?crs=...&field=...``); ``rows`` are ``(wkt, *attributes)``."""
    layer = QgsVectorLayer(uri, name, "memory")
    assert layer.isValid()
    feats = []
    for wkt, *attrs in rows:
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry.fromWkt(wkt))
        if attrs:
            f.setAttributes(attrs)
        feats.append(f)
    assert layer.dataProvider().addFeatures(feats)[0]
    return layer


def points(*xy, crs: str = "EPSG:32649") -> QgsVectorLayer:
    """Take-off points."""
    return memory_layer(f"Point?crs={crs}", "takeoff", [(f"POINT({x} {y})",) for x, y in xy])


def polygons(crs: str, *wkts) -> QgsVectorLayer:
    """Zones drawn by the user."""
    return memory_layer(f"Polygon?crs={crs}", "zones", [(wkt,) for wkt in wkts])


def tiny_site() -> QgsVectorLayer:
    """Three boxes of 20 m: at (X0, Y0) 12 m high, 40 m east 20 m, 40 m north 8 m."""
    boxes = ((X0, Y0, 12.0), (X0 + 40, Y0, 20.0), (X0, Y0 + 40, 8.0))
    return memory_layer("Polygon?crs=EPSG:32649&field=height:double", "tiny_site",
                        [(square(x, y), h) for x, y, h in boxes])
