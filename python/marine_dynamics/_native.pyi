# Type stubs of the native extension (crates/marine-py). Checked by mypy.stubtest.
import os
from collections.abc import Callable, Sequence
from typing import Any, final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from typing_extensions import disjoint_base

_F = NDArray[np.float64]

__version__: str

class MarineError(ValueError): ...

def skew(a: ArrayLike) -> _F: ...
def vex(s: ArrayLike) -> _F: ...
def h_matrix(r: ArrayLike) -> _F: ...

# trim (Rust crates/marine-py/src/trim.rs) and model names (crates/marine-py/src/models/mod.rs)
def trim(
    model: object,
    x0: ArrayLike,
    u0: ArrayLike,
    free_states: list[bool],
    free_inputs: list[bool],
    constrained: list[bool],
    target: ArrayLike,
    tolerance: float,
    max_iterations: int,
) -> tuple[_F, _F, _F, float, int, bool]: ...
def model_names(model: object, n_x: int | None = None) -> tuple[list[str], list[str]]: ...
def _model_table() -> list[dict[str, Any]]: ...

# linearization and standard_models (Rust crates/marine-py/src/linearization.rs)
def supports_exact_linearization(model: object) -> bool: ...
def linearize_exact(model: object, x0: ArrayLike, u0: ArrayLike) -> tuple[_F, _F, _F, _F]: ...
def dp_model(m: ArrayLike, d: ArrayLike, g: ArrayLike) -> tuple[_F, _F, _F]: ...
def cruise_model(m: ArrayLike, n: ArrayLike, g: ArrayLike, u0: float) -> tuple[_F, _F, _F, _F]: ...
def cruise_damping_matrix(craft: Craft, u0: float) -> _F: ...
def sway_yaw_model(
    coefficients_: dict[str, float], u0: float, representation: str
) -> tuple[_F, _F, _F]: ...
def sway_yaw_state_space(m: ArrayLike, n: ArrayLike, b: ArrayLike) -> tuple[_F, _F]: ...
def sway_yaw_nomoto(
    m: ArrayLike, n: ArrayLike, b: ArrayLike
) -> tuple[float, float, float, float]: ...
def linearized_maneuvering(coefficients_: dict[str, float], speed: float) -> tuple[_F, _F]: ...
def vessel_parallel(eta: ArrayLike) -> _F: ...
def natural_frequency(c: float, m: float, omegas: ArrayLike, added_mass: ArrayLike) -> float: ...
def restoring_natural_frequency(
    bg_z: float, weight: float, inertia: float, added_inertia: float, axis: str = "pitch"
) -> float: ...
def frequency_independent_matrices(
    a_zero: ArrayLike, a_natural: ArrayLike, b_natural: ArrayLike
) -> tuple[_F, _F]: ...

# ballast (crates/marine-py/src/ballast.rs)
def ballast_pretrim(
    positions: ArrayLike,
    areas: ArrayLike,
    max_volumes: ArrayLike,
    g_r: ArrayLike,
    eta_d: ArrayLike,
    water_density: float | None = None,
    gravity: float | None = None,
) -> tuple[_F, bool]: ...
def ballast_force(
    positions: ArrayLike,
    volumes: ArrayLike,
    water_density: float | None = None,
    gravity: float | None = None,
) -> _F: ...
def ballast_simulate(
    positions: ArrayLike,
    areas: ArrayLike,
    max_volumes: ArrayLike,
    pumps: ArrayLike,
    flow_matrix: ArrayLike,
    g_r: ArrayLike,
    gains: ArrayLike,
    volumes0: ArrayLike,
    eta_d: ArrayLike,
    w_r: ArrayLike | None = None,
    dt: float = 1.0,
    steps: int = 1000,
    tol: float = 1e-06,
    flows0: ArrayLike | None = None,
    water_density: float | None = None,
    gravity: float | None = None,
) -> dict[str, Any]: ...

# identification (crates/marine-py/src/identification.rs)
def identification_regressor(rotation: ArrayLike, nu: ArrayLike, nu_dot: ArrayLike) -> _F: ...
def identify(
    rotations: ArrayLike,
    nu: ArrayLike,
    nu_dot: ArrayLike,
    tau: ArrayLike,
    tolerance: float = 1e-12,
) -> dict[str, Any]: ...
def ssa_array(angle: ArrayLike, deg: bool = False) -> _F: ...
def euler_rotation(theta: ArrayLike) -> _F: ...
def euler_transformation(theta: ArrayLike) -> _F: ...
def euler_transformation_inverse(theta: ArrayLike) -> _F: ...
def euler_jacobian(eta: ArrayLike) -> _F: ...
def euler_jacobian_inverse(eta: ArrayLike) -> _F: ...
def euler_eta_dot(eta: ArrayLike, nu: ArrayLike) -> _F: ...
def euler_body_velocity(eta: ArrayLike, eta_dot: ArrayLike) -> _F: ...
def euler_from_rotation(r: ArrayLike) -> _F: ...
def quat_rotation(q: ArrayLike) -> _F: ...
def quat_transformation(q: ArrayLike) -> _F: ...
def quat_rate_matrix(omega: ArrayLike) -> _F: ...
def quat_derivative(q: ArrayLike, omega: ArrayLike) -> _F: ...
def quat_angular_velocity(q: ArrayLike, q_dot: ArrayLike) -> _F: ...
def quat_jacobian(q: ArrayLike) -> _F: ...
def quat_eta_dot(eta: ArrayLike, nu: ArrayLike) -> _F: ...
def quat_from_euler(theta: ArrayLike, canonical: bool = True) -> _F: ...
def quat_to_euler(q: ArrayLike) -> _F: ...
def quat_from_rotation(r: ArrayLike) -> _F: ...
def quat_product(q1: ArrayLike, q2: ArrayLike) -> _F: ...
def quat_canonical(q: ArrayLike) -> _F: ...
def quat_attitude_error(q: ArrayLike, q_d: ArrayLike) -> _F: ...
def quat_attitude_error_derivative(
    q_error: ArrayLike, omega: ArrayLike, omega_d: ArrayLike
) -> _F: ...
def ode_step(
    method_name: str,
    f: Callable[[float, _F], Any],
    t: float,
    x: ArrayLike,
    h: float,
    n_pos: int = 0,
    quaternion_index: int | None = None,
) -> _F: ...
def ode_integrate(
    method_name: str,
    f: Callable[[float, _F], Any],
    t0: float,
    x0: ArrayLike,
    h: float,
    n_steps: int,
    n_pos: int = 0,
    quaternion_index: int | None = None,
) -> _F: ...
def ode_solve_adaptive(
    f: Callable[[float, _F], Any],
    t0: float,
    x0: ArrayLike,
    t1: float,
    rtol: float = 1e-6,
    atol: float = 1e-9,
    quaternion_index: int | None = None,
) -> tuple[_F, dict[str, int]]: ...
def exp_map_update(q: ArrayLike, omega: ArrayLike, h: float) -> _F: ...

# --- rigid_body.rs ---------------------------------------------------------------------------
CORIOLIS_FORMS: list[str]

def rigid_body_new(mass: float, r_g: ArrayLike, inertia_cg: ArrayLike) -> tuple[_F, _F, _F]: ...
def rigid_body_from_inertia_co(
    mass: float, r_g: ArrayLike, inertia_co: ArrayLike
) -> tuple[_F, _F, _F]: ...
def rigid_body_coriolis(
    mass: float,
    r_g: ArrayLike,
    inertia_cg: ArrayLike,
    nu: ArrayLike,
    form_name: str = "sagatun_fossen",
) -> _F: ...
def rigid_body_coriolis_force(
    mass: float, r_g: ArrayLike, inertia_cg: ArrayLike, nu: ArrayLike
) -> _F: ...
def rigid_body_forces(
    mass: float, r_g: ArrayLike, inertia_cg: ArrayLike, nu: ArrayLike, nu_dot: ArrayLike
) -> _F: ...
def rigid_body_kinetic_energy(
    mass: float, r_g: ArrayLike, inertia_cg: ArrayLike, nu: ArrayLike
) -> float: ...
def rigid_body_in_principal_axes(
    mass: float, r_g: ArrayLike, inertia_cg: ArrayLike
) -> tuple[_F, _F, _F]: ...
def rigid_body_diagonalising_origin(mass: float, r_g: ArrayLike, inertia_cg: ArrayLike) -> _F: ...
def rigid_body_at_point(
    mass: float, r_g: ArrayLike, inertia_cg: ArrayLike, r_p: ArrayLike
) -> _F: ...
def rigid_body_principal_axes(inertia: ArrayLike) -> tuple[_F, _F]: ...
def rigid_body_mass_matrix(mass: float, r_g: ArrayLike, inertia_co: ArrayLike) -> _F: ...
def rigid_body_coriolis_matrix(
    mass: float,
    r_g: ArrayLike,
    inertia_co: ArrayLike,
    nu: ArrayLike,
    form_name: str = "sagatun_fossen",
) -> _F: ...
def rigid_body_form_is_linear_velocity_independent(form_name: str) -> bool: ...
def rigid_body_inertia_from_radii_of_gyration(mass: float, radii: ArrayLike) -> _F: ...
def rigid_body_parallel_axis(mass: float, r_g: ArrayLike, inertia_cg: ArrayLike) -> _F: ...
def rigid_body_parallel_axis_inverse(mass: float, r_g: ArrayLike, inertia_co: ArrayLike) -> _F: ...
def system_matrix_to_co(m_p: ArrayLike, r_p: ArrayLike) -> _F: ...
def system_matrix_to_point(m_co: ArrayLike, r_p: ArrayLike) -> _F: ...
def rigid_body_forces_component_form(
    mass: float, r_g: ArrayLike, inertia_co: ArrayLike, nu: ArrayLike, nu_dot: ArrayLike
) -> _F: ...
def coriolis_from_mass_matrix(m: ArrayLike, nu: ArrayLike) -> _F: ...
def coriolis_from_mass_matrix_3dof(m: ArrayLike, nu: ArrayLike) -> _F: ...
def coriolis_force(m: ArrayLike, nu: ArrayLike) -> _F: ...
def coriolis_kinetic_energy(m: ArrayLike, nu: ArrayLike) -> float: ...

# --- hydrodynamics.rs ------------------------------------------------------------------------
DEFAULT_ASYMMETRY_TOLERANCE: float
HEAVE_DAMPING_RATIO: float
CYLINDER_DRAG_REYNOLDS_RANGE: tuple[float, float]

def added_mass_new(m_a: ArrayLike, asymmetry_tolerance: float | None = None) -> tuple[_F, _F]: ...
def added_mass_from_derivatives(derivatives: ArrayLike) -> _F: ...
def added_mass_from_diagonal_derivatives(derivatives: ArrayLike) -> _F: ...
def added_mass_coriolis(
    m_a: ArrayLike,
    nu_r: ArrayLike,
    option: str = "full",
    asymmetry_tolerance: float | None = None,
) -> _F: ...
def added_mass_coriolis_force(
    m_a: ArrayLike, nu_r: ArrayLike, asymmetry_tolerance: float | None = None
) -> _F: ...
def added_mass_forces(
    m_a: ArrayLike,
    nu_r: ArrayLike,
    nu_r_dot: ArrayLike,
    asymmetry_tolerance: float | None = None,
) -> _F: ...
def added_mass_kinetic_energy(
    m_a: ArrayLike, nu_r: ArrayLike, asymmetry_tolerance: float | None = None
) -> float: ...
def added_mass_move(
    m_a: ArrayLike, r_p: ArrayLike, to_co: bool, asymmetry_tolerance: float | None = None
) -> _F: ...
def added_mass_sphere(radius: float, water_density: float | None = None) -> _F: ...
def added_mass_cylinder(
    mass: float, radius: float, length: float, water_density: float | None = None
) -> _F: ...
def added_mass_coriolis_without_munk(c_a: ArrayLike) -> _F: ...
def added_mass_kirchhoff_component_form(
    derivatives: ArrayLike, nu: ArrayLike, nu_dot: ArrayLike
) -> _F: ...
def damping_check_dissipative(d: ArrayLike) -> None: ...
def damping_linear_from_derivatives(derivatives: ArrayLike) -> _F: ...
def damping_about_origin(d_p: ArrayLike, r: ArrayLike) -> _F: ...
def damping_from_time_constants_floating(
    t_126: ArrayLike,
    zeta_45: ArrayLike,
    m_rb: ArrayLike,
    m_a: ArrayLike,
    g: ArrayLike,
    heave_damping_ratio: float | None = None,
) -> _F: ...
def damping_from_time_constants_submerged(
    t_126: ArrayLike,
    zeta_45: ArrayLike,
    m_rb: ArrayLike,
    m_a: ArrayLike,
    weight: float,
    r_g: ArrayLike,
    r_b: ArrayLike,
) -> _F: ...
def damping_quadratic_matrix(derivatives: ArrayLike, nu_r: ArrayLike) -> _F: ...
def damping_quadratic(derivatives: ArrayLike, nu_r: ArrayLike) -> _F: ...
def damping_mimo_new(matrices: ArrayLike, by_velocity: bool = False) -> tuple[_F, _F]: ...
def damping_mimo_matrix(d_n: ArrayLike, nu_r: ArrayLike) -> _F: ...
def damping_mimo(d_n: ArrayLike, nu_r: ArrayLike) -> _F: ...
def damping_mimo_from_diagonal(derivatives: ArrayLike) -> _F: ...
def damping_maneuvering_matrix(coefficients: ArrayLike, nu: ArrayLike) -> _F: ...
def damping_maneuvering(coefficients: ArrayLike, nu: ArrayLike) -> _F: ...
def damping_maneuvering_to_mimo(coefficients: ArrayLike) -> _F: ...
def damping_reynolds_number(
    speed: float, length: float, kinematic_viscosity: float | None = None
) -> float: ...
def damping_cylinder_drag_coefficient(reynolds: float) -> float: ...
def damping_morison_drag(
    water_density: float, drag_coefficient: float, area: float, speed: float
) -> float: ...
def morison_member_check(
    position: ArrayLike,
    axis: ArrayLike,
    diameter: float,
    length: float,
    drag_coefficient: float | None = None,
) -> None: ...
def morison_member_cross_flow_velocity(
    position: ArrayLike,
    axis: ArrayLike,
    diameter: float,
    length: float,
    drag_coefficient: float | None,
    nu_r: ArrayLike,
) -> _F: ...
def morison_member_force(
    position: ArrayLike,
    axis: ArrayLike,
    diameter: float,
    length: float,
    drag_coefficient: float | None,
    nu_r: ArrayLike,
    water_density: float | None = None,
    kinematic_viscosity: float | None = None,
) -> _F: ...

# --- hydrostatics.rs -------------------------------------------------------------------------
def restoring_rotation(
    weight: float, buoyancy: float, r: ArrayLike, r_g: ArrayLike, r_b: ArrayLike
) -> _F: ...
def restoring_euler(
    weight: float, buoyancy: float, angles: ArrayLike, r_g: ArrayLike, r_b: ArrayLike
) -> _F: ...
def restoring_parameters(weight: float, buoyancy: float, r_g: ArrayLike, r_b: ArrayLike) -> _F: ...
def restoring_regressor(r: ArrayLike) -> _F: ...
def submerged_restoring_matrix(
    weight: float, buoyancy: float, r_g: ArrayLike, r_b: ArrayLike
) -> _F: ...
def submerged_body_from_mass_and_volume(
    mass: float,
    volume: float,
    r_g: ArrayLike,
    r_b: ArrayLike,
    water_density: float | None = None,
    gravity: float | None = None,
) -> tuple[float, float]: ...
def floating_restoring_matrix(
    volume: float,
    waterplane_area: float,
    gm_t: float,
    gm_l: float,
    lcf: float,
    r_p: ArrayLike | None = None,
    water_density: float | None = None,
    gravity: float | None = None,
) -> _F: ...
def floating_restoring(
    volume: float,
    waterplane_area: float,
    gm_t: float,
    gm_l: float,
    lcf: float,
    eta: ArrayLike,
    water_density: float | None = None,
    gravity: float | None = None,
) -> _F: ...
def floating_check(
    volume: float, waterplane_area: float, gm_t: float, gm_l: float, lcf: float
) -> None: ...
def restoring_matrix_from_waterplane(
    volume: float,
    waterplane_area: float,
    first_moment: float,
    i_t: float,
    i_l: float,
    bg_z: float,
    water_density: float | None = None,
    gravity: float | None = None,
) -> _F: ...
def metacentric_radius(moment_of_area: float, volume: float) -> float: ...
def metacentric_height(kb: float, bm: float, kg: float) -> float: ...
def rectangular_waterplane_moments(length: float, beam: float) -> tuple[float, float]: ...
def check_metacentric_stability(gm: float, gm_min: float, axis: str = "transverse") -> float: ...
def gm_surfaced_to_submerged(
    moment_of_area: float,
    volume: float,
    depth: float,
    draft: float,
    z_b_surface: float,
    z_b_submerged: float,
    z_g: float,
) -> tuple[float, float, float]: ...

# --- thrusters.rs ----------------------------------------------------------------------------
MAX_THRUSTERS: int

def thruster_column(position: ArrayLike, direction: ArrayLike) -> _F: ...
def thruster_direction_from_angles(azimuth: float, elevation: float) -> _F: ...
def thrusters_configuration_matrix(positions: ArrayLike, directions: ArrayLike) -> _F: ...
def thrusters_configuration_matrix_3dof(kinds: Any, l_x: ArrayLike, l_y: ArrayLike) -> _F: ...
def thrusters_reduce_to_3dof(b: ArrayLike) -> _F: ...
def thrusters_from_3dof(b3: ArrayLike, k: ArrayLike | None = None) -> _F: ...
def thrusters_matrix_bk(b: ArrayLike, k: ArrayLike | None = None) -> _F: ...
def thrusters_tau(b: ArrayLike, u: ArrayLike, k: ArrayLike | None = None) -> _F: ...
def thrusters_allocation(
    b: ArrayLike,
    k: ArrayLike | None = None,
    w: ArrayLike | None = None,
    rcond: float | None = None,
) -> dict[str, Any]: ...
def thrusters_allocate(
    b: ArrayLike,
    tau: ArrayLike,
    k: ArrayLike | None = None,
    w: ArrayLike | None = None,
    rcond: float | None = None,
    exact: bool = False,
) -> tuple[_F, _F]: ...
def thrusters_odin() -> tuple[_F, _F]: ...
def thrusters_phantom_s3() -> tuple[_F, _F]: ...

# --- current.rs ------------------------------------------------------------------------------
def current_velocity_ned(speed: float, direction: float, vertical: float = 0.0) -> _F: ...
def current_velocity_body(r: ArrayLike, v_c_ned: ArrayLike) -> _F: ...
def current_relative_velocity(nu: ArrayLike, r: ArrayLike, v_c_ned: ArrayLike) -> _F: ...
def current_acceleration(nu: ArrayLike, r: ArrayLike, v_c_ned: ArrayLike) -> _F: ...
def current_disturbance_regressor(r: ArrayLike) -> _F: ...
def current_persistent_regressor_body(r: ArrayLike) -> _F: ...
def current_persistent_regressor_ned(r: ArrayLike) -> _F: ...
def gauss_markov_check(
    mu: float,
    sigma: float,
    mean: float,
    lower: float,
    upper: float,
    limiter: str = "reverse",
    method: str = "exact",
) -> tuple[float, float]: ...
def gauss_markov_coefficients(
    params: tuple[float, float, float, float, float, str, str], h: float
) -> tuple[float, float]: ...
def gauss_markov_autocovariance(
    params: tuple[float, float, float, float, float, str, str], tau: ArrayLike
) -> _F: ...
def gauss_markov_simulate(
    params: tuple[float, float, float, float, float, str, str],
    t: ArrayLike,
    x0: float,
    seed: int,
) -> _F: ...
def gauss_markov_current_simulate(
    speed: tuple[float, float, float, float, float, str, str],
    direction: tuple[float, float, float, float, float, str, str],
    vertical: tuple[float, float, float, float, float, str, str],
    initial: ArrayLike,
    t: ArrayLike,
    seed: int,
) -> _F: ...
def power_law_profile(depth: float, exponent: float, z: ArrayLike) -> tuple[_F, _F]: ...
def depth_scaled_current(
    speed: float, direction: float, vertical: float, depth: float, exponent: float, z: ArrayLike
) -> tuple[_F, _F]: ...
def tabulated_profile(
    depth: ArrayLike, speed: ArrayLike, direction: ArrayLike, z: ArrayLike
) -> tuple[_F, _F]: ...
def current_series(
    time: ArrayLike, speed: ArrayLike, direction: ArrayLike, vertical: ArrayLike, t: ArrayLike
) -> tuple[_F, _F]: ...
def current_acceleration_varying(
    nu: ArrayLike, r: ArrayLike, v_c_ned: ArrayLike, v_c_ned_dot: ArrayLike
) -> _F: ...

@final
class Simulator:
    """Fixed-step simulator of a Craft or a model (see ``marine_dynamics.Simulator``)."""

    def __new__(
        cls,
        craft: _Model,
        dt: float,
        method: str = "rk4",
        attitude: str = "euler",
        load: Load | None = None,
    ) -> Simulator: ...
    @property
    def load(self) -> Load | None: ...
    @property
    def dt(self) -> float: ...
    @property
    def method(self) -> str: ...
    @property
    def attitude(self) -> str: ...
    @property
    def n_x(self) -> int: ...
    @property
    def n_u(self) -> int: ...
    @property
    def state_names(self) -> list[str]: ...
    @property
    def input_names(self) -> list[str]: ...
    @property
    def craft(self) -> _Model: ...
    @property
    def model(self) -> _Model: ...
    def step(self, x: ArrayLike, u: ArrayLike, t: float = 0.0) -> _F: ...
    def rhs(self, t: float, x: ArrayLike, u: ArrayLike) -> _F: ...
    def simulate(self, x0: ArrayLike, inputs: ArrayLike, t0: float = 0.0) -> _F: ...
    def simulate_batch(self, x0: ArrayLike, inputs: ArrayLike, t0: float = 0.0) -> _F: ...

# --- environmental.rs ------------------------------------------------------------------------
@final
class Load:
    """A sum of environmental loads on a 6-DOF model (see ``marine_dynamics.environmental``)."""

    @staticmethod
    def earth_fixed(force: ArrayLike, moment: ArrayLike | None = None) -> Load: ...
    @staticmethod
    def morison(
        sea: Sea,
        members: list[tuple[Any, ...]],
        excess: bool = False,
        water_density: float | None = None,
        kinematic_viscosity: float | None = None,
        current_speed: float = ...,
        current_direction: float = ...,
        recipe: tuple[Any, ...] | None = None,
    ) -> Load: ...
    @staticmethod
    def wind(
        model: str,
        parameters: Sequence[float],
        speed: float,
        direction: float,
        ship_type: str | int | None = None,
        gust: tuple[str, float, float] | None = None,
        gust_range: tuple[float, float] = ...,
        harmonics_: int = ...,
        seed: int = ...,
        air_density: float = ...,
        recipe: tuple[Any, ...] | None = None,
    ) -> Load: ...
    def __add__(self, other: Load, /) -> Load: ...
    def __radd__(self, other: Load, /) -> Load: ...
    def __len__(self) -> int: ...

def load_sum(loads: Sequence[Load]) -> Load: ...
def _unpicklable_load(repr: str) -> Load: ...

# --- hydro_functions.rs ----------------------------------------------------------------------
def spheroid_mass(a: float, b: float, water_density: float | None = None) -> float: ...
def spheroid_rigid_body(
    a: float, b: float, nu2: ArrayLike, r_bg: ArrayLike, water_density: float | None = None
) -> tuple[_F, _F]: ...
def lamb_k_factors(a: float, b: float) -> tuple[float, float, float, float]: ...
def spheroid_added_mass(
    a: float, b: float, r44: float = 0.0, water_density: float | None = None
) -> _F: ...
def added_mass_surge(mass: float, length: float, water_density: float | None = None) -> float: ...
def hoerner(beam: float, draft: float) -> float: ...
def cylinder_drag_2d(reynolds: float, slenderness: float) -> float: ...
def cross_flow_drag(
    length: float,
    beam: float,
    draft: float,
    nu_r: ArrayLike,
    model: str | float,
    water_density: float | None = None,
    kinematic_viscosity: float | None = None,
) -> _F: ...
def cross_flow_modulus_coefficients(
    length: float, section: float, water_density: float | None = None
) -> tuple[float, float, float, float, float, float, float, float]: ...
def lift_drag_coefficients(
    span: float, area: float, cd0: float, alpha: float, sigma: float = 0.0
) -> tuple[float, float]: ...
def lift_drag_force(
    span: float,
    area: float,
    cd0: float,
    alpha: float,
    u_r: float,
    sigma: float = 0.0,
    water_density: float | None = None,
) -> _F: ...
def ittc57_friction_coefficient(reynolds: float) -> float: ...
def ittc_surge_resistance(
    u_r: float,
    length: float,
    wetted_surface: float,
    form_factor: float,
    residual: float,
    water_density: float | None = None,
    kinematic_viscosity: float | None = None,
) -> float: ...
def modified_ittc_friction_coefficient(
    u_r: float,
    u_r_max: float,
    length: float,
    wetted_surface: float,
    frontal_area: float,
    current_coefficient: float,
    alpha: float,
    kinematic_viscosity: float | None = None,
) -> float: ...
def surge_damping(
    u_r: float,
    mass: float,
    wetted_surface: float,
    length: float,
    t1: float,
    u_max: float | None = None,
    thrust_max: float | None = None,
    water_density: float | None = None,
    kinematic_viscosity: float | None = None,
) -> tuple[float, float, float]: ...
def wageningen(
    j: float, pitch_ratio: float, area_ratio: float, blades: float
) -> tuple[float, float]: ...
def vessel_periods(
    w: ArrayLike, m_rb: ArrayLike, a_w: ArrayLike, b_w: ArrayLike, c: ArrayLike
) -> tuple[_F, _F, _F, _F]: ...
def vessel_periods_coupled(
    w: ArrayLike, m_rb: ArrayLike, a_w: ArrayLike, b_w: ArrayLike, c: ArrayLike
) -> tuple[_F, _F, _F, _F]: ...
def modal_from_mdg(m: ArrayLike, d: ArrayLike, g: ArrayLike) -> tuple[_F, _F, _F]: ...

# --- models (crates/marine-py/src/model.rs, models/) -----------------------------------------
# <generated: models> (python/tools/gen_stubs.py; edit the model table, not this block)

@disjoint_base
class Model:
    """The base class of every model: ``x_dot = f(t, x, u)`` with names, units, roles and limits.

    Every class of ``marine_dynamics.models`` and :class:`Craft` is a subclass; a
    :class:`Simulator`, the trials, trim and linearisation accept any ``Model``. Immutable;
    pickles exactly (``pickle.loads(pickle.dumps(m))`` has the same ``repr`` and derivative).
    """

    def derivative(
        self, x: ArrayLike, u: ArrayLike, t: float = 0.0, w: ArrayLike | None = None
    ) -> _F:
        """``x_dot = f(t, x, u, w)``; the attitude form is picked by ``len(x)``; every value finite.

        ``w = [X, Y, Z, K, M, N]`` (N, N m, in ``{b}`` about the CO; ``None`` for none) is an
        external generalised force (waves, a tether, contact): ``M nu_dot + C + D + g = tau + w``.
        A model without the degree of freedom a component acts on refuses it (``MarineError``
        naming ``w``, e.g. a heave force on a surge-sway-yaw ship).

        A shaft command above ``unit_checks.SHAFT_FACTOR`` times its limit is reported
        (:class:`MarineWarning` by default, see :mod:`marine_dynamics.unit_checks`)."""
    def _derivative_unchecked(self, x: ArrayLike, u: ArrayLike, t: float = 0.0) -> _F:
        """``derivative`` without the shaft-command unit check (the ``mss`` layer's units)."""
    def vessel_terms(self, x: ArrayLike, u: ArrayLike, t: float = 0.0) -> dict[str, _F]:
        """``M``, ``M^-1`` and the force terms (``coriolis``, ``damping``, ``restoring``,
        ``actuator``, ``current_inertia``, ``net = M nu_dot``) of a 6-DOF model at ``(t, x, u)``."""
    @property
    def water_density(self) -> float:
        """The water density (kg/m^3) of a 6-DOF vessel's environment (``AttributeError`` for
        a model without one)."""
    @property
    def gravity(self) -> float:
        """The gravity (m/s^2) of a 6-DOF vessel's environment."""
    @property
    def current(self) -> tuple[float, float, float]:
        """``(speed, direction, vertical)`` of a 6-DOF vessel's current (m/s, rad, m/s)."""
    @property
    def n_x(self) -> int:
        """The number of states of the default (first) form."""
    @property
    def n_u(self) -> int:
        """The number of inputs."""
    @property
    def attitude_forms(self) -> list[str]:
        """The forms, default first: ``"euler"``, ``"quaternion"``, ``"maneuvering"``."""
    @property
    def state_names(self) -> list[str]:
        """The state names of the default form."""
    @property
    def state_units(self) -> list[str]:
        """The SI units of the states of the default form."""
    def form_state_names(self, attitude: str) -> list[str]:
        """The state names of the form ``attitude``."""
    @property
    def quaternion_state_names(self) -> list[str]:
        """The state names of the quaternion form (``AttributeError`` without one)."""
    @property
    def maneuvering_state_names(self) -> list[str]:
        """The state names of the maneuvering form (``AttributeError`` without one)."""
    @property
    def input_names(self) -> list[str]:
        """The input names."""
    @property
    def input_units(self) -> list[str]:
        """The SI units of the inputs."""
    @property
    def input_bounds(self) -> list[tuple[float, float]]:
        """``(min, max)`` of each input (``-inf``/``inf`` where none)."""
    @property
    def input_signs(self) -> list[int]:
        """The sign of the rate a positive value of each input produces (0 where none)."""
    @property
    def input_yaw_signs(self) -> list[int]:
        """The yaw-rate sign of each input that steers by thrust (0 for the others)."""
    @property
    def state_roles(self) -> list[str | None]:
        """The role of each state (``"psi"``, ``"r"``, ``"rudder"``, ...; ``None`` for none)."""
    @property
    def input_roles(self) -> list[str | None]:
        """The role of each input (``"rudder"``, ``"stern_plane"``, ``"shaft"``, ``"X"``...)."""
    @property
    def roles(self) -> dict[str, dict[str, int]]:
        """``{"states": {role: index}, "inputs": {role: index}}`` (first index of each role)."""
    @property
    def shaft_inputs(self) -> list[tuple[int, float]]:
        """``(index, limit in rad/s)`` of each shaft-speed input the rpm-for-rad/s check watches."""
    @property
    def model_name(self) -> str:
        """The model's family name in the core registry (``"remus100"``, ``"norrbin"``, ...)."""

# Remus100: euler (12 states, 3 inputs), quaternion (13 states, 3 inputs)
@final
class Remus100(Model):
    """The REMUS 100 AUV (see ``marine_dynamics.models.remus100``); immutable, pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
        kinematic_viscosity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
    ) -> Remus100: ...
    def saturate(self, u: ArrayLike) -> _F:
        """``u`` clipped to the input limits, shape (3,)."""
    def speed(self, x: ArrayLike) -> float:
        """The speed ``U = |[u, v, w]|`` (m/s) of a 12- or 13-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    @property
    def input_limits(self) -> tuple[float, float]:
        """``(delta_max, n_max)`` (rad, rad/s)."""
    @property
    def weight(self) -> float:
        """``W = B`` (N)."""
    @property
    def kinematic_viscosity(self) -> float:
        """``ν`` (m²/s) of the environment."""

# Remus100Prestero: euler (12 states, 3 inputs), quaternion (13 states, 3 inputs)
@final
class Remus100Prestero(Model):
    """REMUS 100 with Prestero's coefficients (``marine_dynamics.models.remus100_prestero``)."""

    def __new__(
        cls,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
        coefficients: str = "adjusted",
    ) -> Remus100Prestero: ...
    def straight_running_speed(self, thrust: float) -> float:
        """``sqrt(thrust / -X_uu)`` (m/s)."""
    def speed(self, x: ArrayLike) -> float:
        """The speed ``U = |[u, v, w]|`` (m/s) of a 12- or 13-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    @property
    def mass_weight_buoyancy(self) -> tuple[float, float, float]:
        """``(m, W, B)`` in kg, N, N."""

# NpsAuv: euler (17 states, 5 inputs), quaternion (18 states, 5 inputs)
@final
class NpsAuv(Model):
    """The NPS AUV II (see ``marine_dynamics.models.npsauv``); immutable, pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
    ) -> NpsAuv: ...
    def pitch_yaw_input_matrix(self) -> _F:
        """MSS's ``B_delta``, shape (2, 4)."""
    def saturate(self, delta: ArrayLike) -> _F:
        """Actuator values clipped to the limits, shape (5,)."""
    @property
    def actuator_limits(self) -> _F:
        """``[20 deg x 4 (rad), 1500 rpm (rad/s)]``."""
    def speed(self, x: ArrayLike) -> float:
        """The speed ``U = |[u, v, w]|`` (m/s) of a 17- or 18-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    @property
    def actuator_time_constant(self) -> float:
        """The actuator time constant, 0.1 s."""

# Torpedo: euler (17 states, 5 inputs), quaternion (18 states, 5 inputs)
@final
class Torpedo(Model):
    """The torpedo AUV with four fins (see ``marine_dynamics.models.torpedo``); pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
        fins: ArrayLike | None = None,
        fin_time_constant: float = 0.1,
        fin_limit: float | None = None,
        shaft_time_constant: float = 0.1,
    ) -> Torpedo: ...
    @property
    def fins(self) -> _F:
        """Shape (4, 7): ``[area, cl_delta, drag_factor, x, y, z, roll_angle]`` per fin."""
    def speed(self, x: ArrayLike) -> float:
        """The speed over ground ``U = |[u, v, w]|`` (m/s) of a 17- or 18-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    @property
    def fin_servo(self) -> tuple[float, float]:
        """``(time_constant, limit)`` of the fin servos (s, rad)."""
    @property
    def shaft_dynamics(self) -> tuple[float, float]:
        """``(time_constant, n_max)`` of the shaft dynamics (s, rad/s)."""
    @property
    def weight(self) -> float:
        """``W = B`` (N)."""

# Otter: euler (14 states, 2 inputs), quaternion (15 states, 2 inputs)
@final
class Otter(Model):
    """The Otter USV (see ``marine_dynamics.models.otter``); immutable, pickles."""

    def __new__(
        cls,
        payload_mass: float = 25.0,
        payload_position: ArrayLike | None = None,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
        propeller_time_constant: float = 0.1,
    ) -> Otter: ...
    def input_matrix(self) -> _F:
        """MSS's ``B_prop``, shape (2, 2)."""
    @property
    def payload_position(self) -> _F: ...
    def speed(self, x: ArrayLike) -> float:
        """The speed ``U = |[u, v, w]|`` (m/s) of a 14- or 15-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    def restoring_matrix(self) -> _F:
        """The linear restoring matrix ``G``, shape (6, 6)."""
    @property
    def propeller_limits(self) -> tuple[float, float]:
        """``(n_min, n_max)`` (rad/s)."""
    @property
    def propeller_time_constant(self) -> float:
        """The propeller time constant (s)."""
    @property
    def payload_mass(self) -> float:
        """The payload mass (kg)."""
    @property
    def draft(self) -> float:
        """Draft ``T`` (m)."""

# Osv: euler (12 states, 6 inputs), quaternion (13 states, 6 inputs)
@final
class Osv(Model):
    """The offshore supply vessel (see ``marine_dynamics.models.osv``); immutable, pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
        *,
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
    ) -> Osv: ...
    def thrust(self, u: ArrayLike) -> _F:
        """``[X, Y, 0, 0, 0, N]`` (N, N m), shape (6,)."""
    @property
    def thruster_coefficients(self) -> _F:
        """``K_i = T_max,i / n_max,i^2``, shape (4,)."""
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    def damping_matrix(self) -> _F:
        """``D`` with ``D[0, 0] = 0``, shape (6, 6)."""
    def restoring_matrix(self) -> _F:
        """``G``, shape (6, 6)."""
    @property
    def mass(self) -> float:
        """The mass ``m`` (kg)."""
    @property
    def metacentric_heights(self) -> tuple[float, float]:
        """``(GM_T, GM_L)`` (m)."""

# Semisub: euler (12 states, 6 inputs), quaternion (13 states, 6 inputs)
@final
class Semisub(Model):
    """The semi-submersible rig (see ``marine_dynamics.models.semisub``); pickles."""

    def __new__(
        cls,
        mss_rig: bool = False,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
    ) -> Semisub: ...
    def centers(self) -> tuple[_F, _F]:
        """``(r_cg, r_cb)`` (m), shapes (3,)."""
    def metacentric_heights(self) -> tuple[float, float]:
        """``[GM_T, GM_L]`` (m)."""
    def natural_periods(self) -> tuple[float, float, float]:
        """MSS's periods ``(T_heave, T_roll, T_pitch)`` (s)."""
    def coupled_natural_periods(self) -> tuple[float, float, float]:
        """Undamped coupled periods ``(T_heave, T_roll, T_pitch)`` (s)."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    def rigid_body_mass_matrix(self) -> _F:
        """``M_RB``, shape (6, 6)."""
    def added_mass_matrix(self) -> _F:
        """``M_A``, shape (6, 6)."""
    def damping_matrix(self) -> _F:
        """``D``, shape (6, 6)."""
    def restoring_matrix(self) -> _F:
        """``G``, shape (6, 6)."""
    @property
    def displaced_volume(self) -> float:
        """The displaced volume ``∇`` (m³)."""

# Craft: euler (12 states, 6 inputs), quaternion (13 states, 6 inputs)
@final
class Craft(Model):
    """A marine craft built from its parts: rigid body, added mass, damping, restoring, environment.

    ``M nu_dot + C(nu) nu + D(nu_r) nu_r + g(eta) = tau`` with ``nu_r = nu - nu_c``; SI units.
    Build it from TOML (:meth:`from_toml`, :meth:`from_toml_str`), a dict (:meth:`from_dict`) or
    JSON (:meth:`from_json`); unknown fields and invalid values raise ``MarineError`` naming the
    section and field. Craft objects are immutable, pickle and copy.
    """

    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> Craft:
        """Read and build a craft from a TOML file."""
    @staticmethod
    def from_toml_str(text: str) -> Craft:
        """Build a craft from TOML text."""
    @staticmethod
    def from_json(text: str) -> Craft:
        """Build a craft from JSON text."""
    @staticmethod
    def from_dict(d: dict[str, Any]) -> Craft:
        """Build a craft from a dict with the structure of the TOML file."""
    def to_dict(self) -> dict[str, Any]:
        """The configuration as a dict (``Craft.from_dict(c.to_dict())`` is the same craft)."""
    def to_json(self) -> str:
        """The configuration as JSON text."""
    def to_toml(self) -> str:
        """The configuration as TOML text."""
    @property
    def name(self) -> str | None:
        """The ``name`` field of the configuration."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6) (kg, kg m, kg m^2)."""
    def mass_matrix_inverse(self) -> _F:
        """``M^-1``, shape (6, 6), computed once when the craft was built."""
    def coriolis(self, nu: ArrayLike) -> _F:
        """``C(nu) = C_RB(nu) + C_A(nu)``, shape (6, 6); skew-symmetric."""
    def damping(self, nu_r: ArrayLike) -> _F:
        """``D(nu_r) = D + D_n(nu_r)``, shape (6, 6)."""
    def restoring(self, eta: ArrayLike) -> _F:
        """``g(eta)`` (N, N m), shape (6,); ``eta`` of shape (6,) or (7,) (quaternion)."""
    def kinetic_energy(self, nu: ArrayLike) -> float:
        """``1/2 nu^T M nu`` (J)."""
    def acceleration(self, eta: ArrayLike, nu: ArrayLike, tau: ArrayLike) -> _F:
        """``nu_dot`` (m/s^2, rad/s^2) under the total generalised force ``tau``, with current."""
    def derivative(
        self, x: ArrayLike, tau: ArrayLike, t: float = 0.0, w: ArrayLike | None = None
    ) -> _F:
        """``x_dot`` for ``x = [eta; nu]``, shape (12,) (Euler) or (13,) (quaternion), under
        ``tau + w``."""

# Dsrv: euler (5 states, 1 inputs)
@final
class Dsrv(Model):
    """The DSRV in the pitch plane (see ``marine_dynamics.models.dsrv``); immutable, pickles."""

    def __new__(cls, cruise_speed: float = 4.11) -> Dsrv: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(U0^2 + w^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The 2x2 mass matrix (non-dimensional, as MSS)."""
    @property
    def cruise_speed(self) -> float:
        """The cruise speed ``U0`` (m/s)."""
    @property
    def input_limit(self) -> float:
        """The stern-plane limit, 30 deg (rad)."""

# Supply: euler (6 states, 3 inputs)
@final
class Supply(Model):
    """The supply vessel DP model (see ``marine_dynamics.models.supply``); pickles."""

    def __new__(
        cls,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
    ) -> Supply: ...
    def linear_system(self, psi: float) -> tuple[_F, _F]:
        """``(A, B)`` of ``x_dot = A(psi) x + B tau``, shapes (6, 6) and (6, 3)."""
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The mass matrix ``M``, shape (3, 3)."""
    def damping_matrix(self) -> _F:
        """The damping matrix ``D``, shape (3, 3)."""
    @property
    def length(self) -> float:
        """The length ``L`` (m)."""
    @property
    def mass(self) -> float:
        """The mass ``m`` (kg)."""

# SupplyPropelled: euler (12 states, 6 inputs)
@final
class SupplyPropelled(Model):
    """The supply vessel with six propellers (see ``marine_dynamics.models.supply_propelled``)."""

    def __new__(
        cls,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
    ) -> SupplyPropelled: ...
    def thrust(self, n: ArrayLike) -> _F:
        """``tau = B K (n |n|)`` (N, N, N m) for shaft speeds ``n`` (rad/s)."""
    @property
    def shaft_limits(self) -> _F: ...
    @property
    def vessel(self) -> Supply: ...
    def thrust_matrix(self) -> _F:
        """``B K``, shape (3, 6)."""

# Clarke83: euler (6 states, 2 inputs)
@final
class Clarke83(Model):
    """The Clarke (1983) linear maneuvering model (see ``marine_dynamics.models.clarke83``)."""

    def __new__(
        cls,
        length: float,
        beam: float,
        draft: float,
        block_coefficient: float,
        r66: float,
        xg: float,
        t_surge: float | None = None,
        rudder_area: float | None = None,
        rudder_lift_slope: float | None = None,
        rudder_x: float | None = None,
        water_density: float | None = None,
    ) -> Clarke83: ...
    def damping_matrix(self, speed: float) -> _F:
        """``N(U)`` at the speed ``U`` (m/s), shape (3, 3)."""
    def rudder_force(self, speed: float, delta: float) -> _F:
        """The rudder force ``[0, Y, N]`` (N, N m) at speed ``U`` (m/s) and rudder angle (rad)."""
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The mass matrix ``M``, shape (3, 3)."""
    @property
    def length(self) -> float:
        """The length ``L`` (m)."""
    @property
    def mass(self) -> float:
        """The mass ``m`` (kg)."""

# Mariner: euler (7 states, 1 inputs)
@final
class Mariner(Model):
    """The Mariner-class cargo ship (see ``marine_dynamics.models.mariner``); pickles."""

    def __new__(cls, u0: float = 7.7175) -> Mariner: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix_prime(self) -> _F:
        """The non-dimensional mass matrix, shape (3, 3)."""
    @property
    def nominal_speed(self) -> float:
        """The nominal speed ``U0`` (m/s)."""
    @property
    def length(self) -> float:
        """The length ``L`` (m)."""
    @property
    def max_rudder_angle(self) -> float:
        """The rudder limit (rad)."""
    @property
    def max_rudder_rate(self) -> float:
        """The rudder rate limit (rad/s)."""
    @property
    def rudder_time_constant(self) -> float:
        """The rudder servo time constant (s)."""

# Container: euler (10 states, 2 inputs)
@final
class Container(Model):
    """The Son & Nomoto container ship (see ``marine_dynamics.models.container``); pickles."""

    def __new__(
        cls,
        gravity: float | None = None,
    ) -> Container: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix_prime(self) -> _F:
        """The non-dimensional sway-roll-yaw mass matrix, shape (3, 3)."""
    @property
    def gravity(self) -> float:
        """The gravity ``g`` (m/s²)."""
    @property
    def length(self) -> float:
        """The length ``L`` (m)."""
    @property
    def max_rudder_angle(self) -> float:
        """The rudder limit (rad)."""
    @property
    def max_rudder_rate(self) -> float:
        """The rudder rate limit (rad/s)."""
    @property
    def max_shaft_speed(self) -> float:
        """The shaft-speed limit (rad/s)."""

# LinearContainer: euler (9 states, 1 inputs)
@final
class LinearContainer(Model):
    """MSS ``Lcontainer`` (see ``marine_dynamics.models.linear_container``); pickles."""

    def __new__(cls, u0: float = 7.0) -> LinearContainer: ...
    def speed(self, v: float) -> float:
        """``U = sqrt(U0^2 + v^2)`` (m/s)."""
    def system_matrices(self) -> tuple[_F, _F, _F]:
        """``(A_nu, A_eta, b)``: ``nu_dot = A_nu nu + A_eta eta + b delta`` at ``v = 0``."""
    def prime_matrices(self) -> tuple[_F, _F, _F, _F]:
        """``(M', N', G', b')`` of MSS Lcontainer."""
    @property
    def nominal_speed(self) -> float:
        """The nominal speed ``U0`` (m/s)."""
    @property
    def max_rudder_angle(self) -> float:
        """The rudder limit (rad)."""
    @property
    def max_rudder_rate(self) -> float:
        """The rudder rate limit (rad/s)."""

# Tanker: euler (8 states, 2 inputs)
@final
class Tanker(Model):
    """The Van Berlekom & Goddard tanker (see ``marine_dynamics.models.tanker``); pickles."""

    def __new__(cls, water_depth: float = ...) -> Tanker: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    @property
    def water_depth(self) -> float:
        """The water depth ``h`` (m; ``inf`` for deep water)."""
    @property
    def depth_parameter(self) -> float:
        """``z = T / (h - T)`` (0 in deep water)."""
    @property
    def length(self) -> float:
        """The length ``L`` (m)."""
    @property
    def draft(self) -> float:
        """The draft ``T`` (m)."""
    @property
    def max_rudder_angle(self) -> float:
        """The rudder limit (rad)."""
    @property
    def max_rudder_rate(self) -> float:
        """The rudder rate limit (rad/s)."""
    @property
    def max_shaft_speed(self) -> float:
        """The shaft-speed limit (rad/s)."""

# NavalVessel: euler (8 states, 4 inputs)
@final
class NavalVessel(Model):
    """The naval vessel (see ``marine_dynamics.models.navalvessel``); pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
    ) -> NavalVessel: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The 4x4 mass matrix in the order ``[u, v, p, r]``."""
    @property
    def mass(self) -> float:
        """``m = rho * 357 m^3`` (kg)."""
    @property
    def water_density(self) -> float:
        """The water density ``ρ`` (kg/m³)."""
    @property
    def gravity(self) -> float:
        """The gravity ``g`` (m/s²)."""

# Norrbin: euler (5 states, 1 inputs), maneuvering (7 states, 1 inputs)
@final
class Norrbin(Model):
    """Norrbin's heading model (see ``marine_dynamics.models.frigate``, ``zeefakkel``)."""

    def __new__(
        cls,
        k: float,
        t: float,
        n1: float,
        n3: float,
        speed: float,
        max_rudder_angle: float,
        max_rudder_rate: float,
        rudder_time_constant: float = 1.0,
    ) -> Norrbin: ...
    @staticmethod
    def frigate(speed: float) -> Norrbin: ...
    @staticmethod
    def zeefakkel(speed: float) -> Norrbin: ...
    def acceleration(self, r: float, delta: float, d_r: float = 0.0) -> float:
        """``r_dot = (K delta + d_r - n3 r^3 - n1 r) / T`` (rad/s^2)."""
    def rudder_rate(self, delta: float, delta_c: float) -> float:
        """``delta_dot`` (rad/s) of the rudder servo."""
    def maneuvering_state(self, x: ArrayLike) -> _F:
        """``[x, y, psi, r, delta]`` -> ``[x, y, psi, U, 0, r, delta]`` (7 states unchanged)."""
    @property
    def speed(self) -> float:
        """The forward speed ``U`` (m/s)."""
    @property
    def gain(self) -> float:
        """The gain ``K`` (1/s)."""
    @property
    def time_constant(self) -> float:
        """The time constant ``T`` (s)."""
    @property
    def norrbin_coefficients(self) -> tuple[float, float]:
        """``(n1, n3)``."""
    @property
    def max_rudder_angle(self) -> float:
        """The rudder limit (rad)."""
    @property
    def max_rudder_rate(self) -> float:
        """The rudder rate limit (rad/s)."""
    @property
    def rudder_time_constant(self) -> float:
        """The rudder servo time constant (s)."""

# Every model the Simulator, the trials, trim and linearisation accept.
_Model = Model
# </generated: models>

# --- maneuvering.rs --------------------------------------------------------------------------
# Maneuvering trials (crates/marine-py/src/maneuvering.rs); layout = (x, y, psi, u, v, r,
# rudder, positive_rudder_to_starboard).
_Layout = tuple[int, int, int, int, int, int, int, bool]
_Series = tuple[_F, _F, _F]

def trial_turning_circle(
    model: _Model,
    x0: ArrayLike,
    layout: _Layout,
    length: float,
    dt: float,
    method: str,
    base_input: ArrayLike | None,
    rudder: float,
    t_execute: float,
    t_final: float,
) -> tuple[dict[str, Any], _Series]: ...
def trial_zigzag(
    model: _Model,
    x0: ArrayLike,
    layout: _Layout,
    length: float,
    dt: float,
    method: str,
    base_input: ArrayLike | None,
    rudder: float,
    heading: float,
    t_execute: float,
    t_final: float,
) -> tuple[dict[str, Any], _Series]: ...
def trial_pullout(
    model: _Model,
    x0: ArrayLike,
    layout: _Layout,
    length: float,
    dt: float,
    method: str,
    base_input: ArrayLike | None,
    rudder: float,
    t_release: float,
    t_final: float,
) -> tuple[dict[str, Any], _Series]: ...
def trial_spiral(
    model: _Model,
    x0: ArrayLike,
    layout: _Layout,
    length: float,
    dt: float,
    method: str,
    base_input: ArrayLike | None,
    rudders: ArrayLike,
    t_hold: float,
    t_average: float,
) -> tuple[_F, _Series]: ...
def trial_reverse_spiral(
    model: _Model,
    x0: ArrayLike,
    layout: _Layout,
    length: float,
    dt: float,
    method: str,
    base_input: ArrayLike | None,
    yaw_rates: ArrayLike,
    kp: float,
    ki: float,
    rudder_limit: float,
    t_hold: float,
    t_average: float,
) -> tuple[_F, _F, _Series]: ...
def trial_stopping(
    model: _Model,
    x0: ArrayLike,
    layout: _Layout,
    length: float,
    dt: float,
    method: str,
    base_input: ArrayLike | None,
    astern: ArrayLike,
    t_execute: float,
    t_final: float,
    stop_speed: float,
) -> tuple[dict[str, Any], _Series]: ...
def imo_check(
    length: float,
    speed: float,
    advance: float | None = None,
    tactical_diameter: float | None = None,
    initial_turning_distance: float | None = None,
    zigzag10_first: float | None = None,
    zigzag10_second: float | None = None,
    zigzag20_first: float | None = None,
    stopping_track_reach: float | None = None,
    stopping_lengths: float = 15.0,
) -> dict[str, Any]: ...
def imo_zigzag10_limits(l_over_v: float) -> tuple[float, float]: ...

# --- issue 14a: geodetic, QUEST, general quaternion product, small helpers ---------------------
def geodetic_llh_to_ecef(l: float, mu: float, h: float) -> tuple[float, float, float]: ...
def geodetic_ecef_to_llh(x: float, y: float, z: float) -> tuple[float, float, float]: ...
def geodetic_rotation_ned_to_ecef(l: float, mu: float) -> _F: ...
def geodetic_llh_to_flat(
    l: float, mu: float, h: float, l0: float, mu0: float, h_ref: float
) -> tuple[float, float, float]: ...
def geodetic_flat_to_llh(
    x: float, y: float, z: float, l0: float, mu0: float, h_ref: float
) -> tuple[float, float, float]: ...
def attitude_quest(w: ArrayLike, v: ArrayLike) -> _F: ...
def attitude_quest6dof(y: ArrayLike, mb: ArrayLike, rcamera: ArrayLike) -> tuple[_F, _F]: ...
def quat_hamilton_product(q1: ArrayLike, q2: ArrayLike) -> _F: ...
def damping_time_constant_from_natural_period(natural_period: float, zeta: float) -> float: ...
def vessel_parallel_rate(eta_p: ArrayLike, nu: ArrayLike) -> _F: ...

# --- issue 15 item 1: wave spectra, spreading, encounter (crates/marine-py/src/waves.rs) -------
@final
class WaveSpectrum:
    @staticmethod
    def bretschneider(a: float, b: float) -> WaveSpectrum: ...
    @staticmethod
    def pierson_moskowitz(wind_speed_20: float, gravity: float = ...) -> WaveSpectrum: ...
    @staticmethod
    def ittc_modal(hs: float, t0: float) -> WaveSpectrum: ...
    @staticmethod
    def ittc_mean(hs: float, t1: float) -> WaveSpectrum: ...
    @staticmethod
    def ittc_zero_crossing(hs: float, tz: float) -> WaveSpectrum: ...
    @staticmethod
    def jonswap_fetch(wind_speed_10: float, fetch: float, gravity: float = ...) -> WaveSpectrum: ...
    @staticmethod
    def jonswap(hs: float, omega0: float, gamma: float = ...) -> WaveSpectrum: ...
    @staticmethod
    def jonswap_dnv(hs: float, omega0: float) -> WaveSpectrum: ...
    @staticmethod
    def torsethaugen(hs: float, omega0: float, gravity: float = ...) -> WaveSpectrum: ...
    @staticmethod
    def from_mss(
        spectrum_type: int, parameters: ArrayLike, gravity: float = ...
    ) -> WaveSpectrum: ...
    def density(self, omega: ArrayLike) -> _F: ...
    def moment(self, k: int) -> float: ...
    def significant_height(self) -> float: ...
    def mean_period(self) -> float: ...
    def zero_crossing_period(self) -> float: ...
    @property
    def peak_frequency(self) -> float: ...
    @property
    def peak_period(self) -> float: ...
    @property
    def kind(self) -> str: ...
    @property
    def mss_type(self) -> int: ...

def spreading_density(kind: str, exponent: float, mu: ArrayLike) -> _F: ...
def encounter_frequency(omega: ArrayLike, speed: float, chi: float, gravity: float = ...) -> _F: ...
def wave_frequencies(omega_e: float, speed: float, chi: float, gravity: float = ...) -> _F: ...
def significant_height_from_wind(wind_speed: ArrayLike, gravity: float = ...) -> _F: ...
def wind_speed_from_significant_height(hs: ArrayLike, gravity: float = ...) -> _F: ...
def dnv_peak_enhancement(hs: float, omega0: float) -> float: ...

# issue 15 item 2: sea-state realisations, the linear wave-response model, eta_WF (sea.rs)
@final
class Sea:
    def __new__(
        cls,
        spectrum_type: int,
        parameters: ArrayLike,
        direction: float = ...,
        frequencies: int = ...,
        spreading: str | None = ...,
        exponent: float = ...,
        directions: int | None = ...,
        omega_range: tuple[float, float] | None = ...,
        depth: float = ...,
        seed: int = ...,
        gravity: float = ...,
    ) -> Sea: ...
    def elevation(self, t: ArrayLike, x: float = ..., y: float = ...) -> _F: ...
    def kinematics(self, t: ArrayLike, point: ArrayLike) -> tuple[_F, _F, _F, _F]: ...
    @property
    def components(self) -> _F: ...
    @property
    def omega_range(self) -> tuple[float, float]: ...
    @property
    def gravity(self) -> float: ...
    def variance(self) -> float: ...
    def significant_height(self) -> float: ...
    def __len__(self) -> int: ...

@final
class WaveResponse:
    def __new__(cls, omega0: float, lambda_: float, sigma: float) -> WaveResponse: ...
    @staticmethod
    def fit(
        spectrum_type: int,
        parameters: ArrayLike,
        omega0: float | None = ...,
        omega_max: float | None = ...,
        gravity: float = ...,
    ) -> WaveResponse: ...
    @property
    def omega0(self) -> float: ...
    @property
    def lambda_(self) -> float: ...
    @property
    def sigma(self) -> float: ...
    @property
    def gain(self) -> float: ...
    def variance(self) -> float: ...
    def magnitude_squared(self, omega: ArrayLike) -> _F: ...
    def state_space(self) -> tuple[_F, _F]: ...
    def simulate(self, n: int, dt: float, seed: int = ..., stationary: bool = ...) -> _F: ...

def wave_frequency_motion(
    responses: WaveResponse | list[WaveResponse],
    gains: ArrayLike,
    dt: float,
    n: int,
    seed: int = ...,
    stationary: bool = ...,
) -> _F: ...

# --- issue 15 item 3: wave loads, Morison and Froude-Krylov (crates/marine-py/src/wave_loads.rs)
def wave_loads_morison(
    position: ArrayLike,
    axis: ArrayLike,
    diameter: float,
    length: float,
    drag_coefficient: float | None,
    added_mass_coefficient: float,
    order: int,
    segments: int,
    t: ArrayLike,
    eta: ArrayLike,
    nu: ArrayLike,
    waves: ArrayLike,
    depth: float = ...,
    excess: bool = ...,
    water_density: float | None = ...,
    gravity: float | None = ...,
    kinematic_viscosity: float | None = ...,
    current_speed: float = ...,
    current_direction: float = ...,
) -> _F: ...
def wave_loads_morison_added_mass(
    position: ArrayLike,
    axis: ArrayLike,
    diameter: float,
    length: float,
    added_mass_coefficient: float,
    order: int,
    segments: int,
    eta: ArrayLike,
    water_density: float | None = ...,
) -> _F: ...
def wave_loads_body_check(
    kind: str,
    centre: ArrayLike,
    dimensions: ArrayLike,
    order: int = ...,
    segments: int = ...,
    angles: int = ...,
) -> None: ...
def wave_loads_froude_krylov(
    kind: str,
    centre: ArrayLike,
    dimensions: ArrayLike,
    order: int,
    segments: int,
    angles: int,
    t: ArrayLike,
    eta: ArrayLike,
    waves: ArrayLike,
    depth: float = ...,
    water_density: float | None = ...,
    gravity: float | None = ...,
) -> _F: ...

# wind (issue 15 item 4)
AIR_DENSITY: float
MSS_AIR_DENSITY: float
WIND_SHIP_TYPES: list[str]

def wind_relative(
    u: ArrayLike, v: ArrayLike, psi: ArrayLike, wind_speed: float, wind_direction: float
) -> _F: ...
def wind_isherwood_coefficients(gamma_rw: ArrayLike, params: Sequence[float]) -> _F: ...
def wind_blendermann_coefficients(
    gamma_rw: ArrayLike, ship_type_: str | int, params: Sequence[float]
) -> _F: ...
def wind_blendermann_parameters(ship_type_: str | int) -> list[float]: ...
def wind_table_coefficients(
    angles: ArrayLike,
    cx: ArrayLike,
    cy: ArrayLike,
    ck: ArrayLike,
    cn: ArrayLike,
    mirrored: bool,
    gamma_rw: ArrayLike,
) -> _F: ...
def wind_load(
    coefficients: ArrayLike, speed: ArrayLike, areas: Sequence[float], air_density: float
) -> _F: ...
def wind_profile(kind: str, a: float, b: float, c: float, z: ArrayLike) -> _F: ...
def gust_spectrum_density(kind: str, a: float, b: float, f: ArrayLike) -> _F: ...
def gust_spectrum_variance(kind: str, a: float, b: float) -> float: ...
def gust_realisation(
    kind: str, a: float, b: float, f_min: float, f_max: float, n: int, seed: int, t: ArrayLike
) -> tuple[_F, _F, _F, _F]: ...
