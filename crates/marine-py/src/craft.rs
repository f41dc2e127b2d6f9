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
#[pyclass(module = "marine_dynamics._native", name = "Craft", frozen)]
pub struct Craft {
    config: CraftConfig,
    craft: CoreCraft,
}

impl Craft {
    /// The core craft.
    pub fn core(&self) -> &CoreCraft {
        &self.craft
    }

    /// The `repr` text.
    pub fn repr_string(&self) -> String {
        self.__repr__()
    }

    fn build(config: CraftConfig) -> PyResult<Self> {
        let craft = config.build().map_err(config_err)?;
        Ok(Self { config, craft })
    }
}

/// State names of a craft: `[η; ν]` with Euler angles or a quaternion.
const CRAFT_STATES_EULER: [&str; 12] = [
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r",
];
const CRAFT_STATES_QUATERNION: [&str; 13] = [
    "x", "y", "z", "eta", "eps1", "eps2", "eps3", "u", "v", "w", "p", "q", "r",
];
/// Input names of a craft: `τ = [X, Y, Z, K, M, N]`.
const CRAFT_INPUTS: [&str; 6] = ["X", "Y", "Z", "K", "M", "N"];

impl crate::models::Simulable for Craft {
    fn sim_model(&self, attitude: &str) -> PyResult<std::sync::Arc<dyn crate::models::DynModel>> {
        let c = self.craft.clone();
        match attitude {
            "euler" => Ok(crate::models::erase_linearizable::<_, 12, 6>(
                c,
                &CRAFT_STATES_EULER,
                &CRAFT_INPUTS,
            )),
            "quaternion" => Ok(crate::models::erase_linearizable::<_, 13, 6>(
                c,
                &CRAFT_STATES_QUATERNION,
                &CRAFT_INPUTS,
            )),
            other => Err(crate::models::unsupported_attitude(
                "Craft",
                other,
                &["euler", "quaternion"],
            )),
        }
    }

    fn repr_string(&self) -> String {
        self.__repr__()
    }
}

#[pymethods]
impl Craft {
    /// Parses and builds a craft from TOML text.
    #[staticmethod]
    fn from_toml_str(text: &str) -> PyResult<Self> {
        Self::build(CraftConfig::from_toml_str(text).map_err(config_err)?)
    }

    /// Parses and builds a craft from JSON text.
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Self> {
        Self::build(CraftConfig::from_json_str(text).map_err(config_err)?)
    }

    /// Reads and builds a craft from a TOML file.
    #[staticmethod]
    fn from_toml(path: std::path::PathBuf) -> PyResult<Self> {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            pyo3::exceptions::PyOSError::new_err(format!("cannot read {}: {e}", path.display()))
        })?;
        Self::from_toml_str(&text)
    }

    /// Builds a craft from a dict with the structure of the TOML file.
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Self> {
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
        Self::from_json(&text)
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
        to_py2(py, &self.craft.mass_matrix())
    }

    fn mass_matrix_inverse<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.craft.mass_matrix_inverse())
    }

    fn coriolis<'py>(
        &self,
        py: Python<'py>,
        nu: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        to_py2_finite(
            py,
            &self.craft.coriolis(&vector::<6>(nu, "nu")?),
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
            &self.craft.damping(&vector::<6>(nu_r, "nu_r")?),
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
            &self.craft.restoring(&pose(eta)?),
            "Craft.restoring",
            "eta",
        )
    }

    fn kinetic_energy(&self, nu: &Bound<'_, PyAny>) -> PyResult<f64> {
        let e = self.craft.kinetic_energy(&vector::<6>(nu, "nu")?);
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
            &self.craft.acceleration_at(&p, &nu, &tau).py()?,
            "Craft.acceleration",
            "eta, nu and tau",
        )
    }

    fn derivative<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let tau: Vector6<f64> = vector(tau, "tau")?;
        let (shape, _) = array(x, "x")?;
        match shape.as_slice() {
            [12] => {
                let x: SVector<f64, 12> = vector(x, "x")?;
                to_py1_finite(
                    py,
                    &self.craft.derivative_euler(&x, &tau).py()?,
                    "Craft.derivative",
                    "x and tau",
                )
            }
            [13] => {
                let x: SVector<f64, 13> = vector(x, "x")?;
                to_py1_finite(
                    py,
                    &self.craft.derivative_quaternion(&x, &tau).py()?,
                    "Craft.derivative",
                    "x and tau",
                )
            }
            _ => Err(marine_err(format!(
                "x must have shape (12,) ([eta; nu] with Euler angles) or (13,) (with a quaternion), got {shape:?}"
            ))),
        }
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let ctor = slf.get_type().getattr("from_json")?;
        let args = PyTuple::new(py, [slf.get().to_json()?])?;
        Ok((ctor, args))
    }

    fn __repr__(&self) -> String {
        match &self.config.name {
            Some(n) => format!("Craft(name={n:?}, mass={} kg)", self.config.rigid_body.mass),
            None => format!("Craft(mass={} kg)", self.config.rigid_body.mass),
        }
    }
}

/// Registers the class.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Craft>()
}
