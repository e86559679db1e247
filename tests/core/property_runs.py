"""How many examples a property test runs: the CI count it gives, or ``OVP_RANDOM_SITES``
when that is set (the ``explore`` Hypothesis profile, tests/conftest.py; ``make
test-explore``).  A fixed ``@settings(max_examples=...)`` would override the profile."""

from __future__ import annotations

import os

RANDOM_SITES = "OVP_RANDOM_SITES"


def random_sites() -> int | None:
    """``OVP_RANDOM_SITES`` as a number of examples, or None when it is not set."""
    value = os.environ.get(RANDOM_SITES, "").strip()
    if not value:
        return None
    try:
        n = int(value)
    except ValueError:
        n = 0
    if n < 1:
        raise ValueError(f"{RANDOM_SITES} must be a whole number of examples >= 1, got {value!r}")
    return n


def examples(default: int) -> int:
    """Examples per property test: ``OVP_RANDOM_SITES`` when set, else ``default`` (CI's)."""
    n = random_sites()
    return default if n is None else n
