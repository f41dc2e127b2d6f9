"""Environmental loads on a simulated model: the ``w`` of
``M nu_dot + C(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau + w`` (Fossen 2021, ch. 10).

A :class:`Load` is evaluated in Rust at every derivative of a
:class:`~marine_dynamics.Simulator` built with ``load=``, from the model's own time, pose and
velocity, so the model becomes time-varying without a Python callback. Loads add with ``+``.
The current is not a load: it acts through the relative velocity ``nu_r = nu - nu_c`` as the
model's own current.

Only models with a 6-DOF state ``[eta; nu; ...]`` take a load (every 6-DOF vehicle model and
:class:`~marine_dynamics.Craft`); a 3-DOF ship model is refused with :class:`MarineError`.

Example
-------
>>> import numpy as np
>>> from marine_dynamics import Simulator, models
>>> from marine_dynamics.environmental import earth_fixed_load
>>> push = earth_fixed_load([0.0, 40.0, 0.0])           # 40 N towards East, fixed in NED
>>> sim = Simulator(models.remus100(), 0.05, load=push)
>>> x0 = np.zeros(12); x0[6] = 1.5
>>> traj = sim.simulate(x0, np.tile([0.0, 0.0, 100.0], (200, 1)))
>>> bool(traj.x[-1, 1] > 0.1)                          # drifted East
True
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from . import _native
from ._types import ArrayLike

__all__ = ["AIR_DENSITY", "Load", "earth_fixed_load", "morison_load", "wind_load"]

AIR_DENSITY: float = _native.AIR_DENSITY
"""Air density at 15 degC, ISO 2533 standard atmosphere (kg/m^3)."""

Load = _native.Load
"""A sum of environmental loads (N, N m in the body frame about the CO); ``a + b`` adds."""


def earth_fixed_load(force: ArrayLike, moment: ArrayLike | None = None) -> Load:
    """A force (N) and a moment (N m) fixed in the NED frame, acting at the CO.

    In the body frame ``w = [R^T force; R^T moment]``: a steady wind or mean drift force that
    keeps its direction in the Earth frame while the craft turns.

    Parameters
    ----------
    force : array_like, shape (3,)
        ``[F_N, F_E, F_D]`` (N).
    moment : array_like, shape (3,), optional
        ``[M_N, M_E, M_D]`` (N m); zero if omitted.
    """
    return _native.Load.earth_fixed(force, moment)


def morison_load(
    sea: Any,
    members: Sequence[Any],
    excess: bool = False,
    water_density: float | None = None,
    kinematic_viscosity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
) -> Load:
    """The Morison wave loads of a craft's slender members in a sea, evaluated in Rust.

    Per member (a :class:`marine_dynamics.waves.WaveMember`): inertia ``rho C_M A du_n/dt`` and
    drag on the velocity relative to waves and current, on its wetted part (below ``z = 0``),
    summed into ``w = [F; r x F]`` in the body frame about the CO at the simulated time, pose
    and velocity. The member's added mass ``C_A`` belongs in the craft's ``M_A``, not here.

    Parameters
    ----------
    sea : marine_dynamics.waves.Sea
        The seeded sea state (its depth is used).
    members : sequence of marine_dynamics.waves.WaveMember
        The members, in the body frame.
    excess : bool
        ``True``: remove the still-water part (the craft's damping already has the members).
    water_density, kinematic_viscosity : float, optional
        Default: the ``Environment`` defaults (1025 kg/m^3, 1.1883e-6 m^2/s).
    current_speed, current_direction : float
        A current (m/s, rad towards) in the water velocity of the drag.
    """
    members = list(members)
    rows = []
    for m in members:
        position, axis, diameter, length, cd = m._member._args()
        rows.append((position, axis, diameter, length, cd, m._ca, m._order, m._segments))
    recipe = (
        morison_load,
        (
            sea,
            members,
            excess,
            water_density,
            kinematic_viscosity,
            current_speed,
            current_direction,
        ),
    )
    return _native.Load.morison(
        sea._sea,
        rows,
        excess,
        water_density,
        kinematic_viscosity,
        current_speed,
        current_direction,
        recipe,
    )


def wind_load(
    model: str,
    parameters: Sequence[float],
    speed: float,
    direction: float,
    ship_type: str | int | None = None,
    gust: tuple[str, float, float] | None = None,
    gust_range: tuple[float, float] = (0.001, 0.5),
    harmonics: int = 100,
    seed: int = 0,
    air_density: float = AIR_DENSITY,
) -> Load:
    """The wind load on a surface craft, evaluated in Rust from its heading and velocity.

    A mean wind of ``speed`` (m/s) blowing *towards* ``direction`` (rad, from North; see
    :mod:`marine_dynamics.wind`), plus an optional gust along it, gives the relative wind at
    the craft's heading ``psi`` and velocity over ground, and ``w = 1/2 rho_a V_rw^2 [C_X A_Fw,
    C_Y A_Lw, 0, C_K A_Lw H, 0, C_N A_Lw L_oa]``.

    Parameters
    ----------
    model : {'blendermann', 'isherwood'}
        The coefficients: Blendermann (1994), ``parameters = [A_Fw, A_Lw, s_H, s_L, L_oa]`` with
        ``ship_type`` (a name or MSS ``vessel_no``), or Isherwood (1972),
        ``parameters = [L_oa, B, A_Lw, A_Fw, A_SS, S, C, M]`` (MSS ``isherwood72``'s order).
    speed, direction : float
        Mean wind speed (m/s) and the direction it blows towards (rad).
    gust : (kind, a, b), optional
        A gust realisation as :func:`marine_dynamics.wind` ``gust_realisation``
        (``("froya", U10, z)`` or ``("harris", U10, kappa)``), ``harmonics`` harmonics over
        ``gust_range`` (Hz), seeded by ``seed``.
    air_density : float
        kg/m^3 (default ISO 2533's 1.225).
    """
    recipe = (
        wind_load,
        (
            model,
            list(parameters),
            speed,
            direction,
            ship_type,
            gust,
            tuple(gust_range),
            harmonics,
            seed,
            air_density,
        ),
    )
    return _native.Load.wind(
        model,
        [float(p) for p in parameters],
        speed,
        direction,
        ship_type,
        gust,
        (float(gust_range[0]), float(gust_range[1])),
        harmonics,
        seed,
        air_density,
        recipe,
    )
