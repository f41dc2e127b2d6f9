"""WGS-84 geodetic coordinates, ECEF positions and the flat-Earth approximation.

Longitude ``l`` and latitude ``mu`` in rad, height ``h`` in m (positive up), ECEF ``(x, y, z)``
in m, flat-Earth NED ``(x_n, y_n, z_n)`` in m (``z_n`` positive down). The ellipsoid is WGS-84
(``a = 6378137`` m, ``f = 1/298.257223563``). Every function broadcasts its arguments like numpy
and returns floats for scalar input, arrays of the broadcast shape otherwise (Rust
``marine_core::kinematics::geodetic``; MSS ``llh2ecef``, ``ecef2llh``, ``Rll``, ``llh2flat``,
``flat2llh``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from .. import _native
from .._native import MarineError
from .._types import ArrayLike, FloatArray

__all__ = [
    "FLATTENING",
    "SEMI_MAJOR_AXIS",
    "SEMI_MINOR_AXIS",
    "ecef_to_llh",
    "flat_to_llh",
    "llh_to_ecef",
    "llh_to_flat",
    "rotation_ned_to_ecef",
]

SEMI_MAJOR_AXIS = 6378137.0
"""WGS-84 semi-major axis ``a`` (m)."""
FLATTENING = 1.0 / 298.257223563
"""WGS-84 flattening ``f`` (dimensionless)."""
SEMI_MINOR_AXIS = SEMI_MAJOR_AXIS * (1.0 - FLATTENING)
"""WGS-84 semi-minor axis ``b = a (1 - f)`` (m)."""


def _int_text(i: int) -> str:
    try:
        t = str(i)
    except ValueError:  # more digits than sys.get_int_max_str_digits()
        return f"with {i.bit_length()} bits"
    return t if len(t) <= 40 else f"{t[:12]}...{t[-4:]} ({len(t)} digits)"


def _check_object(name: str, a: Any, v: np.ndarray) -> None:
    """An object array from Python integers beyond the float64 range (``10**400``) raises
    :class:`MarineError` naming the argument and the integer (not "dtype object")."""
    for item in v.flat if v.ndim else (a,):
        if isinstance(item, int) and not isinstance(item, bool):
            try:
                float(item)
            except OverflowError:
                raise MarineError(
                    f"{name} must be within the float64 range, got the integer {_int_text(item)}"
                ) from None


def _broadcast3(
    fn: Callable[..., tuple[float, float, float]], names: tuple[str, ...], *args: ArrayLike
) -> tuple[Any, Any, Any]:
    arrays = []
    for name, a in zip(names, args):
        v = np.asarray(a)
        if v.dtype.kind == "O":
            _check_object(name, a, v)
        if v.dtype.kind not in "iuf":  # bools are not numbers
            raise MarineError(f"{name} must be a real number or array, got dtype {v.dtype}")
        arrays.append(v.astype(np.float64))
    try:
        b = np.broadcast_arrays(*arrays)
    except ValueError as e:
        raise MarineError(f"{', '.join(names)} must broadcast to one shape: {e}") from None
    shape = b[0].shape
    if shape == ():
        return fn(*(float(x) for x in b))
    out = np.empty((3, *shape))
    for idx in np.ndindex(shape):
        out[(slice(None), *idx)] = fn(*(float(x[idx]) for x in b))
    return out[0], out[1], out[2]


def llh_to_ecef(
    longitude: ArrayLike, latitude: ArrayLike, height: ArrayLike
) -> tuple[Any, Any, Any]:
    """ECEF position ``x, y, z`` (m) of longitude ``l``, latitude ``mu`` (rad), height ``h`` (m).

    ``x = (N + h) cos(mu) cos(l)``, ``y = (N + h) cos(mu) sin(l)``,
    ``z = (N (1 - e^2) + h) sin(mu)``, ``N = a / sqrt(1 - e^2 sin^2 mu)`` (MSS ``llh2ecef``).

    Raises
    ------
    MarineError
        For non-finite input or arguments that do not broadcast.
    """
    return _broadcast3(
        _native.geodetic_llh_to_ecef,
        ("longitude", "latitude", "height"),
        longitude,
        latitude,
        height,
    )


def ecef_to_llh(x: ArrayLike, y: ArrayLike, z: ArrayLike) -> tuple[Any, Any, Any]:
    """Longitude ``l``, latitude ``mu`` (rad) and height ``h`` (m) of an ECEF position (m).

    A bounded fixed-point iteration on ``tan(mu)`` (MSS ``ecef2llh``); on the spin axis
    ``mu = +-pi/2``.

    Raises
    ------
    MarineError
        For non-finite input, or when the iteration does not converge (deep inside the Earth).
    """
    return _broadcast3(_native.geodetic_ecef_to_llh, ("x", "y", "z"), x, y, z)


def rotation_ned_to_ecef(longitude: float, latitude: float) -> FloatArray:
    """Rotation matrix ``R`` (3, 3) from NED at ``(l, mu)`` (rad) to ECEF, ``v_e = R v_n``.

    MSS ``Rll``.
    """
    return _native.geodetic_rotation_ned_to_ecef(longitude, latitude)


def llh_to_flat(
    longitude: ArrayLike,
    latitude: ArrayLike,
    height: ArrayLike,
    l0: float,
    mu0: float,
    h_ref: float,
) -> tuple[Any, Any, Any]:
    """Flat-Earth NED ``x_n, y_n, z_n`` (m) of ``(l, mu, h)`` about the origin ``(l0, mu0, h_ref)``.

    ``x_n = (mu - mu0)(M(mu0) + h_ref)``, ``y_n = ssa(l - l0)(N(mu0) + h_ref) cos(mu0)``,
    ``z_n = h_ref - h`` (Farrell 2008, eq. 2.59; MSS ``llh2flat``, which does not wrap
    ``l - l0``).

    Raises
    ------
    MarineError
        For non-finite input or an origin at a pole.
    """
    return _broadcast3(
        _native.geodetic_llh_to_flat,
        ("longitude", "latitude", "height", "l0", "mu0", "h_ref"),
        longitude,
        latitude,
        height,
        l0,
        mu0,
        h_ref,
    )


def flat_to_llh(
    x_n: ArrayLike, y_n: ArrayLike, z_n: ArrayLike, l0: float, mu0: float, h_ref: float
) -> tuple[Any, Any, Any]:
    """``l, mu, h`` of a flat-Earth NED position (m) about the origin ``(l0, mu0, h_ref)``.

    The inverse of :func:`llh_to_flat` (MSS ``flat2llh``); ``l`` is wrapped to ``[-pi, pi)``.

    Raises
    ------
    MarineError
        For non-finite input or an origin at a pole.
    """
    return _broadcast3(
        _native.geodetic_flat_to_llh,
        ("x_n", "y_n", "z_n", "l0", "mu0", "h_ref"),
        x_n,
        y_n,
        z_n,
        l0,
        mu0,
        h_ref,
    )
