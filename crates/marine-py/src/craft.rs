//! Binding of `marine_core::craft::Craft` and its TOML/JSON configuration.

use marine_core::config::CraftConfig;
use marine_core::craft::Craft as CoreCraft;
use marine_core::kinematics::pose::Pose;
use marine_core::model::Vessel;
use marine_core::nalgebra::{SVector, Vector6};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{
    IntoPy, array, finite_result, marine_err, to_py1_finite, to_py2, to_py2_finite, vector,
};

fn config_err(e: marine_core::config::ConfigError) -> PyErr {
    marine_err(e.to_string())
}

/// A pose from `eta` of shape (6,) (Euler) or (7,) (quaternion).
fn pose(eta: &Bound<'_, PyAny>) -> PyResult<Pose<f64>> {
    let (shape, _) = array(eta, "eta")?;
    match shape.as_slice() {
        [6] => Pose::from_euler(&vector::<6>(eta, "eta")?).py(),
        [7] => Pose::from_quaternion(&vector::<7>(eta, "eta")?)
            .map_err(|e| marine_err(format!("eta[3:7] must be a unit quaternion: {e}"))),
        _ => Err(marine_err(format!(
            "eta must have shape (6,) (Euler angles) or (7,) (quaternion), got {shape:?}"
        ))),
    }
}

/// A marine craft built from its parts (see `marine_dynamics.Craft`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Craft", frozen)]
pub struct Craft {
    config: CraftConfig,
    pub(crate) model: CoreCraft,
}

impl Craft {
    /// The core craft.
    pub fn core(&self) -> &CoreCraft {
        &self.model
    }

    fn build(py: Python<'_>, config: CraftConfig) -> PyResult<Py<Self>> {
        let model = config.build().map_err(config_err)?;
        Py::new(py, Self { config, model }.init(py)?)
    }
}

#[pymethods]
impl Craft {
    /// Parses and builds a craft from TOML text.
    #[staticmethod]
    fn from_toml_str(py: Python<'_>, text: &str) -> PyResult<Py<Self>> {
        Self::build(py, CraftConfig::from_toml_str(text).map_err(config_err)?)
    }

    /// Parses and builds a craft from JSON text.
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Py<Self>> {
        Self::build(py, CraftConfig::from_json_str(text).map_err(config_err)?)
    }

    /// Reads and builds a craft from a TOML file.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Py<Self>> {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            pyo3::exceptions::PyOSError::new_err(format!("cannot read {}: {e}", path.display()))
        })?;
        Self::from_toml_str(py, &text)
    }

    /// Builds a craft from a dict with the structure of the TOML file.
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Py<Self>> {
        if !d.is_instance_of::<pyo3::types::PyDict>() {
            return Err(marine_err("d must be a dict"));
        }
        let text: String = py
            .import("json")?
            .call_method1("dumps", (d,))
            .map_err(|e| {
                marine_err(format!(
                    "d must hold only numbers, strings, lists and dicts: {e}"
                ))
            })?
            .extract()?;
        Self::from_json(py, &text)
    }

    /// The configuration as a dict (the inverse of `from_dict`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?.call_method1("loads", (self.to_json()?,))
    }

    /// The configuration as JSON text.
    fn to_json(&self) -> PyResult<String> {
        self.config.to_json_string().map_err(config_err)
    }

    /// The configuration as TOML text.
    fn to_toml(&self) -> PyResult<String> {
        self.config.to_toml_string().map_err(config_err)
    }

    /// The name given in the configuration, or None.
    #[getter]
    fn name(&self) -> Option<String> {
        self.config.name.clone()
    }

    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.model.mass_matrix())
    }

    fn mass_matrix_inverse<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix_inverse())
    }

    fn coriolis<'py>(
        &self,
        py: Python<'py>,
        nu: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        to_py2_finite(
            py,
            &self.model.coriolis(&vector::<6>(nu, "nu")?),
            "Craft.coriolis",
            "nu",
        )
    }

    fn damping<'py>(
        &self,
        py: Python<'py>,
        nu_r: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        to_py2_finite(
            py,
            &self.model.damping(&vector::<6>(nu_r, "nu_r")?),
            "Craft.damping",
            "nu_r",
        )
    }

    fn restoring<'py>(
        &self,
        py: Python<'py>,
        eta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        to_py1_finite(
            py,
            &self.model.restoring(&pose(eta)?),
            "Craft.restoring",
            "eta",
        )
    }

    fn kinetic_energy(&self, nu: &Bound<'_, PyAny>) -> PyResult<f64> {
        let e = self.model.kinetic_energy(&vector::<6>(nu, "nu")?);
        finite_result([&e], "Craft.kinetic_energy", "nu")?;
        Ok(e)
    }

    fn acceleration<'py>(
        &self,
        py: Python<'py>,
        eta: &Bound<'py, PyAny>,
        nu: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = pose(eta)?;
        let nu = vector::<6>(nu, "nu")?;
        let tau: Vector6<f64> = vector(tau, "tau")?;
        to_py1_finite(
            py,
            &self.model.acceleration_at(&p, &nu, &tau).py()?,
            "Craft.acceleration",
            "eta, nu and tau",
        )
    }

    /// `x_dot = f(x, tau + w)` for 12 (Euler) or 13 (quaternion) states: the inputs of a
    /// craft are the generalised forces `tau` (N, N m); an external force `w` (N, N m, in `{b}`
    /// about the CO; `None` for none) is added to them, as `Model.derivative` adds it;
    /// time-invariant, so `t` is not used.
    #[pyo3(signature = (x, tau, t = 0.0, w = None))]
    fn derivative<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        t: f64,
        w: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let _ = t;
        let mut tau: Vector6<f64> = vector(tau, "tau")?;
        if let Some(w) = w {
            tau += vector::<6>(w, "w")?;
        }
        let (shape, _) = array(x, "x")?;
        match shape.as_slice() {
            [12] => {
                let x: SVector<f64, 12> = vector(x, "x")?;
                to_py1_finite(
                    py,
                    &self.model.derivative_euler(&x, &tau).py()?,
                    "Craft.derivative",
                    "x and tau",
                )
            }
            [13] => {
                let x: SVector<f64, 13> = vector(x, "x")?;
                to_py1_finite(
                    py,
                    &self.model.derivative_quaternion(&x, &tau).py()?,
                    "Craft.derivative",
                    "x and tau",
                )
            }
            _ => Err(marine_err(format!(
                "x must have shape (12,) ([eta; nu] with Euler angles) or (13,) (with a quaternion), got {shape:?}"
            ))),
        }
    }
}

impl crate::models::Row for Craft {
    fn repr_string(&self) -> String {
        match &self.config.name {
            Some(n) => format!("Craft(name={n:?}, mass={} kg)", self.config.rigid_body.mass),
            None => format!("Craft(mass={} kg)", self.config.rigid_body.mass),
        }
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        Ok((PyTuple::new(py, [self.to_json()?])?, None))
    }

    const CTOR: Option<&'static str> = Some("from_json");
}

impl Craft {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """A marine craft built from its parts: rigid body, added mass, damping, restoring, environment.

    ``M nu_dot + C(nu) nu + D(nu_r) nu_r + g(eta) = tau`` with ``nu_r = nu - nu_c``; SI units.
    Build it from TOML (:meth:`from_toml`, :meth:`from_toml_str`), a dict (:meth:`from_dict`) or
    JSON (:meth:`from_json`); unknown fields and invalid values raise ``MarineError`` naming the
    section and field. Craft objects are immutable, pickle and copy.
    """

    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> Craft:
        """Read and build a craft from a TOML file."""
    @staticmethod
    def from_toml_str(text: str) -> Craft:
        """Build a craft from TOML text."""
    @staticmethod
    def from_json(text: str) -> Craft:
        """Build a craft from JSON text."""
    @staticmethod
    def from_dict(d: dict[str, Any]) -> Craft:
        """Build a craft from a dict with the structure of the TOML file."""
    def to_dict(self) -> dict[str, Any]:
        """The configuration as a dict (``Craft.from_dict(c.to_dict())`` is the same craft)."""
    def to_json(self) -> str:
        """The configuration as JSON text."""
    def to_toml(self) -> str:
        """The configuration as TOML text."""
    @property
    def name(self) -> str | None:
        """The ``name`` field of the configuration."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6) (kg, kg m, kg m^2)."""
    def mass_matrix_inverse(self) -> _F:
        """``M^-1``, shape (6, 6), computed once when the craft was built."""
    def coriolis(self, nu: ArrayLike) -> _F:
        """``C(nu) = C_RB(nu) + C_A(nu)``, shape (6, 6); skew-symmetric."""
    def damping(self, nu_r: ArrayLike) -> _F:
        """``D(nu_r) = D + D_n(nu_r)``, shape (6, 6)."""
    def restoring(self, eta: ArrayLike) -> _F:
        """``g(eta)`` (N, N m), shape (6,); ``eta`` of shape (6,) or (7,) (quaternion)."""
    def kinetic_energy(self, nu: ArrayLike) -> float:
        """``1/2 nu^T M nu`` (J)."""
    def acceleration(self, eta: ArrayLike, nu: ArrayLike, tau: ArrayLike) -> _F:
        """``nu_dot`` (m/s^2, rad/s^2) under the total generalised force ``tau``, with current."""
    def derivative(
        self, x: ArrayLike, tau: ArrayLike, t: float = 0.0, w: ArrayLike | None = None
    ) -> _F:
        """``x_dot`` for ``x = [eta; nu]``, shape (12,) (Euler) or (13,) (quaternion), under
        ``tau + w``."""
"#;
}
