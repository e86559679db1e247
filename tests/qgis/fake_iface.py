"""A QGIS Desktop ``iface`` stand-in with real widgets: a main window, a ``QgsMessageBar``, a
``QgsMapCanvas``, a plugin toolbar and the plugin menus as lists (so tests can check that
``unload`` leaves nothing behind)."""

from __future__ import annotations

from qgis.gui import QgsMapCanvas, QgsMessageBar
from qgis.PyQt.QtWidgets import QMainWindow, QToolBar


class FakeIface:
    def __init__(self):
        self.window = QMainWindow()
        self.bar = QgsMessageBar(self.window)
        self.canvas = QgsMapCanvas(self.window)
        self.canvas.resize(400, 300)
        self.toolbar = QToolBar("Plugins", self.window)
        #: plugin menu name -> its actions, as QGIS's removePluginMenu drops an empty menu
        self.menus: dict[str, list] = {}

    def mainWindow(self):  # noqa: N802 (QGIS's names)
        return self.window

    def messageBar(self):  # noqa: N802
        return self.bar

    def mapCanvas(self):  # noqa: N802
        return self.canvas

    def addPluginToMenu(self, name, action):  # noqa: N802
        self.menus.setdefault(name, []).append(action)

    def removePluginMenu(self, name, action):  # noqa: N802
        actions = self.menus.get(name, [])
        if action in actions:
            actions.remove(action)
        if not actions:
            self.menus.pop(name, None)

    def addToolBarIcon(self, action):  # noqa: N802
        self.toolbar.addAction(action)

    def addToolBarWidget(self, widget):  # noqa: N802
        return self.toolbar.addWidget(widget)

    def removeToolBarIcon(self, action):  # noqa: N802
        self.toolbar.removeAction(action)

    def ours(self, object_name: str = "ovpDependencyMessage") -> list:
        """The message bar items of ours (by object name)."""
        return [item for item in self.bar.items() if item.objectName() == object_name]

    def close(self):
        self.canvas.setLayers([])
        self.window.deleteLater()
