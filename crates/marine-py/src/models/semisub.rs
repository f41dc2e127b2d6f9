//! Binding of the semi-submersible rig (`marine_core::models::semisub`).
//!
//! Only conversions: the physics lives in `marine_core::models::semisub`.

use marine_core::models::semisub::{RigData, Semisub as CoreSemisub};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, to_py1};
use crate::models::common::{Args, Env, env_args, environment, model_methods};

/// The semi-submersible (see `marine_dynamics.models.semisub`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Semisub", frozen)]
pub struct Semisub {
    pub(crate) model: CoreSemisub<f64>,
    mss: bool,
}

model_methods! {
    impl Semisub {
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
            /// `M_RB`, shape (6, 6).
            rigid_body_mass_matrix,
            /// `M_A`, shape (6, 6).
            added_mass_matrix,
            /// `D`, shape (6, 6).
            damping_matrix,
            /// `G`, shape (6, 6).
            restoring_matrix,
        ];
        getters: [
            /// The displaced volume `∇` (m³).
            displaced_volume: f64,
        ];
    }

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
        let current = [current_speed, current_direction, 0.0];
        let env = environment(water_density, gravity, None, current)?;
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
}

impl crate::models::Row for Semisub {
    const ENV: &'static [Env] = &[
        Env::WaterDensity,
        Env::Gravity,
        Env::CurrentSpeed,
        Env::CurrentDirection,
    ];

    fn repr_string(&self) -> String {
        format!(
            "Semisub(mss_rig={})",
            if self.mss { "True" } else { "False" }
        )
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let mut args = vec![self.mss.into_pyobject(py)?.to_owned().into_any()];
        args.extend(env_args(py, self.model.environment(), Self::ENV)?);
        Ok((PyTuple::new(py, args)?, None))
    }
}

impl Semisub {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The semi-submersible rig (see ``marine_dynamics.models.semisub``); pickles."""

    def __new__(
        cls,
        mss_rig: bool = False,
        {environment}
    ) -> Semisub: ...
    def centers(self) -> tuple[_F, _F]:
        """``(r_cg, r_cb)`` (m), shapes (3,)."""
    def metacentric_heights(self) -> tuple[float, float]:
        """``[GM_T, GM_L]`` (m)."""
    def natural_periods(self) -> tuple[float, float, float]:
        """MSS's periods ``(T_heave, T_roll, T_pitch)`` (s)."""
    def coupled_natural_periods(self) -> tuple[float, float, float]:
        """Undamped coupled periods ``(T_heave, T_roll, T_pitch)`` (s)."""
"#;
}
