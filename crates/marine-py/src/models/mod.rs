//! Bindings of the complete vehicle models of `marine_core::models`: one table row per model.
//!
//! ## How a model is bound
//! 1. A frozen `#[pyclass(extends = Model)]` in its own file (`models/<name>.rs`) owns the core
//!    model (`f64`) in a field `model`, implements [`Row`] (its `repr` text, the arguments
//!    that rebuild it and its environment keywords; [`common::env_row!`] writes it for a
//!    constructor of environment keywords only) and has a `#[new]` that builds the
//!    environment with [`common::environment`] and ends in `Self { model }.init(py)`. Its
//!    [`common::model_methods!`] block writes the plain members (`speed`, matrices, scalar
//!    getters) from one line each and holds what is specific to it; its `STUB` text lists only
//!    the latter for `_native.pyi` (the generator adds the environment keywords where it says
//!    `{environment}`, a whole environment-only `__new__` where it says `{__new__}`, and the
//!    generated members).
//! 2. One row in [`model_table!`] below names the class and its attitude forms with their
//!    sizes. Everything common — `derivative`, names, units, roles, limits, `__repr__`,
//!    `__reduce__`, the `Simulator`, trials, trim and linearisation — comes from the base
//!    class [`Model`](crate::model::Model) and the row.
//!
//! The erased model is per form, not per step: `DynModel::simulate` is monomorphic inside, so a
//! trajectory or a batch runs at the speed of the Rust model.

use std::sync::Arc;

use marine_core::model::erase_exact;
use marine_core::nalgebra::SVector;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array, marine_err, shape_text};
use crate::model::{Core, Form, Model};

pub mod clarke83;
pub mod common;
pub mod container;
pub mod dsrv;
pub mod mariner;
pub mod navalvessel;
pub mod norrbin;
pub mod npsauv;
pub mod osv;
pub mod otter;
pub mod remus100;
pub mod remus100_prestero;
pub mod semisub;
pub mod supply;
pub mod tanker;
pub mod torpedo;

/// What a table row's class provides besides its forms: its `repr` and how to rebuild it.
pub trait Row {
    /// The `repr` text.
    fn repr_string(&self) -> String;
    /// `(args, kwargs)` with `type(self)(*args, **kwargs)` equal to `self`.
    ///
    /// # Errors
    /// A Python error converting the arguments.
    fn args<'py>(&self, py: Python<'py>) -> common::Args<'py>;
    /// The constructor `__reduce__` calls, if not the class itself (`"from_json"`).
    const CTOR: Option<&'static str> = None;
    /// The environment keywords of the constructor, in order (the stub generator writes them
    /// where the class's `STUB` says `{environment}`).
    const ENV: &'static [common::Env] = &[];
}

/// The shaft-speed inputs `(index, limit in rad/s)` that the rpm-for-rad/s check of
/// `marine_dynamics.unit_checks` watches (see [`crate::unit_checks`]): every input whose role is
/// a shaft or whose unit is rad/s (a tunnel thruster), at `max(|min|, |max|)` of the instance's
/// limits (`DynModel::input_limits`; an input without a finite limit is not watched).
fn shaft_inputs(model: &dyn marine_core::model::DynModel) -> Vec<crate::unit_checks::Shaft> {
    model
        .signature()
        .inputs
        .iter()
        .enumerate()
        .filter(|(_, spec)| {
            spec.quantity.role == marine_core::model::Role::Shaft || spec.quantity.unit == "rad/s"
        })
        .filter_map(|(i, _)| {
            let (lo, hi) = model.input_limits(i)?;
            let limit = lo.abs().max(hi.abs());
            limit.is_finite().then_some((i, limit))
        })
        .collect()
}

/// One attitude form of a core model, erased (exact Jacobians: every model is `Linearize`).
pub fn form<M, const NX: usize, const NU: usize>(name: &'static str, model: M) -> Form
where
    M: marine_core::linearization::Linearize<NX, NU> + Send + Sync + 'static,
{
    Form {
        name,
        model: Arc::from(erase_exact::<M, NX, NU>(model)),
    }
}

/// A table row's static description, for `_model_table()` and the stub generator.
pub struct RowInfo {
    /// The Python class name.
    pub class: &'static str,
    /// The attitude forms `(name, n_x, n_u)`, default first.
    pub forms: &'static [(&'static str, usize, usize)],
    /// The stub text of the class's own members (constructor and extras).
    pub stub: &'static str,
    /// The constructor's environment keywords.
    pub env: &'static [common::Env],
    /// The members written by [`common::model_methods!`].
    pub members: &'static [common::Member],
}

/// The model table: one row per Python model class,
/// `Class => module [vessel]: [form(n_x, n_u), …]` (`vessel`: a 6-DOF `Vessel`, which gives
/// `Model.vessel_terms`).
/// It generates each class's `init` (the base `Model` with its forms), the registration, and
/// `_model_table()` (read by `python/tools/gen_stubs.py`).
macro_rules! model_table {
    (@vessel $m:expr, vessel) => {
        Some(Arc::new($m.clone()) as crate::model::SharedVessel)
    };
    (@vessel $m:expr,) => {
        None
    };
    ($($class:ident => $module:ident $($vessel:ident)? : [$($form:ident ($nx:literal, $nu:literal)),+ $(,)?]),+ $(,)?) => {
        $(
            impl $module::$class {
                /// The instance with its base `Model` (every form erased).
                ///
                /// # Errors
                /// A Python error converting the constructor arguments.
                pub(crate) fn init(self, py: Python<'_>) -> PyResult<pyo3::PyClassInitializer<Self>> {
                    let forms = vec![$(form::<_, $nx, $nu>(stringify!($form), self.model.clone())),+];
                    let shafts = shaft_inputs(&*forms[0].model);
                    let (args, kwargs) = Row::args(&self, py)?;
                    let base = Model::new(
                        stringify!($class),
                        forms,
                        Row::repr_string(&self),
                        args,
                        kwargs,
                        <Self as Row>::CTOR,
                        model_table!(@vessel self.model, $($vessel)?),
                        shafts,
                    );
                    Ok(pyo3::PyClassInitializer::from(base).add_subclass(self))
                }
            }
        )+

        /// Every row of the table.
        pub const TABLE: &[RowInfo] = &[$(RowInfo {
            class: stringify!($class),
            forms: &[$((stringify!($form), $nx, $nu)),+],
            stub: $module::$class::STUB,
            env: <$module::$class as Row>::ENV,
            members: <$module::$class as common::Members>::MEMBERS,
        }),+];

        /// Registers the base class and every model class.
        pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
            crate::model::register(m)?;
            m.add_function(wrap_pyfunction!(model_names, m)?)?;
            m.add_function(wrap_pyfunction!(_model_table, m)?)?;
            $(m.add_class::<$module::$class>()?;)+
            Ok(())
        }
    };
}

model_table! {
    Remus100 => remus100 vessel: [euler(12, 3), quaternion(13, 3)],
    Remus100Prestero => remus100_prestero vessel: [euler(12, 3), quaternion(13, 3)],
    NpsAuv => npsauv vessel: [euler(17, 5), quaternion(18, 5)],
    Torpedo => torpedo vessel: [euler(17, 5), quaternion(18, 5)],
    Otter => otter vessel: [euler(14, 2), quaternion(15, 2)],
    Osv => osv vessel: [euler(12, 6), quaternion(13, 6)],
    Semisub => semisub vessel: [euler(12, 6), quaternion(13, 6)],
    Craft => craft vessel: [euler(12, 6), quaternion(13, 6)],
    Dsrv => dsrv: [euler(5, 1)],
    Supply => supply: [euler(6, 3)],
    SupplyPropelled => supply: [euler(12, 6)],
    Clarke83 => clarke83: [euler(6, 2)],
    Mariner => mariner: [euler(7, 1)],
    Container => container: [euler(10, 2)],
    LinearContainer => container: [euler(9, 1)],
    Tanker => tanker: [euler(8, 2)],
    NavalVessel => navalvessel: [euler(8, 4)],
    Norrbin => norrbin: [euler(5, 1), maneuvering(7, 1)],
}

use crate::craft;

impl common::Members for craft::Craft {}

/// The table as Python data for the stub generator: `[{"class", "forms": [(name, n_x, n_u)],
/// "stub", "environment": [(keyword, stub parameter)], "members": [(kind, name, rust type,
/// doc)]}]`, the base class `Model` first (no forms).
#[pyfunction]
fn _model_table(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    let base = RowInfo {
        class: "Model",
        forms: &[],
        stub: crate::model::STUB,
        env: &[],
        members: &[],
    };
    std::iter::once(&base)
        .chain(TABLE.iter())
        .map(|r| {
            let d = PyDict::new(py);
            d.set_item("class", r.class)?;
            d.set_item("forms", r.forms.to_vec())?;
            d.set_item("stub", r.stub)?;
            let env: Vec<_> = r.env.iter().map(|k| (k.name(), k.stub())).collect();
            d.set_item("environment", env)?;
            let members: Vec<_> = r
                .members
                .iter()
                .map(|m| (m.kind, m.name, m.ty, m.doc))
                .collect();
            d.set_item("members", members)?;
            Ok(d)
        })
        .collect()
}

/// The base `Model` of any model object the `Simulator` accepts.
///
/// # Errors
/// `MarineError` when `obj` is not a `Model`.
pub fn base<'a, 'py>(obj: &'a Bound<'py, PyAny>) -> PyResult<&'a Bound<'py, Model>> {
    obj.cast::<Model>().map_err(|_| {
        marine_err(format!(
            "craft must be a Craft or a model of marine_dynamics.models, got {}",
            obj.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_else(|_| "?".into())
        ))
    })
}

/// The erased model in the form `attitude` and the `repr` of any `Model`.
///
/// # Errors
/// `MarineError` when `obj` is not a `Model`, or the form is not available.
pub fn extract(obj: &Bound<'_, PyAny>, attitude: &str) -> PyResult<(Core, String)> {
    let m = base(obj)?.get();
    Ok((m.form(attitude)?, m.repr_text().to_string()))
}

/// `(state_names, input_names)` of the form of `model` with `n_x` states (the default form
/// when `n_x` is `None` or matches no form).
#[pyfunction]
#[pyo3(signature = (model, n_x = None))]
pub fn model_names(
    model: &Bound<'_, PyAny>,
    n_x: Option<usize>,
) -> PyResult<(Vec<&'static str>, Vec<&'static str>)> {
    let sig = base(model)?.get().form_by_len(n_x).signature();
    Ok((
        sig.states().map(|q| q.name).collect(),
        sig.inputs.iter().map(|s| s.quantity.name).collect(),
    ))
}

/// `ẋ = f(t, x, u)` of an erased model into a new vector (shapes checked by the caller).
///
/// # Errors
/// What the model reports.
pub fn rhs(m: &Core, t: f64, x: &[f64], u: &[f64]) -> marine_core::Result<Vec<f64>> {
    let mut xdot = vec![0.0; m.n_x()];
    m.derivative_into(t, x, u, None, &mut xdot)?;
    Ok(xdot)
}

/// A state argument of a model with an Euler-angle form (`NE` states) and a quaternion form
/// (`NQ` states).
pub enum FormState<const NE: usize, const NQ: usize> {
    /// `[η; ν; …]` with Euler angles.
    Euler(SVector<f64, NE>),
    /// `[p; q; ν; …]` with a unit quaternion.
    Quaternion(SVector<f64, NQ>),
}

/// Reads a state of either form by its length; `layout` names the Euler form's blocks for
/// the error message (e.g. `"[eta; nu]"`).
///
/// # Errors
/// `MarineError` for any other shape or a non-numeric argument.
pub fn form_state<const NE: usize, const NQ: usize>(
    x: &Bound<'_, PyAny>,
    name: &str,
    layout: &str,
) -> PyResult<FormState<NE, NQ>> {
    let (shape, _) = array(x, name)?;
    if shape == [NE] {
        Ok(FormState::Euler(crate::convert::vector(x, name)?))
    } else if shape == [NQ] {
        Ok(FormState::Quaternion(crate::convert::vector(x, name)?))
    } else {
        Err(marine_err(format!(
            "{name} must have shape ({NE},) ({layout} with Euler angles) or ({NQ},) (with a \
             quaternion), got {}",
            shape_text(&shape)
        )))
    }
}
