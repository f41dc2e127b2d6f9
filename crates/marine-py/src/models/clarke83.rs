//! Binding of the Clarke (1983) linear maneuvering model (`marine_core::models::clarke83`).
//!
//! Only conversions: the physics lives in `marine_core::models::clarke83`.

use marine_core::models::clarke83::{Clarke83 as CoreClarke83, Clarke83Params, Rudder};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, scalar, to_py1, to_py2};
use crate::models::common::{Args, Env, env_args, environment, model_methods};

/// The Clarke (1983) ship (see `marine_dynamics.models.clarke83`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Clarke83", frozen)]
pub struct Clarke83 {
    pub(crate) model: CoreClarke83<f64>,
}

model_methods! {
    impl Clarke83 {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(6);
        matrices: [
            /// The mass matrix `M`, shape (3, 3).
            mass_matrix,
        ];
        getters: [
            /// The length `L` (m).
            length: f64,
            /// The mass `m` (kg).
            mass: f64,
        ];
    }

    #[new]
    #[pyo3(signature = (
        length, beam, draft, block_coefficient, r66, xg, t_surge = None, rudder_area = None,
        rudder_lift_slope = None, rudder_x = None, water_density = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        length: f64,
        beam: f64,
        draft: f64,
        block_coefficient: f64,
        r66: f64,
        xg: f64,
        t_surge: Option<f64>,
        rudder_area: Option<f64>,
        rudder_lift_slope: Option<f64>,
        rudder_x: Option<f64>,
        water_density: Option<f64>,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let length = scalar(length, "length")?;
        let beam = scalar(beam, "beam")?;
        let draft = scalar(draft, "draft")?;
        let est = Rudder::estimate(length, beam, draft, 1.5).py()?;
        let params = Clarke83Params {
            length,
            beam,
            draft,
            block_coefficient: scalar(block_coefficient, "block_coefficient")?,
            r66: scalar(r66, "r66")?,
            xg: scalar(xg, "xg")?,
            t_surge: t_surge.unwrap_or(length),
            rudder: Rudder {
                area: rudder_area.unwrap_or(est.area),
                lift_slope: rudder_lift_slope.unwrap_or(est.lift_slope),
                x: rudder_x.unwrap_or(est.x),
            },
        };
        let env = environment(water_density, None, None, [0.0; 3])?;
        let model = CoreClarke83::new(params, env).py()?;
        Self { model }.init(py)
    }

    /// `N(U)` at the speed `U` (m/s), shape (3, 3).
    fn damping_matrix<'py>(
        &self,
        py: Python<'py>,
        speed: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(to_py2(
            py,
            &self.model.damping_matrix(scalar(speed, "speed")?),
        ))
    }

    /// The rudder force `[0, Y, N]` (N, N m) at the speed `U` (m/s) and rudder angle (rad).
    fn rudder_force<'py>(
        &self,
        py: Python<'py>,
        speed: f64,
        delta: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(to_py1(
            py,
            &self
                .model
                .rudder_force(scalar(speed, "speed")?, scalar(delta, "delta")?),
        ))
    }
}

impl crate::models::Row for Clarke83 {
    const ENV: &'static [Env] = &[Env::WaterDensity];

    fn repr_string(&self) -> String {
        let p = self.model.params();
        format!(
            "Clarke83(L={}, B={}, T={}, Cb={}, R66={}, xg={}, T_surge={})",
            p.length, p.beam, p.draft, p.block_coefficient, p.r66, p.xg, p.t_surge
        )
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let p = self.model.params();
        let (r, e) = (&p.rudder, self.model.environment());
        let own = [
            p.length,
            p.beam,
            p.draft,
            p.block_coefficient,
            p.r66,
            p.xg,
            p.t_surge,
        ];
        let mut args = Vec::with_capacity(11);
        for v in own.into_iter().chain([r.area, r.lift_slope, r.x]) {
            args.push(v.into_pyobject(py)?.into_any());
        }
        args.extend(env_args(py, e, Self::ENV)?);
        Ok((PyTuple::new(py, args)?, None))
    }
}

impl Clarke83 {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Clarke (1983) linear maneuvering model (see ``marine_dynamics.models.clarke83``)."""

    def __new__(
        cls,
        length: float,
        beam: float,
        draft: float,
        block_coefficient: float,
        r66: float,
        xg: float,
        t_surge: float | None = None,
        rudder_area: float | None = None,
        rudder_lift_slope: float | None = None,
        rudder_x: float | None = None,
        {environment}
    ) -> Clarke83: ...
    def damping_matrix(self, speed: float) -> _F:
        """``N(U)`` at the speed ``U`` (m/s), shape (3, 3)."""
    def rudder_force(self, speed: float, delta: float) -> _F:
        """The rudder force ``[0, Y, N]`` (N, N m) at speed ``U`` (m/s) and rudder angle (rad)."""
"#;
}
