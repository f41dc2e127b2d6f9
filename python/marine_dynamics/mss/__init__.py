"""MSS-compatible names: a thin layer over :mod:`marine_dynamics` for porting MSS scripts.

The functions here have the names, argument order, units and outputs of Fossen's MSS toolbox,
so an MSS script (or a PythonVehicleSimulator one) ports by changing the import. Every function
returns all of MSS's outputs in MSS's order; where MSS accepts vectors (``wageningen``'s ``Ja``,
``forceSurgeDamping``'s ``u_r``, ``Hoerner``, ``ssa``, ``coeffLiftDrag``'s ``alpha``,
``flat2llh``, ``sat``, ``satlim``) so does this layer, elementwise. A call with arguments
missing raises :class:`~marine_dynamics.MarineError` naming them (never a bare
``TypeError``); where MSS has a no-argument form (``remus100()``, ``npsauv()``, ``osv()``,
``otter()``, ``supply()``, ``rig()``) it works as in MSS. Two differences follow numpy rather
than MATLAB: vectors are returned as 1-D arrays of shape ``(n,)`` (MSS returns ``n x 1``
columns; ``n x 1`` and ``1 x n`` inputs of the craft models are accepted), and several outputs
are returned as a tuple.

The layer is a package split along MSS's own folders; each submodule holds one folder and
:mod:`marine_dynamics.mss` re-exports every name, so ``mss.Rzyx`` and
``from marine_dynamics.mss import remus100`` work as well as
``from marine_dynamics.mss.kinematics import Rzyx``. Coverage of MSS, folder by folder, with the
submodule that holds it:

* ``LIBRARY/kinematics`` (:mod:`~marine_dynamics.mss.kinematics`): all of it (``Hmtrx``,
  ``R2euler``, ``Rll``, ``Rquat``, ``Rzyx``, ``Smtrx``, ``Tquat``, ``Tzyx``, ``ecef2llh``,
  ``euler2q``, ``eulerang``, ``flat2llh``, ``llh2ecef``, ``llh2flat``, ``q2euler``, ``quatern``,
  ``quatprod``, ``quest``, ``quest6dof``, ``ssa``, ``vex``).
* ``LIBRARY/numericalMethods`` (:mod:`~marine_dynamics.mss.numerical_methods`): ``rk4``, ``euler2``;
  not ``expm_squaresPade``, ``expm_taylor``, ``invQR`` (use ``scipy.linalg.expm`` and
  ``numpy.linalg``).
* ``LIBRARY/modeling``: all of it (listed below), in
  :mod:`~marine_dynamics.mss.modeling` and :mod:`~marine_dynamics.mss.hydrodynamics`.
* ``LIBRARY/maneuvering`` (:mod:`~marine_dynamics.mss.maneuvering`): ``turncircle``, ``zigzag``,
  ``pullout``; not ``zigzag6dof`` and ``animateShip``.
* ``LIBRARY/environment`` (:mod:`~marine_dynamics.mss.environment`): ``waveSpectrum`` (all
  eight types), ``torsetSpectrum``, ``waveDirectionalSpectrum``, ``hs2vw``, ``vw2hs``,
  ``encounter`` (over :mod:`marine_dynamics.waves`); not the wind loads (``isherwood72``,
  ``blendermann94``) nor the RAO functions (``waveForceRAO``, ``waveMotionRAO``,
  ``spheroidRAO``, ``waveresponse345``).
* ``LIBRARY/motionSickness``, ``LIBRARY/signalFilters``: not covered.
* ``HYDRO`` (:mod:`~marine_dynamics.mss.hydro`): ``Hoerner``, ``cylinderDrag``; not the WAMIT/ShipX
  processing (``wamit2vessel``, ``veres2vessel``, ``vessel2ss``, ``DPperiods``, ``shipPeriods``, the
  plots).
* ``GNC`` (:mod:`~marine_dynamics.mss.gnc`): ``sat``, ``satlim``, ``allocPseudoinverse``; not the
  guidance laws (``ALOS*``, ``ILOSpsi``, ``LOS*``, ``crosstrack*``, paths), controllers and
  observers (``PIDnonlinearMIMO``, ``integralSMCheading``, ``lqtracker``, ``EKF_5states``, reference
  models, ...).
* ``CRAFT``: ``DSRV``, ``npsauv``, ``remus100`` (``AUV``, :mod:`~marine_dynamics.mss.auv`);
  ``Lcontainer``, ``clarke83``, ``container``, ``frigate``, ``mariner``, ``navalvessel``,
  ``osv``, ``supply``, ``tanker``, ``zeefakkel``, ``rig`` (``SHIP``,
  :mod:`~marine_dynamics.mss.ships`); ``otter`` (``USV``, :mod:`~marine_dynamics.mss.usv`): all
  of MSS's craft models.
* ``INS``, ``FDI``, ``SIMULINK``, the demos: not covered.

Kinematics departures from MSS: ``llh2ecef`` uses the exact WGS-84 constants (MSS rounds
``r_p``: 0.1 mm); ``llh2flat`` wraps ``l - l0`` to ``[-pi, pi)`` (MSS does not, so a point just
across the antimeridian lands a whole circumference away); ``quest`` and ``quest6dof`` return
``q`` with ``eta >= 0`` (MSS: the eigenvector's arbitrary sign); ``ecef2llh`` at the Earth's
centre returns ``h = -a`` (MSS ``-b``). ``quatprod`` multiplies any two quaternions, and
``rk4``/``euler2`` accept ``h = 0`` (the state unchanged) and ``h < 0`` (backwards), as MSS;
``ssa`` stays in ``[-pi, pi)`` for every finite input. ``sat``/``satlim`` raise for NaN (MSS's
``max``/``min`` skip NaN and return the lower limit).

Where this layer is stricter than MSS it says so: ``Tzyx`` and ``eulerang`` raise
:class:`~marine_dynamics.MarineError` within 1e-6 rad of ``theta = +-90 deg`` (MSS only at
exactly ``cos(theta) == 0``); ``vex`` accepts round-off asymmetry of a few machine epsilons
(MSS requires exact equality). ``euler2q`` returns MSS's sign (``eta`` can be negative for
angles beyond +-pi); the idiomatic :func:`marine_dynamics.kinematics.quaternion.from_euler`
returns ``eta >= 0``.

From ``LIBRARY/modeling`` (:mod:`~marine_dynamics.mss.modeling`): ``m2c``, ``rbody``, ``Dmtrx``,
``Gmtrx``, ``gvect``, ``gRvect``, ``GM_surfaced2submerged`` and ``thrConfig`` (a MATLAB cell array
such as ``{'M', 'M', 0.1, 'T'}`` is the Python list ``['M', 'M', 0.1, 'T']``). Their documented
differences from MSS: ``m2c`` raises for a 6x6 ``M`` with a 3-vector ``nu`` (MSS silently uses the
sway-heave entry ``M(2,3)``) and, for ``M`` 3x3, reproduces MSS's 3-DOF formula by ignoring the
surge-sway/yaw couplings ``M(1,2)``, ``M(1,3)`` (the idiomatic
:func:`marine_dynamics.coriolis.from_mass_matrix_3dof` keeps them); ``Dmtrx`` raises when the CG
lies above the CB of a submerged vehicle (MSS returns a complex ``D``); ``GM_surfaced2submerged``
keeps MSS's range checks on ``zn`` and ``T`` but raises for ``T = 0`` (MSS returns NaN or the
submerged values); ``thrConfig`` raises for a string other than ``'M'`` or ``'T'`` (MSS treats it as
an angle).

Hydrodynamics from ``LIBRARY/modeling`` (:mod:`~marine_dynamics.mss.hydrodynamics`) and
``HYDRO`` (:mod:`~marine_dynamics.mss.hydro`): ``spheroid``, ``imlay61``, ``addedMassSurge``,
``Hoerner``, ``crossFlowDrag``, ``coeffLiftDrag``, ``forceLiftDrag``, ``forceSurgeDamping``,
``wageningen`` and ``vesselPeriods`` (over :mod:`marine_dynamics.hydrodynamics`). They pass the
constants MSS hard-codes: ``rho = 1025`` kg/m^3 in ``spheroid`` and ``crossFlowDrag``,
``rho = 1026`` kg/m^3 in ``imlay61`` and ``forceLiftDrag``, and ``nu = 1e-6`` m^2/s (kinematic
viscosity) in ``crossFlowDrag`` and ``forceSurgeDamping``. Their documented differences from
MSS: ``Hoerner`` returns the flat-plate value 1.96608 below its table (MSS: NaN);
``crossFlowDrag`` integrates with the trapezoidal rule (MSS weights all 21 stations by
``L/20``, i.e. over ``1.05 L``: its value is ours plus half of the two end-station terms) and,
for ``'cylinder'``, forms the Reynolds number with the diameter ``B`` (MSS: the length ``L``);
``forceSurgeDamping`` blends with ``1 - tanh(|u_r|/2)`` so ``X`` opposes the motion astern
(MSS: ``1 - tanh(u_r/2)``; identical ahead); ``vesselPeriods`` implements only the
``'decoupled'`` method. Plotting and printing options (``flag = 1``, ``display = 1``) raise
:class:`~marine_dynamics.MarineError`; ``vesselPeriods(..., verbose=True)`` prints its table.

From ``CRAFT/AUV/models`` (:mod:`~marine_dynamics.mss.auv`): ``remus100`` (over
:func:`marine_dynamics.models.remus100`), with MSS's state ``x = [nu; eta]``, propeller speed in rpm
and MSS's three outputs ``xdot, U, M``; see its docstring for the deliberate differences from MSS.

From ``GNC`` and ``HYDRO`` (:mod:`~marine_dynamics.mss.gnc`, :mod:`~marine_dynamics.mss.hydro`):
``sat``, ``satlim``, ``allocPseudoinverse`` (over :class:`marine_dynamics.thrusters.Allocation`)
and ``cylinderDrag`` (Reynolds number from the diameter, as ``crossFlowDrag``; MSS uses the
length).

From ``CRAFT/SHIP/models`` (:mod:`~marine_dynamics.mss.ships`): ``mariner``, ``container``,
``Lcontainer``, ``tanker``, ``navalvessel``, ``frigate`` and ``zeefakkel`` (over the ship builders
of :mod:`marine_dynamics.models`), in MSS's state layouts and units (shaft speeds in rpm, the
Mariner's surge as the perturbation from ``U0``); see each docstring for the differences.

From ``CRAFT/USV/models`` (:mod:`~marine_dynamics.mss.usv`): ``otter`` (over
:func:`marine_dynamics.models.otter`), with MSS's state ``x = [nu; eta]`` and the actual shaft
speeds as input.
"""

from __future__ import annotations

from .auv import DSRV, npsauv, remus100
from .environment import (
    blendermann94,  # issue 15 item 4
    encounter,
    hs2vw,
    isherwood72,  # issue 15 item 4
    torsetSpectrum,
    vw2hs,
    waveDirectionalSpectrum,
    waveSpectrum,
)
from .gnc import allocPseudoinverse, sat, satlim
from .hydro import Hoerner, cylinderDrag
from .hydrodynamics import (
    addedMassSurge,
    coeffLiftDrag,
    crossFlowDrag,
    forceLiftDrag,
    forceSurgeDamping,
    imlay61,
    modalFromMDG,
    spheroid,
    vesselPeriods,
    wageningen,
)
from .kinematics import (
    Hmtrx,
    R2euler,
    Rll,
    Rquat,
    Rzyx,
    Smtrx,
    Tquat,
    Tzyx,
    ecef2llh,
    euler2q,
    eulerang,
    flat2llh,
    llh2ecef,
    llh2flat,
    q2euler,
    quatern,
    quatprod,
    quest,
    quest6dof,
    ssa,
    vex,
)
from .maneuvering import pullout, turncircle, zigzag
from .modeling import Dmtrx, GM_surfaced2submerged, Gmtrx, gRvect, gvect, m2c, rbody, thrConfig
from .numerical_methods import euler2, rk4
from .ships import (
    Lcontainer,
    clarke83,
    container,
    frigate,
    mariner,
    navalvessel,
    osv,
    rig,
    supply,
    tanker,
    zeefakkel,
)
from .usv import otter

__all__ = [
    "DSRV",
    "Dmtrx",
    "GM_surfaced2submerged",
    "Gmtrx",
    "Hmtrx",
    "Hoerner",
    "Lcontainer",
    "R2euler",
    "Rll",
    "Rquat",
    "Rzyx",
    "Smtrx",
    "Tquat",
    "Tzyx",
    "addedMassSurge",
    "allocPseudoinverse",
    "blendermann94",  # issue 15 item 4
    "clarke83",
    "coeffLiftDrag",
    "container",
    "crossFlowDrag",
    "cylinderDrag",
    "ecef2llh",
    "encounter",
    "euler2",
    "euler2q",
    "eulerang",
    "flat2llh",
    "forceLiftDrag",
    "forceSurgeDamping",
    "frigate",
    "gRvect",
    "gvect",
    "hs2vw",
    "imlay61",
    "isherwood72",  # issue 15 item 4
    "llh2ecef",
    "llh2flat",
    "m2c",
    "mariner",
    "modalFromMDG",
    "navalvessel",
    "npsauv",
    "osv",
    "otter",
    "pullout",
    "q2euler",
    "quatern",
    "quatprod",
    "quest",
    "quest6dof",
    "rbody",
    "remus100",
    "rig",
    "rk4",
    "sat",
    "satlim",
    "spheroid",
    "ssa",
    "supply",
    "tanker",
    "thrConfig",
    "torsetSpectrum",
    "turncircle",
    "vesselPeriods",
    "vex",
    "vw2hs",
    "wageningen",
    "waveDirectionalSpectrum",
    "waveSpectrum",
    "zeefakkel",
    "zigzag",
]
