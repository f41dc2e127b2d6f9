//! Binding of `marine_core::environmental`: the loads `w(t, η, ν)` a `Simulator` applies to its
//! model. No physics here.

use std::sync::Arc;

use marine_core::environmental::{Disturbed, EarthFixedLoad, EnvironmentalLoad};
use marine_core::model::DynModel;
use marine_core::nalgebra::Vector3;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{marine_err, vector};
use crate::model::Core;

/// One load behind an `Arc`, shareable across the batch threads.
pub(crate) type SharedLoad = Arc<dyn EnvironmentalLoad<f64> + Send + Sync>;

/// One part of a [`Load`]: the load, its repr, and how to rebuild it (for pickling).
#[derive(Clone)]
struct Part {
    load: SharedLoad,
    repr: String,
    /// `(callable, args)` that rebuilds this part as a one-part `Load`.
    recipe: Arc<Py<PyTuple>>,
}

/// A sum of environmental loads on a 6-DOF model (N, N·m in `{b}` about the CO), evaluated in
/// Rust at every derivative of a `Simulator` built with `load=`.
#[pyclass(module = "marine_dynamics._native", name = "Load", frozen)]
pub struct Load {
    parts: Vec<Part>,
}

impl Load {
    /// The repr: the parts joined by ` + `.
    pub(crate) fn text(&self) -> String {
        self.parts
            .iter()
            .map(|p| p.repr.as_str())
            .collect::<Vec<_>>()
            .join(" + ")
    }

    /// The loads of every part, for `Disturbed`.
    pub(crate) fn shared(&self) -> Vec<SharedLoad> {
        self.parts.iter().map(|p| p.load.clone()).collect()
    }
}

/// `model` under `load`, checked to have a 6-DOF state `[η; ν; …]`.
pub(crate) fn disturbed(model: Core, load: &Load) -> PyResult<Core> {
    match (model.quaternion_index(), model.position_len()) {
        (Some(3), 7) | (None, 6) => Ok(Arc::new(Disturbed::new(model, load.shared()))),
        _ => Err(marine_err(
            "load needs a model with a 6-DOF state [eta; nu] (a 6-DOF craft or vehicle model); \
             this model has fewer degrees of freedom",
        )),
    }
}

#[pymethods]
impl Load {
    /// A force `force = [F_N, F_E, F_D]` (N) and a moment `moment` (N m) fixed in the NED frame,
    /// acting at the CO: `w = [R^T force; R^T moment]` (a steady wind or drift force).
    #[staticmethod]
    #[pyo3(signature = (force, moment = None))]
    fn earth_fixed(
        py: Python<'_>,
        force: &Bound<'_, PyAny>,
        moment: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let f: Vector3<f64> = vector(force, "force")?;
        let m: Vector3<f64> = match moment {
            Some(m) => vector(m, "moment")?,
            None => Vector3::zeros(),
        };
        let cls = py.get_type::<Load>().getattr("earth_fixed")?;
        let recipe = PyTuple::new(
            py,
            [
                cls,
                PyTuple::new(py, [f.as_slice().to_vec(), m.as_slice().to_vec()])?.into_any(),
            ],
        )?;
        Ok(Self {
            parts: vec![Part {
                load: Arc::new(EarthFixedLoad {
                    force: f,
                    moment: m,
                }),
                repr: format!(
                    "Load.earth_fixed(force=[{}, {}, {}], moment=[{}, {}, {}])",
                    f.x, f.y, f.z, m.x, m.y, m.z
                ),
                recipe: Arc::new(recipe.unbind()),
            }],
        })
    }

    /// The sum of two loads.
    fn __add__(&self, other: &Bound<'_, PyAny>) -> PyResult<Self> {
        let other = other.cast::<Load>().map_err(|_| {
            marine_err(format!(
                "a Load can only be added to a Load, got {}",
                other
                    .get_type()
                    .name()
                    .map(|n| n.to_string())
                    .unwrap_or_default()
            ))
        })?;
        let mut parts = self.parts.clone();
        parts.extend(other.get().parts.iter().cloned());
        Ok(Self { parts })
    }

    /// The number of loads summed.
    fn __len__(&self) -> usize {
        self.parts.len()
    }

    fn __repr__(&self) -> String {
        self.text()
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let parts = &slf.get().parts;
        if let [one] = parts.as_slice() {
            return Ok(one.recipe.bind(py).clone());
        }
        let singles = parts
            .iter()
            .map(|p| {
                Bound::new(
                    py,
                    Load {
                        parts: vec![p.clone()],
                    },
                )
            })
            .collect::<PyResult<Vec<_>>>()?;
        let sum = py.import("marine_dynamics._native")?.getattr("load_sum")?;
        PyTuple::new(
            py,
            [
                sum,
                PyTuple::new(py, [PyTuple::new(py, singles)?])?.into_any(),
            ],
        )
    }
}

/// The sum of the loads in `loads` (a sequence of `Load`), for unpickling.
#[pyfunction]
fn load_sum(loads: Vec<Bound<'_, Load>>) -> PyResult<Load> {
    let parts: Vec<Part> = loads
        .iter()
        .flat_map(|l| l.get().parts.iter().cloned())
        .collect();
    if parts.is_empty() {
        return Err(marine_err("load_sum needs at least one Load"));
    }
    Ok(Load { parts })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Load>()?;
    m.add_function(wrap_pyfunction!(load_sum, m)?)?;
    Ok(())
}
