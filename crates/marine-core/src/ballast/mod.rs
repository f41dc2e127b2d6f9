//! Ballast systems: pretrimming by ballast water and ballast feedback control (seed ch. 3
//! §3.2.4; Fossen 2021, §4.3).
//!
//! Water in `n` tanks of volumes `V_i` at `r_i = [x_i, y_i, z_i]` (m, in `{b}` from CO) adds the
//! generalised force
//!
//! ```text
//! g_o = ρ g [0, 0, Σ V_i, Σ y_i V_i, −Σ x_i V_i, 0]ᵀ        (N, N·m)
//! ```
//!
//! on the right-hand side of `M ν̇ + C ν + D ν + g(η) = τ + g_o + w`, where both seeds put it
//! (ch. 3 §3.2.4 and §3.5) and where the project convention does. Only heave, roll and pitch
//! have restoring forces, so a vessel is trimmed in `η_r = [z, φ, θ]`; for small angles the steady state is
//! `G_r η_r = g_o^r + w_r` with `G_r = [−Z_z 0 −Z_θ; 0 −K_φ 0; −M_z 0 −M_θ]` and
//! `g_o^r = H V`, `H = ρ g [1 … 1; y_1 … y_n; −x_1 … −x_n]`.
//!
//! * [`BallastSystem::pretrim`]: the volumes for a desired trim, `V = H⁺ G_r η_d`
//!   (`H⁺ = Hᵀ (H Hᵀ)⁻¹`), with zero disturbance.
//! * [`BallastController`]: pumps `T_j ṗ_j + p_j = sat(p_dj)` with different capacities per
//!   direction, flows `V̇ = L p`, and a PID feedback on the heave, roll and pitch error.
//!
//! The seed writes the tank weights as `g Σ V_i`; the water density is implied (the weights are
//! `W_i = ρ g V_i`), and it is taken from the [`Environment`].

#[cfg(test)]
mod tests;

use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

use crate::environment::Environment;
use crate::error::{Error, Result, check_finite};
use crate::real::{Real, cst, to_f64};

/// A ballast tank: its centre `r = [x, y, z]` (m, `{b}` from CO), its cross-section `A`
/// (m², constant with height, so the water level is `h = V/A`) and its capacity `V_max` (m³).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallastTank<T: Real = f64> {
    position: Vector3<T>,
    area: T,
    max_volume: T,
}

impl<T: Real> BallastTank<T> {
    /// Checks `A > 0`, `V_max > 0` and finite values.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `"area"` or `"max_volume"`; [`Error::NonFinite`].
    pub fn new(position: Vector3<T>, area: T, max_volume: T) -> Result<Self> {
        check_finite("position", position.iter())?;
        for (name, v) in [("area", area), ("max_volume", max_volume)] {
            if !(v.is_finite() && v > T::zero()) {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(v),
                    expected: "finite and > 0",
                });
            }
        }
        Ok(Self {
            position,
            area,
            max_volume,
        })
    }

    /// The tank centre `[x, y, z]` (m).
    pub fn position(&self) -> &Vector3<T> {
        &self.position
    }

    /// The cross-section `A` (m²).
    pub fn area(&self) -> T {
        self.area
    }

    /// The capacity `V_max` (m³).
    pub fn max_volume(&self) -> T {
        self.max_volume
    }

    /// The water level `h = V/A` (m) for the volume `V` (m³).
    pub fn level(&self, volume: T) -> T {
        volume / self.area
    }
}

/// The result of [`BallastSystem::pretrim`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pretrim<T: Real, const N: usize> {
    /// The tank volumes `V = H⁺ G_r η_d` (m³).
    pub volumes: SVector<T, N>,
    /// Whether every volume is within `0 ≤ V_i ≤ V_max,i`.
    pub within_limits: bool,
}

/// `n` ballast tanks in water of density ρ under gravity g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallastSystem<T: Real, const N: usize> {
    tanks: [BallastTank<T>; N],
    rho_g: T,
    h: SMatrix<T, 3, N>,
}

impl<T: Real, const N: usize> BallastSystem<T, N> {
    /// The tanks in the environment `env` (ρ and g).
    ///
    /// # Errors
    /// As [`Environment::validate`].
    pub fn new(tanks: [BallastTank<T>; N], env: &Environment<T>) -> Result<Self> {
        env.validate()?;
        let rho_g = env.water_density * env.gravity;
        let h = SMatrix::<T, 3, N>::from_fn(|i, j| {
            let r = tanks[j].position;
            rho_g
                * match i {
                    0 => T::one(),
                    1 => r.y,
                    _ => -r.x,
                }
        });
        Ok(Self { tanks, rho_g, h })
    }

    /// The tanks.
    pub fn tanks(&self) -> &[BallastTank<T>; N] {
        &self.tanks
    }

    /// `H = ρ g [1 … 1; y_1 … y_n; −x_1 … −x_n]` (N/m³, N·m/m³): `g_o^r = H V`.
    pub fn h_matrix(&self) -> &SMatrix<T, 3, N> {
        &self.h
    }

    /// `g_o = ρ g [0, 0, Σ V_i, Σ y_i V_i, −Σ x_i V_i, 0]` (N, N·m) for the volumes `V` (m³).
    #[doc(alias = "g_o")]
    pub fn ballast_force(&self, volumes: &SVector<T, N>) -> Vector6<T> {
        let r = self.h * volumes;
        Vector6::new(T::zero(), T::zero(), r[0], r[1], r[2], T::zero())
    }

    /// The heave, roll and pitch part `g_o^r = H V` (N, N·m).
    pub fn reduced_ballast_force(&self, volumes: &SVector<T, N>) -> Vector3<T> {
        self.h * volumes
    }

    /// `ρ g` (N/m³).
    pub fn rho_g(&self) -> T {
        self.rho_g
    }

    /// The volumes that trim the vessel to `η_d = [z_d, φ_d, θ_d]` (m, rad) with zero disturbance:
    /// `V = H⁺ G_r η_d`, `H⁺ = Hᵀ (H Hᵀ)⁻¹` (the least-norm solution of `H V = G_r η_d`).
    ///
    /// # Errors
    /// [`Error::Infeasible`] (`"tanks"`) when `H` has rank below 3 (fewer than three tanks, or
    /// tanks all on one line: some of heave, roll and pitch cannot be trimmed independently);
    /// [`Error::NonFinite`].
    ///
    /// # Example
    /// ```
    /// use marine_core::ballast::{BallastSystem, BallastTank};
    /// use marine_core::Environment;
    /// use nalgebra::{Matrix3, Vector3};
    ///
    /// // Four tanks at (±20, ±15) m; sink 0.1 m with A_wp = 400 m²: 40 m³ in total, 10 m³ each.
    /// let t = |x: f64, y: f64| BallastTank::new(Vector3::new(x, y, 10.0), 100.0, 3000.0).unwrap();
    /// let sys = BallastSystem::new([t(-20.0, -15.0), t(20.0, -15.0), t(20.0, 15.0), t(-20.0, 15.0)],
    ///     &Environment::default()).unwrap();
    /// let rho_g = 1025.0 * 9.81;
    /// let g_r = Matrix3::from_diagonal(&Vector3::new(rho_g * 400.0, 7.5e8, 9.0e8));
    /// let p = sys.pretrim(&g_r, &Vector3::new(0.1, 0.0, 0.0)).unwrap();
    /// approx::assert_relative_eq!(p.volumes[0], 10.0, epsilon = 1e-9);
    /// assert!(p.within_limits);
    /// ```
    pub fn pretrim(&self, g_r: &Matrix3<T>, eta_d: &Vector3<T>) -> Result<Pretrim<T, N>> {
        check_finite("G_r", g_r.iter())?;
        check_finite("eta_d", eta_d.iter())?;
        let hht = self.h * self.h.transpose();
        let rank_ok = {
            let sv = hht.singular_values();
            let max = sv.max();
            max > T::zero() && sv.min() > max * cst::<T>(1e-12)
        };
        let inv = if rank_ok { hht.try_inverse() } else { None };
        let inv = inv.ok_or(Error::Infeasible {
            name: "tanks",
            reason: "H has rank < 3: the tanks cannot trim heave, roll and pitch independently \
                     (fewer than three tanks, or all tanks on one line)",
        })?;
        let volumes = self.h.transpose() * (inv * (g_r * eta_d));
        Ok(Pretrim {
            volumes,
            within_limits: self.within_limits(&volumes),
        })
    }

    /// Whether `0 ≤ V_i ≤ V_max,i` for every tank.
    pub fn within_limits(&self, volumes: &SVector<T, N>) -> bool {
        volumes
            .iter()
            .zip(self.tanks.iter())
            .all(|(v, t)| *v >= T::zero() && *v <= t.max_volume)
    }
}

/// A water pump with first-order closed-loop dynamics and amplitude saturation (seed ch. 3
/// §3.2.4): `T ṗ + p = sat(p_d)`, `sat(p_d) = min(max(p_d, −p_max⁻), p_max⁺)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pump<T: Real = f64> {
    time_constant: T,
    max_positive: T,
    max_negative: T,
}

impl<T: Real> Pump<T> {
    /// A pump with time constant `T` (s, > 0) and capacities `p_max⁺ > 0` in the positive and
    /// `p_max⁻ > 0` in the negative direction (m³/s, magnitudes).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the argument.
    pub fn new(time_constant: T, max_positive: T, max_negative: T) -> Result<Self> {
        for (name, v) in [
            ("time_constant", time_constant),
            ("max_positive", max_positive),
            ("max_negative", max_negative),
        ] {
            if !(v.is_finite() && v > T::zero()) {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(v),
                    expected: "finite and > 0",
                });
            }
        }
        Ok(Self {
            time_constant,
            max_positive,
            max_negative,
        })
    }

    /// `sat(p_d)` (m³/s).
    pub fn saturate(&self, p_d: T) -> T {
        if p_d > self.max_positive {
            self.max_positive
        } else if p_d < -self.max_negative {
            -self.max_negative
        } else {
            p_d
        }
    }

    /// Whether the set-point `p_d` is beyond the pump's capacity.
    pub fn is_saturated(&self, p_d: T) -> bool {
        p_d > self.max_positive || p_d < -self.max_negative
    }

    /// `ṗ = (sat(p_d) − p) / T` (m³/s²).
    pub fn flow_rate(&self, p: T, p_d: T) -> T {
        (self.saturate(p_d) - p) / self.time_constant
    }
}

/// How often [`BallastController::simulate_with`] asks whether to stop: before every step whose
/// index is a multiple of this (a few milliseconds of an 8-tank, 6-pump loop).
pub const STOP_POLL_STEPS: usize = 4096;

/// The state of a ballast control loop: tank volumes (m³), pump flows (m³/s) and the PID
/// integrator `∫ e dt` (N·s, N·m·s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallastState<T: Real, const N: usize, const M: usize> {
    /// The tank volumes `V` (m³).
    pub volumes: SVector<T, N>,
    /// The pump flows `p` (m³/s).
    pub flows: SVector<T, M>,
    /// The integral of the error `∫ G_r (η_d − η_r) dt`.
    pub integral: Vector3<T>,
}

/// How a ballast control run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BallastStatus {
    /// `|η_r − η_d|` is within the tolerance.
    Converged,
    /// The set-point needs a ballast force that the pumps cannot produce at all (not in the
    /// range of `H L`; for example a heave change when the pumps only move water between
    /// tanks).
    Unreachable,
    /// Not converged, and at least one pump set-point is beyond its capacity: the saturated
    /// pumps cannot reach the set-point in the time simulated.
    PumpsSaturated,
    /// Not converged, and a tank ran empty or full (its volume was held at the limit).
    TankLimit,
    /// Not converged in the time simulated (no saturation, no tank limit).
    NotConverged,
}

/// The result of [`BallastController::simulate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallastRun<T: Real, const N: usize, const M: usize> {
    /// The final state.
    pub state: BallastState<T, N, M>,
    /// The final trim `η_r = [z, φ, θ]` (m, rad).
    pub trim: Vector3<T>,
    /// How the run ended.
    pub status: BallastStatus,
}

/// A ballast feedback system (seed ch. 3 §3.2.4, "Automatic pretrimming using feedback"):
///
/// ```text
/// T_j ṗ_j + p_j = sat(p_dj),   V̇ = L p,   η_r = G_r⁻¹ (H V + w_r)       (quasi-static trim)
/// e = G_r (η_d − η_r),   p_d = (H L)⁺ (K_p e + K_i ∫e dt + K_d ė),   ė = −H L p
/// ```
///
/// The PID acts on the error expressed as a force (N, N·m), giving the rate of change of the
/// ballast force it wants (N/s); `(H L)⁺` (pseudo-inverse) turns that into pump set-points. The
/// seed writes a diagonal `H_pid(s)` with one pump per DOF; with `H L` diagonal the two are the
/// same. The gains are per DOF: `K_p` (1/s), `K_i` (1/s²), `K_d` (–).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallastController<T: Real, const N: usize, const M: usize> {
    system: BallastSystem<T, N>,
    pumps: [Pump<T>; M],
    l: SMatrix<T, N, M>,
    g_r: Matrix3<T>,
    g_r_inv: Matrix3<T>,
    hl: SMatrix<T, 3, M>,
    allocation: SMatrix<T, M, 3>,
    kp: Vector3<T>,
    ki: Vector3<T>,
    kd: Vector3<T>,
}

impl<T: Real, const N: usize, const M: usize> BallastController<T, N, M> {
    /// Builds the loop from the tanks, the pumps, the flow matrix `L` (`V̇ = L p`; `L_ij = +1`
    /// when pump j fills tank i, −1 when it empties it), the restoring matrix `G_r` and the PID
    /// gains.
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] (`"G_r"`) when `G_r` is singular; [`Error::OutOfRange`] for
    /// negative gains; [`Error::NonFinite`].
    pub fn new(
        system: BallastSystem<T, N>,
        pumps: [Pump<T>; M],
        l: SMatrix<T, N, M>,
        g_r: Matrix3<T>,
        gains: [Vector3<T>; 3],
    ) -> Result<Self> {
        check_finite("L", l.iter())?;
        check_finite("G_r", g_r.iter())?;
        for g in &gains {
            check_finite("gains", g.iter())?;
            if let Some(v) = g.iter().find(|v| **v < T::zero()) {
                return Err(Error::OutOfRange {
                    name: "gains",
                    value: to_f64(*v),
                    expected: ">= 0",
                });
            }
        }
        let g_r_inv = g_r
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "G_r" })?;
        let hl = system.h * l;
        // (H L)⁺ = (H L)ᵀ ((H L)(H L)ᵀ)⁺, the 3×3 pseudo-inverse from its eigen-decomposition.
        let hlt = hl * hl.transpose();
        check_finite("H L", hlt.iter())?;
        let eig = nalgebra::SymmetricEigen::try_new(hlt, T::default_epsilon(), 10_000).ok_or(
            Error::NotConverged {
                name: "H L",
                iterations: 10_000,
                residual: f64::NAN,
                reason: "the symmetric eigen-decomposition did not converge",
            },
        )?;
        let cut = eig.eigenvalues.amax() * cst::<T>(1e-12);
        let mut sym_pinv = Matrix3::zeros();
        for k in 0..3 {
            let lambda = eig.eigenvalues[k];
            if lambda > cut {
                let v = eig.eigenvectors.column(k);
                sym_pinv += v * v.transpose() / lambda;
            }
        }
        let allocation = hl.transpose() * sym_pinv;
        Ok(Self {
            system,
            pumps,
            l,
            g_r,
            g_r_inv,
            hl,
            allocation,
            kp: gains[0],
            ki: gains[1],
            kd: gains[2],
        })
    }

    /// The tanks.
    pub fn system(&self) -> &BallastSystem<T, N> {
        &self.system
    }

    /// The quasi-static trim `η_r = G_r⁻¹ (H V + w_r)` (m, rad) for the volumes `V` and the
    /// disturbance `w_r` (N, N·m).
    pub fn trim(&self, volumes: &SVector<T, N>, w_r: &Vector3<T>) -> Vector3<T> {
        self.g_r_inv * (self.system.h * volumes + w_r)
    }

    /// The pump set-points `p_d` for the state, the desired trim `η_d` and the disturbance `w_r`.
    pub fn setpoints(
        &self,
        state: &BallastState<T, N, M>,
        eta_d: &Vector3<T>,
        w_r: &Vector3<T>,
    ) -> SVector<T, M> {
        let e = self.g_r * (eta_d - self.trim(&state.volumes, w_r));
        let e_dot = -(self.hl * state.flows);
        let u = self.kp.component_mul(&e)
            + self.ki.component_mul(&state.integral)
            + self.kd.component_mul(&e_dot);
        self.allocation * u
    }

    /// The time derivative of the loop state.
    pub fn derivative(
        &self,
        state: &BallastState<T, N, M>,
        eta_d: &Vector3<T>,
        w_r: &Vector3<T>,
    ) -> BallastState<T, N, M> {
        let p_d = self.setpoints(state, eta_d, w_r);
        let flows =
            SVector::<T, M>::from_fn(|j, _| self.pumps[j].flow_rate(state.flows[j], p_d[j]));
        BallastState {
            volumes: self.l * state.flows,
            flows,
            integral: self.g_r * (eta_d - self.trim(&state.volumes, w_r)),
        }
    }

    /// Whether the ballast force needed for `η_d` is in the range of `H L`: the residual of
    /// `H L Δp = G_r η_d − w_r − H V` after projection, relative to its size, is below `10⁻⁹`.
    pub fn is_reachable(
        &self,
        volumes: &SVector<T, N>,
        eta_d: &Vector3<T>,
        w_r: &Vector3<T>,
    ) -> bool {
        let need = self.g_r * eta_d - w_r - self.system.h * volumes;
        let achieved = self.hl * (self.allocation * need);
        let scale = need.amax().max(T::one());
        (need - achieved).amax() <= cst::<T>(1e-9) * scale
    }

    /// Simulates the loop for `steps` RK4 steps of `dt` (s) from `state` towards `η_d` under the
    /// constant disturbance `w_r`, holding volumes at their tank limits, and reports how it
    /// ended: [`BallastStatus::Converged`] when `‖η_r − η_d‖∞ ≤ tol` (m and rad alike).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `dt ≤ 0` or `tol ≤ 0`; [`Error::NonFinite`].
    #[allow(clippy::too_many_arguments)]
    pub fn simulate(
        &self,
        state: &BallastState<T, N, M>,
        eta_d: &Vector3<T>,
        w_r: &Vector3<T>,
        dt: T,
        steps: usize,
        tol: T,
    ) -> Result<BallastRun<T, N, M>> {
        self.simulate_with(state, eta_d, w_r, dt, steps, tol, |_| false)
    }

    /// [`simulate`](Self::simulate) that a caller can stop: `should_stop(k)` is asked before
    /// step `k` for every `k` that is a multiple of [`STOP_POLL_STEPS`] (`k = 0` included), and
    /// the run ends there when it returns `true` (a user's interrupt, a deadline).
    ///
    /// # Example
    /// ```
    /// use marine_core::ballast::*;
    /// use marine_core::{Environment, Error};
    /// use nalgebra::{Matrix3, SMatrix, Vector3};
    /// let tanks = [
    ///     BallastTank::new(Vector3::new(-5.0, 0.0, 1.0), 2.0, 10.0).unwrap(),
    ///     BallastTank::new(Vector3::new(5.0, 0.0, 1.0), 2.0, 10.0).unwrap(),
    /// ];
    /// let sys = BallastSystem::new(tanks, &Environment::default()).unwrap();
    /// let pumps = [Pump::new(1.0, 1.0, 1.0).unwrap()];
    /// let l = SMatrix::<f64, 2, 1>::new(1.0, -1.0);
    /// let c = BallastController::new(sys, pumps, l, Matrix3::identity(), [Vector3::zeros(); 3])
    ///     .unwrap();
    /// let s = BallastState {
    ///     volumes: [5.0, 5.0].into(),
    ///     flows: [0.0].into(),
    ///     integral: Vector3::zeros(),
    /// };
    /// let z = Vector3::zeros();
    /// // Stopped at the second poll, before step STOP_POLL_STEPS.
    /// let e = c.simulate_with(&s, &z, &z, 1.0, 10 * STOP_POLL_STEPS, 1e-6, |k| k > 0);
    /// assert!(matches!(e, Err(Error::StepFailed { step, .. }) if step == STOP_POLL_STEPS));
    /// ```
    ///
    /// # Errors
    /// As [`simulate`](Self::simulate), and [`Error::StepFailed`] (with the step reached and its
    /// time) when `should_stop` stops the run.
    #[allow(clippy::too_many_arguments)]
    pub fn simulate_with(
        &self,
        state: &BallastState<T, N, M>,
        eta_d: &Vector3<T>,
        w_r: &Vector3<T>,
        dt: T,
        steps: usize,
        tol: T,
        mut should_stop: impl FnMut(usize) -> bool,
    ) -> Result<BallastRun<T, N, M>> {
        for (name, v) in [("dt", dt), ("tol", tol)] {
            if !(v.is_finite() && v > T::zero()) {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(v),
                    expected: "finite and > 0",
                });
            }
        }
        check_finite("eta_d", eta_d.iter())?;
        check_finite("w_r", w_r.iter())?;
        check_finite("volumes", state.volumes.iter())?;
        let mut s = *state;
        let mut hit_limit = false;
        let half = cst::<T>(0.5);
        let add = |a: &BallastState<T, N, M>, b: &BallastState<T, N, M>, h: T| BallastState {
            volumes: a.volumes + b.volumes * h,
            flows: a.flows + b.flows * h,
            integral: a.integral + b.integral * h,
        };
        for k in 0..steps {
            if k % STOP_POLL_STEPS == 0 && should_stop(k) {
                return Err(Error::StepFailed {
                    step: k,
                    t: to_f64(dt) * k as f64,
                    reason: "stopped by the caller (an interrupt)",
                });
            }
            let k1 = self.derivative(&s, eta_d, w_r);
            let k2 = self.derivative(&add(&s, &k1, dt * half), eta_d, w_r);
            let k3 = self.derivative(&add(&s, &k2, dt * half), eta_d, w_r);
            let k4 = self.derivative(&add(&s, &k3, dt), eta_d, w_r);
            let six = cst::<T>(6.0);
            let two = cst::<T>(2.0);
            s = BallastState {
                volumes: s.volumes
                    + (k1.volumes + k2.volumes * two + k3.volumes * two + k4.volumes) * (dt / six),
                flows: s.flows
                    + (k1.flows + k2.flows * two + k3.flows * two + k4.flows) * (dt / six),
                integral: s.integral
                    + (k1.integral + k2.integral * two + k3.integral * two + k4.integral)
                        * (dt / six),
            };
            for (v, t) in s.volumes.iter_mut().zip(self.system.tanks.iter()) {
                if *v < T::zero() {
                    *v = T::zero();
                    hit_limit = true;
                } else if *v > t.max_volume {
                    *v = t.max_volume;
                    hit_limit = true;
                }
            }
            check_finite("state", s.volumes.iter().chain(s.flows.iter()))?;
        }
        let trim = self.trim(&s.volumes, w_r);
        let converged = (trim - eta_d).amax() <= tol;
        let p_d = self.setpoints(&s, eta_d, w_r);
        let saturated = (0..M).any(|j| self.pumps[j].is_saturated(p_d[j]));
        let status = if converged {
            BallastStatus::Converged
        } else if !self.is_reachable(&state.volumes, eta_d, w_r) {
            BallastStatus::Unreachable
        } else if saturated {
            BallastStatus::PumpsSaturated
        } else if hit_limit {
            BallastStatus::TankLimit
        } else {
            BallastStatus::NotConverged
        };
        Ok(BallastRun {
            state: s,
            trim,
            status,
        })
    }
}
