"""Ocean waves: spectra, directional spreading, wind <-> wave height, encounter frequency.

Rust ``marine_core::waves`` (Fossen 2021, *Handbook of Marine Craft Hydrodynamics and Motion
Control*, ch. 10; MSS ``LIBRARY/environment``). Units: frequencies ``omega`` in rad/s, spectra
one-sided in m^2 s (``integral of S d omega = m0``, the elevation variance in m^2), heights in m,
periods in s, angles in rad, speeds in m/s, ``gravity`` in m/s^2 (default 9.81, MSS's value and
the ``Environment`` default).

* :class:`WaveSpectrum`: the eight spectra of MSS ``waveSpectrum``, from the static
  constructors ``bretschneider(A, B)``, ``pierson_moskowitz(wind_speed_20)``,
  ``ittc_modal(hs, t0)``, ``ittc_mean(hs, t1)``, ``ittc_zero_crossing(hs, tz)``,
  ``jonswap_fetch(wind_speed_10, fetch)``, ``jonswap(hs, omega0, gamma=3.3)`` (DNV's
  normalisation ``1 - 0.287 ln gamma``), ``jonswap_dnv(hs, omega0)`` (DNV's gamma),
  ``torsethaugen(hs, omega0)``, ``from_mss(spectrum_type, parameters)``. ``density(omega)``
  evaluates ``S(omega)`` on an array of any shape (the loop runs in Rust); ``moment(k)``,
  ``significant_height()`` (``4 sqrt(m0)``), ``mean_period()`` (``2 pi m0/m1``),
  ``zero_crossing_period()`` (``2 pi sqrt(m0/m2)``), ``peak_frequency``, ``peak_period``.
* :func:`spreading`, :func:`directional_density`: ``cos^n`` and ``cos-2s`` spreading ``D(mu)``
  with ``integral D d mu = 1`` and ``S(omega, mu) = S(omega) D(mu - mu0)``.
* :func:`encounter_frequency`, :func:`wave_frequencies`: ``omega_e = omega - omega^2 U cos(chi)/g``
  (``chi = 0`` following seas, ``pi`` head seas) and its multi-valued inverse.
* :func:`significant_height_from_wind`, :func:`wind_speed_from_significant_height`:
  ``H_s = 0.21 V^2 / g`` (MSS ``vw2hs``, ``hs2vw``).
* :func:`dnv_peak_enhancement`: DNV-RP-C205's JONSWAP ``gamma(H_s, omega0)``.

A frequency of 0 gives ``S = 0`` (the limit); a negative or non-finite one raises
:class:`~marine_dynamics.MarineError` naming the argument and the index (``omega[3]: w must be
>= 0, got -1``).
"""

from __future__ import annotations

import numpy as np

from . import _native
from ._native import WaveSpectrum
from ._types import ArrayLike, FloatArray

__all__ = [
    "WaveSpectrum",
    "directional_density",
    "dnv_peak_enhancement",
    "encounter_frequency",
    "significant_height_from_wind",
    "spreading",
    "wave_frequencies",
    "wind_speed_from_significant_height",
]


def spreading(mu: ArrayLike, kind: str = "cos_n", exponent: float = 2.0) -> FloatArray:
    """The directional spreading function ``D(mu)`` (1/rad), ``integral D d mu = 1``.

    ``kind = "cos_n"``: ``D = Gamma(n/2 + 1) / (sqrt(pi) Gamma(n/2 + 1/2)) cos^n(mu)`` for
    ``|mu| <= pi/2``, 0 otherwise (DNV-RP-C205 3.5.8.4; MSS ``waveDirectionalSpectrum`` uses
    ``n = 2``, ``D = (2/pi) cos^2 mu``). ``kind = "cos_2s"``:
    ``D = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)) cos^(2s)(mu/2)`` for ``|mu| <= pi``
    (Longuet-Higgins et al. 1963). ``mu`` (rad, any shape) is the angle from the main
    direction; the result has its shape.
    """
    return _native.spreading_density(kind, exponent, mu)


def directional_density(
    spectrum: WaveSpectrum,
    omega: ArrayLike,
    mu: ArrayLike,
    mu0: float = 0.0,
    kind: str = "cos_n",
    exponent: float = 2.0,
) -> FloatArray:
    """The directional spectrum ``S(omega, mu) = S(omega) D(mu - mu0)`` (m^2 s / rad).

    ``omega`` (rad/s) and ``mu`` (rad) are 1-D; the result has shape
    ``(len(omega), len(mu))`` (MSS ``S_M``: frequencies x directions). ``mu0`` (rad) is the
    main direction; ``kind`` and ``exponent`` as in :func:`spreading`.
    """
    w = np.asarray(omega, dtype=np.float64).reshape(-1)
    m = np.asarray(mu, dtype=np.float64).reshape(-1)
    if not np.isfinite(mu0):
        raise _native.MarineError(f"mu0 must be finite, got {mu0}")
    s = spectrum.density(w)
    d = spreading(m - mu0, kind, exponent)
    return np.outer(s, d)


def encounter_frequency(
    omega: ArrayLike, speed: float, chi: float, gravity: float = 9.81
) -> FloatArray:
    """The encounter frequency ``omega_e = omega - omega^2 U cos(chi) / g`` (rad/s).

    ``omega >= 0`` (rad/s, any shape), ``speed`` U (m/s), ``chi`` (rad) the angle between the
    heading and the direction the waves travel: 0 following seas, pi head seas (MSS
    ``encounter``). Signed as in MSS: in following seas it is zero at ``omega = g/(U cos chi)``
    and negative beyond (the vessel overtakes the waves); the frequency seen on board is
    ``|omega_e|``, and :func:`wave_frequencies` inverts it.
    """
    return _native.encounter_frequency(omega, speed, chi, gravity)


def wave_frequencies(omega_e: float, speed: float, chi: float, gravity: float = 9.81) -> FloatArray:
    """Every wave frequency ``omega > 0`` (rad/s, ascending, 1 to 3 of them) seen at ``|omega_e|``.

    The roots of ``omega - a omega^2 = +-omega_e``, ``a = U cos(chi)/g``: one in head and beam
    seas; in following seas three while ``omega_e < 1/(4a)`` (the last one overtaken), else one.
    """
    return _native.wave_frequencies(omega_e, speed, chi, gravity)


def significant_height_from_wind(wind_speed: ArrayLike, gravity: float = 9.81) -> FloatArray:
    """``H_s = 0.21 V^2 / g`` (m) of a fully developed sea, wind speed ``V >= 0`` (m/s).

    MSS ``vw2hs``; ``wind_speed`` of any shape.
    """
    return _native.significant_height_from_wind(wind_speed, gravity)


def wind_speed_from_significant_height(hs: ArrayLike, gravity: float = 9.81) -> FloatArray:
    """``V = sqrt(g H_s / 0.21)`` (m/s), the inverse of :func:`significant_height_from_wind`.

    MSS ``hs2vw``; ``hs`` (m) of any shape.
    """
    return _native.wind_speed_from_significant_height(hs, gravity)


def dnv_peak_enhancement(hs: float, omega0: float) -> float:
    """DNV-RP-C205's JONSWAP peak enhancement, ``kappa = 2 pi / (omega0 sqrt(H_s))`` (s/sqrt(m)).

    ``gamma = 5`` for ``kappa <= 3.6``, ``exp(5.75 - 1.15 kappa)`` up to 5, then 1.
    """
    return _native.dnv_peak_enhancement(hs, omega0)


# --- Sea-state realisations and the linear wave-response model (issue 15 item 2) -------------
#
# Rust ``marine_core::waves::{sea, response}``. A :class:`Sea` is a seeded sum of Airy harmonics
# drawn from a spectrum given MSS style (``spectrum_type`` 1-8 and ``parameters`` as MSS
# ``waveSpectrum``); :class:`WaveResponse` is Fossen's ``h(s) = K s / (s^2 + 2 lambda w0 s +
# w0^2)``; :func:`wave_frequency_motion` drives one per DOF to give ``eta_WF``.

from typing import NamedTuple  # noqa: E402

from ._native import WaveResponse  # noqa: E402

__all__ += ["Sea", "SeaKinematics", "WaveResponse", "wave_frequency_motion"]


class SeaKinematics(NamedTuple):
    """Wave kinematics at one point for ``n`` times (NED, ``z`` down, SI units)."""

    elevation: FloatArray
    """Free-surface elevation (m, positive up), shape ``(n,)``."""
    velocity: FloatArray
    """Particle velocity (m/s), shape ``(n, 3)``."""
    acceleration: FloatArray
    """Particle local acceleration (m/s^2), shape ``(n, 3)``."""
    dynamic_pressure: FloatArray
    """Dynamic pressure per unit density (m^2/s^2), shape ``(n,)``."""


class Sea:
    """A seeded, reproducible long- or short-crested sea: a sum of linear (Airy) harmonics.

    ``zeta(t, x, y) = sum a_i cos(k_i (x cos b_i + y sin b_i) - w_i t + phi_i)``,
    ``a_i = sqrt(2 S(w_i) dw)``: ``frequencies`` equal bands over ``omega_range`` (default: where
    ``S >= 1e-3 max S``), each frequency uniform inside its band so the record never repeats
    (Fossen 2021, 10.2.1), phases uniform in ``[0, 2 pi)``, all from ``seed``.

    * ``spectrum_type``, ``parameters``: as MSS ``waveSpectrum`` (e.g. ``7, [hs, w0, gamma]``
      for JONSWAP); see :meth:`WaveSpectrum.from_mss`.
    * ``direction`` (rad, from North): the main direction the waves travel *towards*.
    * ``spreading``: ``None`` (long-crested), ``"cos_n"`` or ``"cos_2s"`` with ``exponent``.
      ``directions=None`` draws one direction per harmonic from ``D`` (single summation: ergodic,
      no phase locking, Jefferys 1987); an integer ``m`` uses MSS ``Wave_init``'s grid of ``m``
      directions per frequency band (``frequencies * m`` harmonics).
    * ``depth`` (m, ``inf`` deep water), ``gravity`` (m/s^2).

    Same seed, same sea, bit for bit; bad input raises :class:`~marine_dynamics.MarineError`
    naming the argument.
    """

    def __init__(
        self,
        spectrum_type: int,
        parameters: ArrayLike,
        direction: float = 0.0,
        frequencies: int = 100,
        spreading: str | None = None,
        exponent: float = 2.0,
        directions: int | None = None,
        omega_range: tuple[float, float] | None = None,
        depth: float = float("inf"),
        seed: int = 0,
        gravity: float = 9.81,
    ) -> None:
        self._sea = _native.Sea(
            spectrum_type,
            parameters,
            direction,
            frequencies,
            spreading,
            exponent,
            directions,
            omega_range,
            depth,
            seed,
            gravity,
        )
        # The arguments, to pickle: the same seed rebuilds the same sea bit for bit.
        self._args = (
            spectrum_type,
            np.array(parameters, dtype=np.float64),
            direction,
            frequencies,
            spreading,
            exponent,
            directions,
            omega_range,
            depth,
            seed,
            gravity,
        )

    def __reduce__(self) -> tuple[Any, ...]:
        return (Sea, self._args)

    def elevation(self, t: ArrayLike, x: float = 0.0, y: float = 0.0) -> FloatArray:
        """The elevation ``zeta(t, x, y)`` (m, positive up) at the times ``t`` (s, any shape)."""
        return self._sea.elevation(t, x, y)

    def kinematics(self, t: ArrayLike, point: ArrayLike) -> SeaKinematics:
        """The kinematics at ``point = [x, y, z]`` (m, NED, ``z`` down) for the 1-D times ``t`` (s).

        Above the mean surface (``z < 0``) the values of ``z = 0``, below the bed those of the bed.
        """
        return SeaKinematics(*self._sea.kinematics(t, point))

    @property
    def components(self) -> FloatArray:
        """The harmonics, shape ``(n, 5)``: amplitude (m), omega (rad/s), k (rad/m), direction
        (rad), phase (rad)."""
        return self._sea.components

    @property
    def omega_range(self) -> tuple[float, float]:
        """The frequency range (rad/s) the harmonics were drawn from."""
        return self._sea.omega_range

    def variance(self) -> float:
        """The realisation's elevation variance ``sum a_i^2 / 2`` (m^2)."""
        return self._sea.variance()

    def significant_height(self) -> float:
        """``4 sqrt(variance)`` (m)."""
        return self._sea.significant_height()

    def __len__(self) -> int:
        return len(self._sea)

    def __repr__(self) -> str:
        return repr(self._sea)


def wave_frequency_motion(
    responses: WaveResponse | list[WaveResponse],
    gains: ArrayLike,
    dt: float,
    n: int,
    seed: int = 0,
    stationary: bool = True,
) -> FloatArray:
    """The wave-frequency motion ``eta_WF`` (Fossen 2021, ch. 10: ``eta = eta_LF + eta_WF``).

    One :class:`WaveResponse` for every DOF (or a list of six), each driven by its own white
    noise, scaled by ``gains`` (6,) (m/m for x, y, z; rad/m for roll, pitch, yaw; 0 switches a
    DOF off). Returns shape ``(n + 1, 6)`` sampled every ``dt`` (s), row 0 the start (drawn
    from the stationary distribution, or rest if ``stationary=False``). Add it to the pose of a
    low-frequency simulation sampled at the same times.
    """
    return _native.wave_frequency_motion(responses, gains, dt, n, seed, stationary)


# ==== Wave loads (issue 15 item 3): Morison and Froude-Krylov ===================================
# Rust ``marine_core::waves::loads``. A sea is given as regular components, an array of shape
# (4,) or (n, 4) with rows ``[amplitude (m), omega (rad/s), direction (rad, towards, from North),
# phase (rad)]`` (linear superposition). Loads are ``[X, Y, Z, K, M, N]`` (N, N m) in {b} about
# CO, the external force ``w`` of ``Model.derivative(x, u, t, w=...)``.

from typing import Any  # noqa: E402

from .damping import MorisonMember as _MorisonMember  # noqa: E402

__all__ += [
    "BoxHull",
    "CylinderHull",
    "SubmergedVolume",
    "WaveMember",
]


class WaveMember:
    """A slender member loaded by waves (Morison et al. 1950; Faltinsen 1990 ch. 7; DNV-RP-C205 6).

    Per unit length, normal to the axis: ``f = rho C_M A du_n/dt + 1/2 rho C_D D |u_n - v_n|
    (u_n - v_n)``, ``A = pi D^2/4``, ``C_M = 1 + C_A``, with the water velocity ``u`` (waves plus
    current) and the member's own velocity ``v = R (v_o + omega x r)``, integrated by
    Gauss-Legendre quadrature over the part below the mean surface ``z = 0``. The added-mass term
    ``-rho C_A A dv_n/dt`` is not in the load: it is :meth:`added_mass`, to add to the craft's
    ``M_A`` unless ``M_A`` already contains the member.

    Parameters
    ----------
    member : MorisonMember
        The member of the Morison damping (geometry and ``C_D``; the default ``C_D`` is the
        cylinder's ``C_D(Re)``).
    added_mass_coefficient : float
        ``C_A >= 0`` (1 for a circular cylinder in potential flow).
    order, segments : int
        Gauss-Legendre points per segment (1 to 8) and segments (1 to 64) along the wetted part.
    """

    def __init__(
        self,
        member: _MorisonMember,
        added_mass_coefficient: float = 1.0,
        order: int = 8,
        segments: int = 1,
    ) -> None:
        if not isinstance(member, _MorisonMember):
            raise _native.MarineError(
                f"member must be a MorisonMember, got {type(member).__name__}"
            )
        self._member = member
        self._ca = added_mass_coefficient
        self._order = order
        self._segments = segments
        # Validate once (raises MarineError naming the argument).
        self.added_mass(np.zeros(6))

    def __reduce__(self) -> tuple[Any, ...]:
        return (WaveMember, (self._member, self._ca, self._order, self._segments))

    @property
    def member(self) -> _MorisonMember:
        """The member."""
        return self._member

    def load(
        self,
        t: ArrayLike,
        eta: ArrayLike,
        nu: ArrayLike,
        waves: ArrayLike,
        *,
        depth: float = np.inf,
        excess: bool = False,
        water_density: float | None = None,
        gravity: float | None = None,
        kinematic_viscosity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
    ) -> FloatArray:
        """The load ``[F; M]`` (N, N m) in {b} about CO.

        Parameters
        ----------
        t : float or array_like, shape (n,)
            Time(s) (s).
        eta, nu : array_like, shape (6,) or (n, 6)
            Pose ``[x, y, z, phi, theta, psi]`` (m, rad) and velocity over ground
            ``[u, v, w, p, q, r]`` (m/s, rad/s), held or one row per time.
        waves : array_like, shape (4,) or (m, 4)
            Regular components ``[amplitude, omega, direction, phase]``.
        depth : float
            Water depth (m), ``inf`` for deep water.
        excess : bool
            ``True``: the load minus its still-water value (waves removed, current kept), for a
            craft whose damping already contains this member.
        water_density, gravity, kinematic_viscosity : float, optional
            Default: the ``Environment`` defaults.
        current_speed, current_direction : float
            A current (m/s, rad towards) in the water velocity.

        Returns
        -------
        ndarray, shape (6,) for a scalar ``t``, else (n, 6)
        """
        position, axis, diameter, length, cd = self._member._args()
        return _native.wave_loads_morison(
            position, axis, diameter, length, cd, self._ca, self._order, self._segments,
            t, eta, nu, waves, depth, excess, water_density, gravity, kinematic_viscosity,
            current_speed, current_direction,
        )  # fmt: skip

    def added_mass(self, eta: ArrayLike, water_density: float | None = None) -> FloatArray:
        """The added mass (kg, kg m, kg m^2), shape (6, 6), of the wetted part at ``eta``.

        ``M_A = integral of rho C_A A B^T (I - e e^T) B ds``, ``B = [I, -S(r)]``.
        """
        position, axis, diameter, length, _ = self._member._args()
        return _native.wave_loads_morison_added_mass(
            position, axis, diameter, length, self._ca, self._order, self._segments, eta,
            water_density,
        )  # fmt: skip


class _FroudeKrylovBody:
    _kind = ""

    def __init__(
        self,
        centre: ArrayLike,
        dimensions: list[float],
        order: int = 4,
        segments: int = 1,
        angles: int = 16,
    ) -> None:
        _native.wave_loads_body_check(self._kind, centre, dimensions, order, segments, angles)
        self._centre = np.array(centre, dtype=np.float64)
        self._dims = np.array(dimensions, dtype=np.float64)
        self._q = (order, segments, angles)

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild_body, (type(self), self._centre, self._dims, self._q))

    def load(
        self,
        t: ArrayLike,
        eta: ArrayLike,
        waves: ArrayLike,
        *,
        depth: float = np.inf,
        water_density: float | None = None,
        gravity: float | None = None,
    ) -> FloatArray:
        """The Froude-Krylov load ``[F; M]`` (N, N m) in {b} about CO.

        ``t`` (s) a scalar or shape (n,); ``eta`` shape (6,) or (n, 6); ``waves`` shape (4,) or
        (m, 4); ``depth`` (m, ``inf`` deep). Returns shape (6,) or (n, 6).
        """
        return _native.wave_loads_froude_krylov(
            self._kind, self._centre, self._dims, *self._q, t, eta, waves, depth,
            water_density, gravity,
        )  # fmt: skip


def _rebuild_body(
    cls: type[_FroudeKrylovBody],
    centre: FloatArray,
    dims: FloatArray,
    q: tuple[int, int, int],
) -> _FroudeKrylovBody:
    obj = object.__new__(cls)
    _FroudeKrylovBody.__init__(obj, centre, list(dims), *q)
    return obj


class SubmergedVolume(_FroudeKrylovBody):
    """A submerged body: ``F = rho (1 + C_A) V du/dt(c)``, ``M = c x F``.

    With ``C_A = 0`` the Froude-Krylov force, exact for a sphere (the mean of a harmonic
    function over a ball), the long-wave limit otherwise; ``C_A > 0`` adds the long-wave
    diffraction force (1/2 for a sphere). ``centroid`` (m, {b}), ``volume`` (m^3).
    """

    _kind = "volume"

    def __init__(
        self, centroid: ArrayLike, volume: float, added_mass_coefficient: float = 0.0
    ) -> None:
        super().__init__(centroid, [volume, added_mass_coefficient])


class BoxHull(_FroudeKrylovBody):
    """A box barge: Froude-Krylov pressure ``-integral p_d n dS`` on its sides and bottom.

    The wetted box ``x_c +- L/2``, ``y_c +- B/2``, ``z_wl .. z_wl + d`` in {b} around the
    water-line centre ``waterline_centre = [x_c, y_c, z_wl]``; ``order`` x ``segments``
    Gauss-Legendre points per direction on each face. The mean wetted surface moves with the
    body (no re-cutting at the instantaneous water line).
    """

    _kind = "box"

    def __init__(
        self,
        waterline_centre: ArrayLike,
        length: float,
        beam: float,
        draft: float,
        order: int = 4,
        segments: int = 1,
    ) -> None:
        super().__init__(waterline_centre, [length, beam, draft], order, segments)


class CylinderHull(_FroudeKrylovBody):
    """A vertical circular cylinder (column, spar): Froude-Krylov pressure on side and bottom.

    Radius ``R``, draft ``d`` below ``waterline_centre`` (m, {b}); ``angles`` trapezoidal points
    around, ``order`` x ``segments`` Gauss-Legendre points down the side and across the bottom.
    """

    _kind = "cylinder"

    def __init__(
        self,
        waterline_centre: ArrayLike,
        radius: float,
        draft: float,
        angles: int = 16,
        order: int = 4,
        segments: int = 1,
    ) -> None:
        super().__init__(waterline_centre, [radius, draft], order, segments, angles)


# ==== end of wave loads =========================================================================
