"""One exception root for the whole pipeline.

The Processing adapters turn :class:`OvpError` into ``QgsProcessingException``; the CLI prints
it as one line on stderr and exits non-zero.  Every message names the input and the fix.
"""

from __future__ import annotations

import re
from collections.abc import Callable

__all__ = ["OvpError", "InputError", "OutputError", "Cancelled", "option_flag"]

#: ``{gsd}``-style placeholders: an option named in a message, rendered by each front-end
_PLACEHOLDER = re.compile(r"\{([a-z][a-z0-9_]*)\}")


def option_flag(name: str) -> str:
    """The CLI flag of an option name: ``"min_agl"`` -> ``"--min-agl"``."""
    return "--" + name.replace("_", "-")


class OvpError(Exception):
    """Root of every error the pipeline raises on purpose."""


class InputError(OvpError):
    """An input (file, layer, parameter) cannot be used as given.

    ``message`` names options as ``{name}`` placeholders of their option names (``"{gsd} must
    be > 0"``), never as CLI flags or Processing parameter names: each front-end renders them
    as its own (:meth:`render`).  ``param`` is the option at fault, for front-ends that point at
    it; ``str(error)`` renders the placeholders as the option names themselves.
    """

    def __init__(self, message: str, param: str | None = None) -> None:
        self.template = str(message)
        self.param = param
        super().__init__(self.render())

    def options(self) -> list[str]:
        """The option names the message refers to (``param`` first)."""
        names = [self.param] if self.param else []
        names += [n for n in _PLACEHOLDER.findall(self.template) if n not in names]
        return names

    def render(self, name: Callable[[str], str] | None = None) -> str:
        """The message with every ``{option}`` replaced by ``name(option)``."""
        name = name or (lambda option: option)
        return _PLACEHOLDER.sub(lambda m: name(m.group(1)), self.template)


class OutputError(OvpError):
    """An output cannot be written (exists, unwritable, ...)."""


class Cancelled(OvpError):
    """The user cancelled the run (QGIS feedback or Ctrl-C)."""

    def __init__(self, message: str = "cancelled by the user") -> None:
        super().__init__(message)
