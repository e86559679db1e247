"""Running ``ovp:fullpipeline`` as a QGIS task: the feedback that feeds the dialog's log, and
the task itself (:class:`QgsProcessingAlgRunnerTask`, so QGIS stays responsive and Cancel
reaches the algorithm through its feedback)."""

from __future__ import annotations

from qgis.core import (
    QgsApplication,
    QgsProcessingAlgRunnerTask,
    QgsProcessingContext,
    QgsProcessingFeedback,
    QgsProject,
)
from qgis.PyQt.QtCore import pyqtSignal

__all__ = ["LogFeedback", "start_algorithm"]


class LogFeedback(QgsProcessingFeedback):
    """A feedback that re-emits every message as ``logged(text, kind)``.

    ``kind`` is ``"info"``, ``"warning"``, ``"error"``, ``"command"``, ``"console"`` or
    ``"debug"``.  The algorithm runs in a worker thread; the signal reaches the dialog through
    a queued connection, so the log is written in the GUI thread.
    """

    logged = pyqtSignal(str, str)

    def __init__(self):
        super().__init__()
        self.messages: list[tuple[str, str]] = []

    def _emit(self, text, kind: str) -> None:
        text = str(text)
        self.messages.append((text, kind))
        self.logged.emit(text, kind)

    def setProgressText(self, text):  # noqa: N802 (QGIS's name)
        self._emit(text, "info")
        super().setProgressText(text)

    def pushInfo(self, info):  # noqa: N802
        self._emit(info, "info")
        super().pushInfo(info)

    def pushWarning(self, warning):  # noqa: N802
        self._emit(warning, "warning")
        super().pushWarning(warning)

    def reportError(self, error, fatalError=False):  # noqa: N802, N803
        self._emit(error, "error")
        super().reportError(error, fatalError)

    def pushCommandInfo(self, info):  # noqa: N802
        self._emit(info, "command")
        super().pushCommandInfo(info)

    def pushConsoleInfo(self, info):  # noqa: N802
        self._emit(info, "console")
        super().pushConsoleInfo(info)

    def pushDebugInfo(self, info):  # noqa: N802
        self._emit(info, "debug")
        super().pushDebugInfo(info)


def start_algorithm(alg_id: str, parameters: dict, feedback: QgsProcessingFeedback, on_executed,
                    project: QgsProject | None = None):
    """Queue ``alg_id`` with ``parameters`` in QGIS's task manager.

    Returns ``(task, context)``; keep both alive until ``on_executed(successful, results)``
    (called in the GUI thread).  The context's project gives the layers named by id.
    """
    alg = QgsApplication.processingRegistry().algorithmById(alg_id)
    if alg is None:
        raise LookupError(f"no algorithm {alg_id}")
    context = QgsProcessingContext()
    context.setProject(project or QgsProject.instance())
    context.setFeedback(feedback)
    task = QgsProcessingAlgRunnerTask(alg, parameters, context, feedback)
    task.executed.connect(on_executed)
    QgsApplication.taskManager().addTask(task)
    return task, context
