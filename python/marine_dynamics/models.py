"""Complete vehicle models, built once and simulated with :class:`~marine_dynamics.Simulator`.

Each builder returns a native, immutable model object, a subclass of :class:`Model` (the one
base class: ``derivative(x, u, t=0)``, ``state_names``/``state_units``,
``input_names``/``input_units``, ``roles``, ``input_bounds``, ``input_signs``, pickling); pass
it to :class:`~marine_dynamics.Simulator` in place of a :class:`~marine_dynamics.Craft` (also a
``Model``). The classes themselves are here too (:data:`ALL` lists them). States follow the
project convention ``x = [eta; nu]`` (12 numbers with Euler angles, 13 with a unit quaternion
``[eta, eps1, eps2, eps3]`` at index 3); inputs are actuator commands in SI units.
"""

from __future__ import annotations

from . import _native
from . import unit_checks as _unit_checks
from ._types import ArrayLike

__all__ = [
    "ALL",
    "Clarke83",
    "Container",
    "Dsrv",
    "LinearContainer",
    "Mariner",
    "Model",
    "NavalVessel",
    "Norrbin",
    "NpsAuv",
    "Osv",
    "Otter",
    "Remus100",
    "Remus100Prestero",
    "Semisub",
    "Supply",
    "SupplyPropelled",
    "Tanker",
    "Torpedo",
    "clarke83",
    "container",
    "dsrv",
    "frigate",
    "linear_container",
    "mariner",
    "navalvessel",
    "npsauv",
    "osv",
    "otter",
    "remus100",
    "remus100_prestero",
    "semisub",
    "supply",
    "supply_propelled",
    "tanker",
    "torpedo",
    "zeefakkel",
]

#: The base class of every model (native).
Model = _native.Model
Remus100 = _native.Remus100
Remus100Prestero = _native.Remus100Prestero
NpsAuv = _native.NpsAuv
Torpedo = _native.Torpedo
Otter = _native.Otter
Osv = _native.Osv
Semisub = _native.Semisub
Dsrv = _native.Dsrv
Supply = _native.Supply
SupplyPropelled = _native.SupplyPropelled
Clarke83 = _native.Clarke83
Mariner = _native.Mariner
Container = _native.Container
LinearContainer = _native.LinearContainer
Tanker = _native.Tanker
NavalVessel = _native.NavalVessel
Norrbin = _native.Norrbin

#: Every library model class, in the order of the binding's model table (``Craft`` is a
#: ``Model`` too but is built from a description, not a library model).
ALL: tuple[type[Model], ...] = tuple(
    getattr(_native, row["class"])
    for row in _native._model_table()
    if row["class"] not in ("Model", "Craft")
)


def remus100(
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    kinematic_viscosity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
    current_vertical: float = 0.0,
) -> _native.Remus100:
    """The REMUS 100 AUV (1.6 m, 19 cm diameter, 31.9 kg torpedo with rudder, stern planes, screw).

    Source: MSS ``CRAFT/AUV/models/remus100.m`` and Fossen (2021), ch. 8 and eq. 10.138;
    propulsion and drag calibrated after Allen, Vorus and Prestero, "Propulsion system
    performance enhancements on REMUS AUVs", OCEANS 2000; vehicle data from Prestero, MSc
    thesis, MIT/WHOI 2001. Rust: ``marine_core::models::remus100::Remus100``. Maximum speed
    about 2.5 m/s at 1525 rpm in still water.

    Parameters
    ----------
    water_density : float, optional
        Water density (kg/m^3), > 0; default the core's 1025. The mass follows from it
        (``m = 4/3 pi rho a b^2``), so the vehicle stays neutrally buoyant.
    gravity : float, optional
        Acceleration of gravity (m/s^2), > 0; default 9.81.
    kinematic_viscosity : float, optional
        Kinematic viscosity (m^2/s), > 0, for the cross-flow drag; default the core's.
    current_speed : float
        Horizontal current speed ``V_c`` (m/s), >= 0 (MSS ``Vc``).
    current_direction : float
        Direction ``beta_c`` (rad) the current flows towards, from North (MSS ``betaVc``).
    current_vertical : float
        Vertical current ``w_c`` (m/s), positive down (MSS ``w_c``).

    Returns
    -------
    Remus100
        The model. States ``x = [x, y, z, phi, theta, psi, u, v, w, p, q, r]`` (m, rad, m/s,
        rad/s) or the 13-state quaternion form; inputs ``u = [delta_r, delta_s, n]``: rudder
        angle (rad), stern-plane angle (rad) and propeller shaft speed (rad/s; MSS takes rpm).

    Notes
    -----
    Limits: the model saturates its input itself, as MSS: ``|delta_r|, |delta_s| <= 20 deg``
    and ``|n| <= 1525 rpm = 159.7 rad/s`` (``Remus100.input_limits``).

    Deliberate differences from MSS: the speed over ground is ``sqrt(u^2 + v^2)`` (MSS has
    ``u^1``); one density and one gravity for every term (MSS mixes 1025 and 1026 kg/m^3);
    the cross-flow drag uses the trapezoidal rule with a diameter-based Reynolds number; the
    current is rotated into ``{b}`` with the full ``R(Theta)`` (MSS: yaw only). See
    :func:`marine_dynamics.mss.remus100` for the MSS-compatible call.

    Raises
    ------
    MarineError
        For a non-positive density, gravity or viscosity, a negative or non-finite current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Remus100(
        water_density,
        gravity,
        kinematic_viscosity,
        current_speed,
        current_direction,
        current_vertical,
    )


def otter(
    payload_mass: float = 25.0,
    payload_position: ArrayLike | None = None,
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
    current_vertical: float = 0.0,
    propeller_time_constant: float = 0.1,
) -> _native.Otter:
    """The Maritime Robotics Otter USV (2.0 m, 1.08 m beam, 55 kg catamaran, two propellers).

    Source: MSS ``CRAFT/USV/models/otter.m`` (Fossen 2021, ch. 6-9); the first-order
    propeller-speed dynamics (``T_n = 0.1`` s) from PythonVehicleSimulator ``otter.py``. Rust:
    ``marine_core::models::otter::Otter``. About 3 m/s (6 knots) at full thrust.

    Parameters
    ----------
    payload_mass : float
        Payload ``m_p`` (kg), in [0, 45] (MSS's documented range); MSS's default is 25 kg.
    payload_position : array_like, shape (3,), optional
        Payload position ``r_p`` (m) from the CO in ``{b}``; default ``[0, 0, 0]``.
        PythonVehicleSimulator uses ``[0.05, 0, -0.35]``.
    water_density : float, optional
        Water density (kg/m^3), > 0; default 1025 (MSS).
    gravity : float, optional
        Acceleration of gravity (m/s^2), > 0; default 9.81 (MSS).
    current_speed : float
        Current speed ``V_c`` (m/s), >= 0.
    current_direction : float
        Direction ``beta_c`` (rad) the current flows towards, from North.
    current_vertical : float
        Vertical current (m/s), positive down (MSS has none; default 0).
    propeller_time_constant : float
        Time constant ``T_n`` (s) of the shaft-speed lag, > 0.

    Returns
    -------
    Otter
        The model. States ``x = [x, y, z, phi, theta, psi, u, v, w, p, q, r, n1, n2]`` (m, rad,
        m/s, rad/s, shaft speeds in rad/s; 14 numbers) or the 15-state quaternion form; inputs
        ``u = [n1_cmd, n2_cmd]``: commanded shaft speeds of the port and starboard propellers
        (rad/s).

    Notes
    -----
    Limits: the commands are saturated to ``[n_min, n_max] = [-101.7, 103.9]`` rad/s
    (``Otter.propeller_limits``); thrust ``k+ n|n|`` ahead, ``k- n|n|`` astern with
    ``k+ = 0.01108``, ``k- = 0.006445`` N s^2/rad^2.

    Deliberate differences from MSS: ``eta_dot = J(eta) nu`` at the state's attitude (MSS
    evaluates ``J`` at the trim-shifted angles), the shaft speeds are states (MSS takes the
    actual speeds as input), the current is rotated with the full ``R(Theta)`` (MSS: yaw only),
    the cross-flow drag uses the trapezoidal rule. See :func:`marine_dynamics.mss.otter` for
    the MSS-compatible call.

    Raises
    ------
    MarineError
        For a payload outside [0, 45] kg, a non-finite payload position, a non-positive
        density, gravity or time constant, a negative or non-finite current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Otter(
        payload_mass,
        payload_position,
        water_density,
        gravity,
        current_speed,
        current_direction,
        current_vertical,
        propeller_time_constant,
    )


def torpedo(
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
    current_vertical: float = 0.0,
    fins: ArrayLike | None = None,
    fin_time_constant: float = 0.1,
    fin_limit: float | None = None,
    shaft_time_constant: float = 0.1,
) -> _native.Torpedo:
    """A torpedo AUV (REMUS 100 hull) with four configurable fins and a propeller.

    Source: PythonVehicleSimulator ``vehicles/torpedo.py`` and ``lib/actuator.py``
    (B. Meyers); hull, propeller and fin data from MSS ``remus100.m`` (Allen, Vorus and
    Prestero, OCEANS 2000). Rust: ``marine_core::models::torpedo::Torpedo``.

    Parameters
    ----------
    water_density : float, optional
        Water density (kg/m^3), > 0; default 1025 (PythonVehicleSimulator: 1026).
    gravity : float, optional
        Acceleration of gravity (m/s^2), > 0; default 9.81.
    current_speed, current_direction, current_vertical : float
        Current speed (m/s, >= 0), direction it flows towards (rad) and vertical component
        (m/s, positive down).
    fins : array_like, shape (4, 7), optional
        One row ``[area (m^2), cl_delta (1/rad), drag_factor, x, y, z (m), roll_angle (rad)]``
        per fin: lift ``0.5 rho U^2 area cl_delta delta`` along ``[0, sin g, -cos g]``, induced
        drag ``drag_factor C_L^2``, centre of pressure ``[x, y, z]``. Default: rudders
        (0.00665 m^2, 0.5) at 270 deg (top) and 90 deg (bottom), stern planes (0.00665 m^2, 0.7)
        at 180 deg (port) and 0 deg (starboard), all at ``x = -0.8`` m, 0.1 m off the axis.
    fin_time_constant : float
        Fin servo time constant (s), > 0.
    fin_limit : float, optional
        Fin angle limit (rad), > 0; default 15 deg.
    shaft_time_constant : float
        Shaft-speed time constant (s), > 0; the limit is 1525 rpm = 159.7 rad/s.

    Returns
    -------
    Torpedo
        The model. States ``x = [eta; nu; delta_r_top, delta_r_bottom, delta_s_port,
        delta_s_starboard, n]`` (17 numbers; 18 with a quaternion); inputs the four fin-angle
        commands (rad) and the shaft-speed command (rad/s; PythonVehicleSimulator takes rpm).

    Notes
    -----
    Deliberate differences from PythonVehicleSimulator: commands are saturated (it clips the
    fin state after each Euler step), cross-flow drag also in heave and pitch with the
    trapezoidal rule, hull lift/drag with MSS's Oswald efficiency 0.3 (it uses 0.7), the current
    at any attitude, shaft speed in rad/s, one density.

    Raises
    ------
    MarineError
        For a fin with zero or negative area (``fins[i]: area must be > 0 m^2``), a fins array of
        another shape, non-positive time constants or limits, a bad environment or current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Torpedo(
        water_density,
        gravity,
        current_speed,
        current_direction,
        current_vertical,
        fins,
        fin_time_constant,
        fin_limit,
        shaft_time_constant,
    )


# --- ship maneuvering models (MSS CRAFT/SHIP/models) ------------------------------------------


def mariner(u0: float = 7.7175) -> _native.Mariner:
    """The Mariner-class cargo ship (L = 160.93 m), surge-sway-yaw with a rudder servo.

    Source: M. S. Chislett and J. Strøm-Tejsen, "Planar motion mechanism tests and full-scale
    steering and maneuvering predictions for a Mariner class vessel", Report Hy-5, Hydro- and
    Aerodynamics Laboratory, Lyngby, 1965; MSS ``CRAFT/SHIP/models/mariner.m``. Rust:
    ``marine_core::models::mariner::Mariner``.

    Parameters
    ----------
    u0 : float
        Nominal speed ``U0`` (m/s), > 0, the expansion point of the surge force; default
        7.7175 m/s (15 kn, MSS).

    Returns
    -------
    Mariner
        States ``x = [x, y, psi, u, v, r, delta]`` (m, m, rad, m/s, m/s, rad/s, rad), ``u``
        the **total** surge speed (MSS uses the perturbation ``u - U0``); input
        ``[delta_c]`` (rad). A positive rudder angle turns to starboard.

    Notes
    -----
    Rudder: ``|delta_c|`` limited to 40 deg, rate to 5 deg/s, time constant 1 s
    (``max_rudder_angle``, ``max_rudder_rate``). MSS's internal rudder state is ``-delta``;
    :func:`marine_dynamics.mss.mariner` maps the layouts.

    Raises
    ------
    MarineError
        For ``u0 <= 0`` or a non-finite ``u0``; ``derivative`` for ``u = v = 0``.
    """
    return _native.Mariner(u0)


def container(*, gravity: float | None = None) -> _native.Container:
    """The Son & Nomoto (1982) container ship (L = 175 m): 4 DOF with rudder and shaft dynamics.

    Source: K. Son and K. Nomoto, "On the coupled motion of steering and rolling of a high speed
    container ship", Naval Architecture and Ocean Engineering 20:73-83, 1982; MSS
    ``CRAFT/SHIP/models/container.m``. Rust: ``marine_core::models::container::Container``.

    Parameters
    ----------
    gravity : float, optional
        Acceleration of gravity (m/s^2), > 0, for the roll restoring moment; default 9.81
        (the prime system cancels the density).

    Returns
    -------
    Container
        States ``x = [x, y, phi, psi, u, v, p, r, delta, n]`` (m, rad, m/s, rad/s, rad,
        shaft speed n in **rad/s**; MSS: rpm); inputs ``[delta_c, n_c]`` (rad, rad/s).

    Notes
    -----
    Rudder limited to 10 deg and 5 deg/s; shaft to 160 rpm (16.76 rad/s) with a time constant
    ``5.65/n_rps`` s (18.83 s below 0.3 rps).

    Raises
    ------
    MarineError
        For a non-positive gravity; ``derivative`` for ``U = 0`` or ``n <= 0``.
    """
    return _native.Container(gravity)


def linear_container(u0: float = 7.0) -> _native.LinearContainer:
    """The linearised container ship (MSS ``Lcontainer``): sway-roll-yaw about a straight run.

    Source: MSS ``CRAFT/SHIP/models/Lcontainer.m`` (Fossen 2021, Appendix D), the
    linearisation of Son & Nomoto (1982). Rust:
    ``marine_core::models::container::LinearContainer``.

    Parameters
    ----------
    u0 : float
        Service speed ``U0`` (m/s), > 0; default 7 m/s (MSS).

    Returns
    -------
    LinearContainer
        States ``x = [x, y, phi, psi, u, v, p, r, delta]`` with ``u_dot = 0`` (start with
        ``u = U0``); input ``[delta_c]`` (rad). ``system_matrices()`` gives
        ``(A_nu, A_eta, b)`` with ``nu = [v, r, p]``, ``eta = [y, psi, phi]``.

    Raises
    ------
    MarineError
        For ``u0 <= 0`` or non-finite.
    """
    return _native.LinearContainer(u0)


def tanker(water_depth: float = float("inf")) -> _native.Tanker:
    """The Esso 190 000 dwt tanker (L = 304.8 m, draft 18.46 m) with shallow-water terms.

    Source: W. B. Van Berlekom and T. A. Goddard, "Maneuvering of large tankers", Trans.
    SNAME 80:264-298, 1972, Appendix A; MSS ``CRAFT/SHIP/models/tanker.m``. Rust:
    ``marine_core::models::tanker::Tanker``.

    Parameters
    ----------
    water_depth : float
        Water depth ``h`` (m), greater than the draft 18.46 m; ``inf`` (default) for deep water.
        MSS passes it as the third input ``h``.

    Returns
    -------
    Tanker
        States ``x = [x, y, psi, u, v, r, delta, n]`` (shaft speed in **rad/s**); inputs
        ``[delta_c, n_c]`` (rad, rad/s). A positive rudder angle turns this ship to port.

    Notes
    -----
    Rudder limited to 10 deg and 2.33 deg/s; shaft to 80 rpm (8.38 rad/s), time constant 50 s.
    Design point 8.23 m/s at 80 rpm.

    Raises
    ------
    MarineError
        For ``water_depth <= 18.46`` m or NaN; ``derivative`` for ``u <= 0``.
    """
    return _native.Tanker(water_depth)


def navalvessel(
    *, water_density: float | None = None, gravity: float | None = None
) -> _native.NavalVessel:
    """The multipurpose naval vessel of Blanke & Christensen (1993), L = 51.5 m, 4 DOF.

    Source: M. Blanke and A. G. Christensen, "Rudder-roll damping autopilot robustness to
    sway-yaw-roll couplings", 10th Ship Control Systems Symposium, Ottawa, 1993; MSS
    ``CRAFT/SHIP/models/navalvessel.m``. Rust: ``marine_core::models::navalvessel::NavalVessel``.

    Parameters
    ----------
    water_density : float, optional
        Water density (kg/m^3), > 0; default 1025 (MSS: 1014). The mass is ``rho * 357 m^3``.
    gravity : float, optional
        Acceleration of gravity (m/s^2), > 0; default 9.81.

    Returns
    -------
    NavalVessel
        States ``x = [x, y, phi, psi, u, v, p, r]`` (m, rad, m/s, rad/s); inputs
        ``[X, Y, K, N]``: external forces and moments (N, N m), for example from rudders and fins
        (the model has no rudder machinery).

    Raises
    ------
    MarineError
        For a non-positive density or gravity.
    """
    return _native.NavalVessel(water_density, gravity)


def frigate(speed: float) -> _native.Norrbin:
    """The 100 m frigate of van Amerongen (1982): Norrbin's nonlinear heading model.

    ``T r_dot + n3 r^3 + r = K delta``, with ``K``, ``T``, ``n3`` interpolated at ``speed``
    from the table at 6, 9 and 12 m/s. Source: J. van Amerongen, PhD thesis, Delft University
    of Technology, 1982; MSS ``CRAFT/SHIP/models/frigate.m``. Rust:
    ``marine_core::models::norrbin::Norrbin::frigate``.

    Parameters
    ----------
    speed : float
        Forward speed ``U`` (m/s), 5-12 (extrapolated below 6 m/s, as MSS).

    Returns
    -------
    Norrbin
        States ``x = [x, y, psi, r, delta]`` (m, m, rad, rad/s, rad), the track moving at the
        constant speed ``U``; input ``[delta_c]`` (rad). Rudder limited to 30 deg and 10 deg/s,
        time constant 1 s.

    Raises
    ------
    MarineError
        For ``speed`` outside 5-12 m/s.
    """
    return _native.Norrbin.frigate(speed)


def zeefakkel(speed: float) -> _native.Norrbin:
    """The 45 m recreational craft Zeefakkel of van Amerongen (1982): Norrbin's heading model.

    ``T r_dot + 0.4 r^3 + r = K delta``, with ``K``, ``T`` interpolated at ``speed`` from the
    table at 2-6.2 m/s. Source: J. van Amerongen, PhD thesis, Delft University of Technology,
    1982; MSS ``CRAFT/SHIP/models/zeefakkel.m``. Rust:
    ``marine_core::models::norrbin::Norrbin::zeefakkel``.

    Parameters
    ----------
    speed : float
        Forward speed ``U`` (m/s), 1-7 (extrapolated beyond the table, as MSS).

    Returns
    -------
    Norrbin
        States ``x = [x, y, psi, r, delta]``; input ``[delta_c]`` (rad). Rudder limited to
        30 deg and 10 deg/s, time constant 1 s.

    Raises
    ------
    MarineError
        For ``speed`` outside 1-7 m/s.
    """
    return _native.Norrbin.zeefakkel(speed)


def npsauv(
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
    current_vertical: float = 0.0,
) -> _native.NpsAuv:
    """The NPS AUV II (5.3 m, 5443 kg) with rudder, stern planes, two bow planes and a propeller.

    Source: Healey and Lienard, "Multivariable sliding mode control for autonomous diving and
    steering of unmanned underwater vehicles", IEEE J. Oceanic Eng. 18(3), 1993; MSS
    ``CRAFT/AUV/models/npsauv.m``. Rust: ``marine_core::models::npsauv::NpsAuv``. The
    derivatives are for cruising ahead (about 1-3 m/s); the propulsion model is singular at
    ``u = 0``.

    Parameters
    ----------
    water_density : float, optional
        Water density (kg/m^3), > 0; default 1025. Scales the prime-system derivatives.
    gravity : float, optional
        Acceleration of gravity (m/s^2), > 0; default 9.81. The mass is ``W / g`` with
        ``W = 53 400 N``.
    current_speed : float
        Horizontal current speed (m/s), >= 0 (MSS ``Vc``).
    current_direction : float
        Direction (rad) the current flows towards (MSS ``betaVc``).
    current_vertical : float
        Vertical current (m/s), positive down (MSS ``w_c``).

    Returns
    -------
    NpsAuv
        States ``x = [x, y, z, phi, theta, psi, u, v, w, p, q, r, delta_r, delta_s, delta_bp,
        delta_bs, n]`` (17; 18 with a quaternion): pose, velocities and the actual rudder,
        stern-plane, port and starboard bow-plane angles (rad) and propeller speed (rad/s).
        Inputs ``u = [delta_r_c, delta_s_c, delta_bp_c, delta_bs_c, n_c]`` (rad, rad/s; MSS
        takes rpm).

    Notes
    -----
    Each actuator is first order, ``delta_dot = (sat(delta_c) - sat(delta)) / 0.1 s``, with
    ``|delta| <= 20 deg`` and ``|n| <= 1500 rpm`` (``NpsAuv.actuator_limits``). Deliberate
    differences from MSS: the heave Coriolis term and the pitch ``(I_z - I_x) p r`` term have
    the signs of the Newton-Euler equations (MSS's make the rigid-body Coriolis force do work);
    the cross-flow pitch moment uses ``w - x q`` like the heave force; the cross-flow integrals
    use the trapezoidal rule; the command is saturated too, so the actuator states cannot wind
    up; the current is rotated with the full ``R(Theta)``. See :func:`marine_dynamics.mss.npsauv`.

    Raises
    ------
    MarineError
        For a non-positive density or gravity, a negative or non-finite current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.NpsAuv(
        water_density, gravity, current_speed, current_direction, current_vertical
    )


def dsrv(cruise_speed: float = 4.11) -> _native.Dsrv:
    """The Deep Submergence Rescue Vehicle (5 m) in the pitch plane, with a stern plane.

    A linear heave-pitch model at constant forward speed (Healey, Marine Vehicle Dynamics,
    NPS lecture notes 1992; MSS ``CRAFT/AUV/models/DSRV.m``). Rust:
    ``marine_core::models::dsrv::Dsrv``. As in MSS, Healey's non-dimensional coefficients
    multiply the dimensional ``w`` and ``q``; they are valid near 4.11 m/s (8 knots).

    Parameters
    ----------
    cruise_speed : float
        Constant forward speed ``U0`` (m/s), > 0; MSS 4.11.

    Returns
    -------
    Dsrv
        States ``x = [x, z, theta, w, q]`` (m, m, rad, m/s, rad/s; MSS: ``[w, q, x, z,
        theta]``); input ``u = [delta_s]`` (rad), saturated at 30 deg.

    Raises
    ------
    MarineError
        For ``cruise_speed <= 0`` or not finite.
    """
    return _native.Dsrv(cruise_speed)


def osv(
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
    current_vertical: float = 0.0,
    length: float | None = None,
    beam: float | None = None,
    draft: float | None = None,
    block_coefficient: float | None = None,
    waterplane_coefficient: float | None = None,
    lcf: float | None = None,
    max_speed: float | None = None,
    r_bg: ArrayLike | None = None,
    radii_of_gyration: ArrayLike | None = None,
    added_mass: ArrayLike | None = None,
    time_constants: ArrayLike | None = None,
    damping_ratios: ArrayLike | None = None,
    max_thrust: ArrayLike | None = None,
    max_shaft_speed: ArrayLike | None = None,
    thruster_x: ArrayLike | None = None,
    thruster_y: ArrayLike | None = None,
) -> _native.Osv:
    """An offshore supply vessel (83 m) with two bow tunnel and two stern azimuth thrusters.

    The nonlinear 6-DOF model of Fossen (2021), eqs. 6.111-6.116, as MSS
    ``CRAFT/SHIP/models/osv.m``. Rust: ``marine_core::models::osv::Osv``. Every parameter not
    given keeps MSS's value (those of the 83 m vessel: the radii of gyration ``[0.35 B, 0.25 L,
    0.25 L]`` and the thruster positions are not rescaled when ``length`` or ``beam`` change).
    Unlike MSS (a ``persistent`` variable), every vessel has its own parameters.

    Parameters
    ----------
    water_density, gravity : float, optional
        Density (kg/m^3) and gravity (m/s^2), > 0; defaults 1025 and 9.81.
    current_speed, current_direction, current_vertical : float
        Current speed (m/s, >= 0), direction it flows towards (rad), vertical (m/s).
    length, beam, draft : float, optional
        Main dimensions (m), > 0; MSS 83, 18, 5.
    block_coefficient, waterplane_coefficient : float, optional
        ``C_b``, ``C_w`` in (0, 1]; MSS 0.65, 0.8.
    lcf : float, optional
        Longitudinal centre of flotation (m from the CO); MSS -0.5.
    max_speed : float, optional
        Speed (m/s) at the maximum surge thrust; MSS 7.7.
    r_bg : array_like, shape (3,), optional
        CG from the CO (m); MSS ``[-4.5, 0, -1.2]``.
    radii_of_gyration : array_like, shape (3,), optional
        ``[R44, R55, R66]`` (m) about the CG.
    added_mass : array_like, shape (6, 6), optional
        Symmetric ``M_A`` (kg, kg m, kg m^2).
    time_constants : array_like, shape (3,), optional
        ``[T1, T2, T6]`` (s); MSS ``[100, 100, 1]``.
    damping_ratios : array_like, shape (2,), optional
        ``[zeta4, zeta5]``; MSS ``[0.15, 0.3]``.
    max_thrust : array_like, shape (4,), optional
        Maximum thrust per thruster (N); MSS ``[300e3, 300e3, 420e3, 655e3]``.
    max_shaft_speed : array_like, shape (4,), optional
        Speed at maximum thrust (rad/s); MSS ``[140, 140, 150, 200]`` rpm.
    thruster_x, thruster_y : array_like, shape (4,), optional
        Thruster positions (m); MSS ``[37, 35, -L/2, -L/2]`` and ``[0, 0, 7, -7]``.

    Returns
    -------
    Osv
        States ``x = [eta; nu]`` (12, Euler angles; or 13 with a unit quaternion at index 3,
        ``Simulator(..., attitude='quaternion')``, the linear restoring ``G eta`` then taken at
        the quaternion's Euler angles); inputs ``u = [n1, n2, n3, n4, alpha1, alpha2]``:
        tunnel 1, 2 and azimuth 1, 2 speeds (rad/s; MSS rpm) and azimuth angles (rad). No
        thruster saturation (as MSS).

    Notes
    -----
    Deliberate differences from MSS: ``C_A(nu_r)`` instead of ``C_A(nu)``; the cross-flow drag
    uses the trapezoidal rule; the surge damping is odd in ``u_r``; the current is rotated with
    the full ``R(Theta)``.

    Raises
    ------
    MarineError
        For non-positive dimensions, coefficients outside (0, 1], a non-symmetric ``M_A``,
        ``GM_T <= 0`` or ``GM_L <= 0``, or a mass matrix that is not positive definite.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Osv(
        water_density,
        gravity,
        current_speed,
        current_direction,
        current_vertical,
        length=length,
        beam=beam,
        draft=draft,
        block_coefficient=block_coefficient,
        waterplane_coefficient=waterplane_coefficient,
        lcf=lcf,
        max_speed=max_speed,
        r_bg=r_bg,
        radii_of_gyration=radii_of_gyration,
        added_mass=added_mass,
        time_constants=time_constants,
        damping_ratios=damping_ratios,
        max_thrust=max_thrust,
        max_shaft_speed=max_shaft_speed,
        thruster_x=thruster_x,
        thruster_y=thruster_y,
    )


def remus100_prestero(
    *,
    gravity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
    current_vertical: float = 0.0,
    coefficients: str = "adjusted",
) -> _native.Remus100Prestero:
    """The REMUS 100 AUV with the coefficient tables of Prestero's thesis.

    Source: T. Prestero, "Verification of a Six-Degree of Freedom Simulation Model for the
    REMUS Autonomous Underwater Vehicle", MSc thesis, MIT/WHOI 2001: the equations of ch. 3 and
    6 (equal to the thesis's ``REMUS.m``, Appendix E, to rounding), the coefficients of
    Appendix B, the mass properties of Tables 2.3-2.6 (``W = 299 N``, ``B = 306 N``, 7 N
    buoyant). Rust: ``marine_core::models::remus100_prestero::Remus100Prestero``. Valid near
    1.5 m/s; fin angles saturate at +-13.6 deg (Table 2.2); linear fin lift. Checked against
    the steady states the thesis reports (roll offset -5.3 deg in level flight, about 10 deg/s
    of yaw rate at 4 deg rudder with depth held; see the Rust documentation). The model is
    open-loop unstable, as the thesis says: fly it with a controller.

    Parameters
    ----------
    gravity : float, optional
        Gravity (m/s^2), > 0; default 9.81 (``W = m g`` with ``m = 30.51 kg``; ``B = 306 N``).
    current_speed, current_direction, current_vertical : float
        Current speed (m/s, >= 0), direction it flows towards (rad), vertical (m/s).
    coefficients : {"adjusted", "unadjusted"}
        ``"adjusted"`` (default): Appendix B, the coefficients the thesis simulated with (the
        factors of its Table 8.2 applied, e.g. ``Y_vv = -1310 kg/m``). ``"unadjusted"``: Tables
        4.2 and 4.3, before the adjustment (``Y_vv = -131 kg/m``, ``M_qq = N_rr = -9.40``,
        ``K_pp = -1.30e-3``, ``K_pdot = -1.41e-2``).

    Returns
    -------
    Remus100Prestero
        States ``x = [eta; nu]`` (12; 13 with a quaternion); inputs ``u = [delta_r, delta_s,
        thrust]`` (rad, rad, N). The propeller torque is ``-0.1407 m x thrust`` (the ratio of
        the thesis's operating point 3.86 N, -0.543 N m).

    Raises
    ------
    MarineError
        For a non-positive gravity, a negative or non-finite current, or an unknown table.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Remus100Prestero(
        gravity, current_speed, current_direction, current_vertical, coefficients
    )


def supply(*, current_speed: float = 0.0, current_direction: float = 0.0) -> _native.Supply:
    """Linear DP model of a 76.2 m, 6000 t offshore supply vessel (surge, sway, yaw).

    Source: Fossen, Sagatun and Sorensen, "Identification of dynamically positioned ships",
    Control Engineering Practice 4(3):369-376 (1996); MSS ``CRAFT/SHIP/models/supply.m``.
    Rust: ``marine_core::models::supply::Supply``. ``M nu_r_dot + D nu_r = tau``,
    ``eta_dot = R(psi) nu``; the bis matrices are scaled once with ``L = 76.2 m``,
    ``m = 6e6 kg``, ``g = 9.81 m/s^2``. Valid for station keeping and ``U < 3 m/s``.

    Parameters
    ----------
    current_speed : float
        Current speed (m/s), >= 0.
    current_direction : float
        Direction (rad) the current flows towards, from North.

    Returns
    -------
    Supply
        States ``x = [x, y, psi, u, v, r]`` (m, m, rad, m/s, m/s, rad/s; body velocities, as
        MSS since 2019 -- the 1996 paper uses vessel-parallel coordinates); inputs
        ``u = tau = [X, Y, N]`` (N, N, N m).

    Raises
    ------
    MarineError
        For a negative or non-finite current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Supply(current_speed, current_direction)


def supply_propelled(
    *, current_speed: float = 0.0, current_direction: float = 0.0
) -> _native.SupplyPropelled:
    """The supply vessel of :func:`supply` driven by its six propellers, as
    PythonVehicleSimulator's ``supply.py``.

    Two bow and two stern tunnel thrusters (``K = 3.2 N/rpm^2``, 250 rpm, 200 kN) at
    ``x = 30, 22, -22, -30 m`` and two main propellers (``K = 31.2 N/rpm^2``, 160 rpm, 799 kN) at
    ``y = -/+8 m``; ``tau = B K (n |n|)`` and first-order shaft dynamics
    ``n_dot = (sat(n_c) - n) / T_n`` with ``T_n = 1 s`` (PythonVehicleSimulator ``supply.py``;
    Fossen 2021, section 11.2). The coefficients are converted once from rpm to rad/s. Rust:
    ``marine_core::models::supply::SupplyPropelled``.

    Parameters
    ----------
    current_speed : float
        Current speed (m/s), >= 0.
    current_direction : float
        Direction (rad) the current flows towards, from North.

    Returns
    -------
    SupplyPropelled
        States ``x = [x, y, psi, u, v, r, n1, ..., n6]`` (m, m, rad, m/s, m/s, rad/s, shaft
        speeds in rad/s); inputs the commanded shaft speeds ``n_c`` (rad/s), saturated at
        ``shaft_limits`` before the lag.

    Notes
    -----
    Differences from PythonVehicleSimulator: the command is saturated before the lag (it clips
    the shaft state after each step instead, the same for states inside the limits), and the
    current's ``nu_c_dot`` is kept (it drops it; equal without current).

    Raises
    ------
    MarineError
        For a negative or non-finite current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.SupplyPropelled(current_speed, current_direction)


def semisub(
    *,
    mss_rig: bool = False,
    water_density: float | None = None,
    gravity: float | None = None,
    current_speed: float = 0.0,
    current_direction: float = 0.0,
) -> _native.Semisub:
    """Linear 6-DOF model of a semi-submersible (two pontoons, four columns), built from its
    dimensions by strip theory.

    Source: MSS ``CRAFT/SHIP/models/semisubModels/rig.m`` and ``data_rig.m`` (Fossen 2000);
    2-D box coefficients from Triantafyllou and Amzallag, MITSG 85-30TN. Rust:
    ``marine_core::models::semisub::Semisub``. ``M nu_r_dot + D nu_r + G eta = tau``,
    ``eta_dot = J(eta) nu``, about the CO at the keel (draft 23.6 m, m = 27 162 500 kg).

    Parameters
    ----------
    mss_rig : bool
        ``True`` reproduces MSS ``rig.m`` exactly, including its dimensionally wrong waterplane
        moments (``GM_T = 53.7 m``, roll period 11.6 s); ``False`` (default) uses the
        corrected formulas (``GM_T = 0.68 m``, roll period 103 s).
    water_density : float, optional
        Water density (kg/m^3), > 0; default 1025 (MSS data_rig.m: 1026).
    gravity : float, optional
        Gravity (m/s^2), > 0; default 9.81.
    current_speed : float
        Current speed (m/s), >= 0.
    current_direction : float
        Direction (rad) the current flows towards, from North.

    Returns
    -------
    Semisub
        States ``x = [x, y, z, phi, theta, psi, u, v, w, p, q, r]`` (or 13 with a unit
        quaternion, ``attitude="quaternion"``; ``G eta`` then uses the quaternion's Euler
        angles); inputs ``tau = [X, Y, Z, K, M, N]`` (N, N m). ``natural_periods()`` gives
        MSS's heave, roll and pitch periods, ``coupled_natural_periods()`` those of
        ``det(G - w^2 M) = 0``.

    Raises
    ------
    MarineError
        For a non-positive density or gravity, a negative or non-finite current.
    """
    _unit_checks.check_direction("current_direction", current_direction)
    return _native.Semisub(mss_rig, water_density, gravity, current_speed, current_direction)


def clarke83(
    length: float,
    beam: float,
    draft: float,
    block_coefficient: float,
    r66: float,
    xg: float,
    *,
    t_surge: float | None = None,
    rudder_area: float | None = None,
    rudder_lift_slope: float | None = None,
    rudder_x: float | None = None,
    water_density: float | None = None,
) -> _native.Clarke83:
    """Linear maneuvering model of a ship from its main dimensions (Clarke et al. 1983).

    Source: D. Clarke, P. Gedling and G. Hine, "The application of manoeuvring criteria in hull
    design using linear theory", Trans. RINA 125:45-68 (1983); MSS
    ``CRAFT/SHIP/models/clarke83.m``. Rust: ``marine_core::models::clarke83::Clarke83``.
    ``M nu_dot + N(U) nu = [X, 0, 0] + tau_delta``, ``N(U) = N0 + U N1``; surge added mass by
    Soding's formula, ``X_u = -(m - X_udot)/T_surge``.

    Parameters
    ----------
    length, beam, draft : float
        ``L``, ``B``, ``T`` (m), > 0.
    block_coefficient : float
        ``C_b`` in (0, 1].
    r66 : float
        Yaw radius of gyration (m), > 0 (about 0.25 L small vessels, 0.27 L tankers).
    xg : float
        CG position from the CO (m).
    t_surge : float, optional
        Surge time constant (s), > 0; default ``L`` (MSS).
    rudder_area, rudder_lift_slope, rudder_x : float, optional
        The rudder (not in Clarke's regressions): area (m^2), lift slope (1/rad) and position
        (m, < 0 aft). Defaults: DNV minimum area ``(L T/100)(1 + 25 (B/L)^2)``, lifting-line slope
        ``2 pi A/(A + 2)`` for aspect ratio 1.5, ``x = -L/2``.
    water_density : float, optional
        Water density (kg/m^3), > 0; default 1025.

    Returns
    -------
    Clarke83
        States ``x = [x, y, psi, u, v, r]``; inputs ``[X, delta]`` (N, rad). A positive rudder
        angle turns the ship to starboard. ``mass_matrix()`` and ``damping_matrix(U)`` are MSS's
        ``[M, N] = clarke83(U, ...)`` (MSS evaluates ``N`` at ``U + 0.001``).

    Raises
    ------
    MarineError
        For non-positive dimensions, ``C_b`` outside (0, 1], a rudder not aft of the CO.
    """
    return _native.Clarke83(
        length,
        beam,
        draft,
        block_coefficient,
        r66,
        xg,
        t_surge,
        rudder_area,
        rudder_lift_slope,
        rudder_x,
        water_density,
    )
