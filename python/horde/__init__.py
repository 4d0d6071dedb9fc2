"""Horde from Python: compiled configs, running Hordes, run-folder and experience readers.

The per-step work stays in C++ (the ``_horde`` extension); Python loads a config, feeds
observations (or lets the Horde step its own environment) and reads the results as numpy
arrays. See python/README.md for the API.
"""

import os as _os

from ._horde import CheckpointError, DivergenceError, ExperienceError, Horde, Model
from ._horde import _load
from .drive import drive
from .experience import Experience, read_experience, write_experience
from .run_reader import Run, read_run

__all__ = [
    "CheckpointError", "ConfigError", "DivergenceError", "Experience", "ExperienceError", "Horde", "Model",
    "Run", "drive", "load", "read_experience", "read_run", "write_experience",
]


class ConfigError(ValueError):
    """A config that does not load or compile: str() is the report, one FILE:LINE:COL line per problem.

    ``diagnostics`` holds each problem as a dict: location ("FILE:LINE:COL"), file, line, column,
    path (the key path), message, severity, notes and text (the whole formatted line).
    """

    def __init__(self, report, diagnostics):
        super().__init__(report)
        self.report = report
        self.diagnostics = [d for d in diagnostics if d["severity"] == "error"]
        self.warnings = [d for d in diagnostics if d["severity"] == "warning"]


def load(path_or_text, overrides=(), name="<text>"):
    """Loads, validates and compiles a config: a path to a .yaml/.lua file, or YAML text.

    ``overrides`` are the command line's ``key=value``, ``+key=value``, ``~key``. Text is
    recognised by a line break or a ``:`` (a path has neither); ``name`` names it in messages.
    Returns a Model; raises ConfigError listing every problem.
    """
    if isinstance(overrides, (str, bytes)):
        raise TypeError(f"overrides: expected a list of 'key=value' strings, got the string {overrides!r}")
    source = _os.fspath(path_or_text)
    is_text = "\n" in source or (":" in source and not _os.path.exists(source))
    model, report, diagnostics = _load(source, list(overrides), is_text, name)
    if model is None:
        raise ConfigError(report, diagnostics)
    return model
