//! Binding of the torpedo AUV with configurable fins (`marine_core::models::torpedo`).
//!
//! Only conversions: the physics lives in `marine_core::models::torpedo` and
//! `marine_core::actuators`. Fins are given as a (4, 7) array, one row
//! `[area, cl_delta, drag_factor, x, y, z, roll_angle]` per fin.

use marine_core::actuators::{Fin, FirstOrderLag};
use marine_core::models::torpedo::Torpedo as CoreTorpedo;
use marine_core::nalgebra::{SMatrix, Vector3};
use marine_core::{Current, Environment};
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, matrix, scalar, to_py2};
use crate::hydrostatics::environment;
use crate::models::{FormState, form_state};

/// The torpedo AUV (see `marine_dynamics.models.torpedo`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Torpedo", frozen)]
pub struct Torpedo {
    pub(crate) model: CoreTorpedo<f64>,
}

impl Torpedo {
    fn env(&self) -> &Environment<f64> {
        self.model.environment()
    }

    fn fin_table(&self) -> SMatrix<f64, 4, 7> {
        let mut t = SMatrix::<f64, 4, 7>::zeros();
        for (i, f) in self.model.fins().iter().enumerate() {
            let r = f.position();
            let row = [
                f.area(),
                f.lift_slope(),
                f.drag_factor(),
                r.x,
                r.y,
                r.z,
                f.roll_angle(),
            ];
            for (j, v) in row.iter().enumerate() {
                t[(i, j)] = *v;
            }
        }
        t
    }
}

/// A state argument of shape (17,) or (18,).
type State = FormState<17, 18>;

fn state(x: &Bound<'_, PyAny>, name: &str) -> PyResult<State> {
    form_state(x, name, "[eta; nu; delta1..4; n]")
}

#[pymethods]
impl Torpedo {
    #[new]
    #[pyo3(signature = (
        water_density = None,
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0,
        fins = None,
        fin_time_constant = 0.1,
        fin_limit = None,
        shaft_time_constant = 0.1
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
        fins: Option<&Bound<'_, PyAny>>,
        fin_time_constant: f64,
        fin_limit: Option<f64>,
        shaft_time_constant: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let mut env = environment(water_density, gravity, None)?;
        if current_speed < 0.0 {
            return Err(marine_err(format!(
                "current_speed must be >= 0, got {current_speed}"
            )));
        }
        env.current = Current {
            speed: scalar(current_speed, "current_speed")?,
            direction: scalar(current_direction, "current_direction")?,
            vertical: scalar(current_vertical, "current_vertical")?,
        };
        let model = match fins {
            None => CoreTorpedo::new(env).py()?,
            Some(obj) => {
                let t: SMatrix<f64, 4, 7> = matrix(obj, "fins")?;
                let mut fs = Vec::with_capacity(4);
                for i in 0..4 {
                    let f = Fin::new(
                        t[(i, 0)],
                        t[(i, 1)],
                        t[(i, 2)],
                        Vector3::new(t[(i, 3)], t[(i, 4)], t[(i, 5)]),
                        t[(i, 6)],
                    )
                    .map_err(|e| marine_err(format!("fins[{i}]: {e}")))?;
                    fs.push(f);
                }
                let fins: [Fin<f64>; 4] = [fs[0], fs[1], fs[2], fs[3]];
                CoreTorpedo::with_fins(fins, env).py()?
            }
        };
        let limit = fin_limit.unwrap_or(model.fin_servo().limits().1);
        let servo = FirstOrderLag::symmetric(fin_time_constant, limit)
            .map_err(|e| marine_err(format!("fin servo: {e}")))?;
        let n_max = model.shaft_dynamics().limits().1;
        let shaft = FirstOrderLag::symmetric(shaft_time_constant, n_max)
            .map_err(|e| marine_err(format!("shaft dynamics: {e}")))?;
        Self {
            model: model.with_fin_servo(servo).with_shaft_dynamics(shaft),
        }
        .init(py)
    }

    /// The speed over ground `U = |[u, v, w]|` (m/s) of a 17- or 18-state `x`.
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(match state(x, "x")? {
            FormState::Euler(x) => self.model.speed(&x),
            FormState::Quaternion(x) => self.model.speed(&x),
        })
    }

    /// `M = M_RB + M_A`, shape (6, 6).
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    /// The fins, shape (4, 7): rows `[area, cl_delta, drag_factor, x, y, z, roll_angle]`.
    #[getter]
    fn fins<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.fin_table())
    }

    /// `(time_constant, limit)` of the fin servos (s, rad).
    #[getter]
    fn fin_servo(&self) -> (f64, f64) {
        let s = self.model.fin_servo();
        (s.time_constant(), s.limits().1)
    }

    /// `(time_constant, n_max)` of the shaft dynamics (s, rad/s).
    #[getter]
    fn shaft_dynamics(&self) -> (f64, f64) {
        let s = self.model.shaft_dynamics();
        (s.time_constant(), s.limits().1)
    }

    /// `W = B` (N).
    #[getter]
    fn weight(&self) -> f64 {
        self.model.weight()
    }
}

impl crate::models::Row for Torpedo {
    fn repr_string(&self) -> String {
        let e = self.env();
        format!(
            "Torpedo(water_density={}, gravity={}, current_speed={}, current_direction={}, \
             current_vertical={}, fin_time_constant={}, fin_limit={}, shaft_time_constant={})",
            e.water_density,
            e.gravity,
            e.current.speed,
            e.current.direction,
            e.current.vertical,
            self.model.fin_servo().time_constant(),
            self.model.fin_servo().limits().1,
            self.model.shaft_dynamics().time_constant()
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let s = self;
        let e = s.env();
        let t = s.fin_table();
        let rows: Vec<Vec<f64>> = (0..4)
            .map(|i| (0..7).map(|j| t[(i, j)]).collect())
            .collect();
        let args = (
            e.water_density,
            e.gravity,
            e.current.speed,
            e.current.direction,
            e.current.vertical,
            rows,
            s.model.fin_servo().time_constant(),
            s.model.fin_servo().limits().1,
            s.model.shaft_dynamics().time_constant(),
        )
            .into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Torpedo {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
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
    def speed(self, x: ArrayLike) -> float:
        """``U = |[u, v, w]|`` (m/s) of a 17- or 18-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    @property
    def fins(self) -> _F:
        """Shape (4, 7): ``[area, cl_delta, drag_factor, x, y, z, roll_angle]`` per fin."""
    @property
    def fin_servo(self) -> tuple[float, float]:
        """``(time_constant, limit)`` (s, rad)."""
    @property
    def shaft_dynamics(self) -> tuple[float, float]:
        """``(time_constant, n_max)`` (s, rad/s)."""
    @property
    def weight(self) -> float:
        """``W = B`` (N)."""
"#;
}
