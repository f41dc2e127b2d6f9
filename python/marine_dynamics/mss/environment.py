"""MSS ``LIBRARY/environment``: ``waveSpectrum``, ``torsetSpectrum``, ``waveDirectionalSpectrum``,
``hs2vw``, ``vw2hs``, ``encounter`` (over :mod:`marine_dynamics.waves`).

MSS's argument order and units (rad/s, m, s, m/s, rad) and ``g = 9.81`` m/s^2; vectors come back
as 1-D arrays of the input's length (MSS: columns). Every name is re-exported by
:mod:`marine_dynamics.mss`.

Differences from MSS (each in the CHANGELOG):

* A negative frequency raises :class:`~marine_dynamics.MarineError` (MSS returns ``-S(|w|)``,
  a negative density); a frequency of 0 anywhere gives 0 (MSS replaces only ``W(1) = 0`` by
  1e-4 rad/s, where its spectra are 0 in floating point too).
* ``H_s < 0`` raises (MSS: Torsethaugen returns zeros, the others ``S`` of ``|H_s|``);
  ``H_s = 0`` returns zeros as in MSS.
* Torsethaugen outside its validity range raises (MSS prints a message and returns zeros);
  its sigma is chosen per frequency, so ``W`` need not be ascending (MSS assumes it is).
* ``PlotFlag = 1`` raises (no plotting here).
* ``waveDirectionalSpectrum`` draws its random frequencies and directions from numpy
  (``rng``: a seed or ``numpy.random.Generator``; MSS uses MATLAB's ``rand``, so the values
  differ, the distribution is the same), prints nothing, and raises for a spectrum name other
  than ``'Modified PM'``, ``'JONSWAP'``, ``'Torsethaugen'`` (MSS treats any other name as
  Torsethaugen). Like MSS it renormalises ``M = (2/pi) cos^2 mu`` by the trapezoidal integral
  over its random directions; :func:`marine_dynamics.waves.spreading` is exactly normalised.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from .. import waves as _waves
from .._native import MarineError
from .._types import ArrayLike, FloatArray
from ._common import _real_array, _wrap_call_forms

__all__ = [
    "encounter",
    "hs2vw",
    "torsetSpectrum",
    "vw2hs",
    "waveDirectionalSpectrum",
    "waveSpectrum",
]

_G_MSS = 9.81  # m/s^2, hard-coded in every MSS environment function
_HS_TYPES = (3, 4, 5, 7, 8)  # spectrum types whose first parameter is H_s


def _frequencies(W: ArrayLike) -> FloatArray:
    w = _real_array("W", W).reshape(-1).copy()
    if w.size and w[0] == 0.0:
        w[0] = 1e-4  # as MSS
    return w


def _spectrum_type(spectrumType: Any) -> int:
    try:
        t = float(spectrumType)
    except (TypeError, ValueError):
        t = float("nan")
    if t not in (1, 2, 3, 4, 5, 6, 7, 8):
        raise MarineError(f"spectrumType must be one of 1, 2, ..., 8, got {spectrumType!r}")
    return int(t)


def waveSpectrum(
    spectrumType: int, Parameter: ArrayLike, W: ArrayLike, PlotFlag: int = 0
) -> FloatArray:
    """``S = waveSpectrum(spectrumType, Parameter, W, PlotFlag)``: a spectrum (m^2 s) at ``W``.

    ``W`` in rad/s.

    Types and parameters as MSS: 1 Bretschneider ``[A, B]``; 2 Pierson-Moskowitz ``[Vwind20]``;
    3-5 ITTC-modified PM ``[Hs, T0]``, ``[Hs, T1]``, ``[Hs, Tz]``; 6 JONSWAP ``[Vwind10, fetch]``;
    7 JONSWAP ``[Hs, w0, gamma]`` (gamma 0 or outside [1, 7]: DNV's gamma, with a warning unless
    0, as MSS); 8 Torsethaugen ``[Hs, w0]``. See :class:`marine_dynamics.waves.WaveSpectrum`.
    """
    if PlotFlag not in (0, False):
        raise MarineError("PlotFlag must be 0: plotting is not supported")
    t = _spectrum_type(spectrumType)
    p = _real_array("Parameter", Parameter).reshape(-1)
    w = _frequencies(W)
    if t in _HS_TYPES and p.size and p[0] == 0.0:
        return np.zeros_like(w)
    if t == 7 and p.size == 3 and p[2] != 0 and not (1.0 <= p[2] <= 7.0):
        warnings.warn(
            f"gamma = {p[2]} is outside the validity range [1, 7]: using the DNV formula",
            UserWarning,
            stacklevel=2,
        )
    return _waves.WaveSpectrum.from_mss(t, p, _G_MSS).density(w)


def torsetSpectrum(Hs: float, wo: float, W: ArrayLike) -> FloatArray:
    """``S = torsetSpectrum(Hs, wo, W)``: Torsethaugen's two-peaked spectrum (m^2 s) at ``W``.

    ``W`` in rad/s.

    ``Hs`` (m), ``wo`` the peak frequency (rad/s). ``Hs = 0`` gives zeros (as MSS).
    """
    return waveSpectrum(8, [Hs, wo], W)


def _directional_at(
    spectrumType: str,
    Parameters: FloatArray,
    omega: FloatArray,
    mu: FloatArray | None,
    deltaOmega: float,
    deltaDirections: float,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray | float]:
    """``S_M, Amp, S, M`` of MSS ``waveDirectionalSpectrum`` at given frequencies and directions."""
    hs, w0 = float(Parameters[0]), float(Parameters[1])
    if spectrumType == "Modified PM":
        tz = 0.710 * 2.0 * np.pi / w0  # Fossen (2021), eq. 10.61
        s = waveSpectrum(5, [hs, tz], omega)
    elif spectrumType == "JONSWAP":
        if Parameters.size != 3:
            raise MarineError("Parameters must be [Hs, w0, gamma] for 'JONSWAP'")
        if w0 * np.sqrt(hs) < 0 or w0 * np.sqrt(hs) > 1.75:
            raise MarineError("It is recommended to use 1.25 < w0 * sqrt(Hs) < 1.75 for 'JONSWAP'")
        s = waveSpectrum(7, Parameters, omega)
    elif spectrumType == "Torsethaugen":
        s = waveSpectrum(8, [hs, w0], omega)
    else:
        raise MarineError(
            f"spectrumType must be 'Modified PM', 'JONSWAP' or 'Torsethaugen', got {spectrumType!r}"
        )
    if mu is None:
        m: FloatArray | float = 1.0
        s_m = s.reshape(-1, 1)
    else:
        d = _waves.spreading(mu, "cos_n", 2.0)
        m = d / float(np.sum(np.diff(mu) * (d[1:] + d[:-1])) / 2.0)  # MSS: trapz(mu, m)
        s_m = np.outer(s, m)
    amp = np.sqrt(2.0 * s_m * deltaOmega * deltaDirections)
    return s_m, amp, s, m


def waveDirectionalSpectrum(
    spectrumType: str,
    Parameters: ArrayLike,
    numFreqIntervals: int,
    omegaMax: float,
    spreadingFlag: bool = False,
    numDirections: int = 16,
    *,
    rng: Any = None,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray | float, FloatArray | float]:
    """``[S_M, Omega, Amp, S, M, mu] = waveDirectionalSpectrum(...)``: a directional wave spectrum.

    ``spectrumType`` ``'Modified PM'`` (``[Hs, w0]``, ITTC with ``Tz = 0.710 * 2 pi / w0``),
    ``'JONSWAP'`` (``[Hs, w0, gamma]``) or ``'Torsethaugen'`` (``[Hs, w0]``).
    ``numFreqIntervals`` random frequencies ``Omega``, one in each interval of width
    ``omegaMax / numFreqIntervals``; with ``spreadingFlag`` ``numDirections`` random directions
    ``mu`` in ``[-pi/2, pi/2]``, one per interval of ``pi / (numDirections - 1)``, and
    ``M = (2/pi) cos^2 mu`` renormalised by ``trapz(mu, M)``. Returns ``S_M = S M^T``
    (frequencies x directions; one column without spreading), ``Omega``, the amplitudes
    ``Amp = sqrt(2 S_M dOmega dmu)``, ``S``, ``M`` and ``mu`` (``M = 1``, ``mu = 0`` without
    spreading). ``rng`` seeds numpy's generator (MSS: MATLAB's ``rand``).
    """
    p = _real_array("Parameters", Parameters).reshape(-1)
    if p.size not in (2, 3):
        raise MarineError(f"Parameters must be [Hs, w0] or [Hs, w0, gamma], got {p.size} values")
    n = int(numFreqIntervals)
    if n != numFreqIntervals or n < 1:
        raise MarineError(f"numFreqIntervals must be a positive integer, got {numFreqIntervals}")
    if not (np.isfinite(omegaMax) and omegaMax > 0):
        raise MarineError(f"omegaMax must be > 0, got {omegaMax}")
    gen = np.random.default_rng(rng)
    d_omega = omegaMax / n
    omega = (np.arange(n) + 0.5) * d_omega + (gen.random(n) - 0.5) * d_omega
    if spreadingFlag:
        nd = int(numDirections)
        if nd != numDirections or nd < 2:
            raise MarineError(f"numDirections must be an integer >= 2, got {numDirections}")
        d_mu = np.pi / (nd - 1)
        mu_arr = -np.pi / 2 + np.arange(nd) * d_mu + (gen.random(nd) - 0.5) * d_mu
        mu_arr = np.clip(mu_arr, -np.pi / 2, np.pi / 2)
        s_m, amp, s, m = _directional_at(spectrumType, p, omega, mu_arr, d_omega, d_mu)
        return s_m, omega, amp, s, m, mu_arr
    s_m, amp, s, m = _directional_at(spectrumType, p, omega, None, d_omega, 1.0)
    return s_m, omega, amp, s, m, 0.0


def hs2vw(Hs: ArrayLike) -> Any:
    """``Vw = hs2vw(Hs)``: the wind speed (m/s) of a fully developed sea, ``sqrt(g Hs / 0.21)``."""
    return _waves.wind_speed_from_significant_height(Hs, _G_MSS)[()]


def vw2hs(Vw: ArrayLike) -> Any:
    """``Hs = vw2hs(Vw)``: the significant wave height (m), ``0.21 Vw^2 / g`` (elementwise)."""
    return _waves.significant_height_from_wind(Vw, _G_MSS)[()]


def encounter(chi: float, U: float, Omega: ArrayLike) -> Any:
    """``Omega_e = encounter(chi, U, Omega)``: ``Omega - Omega^2 U cos(chi) / g`` (rad/s).

    ``chi`` (rad) 0 following seas, pi head seas; ``U`` (m/s); the result has ``Omega``'s shape
    and is negative for waves the vessel overtakes (as MSS).
    """
    return _waves.encounter_frequency(Omega, U, chi, _G_MSS)[()]


_wrap_call_forms(globals(), __all__)


# --- issue 15 item 4: wind loads (over marine_dynamics.wind) -------------------------------
# Differences from MSS (each in the CHANGELOG):
# * isherwood72: for gamma_r in (pi, 2 pi) MSS gives tau_Y, tau_N the sign of the raw angle (a
#   wind from starboard gets the loads of a wind from port); here the sign of the angle wrapped
#   to (-pi, pi]. CX, CY, CN are returned as MSS does (CY, CN the one-sided table values).
# * blendermann94: C_N is odd in gamma_r (MSS's is not for gamma_r < 0).
# * Both take an optional rho_a (default MSS's hard-coded 1.224 kg/m^3).


def _mss_out(tau: FloatArray, cols: list[FloatArray], scalar: bool) -> tuple[Any, ...]:
    if scalar:
        return (tau[0], *(float(c[0]) for c in cols))
    return (tau.T, *cols)


def isherwood72(
    gamma_r: ArrayLike,
    V_r: float,
    Loa: float,
    B: float,
    ALw: float,
    AFw: float,
    A_SS: float,
    S: float,
    C: float,
    M: float,
    rho_a: float = 1.224,
) -> tuple[Any, ...]:
    """``[tau_w, CX, CY, CN] = isherwood72(gamma_r, V_r, Loa, B, ALw, AFw, A_SS, S, C, M)``.

    Isherwood's (1972) wind load ``tau_w = [X, Y, N]`` (N, N m) for a merchant ship; shape
    ``(3,)`` for a scalar ``gamma_r`` (rad), ``(3, n)`` for ``n`` angles. ``V_r`` (m/s) relative
    wind speed. ``CY, CN`` are the one-sided (unsigned) values as in MSS; ``rho_a`` defaults to
    MSS's 1.224 kg/m^3.
    """
    from .. import wind as _wind

    g = _real_array("gamma_r", gamma_r)
    scalar = g.ndim == 0
    g = g.reshape(-1)
    c = _wind.isherwood_coefficients(g, Loa, B, ALw, AFw, A_SS, S, C, M)
    t = _wind.load(c, V_r, AFw, ALw, Loa, 0.0, rho_a)[:, [0, 1, 5]]
    wrapped = -(np.remainder(-g + np.pi, 2 * np.pi) - np.pi)  # (-pi, pi]
    sign = np.where(wrapped < 0, -1.0, 1.0)
    return _mss_out(t, [c[:, 0], sign * c[:, 1], sign * c[:, 3]], scalar)


def blendermann94(
    gamma_r: ArrayLike,
    V_r: float,
    AFw: float,
    ALw: float,
    sH: float,
    sL: float,
    Loa: float,
    vessel_no: int,
    rho_a: float = 1.224,
) -> tuple[Any, ...]:
    """``[tau_w, CX, CY, CK, CN] = blendermann94(gamma_r, V_r, AFw, ALw, sH, sL, Loa, vessel_no)``.

    Blendermann's (1994) wind load ``tau_w = [X, Y, N]`` (as MSS, no roll moment; use
    :func:`marine_dynamics.wind.blendermann_load` for ``K``). ``sH`` is the *height* of the
    lateral-area centroid above the waterline and ``sL`` its longitudinal position from the main
    section (MSS's help text swaps the two descriptions; its formulas use them as here).
    ``vessel_no`` 1-17 (MSS's list). ``C_N`` is odd in ``gamma_r``.
    """
    from .. import wind as _wind

    g = _real_array("gamma_r", gamma_r)
    scalar = g.ndim == 0
    g = g.reshape(-1)
    c = _wind.blendermann_coefficients(g, int(vessel_no), AFw, ALw, sH, sL, Loa)
    t = _wind.load(c, V_r, AFw, ALw, Loa, 0.0, rho_a)[:, [0, 1, 5]]
    return _mss_out(t, [c[:, 0], c[:, 1], c[:, 2], c[:, 3]], scalar)


__all__ += ["blendermann94", "isherwood72"]
_wrap_call_forms(globals(), ["blendermann94", "isherwood72"])
