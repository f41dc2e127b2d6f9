//! Models with run-time sizes (feature `alloc`): one object type for any model, so that a
//! harness, a registry or a binding holds a REMUS 100, an Otter and a TOML craft in one
//! `Vec<Box<dyn DynModel>>` and runs every algorithm on them.
//!
//! A monomorphic model erased with [`erase`] keeps its fixed-size fast path for whole runs
//! ([`DynModel::simulate`] steps it with `SVector`s); a vessel whose sizes are known only at run
//! time (`Box<dyn Vessel>`) is run through [`VesselModel`] on heap vectors.

use alloc::boxed::Box;
use alloc::sync::Arc;
use alloc::vec::Vec;

use nalgebra::{DMatrix, DVector, Dyn, SMatrix, SVector, Vector6};

use super::{AttitudeForm, Model, Signature, Vessel, form_signature, vessel_derivative_into};
use crate::error::{Error, Result, check_finite};
use crate::integrators::{FixedStep, OdeSystem};

/// A model `ẋ = f(t, x, u, w)` behind slices of run-time length (`f64`), dyn-compatible.
pub trait DynModel {
    /// Names, units, roles and limits.
    fn signature(&self) -> Signature;

    /// The number of states.
    fn n_x(&self) -> usize;

    /// The number of inputs.
    fn n_u(&self) -> usize;

    /// Where a unit quaternion `x[i..i + 4]` is, if the state has one.
    fn quaternion_index(&self) -> Option<usize>;

    /// The number of leading position states (for semi-implicit Euler).
    fn position_len(&self) -> usize;

    /// The limits `(min, max)` the model saturates input `i` to (see
    /// [`Model::input_limits`]); `None` past the inputs. The default reads the signature.
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.signature().inputs.get(i).map(|s| (s.min, s.max))
    }

    /// `ẋ = f(t, x, u)`, or under the external force `w` (N, N·m), into `xdot`.
    ///
    /// # Errors
    /// [`Error::Shape`] for slices of the wrong length; what the model reports.
    fn derivative_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        w: Option<&Vector6<f64>>,
        xdot: &mut [f64],
    ) -> Result<()>;

    /// Whether [`DynModel::linearize`] and the Jacobians of [`DynModel::trim`] are exact (dual
    /// numbers: a model erased with `erase_exact`, feature `linearize`) rather than unavailable
    /// or central differences.
    fn exact_jacobians(&self) -> bool {
        false
    }

    /// `ẋ ≈ f₀ + A δx + B δu + E δv_cⁿ` at `(x0, u0)` and the model's own current (see
    /// [`crate::linearization`]), with run-time sizes.
    ///
    /// # Errors
    /// [`Error::Shape`] for slices of the wrong length; [`Error::Unsupported`] for a model that
    /// has no exact linearisation (the default; a model erased with `erase_exact` has one);
    /// what the model reports.
    fn linearize(&self, x0: &[f64], u0: &[f64]) -> Result<DynLinear> {
        let _ = (x0, u0);
        Err(Error::Unsupported {
            what: "an exact linearisation of this erased model (erase it with erase_exact)",
        })
    }

    /// The trim nearest to the guess `(x0, u0)` (see [`crate::trim`]), with run-time sizes:
    /// exact Jacobians when [`DynModel::exact_jacobians`], central differences otherwise.
    ///
    /// # Errors
    /// [`Error::Shape`] for slices or masks of the wrong length; [`Error::Unsupported`] for a
    /// model without fixed sizes (the default); as [`crate::trim::trim`].
    fn trim(&self, x0: &[f64], u0: &[f64], spec: &DynTrimSpec<'_>) -> Result<DynTrim> {
        let _ = (x0, u0, spec);
        Err(Error::Unsupported {
            what: "a trim of this erased model (erase it with erase or erase_exact)",
        })
    }

    /// Simulates `inputs.len() / n_u` steps of `dt` (s) from `x0` at `t0` into `out`
    /// (`(N + 1) n_x` numbers, row `k` the state after step `k`), input `k` held over step `k`.
    ///
    /// # Errors
    /// As [`crate::simulation::simulate`].
    fn simulate(
        &self,
        method: FixedStep,
        t0: f64,
        dt: f64,
        x0: &[f64],
        inputs: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        simulate_dyn(self, method, t0, dt, x0, inputs, out)
    }
}

/// A shared or boxed erased model is one: every method forwards (so a binding's
/// `Arc<dyn DynModel>` can be wrapped, e.g. by
/// [`Disturbed`](crate::environmental::Disturbed)).
macro_rules! forward_dyn_model {
    ($ptr:ident) => {
        impl<D: DynModel + ?Sized> DynModel for $ptr<D> {
            fn signature(&self) -> Signature {
                (**self).signature()
            }
            fn n_x(&self) -> usize {
                (**self).n_x()
            }
            fn n_u(&self) -> usize {
                (**self).n_u()
            }
            fn quaternion_index(&self) -> Option<usize> {
                (**self).quaternion_index()
            }
            fn position_len(&self) -> usize {
                (**self).position_len()
            }
            fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
                (**self).input_limits(i)
            }
            fn derivative_into(
                &self,
                t: f64,
                x: &[f64],
                u: &[f64],
                w: Option<&Vector6<f64>>,
                xdot: &mut [f64],
            ) -> Result<()> {
                (**self).derivative_into(t, x, u, w, xdot)
            }
            fn exact_jacobians(&self) -> bool {
                (**self).exact_jacobians()
            }
            fn linearize(&self, x0: &[f64], u0: &[f64]) -> Result<DynLinear> {
                (**self).linearize(x0, u0)
            }
            fn trim(&self, x0: &[f64], u0: &[f64], spec: &DynTrimSpec<'_>) -> Result<DynTrim> {
                (**self).trim(x0, u0, spec)
            }
            fn simulate(
                &self,
                method: FixedStep,
                t0: f64,
                dt: f64,
                x0: &[f64],
                inputs: &[f64],
                out: &mut [f64],
            ) -> Result<()> {
                (**self).simulate(method, t0, dt, x0, inputs, out)
            }
        }
    };
}
forward_dyn_model!(Box);
forward_dyn_model!(Arc);

/// A linearisation with run-time sizes, from [`DynModel::linearize`] (the fixed-size
/// counterpart is [`crate::linearization::LinearModel`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynLinear {
    /// `A = ∂f/∂x` (`n_x × n_x`; units of `ẋ` per unit of `x`).
    pub a: DMatrix<f64>,
    /// `B = ∂f/∂u` (`n_x × n_u`).
    pub b: DMatrix<f64>,
    /// `E = ∂f/∂v_cⁿ` (`n_x × 3`; per m/s of the North, East, Down current), zero for a
    /// model without a current.
    pub e: DMatrix<f64>,
    /// `f₀ = f(x₀, u₀)` (`n_x`).
    pub f0: DVector<f64>,
}

/// A trim problem with run-time sizes for [`DynModel::trim`] (the fixed-size counterpart is
/// [`crate::trim::TrimProblem`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynTrimSpec<'a> {
    /// Which states the search may change (`n_x` entries).
    pub free_states: &'a [bool],
    /// Which inputs the search may change (`n_u` entries).
    pub free_inputs: &'a [bool],
    /// Which rates must equal `target` (`n_x` entries).
    pub constrained: &'a [bool],
    /// The target rates `ẋ*` (`n_x` entries, units of `x` per second).
    pub target: &'a [f64],
    /// The tolerance on the largest constrained residual (units of the rates).
    pub tolerance: f64,
    /// The iteration limit.
    pub max_iterations: usize,
}

/// A trim with run-time sizes, from [`DynModel::trim`] (see [`crate::trim::Trim`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynTrim {
    /// The trimmed state `x*` (`n_x`).
    pub x: Vec<f64>,
    /// The trimmed input `u*` (`n_u`).
    pub u: Vec<f64>,
    /// `ẋ = f(x*, u*)` (`n_x`).
    pub x_dot: Vec<f64>,
    /// `max_i |ẋ[i] − ẋ*[i]|` over the constrained components.
    pub residual: f64,
    /// The iterations used.
    pub iterations: usize,
    /// Whether the Jacobians were exact (dual numbers).
    pub exact: bool,
}

fn check_len(name: &'static str, expected: usize, got: usize) -> Result<()> {
    if expected == got {
        Ok(())
    } else {
        Err(Error::Shape {
            name,
            expected,
            got,
        })
    }
}

fn check_run(
    m: &(impl DynModel + ?Sized),
    t0: f64,
    dt: f64,
    x0: &[f64],
    inputs: &[f64],
    out: &[f64],
) -> Result<usize> {
    let (nx, nu) = (m.n_x(), m.n_u());
    check_len("x0", nx, x0.len())?;
    if nu == 0 || !inputs.len().is_multiple_of(nu) {
        return Err(Error::Shape {
            name: "inputs",
            expected: nu,
            got: inputs.len(),
        });
    }
    let n = inputs.len() / nu;
    check_len("out", (n + 1) * nx, out.len())?;
    crate::simulation::check_span(t0, dt, n)?;
    check_finite("x0", x0.iter())?;
    check_finite("inputs", inputs.iter())?;
    Ok(n)
}

/// A [`DynModel`] under a held input (and optional force) as an ODE system on heap vectors, for
/// every integrator.
pub struct DynHold<'a, M: DynModel + ?Sized> {
    model: &'a M,
    u: Vec<f64>,
    w: Option<Vector6<f64>>,
}

impl<'a, M: DynModel + ?Sized> DynHold<'a, M> {
    /// `model` under the input `u` (length `n_u`).
    ///
    /// # Errors
    /// [`Error::Shape`] for a wrong input length.
    pub fn new(model: &'a M, u: &[f64]) -> Result<Self> {
        check_len("u", model.n_u(), u.len())?;
        Ok(Self {
            model,
            u: u.to_vec(),
            w: None,
        })
    }

    /// Holds the input `u` from now on.
    ///
    /// # Errors
    /// [`Error::Shape`] for a wrong input length.
    pub fn set_input(&mut self, u: &[f64]) -> Result<()> {
        check_len("u", self.u.len(), u.len())?;
        self.u.copy_from_slice(u);
        Ok(())
    }

    /// Applies the external force `w` from now on (`None` removes it).
    pub fn set_force(&mut self, w: Option<Vector6<f64>>) {
        self.w = w;
    }
}

impl<M: DynModel + ?Sized> OdeSystem<f64, Dyn> for DynHold<'_, M> {
    fn derivative(&mut self, t: f64, x: &DVector<f64>) -> Result<DVector<f64>> {
        let mut xdot = DVector::zeros(x.len());
        self.model.derivative_into(
            t,
            x.as_slice(),
            &self.u,
            self.w.as_ref(),
            xdot.as_mut_slice(),
        )?;
        Ok(xdot)
    }

    fn project(&self, x: &mut DVector<f64>) -> Result<()> {
        if let Some(i) = self.model.quaternion_index() {
            check_len("x", self.model.n_x(), x.len())?;
            let mut q = x.rows_mut(i, 4);
            let n = q.norm();
            q /= n;
        }
        Ok(())
    }
}

/// The simulation loop of [`DynModel::simulate`] on heap vectors (any model).
///
/// # Errors
/// As [`crate::simulation::simulate`].
pub fn simulate_dyn<M: DynModel + ?Sized>(
    model: &M,
    method: FixedStep,
    t0: f64,
    dt: f64,
    x0: &[f64],
    inputs: &[f64],
    out: &mut [f64],
) -> Result<()> {
    let n = check_run(model, t0, dt, x0, inputs, out)?;
    let (nx, nu) = (model.n_x(), model.n_u());
    let method = match method {
        FixedStep::SemiImplicitEuler { .. } => FixedStep::SemiImplicitEuler {
            n_pos: model.position_len(),
        },
        m => m,
    };
    let mut sys = DynHold::new(model, &inputs[..nu])?;
    let mut x = DVector::from_column_slice(x0);
    out[..nx].copy_from_slice(x0);
    for k in 0..n {
        sys.set_input(&inputs[k * nu..(k + 1) * nu])?;
        let t = t0 + k as f64 * dt;
        x = method
            .step(&mut sys, t, &x, dt)
            .map_err(|e| crate::simulation::step_failed(k, t, &e))?;
        out[(k + 1) * nx..(k + 2) * nx].copy_from_slice(x.as_slice());
    }
    Ok(())
}

/// `(A, B)` of a fixed-size model at `(x, u)`.
type JacobiansFn<M, const NX: usize, const NU: usize> =
    fn(
        &M,
        &SVector<f64, NX>,
        &SVector<f64, NU>,
    ) -> Result<(SMatrix<f64, NX, NX>, SMatrix<f64, NX, NU>)>;

/// `(A, B, E, f₀)` of a fixed-size model at `(x, u)`.
type LinearizeFn<M, const NX: usize, const NU: usize> =
    fn(&M, &SVector<f64, NX>, &SVector<f64, NU>) -> Result<DynLinear>;

/// The exact derivatives of an erased model (see [`erase_exact`]).
struct Exact<M, const NX: usize, const NU: usize> {
    jacobians: JacobiansFn<M, NX, NU>,
    linearize: LinearizeFn<M, NX, NU>,
}

/// A fixed-size [`Model`] behind [`DynModel`] (see [`erase`] and `erase_exact`).
struct Erased<M, const NX: usize, const NU: usize>(M, Option<Exact<M, NX, NU>>);

fn to_array<const N: usize>(name: &'static str, v: &[bool]) -> Result<[bool; N]> {
    check_len(name, N, v.len())?;
    let mut a = [false; N];
    a.copy_from_slice(v);
    Ok(a)
}

impl<M: Model<f64, NX, NU>, const NX: usize, const NU: usize> DynModel for Erased<M, NX, NU> {
    fn signature(&self) -> Signature {
        self.0.signature()
    }
    fn exact_jacobians(&self) -> bool {
        self.1.is_some()
    }
    fn linearize(&self, x0: &[f64], u0: &[f64]) -> Result<DynLinear> {
        check_len("x0", NX, x0.len())?;
        check_len("u0", NU, u0.len())?;
        match &self.1 {
            Some(exact) => (exact.linearize)(
                &self.0,
                &SVector::from_column_slice(x0),
                &SVector::from_column_slice(u0),
            ),
            None => Err(Error::Unsupported {
                what: "an exact linearisation of this erased model (erase it with erase_exact)",
            }),
        }
    }
    fn trim(&self, x0: &[f64], u0: &[f64], spec: &DynTrimSpec<'_>) -> Result<DynTrim> {
        use crate::trim::{TrimProblem, trim, trim_with_jacobian};
        check_len("x0", NX, x0.len())?;
        check_len("u0", NU, u0.len())?;
        check_len("target", NX, spec.target.len())?;
        let problem = TrimProblem::new(
            to_array::<NX>("free_states", spec.free_states)?,
            to_array::<NU>("free_inputs", spec.free_inputs)?,
            to_array::<NX>("constrained", spec.constrained)?,
        )?
        .with_target(SVector::from_column_slice(spec.target))
        .with_tolerance(spec.tolerance)
        .with_max_iterations(spec.max_iterations);
        let x = SVector::<f64, NX>::from_column_slice(x0);
        let u = SVector::<f64, NU>::from_column_slice(u0);
        let t = match &self.1 {
            Some(exact) => trim_with_jacobian(&self.0, &x, &u, &problem, |x, u| {
                (exact.jacobians)(&self.0, x, u)
            })?,
            None => trim(&self.0, &x, &u, &problem)?,
        };
        Ok(DynTrim {
            x: t.x.as_slice().to_vec(),
            u: t.u.as_slice().to_vec(),
            x_dot: t.x_dot.as_slice().to_vec(),
            residual: t.residual,
            iterations: t.iterations,
            exact: self.1.is_some(),
        })
    }
    fn n_x(&self) -> usize {
        NX
    }
    fn n_u(&self) -> usize {
        NU
    }
    fn quaternion_index(&self) -> Option<usize> {
        self.0.quaternion_index()
    }
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.0.input_limits(i)
    }
    fn position_len(&self) -> usize {
        self.0.position_len()
    }
    fn derivative_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        w: Option<&Vector6<f64>>,
        xdot: &mut [f64],
    ) -> Result<()> {
        check_len("x", NX, x.len())?;
        check_len("u", NU, u.len())?;
        check_len("xdot", NX, xdot.len())?;
        let x = SVector::<f64, NX>::from_column_slice(x);
        let u = SVector::<f64, NU>::from_column_slice(u);
        let d = match w {
            None => self.0.derivative(t, &x, &u)?,
            Some(w) => self.0.derivative_forced(t, &x, &u, w)?,
        };
        xdot.copy_from_slice(d.as_slice());
        Ok(())
    }
    /// The fixed-size loop: no heap vector per step.
    fn simulate(
        &self,
        method: FixedStep,
        t0: f64,
        dt: f64,
        x0: &[f64],
        inputs: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        let n = check_run(self, t0, dt, x0, inputs, out)?;
        let mut x = SVector::<f64, NX>::from_column_slice(x0);
        out[..NX].copy_from_slice(x0);
        // The hold and the method are set up once per run (the model's signature is not
        // rebuilt per step); the inputs and the states stay fixed-size.
        let method = match method {
            FixedStep::SemiImplicitEuler { .. } => FixedStep::SemiImplicitEuler {
                n_pos: self.0.position_len(),
            },
            m => m,
        };
        let mut sys = crate::simulation::ZeroOrderHold::new(&self.0, SVector::<f64, NU>::zeros());
        for (k, (u, row)) in inputs
            .chunks_exact(NU)
            .zip(out[NX..].chunks_exact_mut(NX))
            .take(n)
            .enumerate()
        {
            let t = t0 + k as f64 * dt;
            x = crate::simulation::run_step(
                &mut sys,
                method,
                t,
                dt,
                &x,
                SVector::<f64, NU>::from_column_slice(u),
            )
            .map_err(|e| crate::simulation::step_failed(k, t, &e))?;
            row.copy_from_slice(x.as_slice());
        }
        Ok(())
    }
}

/// Erases a fixed-size model (a library model, `model.euler()` of a vessel, a linear model)
/// to a [`DynModel`]; its whole runs stay monomorphic.
///
/// # Example
/// ```
/// use marine_core::model::{DynModel, Quaternion, erase};
/// use marine_core::models::remus100::Remus100;
/// use marine_core::Environment;
///
/// let auv = Remus100::new(Environment::default()).unwrap();
/// let quaternion = Quaternion::<_, 13, 3>::new(auv.clone()).unwrap();
/// let models: Vec<Box<dyn DynModel + Send + Sync>> = vec![erase::<_, 12, 3>(auv), erase(quaternion)];
/// assert_eq!((models[0].n_x(), models[1].n_x()), (12, 13));
/// assert_eq!(models[1].signature().quaternion_index(), Some(3));
/// ```
pub fn erase<M, const NX: usize, const NU: usize>(model: M) -> Box<dyn DynModel + Send + Sync>
where
    M: Model<f64, NX, NU> + Send + Sync + 'static,
{
    Box::new(Erased::<M, NX, NU>(model, None))
}

/// As [`erase`], for a model that linearises exactly ([`Linearize`](crate::linearization::Linearize):
/// every library model and [`Craft`](crate::craft::Craft)): [`DynModel::linearize`] is
/// available and [`DynModel::trim`] uses exact Jacobians (feature `linearize`).
///
/// # Example
/// ```
/// use marine_core::model::{DynModel, erase_exact};
/// use marine_core::models::mariner::Mariner;
///
/// let ship = erase_exact::<_, 7, 1>(Mariner::new(7.7175).unwrap());
/// let lin = ship.linearize(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], &[0.0]).unwrap();
/// assert_eq!((lin.a.nrows(), lin.b.ncols(), lin.e.ncols()), (7, 1, 3));
/// assert!(ship.exact_jacobians());
/// ```
#[cfg(feature = "linearize")]
#[cfg_attr(docsrs, doc(cfg(feature = "linearize")))]
pub fn erase_exact<M, const NX: usize, const NU: usize>(model: M) -> Box<dyn DynModel + Send + Sync>
where
    M: crate::linearization::Linearize<NX, NU> + Send + Sync + 'static,
{
    Box::new(Erased::<M, NX, NU>(
        model,
        Some(Exact {
            jacobians: |m, x, u| m.jacobians(x, u),
            linearize: |m, x, u| {
                let l = m.linearize(x, u)?;
                Ok(DynLinear {
                    a: DMatrix::from_fn(NX, NX, |i, j| l.a[(i, j)]),
                    b: DMatrix::from_fn(NX, NU, |i, j| l.b[(i, j)]),
                    e: DMatrix::from_fn(NX, 3, |i, j| l.e[(i, j)]),
                    f0: DVector::from_column_slice(l.f0.as_slice()),
                })
            },
        }),
    ))
}

/// A vessel with run-time sizes (for example `Box<dyn Vessel>`) in one attitude form, as a
/// [`DynModel`].
pub struct VesselModel<V> {
    vessel: V,
    form: AttitudeForm,
}

impl<V: Vessel<f64>> VesselModel<V> {
    /// `vessel` in the attitude form `form`.
    pub fn new(vessel: V, form: AttitudeForm) -> Self {
        Self { vessel, form }
    }

    /// The vessel.
    pub fn vessel(&self) -> &V {
        &self.vessel
    }

    /// The vessel, mutably (to change its current between runs).
    pub fn vessel_mut(&mut self) -> &mut V {
        &mut self.vessel
    }
}

impl<V: Vessel<f64>> DynModel for VesselModel<V> {
    fn signature(&self) -> Signature {
        form_signature(&self.vessel, self.form)
    }
    fn n_x(&self) -> usize {
        self.form.pose_len() + 6 + self.vessel.signature().actuator_states.len()
    }
    fn n_u(&self) -> usize {
        self.vessel.signature().inputs.len()
    }
    fn quaternion_index(&self) -> Option<usize> {
        match self.form {
            AttitudeForm::Euler => None,
            AttitudeForm::Quaternion => Some(3),
        }
    }
    fn position_len(&self) -> usize {
        self.form.pose_len()
    }
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.vessel.input_limits(i)
    }
    fn derivative_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        w: Option<&Vector6<f64>>,
        xdot: &mut [f64],
    ) -> Result<()> {
        let zero = Vector6::zeros();
        vessel_derivative_into(&self.vessel, self.form, t, x, u, w.unwrap_or(&zero), xdot)
    }
}

#[cfg(all(test, feature = "linearize"))]
mod tests {
    use super::*;
    use crate::Environment;
    use crate::linearization::Linearize;
    use crate::models::remus100::Remus100;
    use crate::trim::{TrimProblem, trim_exact};

    /// The erased linearisation and trim are the fixed-size ones, with run-time sizes.
    #[test]
    fn erased_linearize_and_trim_match_the_fixed_size_ones() {
        let auv = Remus100::new(Environment::default()).unwrap();
        let erased = erase_exact::<_, 12, 3>(auv.clone());
        let plain = erase::<_, 12, 3>(auv.clone());
        assert!(erased.exact_jacobians() && !plain.exact_jacobians());
        let mut x = SVector::<f64, 12>::zeros();
        x[6] = 1.5;
        x[11] = 0.02;
        let u = nalgebra::Vector3::new(0.05, -0.02, 120.0);
        let fixed = Linearize::<12, 3>::linearize(&auv, &x, &u).unwrap();
        let dynl = erased.linearize(x.as_slice(), u.as_slice()).unwrap();
        assert_eq!(dynl.a.as_slice(), fixed.a.as_slice());
        assert_eq!(dynl.b.as_slice(), fixed.b.as_slice());
        assert_eq!(dynl.e.as_slice(), fixed.e.as_slice());
        assert_eq!(dynl.f0.as_slice(), fixed.f0.as_slice());
        assert!(matches!(
            plain.linearize(x.as_slice(), u.as_slice()),
            Err(Error::Unsupported { .. })
        ));
        assert!(matches!(
            erased.linearize(&x.as_slice()[..11], u.as_slice()),
            Err(Error::Shape { name: "x0", .. })
        ));

        // Level flight at 1.5 m/s: free surge, pitch, heave and the shaft and stern plane.
        let mut free_states = [false; 12];
        for i in [4, 6, 8] {
            free_states[i] = true;
        }
        let free_inputs = [false, true, true];
        let mut constrained = [false; 12];
        for i in [2, 4, 6, 7, 8, 9, 10, 11] {
            constrained[i] = true;
        }
        let target = [0.0; 12];
        let spec = DynTrimSpec {
            free_states: &free_states,
            free_inputs: &free_inputs,
            constrained: &constrained,
            target: &target,
            tolerance: 1e-10,
            max_iterations: 100,
        };
        let mut x0 = SVector::<f64, 12>::zeros();
        x0[6] = 1.5;
        let u0 = nalgebra::Vector3::new(0.0, 0.0, 120.0);
        let problem = TrimProblem::new(free_states, free_inputs, constrained).unwrap();
        let fixed = trim_exact(&auv, &x0, &u0, &problem).unwrap();
        let t = erased.trim(x0.as_slice(), u0.as_slice(), &spec).unwrap();
        assert!(t.exact);
        assert_eq!(t.x.as_slice(), fixed.x.as_slice());
        assert_eq!(t.u.as_slice(), fixed.u.as_slice());
        assert_eq!(t.iterations, fixed.iterations);
        let p = plain.trim(x0.as_slice(), u0.as_slice(), &spec).unwrap();
        assert!(!p.exact && p.residual <= 1e-10);
        let short = DynTrimSpec {
            free_inputs: &[true],
            ..spec
        };
        assert!(matches!(
            erased.trim(x0.as_slice(), u0.as_slice(), &short),
            Err(Error::Shape {
                name: "free_inputs",
                ..
            })
        ));
    }
}
