"""Keep pip wheels of shapely and pyproj on their own GEOS/PROJ inside QGIS executables.

The pip wheels bundle their C libraries (``shapely.libs/libgeos_c-*.so``,
``pyproj.libs/libproj-*.so``).  In ``python`` + ``import qgis`` that is fine: QGIS's libraries
are loaded privately.  But ``qgis_process.bin`` and the ``qgis`` desktop binary link the host
GEOS and PROJ directly, so their symbols are in the process's global scope, and the wheels'
extension modules bind to the *host* libraries instead of the bundled ones.  Observed on
Debian 12 / QGIS 3.22 (host GEOS 3.11, PROJ 9.1) with shapely 2.2 (GEOS 3.14) and pyproj 3.7
(PROJ 9.5): 2D polygons come back with a third coordinate, WKB export fails ("WKB output
dimension must be 2 or 3"), trimesh triangulation fails, and the process dies at exit with
"double free or corruption".

:func:`preload_bundled_wheels` imports such wheels with ``RTLD_DEEPBIND`` when (and only when)
the host exports GEOS or PROJ symbols globally, so each wheel resolves symbols to its own
bundled copies first.  :func:`binding_problems` checks afterwards that both work.
"""

from __future__ import annotations

import ctypes
import importlib
import importlib.util
import os
import sys

__all__ = ["WHEELS", "host_exports", "preload_bundled_wheels", "binding_problems", "keep_proj_context"]

#: the pyproj context managers of the threads that ran an algorithm (see keep_proj_context)
_PROJ_CONTEXTS: dict[int, object] = {}

#: packages whose pip wheels bundle a library that QGIS also links: (package, host symbol)
WHEELS: tuple[tuple[str, str], ...] = (("shapely", "GEOSversion"), ("pyproj", "proj_info"))


def host_exports(symbol: str) -> bool:
    """Whether ``symbol`` is in the process's global symbol scope (Linux/ELF)."""
    try:
        return hasattr(ctypes.CDLL(None), symbol)
    except OSError:
        return False


def _bundles_libs(package: str) -> str | None:
    """The package folder when it is an auditwheel-repaired wheel (a sibling ``<pkg>.libs``)."""
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        return None
    folder = list(spec.submodule_search_locations)[0]
    libs = os.path.join(os.path.dirname(folder), f"{package}.libs")
    return folder if os.path.isdir(libs) else None


def _extension_modules(package: str, folder: str) -> list[str]:
    """Dotted names of the compiled extension modules of a package."""
    from importlib.machinery import EXTENSION_SUFFIXES

    names = []
    for root, _dirs, files in os.walk(folder):
        for f in files:
            suffix = next((s for s in EXTENSION_SUFFIXES if f.endswith(s)), None)
            if suffix is None:
                continue
            rel = os.path.relpath(os.path.join(root, f[: -len(suffix)]), folder)
            names.append(".".join([package, *rel.split(os.sep)]))
    return sorted(names)


def preload_bundled_wheels() -> list[str]:
    """Import the :data:`WHEELS` that need it with ``RTLD_DEEPBIND``; returns those imported.

    A no-op outside Linux, when the host does not export the library's symbols (plain
    ``python``), when the package is not a wheel with bundled libraries (Debian packages link
    the host libraries anyway), when it is already imported, or with ``OVP_NO_DEEPBIND=1``
    (for diagnosis).
    """
    deepbind = getattr(os, "RTLD_DEEPBIND", None)
    if deepbind is None or not sys.platform.startswith("linux") or os.environ.get("OVP_NO_DEEPBIND") == "1":
        return []
    todo = []
    for package, symbol in WHEELS:
        if package in sys.modules or not host_exports(symbol):
            continue
        folder = _bundles_libs(package)
        if folder is not None:
            todo.append((package, folder))
    if not todo:
        return []
    done = []
    old = sys.getdlopenflags()
    sys.setdlopenflags(old | deepbind)
    try:
        for package, folder in todo:
            try:
                importlib.import_module(package)
                # Every extension module now, while the flag is set: some load lazily.
                for name in _extension_modules(package, folder):
                    try:
                        importlib.import_module(name)
                    except ImportError:
                        pass
            except ImportError:
                continue
            done.append(package)
    finally:
        sys.setdlopenflags(old)
    return done


def _minor(version: str) -> tuple[int, ...]:
    try:
        return tuple(int(p) for p in str(version).split(".")[:2])
    except ValueError:
        return ()


def binding_problems() -> list[str]:
    """What is wrong with the imported shapely/pyproj bindings (empty when they work)."""
    problems = []
    try:
        import numpy as np
        import shapely

        box = shapely.box(0.0, 0.0, 1.0, 1.0)
        coords = np.asarray(box.exterior.coords)
        if coords.ndim != 2 or coords.shape[1] != 2 or not shapely.from_wkb(shapely.to_wkb(box)).equals(box):
            problems.append(
                f"shapely {shapely.__version__} is bound to another GEOS than its own "
                "(2D geometries come back wrong); install a shapely built against QGIS's GEOS"
            )
    except ImportError:
        pass
    except Exception as exc:  # noqa: BLE001 (a broken binding raises anything)
        problems.append(f"shapely does not work in this QGIS ({type(exc).__name__}: {exc})")
    try:
        import pyproj
        from pyproj import _version

        runtime, compiled = pyproj.proj_version_str, _version.PROJ_COMPILED_VERSION_STR
        if _minor(runtime) != _minor(compiled):
            problems.append(
                f"pyproj {pyproj.__version__} was built for PROJ {compiled} but runs on PROJ "
                f"{runtime} (QGIS's); install a pyproj built against QGIS's PROJ"
            )
    except ImportError:
        pass
    return problems


def keep_proj_context() -> None:
    """Keep this OS thread's pyproj PROJ context alive for the rest of the process.

    pyproj >= 3.7 stores each OS thread's PROJ context in thread-specific storage but frees
    it with the Python thread state (its manager is a ``threading.local``).  QGIS runs
    Processing algorithms in pooled QThreads whose Python thread state ends with each task,
    so the next task on the same thread found the freed context: QGIS crashed (segfault in
    ``proj_create``) on the second run of a session, from the toolbox or the planner dialog.
    Holding the manager keeps one context per pool thread.  Older pyproj has no such manager
    and needs nothing.
    """
    try:
        from pyproj import CRS, _context
    except ImportError:
        return
    get = getattr(_context, "get_context_manager", None)
    if get is None:
        return
    if get() is None:
        CRS.from_epsg(4326)  # creates the thread's context (and its manager)
    manager = get()
    if manager is not None:
        _PROJ_CONTEXTS[id(manager)] = manager
