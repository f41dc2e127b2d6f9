//! Binding of the REMUS 100 with Prestero's coefficients
//! (`marine_core::models::remus100_prestero`). Only conversions.

use marine_core::models::remus100_prestero::{
    Coefficients, Remus100Prestero as CoreRemus100Prestero,
};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err};
use crate::models::common::{Args, Env, env_args, env_repr, environment, model_methods};

/// The names of the two coefficient tables of the thesis: Appendix B (adjusted, the default)
/// and Tables 4.2/4.3 (unadjusted).
const TABLES: [&str; 2] = ["adjusted", "unadjusted"];

/// The REMUS 100 with Prestero's (2001) coefficients (see
/// `marine_dynamics.models.remus100_prestero`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Remus100Prestero", frozen)]
pub struct Remus100Prestero {
    pub(crate) model: CoreRemus100Prestero<f64>,
}

impl Remus100Prestero {
    /// `"adjusted"` or `"unadjusted"` (the only tables the constructor builds).
    fn table(&self) -> &'static str {
        if *self.model.coefficients() == Coefficients::unadjusted() {
            TABLES[1]
        } else {
            TABLES[0]
        }
    }
}

model_methods! {
    impl Remus100Prestero {
        speed:
            /// The speed `U = |[u, v, w]|` (m/s) of a 12- or 13-state `x`.
            forms(12, 13, "[eta; nu]");
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
        ];
        getters: [
            /// `(m, W, B)` in kg, N, N.
            mass_weight_buoyancy: (f64, f64, f64),
        ];
    }

    #[new]
    #[pyo3(signature = (
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0,
        coefficients = "adjusted"
    ))]
    fn new(
        py: Python<'_>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
        coefficients: &str,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let current = [current_speed, current_direction, current_vertical];
        let env = environment(None, gravity, None, current)?;
        let coeff = match coefficients {
            "adjusted" => Coefficients::<f64>::default(),
            "unadjusted" => Coefficients::<f64>::unadjusted(),
            other => {
                return Err(marine_err(format!(
                    "coefficients must be one of {TABLES:?}, got {other:?}"
                )));
            }
        };
        let model = CoreRemus100Prestero::with_coefficients(coeff, env).py()?;
        Self { model }.init(py)
    }

    /// `u = sqrt(thrust / -X_uu)` (m/s).
    fn straight_running_speed(&self, thrust: f64) -> PyResult<f64> {
        self.model.straight_running_speed(thrust).py()
    }
}

impl crate::models::Row for Remus100Prestero {
    const ENV: &'static [Env] = &[
        Env::Gravity,
        Env::CurrentSpeed,
        Env::CurrentDirection,
        Env::CurrentVertical,
    ];

    fn repr_string(&self) -> String {
        let env = env_repr(self.model.environment(), Self::ENV);
        format!("Remus100Prestero({env}, coefficients='{}')", self.table())
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let mut args = env_args(py, self.model.environment(), Self::ENV)?;
        args.push(self.table().into_pyobject(py)?.into_any());
        Ok((PyTuple::new(py, args)?, None))
    }
}

impl Remus100Prestero {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """REMUS 100 with Prestero's coefficients (``marine_dynamics.models.remus100_prestero``)."""

    def __new__(
        cls,
        {environment}
        coefficients: str = "adjusted",
    ) -> Remus100Prestero: ...
    def straight_running_speed(self, thrust: float) -> float:
        """``sqrt(thrust / -X_uu)`` (m/s)."""
"#;
}
