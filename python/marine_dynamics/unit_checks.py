"""Checks for values that are valid numbers but almost certainly in the wrong unit.

Two slips are common when porting scripts: a shaft speed in rpm passed where the model takes
rad/s (1200 "rpm" is 7.6 times the REMUS 100's 157 rad/s limit), and an angle in degrees passed
where a direction in radians is expected (``current_direction=170``). Such values are not
errors (the models saturate the shaft, and any angle is a direction), so they raise
:class:`MarineWarning` (a :class:`UserWarning`) by default:

* a propeller or shaft command above the model's limit by more than :data:`SHAFT_FACTOR` (5)
  in a model's ``derivative`` and in :class:`~marine_dynamics.Simulator` (``step``, ``rhs``,
  ``simulate``, ``simulate_closed_loop``, ``simulate_batch``), checked in Rust while the
  inputs are read (Python is called only for a command beyond the factor);
* a direction (rad) outside ``[-2 pi, 2 pi]`` in the model builders of
  :mod:`marine_dynamics.models` (``current_direction``).

:func:`set_unit_checks` makes them raise :class:`~marine_dynamics.MarineError` instead
(``"raise"``) or turns them off (``"ignore"``); the standard ``warnings`` filters work too
(``warnings.simplefilter("error", MarineWarning)``). The :mod:`marine_dynamics.mss` layer keeps
MSS's units (rpm where MSS takes rpm) and converts them itself.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from ._native import MarineError

__all__ = [
    "SHAFT_FACTOR",
    "MarineWarning",
    "check_direction",
    "check_shaft_array",
    "check_shaft_commands",
    "check_shaft_vector",
    "get_unit_checks",
    "set_unit_checks",
    "shaft_inputs",
    "unit_checks",
]

SHAFT_FACTOR = 5.0
"""A shaft command above this multiple of the model's limit is reported (rpm for rad/s is 9.55).
The native checks use the same constant (``crates/marine-py/src/unit_checks.rs``)."""

_MODES = ("warn", "raise", "ignore")
_mode = "warn"


class MarineWarning(UserWarning):
    """A value that is valid but probably in the wrong unit (rpm for rad/s, degrees for rad)."""


def get_unit_checks() -> str:
    """The current mode: ``"warn"`` (default), ``"raise"`` or ``"ignore"``."""
    return _mode


def set_unit_checks(mode: str) -> str:
    """Sets what a suspicious unit does: ``"warn"`` (:class:`MarineWarning`), ``"raise"``
    (:class:`~marine_dynamics.MarineError`) or ``"ignore"``. Returns the previous mode."""
    global _mode
    if mode not in _MODES:
        raise MarineError(f"mode must be one of {list(_MODES)}, got {mode!r}")
    previous, _mode = _mode, mode
    return previous


@contextmanager
def unit_checks(mode: str) -> Iterator[None]:
    """Context manager: :func:`set_unit_checks` for the duration of a ``with`` block."""
    previous = set_unit_checks(mode)
    try:
        yield
    finally:
        set_unit_checks(previous)


def _report(message: str, stacklevel: int) -> None:
    if _mode == "raise":
        raise MarineError(message)
    if _mode == "warn":
        warnings.warn(message, MarineWarning, stacklevel=stacklevel + 1)


def check_direction(name: str, value: Any, stacklevel: int = 2) -> None:
    """Reports a direction ``value`` (rad) outside ``[-2 pi, 2 pi]``: probably degrees."""
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        return  # the callee reports wrong types and integers beyond the float64 range
    if math.isfinite(v) and abs(v) > 2.0 * math.pi:
        _report(
            f"{name} = {v} rad is outside [-2 pi, 2 pi]: degrees passed as radians? "
            f"({v} deg is {math.radians(v):.6g} rad)",
            stacklevel + 1,
        )


def shaft_inputs(model: Any) -> tuple[tuple[int, float], ...]:
    """The shaft-speed inputs of ``model`` as ``(index, limit in rad/s)`` pairs (empty for a
    model without shaft-speed commands, or an object that is not a model): the model's own
    ``Model.shaft_inputs``, which the native checks of ``Model.derivative`` and the
    :class:`~marine_dynamics.Simulator` use."""
    try:
        pairs = model.shaft_inputs
        return tuple((int(i), float(lim)) for i, lim in pairs if lim > 0)
    except (AttributeError, TypeError, ValueError):
        return ()


def _native_shaft_report(index: int, worst: float, limit: float, stacklevel: int) -> None:
    """Called by the native code (``crates/marine-py/src/unit_checks.rs``) only when a shaft
    command ``worst`` exceeds :data:`SHAFT_FACTOR` times its ``limit``: reports it by the mode.
    ``stacklevel`` 1 is the Python code that called the native function."""
    _report(_shaft_message(index, worst, limit), stacklevel + 1)


# At most this many elements are scanned in an input array (larger ones are left to the
# model's own checks; a broadcast view can have 10^10 rows).
_MAX_SCAN = 10_000_000


def check_shaft_vector(shafts: tuple[tuple[int, float], ...], u: Any, stacklevel: int = 2) -> None:
    """The fast check of one input vector ``u`` against ``shafts`` from :func:`shaft_inputs`."""
    if _mode == "ignore":
        return
    for i, lim in shafts:
        try:
            v = abs(float(u[i]))
        except (TypeError, ValueError, OverflowError, IndexError, KeyError):
            return  # the simulator reports a malformed u
        if v > SHAFT_FACTOR * lim and math.isfinite(v):
            _report(_shaft_message(i, v, lim), stacklevel + 1)
            return


def check_shaft_array(shafts: tuple[tuple[int, float], ...], u: Any, stacklevel: int = 2) -> None:
    """The check of an input array whose last axis is the input (``(N, n_u)``, ``(B, N, n_u)``)."""
    if _mode == "ignore":
        return
    try:
        a = np.asarray(u)
    except (TypeError, ValueError):
        return
    if a.dtype.kind not in "biuf" or a.ndim == 0 or a.size > _MAX_SCAN:
        return
    valid = [(i, lim) for i, lim in shafts if i < a.shape[-1]]
    if not valid or a.size == 0:
        return
    # One pass over the shaft columns: the largest finite magnitude per column (fmax skips
    # NaN; a column holding an infinity is left to the model's own checks).
    cols = a[..., [i for i, _ in valid]].reshape(-1, len(valid)).astype(np.float64, copy=False)
    worst = np.fmax.reduce(np.abs(cols), axis=0)
    for (i, lim), w in zip(valid, worst.tolist()):
        if math.isfinite(w) and w > SHAFT_FACTOR * lim:
            _report(_shaft_message(i, w, lim), stacklevel + 1)
            return


def _shaft_message(i: int, worst: float, lim: float) -> str:
    return (
        f"shaft command u[{i}] = {worst:g} is {worst / lim:.3g} times the model's limit "
        f"{lim:g} rad/s: rpm passed as rad/s? ({worst:g} rpm is "
        f"{worst * 2 * math.pi / 60:.6g} rad/s)"
    )


def check_shaft_commands(model: Any, u: Any, stacklevel: int = 2) -> None:
    """Reports a shaft-speed command ``|u_i|`` above :data:`SHAFT_FACTOR` times the model's limit
    (rad/s): probably rpm. ``u`` is one input vector or an array whose last axis is the input.
    """
    check_shaft_array(shaft_inputs(model), u, stacklevel + 1)
