//! Binding of Norrbin's heading model, frigate and Zeefakkel (`marine_core::models::norrbin`).
//!
//! Only conversions: the physics lives in `marine_core::models::norrbin`.

use marine_core::models::norrbin::Norrbin as CoreNorrbin;
use marine_core::models::rudder::RudderServo;
use numpy::PyArray1;
use pyo3::prelude::*;

use crate::convert::{IntoPy, array, marine_err, scalar, shape_text};
use crate::models::common::{Args, model_methods};

/// Norrbin's nonlinear heading model (see `marine_dynamics.models.frigate`, `zeefakkel`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Norrbin", frozen)]
pub struct Norrbin {
    pub(crate) model: CoreNorrbin<f64>,
}

impl Norrbin {
    /// A new Python `Norrbin` of the core model `model`.
    fn build(py: Python<'_>, model: marine_core::Result<CoreNorrbin<f64>>) -> PyResult<Py<Self>> {
        Py::new(py, Self { model: model.py()? }.init(py)?)
    }

    fn ctor_args(&self) -> (f64, f64, f64, f64, f64, f64, f64, f64) {
        let m = &self.model;
        let (n1, n3) = m.norrbin_coefficients();
        let r = m.rudder();
        (
            m.gain(),
            m.time_constant(),
            n1,
            n3,
            m.speed(),
            r.max_angle,
            r.max_rate,
            r.time_constant,
        )
    }
}

model_methods! {
    impl Norrbin {
        getters: [
            /// The forward speed `U` (m/s).
            speed: f64,
            /// The gain `K` (1/s).
            gain: f64,
            /// The time constant `T` (s).
            time_constant: f64,
            /// `(n1, n3)`.
            norrbin_coefficients: (f64, f64),
            /// The rudder limit (rad).
            max_rudder_angle: f64,
            /// The rudder rate limit (rad/s).
            max_rudder_rate: f64,
            /// The rudder servo time constant (s).
            rudder_time_constant: f64 = |m| m.rudder().time_constant,
        ];
    }

    #[new]
    #[pyo3(signature = (k, t, n1, n3, speed, max_rudder_angle, max_rudder_rate, rudder_time_constant = 1.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        k: f64,
        t: f64,
        n1: f64,
        n3: f64,
        speed: f64,
        max_rudder_angle: f64,
        max_rudder_rate: f64,
        rudder_time_constant: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let rudder = RudderServo {
            max_angle: scalar(max_rudder_angle, "max_rudder_angle")?,
            max_rate: scalar(max_rudder_rate, "max_rudder_rate")?,
            time_constant: scalar(rudder_time_constant, "rudder_time_constant")?,
        };
        let model = CoreNorrbin::new(k, t, n1, n3, speed, rudder).py()?;
        Self { model }.init(py)
    }

    /// The frigate of van Amerongen (1982) at `speed` (m/s, 5-12).
    #[staticmethod]
    fn frigate(py: Python<'_>, speed: f64) -> PyResult<Py<Self>> {
        Self::build(py, CoreNorrbin::frigate(speed))
    }

    /// The Zeefakkel of van Amerongen (1982) at `speed` (m/s, 1-7).
    #[staticmethod]
    fn zeefakkel(py: Python<'_>, speed: f64) -> PyResult<Py<Self>> {
        Self::build(py, CoreNorrbin::zeefakkel(speed))
    }

    /// `r_dot = (K delta + d_r - n3 r^3 - n1 r) / T` (rad/s^2).
    #[pyo3(signature = (r, delta, d_r = 0.0))]
    fn acceleration(&self, r: f64, delta: f64, d_r: f64) -> PyResult<f64> {
        Ok(self.model.acceleration(
            scalar(r, "r")?,
            scalar(delta, "delta")?,
            scalar(d_r, "d_r")?,
        ))
    }

    /// `delta_dot` (rad/s) of the rudder servo for the angle `delta` and command `delta_c`.
    fn rudder_rate(&self, delta: f64, delta_c: f64) -> PyResult<f64> {
        Ok(self
            .model
            .rudder()
            .rate(scalar(delta, "delta")?, scalar(delta_c, "delta_c")?))
    }

    /// The maneuvering-form state of `x`: `[x, y, psi, r, delta]` becomes
    /// `[x, y, psi, U, 0, r, delta]`; a 7-state `x` is returned as it is.
    fn maneuvering_state<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (shape, data) = array(x, "x0")?;
        if let Some(i) = data.iter().position(|v| !v.is_finite()) {
            return Err(marine_err(format!(
                "x0 must be finite, got a non-finite value at index {i}"
            )));
        }
        match shape.as_slice() {
            [5] => Ok(PyArray1::from_slice(
                py,
                &[
                    data[0],
                    data[1],
                    data[2],
                    self.model.speed(),
                    0.0,
                    data[3],
                    data[4],
                ],
            )),
            [7] => Ok(PyArray1::from_slice(py, &data)),
            _ => Err(marine_err(format!(
                "x0 must have shape (5,) [x, y, psi, r, delta] or (7,) [x, y, psi, u, v, r, \
                 delta], got {}",
                shape_text(&shape)
            ))),
        }
    }
}

impl crate::models::Row for Norrbin {
    fn repr_string(&self) -> String {
        let (k, t, n1, n3, u, da, dr, td) = self.ctor_args();
        format!(
            "Norrbin(k={k}, t={t}, n1={n1}, n3={n3}, speed={u}, max_rudder_angle={da}, \
             max_rudder_rate={dr}, rudder_time_constant={td})"
        )
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        Ok((self.ctor_args().into_pyobject(py)?, None))
    }
}

impl Norrbin {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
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
"#;
}
