//! Binding of the NPS AUV II (`marine_core::models::npsauv`).
//!
//! Only conversions: the physics lives in `marine_core::models::npsauv`. The environment is
//! given as optional keyword arguments (`None` takes the core's default) plus the current.

use marine_core::models::npsauv::NpsAuv as CoreNpsAuv;
use marine_core::nalgebra::SVector;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, to_py1, to_py2, vector};
use crate::models::common::{VESSEL_ENV, env_row, environment, model_methods};

/// The NPS AUV II (see `marine_dynamics.models.npsauv`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "NpsAuv", frozen)]
pub struct NpsAuv {
    pub(crate) model: CoreNpsAuv<f64>,
}

model_methods! {
    impl NpsAuv {
        speed:
            /// The speed `U = |[u, v, w]|` (m/s) of a 17- or 18-state `x`.
            forms(17, 18, "[eta; nu; delta]");
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
        ];
        getters: [
            /// The actuator time constant, 0.1 s.
            actuator_time_constant: f64,
        ];
    }

    #[new]
    #[pyo3(signature = (
        water_density = None,
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0
    ))]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let current = [current_speed, current_direction, current_vertical];
        let env = environment(water_density, gravity, None, current)?;
        let model = CoreNpsAuv::new(env).py()?;
        Self { model }.init(py)
    }

    /// MSS's `B_delta`, shape (2, 4).
    fn pitch_yaw_input_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.model.pitch_yaw_input_matrix())
    }

    /// Actuator states or commands saturated to the limits, shape (5,).
    fn saturate<'py>(
        &self,
        py: Python<'py>,
        delta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let d: SVector<f64, 5> = vector(delta, "delta")?;
        Ok(to_py1(py, &self.model.saturate(&d)))
    }

    /// `[20 deg x 4 (rad), 1500 rpm (rad/s)]`.
    #[getter]
    fn actuator_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_py1(py, self.model.actuator_limits())
    }
}

env_row!(NpsAuv, VESSEL_ENV);

impl NpsAuv {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The NPS AUV II (see ``marine_dynamics.models.npsauv``); immutable, pickles."""

    {__new__}
    def pitch_yaw_input_matrix(self) -> _F:
        """MSS's ``B_delta``, shape (2, 4)."""
    def saturate(self, delta: ArrayLike) -> _F:
        """Actuator values clipped to the limits, shape (5,)."""
    @property
    def actuator_limits(self) -> _F:
        """``[20 deg x 4 (rad), 1500 rpm (rad/s)]``."""
"#;
}
