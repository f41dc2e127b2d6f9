//! Binding of the torpedo AUV with configurable fins (`marine_core::models::torpedo`).
//!
//! Only conversions: the physics lives in `marine_core::models::torpedo` and
//! `marine_core::actuators`. Fins are given as a (4, 7) array, one row
//! `[area, cl_delta, drag_factor, x, y, z, roll_angle]` per fin.

use marine_core::actuators::{Fin, FirstOrderLag};
use marine_core::models::torpedo::Torpedo as CoreTorpedo;
use marine_core::nalgebra::{SMatrix, Vector3};
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, matrix, to_py2};
use crate::models::common::{
    Args, Env, VESSEL_ENV, env_args, env_repr, environment, model_methods,
};

/// The torpedo AUV (see `marine_dynamics.models.torpedo`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Torpedo", frozen)]
pub struct Torpedo {
    pub(crate) model: CoreTorpedo<f64>,
}

impl Torpedo {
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

model_methods! {
    impl Torpedo {
        speed:
            /// The speed over ground `U = |[u, v, w]|` (m/s) of a 17- or 18-state `x`.
            forms(17, 18, "[eta; nu; delta1..4; n]");
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
        ];
        getters: [
            /// `(time_constant, limit)` of the fin servos (s, rad).
            fin_servo: (f64, f64) = |m| (m.fin_servo().time_constant(), m.fin_servo().limits().1),
            /// `(time_constant, n_max)` of the shaft dynamics (s, rad/s).
            shaft_dynamics: (f64, f64) = |m| {
                (m.shaft_dynamics().time_constant(), m.shaft_dynamics().limits().1)
            },
            /// `W = B` (N).
            weight: f64,
        ];
    }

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
        let current = [current_speed, current_direction, current_vertical];
        let env = environment(water_density, gravity, None, current)?;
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

    /// The fins, shape (4, 7): rows `[area, cl_delta, drag_factor, x, y, z, roll_angle]`.
    #[getter]
    fn fins<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.fin_table())
    }
}

impl crate::models::Row for Torpedo {
    const ENV: &'static [Env] = VESSEL_ENV;

    fn repr_string(&self) -> String {
        let (servo, shaft) = (self.model.fin_servo(), self.model.shaft_dynamics());
        format!(
            "Torpedo({}, fin_time_constant={}, fin_limit={}, shaft_time_constant={})",
            env_repr(self.model.environment(), Self::ENV),
            servo.time_constant(),
            servo.limits().1,
            shaft.time_constant()
        )
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let t = self.fin_table();
        let rows: Vec<Vec<f64>> = (0..4)
            .map(|i| (0..7).map(|j| t[(i, j)]).collect())
            .collect();
        let (servo, shaft) = (self.model.fin_servo(), self.model.shaft_dynamics());
        let mut args = env_args(py, self.model.environment(), Self::ENV)?;
        args.push(rows.into_pyobject(py)?.into_any());
        for v in [
            servo.time_constant(),
            servo.limits().1,
            shaft.time_constant(),
        ] {
            args.push(v.into_pyobject(py)?.into_any());
        }
        Ok((PyTuple::new(py, args)?, None))
    }
}

impl Torpedo {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The torpedo AUV with four fins (see ``marine_dynamics.models.torpedo``); pickles."""

    def __new__(
        cls,
        {environment}
        fins: ArrayLike | None = None,
        fin_time_constant: float = 0.1,
        fin_limit: float | None = None,
        shaft_time_constant: float = 0.1,
    ) -> Torpedo: ...
    @property
    def fins(self) -> _F:
        """Shape (4, 7): ``[area, cl_delta, drag_factor, x, y, z, roll_angle]`` per fin."""
"#;
}
