//! Binding of the semi-submersible rig (`marine_core::models::semisub`).
//!
//! Only conversions: the physics lives in `marine_core::models::semisub`.

use marine_core::models::semisub::{RigData, Semisub as CoreSemisub};
use marine_core::{Current, Environment};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, scalar, to_py1, to_py2};
use crate::hydrostatics::environment;

/// The semi-submersible (see `marine_dynamics.models.semisub`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Semisub", frozen)]
pub struct Semisub {
    pub(crate) model: CoreSemisub<f64>,
    mss: bool,
}

#[pymethods]
impl Semisub {
    #[new]
    #[pyo3(signature = (
        mss_rig = false, water_density = None, gravity = None, current_speed = 0.0,
        current_direction = 0.0
    ))]
    fn new(
        py: Python<'_>,
        mss_rig: bool,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        if current_speed < 0.0 {
            return Err(marine_err(format!(
                "current_speed must be >= 0, got {current_speed}"
            )));
        }
        let mut env: Environment<f64> = environment(water_density, gravity, None)?;
        env.current = Current {
            speed: scalar(current_speed, "current_speed")?,
            direction: scalar(current_direction, "current_direction")?,
            vertical: 0.0,
        };
        let model = if mss_rig {
            CoreSemisub::mss_rig(env).py()?
        } else {
            CoreSemisub::new(&RigData::mss_default(), env).py()?
        };
        Self {
            model,
            mss: mss_rig,
        }
        .init(py)
    }

    /// `M = M_RB + M_A`, shape (6, 6).
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    /// `M_RB`, shape (6, 6).
    fn rigid_body_mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.rigid_body_mass_matrix())
    }

    /// `M_A`, shape (6, 6).
    fn added_mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.added_mass_matrix())
    }

    /// `D`, shape (6, 6).
    fn damping_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.damping_matrix())
    }

    /// `G`, shape (6, 6).
    fn restoring_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.restoring_matrix())
    }

    /// `(r_cg, r_cb)` (m), shapes (3,).
    fn centers<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let (g, b) = self.model.centers();
        (to_py1(py, &g), to_py1(py, &b))
    }

    /// `[GM_T, GM_L]` (m).
    fn metacentric_heights(&self) -> (f64, f64) {
        let [t, l] = self.model.metacentric_heights();
        (t, l)
    }

    /// MSS's periods `(T_heave, T_roll, T_pitch)` (s).
    fn natural_periods(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.model.natural_periods();
        (a, b, c)
    }

    /// Undamped coupled periods `(T_heave, T_roll, T_pitch)` (s).
    fn coupled_natural_periods(&self) -> PyResult<(f64, f64, f64)> {
        let [a, b, c] = self.model.coupled_natural_periods().py()?;
        Ok((a, b, c))
    }

    #[getter]
    fn displaced_volume(&self) -> f64 {
        self.model.displaced_volume()
    }
}

impl crate::models::Row for Semisub {
    fn repr_string(&self) -> String {
        format!(
            "Semisub(mss_rig={})",
            if self.mss { "True" } else { "False" }
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let s = self;
        let e = s.model.environment();
        let args = (
            s.mss,
            e.water_density,
            e.gravity,
            e.current.speed,
            e.current.direction,
        )
            .into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Semisub {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The semi-submersible rig (see ``marine_dynamics.models.semisub``); pickles."""

    def __new__(
        cls,
        mss_rig: bool = False,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
    ) -> Semisub: ...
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
    def centers(self) -> tuple[_F, _F]:
        """``(r_cg, r_cb)`` (m), shapes (3,)."""
    def metacentric_heights(self) -> tuple[float, float]:
        """``[GM_T, GM_L]`` (m)."""
    def natural_periods(self) -> tuple[float, float, float]:
        """MSS's periods ``(T_heave, T_roll, T_pitch)`` (s)."""
    def coupled_natural_periods(self) -> tuple[float, float, float]:
        """Undamped coupled periods ``(T_heave, T_roll, T_pitch)`` (s)."""
    @property
    def displaced_volume(self) -> float: ...
"#;
}
