//! The native base class `Model` of every bound model (the pattern of tokenizers' `PyModel`).
//!
//! A `Model` holds the core model erased to [`marine_core::model::DynModel`] in each of its
//! attitude forms (`"euler"` first, then `"quaternion"` or `"maneuvering"` where the model has
//! them), the text of its `repr` and the arguments that rebuild it. Everything common to the
//! library models lives here once: `derivative(x, u, t=0, w=None)` (`w`: an external
//! generalised force), state and input names with units, roles, limits, signs, `n_x`/`n_u`,
//! `__repr__` and `__reduce__`. Each library model is a subclass generated from one row of the
//! table in [`crate::models`].

use std::sync::Arc;

use marine_core::model::{DynModel, Role, Signature, Vessel, body_from_state};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use marine_core::nalgebra::Vector6;

use crate::convert::{
    IntoPy, RealArg, array, core_err, marine_err, shape_text, to_py1, to_py2, vector,
};
use crate::unit_checks::{self, Shaft};

/// A core model erased with run-time sizes, shared between the `Model` and its runs.
pub type Core = Arc<dyn DynModel + Send + Sync>;

/// The 6-DOF vessel behind a model's forms, for `Model.vessel_terms`.
pub type SharedVessel = Arc<dyn Vessel<f64> + Send + Sync>;

/// One attitude form of a model: its name and the erased core model.
pub struct Form {
    /// `"euler"`, `"quaternion"` or `"maneuvering"`.
    pub name: &'static str,
    /// The erased model of this form.
    pub model: Core,
}

/// The base class of every model (see the module documentation); frozen, subclassable.
#[pyclass(subclass, frozen, module = "marine_dynamics._native", name = "Model")]
pub struct Model {
    class: &'static str,
    forms: Vec<Form>,
    repr: String,
    args: Py<PyTuple>,
    kwargs: Option<Py<PyDict>>,
    ctor: Option<&'static str>,
    vessel: Option<SharedVessel>,
    shafts: Vec<Shaft>,
}

/// The name of a role in `Model.roles` and `Model.state_roles` / `input_roles` (`None` for
/// [`Role::Other`]).
fn role_name(role: Role) -> Option<&'static str> {
    Some(match role {
        Role::North => "x",
        Role::East => "y",
        Role::Down => "z",
        Role::Roll => "phi",
        Role::Pitch => "theta",
        Role::Yaw => "psi",
        Role::Quaternion => "quaternion",
        Role::Surge => "u",
        Role::Sway => "v",
        Role::Heave => "w",
        Role::RollRate => "p",
        Role::PitchRate => "q",
        Role::YawRate => "r",
        Role::Rudder => "rudder",
        Role::SternPlane => "stern_plane",
        Role::BowPlane => "bow_plane",
        Role::RollFin => "roll_fin",
        Role::Shaft => "shaft",
        Role::Force(i) => ["X", "Y", "Z", "K", "M", "N"]
            .get(usize::from(i))
            .copied()?,
        _ => return None,
    })
}

impl Model {
    /// A model named `class` with the forms `forms` (the first is the default), its `repr`
    /// text and the arguments `type(self)(*args, **kwargs)` (or `type(self).<ctor>(*args)`)
    /// that rebuild it; `vessel` is the 6-DOF vessel of the forms, if the model is one;
    /// `shafts` its shaft-speed inputs for the unit check (limits `<= 0` or NaN are dropped).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        class: &'static str,
        forms: Vec<Form>,
        repr: String,
        args: Bound<'_, PyTuple>,
        kwargs: Option<Bound<'_, PyDict>>,
        ctor: Option<&'static str>,
        vessel: Option<SharedVessel>,
        shafts: Vec<Shaft>,
    ) -> Self {
        debug_assert!(!forms.is_empty());
        Self {
            class,
            forms,
            repr,
            args: args.unbind(),
            kwargs: kwargs.map(Bound::unbind),
            ctor,
            vessel,
            shafts: unit_checks::valid(shafts),
        }
    }

    /// The shaft-speed inputs `(index, limit in rad/s)` the unit check watches.
    pub fn shafts(&self) -> &[Shaft] {
        &self.shafts
    }

    /// The form of a state `x`, picked by its length, and `x`, `u` as checked, finite slices.
    fn checked(
        &self,
        x: &Bound<'_, PyAny>,
        u: &Bound<'_, PyAny>,
        t: f64,
    ) -> PyResult<(&Form, Vec<f64>, Vec<f64>)> {
        let (xs, xd) = array(x, "x")?;
        let form = self
            .forms
            .iter()
            .find(|f| xs == [f.model.n_x()])
            .ok_or_else(|| {
                marine_err(format!(
                    "x must have shape {}, got {}",
                    self.shapes(),
                    shape_text(&xs)
                ))
            })?;
        let (us, ud) = array(u, "u")?;
        if us != [form.model.n_u()] {
            return Err(marine_err(format!(
                "u must have shape ({},), got {}",
                form.model.n_u(),
                shape_text(&us)
            )));
        }
        for (name, v) in [("x", &xd), ("u", &ud)] {
            if let Some(i) = v.iter().position(|z| !z.is_finite()) {
                return Err(marine_err(format!(
                    "{name} must be finite, got {} at index {i}",
                    v[i]
                )));
            }
        }
        if !t.is_finite() {
            return Err(marine_err(format!("t must be finite, got {t}")));
        }
        Ok((form, xd, ud))
    }

    /// The erased model of the form named `attitude`.
    ///
    /// # Errors
    /// `MarineError` for a form the model does not have.
    pub fn form(&self, attitude: &str) -> PyResult<Core> {
        self.forms
            .iter()
            .find(|f| f.name == attitude)
            .map(|f| f.model.clone())
            .ok_or_else(|| {
                let names: Vec<&str> = self.forms.iter().map(|f| f.name).collect();
                marine_err(format!(
                    "attitude must be one of {names:?} for {}, got {attitude:?}",
                    self.class
                ))
            })
    }

    /// The form with `n_x` states (`None`: the default form); the default form when none has
    /// `n_x` states.
    pub fn form_by_len(&self, n_x: Option<usize>) -> Core {
        n_x.and_then(|n| self.forms.iter().find(|f| f.model.n_x() == n))
            .unwrap_or(&self.forms[0])
            .model
            .clone()
    }

    /// The `repr` text.
    pub fn repr_text(&self) -> &str {
        &self.repr
    }

    fn named_form_states(&self, name: &str) -> PyResult<Vec<&'static str>> {
        match self.forms.iter().find(|f| f.name == name) {
            Some(f) => Ok(f.model.signature().states().map(|q| q.name).collect()),
            None => Err(pyo3::exceptions::PyAttributeError::new_err(format!(
                "{} has no {name} form",
                self.class
            ))),
        }
    }

    fn signature(&self) -> Signature {
        self.forms[0].model.signature()
    }

    /// The environment of a 6-DOF vessel model; `AttributeError` naming `what` otherwise (a
    /// ship model without an environment has no such attribute).
    fn environment(&self, what: &str) -> PyResult<marine_core::Environment<f64>> {
        match &self.vessel {
            Some(v) => Ok(*v.environment()),
            None => Err(pyo3::exceptions::PyAttributeError::new_err(format!(
                "'{}' has no attribute '{what}' (not a 6-DOF vessel model)",
                self.class
            ))),
        }
    }

    fn derivative_impl<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
        t: RealArg,
        w: Option<&Bound<'py, PyAny>>,
        check_units: bool,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = t.get_any("t")?;
        let (form, xd, ud) = self.checked(x, u, t)?;
        let w: Option<Vector6<f64>> = w.map(|w| vector(w, "w")).transpose()?;
        if check_units {
            unit_checks::check(py, &self.shafts, &ud, ud.len(), 1)?;
        }
        let m = &form.model;
        let mut xdot = vec![0.0; m.n_x()];
        m.derivative_into(t, &xd, &ud, w.as_ref(), &mut xdot)
            .map_err(|e| match e {
                // The model takes no such component of `w` (a heave force on a 3-DOF ship).
                marine_core::Error::Unsupported { .. } => {
                    marine_err(format!("w is refused by {}: {e}", self.class))
                }
                e => core_err(e),
            })?;
        if let Some(i) = xdot.iter().position(|z| !z.is_finite()) {
            return Err(marine_err(format!(
                "the derivative is not finite at index {i} for these finite x and u (a value far \
                 outside the model's range overflows)"
            )));
        }
        Ok(PyArray1::from_vec(py, xdot))
    }

    fn shapes(&self) -> String {
        let shapes: Vec<String> = self
            .forms
            .iter()
            .map(|f| format!("({},) ({})", f.model.n_x(), f.name))
            .collect();
        shapes.join(" or ")
    }
}

#[pymethods]
impl Model {
    /// `x_dot = f(t, x, u, w)`: the form is picked by `len(x)` (Euler angles, a quaternion, or
    /// the maneuvering form); `t` in s. `w = [X, Y, Z, K, M, N]` (N, N m, in `{b}` about the CO;
    /// `None` for none) is an external generalised force (waves, a tether, contact) added to
    /// the right-hand side, `M nu_dot + C + D + g = tau + w`; a model without the degree of
    /// freedom a component acts on refuses it (`MarineError` naming `w`). A shaft command above
    /// `unit_checks.SHAFT_FACTOR` times its limit is reported as the `Simulator` does
    /// (`MarineWarning` by default).
    #[pyo3(
        signature = (x, u, t = RealArg::val(0.0), w = None),
        text_signature = "($self, x, u, t=0.0, w=None)"
    )]
    fn derivative<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
        t: RealArg,
        w: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.derivative_impl(py, x, u, t, w, true)
    }

    /// `derivative` without the unit check of shaft commands, for the `mss` layer (which takes
    /// MSS's units, rpm where MSS takes rpm, and converts them itself).
    #[pyo3(signature = (x, u, t = RealArg::val(0.0)), text_signature = "($self, x, u, t=0.0)")]
    fn _derivative_unchecked<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
        t: RealArg,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.derivative_impl(py, x, u, t, None, false)
    }

    /// The terms of `M nu_dot + C + D + g = tau + tau_c` of a 6-DOF model at `(t, x, u)`, in
    /// `{b}` about the CO: `mass_matrix` and `inverse_mass_matrix` (6, 6), and the force vectors
    /// (6,) (N, N m) `coriolis`, `damping`, `restoring` (left-hand side), `actuator`,
    /// `current_inertia` (right-hand side) and `net = M nu_dot`. `MarineError` for a model
    /// without six degrees of freedom.
    #[pyo3(signature = (x, u, t = 0.0))]
    fn vessel_terms<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
        t: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let vessel = self.vessel.as_ref().ok_or_else(|| {
            marine_err(format!(
                "vessel_terms needs a 6-DOF vessel model; {} has no M, C, D, g split",
                self.class
            ))
        })?;
        let (form, xd, ud) = self.checked(x, u, t)?;
        let attitude = form.model.signature().attitude.ok_or_else(|| {
            marine_err(format!(
                "the {} form of {} is not a 6-DOF form",
                form.name, self.class
            ))
        })?;
        let current = vessel.current_at(t);
        let body = body_from_state(attitude, t, &xd, &current).py()?;
        let f = vessel.forces(&body, &ud).py()?;
        let d = PyDict::new(py);
        d.set_item("mass_matrix", to_py2(py, &vessel.mass_matrix()))?;
        d.set_item(
            "inverse_mass_matrix",
            to_py2(py, &vessel.inverse_mass_matrix()),
        )?;
        d.set_item("coriolis", to_py1(py, &f.coriolis))?;
        d.set_item("damping", to_py1(py, &f.damping))?;
        d.set_item("restoring", to_py1(py, &f.restoring))?;
        d.set_item("actuator", to_py1(py, &f.actuator))?;
        d.set_item("current_inertia", to_py1(py, &f.current_inertia))?;
        d.set_item(
            "net",
            to_py1(py, &f.net(&marine_core::nalgebra::Vector6::zeros())),
        )?;
        Ok(d)
    }

    /// The number of states of the default form.
    #[getter]
    fn n_x(&self) -> usize {
        self.forms[0].model.n_x()
    }

    /// The number of inputs.
    #[getter]
    fn n_u(&self) -> usize {
        self.forms[0].model.n_u()
    }

    /// The attitude forms, default first (`"euler"`, `"quaternion"`, `"maneuvering"`).
    #[getter]
    fn attitude_forms(&self) -> Vec<&'static str> {
        self.forms.iter().map(|f| f.name).collect()
    }

    /// The state names of the default form.
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        self.signature().states().map(|q| q.name).collect()
    }

    /// The SI units of the states of the default form.
    #[getter]
    fn state_units(&self) -> Vec<&'static str> {
        self.signature().states().map(|q| q.unit).collect()
    }

    /// The state names of the form `attitude`.
    fn form_state_names(&self, attitude: &str) -> PyResult<Vec<&'static str>> {
        Ok(self
            .form(attitude)?
            .signature()
            .states()
            .map(|q| q.name)
            .collect())
    }

    /// The state names of the quaternion form (`AttributeError` for a model without one).
    #[getter]
    fn quaternion_state_names(&self) -> PyResult<Vec<&'static str>> {
        self.named_form_states("quaternion")
    }

    /// The state names of the maneuvering form `[x, y, psi, u, v, r, …]` (`AttributeError` for
    /// a model without one).
    #[getter]
    fn maneuvering_state_names(&self) -> PyResult<Vec<&'static str>> {
        self.named_form_states("maneuvering")
    }

    /// The input names.
    #[getter]
    fn input_names(&self) -> Vec<&'static str> {
        self.signature()
            .inputs
            .iter()
            .map(|s| s.quantity.name)
            .collect()
    }

    /// The SI units of the inputs.
    #[getter]
    fn input_units(&self) -> Vec<&'static str> {
        self.signature()
            .inputs
            .iter()
            .map(|s| s.quantity.unit)
            .collect()
    }

    /// The water density `ρ` (kg/m³) of a 6-DOF vessel's environment.
    #[getter]
    fn water_density(&self) -> PyResult<f64> {
        Ok(self.environment("water_density")?.water_density)
    }

    /// The gravity `g` (m/s²) of a 6-DOF vessel's environment.
    #[getter]
    fn gravity(&self) -> PyResult<f64> {
        Ok(self.environment("gravity")?.gravity)
    }

    /// `(speed, direction, vertical)` of a 6-DOF vessel's current (m/s, rad, m/s).
    #[getter]
    fn current(&self) -> PyResult<(f64, f64, f64)> {
        let c = self.environment("current")?.current;
        Ok((c.speed, c.direction, c.vertical))
    }

    /// `(min, max)` of each input (its units; `-inf`/`inf` where none): the limits this
    /// instance saturates to (a torpedo's own fins, an Otter under its gravity).
    #[getter]
    fn input_bounds(&self) -> Vec<(f64, f64)> {
        let model = &self.forms[0].model;
        (0..model.n_u())
            .map(|i| {
                model
                    .input_limits(i)
                    .unwrap_or((f64::NEG_INFINITY, f64::INFINITY))
            })
            .collect()
    }

    /// The sign of the rate a positive value of each input produces (yaw rate for a rudder,
    /// pitch rate for a plane, roll rate for a roll fin, surge for a shaft; 0 where none).
    #[getter]
    fn input_signs(&self) -> Vec<i8> {
        self.signature().inputs.iter().map(|s| s.sign).collect()
    }

    /// The sign of the yaw rate each input produces when it steers by thrust (a twin-screw
    /// craft's port shaft `+1`, starboard `-1`; 0 for the others).
    #[getter]
    fn input_yaw_signs(&self) -> Vec<i8> {
        self.signature().inputs.iter().map(|s| s.yaw).collect()
    }

    /// The role of each state of the default form (`"psi"`, `"r"`, `"rudder"`, …; `None`
    /// for a state without one).
    #[getter]
    fn state_roles(&self) -> Vec<Option<&'static str>> {
        self.signature()
            .states()
            .map(|q| role_name(q.role))
            .collect()
    }

    /// The role of each input (`"rudder"`, `"stern_plane"`, `"shaft"`, `"X"`…`"N"`, or `None`).
    #[getter]
    fn input_roles(&self) -> Vec<Option<&'static str>> {
        self.signature()
            .inputs
            .iter()
            .map(|s| role_name(s.quantity.role))
            .collect()
    }

    /// `{"states": {role: index}, "inputs": {role: index}}`: the index of the first state and
    /// input with each role (`"psi"`, `"r"`, `"u"`, `"rudder"`, `"shaft"`, …) in the default
    /// form.
    #[getter]
    fn roles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let sig = self.signature();
        let states = PyDict::new(py);
        for (i, q) in sig.states().enumerate() {
            if let Some(n) = role_name(q.role)
                && !states.contains(n)?
            {
                states.set_item(n, i)?;
            }
        }
        let inputs = PyDict::new(py);
        for (i, s) in sig.inputs.iter().enumerate() {
            if let Some(n) = role_name(s.quantity.role)
                && !inputs.contains(n)?
            {
                inputs.set_item(n, i)?;
            }
        }
        let d = PyDict::new(py);
        d.set_item("states", states)?;
        d.set_item("inputs", inputs)?;
        Ok(d)
    }

    /// The shaft-speed inputs `(index, limit in rad/s)` whose commands the rpm-for-rad/s unit
    /// check watches (empty for a model without shaft-speed commands).
    #[getter]
    fn shaft_inputs(&self) -> Vec<Shaft> {
        self.shafts.clone()
    }

    /// The model's name in the core registry's family (`"remus100"`, `"norrbin"`, …).
    #[getter]
    fn model_name(&self) -> &'static str {
        self.signature().name
    }

    /// Pickles by the constructor arguments (an exact round trip).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let this = slf.get();
        let ty = slf.get_type().into_any();
        let args = this.args.bind(py).clone();
        let ctor = match (this.ctor, &this.kwargs) {
            (Some(name), _) => ty.getattr(name)?,
            (None, None) => ty,
            (None, Some(kw)) => py
                .import("functools")?
                .getattr("partial")?
                .call((ty,), Some(kw.bind(py)))?,
        };
        Ok((ctor, args))
    }

    fn __repr__(&self) -> String {
        self.repr.clone()
    }
}

/// The stub of the base class in `_native.pyi` (see `python/tools/gen_stubs.py`).
pub const STUB: &str = r#"
    """The base class of every model: ``x_dot = f(t, x, u)`` with names, units, roles and limits.

    Every class of ``marine_dynamics.models`` and :class:`Craft` is a subclass; a
    :class:`Simulator`, the trials, trim and linearisation accept any ``Model``. Immutable;
    pickles exactly (``pickle.loads(pickle.dumps(m))`` has the same ``repr`` and derivative).
    """

    def derivative(
        self, x: ArrayLike, u: ArrayLike, t: float = 0.0, w: ArrayLike | None = None
    ) -> _F:
        """``x_dot = f(t, x, u, w)``; the attitude form is picked by ``len(x)``; every value finite.

        ``w = [X, Y, Z, K, M, N]`` (N, N m, in ``{b}`` about the CO; ``None`` for none) is an
        external generalised force (waves, a tether, contact): ``M nu_dot + C + D + g = tau + w``.
        A model without the degree of freedom a component acts on refuses it (``MarineError``
        naming ``w``, e.g. a heave force on a surge-sway-yaw ship).

        A shaft command above ``unit_checks.SHAFT_FACTOR`` times its limit is reported
        (:class:`MarineWarning` by default, see :mod:`marine_dynamics.unit_checks`)."""
    def _derivative_unchecked(self, x: ArrayLike, u: ArrayLike, t: float = 0.0) -> _F:
        """``derivative`` without the shaft-command unit check (the ``mss`` layer's units)."""
    def vessel_terms(self, x: ArrayLike, u: ArrayLike, t: float = 0.0) -> dict[str, _F]:
        """``M``, ``M^-1`` and the force terms (``coriolis``, ``damping``, ``restoring``,
        ``actuator``, ``current_inertia``, ``net = M nu_dot``) of a 6-DOF model at ``(t, x, u)``."""
    @property
    def water_density(self) -> float:
        """The water density (kg/m^3) of a 6-DOF vessel's environment (``AttributeError`` for
        a model without one)."""
    @property
    def gravity(self) -> float:
        """The gravity (m/s^2) of a 6-DOF vessel's environment."""
    @property
    def current(self) -> tuple[float, float, float]:
        """``(speed, direction, vertical)`` of a 6-DOF vessel's current (m/s, rad, m/s)."""
    @property
    def n_x(self) -> int:
        """The number of states of the default (first) form."""
    @property
    def n_u(self) -> int:
        """The number of inputs."""
    @property
    def attitude_forms(self) -> list[str]:
        """The forms, default first: ``"euler"``, ``"quaternion"``, ``"maneuvering"``."""
    @property
    def state_names(self) -> list[str]:
        """The state names of the default form."""
    @property
    def state_units(self) -> list[str]:
        """The SI units of the states of the default form."""
    def form_state_names(self, attitude: str) -> list[str]:
        """The state names of the form ``attitude``."""
    @property
    def quaternion_state_names(self) -> list[str]:
        """The state names of the quaternion form (``AttributeError`` without one)."""
    @property
    def maneuvering_state_names(self) -> list[str]:
        """The state names of the maneuvering form (``AttributeError`` without one)."""
    @property
    def input_names(self) -> list[str]:
        """The input names."""
    @property
    def input_units(self) -> list[str]:
        """The SI units of the inputs."""
    @property
    def input_bounds(self) -> list[tuple[float, float]]:
        """``(min, max)`` of each input (``-inf``/``inf`` where none)."""
    @property
    def input_signs(self) -> list[int]:
        """The sign of the rate a positive value of each input produces (0 where none)."""
    @property
    def input_yaw_signs(self) -> list[int]:
        """The yaw-rate sign of each input that steers by thrust (0 for the others)."""
    @property
    def state_roles(self) -> list[str | None]:
        """The role of each state (``"psi"``, ``"r"``, ``"rudder"``, ...; ``None`` for none)."""
    @property
    def input_roles(self) -> list[str | None]:
        """The role of each input (``"rudder"``, ``"stern_plane"``, ``"shaft"``, ``"X"``...)."""
    @property
    def roles(self) -> dict[str, dict[str, int]]:
        """``{"states": {role: index}, "inputs": {role: index}}`` (first index of each role)."""
    @property
    def shaft_inputs(self) -> list[tuple[int, float]]:
        """``(index, limit in rad/s)`` of each shaft-speed input the rpm-for-rad/s check watches."""
    @property
    def model_name(self) -> str:
        """The model's family name in the core registry (``"remus100"``, ``"norrbin"``, ...)."""
"#;

/// Registers the class.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()
}
