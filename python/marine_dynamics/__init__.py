"""marine-dynamics: Fossen's 6-DOF equations of motion for marine craft.

The package follows the conventions of Fossen (2021) in SNAME notation: ``{n}`` is
North-East-Down, ``{b}`` is body-fixed (x forward, y starboard, z down);
``eta = [x, y, z, phi, theta, psi]`` (m, rad), ``nu = [u, v, w, p, q, r]`` (m/s, rad/s); unit
quaternions are ``[eta, eps1, eps2, eps3]``, scalar first. SI units everywhere.

Submodules
----------
kinematics
    ``kinematics.euler`` (zyx Euler angles) and ``kinematics.quaternion`` (unit quaternions).
integrators
    Euler, semi-implicit Euler, Heun, RK4 and adaptive Dormand-Prince 5(4) for Python callbacks,
    and the exact exponential-map quaternion update.
rigid_body, coriolis, added_mass, damping, restoring, current, thrusters
    The terms of the equations of motion: ``M_RB`` and ``C_RB`` (:class:`rigid_body.RigidBody`),
    ``C(nu)`` of any ``M``, added mass ``M_A`` and ``C_A``, linear, quadratic, maneuvering and
    Morison damping, restoring forces and metacentric heights, ocean current, thruster
    configuration matrices and control allocation.
hydrodynamics
    Coefficients and forces from geometry: spheroid mass and added mass, surge added mass and
    damping, ITTC resistance, Hoerner and cross-flow drag, lift and drag, Wageningen B-series,
    natural periods.
models
    Complete vehicle models for :class:`Simulator`: :func:`models.remus100` (REMUS 100 AUV),
    :func:`models.otter` (Otter USV), :func:`models.torpedo` (torpedo AUV with four fins).
    Ships: :func:`models.mariner`, :func:`models.container`, :func:`models.linear_container`,
    :func:`models.tanker`, :func:`models.navalvessel`, :func:`models.frigate`,
    :func:`models.zeefakkel` (MSS ``CRAFT/SHIP/models``).
maneuvering
    Turning circle, zig-zag, pull-out, spirals, crash stop on any ship model; the IMO
    MSC.137(76) criteria.
trim
    Trim (equilibrium) states of any model: straight and level flight, steady turns, the
    operating point of a linearisation.
mss
    The same functions under the names, argument order and outputs of Fossen's MSS toolbox.

Top-level class :class:`Craft`: a craft built from its parts, from TOML, JSON or a dict.

Top-level functions: :func:`skew` ``S(a)``, :func:`vex`, :func:`h_matrix` ``H(r)`` and
:func:`ssa` (Rust ``marine_core::math``).

Every function accepts any real array-like of the documented shape and returns ``float64``
numpy arrays of fixed shape. Invalid input raises :class:`MarineError` (a ``ValueError``).
"""

from __future__ import annotations

from . import (
    added_mass,
    ballast,
    coriolis,
    current,
    damping,
    environmental,
    hydrodynamics,
    identification,
    integrators,
    kinematics,
    linear,
    maneuvering,
    models,
    mss,
    restoring,
    rigid_body,
    simulation,
    thrusters,
    trim,
    unit_checks,
)
from ._math import h_matrix, skew, ssa, vex
from ._native import Craft, MarineError, Model, __version__
from .simulation import Simulator, Trajectory
from .unit_checks import MarineWarning

__all__ = [
    "Craft",
    "MarineError",
    "MarineWarning",
    "Model",
    "Simulator",
    "Trajectory",
    "__version__",
    "added_mass",
    "ballast",
    "coriolis",
    "current",
    "damping",
    "environmental",
    "h_matrix",
    "hydrodynamics",
    "identification",
    "integrators",
    "kinematics",
    "linear",
    "maneuvering",
    "models",
    "mss",
    "restoring",
    "rigid_body",
    "simulation",
    "skew",
    "ssa",
    "thrusters",
    "trim",
    "unit_checks",
    "vex",
]
