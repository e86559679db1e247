"""Package discovery for the wheel; everything else is in pyproject.toml.

The repo root IS the package ``ovp_planner`` (``package-dir = {"ovp_planner" = "."}``), and
pyproject's ``[tool.setuptools.packages.find]`` cannot put that prefix on what it finds (it would
ship ``core`` as a top-level package).  So the subpackages are found here, with setuptools' own
finder, and prefixed: a new subpackage (a folder with an ``__init__.py``) is in the wheel without
being listed anywhere.  Folders of data (``ovp_plugin/styles``, ``i18n``, ...) are not packages;
their files are the package data declared in pyproject.toml.
"""

from setuptools import find_packages, setup

#: development folders that are not part of the installed package
EXCLUDE = ("tests", "bench", "tools", "docs", "build", "dist", "demo_out")

if __name__ == "__main__":  # as setuptools runs it; `import ovp_planner.setup` does nothing
    setup(
        packages=["ovp_planner"]
        + [f"ovp_planner.{p}" for p in find_packages(".", exclude=[x for e in EXCLUDE for x in (e, f"{e}.*")])],
        # the name build_py leaves out of the package's modules (under a PEP 517 frontend argv[0]
        # is the frontend's hook runner, so without it this script would be in the wheel)
        script_name=__file__,
    )
