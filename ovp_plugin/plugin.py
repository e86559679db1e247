"""The QGIS plugin: the Processing provider, and in QGIS Desktop the menu, the toolbar button,
the "Plan a site" dialog and the dependency message.

``qgis_process`` calls ``classFactory(None)`` then :meth:`OvpPlugin.initProcessing` and never
:meth:`OvpPlugin.initGui`, so nothing outside ``initGui``/``unload`` touches ``iface`` or makes
a widget.  When a required Python package is missing, :meth:`OvpPlugin.initProcessing`
registers no provider at all (one line in the message log says why) and ``initGui`` shows one
message bar item with the install command and an *Install* button.
"""

from __future__ import annotations

import os
import sys

from qgis.core import QgsApplication, QgsMessageLog
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from ..processing.compat import LOG_WARNING
from ..processing.provider import LOG_TAG, OvpProvider
from . import deps
from .translation import install_translator, remove_translator

__all__ = ["OvpPlugin", "ICON_PATH", "TOOLBOX_FILTER", "STAGES"]

ICON_PATH = os.path.join(os.path.dirname(__file__), "icons", "ovp.svg")
#: what the Processing toolbox search is set to: matches the ids ``ovp:...`` of our algorithms
TOOLBOX_FILTER = "ovp:"
#: the algorithms of the "Algorithms" sub-menu, in the order a planner runs them
STAGES = ("roughmodel", "planviews", "planflights", "zones", "trajectories", "exportmissions",
          "fullpipeline", "evaluate", "compare")


class OvpPlugin:
    """Entry point of the plugin (``iface`` is ``None`` under ``qgis_process``)."""

    def __init__(self, iface=None):
        self.iface = iface
        self.provider: OvpProvider | None = None
        #: every QAction of ours (menu entries, sub-menu entries, the toolbar button's)
        self.actions: list = []
        self.stage_actions: dict[str, object] = {}
        self.menu = None  # the "Algorithms" sub-menu
        self.tool_button = None
        self.toolbar_action = None
        self.dialog = None
        self.problems: list[deps.Problem] | None = None
        self.dependency_message: deps.DependencyMessage | None = None
        self.translator = install_translator()

    def tr(self, string: str) -> str:
        return QCoreApplication.translate("OvpPlugin", string)

    # -----------------------------------------------------------------------------------------
    def check_dependencies(self) -> list[deps.Problem]:
        """:func:`deps.check`, never raising (a failing check is a problem of its own)."""
        try:
            return deps.check()
        except Exception as exc:  # noqa: BLE001 (the plugin must load whatever happens)
            return [deps.Problem("?", f"the dependency check failed ({type(exc).__name__}: {exc})", True)]

    def missing_required(self) -> bool:
        return any(p.required for p in self.problems or [])

    def initProcessing(self) -> None:  # noqa: N802 (QGIS's name)
        """Check the dependencies, then create the provider and add it to the Processing
        registry (idempotent).  Without a required package no provider is added, so nothing
        is half-registered; no GUI work here (qgis_process calls this alone)."""
        if self.provider is not None:
            return
        if self.problems is None:  # QGIS calls this, then initGui calls it again
            self.problems = self.check_dependencies()
        elif self.missing_required():
            return  # said once already
        if self.missing_required():
            line = self.tr("OVP Planner algorithms are not loaded: {0}. Install command: {1}").format(
                deps.summary(self.problems), self.install_line())
            QgsMessageLog.logMessage(line, LOG_TAG, LOG_WARNING)
            if self.iface is None:
                # qgis_process prints no message log: the one line goes to stderr
                sys.stderr.write(f"{LOG_TAG}: {line}\n")
            return
        provider = OvpProvider()
        if QgsApplication.processingRegistry().addProvider(provider):
            self.provider = provider
        else:
            QgsMessageLog.logMessage(
                self.tr("A Processing provider with the id 'ovp' is already registered."),
                LOG_TAG,
                LOG_WARNING,
            )

    def install_line(self) -> str:
        specs = [p.pip for p in self.problems or [] if p.pip]
        return deps.command_line(deps.install_command(specs)) if specs else "-"

    # -----------------------------------------------------------------------------------------
    def initGui(self) -> None:  # noqa: N802 (QGIS's name)
        self.initProcessing()
        if self.iface is None:
            return
        from qgis.PyQt.QtWidgets import QAction, QMenu, QToolButton

        window = self.iface.mainWindow()
        ready = self.provider is not None
        plan = self._action("ovpPlanSite", self.tr("Plan a site…"),
                            self.tr("Plan the flights and missions of a site in one dialog"), self.open_dialog,
                            icon=QIcon(ICON_PATH))
        plan.setEnabled(ready)
        self.iface.addPluginToMenu(self.menu_name(), plan)

        self.menu = QMenu(self.tr("Algorithms"), window)
        self.menu.setObjectName("ovpAlgorithmsMenu")
        self.menu.setIcon(QIcon(ICON_PATH))
        registry = QgsApplication.processingRegistry()
        for name in STAGES:
            alg = registry.algorithmById(f"ovp:{name}") if ready else None
            label = alg.displayName() if alg is not None else f"ovp:{name}"
            action = self._action(f"ovpStage_{name}", label, f"ovp:{name}",
                                  lambda _checked=False, n=name: self.open_algorithm(n))
            action.setEnabled(alg is not None)
            self.menu.addAction(action)
            self.stage_actions[name] = action
        self.menu.addSeparator()
        toolbox = self._action("ovpPlannerOpenToolbox", self.tr("Open in the Processing toolbox"),
                               self.tr("Open the Processing toolbox at the OVP Planner algorithms"),
                               self.open_toolbox)
        self.menu.addAction(toolbox)
        self.iface.addPluginToMenu(self.menu_name(), self.menu.menuAction())
        self.actions.append(self.menu.menuAction())

        check = self._action("ovpCheckDependencies", self.tr("Python dependencies…"),
                             self.tr("Check the Python packages OVP Planner needs and install missing ones"),
                             self.show_dependencies)
        self.iface.addPluginToMenu(self.menu_name(), check)

        # one toolbar button: "Plan a site…", its arrow lists each stage's dialog
        self.tool_button = QToolButton(window)
        self.tool_button.setObjectName("ovpPlannerToolButton")
        self.tool_button.setPopupMode(QToolButton.MenuButtonPopup)
        self.tool_button.setDefaultAction(plan)
        self.tool_button.setMenu(self.menu)
        self.toolbar_action = self.iface.addToolBarWidget(self.tool_button)
        if not isinstance(self.toolbar_action, QAction):  # an iface stub without a toolbar
            self.toolbar_action = None

        if self.problems:
            self.show_dependencies(only_problems=True)

    def _action(self, object_name: str, text: str, tip: str, slot, icon=None):
        from qgis.PyQt.QtWidgets import QAction

        action = QAction(icon, text, self.iface.mainWindow()) if icon else QAction(text, self.iface.mainWindow())
        action.setObjectName(object_name)
        action.setToolTip(tip)
        action.setStatusTip(tip)
        action.triggered.connect(slot)
        self.actions.append(action)
        return action

    def menu_name(self) -> str:
        return self.tr("&OVP Planner")

    def unload(self) -> None:
        if self.dependency_message is not None:
            self.dependency_message.remove()
            self.dependency_message = None
        if self.dialog is not None:
            self.dialog.shutdown()
            self.dialog.deleteLater()
            self.dialog = None
        if self.iface is not None:
            if self.toolbar_action is not None:
                self.iface.removeToolBarIcon(self.toolbar_action)
            for action in self.actions:
                self.iface.removePluginMenu(self.menu_name(), action)
            for action in self.actions:
                action.deleteLater()
            if self.tool_button is not None:
                self.tool_button.deleteLater()
            if self.menu is not None:
                self.menu.deleteLater()
        self.actions = []
        self.stage_actions = {}
        self.tool_button = self.toolbar_action = self.menu = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        remove_translator(self.translator)
        self.translator = None

    # -----------------------------------------------------------------------------------------
    def show_dependencies(self, _checked=False, only_problems: bool = False):
        """The dependency message bar item (re-checked from the menu); ``None`` when all is
        there and ``only_problems``."""
        if self.iface is None:
            return None
        if not only_problems:
            self.problems = self.check_dependencies()
        if self.dependency_message is not None:
            self.dependency_message.remove()
            self.dependency_message = None
        bar = self.iface.messageBar()
        if not self.problems:
            if not only_problems:
                bar.pushSuccess("OVP Planner", self.tr("Every Python package OVP Planner uses is installed."))
            return None
        self.dependency_message = deps.DependencyMessage(bar, self.problems, self.iface.mainWindow())
        item = self.dependency_message.show()
        if only_problems and not self.missing_required():
            item.setDuration(20)  # optional ones only: do not stay at every start
        return item

    def open_dialog(self, _checked=False):
        """The "Plan a site" dialog (one per session, kept between openings)."""
        if self.iface is None or self.provider is None:
            return None
        if self.dialog is None:
            from .dialog import PlanSiteDialog

            self.dialog = PlanSiteDialog(self.iface, self.iface.mainWindow())
        self.dialog.show()
        self.dialog.raise_()
        self.dialog.activateWindow()
        return self.dialog

    def open_algorithm(self, name: str) -> bool:
        """The Processing dialog of ``ovp:<name>``."""
        if self.provider is None or QgsApplication.processingRegistry().algorithmById(f"ovp:{name}") is None:
            return False
        import processing

        processing.execAlgorithmDialog(f"ovp:{name}")
        return True

    def processing_toolbox(self):
        """The Processing toolbox dock of QGIS Desktop, or ``None``."""
        if self.iface is None:
            return None
        try:
            from qgis import utils

            toolbox = getattr(utils.plugins.get("processing"), "toolbox", None)
        except (ImportError, AttributeError):
            toolbox = None
        if toolbox is None:
            from qgis.PyQt.QtWidgets import QDockWidget

            toolbox = self.iface.mainWindow().findChild(QDockWidget, "ProcessingToolbox")
        return toolbox

    def open_toolbox(self, _checked=False) -> bool:
        """Show the Processing toolbox filtered to our provider; ``False`` if there is none."""
        toolbox = self.processing_toolbox()
        if toolbox is None:
            if self.iface is not None:
                self.iface.messageBar().pushWarning(
                    "OVP Planner", self.tr("The Processing plugin is not enabled: enable it to use OVP Planner.")
                )
            return False
        if hasattr(toolbox, "setUserVisible"):
            toolbox.setUserVisible(True)
        else:
            toolbox.show()
        toolbox.raise_()
        search = getattr(toolbox, "searchBox", None)
        if search is None:
            from qgis.gui import QgsFilterLineEdit

            search = toolbox.findChild(QgsFilterLineEdit)
        if search is not None:
            search.setText(TOOLBOX_FILTER)
        return True
