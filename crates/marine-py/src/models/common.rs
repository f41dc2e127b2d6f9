//! What the model classes share: the environment keywords of their constructors (checks, `repr`
//! text, pickled arguments, stub parameters) and the [`model_methods!`] macro that writes their
//! plain members (`speed`, matrices, scalar getters) and lists them for the stub generator.

use marine_core::{Current, Environment};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::convert::{IntoPy, marine_err, scalar};

/// What [`crate::models::Row::args`] returns: `(args, kwargs)` of the constructor.
pub type Args<'py> = PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, PyDict>>)>;

/// One environment keyword of a model constructor, named after its field of
/// [`marine_core::Environment`] (`current_*` for the fields of [`marine_core::Current`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Env {
    /// `water_density` `ρ` (kg/m³); `None` takes the core's default.
    WaterDensity,
    /// `gravity` `g` (m/s²); `None` takes the core's default.
    Gravity,
    /// `kinematic_viscosity` `ν` (m²/s); `None` takes the core's default.
    KinematicViscosity,
    /// `current_speed` `V_c ≥ 0` (m/s), default 0.
    CurrentSpeed,
    /// `current_direction` `β_c` (rad, the direction the current flows to, from north), default 0.
    CurrentDirection,
    /// `current_vertical` `w_c` (m/s, positive down), default 0.
    CurrentVertical,
}

/// `water_density, gravity, current_speed, current_direction, current_vertical`: the
/// environment keywords of most 6-DOF vessel models.
pub const VESSEL_ENV: &[Env] = &[
    Env::WaterDensity,
    Env::Gravity,
    Env::CurrentSpeed,
    Env::CurrentDirection,
    Env::CurrentVertical,
];

/// `current_speed, current_direction`: a horizontal current only.
pub const HORIZONTAL_CURRENT: &[Env] = &[Env::CurrentSpeed, Env::CurrentDirection];

impl Env {
    /// The keyword's name.
    pub const fn name(self) -> &'static str {
        match self {
            Env::WaterDensity => "water_density",
            Env::Gravity => "gravity",
            Env::KinematicViscosity => "kinematic_viscosity",
            Env::CurrentSpeed => "current_speed",
            Env::CurrentDirection => "current_direction",
            Env::CurrentVertical => "current_vertical",
        }
    }

    /// The keyword's value in `e`.
    pub fn value(self, e: &Environment<f64>) -> f64 {
        match self {
            Env::WaterDensity => e.water_density,
            Env::Gravity => e.gravity,
            Env::KinematicViscosity => e.kinematic_viscosity,
            Env::CurrentSpeed => e.current.speed,
            Env::CurrentDirection => e.current.direction,
            Env::CurrentVertical => e.current.vertical,
        }
    }

    /// The keyword as a parameter of `__new__` in `_native.pyi`.
    pub const fn stub(self) -> &'static str {
        match self {
            Env::WaterDensity => "water_density: float | None = None",
            Env::Gravity => "gravity: float | None = None",
            Env::KinematicViscosity => "kinematic_viscosity: float | None = None",
            Env::CurrentSpeed => "current_speed: float = 0.0",
            Env::CurrentDirection => "current_direction: float = 0.0",
            Env::CurrentVertical => "current_vertical: float = 0.0",
        }
    }
}

/// The validated environment of a model constructor: the core's defaults overridden by
/// `water_density`, `gravity`, `kinematic_viscosity` where given, and the current
/// `[speed, direction, vertical]` (m/s, rad, m/s; each finite, `speed ≥ 0`). Errors name the
/// keyword.
///
/// # Errors
/// `MarineError` for an invalid value.
pub fn environment(
    water_density: Option<f64>,
    gravity: Option<f64>,
    kinematic_viscosity: Option<f64>,
    [speed, direction, vertical]: [f64; 3],
) -> PyResult<Environment<f64>> {
    let mut env = Environment::<f64>::default();
    env.water_density = water_density.unwrap_or(env.water_density);
    env.gravity = gravity.unwrap_or(env.gravity);
    env.kinematic_viscosity = kinematic_viscosity.unwrap_or(env.kinematic_viscosity);
    env.validate().py()?;
    env.current = Current {
        speed: scalar(speed, "current_speed")?,
        direction: scalar(direction, "current_direction")?,
        vertical: scalar(vertical, "current_vertical")?,
    };
    if speed < 0.0 {
        return Err(marine_err(format!(
            "current_speed must be >= 0, got {speed}"
        )));
    }
    Ok(env)
}

/// `"water_density=1025, gravity=9.81, …"`: the keywords `keys` of `e` for a `repr`.
pub fn env_repr(e: &Environment<f64>, keys: &[Env]) -> String {
    let parts: Vec<String> = keys
        .iter()
        .map(|k| format!("{}={}", k.name(), k.value(e)))
        .collect();
    parts.join(", ")
}

/// The values of the keywords `keys` of `e`, in order, as constructor arguments.
pub fn env_args<'py>(
    py: Python<'py>,
    e: &Environment<f64>,
    keys: &[Env],
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    keys.iter()
        .map(|k| Ok(k.value(e).into_pyobject(py)?.into_any()))
        .collect()
}

/// A member that [`model_methods!`] wrote, for the stub generator.
pub struct Member {
    /// `"getter"` (a property), `"matrix"` (a method returning an array) or `"speed"`
    /// (`speed(x) -> float`).
    pub kind: &'static str,
    /// The Python name.
    pub name: &'static str,
    /// The Rust type of a getter (`"f64"`, `"(f64, f64)"`, …); empty for the others.
    pub ty: &'static str,
    /// The doc comment (Markdown, one line per `///` line).
    pub doc: &'static str,
}

/// The members a class's [`model_methods!`] wrote (none for a class without it).
pub trait Members {
    /// The generated members, in order.
    const MEMBERS: &'static [Member] = &[];
}

/// The `#[pymethods]` block of a model class with its plain members written from one line each
/// (pyo3 allows one `#[pymethods]` block per class), and the class's [`Members`] for the stub:
///
/// ```ignore
/// model_methods! {
///     impl Mariner {
///         speed: fixed(7);                          // speed(x) of a 7-state x
///         matrices: [mass_matrix_prime];            // to_py2(self.model.mass_matrix_prime())
///         getters: [length: f64, rudder_time_constant: f64 = |m| m.rudder().time_constant];
///     }
///     // … the class's own #[pymethods] items
/// }
/// ```
///
/// `speed: forms(NE, NQ, "[eta; nu]")` reads a state of the Euler form (`NE` states) or the
/// quaternion form (`NQ`). A getter without `= |m| …` is `self.model.<name>()`. Doc comments
/// (`///`) on each entry become the Python docstrings and the stub's.
macro_rules! model_methods {
    (
        impl $class:ident {
            $(speed: $(#[doc = $sdoc:literal])* $skind:ident ($($sarg:tt)*);)?
            $(matrices: [$($(#[doc = $mdoc:literal])* $mat:ident),* $(,)?];)?
            $(getters: [$(
                $(#[doc = $gdoc:literal])* $get:ident : $ty:ty $(= |$m:ident| $e:expr)?
            ),* $(,)?];)?
        }
        $($rest:tt)*
    ) => {
        #[pyo3::pymethods]
        impl $class {
            $(
                $(#[doc = $sdoc])*
                fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
                    model_methods!(@speed self, x, $skind($($sarg)*))
                }
            )?
            $($(
                $(#[doc = $mdoc])*
                fn $mat<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
                    crate::convert::to_py2(py, self.model.$mat())
                }
            )*)?
            $($(
                $(#[doc = $gdoc])*
                #[getter]
                fn $get(&self) -> $ty {
                    model_methods!(@get (&self.model) $get $(|$m| $e)?)
                }
            )*)?
            $($rest)*
        }

        impl crate::models::common::Members for $class {
            const MEMBERS: &'static [crate::models::common::Member] = &[
                $(crate::models::common::Member {
                    kind: "speed",
                    name: "speed",
                    ty: "",
                    doc: concat!($($sdoc, "\n",)* ""),
                },)?
                $($(crate::models::common::Member {
                    kind: "matrix",
                    name: stringify!($mat),
                    ty: "",
                    doc: concat!($($mdoc, "\n",)* ""),
                },)*)?
                $($(crate::models::common::Member {
                    kind: "getter",
                    name: stringify!($get),
                    ty: stringify!($ty),
                    doc: concat!($($gdoc, "\n",)* ""),
                },)*)?
            ];
        }
    };
    (@speed $s:ident, $x:ident, fixed($n:literal)) => {{
        let x: marine_core::nalgebra::SVector<f64, $n> = crate::convert::vector($x, "x")?;
        Ok($s.model.speed(&x))
    }};
    (@speed $s:ident, $x:ident, forms($ne:literal, $nq:literal, $layout:literal)) => {
        Ok(
            match crate::models::form_state::<$ne, $nq>($x, "x", $layout)? {
                crate::models::FormState::Euler(x) => $s.model.speed(&x),
                crate::models::FormState::Quaternion(x) => $s.model.speed(&x),
            },
        )
    };
    (@get ($model:expr) $get:ident) => {
        $model.$get()
    };
    (@get ($model:expr) $get:ident |$m:ident| $e:expr) => {{
        let $m = $model;
        $e
    }};
}

pub(crate) use model_methods;

/// The [`crate::models::Row`] of a class whose constructor takes only environment keywords
/// `$env` (a `&[Env]`): `repr` `Class(water_density=…, …)` and the keyword values as `args`.
/// `|m| …` reads the environment from the core model `m` (default `m.environment()`); the
/// stub's `__new__` is generated from `$env` (write `{__new__}` in the class's `STUB`).
macro_rules! env_row {
    ($class:ident, $env:expr) => {
        env_row!($class, $env, |m| m.environment());
    };
    ($class:ident, $env:expr, |$m:ident| $get:expr) => {
        impl $class {
            /// The environment of the core model.
            fn env(&self) -> &marine_core::Environment<f64> {
                let $m = &self.model;
                $get
            }
        }

        impl crate::models::Row for $class {
            const ENV: &'static [crate::models::common::Env] = $env;

            fn repr_string(&self) -> String {
                let env = crate::models::common::env_repr(self.env(), Self::ENV);
                format!("{}({env})", stringify!($class))
            }

            fn args<'py>(&self, py: Python<'py>) -> crate::models::common::Args<'py> {
                let args = crate::models::common::env_args(py, self.env(), Self::ENV)?;
                Ok((pyo3::types::PyTuple::new(py, args)?, None))
            }
        }
    };
}

pub(crate) use env_row;
