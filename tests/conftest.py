"""Hypothesis profiles for every run of the tests (issue 20).

``ci``, the default: derandomised, with no example database, so that the property tests draw
the same examples on every run of a commit, and a commit that passes once passes every time.
``explore``: loaded when ``OVP_RANDOM_SITES=N`` is set (``make test-explore N=...``): fresh
random draws, N examples per property test (:func:`tests.core.property_runs.examples`), and
each failure printed with the blob that reproduces it (``@reproduce_failure``); add the
failing case as an ``@example`` regression before fixing it.
"""

from __future__ import annotations

import os

try:
    from hypothesis import settings
except ImportError:  # a run without the test extras (Hypothesis is one of them)
    settings = None

#: the variable that turns on exploring, and the number of examples per property test
RANDOM_SITES = "OVP_RANDOM_SITES"


def _profile() -> str:
    return "explore" if os.environ.get(RANDOM_SITES, "").strip() else "ci"


if settings is not None:
    settings.register_profile("ci", derandomize=True, database=None, deadline=None)
    settings.register_profile("explore", derandomize=False, database=None, deadline=None, print_blob=True)
    settings.load_profile(_profile())


def pytest_report_header(config):
    if settings is None:
        return None
    n = os.environ.get(RANDOM_SITES, "").strip()
    return f"hypothesis profile: {_profile()}" + (f" ({RANDOM_SITES}={n} examples per property test)" if n else "")
