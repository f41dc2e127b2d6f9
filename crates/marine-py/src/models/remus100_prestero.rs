//! Binding of the REMUS 100 with Prestero's coefficients
//! (`marine_core::models::remus100_prestero`). Only conversions.

use marine_core::models::remus100_prestero::{
    Coefficients, Remus100Prestero as CoreRemus100Prestero,
};
use marine_core::{Current, Environment};
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, scalar, to_py2};
use crate::hydrostatics::environment;
use crate::models::{FormState, form_state};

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
    fn env(&self) -> &Environment<f64> {
        self.model.environment()
    }

    /// `"adjusted"` or `"unadjusted"` (the only tables the constructor builds).
    fn table(&self) -> &'static str {
        if *self.model.coefficients() == Coefficients::unadjusted() {
            TABLES[1]
        } else {
            TABLES[0]
        }
    }
}

/// A state argument of shape (12,) or (13,).
type State = FormState<12, 13>;

fn state(x: &Bound<'_, PyAny>, name: &str) -> PyResult<State> {
    form_state(x, name, "[eta; nu]")
}

#[pymethods]
impl Remus100Prestero {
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
        let mut env = environment(None, gravity, None)?;
        env.current = Current {
            speed: scalar(current_speed, "current_speed")?,
            direction: scalar(current_direction, "current_direction")?,
            vertical: scalar(current_vertical, "current_vertical")?,
        };
        if current_speed < 0.0 {
            return Err(marine_err(format!(
                "current_speed must be >= 0, got {current_speed}"
            )));
        }
        let coeff = match coefficients {
            "adjusted" => Coefficients::<f64>::default(),
            "unadjusted" => Coefficients::<f64>::unadjusted(),
            other => {
                return Err(marine_err(format!(
                    "coefficients must be one of {TABLES:?}, got {other:?}"
                )));
            }
        };
        Self {
            model: CoreRemus100Prestero::with_coefficients(coeff, env).py()?,
        }
        .init(py)
    }

    /// The speed `U = |[u, v, w]|` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(match state(x, "x")? {
            FormState::Euler(x) => self.model.speed(&x),
            FormState::Quaternion(x) => self.model.speed(&x),
        })
    }

    /// `u = sqrt(thrust / -X_uu)` (m/s).
    fn straight_running_speed(&self, thrust: f64) -> PyResult<f64> {
        self.model.straight_running_speed(thrust).py()
    }

    /// `M = M_RB + M_A`, shape (6, 6).
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    /// `(m, W, B)` in kg, N, N.
    #[getter]
    fn mass_weight_buoyancy(&self) -> (f64, f64, f64) {
        self.model.mass_weight_buoyancy()
    }
}

impl crate::models::Row for Remus100Prestero {
    fn repr_string(&self) -> String {
        let e = self.env();
        format!(
            "Remus100Prestero(gravity={}, current_speed={}, current_direction={}, \
             current_vertical={}, coefficients='{}')",
            e.gravity,
            e.current.speed,
            e.current.direction,
            e.current.vertical,
            self.table()
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let this = self;
        let e = this.env();
        let args = (
            e.gravity,
            e.current.speed,
            e.current.direction,
            e.current.vertical,
            this.table(),
        )
            .into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Remus100Prestero {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """REMUS 100 with Prestero's coefficients (``marine_dynamics.models.remus100_prestero``)."""

    def __new__(
        cls,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
        coefficients: str = "adjusted",
    ) -> Remus100Prestero: ...
    def speed(self, x: ArrayLike) -> float: ...
    def straight_running_speed(self, thrust: float) -> float:
        """``sqrt(thrust / -X_uu)`` (m/s)."""
    def mass_matrix(self) -> _F: ...
    @property
    def mass_weight_buoyancy(self) -> tuple[float, float, float]: ...
"#;
}
