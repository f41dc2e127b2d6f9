"""Wind: relative wind, wind-load coefficients (Isherwood 1972, Blendermann 1994, user tables),
loads, mean-wind profiles and gusts.

Rust ``marine_core::wind`` (Fossen 2021, *Handbook of Marine Craft Hydrodynamics and Motion
Control*, 2nd ed., section 10.1; MSS ``isherwood72``, ``blendermann94``). SI units: speeds in
m/s, angles in rad, areas in m^2, lengths in m, frequencies in Hz, spectra in m^2/s.

Conventions:

* ``wind_direction`` (``beta_w``) is the direction the wind blows **towards** (rad from North,
  as for waves and currents); a meteorological "from" direction converts by
  :func:`direction_towards`.
* ``gamma_rw = -atan2(v_rw, u_rw)`` in ``(-pi, pi]``: 0 is a relative wind from dead ahead,
  ``+pi/2`` from port (pushing the vessel to starboard, ``C_Y > 0``), ``-pi/2`` from starboard.
* Loads ``tau = 1/2 rho_a V_rw^2 [C_X A_Fw, C_Y A_Lw, 0, C_K A_Lw H, 0, C_N A_Lw L_oa]`` in the
  body frame, one row ``[X, Y, Z, K, M, N]`` per angle.
* ``rho_a`` defaults to :data:`AIR_DENSITY` = 1.225 kg/m^3 (ISO 2533 at 15 C); MSS uses
  :data:`MSS_AIR_DENSITY` = 1.224.

Coefficient functions return an array of shape ``gamma_rw.shape + (4,)`` with the columns
``[C_X, C_Y, C_K, C_N]``; load functions ``gamma_rw.shape + (6,)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _native
from ._native import MarineError
from ._types import ArrayLike, FloatArray

__all__ = [
    "AIR_DENSITY",
    "MSS_AIR_DENSITY",
    "SHIP_TYPES",
    "CoefficientTable",
    "blendermann_coefficients",
    "blendermann_load",
    "blendermann_parameters",
    "direction_towards",
    "froya_profile",
    "froya_turbulence_intensity",
    "gust_realisation",
    "gust_spectrum",
    "gust_variance",
    "isherwood_coefficients",
    "isherwood_load",
    "load",
    "logarithmic_profile",
    "power_law_profile",
    "relative_wind",
]

AIR_DENSITY: float = _native.AIR_DENSITY
MSS_AIR_DENSITY: float = _native.MSS_AIR_DENSITY

#: Blendermann's 17 ship types, in MSS's ``vessel_no`` order (index + 1).
SHIP_TYPES: tuple[str, ...] = tuple(_native.WIND_SHIP_TYPES)


def _arr(name: str, x: ArrayLike) -> FloatArray:
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise MarineError(f"{name} must be a real array") from e
    return a


def _rows(shape: tuple[int, ...], flat: Any, m: int) -> FloatArray:
    return np.asarray(flat, dtype=np.float64).reshape((*shape, m))


def relative_wind(
    u: ArrayLike, v: ArrayLike, psi: ArrayLike, wind_speed: float, wind_direction: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Relative wind ``(v_rw, gamma_rw, u_rw, v_rw)`` (Fossen 2021, eqs. 10.10-10.12).

    ``u_rw = u - V_w cos(beta_w - psi)``, ``v_rw = v - V_w sin(beta_w - psi)``,
    ``v_rw = sqrt(u_rw^2 + v_rw^2)``, ``gamma_rw = -atan2(v_rw, u_rw)``. ``u, v, psi`` broadcast
    together; ``wind_direction`` is where the wind blows towards (rad from North).
    """
    ub, vb, pb = np.broadcast_arrays(_arr("u", u), _arr("v", v), _arr("psi", psi))
    r = _rows(
        ub.shape,
        _native.wind_relative(ub.ravel(), vb.ravel(), pb.ravel(), wind_speed, wind_direction),
        4,
    )
    return r[..., 0], r[..., 1], r[..., 2], r[..., 3]


def direction_towards(direction_from: ArrayLike) -> FloatArray:
    """The direction the wind blows towards, ``beta_from + pi`` wrapped to ``(-pi, pi]``."""
    a = _arr("direction_from", direction_from) + np.pi
    w = np.remainder(a + np.pi, 2 * np.pi) - np.pi
    return np.where(w == -np.pi, np.pi, w)


def isherwood_coefficients(
    gamma_rw: ArrayLike,
    loa: float,
    beam: float,
    a_lw: float,
    a_fw: float,
    a_ss: float,
    perimeter: float,
    centroid: float,
    masts: float,
) -> FloatArray:
    """Isherwood's (1972) ``[C_X, C_Y, C_K = 0, C_N]`` for a merchant ship (MSS parameter order).

    ``loa`` length overall, ``beam``, ``a_lw``/``a_fw`` lateral/frontal projected areas,
    ``a_ss`` superstructure lateral area, ``perimeter`` of the lateral projection, ``centroid``
    distance of the lateral-area centroid from
    the bow, ``masts`` mast groups (MSS order). Signed for ``gamma_rw < 0`` (``C_Y, C_N`` odd).
    """
    g = _arr("gamma_rw", gamma_rw)
    flat = _native.wind_isherwood_coefficients(
        g.ravel(), [loa, beam, a_lw, a_fw, a_ss, perimeter, centroid, masts]
    )
    return _rows(g.shape, flat, 4)


def blendermann_parameters(ship_type: str | int) -> dict[str, float]:
    """Blendermann's (1994) ``CD_t, CD_l_AF_bow, CD_l_AF_stern, delta, kappa`` of a ship type
    (a name of :data:`SHIP_TYPES` or MSS's ``vessel_no`` 1-17)."""
    p = _native.wind_blendermann_parameters(ship_type)
    keys = ("cd_t", "cd_l_af_bow", "cd_l_af_stern", "delta", "kappa")
    return dict(zip(keys, p, strict=True))


def blendermann_coefficients(
    gamma_rw: ArrayLike,
    ship_type: str | int,
    a_fw: float,
    a_lw: float,
    s_h: float,
    s_l: float,
    loa: float,
) -> FloatArray:
    """Blendermann's (1994) ``[C_X, C_Y, C_K, C_N]``.

    ``s_h`` is the height of the lateral-area centroid above the waterline, ``s_l`` its
    longitudinal position from the main section (positive forward); ``C_K`` is normalised by
    ``A_Lw H_M``, ``H_M = a_lw/loa``. ``C_N(-gamma) = -C_N(gamma)`` (MSS's is not odd).
    """
    g = _arr("gamma_rw", gamma_rw)
    flat = _native.wind_blendermann_coefficients(g.ravel(), ship_type, [a_fw, a_lw, s_h, s_l, loa])
    return _rows(g.shape, flat, 4)


def load(
    coefficients: ArrayLike,
    v_rw: ArrayLike,
    a_fw: float,
    a_lw: float,
    loa: float,
    h: float = 0.0,
    rho_a: float = AIR_DENSITY,
) -> FloatArray:
    """``tau = 1/2 rho_a v_rw^2 [C_X a_fw, C_Y a_lw, 0, C_K a_lw h, 0, C_N a_lw loa]``.

    ``coefficients`` has shape ``(..., 4)``; ``v_rw`` broadcasts against ``(...)``.
    """
    c = _arr("coefficients", coefficients)
    if c.ndim < 1 or c.shape[-1] != 4:
        raise MarineError(f"coefficients must have shape (..., 4), got {c.shape}")
    v = np.broadcast_to(_arr("v_rw", v_rw), c.shape[:-1])
    flat = _native.wind_load(c.reshape(-1, 4), v.ravel(), [a_fw, a_lw, loa, h], rho_a)
    return _rows(c.shape[:-1], flat, 6)


def isherwood_load(
    gamma_rw: ArrayLike,
    v_rw: ArrayLike,
    loa: float,
    beam: float,
    a_lw: float,
    a_fw: float,
    a_ss: float,
    perimeter: float,
    centroid: float,
    masts: float,
    rho_a: float = AIR_DENSITY,
) -> FloatArray:
    """Isherwood's wind load ``[X, Y, 0, 0, 0, N]`` per angle (shape ``gamma_rw.shape + (6,)``)."""
    c = isherwood_coefficients(gamma_rw, loa, beam, a_lw, a_fw, a_ss, perimeter, centroid, masts)
    return load(c, v_rw, a_fw, a_lw, loa, 0.0, rho_a)


def blendermann_load(
    gamma_rw: ArrayLike,
    v_rw: ArrayLike,
    ship_type: str | int,
    a_fw: float,
    a_lw: float,
    s_h: float,
    s_l: float,
    loa: float,
    rho_a: float = AIR_DENSITY,
) -> FloatArray:
    """Blendermann's wind load ``[X, Y, 0, K, 0, N]`` per angle, ``K = kappa s_h Y``."""
    c = blendermann_coefficients(gamma_rw, ship_type, a_fw, a_lw, s_h, s_l, loa)
    return load(c, v_rw, a_fw, a_lw, loa, a_lw / loa, rho_a)


class CoefficientTable:
    """A user table ``C_X, C_Y, C_K, C_N (gamma_rw)`` with linear interpolation.

    ``angles`` (rad) strictly increasing; ``mirrored=False``: they span at most one period
    (e.g. ``[-pi, pi]`` or ``[0, 2 pi)``) and the interpolation is periodic; ``mirrored=True``:
    they run from 0 to pi for a port-starboard symmetric vessel (``C_X`` even, the others odd).
    Columns missing (``None``) are zero. Validated on construction (raises
    :class:`~marine_dynamics.MarineError`).
    """

    def __init__(
        self,
        angles: ArrayLike,
        cx: ArrayLike | None = None,
        cy: ArrayLike | None = None,
        ck: ArrayLike | None = None,
        cn: ArrayLike | None = None,
        mirrored: bool = False,
    ) -> None:
        a = _arr("angles", angles).reshape(-1)
        cols = [
            np.zeros_like(a) if c is None else _arr(n, c).reshape(-1)
            for n, c in (("cx", cx), ("cy", cy), ("ck", ck), ("cn", cn))
        ]
        self.angles = a
        self.columns = cols
        self.mirrored = bool(mirrored)
        self.coefficients(np.zeros(0))  # validates

    def coefficients(self, gamma_rw: ArrayLike) -> FloatArray:
        """``[C_X, C_Y, C_K, C_N]`` at ``gamma_rw`` (shape ``gamma_rw.shape + (4,)``)."""
        g = _arr("gamma_rw", gamma_rw)
        cx, cy, ck, cn = self.columns
        flat = _native.wind_table_coefficients(
            self.angles, cx, cy, ck, cn, self.mirrored, g.ravel()
        )
        return _rows(g.shape, flat, 4)

    def load(
        self,
        gamma_rw: ArrayLike,
        v_rw: ArrayLike,
        a_fw: float,
        a_lw: float,
        loa: float,
        h: float = 0.0,
        rho_a: float = AIR_DENSITY,
    ) -> FloatArray:
        """The wind load per angle (see :func:`load`)."""
        return load(self.coefficients(gamma_rw), v_rw, a_fw, a_lw, loa, h, rho_a)


def _profile(kind: str, a: float, b: float, c: float, z: ArrayLike) -> FloatArray:
    zz = _arr("z", z)
    return np.asarray(_native.wind_profile(kind, a, b, c, zz.ravel())).reshape(zz.shape)


def power_law_profile(
    u_ref: float, z: ArrayLike, alpha: float = 0.12, z_ref: float = 10.0
) -> FloatArray:
    """``U(z) = u_ref (z/z_ref)^alpha`` (DNV-RP-C205 2.3.2)."""
    return _profile("power", u_ref, z_ref, alpha, z)


def logarithmic_profile(u_ref: float, z: ArrayLike, z0: float, z_ref: float = 10.0) -> FloatArray:
    """``U(z) = u_ref ln(z/z0) / ln(z_ref/z0)``, roughness length ``z0`` (DNV-RP-C205 2.3.2)."""
    return _profile("log", u_ref, z_ref, z0, z)


def froya_profile(u0: float, z: ArrayLike, averaging_time: float = 3600.0) -> FloatArray:
    """The Frøya (NPD / ISO 19901-1) profile ``U(z, t)`` for the 1-h mean ``u0`` at 10 m."""
    return _profile("froya", u0, 0.0, averaging_time, z)


def froya_turbulence_intensity(u0: float, z: ArrayLike) -> FloatArray:
    """``I_u(z) = 0.06 (1 + 0.043 u0) (z/10)^-0.22``."""
    return _profile("froya_intensity", u0, 0.0, 0.0, z)


def _spec(spectrum: str, u10: float, kappa: float | None, z: float | None) -> tuple[float, float]:
    if spectrum == "harris":
        if kappa is None:
            raise MarineError("kappa (surface drag coefficient) is required for 'harris'")
        return u10, kappa
    if spectrum == "froya":
        return u10, 10.0 if z is None else z
    raise MarineError(f"spectrum must be 'harris' or 'froya', got {spectrum!r}")


def gust_spectrum(
    f: ArrayLike, spectrum: str, u10: float, kappa: float | None = None, z: float | None = None
) -> FloatArray:
    """A gust spectrum ``S(f)`` (m^2/s) at the frequencies ``f`` (Hz).

    ``"harris"``: ``f S / (kappa u10^2) = 4 x / (2 + x^2)^(5/6)``, ``x = 1800 f / u10``;
    ``"froya"``: NPD / ISO 19901-1 at the height ``z`` (default 10 m), ``u10`` the 1-h mean.
    """
    a, b = _spec(spectrum, u10, kappa, z)
    ff = _arr("f", f)
    return np.asarray(_native.gust_spectrum_density(spectrum, a, b, ff.ravel())).reshape(ff.shape)


def gust_variance(
    spectrum: str, u10: float, kappa: float | None = None, z: float | None = None
) -> float:
    """The closed-form variance ``integral S df`` (m^2/s^2) of a gust spectrum."""
    a, b = _spec(spectrum, u10, kappa, z)
    return float(_native.gust_spectrum_variance(spectrum, a, b))


def gust_realisation(
    t: ArrayLike,
    spectrum: str,
    u10: float,
    kappa: float | None = None,
    z: float | None = None,
    f_min: float = 1e-4,
    f_max: float = 2.0,
    n: int = 500,
    seed: int = 0,
) -> FloatArray:
    """A seeded gust record ``u_g(t) = sum a_i cos(omega_i t + phi_i)`` (m/s) at the times ``t``.

    ``n`` harmonics over ``[f_min, f_max]`` Hz, one random frequency per equal bin,
    ``a_i = sqrt(2 S(f_i) df)``, random phases; the same seed gives the same record (the
    Rust ``Rng``).
    """
    a, b = _spec(spectrum, u10, kappa, z)
    tt = _arr("t", t)
    u, _, _, _ = _native.gust_realisation(
        spectrum, a, b, f_min, f_max, int(n), int(seed), tt.ravel()
    )
    return np.asarray(u).reshape(tt.shape)
