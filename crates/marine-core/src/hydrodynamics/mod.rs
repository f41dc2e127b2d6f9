//! Hydrodynamic coefficients and forces from geometry: the semi-empirical formulas of Fossen's
//! *Handbook of Marine Craft Hydrodynamics and Motion Control* (2nd ed., Wiley 2021, ch. 6 and 8;
//! seed notes ch. 6, §§6.4.2–6.4.3) and the functions of MSS `LIBRARY/modeling` and `HYDRO`.
//!
//! * [`spheroid`](mod@spheroid): rigid-body mass and Coriolis matrices of a prolate spheroid (MSS `spheroid`).
//! * [`imlay`]: added mass of a prolate spheroid from Lamb's k-factors (MSS `imlay61`).
//! * [`added_mass_surge`](mod@added_mass_surge): Söding's surge added mass (MSS `addedMassSurge`).
//! * [`hoerner`](mod@hoerner): Hoerner's 2-D cross-flow drag coefficient and the circular-cylinder curve (MSS
//!   `Hoerner`, `cylinderDrag`).
//! * [`cross_flow_drag`](mod@cross_flow_drag): strip-theory cross-flow drag in sway/yaw and heave/pitch (MSS
//!   `crossFlowDrag`) and its 3-D curve fit to second-order modulus coefficients (§6.4.3).
//! * [`lift_drag`]: lift and drag of hulls and fins with stall (MSS `coeffLiftDrag`,
//!   `forceLiftDrag`).
//! * [`ittc`]: the ITTC-57 friction line and the modified low-speed resistance curve (§6.4.2).
//! * [`surge_damping`](mod@surge_damping): blended linear/quadratic surge damping (MSS `forceSurgeDamping`).
//! * [`wageningen`](mod@wageningen): Wageningen B-series open-water `K_T`, `K_Q` (MSS `wageningen`).
//! * [`vessel_periods`](mod@vessel_periods): natural periods in heave, roll and pitch from frequency-dependent added
//!   mass and damping (MSS `vesselPeriods`, `'decoupled'` and `'coupled'` methods), and the modal
//!   properties of a linear model (MSS `modalFromMDG`).
//! * [`table`](mod@table): piecewise-linear coefficient tables stored in the scalar type
//!   ([`Table`]), so that an `f32` look-up does no `f64` work.
//!
//! Density `ρ` and kinematic viscosity `ν` always come from an [`Environment`](crate::Environment)
//! argument. Where MSS hard-codes them (ρ = 1025 or 1026 kg/m³, ν = 10⁻⁶ m²/s) a caller that wants
//! MSS's numbers passes an environment with those values. Deliberate differences from MSS are
//! listed in each function's doc comment and in `CHANGELOG.md`.

pub mod added_mass_surge;
pub mod cross_flow_drag;
pub mod hoerner;
pub mod imlay;
pub mod ittc;
pub mod lift_drag;
pub mod spheroid;
pub mod surge_damping;
pub mod table;
pub mod vessel_periods;
pub mod wageningen;

pub use added_mass_surge::added_mass_surge;
pub use cross_flow_drag::{
    CrossFlowDragModel, CrossFlowModulusCoefficients, cross_flow_drag, cross_flow_drag_sections,
    cross_flow_modulus_coefficients,
};
pub use hoerner::{cylinder_drag_2d, hoerner};
pub use imlay::{LambFactors, lamb_k_factors, spheroid_added_mass};
pub use ittc::{
    ittc_surge_resistance, ittc57_friction_coefficient, modified_ittc_friction_coefficient,
};
pub use lift_drag::{
    LiftDragCoefficients, lift_drag_coefficients, lift_drag_force, lift_drag_force_from_velocity,
};
pub use spheroid::{spheroid_coriolis_force, spheroid_inertia, spheroid_mass, spheroid_rigid_body};
pub use surge_damping::{SurgeDamping, SurgeQuadratic, surge_damping, surge_damping_blend};
pub use table::Table;
pub use vessel_periods::{
    ModalProperties, NaturalPeriods, modal_from_mdg, vessel_periods, vessel_periods_coupled,
};
pub use wageningen::{OpenWater, wageningen};

use crate::error::{Error, Result};
use crate::real::{Real, to_f64};

/// `Ok(x)` when `x` is finite and `> 0`, else `NonFinite` / `OutOfRange { expected: "> 0" }`.
pub(crate) fn positive<T: Real>(name: &'static str, x: T) -> Result<T> {
    if !x.is_finite() {
        Err(Error::NonFinite { name })
    } else if x <= T::zero() {
        Err(Error::OutOfRange {
            name,
            value: to_f64(x),
            expected: "> 0",
        })
    } else {
        Ok(x)
    }
}

/// `Ok(x)` when `x` is finite, else `NonFinite`.
pub(crate) fn finite<T: Real>(name: &'static str, x: T) -> Result<T> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NonFinite { name })
    }
}

/// The water density of `env`, checked `> 0`.
pub(crate) fn density<T: Real>(env: &crate::Environment<T>) -> Result<T> {
    positive("water_density", env.water_density)
}

/// The kinematic viscosity of `env`, checked `> 0`.
pub(crate) fn viscosity<T: Real>(env: &crate::Environment<T>) -> Result<T> {
    positive("kinematic_viscosity", env.kinematic_viscosity)
}
