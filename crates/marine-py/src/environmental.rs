//! Binding of `marine_core::environmental`: the loads `w(t, η, ν)` a `Simulator` applies to its
//! model. No physics here.

use std::sync::Arc;

use marine_core::environmental::{
    Disturbed, EarthFixedLoad, EnvironmentalLoad, MorisonWaveLoad, WindLoad,
};
use marine_core::model::DynModel;
use marine_core::nalgebra::Vector3;
use marine_core::random::Rng;
use marine_core::wind::gust::{Harmonic, harmonics};
use marine_core::wind::{Blendermann, Isherwood};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{CountArg, RealArg, marine_err, vector};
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

impl Load {
    /// A one-part load; without a `recipe` it does not pickle.
    fn one(
        py: Python<'_>,
        load: SharedLoad,
        repr: String,
        recipe: Option<Bound<'_, PyTuple>>,
    ) -> PyResult<Self> {
        let recipe = match recipe {
            Some(r) => r,
            None => PyTuple::new(
                py,
                [
                    py.import("marine_dynamics._native")?
                        .getattr("_unpicklable_load")?,
                    PyTuple::new(py, [repr.clone()])?.into_any(),
                ],
            )?,
        };
        Ok(Self {
            parts: vec![Part {
                load,
                repr,
                recipe: Arc::new(recipe.unbind()),
            }],
        })
    }
}

/// Raised when a load built without a recipe is unpickled.
#[pyfunction]
fn _unpicklable_load(repr: String) -> PyResult<Load> {
    Err(marine_err(format!(
        "{repr} was built without a recipe and cannot be unpickled; build it with \
         marine_dynamics.environmental"
    )))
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

    /// The Morison wave loads of slender members in a sea (`marine_core::environmental::
    /// MorisonWaveLoad`): `members` rows `(position, axis, diameter, length, drag_coefficient or
    /// None, added_mass_coefficient, order, segments)` as `waves.WaveMember`; water density,
    /// viscosity and current for the drag; `excess` removes the still-water part. `recipe`
    /// `(callable, args)` rebuilds it for pickling (the Python wrapper passes it).
    #[staticmethod]
    #[pyo3(signature = (sea, members, excess = false, water_density = None,
        kinematic_viscosity = None, current_speed = RealArg::val(0.0),
        current_direction = RealArg::val(0.0), recipe = None))]
    #[allow(clippy::too_many_arguments)]
    fn morison(
        py: Python<'_>,
        sea: &Bound<'_, crate::sea::Sea>,
        members: Vec<Bound<'_, PyTuple>>,
        excess: bool,
        water_density: Option<RealArg>,
        kinematic_viscosity: Option<RealArg>,
        current_speed: RealArg,
        current_direction: RealArg,
        recipe: Option<Bound<'_, PyTuple>>,
    ) -> PyResult<Self> {
        if members.is_empty() {
            return Err(marine_err("members must hold at least one member"));
        }
        let mut ms = Vec::with_capacity(members.len());
        for (i, m) in members.iter().enumerate() {
            if m.len() != 8 {
                return Err(marine_err(format!(
                    "members[{i}] must be (position, axis, diameter, length, drag_coefficient, \
                     added_mass_coefficient, order, segments), got {} items",
                    m.len()
                )));
            }
            let cd: Option<RealArg> = m.get_item(4)?.extract()?;
            let order: CountArg<'_> = m.get_item(6)?.extract()?;
            let segments: CountArg<'_> = m.get_item(7)?.extract()?;
            ms.push(
                crate::wave_loads::wave_member(
                    &m.get_item(0)?,
                    &m.get_item(1)?,
                    m.get_item(2)?.extract()?,
                    m.get_item(3)?.extract()?,
                    cd,
                    m.get_item(5)?.extract()?,
                    &order,
                    &segments,
                )
                .map_err(|e| marine_err(format!("members[{i}]: {e}")))?,
            );
        }
        let (env, _) = crate::wave_loads::load_env(
            water_density,
            None,
            kinematic_viscosity,
            RealArg::val(
                sea.get()
                    .core()
                    .components()
                    .first()
                    .map_or(f64::INFINITY, |c| c.depth),
            ),
            current_speed,
            current_direction,
        )?;
        let load = MorisonWaveLoad {
            field: sea.get().core().clone(),
            members: ms,
            env,
            excess,
        };
        let n = load.members.len();
        Self::one(
            py,
            Arc::new(load),
            format!("Load.morison(<sea>, <{n} members>, excess={excess})"),
            recipe,
        )
    }

    /// The wind load of a surface craft (`marine_core::environmental::WindLoad`): `model`
    /// `"blendermann"` (`parameters = [A_Fw, A_Lw, s_H, s_L, L_oa]`, `ship_type` a name or MSS
    /// number) or `"isherwood"` (`parameters = [L_oa, B, A_Lw, A_Fw, A_SS, S, C, M]`), a mean
    /// wind `speed` (m/s) towards `direction` (rad), an optional gust `(kind, a, b)` as
    /// `wind.gust_realisation` (`harmonics` over `gust_range` Hz, from `seed`).
    #[staticmethod]
    #[pyo3(signature = (model, parameters, speed, direction, ship_type = None, gust = None,
        gust_range = (0.001, 0.5), harmonics_ = CountArg::Value(100), seed = CountArg::Value(0),
        air_density = RealArg::val(marine_core::wind::AIR_DENSITY), recipe = None))]
    #[allow(clippy::too_many_arguments)]
    fn wind(
        py: Python<'_>,
        model: &str,
        parameters: Vec<f64>,
        speed: RealArg,
        direction: RealArg,
        ship_type: Option<&Bound<'_, PyAny>>,
        gust: Option<(String, f64, f64)>,
        gust_range: (f64, f64),
        harmonics_: CountArg<'_>,
        seed: CountArg<'_>,
        air_density: RealArg,
        recipe: Option<Bound<'_, PyTuple>>,
    ) -> PyResult<Self> {
        let speed = speed.get("speed")?;
        if speed < 0.0 {
            return Err(marine_err(format!("speed must be >= 0 m/s, got {speed}")));
        }
        let direction = direction.get("direction")?;
        let rho = air_density.get("air_density")?;
        if rho <= 0.0 {
            return Err(marine_err(format!("air_density must be > 0, got {rho}")));
        }
        let h: Vec<Harmonic<f64>> = match &gust {
            None => Vec::new(),
            Some((kind, a, b)) => {
                let n = harmonics_.get("harmonics", 1_000_000)?;
                if n == 0 {
                    return Err(marine_err("harmonics must be >= 1"));
                }
                let s = crate::wind::spectrum(kind, *a, *b)?;
                let mut h = vec![Harmonic::default(); n];
                harmonics(
                    &s,
                    gust_range.0,
                    gust_range.1,
                    &mut Rng::new(seed.get("seed", usize::MAX)? as u64),
                    &mut h,
                )
                .map_err(|e| crate::wind::named("gust_range", e))?;
                h
            }
        };
        let repr =
            format!("Load.wind({model:?}, speed={speed}, direction={direction}, gust={gust:?})");
        let p = |n: usize| -> PyResult<()> {
            if parameters.len() != n {
                return Err(marine_err(format!(
                    "parameters of {model:?} must have {n} numbers, got {}",
                    parameters.len()
                )));
            }
            Ok(())
        };
        let load: SharedLoad = match model {
            "blendermann" => {
                p(5)?;
                let ship = ship_type
                    .ok_or_else(|| marine_err("ship_type is needed for \"blendermann\""))?;
                let c = Blendermann::new(
                    crate::wind::ship_type(ship)?,
                    parameters[0],
                    parameters[1],
                    parameters[2],
                    parameters[3],
                    parameters[4],
                )
                .map_err(|e| crate::wind::named("parameters", e))?;
                Arc::new(WindLoad {
                    coefficients: c,
                    speed,
                    direction,
                    gust: h,
                    air_density: rho,
                })
            }
            "isherwood" => {
                p(8)?;
                let q = &parameters;
                let c = Isherwood::new(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7])
                    .map_err(|e| crate::wind::named("parameters", e))?;
                Arc::new(WindLoad {
                    coefficients: c,
                    speed,
                    direction,
                    gust: h,
                    air_density: rho,
                })
            }
            other => {
                return Err(marine_err(format!(
                    "model must be \"blendermann\" or \"isherwood\", got {other:?}"
                )));
            }
        };
        Self::one(py, load, repr, recipe)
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
    m.add_function(wrap_pyfunction!(_unpicklable_load, m)?)?;
    Ok(())
}
