//! Binding of the Otter USV (`marine_core::models::otter`).
//!
//! Only conversions: the physics lives in `marine_core::models::otter`. The environment is given
//! as optional keyword arguments (`None` takes the core's default) plus the current components.

use marine_core::models::otter::Otter as CoreOtter;
use marine_core::nalgebra::Vector3;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, to_py1, to_py2, vector};
use crate::models::common::{
    Args, Env, VESSEL_ENV, env_args, env_repr, environment, model_methods,
};

/// The Otter USV (see `marine_dynamics.models.otter`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Otter", frozen)]
pub struct Otter {
    pub(crate) model: CoreOtter<f64>,
}

model_methods! {
    impl Otter {
        speed:
            /// The speed `U = |[u, v, w]|` (m/s) of a 14- or 15-state `x`.
            forms(14, 15, "[eta; nu; n1, n2]");
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
            /// The linear restoring matrix `G`, shape (6, 6).
            restoring_matrix,
        ];
        getters: [
            /// `(n_min, n_max)` (rad/s).
            propeller_limits: (f64, f64),
            /// The propeller time constant (s).
            propeller_time_constant: f64 = |m| m.propeller_lag().time_constant(),
            /// The payload mass (kg).
            payload_mass: f64 = |m| m.payload().0,
            /// Draft `T` (m).
            draft: f64,
        ];
    }

    #[new]
    #[pyo3(signature = (
        payload_mass = 25.0,
        payload_position = None,
        water_density = None,
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0,
        propeller_time_constant = 0.1
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        payload_mass: f64,
        payload_position: Option<&Bound<'_, PyAny>>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
        propeller_time_constant: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let current = [current_speed, current_direction, current_vertical];
        let env = environment(water_density, gravity, None, current)?;
        let rp: Vector3<f64> = match payload_position {
            Some(p) => vector(p, "payload_position")?,
            None => Vector3::zeros(),
        };
        let model = CoreOtter::new(payload_mass, rp, env)
            .py()?
            .with_propeller_time_constant(propeller_time_constant)
            .py()?;
        Self { model }.init(py)
    }

    /// MSS's `B_prop`, shape (2, 2).
    fn input_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.model.input_matrix())
    }

    /// The payload position `r_p` (m) in `{b}`, shape (3,).
    #[getter]
    fn payload_position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_py1(py, self.model.payload().1)
    }
}

impl crate::models::Row for Otter {
    const ENV: &'static [Env] = VESSEL_ENV;

    fn repr_string(&self) -> String {
        let (mp, rp) = self.model.payload();
        format!(
            "Otter(payload_mass={mp}, payload_position=[{}, {}, {}], {}, \
             propeller_time_constant={})",
            rp.x,
            rp.y,
            rp.z,
            env_repr(self.model.environment(), Self::ENV),
            self.model.propeller_lag().time_constant()
        )
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let (mp, rp) = self.model.payload();
        let mut args = vec![
            mp.into_pyobject(py)?.into_any(),
            vec![rp.x, rp.y, rp.z].into_pyobject(py)?.into_any(),
        ];
        args.extend(env_args(py, self.model.environment(), Self::ENV)?);
        let tc = self.model.propeller_lag().time_constant();
        args.push(tc.into_pyobject(py)?.into_any());
        Ok((PyTuple::new(py, args)?, None))
    }
}

impl Otter {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Otter USV (see ``marine_dynamics.models.otter``); immutable, pickles."""

    def __new__(
        cls,
        payload_mass: float = 25.0,
        payload_position: ArrayLike | None = None,
        {environment}
        propeller_time_constant: float = 0.1,
    ) -> Otter: ...
    def input_matrix(self) -> _F:
        """MSS's ``B_prop``, shape (2, 2)."""
    @property
    def payload_position(self) -> _F: ...
"#;
}
