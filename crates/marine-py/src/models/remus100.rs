//! Binding of the REMUS 100 AUV (`marine_core::models::remus100`).
//!
//! Only conversions: the physics lives in `marine_core::models::remus100`. The environment is
//! given as optional keyword arguments named after the fields of `marine_core::Environment`
//! (`None` takes the core's default) plus the three current components.

use marine_core::models::remus100::Remus100 as CoreRemus100;
use marine_core::nalgebra::Vector3;
use numpy::PyArray1;
use pyo3::prelude::*;

use crate::convert::{IntoPy, to_py1, vector};
use crate::models::common::{Env, env_row, environment, model_methods};

/// The REMUS 100 AUV (see `marine_dynamics.models.remus100`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Remus100", frozen)]
pub struct Remus100 {
    pub(crate) model: CoreRemus100<f64>,
}

impl Remus100 {
    /// The core model.
    pub fn core(&self) -> &CoreRemus100<f64> {
        &self.model
    }
}

model_methods! {
    impl Remus100 {
        speed:
            /// The speed `U = |[u, v, w]|` (m/s) of a 12- or 13-state `x`.
            forms(12, 13, "[eta; nu]");
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
        ];
        getters: [
            /// `(delta_max, n_max)` (rad, rad/s).
            input_limits: (f64, f64),
            /// `W = B` (N).
            weight: f64,
            /// `ν` (m²/s) of the environment.
            kinematic_viscosity: f64 = |m| m.environment().kinematic_viscosity,
        ];
    }

    #[new]
    #[pyo3(signature = (
        water_density = None,
        gravity = None,
        kinematic_viscosity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0
    ))]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        kinematic_viscosity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let current = [current_speed, current_direction, current_vertical];
        let env = environment(water_density, gravity, kinematic_viscosity, current)?;
        let model = CoreRemus100::new(env).py()?;
        Self { model }.init(py)
    }

    /// `u` saturated to the input limits.
    fn saturate<'py>(
        &self,
        py: Python<'py>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let u: Vector3<f64> = vector(u, "u")?;
        Ok(to_py1(py, &self.model.saturate(&u)))
    }
}

env_row!(
    Remus100,
    &[
        Env::WaterDensity,
        Env::Gravity,
        Env::KinematicViscosity,
        Env::CurrentSpeed,
        Env::CurrentDirection,
        Env::CurrentVertical,
    ]
);

impl Remus100 {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The REMUS 100 AUV (see ``marine_dynamics.models.remus100``); immutable, pickles."""

    {__new__}
    def saturate(self, u: ArrayLike) -> _F:
        """``u`` clipped to the input limits, shape (3,)."""
"#;
}
