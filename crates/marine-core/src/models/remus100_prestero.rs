//! The REMUS 100 AUV with the coefficient-based model of Prestero's thesis: T. Prestero,
//! *Verification of a Six-Degree of Freedom Simulation Model for the REMUS Autonomous Underwater
//! Vehicle*, MSc thesis, MIT/WHOI Joint Program, 2001 (hdl.handle.net/1912/2910): the nonlinear
//! equations of his ch. 3 with the combined coefficients of his Appendix B (Table B.1) and the
//! component tables C.2–C.10 they are summed from.
//!
//! This is a second REMUS 100 model beside [`Remus100`](super::remus100::Remus100) (MSS's,
//! built from a spheroid and semi-empirical formulas): every force here is a tabulated
//! hydrodynamic derivative.
//!
//! ```text
//! η̇ = J(η) ν
//! M (ν̇ − ν̇_c) = τ_hydro(ν_r) + τ_fins(u_r, δ) + τ_prop − C_RB(ν_r) ν_r − g(η),   ν_r = ν − ν_c
//! ```
//!
//! * `M = M_RB + M_A` with `m = 30.51 kg`, `I_xx = 0.177`, `I_yy = I_zz = 3.45 kg·m²` about the
//!   origin at the CB, the CG at `z_g = 1.96 cm`, and the added mass `X_u̇ = −0.93 kg`,
//!   `Y_v̇ = Z_ẇ = −35.5 kg`, `Y_ṙ = −Z_q̇ = −M_ẇ = N_v̇ = 1.93 kg·m`, `K_ṗ = −0.0704`,
//!   `M_q̇ = N_ṙ = −4.88 kg·m²`.
//! * `τ_hydro`: axial drag `X_uu u|u|`, cross-flow drag `Y_vv v|v| + Y_rr r|r|`, …, rolling
//!   resistance `K_pp p|p|`, body and fin lift `Y_uv u v`, `M_uw u w`, …, and the added-mass
//!   cross terms `X_wq w q`, `Y_ur u r`, `M_rp r p`, … (Table B.1; list in [`Coefficients`]).
//! * `C_RB(ν) ν` the rigid-body Newton–Euler terms (equal to the rigid-body terms of Prestero's
//!   equations of motion with `x_g = y_g = 0`).
//! * `g(η)` the restoring forces of weight `W = m g` and buoyancy `B = 306 N` (CB at the origin;
//!   the vehicle is 7 N, about 1.5 lb, buoyant, as ballasted at sea, §2.4).
//! * `τ_fins = [0, Y_uuδr u² δ_r, Z_uuδs u² δ_s, 0, M_uuδs u² δ_s, N_uuδr u² δ_r]`, with the
//!   angles saturated at `±δ_max` ([`MAX_FIN_ANGLE`]).
//! * `τ_prop = [X_prop, 0, 0, κ X_prop, 0, 0]`: the thrust is the third input; the thesis gives
//!   one operating point, `X_prop = 3.86 N`, `K_prop = −0.543 N·m` (Table C.9), and we scale the
//!   torque with the thrust, `κ = K_prop/X_prop = −0.1407 m` (our assumption).
//!
//! ## Where the numbers come from
//! Every value is read from the thesis (through a public transcript of the full text): the
//! coefficients from Appendix B (Tables B.1, B.2), which the thesis says are the coefficients of
//! its ch. 4 with the adjustment factors of Table 8.2 applied; mass properties from Tables
//! 2.3–2.6 (`W = 2.99·10² N`, `B = 3.06·10² N`, `z_g = 1.96 cm`, `I_xx = 0.177`, `I_yy = I_zz =
//! 3.45 kg·m²`); the fin limit `δ_max = 13.6°` from Table 2.2. `m = 30.51 kg` is not printed
//! (the thesis gives `W`); with `g = 9.81 m/s²` it gives `W = 299.3 N`, Table 2.3's value to its
//! three digits. Tables B.1 and C.* agree with their sums (for example
//! `Y_ur = Y_ur,a + Y_ur,f = −0.93 + 6.15 = 5.22`, `M_uw = M_uw,a + M_uw,l + M_uw,f = 34.6 −
//! 4.47 − 6.15 = 24.0`), and the force equations here equal the thesis's own simulation code
//! (Appendix E.1.2, `REMUS.m`) to rounding (`tests/reference/prestero_thesis_remus.json`).
//!
//! [`Coefficients::unadjusted`] gives the tables before the adjustment (Tables 4.2 and 4.3).
//! Table 8.2 multiplies `K_pp` by 100, `K_ṗ` by 5, `Y_vv`, `Z_ww` and `N_rr` by 10 and `M_qq` by
//! 12.5; Appendix B applies these to `K_pp`, `K_ṗ`, `Y_vv` (`−131 → −1310 kg/m`) and `N_rr`, but
//! prints `Z_ww` unchanged (`−131 kg/m`) and `M_qq = −188 kg·m²` (20 × `−9.40`, not 12.5 ×). We
//! use Appendix B as printed, the table the thesis simulated with; the inconsistency is the
//! thesis's. (An earlier version of this model took `Y_vv = −1310` for a misprint and used
//! `−131`; that was wrong.)
//! The buoyancy is Table 2.3's `B = 306 N` ("based on experimental measurements"; Table A.1
//! lists 308 N as the measured buoyancy).
//!
//! ## Checked against the steady states the thesis reports
//! With the [`trim`](crate::trim) of this model (tests in this module):
//! * **Roll offset.** At sea at 1500 rpm and zero pitch the vehicle held `φ = −5.3°` (§4.6.2;
//!   `−5°` in §7.5); the trim in straight, level flight at `X_prop = 3.86 N` gives `φ = −5.32°`
//!   (with `θ = −2.56°`, `δ_s = −8.9°`, `δ_r = −0.94°`: the 7 N buoyancy needs a nose-down trim).
//! * **Speed.** Table 8.1 gives `u = 1.54 m/s` at 1500 rpm; `X_prop = −X_uu u|u|` gives
//!   `u = 1.544 m/s` (neutral buoyancy); in the level-flight trim `u = 1.483 m/s`, against
//!   §4.6.1's 1.51 m/s observed at sea (which would need `X_prop = 3.69 N`, not Table C.9's 3.86).
//! * **Turn.** With the rudder at about 4° and depth held by the stern planes the vehicle turned
//!   at about 10°/s (§7.5.1 at sea; §8.3 in the thesis's simulation). The depth-keeping steady
//!   turn of this model at `δ_r = ±4°` has `|ψ̇| = 9.09°/s` (port) and `8.55°/s` (starboard),
//!   `u = 1.33 m/s`; a closed-loop run with a depth controller reaches the same state. With
//!   the unadjusted `Y_vv = −131 kg/m` there is no depth-keeping turn at 4° rudder (the stern
//!   planes saturate), one more sign that the adjusted table is the one the thesis used.
//!
//! The model is open-loop unstable, as the thesis says (§10.2.3, "AUVs like REMUS can be
//! unstable when operating without control"): straight running is an equilibrium, but the
//! linear sway–yaw index `C = Y_v N_r − N_v (Y_r − m u)` is negative (the Munk moment
//! `N_uv,a = −34.6 kg` outweighs the fins) and the heave–pitch pair has an eigenvalue near
//! `+1 s⁻¹`; with the fins at zero the vehicle pitches down and settles into a descending turn.
//! Its own linearised depth-plane model (Table D.2) is unstable too.
//!
//! **Valid range:** forward speeds near 1.5 m/s. The fin angles saturate at `±δ_max = ±13.6°`
//! (Table 2.2; the thesis's `REMUS.m` clips positive angles only, a defect we do not copy); the
//! fin lift is linear in the angle, as the thesis assumes ("the control fins do not stall",
//! §1.5.2).

use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};

use crate::error::{Error, Result, check_finite};
use crate::model::{
    Forces, Inertia, InputSpec, Role, Vessel, VesselSignature, relative_velocity_terms,
    vessel_accessors, vessel_cast, vessel_forms,
};
use crate::real::{Real, cst, to_f64};
use crate::restoring::restoring_rotation;
use crate::{Environment, coriolis};

/// Names of the 12 Euler-angle states `[η; ν]`, in order.
pub const STATE_NAMES_EULER: [&str; 12] = super::remus100::STATE_NAMES_EULER;
/// Names of the 13 quaternion states `[p; q; ν]`, in order.
pub const STATE_NAMES_QUATERNION: [&str; 13] = super::remus100::STATE_NAMES_QUATERNION;
/// Names of the three inputs: rudder angle (rad), stern-plane angle (rad), propeller thrust (N).
pub const INPUT_NAMES: [&str; 3] = ["delta_r", "delta_s", "thrust"];

/// The thrust of the thesis's operating point, `X_prop = 3.86 N` (Prestero 2001, Table C.9).
pub const PRESTERO_THRUST: f64 = 3.86;
/// The propeller torque of the thesis's operating point, `K_prop = −0.543 N·m` (Table C.9).
pub const PRESTERO_TORQUE: f64 = -0.543;
/// The fin angle limit `δ_max = 13.6°` (Prestero 2001, Table 2.2), in rad: rudder and stern
/// plane commands saturate at `±δ_max`.
pub const MAX_FIN_ANGLE: f64 = 13.6 * core::f64::consts::PI / 180.0;

/// The combined hydrodynamic coefficients of Prestero (2001), Table B.1 (SI units: kg, kg/m,
/// kg·m, kg·m², per rad where angles enter). Names are SNAME's: `x_uu` is `X_u|u|`, `y_uudr` is
/// `Y_uuδr`, and so on.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub struct Coefficients<T: Real = f64> {
    pub x_uu: T,
    pub x_udot: T,
    pub x_wq: T,
    pub x_qq: T,
    pub x_vr: T,
    pub x_rr: T,
    pub y_vv: T,
    pub y_rr: T,
    pub y_uv: T,
    pub y_vdot: T,
    pub y_rdot: T,
    pub y_wp: T,
    pub y_ur: T,
    pub y_pq: T,
    pub y_uudr: T,
    pub z_ww: T,
    pub z_qq: T,
    pub z_uw: T,
    pub z_wdot: T,
    pub z_qdot: T,
    pub z_uq: T,
    pub z_vp: T,
    pub z_rp: T,
    pub z_uuds: T,
    pub k_pp: T,
    pub k_pdot: T,
    pub m_ww: T,
    pub m_qq: T,
    pub m_uw: T,
    pub m_wdot: T,
    pub m_qdot: T,
    pub m_uq: T,
    pub m_vp: T,
    pub m_rp: T,
    pub m_uuds: T,
    pub n_vv: T,
    pub n_rr: T,
    pub n_uv: T,
    pub n_vdot: T,
    pub n_rdot: T,
    pub n_ur: T,
    pub n_wp: T,
    pub n_pq: T,
    pub n_uudr: T,
}

impl<T: Real> Coefficients<T> {
    /// The coefficients before the adjustment of the thesis's Table 8.2: Tables 4.2 and 4.3
    /// (Prestero 2001), which differ from Appendix B ([`Coefficients::default`]) in
    /// `Y_vv = −131 kg/m`, `M_qq = N_rr = −9.40 kg·m²`, `K_pp = −1.30·10⁻³ kg·m²` and
    /// `K_ṗ = −1.41·10⁻² kg·m²` (the semi-empirical values of ch. 4).
    ///
    /// # Example
    /// ```
    /// use marine_core::models::remus100_prestero::Coefficients;
    /// let raw = Coefficients::<f64>::unadjusted();
    /// let adjusted = Coefficients::<f64>::default();
    /// assert_eq!(adjusted.y_vv, 10.0 * raw.y_vv); // Table 8.2: Y_vv x 10
    /// assert_eq!(raw.y_vv, raw.z_ww);             // axisymmetric before the adjustment
    /// ```
    pub fn unadjusted() -> Self {
        let c = |x: f64| cst::<T>(x);
        Self {
            y_vv: c(-131.0),
            m_qq: c(-9.40),
            n_rr: c(-9.40),
            k_pp: c(-1.30e-3),
            k_pdot: c(-1.41e-2),
            ..Self::default()
        }
    }

    /// The table with `f` applied to every coefficient, `c ↦ f(c)` (units unchanged: kg, kg/m,
    /// kg·m, kg·m², per rad), for example to move it to another scalar type:
    /// `coeff.map(|c| cst::<Dual64>(c))` gives the same table on dual numbers (zero dual parts),
    /// which is how `Linearize` rebuilds a customised model.
    ///
    /// # Example
    /// ```
    /// use marine_core::models::remus100_prestero::Coefficients;
    /// let thesis = Coefficients { y_vv: -1310.0, ..Coefficients::<f64>::default() };
    /// let single: Coefficients<f32> = thesis.map(|c| c as f32);
    /// assert_eq!(single.y_vv, -1310.0f32);
    /// assert_eq!(single.map(f64::from), thesis.map(|c| c as f32 as f64));
    /// ```
    pub fn map<S: Real>(&self, f: impl Fn(T) -> S) -> Coefficients<S> {
        Coefficients {
            x_uu: f(self.x_uu),
            x_udot: f(self.x_udot),
            x_wq: f(self.x_wq),
            x_qq: f(self.x_qq),
            x_vr: f(self.x_vr),
            x_rr: f(self.x_rr),
            y_vv: f(self.y_vv),
            y_rr: f(self.y_rr),
            y_uv: f(self.y_uv),
            y_vdot: f(self.y_vdot),
            y_rdot: f(self.y_rdot),
            y_wp: f(self.y_wp),
            y_ur: f(self.y_ur),
            y_pq: f(self.y_pq),
            y_uudr: f(self.y_uudr),
            z_ww: f(self.z_ww),
            z_qq: f(self.z_qq),
            z_uw: f(self.z_uw),
            z_wdot: f(self.z_wdot),
            z_qdot: f(self.z_qdot),
            z_uq: f(self.z_uq),
            z_vp: f(self.z_vp),
            z_rp: f(self.z_rp),
            z_uuds: f(self.z_uuds),
            k_pp: f(self.k_pp),
            k_pdot: f(self.k_pdot),
            m_ww: f(self.m_ww),
            m_qq: f(self.m_qq),
            m_uw: f(self.m_uw),
            m_wdot: f(self.m_wdot),
            m_qdot: f(self.m_qdot),
            m_uq: f(self.m_uq),
            m_vp: f(self.m_vp),
            m_rp: f(self.m_rp),
            m_uuds: f(self.m_uuds),
            n_vv: f(self.n_vv),
            n_rr: f(self.n_rr),
            n_uv: f(self.n_uv),
            n_vdot: f(self.n_vdot),
            n_rdot: f(self.n_rdot),
            n_ur: f(self.n_ur),
            n_wp: f(self.n_wp),
            n_pq: f(self.n_pq),
            n_uudr: f(self.n_uudr),
        }
    }
}

impl<T: Real> Default for Coefficients<T> {
    /// Prestero (2001), Appendix B (Tables B.1 and B.2) as printed: the adjusted coefficients
    /// the thesis simulated with (see the module documentation).
    fn default() -> Self {
        let c = |x: f64| cst::<T>(x);
        Self {
            x_uu: c(-1.62),
            x_udot: c(-0.93),
            x_wq: c(-35.5),
            x_qq: c(-1.93),
            x_vr: c(35.5),
            x_rr: c(-1.93),
            y_vv: c(-1310.0),
            y_rr: c(0.632),
            y_uv: c(-28.6),
            y_vdot: c(-35.5),
            y_rdot: c(1.93),
            y_wp: c(35.5),
            y_ur: c(5.22),
            y_pq: c(1.93),
            y_uudr: c(9.64),
            z_ww: c(-131.0),
            z_qq: c(-0.632),
            z_uw: c(-28.6),
            z_wdot: c(-35.5),
            z_qdot: c(-1.93),
            z_uq: c(-5.22),
            z_vp: c(-35.5),
            z_rp: c(1.93),
            z_uuds: c(-9.64),
            k_pp: c(-0.130),
            k_pdot: c(-0.0704),
            m_ww: c(3.18),
            m_qq: c(-188.0),
            m_uw: c(24.0),
            m_wdot: c(-1.93),
            m_qdot: c(-4.88),
            m_uq: c(-2.00),
            m_vp: c(-1.93),
            m_rp: c(4.86),
            m_uuds: c(-6.15),
            n_vv: c(-3.18),
            n_rr: c(-94.0),
            n_uv: c(-24.0),
            n_vdot: c(1.93),
            n_rdot: c(-4.88),
            n_ur: c(-2.00),
            n_wp: c(-1.93),
            n_pq: c(-4.86),
            n_uudr: c(-6.15),
        }
    }
}

/// The REMUS 100 with Prestero's (2001) coefficients; `Model<T, 12, 3>` (Euler angles) and
/// `Model<T, 13, 3>` (quaternion at index 3).
///
/// Input `u = [δ_r, δ_s, X_prop]`: rudder and stern-plane angles (rad) and propeller thrust (N);
/// the propeller torque is `κ X_prop`. See the [module documentation](self).
///
/// # Example
/// ```
/// use marine_core::models::remus100_prestero::{Remus100Prestero, PRESTERO_THRUST};
/// use marine_core::Environment;
/// use nalgebra::{Vector3, Vector6, Matrix3};
///
/// let auv = Remus100Prestero::new(Environment::default()).unwrap();
/// let u_ss = auv.straight_running_speed(PRESTERO_THRUST).unwrap();
/// approx::assert_relative_eq!(u_ss, (3.86f64 / 1.62).sqrt(), max_relative = 1e-12);
/// let nu = Vector6::new(u_ss, 0.0, 0.0, 0.0, 0.0, 0.0);
/// let tau = auv.net_force(&nu, &Matrix3::identity(), &Vector3::new(0.0, 0.0, PRESTERO_THRUST));
/// approx::assert_abs_diff_eq!(tau[0], 0.0, epsilon = 1e-12); // thrust balances the drag
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Remus100Prestero<T: Real = f64> {
    env: crate::model::ModelEnvironment<T>,
    coeff: Coefficients<T>,
    /// Mass 30.51 kg, weight `W = m g`, buoyancy `B = 306 N` (Prestero 2001;
    /// see the module documentation on the buoyancy).
    mass: T,
    weight: T,
    buoyancy: T,
    /// CG `[0, 0, 0.0196]` m relative to the origin at the CB.
    r_g: Vector3<T>,
    r_b: Vector3<T>,
    /// Torque-to-thrust ratio `κ = K_prop/X_prop` (m).
    kappa: T,
    /// The fin angle limit `δ_max` (rad), [`MAX_FIN_ANGLE`].
    fin_limit: T,
    inertia: Inertia<T>,
}

impl<T: Real> Remus100Prestero<T> {
    /// The vehicle with Prestero's coefficients ([`Coefficients::default`]) in `env` (gravity
    /// for `W = m g`, and the current; the density is not used: the coefficients are
    /// dimensional, for the thesis's sea water).
    ///
    /// # Errors
    /// As [`Self::with_coefficients`].
    pub fn new(env: Environment<T>) -> Result<Self> {
        Self::with_coefficients(Coefficients::default(), env)
    }

    /// The vehicle with the coefficient table `coeff` (for example
    /// [`Coefficients::unadjusted`]).
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::NonFinite`] for a non-finite coefficient;
    /// [`Error::NotPositiveDefinite`] when `M = M_RB + M_A` is not.
    pub fn with_coefficients(coeff: Coefficients<T>, env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let k = &coeff;
        let all = [
            k.x_uu, k.x_udot, k.x_wq, k.x_qq, k.x_vr, k.x_rr, k.y_vv, k.y_rr, k.y_uv, k.y_vdot,
            k.y_rdot, k.y_wp, k.y_ur, k.y_pq, k.y_uudr, k.z_ww, k.z_qq, k.z_uw, k.z_wdot, k.z_qdot,
            k.z_uq, k.z_vp, k.z_rp, k.z_uuds, k.k_pp, k.k_pdot, k.m_ww, k.m_qq, k.m_uw, k.m_wdot,
            k.m_qdot, k.m_uq, k.m_vp, k.m_rp, k.m_uuds, k.n_vv, k.n_rr, k.n_uv, k.n_vdot, k.n_rdot,
            k.n_ur, k.n_wp, k.n_pq, k.n_uudr,
        ];
        check_finite("coefficients", all.iter())?;
        let mass = c(30.51);
        let r_g = Vector3::new(T::zero(), T::zero(), c(0.0196));
        let inertia = Matrix3::from_diagonal(&Vector3::new(c(0.177), c(3.45), c(3.45)));
        let m_rb = crate::rigid_body::mass_matrix(mass, &r_g, &inertia);
        let z = T::zero();
        #[rustfmt::skip]
        let m_a = -Matrix6::new(
            k.x_udot, z, z, z, z, z,
            z, k.y_vdot, z, z, z, k.y_rdot,
            z, z, k.z_wdot, z, k.z_qdot, z,
            z, z, z, k.k_pdot, z, z,
            z, z, k.m_wdot, z, k.m_qdot, z,
            z, k.n_vdot, z, z, z, k.n_rdot,
        );
        let inertia = Inertia::positive_definite(m_rb, m_a)?;
        Ok(Self {
            weight: mass * env.gravity,
            env: env.into(),
            coeff,
            mass,
            buoyancy: c(306.0),
            r_g,
            r_b: Vector3::zeros(),
            kappa: c(PRESTERO_TORQUE / PRESTERO_THRUST),
            fin_limit: c(MAX_FIN_ANGLE),
            inertia,
        })
    }

    /// The coefficient table.
    pub fn coefficients(&self) -> &Coefficients<T> {
        &self.coeff
    }

    vessel_accessors!(inherent: environment, mass_matrix);

    /// The mass (kg), weight `W = m g` and buoyancy `B` (N).
    pub fn mass_weight_buoyancy(&self) -> (T, T, T) {
        (self.mass, self.weight, self.buoyancy)
    }

    /// The straight-running speed `u = √(X_prop / −X_uu)` (m/s) at the thrust `X_prop > 0` (N),
    /// where the thrust balances the axial drag.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless `thrust > 0`.
    pub fn straight_running_speed(&self, thrust: T) -> Result<T> {
        if !thrust.is_finite() || thrust <= T::zero() {
            return Err(Error::OutOfRange {
                name: "thrust",
                value: to_f64(thrust),
                expected: "> 0",
            });
        }
        Ok((thrust / -self.coeff.x_uu).sqrt())
    }

    /// The speed `U = √(u² + v² + w²)` (m/s).
    pub fn speed<const NX: usize>(&self, x: &SVector<T, NX>) -> T {
        x.fixed_rows::<3>(NX - 6).norm()
    }

    /// The force terms (see [`Vessel::forces`]) at the relative velocity `ν_r = ν − ν_c`, the
    /// rotation `R` from `{b}` to `{n}` and `u = [δ_r, δ_s, X_prop]` (fin angles saturated at
    /// `±δ_max`), without the current's inertial force.
    #[inline(always)]
    fn terms(&self, nu_r: &Vector6<T>, r: &Matrix3<T>, u: &[T]) -> Forces<T> {
        let k = &self.coeff;
        let nu = nu_r;
        let (uu, v, w, p, q, rr) = (nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]);
        let lim = self.fin_limit;
        let sat = |d: T| {
            if d > lim {
                lim
            } else if d < -lim {
                -lim
            } else {
                d
            }
        };
        let (dr, ds, thrust) = (sat(u[0]), sat(u[1]), u[2]);
        let u2 = uu * uu;
        let x = k.x_uu * uu * uu.abs()
            + k.x_wq * w * q
            + k.x_qq * q * q
            + k.x_vr * v * rr
            + k.x_rr * rr * rr;
        let y = k.y_vv * v * v.abs()
            + k.y_rr * rr * rr.abs()
            + k.y_uv * uu * v
            + k.y_wp * w * p
            + k.y_ur * uu * rr
            + k.y_pq * p * q;
        let zf = k.z_ww * w * w.abs()
            + k.z_qq * q * q.abs()
            + k.z_uw * uu * w
            + k.z_uq * uu * q
            + k.z_vp * v * p
            + k.z_rp * rr * p;
        let kf = k.k_pp * p * p.abs();
        let mf = k.m_ww * w * w.abs()
            + k.m_qq * q * q.abs()
            + k.m_rp * rr * p
            + k.m_uq * uu * q
            + k.m_uw * uu * w
            + k.m_vp * v * p;
        let nf = k.n_vv * v * v.abs()
            + k.n_rr * rr * rr.abs()
            + k.n_uv * uu * v
            + k.n_pq * p * q
            + k.n_wp * w * p
            + k.n_ur * uu * rr;
        // Hull: every tabulated velocity-dependent derivative (Table B.1).
        let hydro = Vector6::new(x, y, zf, kf, mf, nf);
        let actuator = Vector6::new(
            thrust,
            k.y_uudr * u2 * dr,
            k.z_uuds * u2 * ds,
            self.kappa * thrust,
            k.m_uuds * u2 * ds,
            k.n_uudr * u2 * dr,
        );
        Forces {
            coriolis: coriolis::force(&self.inertia.m_rb, nu),
            damping: -hydro,
            restoring: restoring_rotation(self.weight, self.buoyancy, r, &self.r_g, &self.r_b),
            actuator,
            current_inertia: Vector6::zeros(),
        }
    }

    /// The total force on the right-hand side, `τ_hydro(ν_r) + τ_fins + τ_prop − C_RB(ν_r)ν_r −
    /// g(R)` (N, N·m), for the relative velocity `ν_r = ν − ν_c`, the rotation `R` from `{b}` to
    /// `{n}` and `u = [δ_r, δ_s, X_prop]` (fin angles saturated at `±δ_max`): the net force
    /// `M (ν̇ − ν̇_c)` of the [`Vessel::forces`] terms without an external force, as a vector.
    pub fn net_force(&self, nu_r: &Vector6<T>, r: &Matrix3<T>, u: &Vector3<T>) -> Vector6<T> {
        self.terms(nu_r, r, u.as_slice()).net(&Vector6::zeros())
    }
}

/// Name and inputs of the Prestero REMUS 100 (no actuator states). Signs from the model's
/// coefficients (checked in the tests): a positive rudder (`N_uuδr < 0`) turns the vehicle to
/// port, a positive stern plane (`M_uuδs < 0`) pitches the nose down. The thrust is a force
/// given directly (`X = X_prop`, with the torque `K = κ X_prop`), not saturated.
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "remus100_prestero",
    inputs: &[
        InputSpec::limited(
            "delta_r",
            "rad",
            Role::Rudder,
            -MAX_FIN_ANGLE,
            MAX_FIN_ANGLE,
            -1,
        ),
        InputSpec::limited(
            "delta_s",
            "rad",
            Role::SternPlane,
            -MAX_FIN_ANGLE,
            MAX_FIN_ANGLE,
            -1,
        ),
        InputSpec::free("thrust", "N", Role::Force(0)),
    ],
    actuator_states: &[],
};

/// The terms of Prestero's REMUS 100 (Prestero 2001, ch. 3 and Table B.1), which writes
/// `M (ν̇ − ν̇_c) = τ_hydro(ν_r) + τ_fins + τ_prop − C_RB(ν_r) ν_r − g(η)`. In [`Forces`]:
/// `coriolis = C_RB(ν_r) ν_r` (the rigid-body Newton–Euler terms, in the relative velocity as
/// the model writes them); `damping = −τ_hydro`, every tabulated velocity-dependent hull
/// coefficient — axial and cross-flow drag, rolling resistance, body and fin lift (`Y_uv`,
/// `M_uw`, …) and the added-mass cross terms and Munk moments (`X_wq`, `Y_ur`, `N_uv`, …): the
/// table combines the added-mass, lift and fin parts of a coefficient (`Y_ur = Y_ur,a + Y_ur,f`),
/// so they are not split into `coriolis` and `damping`; `restoring = g(R)` with `W ≠ B`;
/// `actuator = τ_fins + τ_prop = [X_prop, Y_uuδr u_r² δ_r, Z_uuδs u_r² δ_s, κ X_prop,
/// M_uuδs u_r² δ_s, N_uuδr u_r² δ_r]`; `current_inertia = M ν̇_c`. (The thesis has no current;
/// in Fossen's form of its equations the current enters through `ν_r = ν − ν_c`, with the
/// [`Body`](crate::model::Body)'s `ν_c = [Rᵀ v_cⁿ; 0₃]` and `ν̇_c = [−ω × v_c^b; 0₃]`.)
impl<T: Real> Vessel<T> for Remus100Prestero<T> {
    vessel_accessors!(SIGNATURE);

    relative_velocity_terms!(|self, body, u| self.terms(&body.nu_r(), &body.rotation, u));
}

vessel_forms!(
    Remus100Prestero,
    SIGNATURE,
    inputs = 3,
    euler = 12,
    quaternion = 13
);

vessel_cast!(
    /// The Prestero REMUS 100 on another scalar with its own coefficient table (for example the unadjusted table of the thesis), every coefficient converted by [`recast`](crate::model::recast).
    Remus100Prestero,
    |self| {
        Remus100Prestero::with_coefficients(
            self.coefficients().map(crate::model::recast),
            crate::model::Cast::cast(self.environment())?,
        )
    }
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::FixedStep;
    use crate::model::Body;
    use crate::model::Model;
    use crate::model::testing::{
        VesselCase, check_input_signs, check_vessel_case, finite_f32_derivative,
    };
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    fn auv() -> Remus100Prestero<f64> {
        Remus100Prestero::new(Environment::default()).unwrap()
    }

    #[test]
    fn table_consistency() {
        let k = Coefficients::<f64>::default();
        // Sums of the component tables C.4, C.6, C.8, C.10 (Prestero 2001).
        assert_relative_eq!(k.y_ur, -0.93 + 6.15, epsilon = 1e-12);
        assert_relative_eq!(k.z_uq, 0.93 - 6.15, epsilon = 1e-12);
        assert_relative_eq!(k.m_uq, 1.93 - 3.93, epsilon = 1e-12);
        assert_relative_eq!(k.n_ur, 1.93 - 3.93, epsilon = 1e-12);
        assert_relative_eq!(k.m_uw, 34.6 - 4.47 - 6.15, epsilon = 0.03);
        assert_relative_eq!(k.n_uv, -34.6 + 4.47 + 6.15, epsilon = 0.03);
        // Axisymmetry (before the adjustment of Table 8.2 for the cross-flow drag).
        let raw = Coefficients::<f64>::unadjusted();
        assert_eq!(raw.y_vv, raw.z_ww);
        assert_eq!(raw.m_qq, raw.n_rr);
        assert_eq!(k.y_rr, -k.z_qq);
        assert_eq!(k.m_ww, -k.n_vv);
        assert_eq!(k.y_uudr, -k.z_uuds);
        assert_eq!(k.m_uuds, k.n_uudr);
        let m = auv();
        let mm = m.mass_matrix();
        assert_relative_eq!(*mm, mm.transpose(), epsilon = 1e-12);
        assert_relative_eq!(mm[(0, 0)], 30.51 + 0.93);
        // The Table 8.2 factors that Appendix B applies (K_pp x 100, K_pdot x 5, Y_vv x 10,
        // N_rr x 10); M_qq is x 20 there, not the listed 12.5, and Z_ww is left as it was.
        assert_relative_eq!(k.k_pp, 100.0 * raw.k_pp, max_relative = 1e-12);
        assert_relative_eq!(k.k_pdot, 5.0 * raw.k_pdot, max_relative = 0.002);
        assert_relative_eq!(k.y_vv, 10.0 * raw.y_vv, max_relative = 1e-12);
        assert_relative_eq!(k.n_rr, 10.0 * raw.n_rr, max_relative = 1e-12);
        assert_relative_eq!(k.m_qq, 20.0 * raw.m_qq, max_relative = 1e-12);
        assert_eq!(k.z_ww, raw.z_ww);
        let changed = [
            (k.y_vv, raw.y_vv),
            (k.m_qq, raw.m_qq),
            (k.n_rr, raw.n_rr),
            (k.k_pp, raw.k_pp),
            (k.k_pdot, raw.k_pdot),
        ];
        assert!(changed.iter().all(|(a, b)| a != b));
        // Everything else is the same in both tables.
        let same = Coefficients {
            y_vv: k.y_vv,
            m_qq: k.m_qq,
            n_rr: k.n_rr,
            k_pp: k.k_pp,
            k_pdot: k.k_pdot,
            ..raw
        };
        assert_eq!(same, k);
    }

    #[test]
    fn fins_saturate_at_the_thesis_limit_both_ways() {
        // Table 2.2: 13.6 deg. The thesis's REMUS.m clips positive angles only; we clip both.
        let m = auv();
        let nu = Vector6::new(1.5, 0.0, 0.0, 0.0, 0.0, 0.0);
        let r = Matrix3::identity();
        let at = |dr: f64, ds: f64| m.net_force(&nu, &r, &Vector3::new(dr, ds, 3.86));
        let lim = MAX_FIN_ANGLE;
        assert_relative_eq!(lim.to_degrees(), 13.6, epsilon = 1e-12);
        assert_eq!(at(0.5, -0.5), at(lim, -lim));
        assert_eq!(at(-0.5, 0.5), at(-lim, lim));
        assert!(at(0.9 * lim, 0.0)[1] < at(lim, 0.0)[1]);
    }

    /// Straight and level flight (free: φ, θ, u, v, w, δ_r, δ_s) at the thesis thrust.
    fn level_flight(m: &Remus100Prestero<f64>) -> crate::trim::Trim<12, 3> {
        use crate::trim::{TrimProblem, trim};
        let steady = [2, 3, 4, 5, 6, 7, 8, 9, 10, 11]; // every rate but x, y
        let p = TrimProblem::from_indices(&[3, 4, 6, 7, 8], &[0, 1], &steady).unwrap();
        let mut x0 = SVector::<f64, 12>::zeros();
        x0[6] = 1.5;
        trim(m, &x0, &Vector3::new(0.0, 0.0, PRESTERO_THRUST), &p).unwrap()
    }

    #[test]
    fn level_flight_reproduces_the_roll_offset_and_speed_reported_at_sea() {
        // Prestero 2001, §4.6.2: roll offset −5.3° at 1500 rpm (§7.5: "negative five degrees");
        // §4.6.1: 1.51 m/s at sea; Table 8.1: 1.54 m/s.
        let t = level_flight(&auv());
        let phi = t.x[3].to_degrees();
        assert!((phi + 5.3).abs() < 0.1, "roll {phi} deg");
        let speed = t.x.fixed_rows::<3>(6).norm();
        assert!((speed - 1.51).abs() < 0.03, "speed {speed} m/s");
        // The 7 N buoyant vehicle trims nose down with its stern planes, and the fins stay
        // inside their limit.
        assert!(t.x[4] < 0.0 && t.u[1] < 0.0 && t.u[1] > -MAX_FIN_ANGLE);
        // u = 1.544 m/s rounds to Table 8.1's 1.54 m/s when nothing else acts (W = B).
        let neutral = Remus100Prestero::new(Environment {
            gravity: 306.0 / 30.51,
            ..Default::default()
        })
        .unwrap();
        let u_ss = neutral.straight_running_speed(PRESTERO_THRUST).unwrap();
        assert_relative_eq!((u_ss * 100.0).round() / 100.0, 1.54);
    }

    /// The depth-keeping steady turn at rudder `dr` (free: φ, θ, u, v, w, p, q, r, δ_s;
    /// constrained: every rate but x, y, ψ) from the guess `x0`.
    fn depth_keeping_turn(
        m: &Remus100Prestero<f64>,
        dr: f64,
        x0: &SVector<f64, 12>,
        ds0: f64,
    ) -> crate::Result<crate::trim::Trim<12, 3>> {
        use crate::trim::{TrimProblem, trim};
        let free = [3, 4, 6, 7, 8, 9, 10, 11];
        let p = TrimProblem::from_indices(&free, &[1], &[2, 3, 4, 6, 7, 8, 9, 10, 11])?;
        trim(m, x0, &Vector3::new(dr, ds0, PRESTERO_THRUST), &p)
    }

    /// A depth controller on the stern planes, `δ_s = sat(−0.3 (z − z_d) + 1.5 θ + 0.8 q)`
    /// (positive δ_s pitches the nose down), with the rudder at `dr` after 10 s: 50 s at 0.02 s.
    fn closed_loop_turn(m: &Remus100Prestero<f64>, dr: f64) -> (SVector<f64, 12>, f64) {
        let mut x = SVector::<f64, 12>::zeros();
        x[2] = 5.0;
        x[3] = (-5f64).to_radians(); // Table 8.1's initial conditions
        x[6] = 1.54;
        let mut ds = 0.0;
        for k in 0..2500 {
            let t = k as f64 * 0.02;
            ds = (-0.3 * (x[2] - 5.0) + 1.5 * x[4] + 0.8 * x[10])
                .clamp(-MAX_FIN_ANGLE, MAX_FIN_ANGLE);
            let u = Vector3::new(if t > 10.0 { dr } else { 0.0 }, ds, PRESTERO_THRUST);
            x = crate::simulation::step(m, FixedStep::Rk4, t, 0.02, &x, &u).unwrap();
        }
        (x, ds)
    }

    #[test]
    fn four_degrees_of_rudder_turn_the_vehicle_at_about_ten_degrees_per_second() {
        // Prestero 2001, §7.5.1 (at sea, depth held by the autopilot) and §8.3 (his simulation):
        // "for a rudder angle of roughly four degrees, the vehicle yaw rate was approximately
        // 10 degrees/second". A closed-loop run with a depth controller settles into a steady
        // turn; the trim from its end state is the exact steady turn, and both agree.
        let m = auv();
        for (dr, expected) in [(4f64, -9.09), (-4.0, 8.55)] {
            let dr = dr.to_radians();
            let (x, ds) = closed_loop_turn(&m, dr);
            let t = depth_keeping_turn(&m, dr, &x, ds).unwrap();
            let psi_dot = t.x_dot[5].to_degrees();
            assert!((psi_dot - expected).abs() < 0.01, "{psi_dot} deg/s");
            assert!(
                (psi_dot.abs() - 10.0).abs() < 1.6,
                "{psi_dot} deg/s, not about 10"
            );
            assert!(t.x_dot[2].abs() < 1e-9, "depth rate {}", t.x_dot[2]);
            // The closed loop is at the trim (to the settling left after 40 s).
            assert!((x[11] - t.x[11]).abs() < 2e-3, "r {} vs {}", x[11], t.x[11]);
            assert!((t.u[1]).abs() < MAX_FIN_ANGLE);
        }
        // With the unadjusted Y_vv = −131 kg/m the stern planes cannot hold the depth in the
        // 4° turn (they saturate), which the adjusted table fixes.
        let raw = Remus100Prestero::with_coefficients(
            Coefficients {
                y_vv: -131.0,
                ..Coefficients::default()
            },
            Environment::default(),
        )
        .unwrap();
        let (_, ds) = closed_loop_turn(&raw, 4f64.to_radians());
        assert_eq!(ds, MAX_FIN_ANGLE.copysign(ds));
    }

    #[test]
    fn straight_running_steady_state() {
        // u = √(X_prop/−X_uu) at the thesis thrust, with W = B so that nothing else acts.
        let env = Environment {
            gravity: 306.0 / 30.51,
            ..Default::default()
        };
        let m = Remus100Prestero::new(env).unwrap();
        let u_ss = m.straight_running_speed(PRESTERO_THRUST).unwrap();
        assert_relative_eq!(u_ss, 1.5436, epsilon = 1e-4);
        // Straight running at u_ss, rolled by the propeller torque to sin φ = K_prop / (z_g W)
        // (about −5.3°), is an equilibrium: ν̇ = 0.
        let (_, w, _) = m.mass_weight_buoyancy();
        let phi_ss = (PRESTERO_TORQUE / (0.0196 * w)).asin();
        assert!(phi_ss.to_degrees() < -5.0 && phi_ss.to_degrees() > -5.6);
        let mut x = SVector::<f64, 12>::zeros();
        x[3] = phi_ss;
        x[6] = u_ss;
        let u = Vector3::new(0.0, 0.0, PRESTERO_THRUST);
        let f = Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &u).unwrap();
        for i in 6..12 {
            assert!(f[i].abs() < 1e-12, "nu_dot[{}] = {}", i - 6, f[i]);
        }
        // It is directionally unstable: the linear sway–yaw stability index
        // C = Y_v N_r − N_v (Y_r − m u) with Y_v = Y_uv u, Y_r = Y_ur u, N_v = N_uv u,
        // N_r = N_ur u is negative, and a run from slightly off the equilibrium ends in a turn.
        let k = m.coefficients();
        let big_c = k.y_uv * u_ss * k.n_ur * u_ss - k.n_uv * u_ss * (k.y_ur - 30.51) * u_ss;
        assert!(big_c < 0.0, "{big_c}");
        let mut x0 = x;
        x0[7] = 0.01;
        let inputs = [u; 3000];
        let mut out = [SVector::<f64, 12>::zeros(); 3001];
        simulate(&m, FixedStep::Rk4, 0.0, 0.02, &x0, &inputs, &mut out).unwrap();
        assert!(
            out[3000][11].abs() > 0.05,
            "turning after 60 s: r = {}",
            out[3000][11]
        );
        assert!(m.straight_running_speed(0.0).is_err());
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut m = auv();
        let fin = MAX_FIN_ANGLE;
        let x = SVector::<f64, 12>::from_column_slice(&[
            1.0, -2.0, 5.0, 0.1, -0.15, 0.7, 1.4, 0.1, -0.05, 0.02, -0.03, 0.05,
        ]);
        let u = Vector3::new(0.1, -0.05, 3.0);
        let f = 1.2 * fin;
        let inputs = [(-f, f), (-f, f), (-1.0, 8.0)];
        let case = VesselCase::new(1.5, x, u, inputs).names(
            &STATE_NAMES_EULER,
            &STATE_NAMES_QUATERNION,
            &INPUT_NAMES,
        );
        check_vessel_case::<_, 12, 13, 3>(&mut m, &case);
        // The net force is the trait's terms at the same ν_r and R (no current: ν_r = ν).
        let m = auv();
        let r = crate::kinematics::euler::rotation(&Vector3::new(x[3], x[4], x[5]));
        let nu: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
        let body = Body::new(
            0.0,
            crate::kinematics::pose::Pose {
                position: Vector3::new(x[0], x[1], x[2]),
                attitude: crate::kinematics::pose::Attitude::Euler(Vector3::new(x[3], x[4], x[5])),
            },
            r,
            nu,
            &m.env.current,
            &[],
        );
        let f = Vessel::forces(&m, &body, u.as_slice()).unwrap();
        assert_eq!(f.net(&Vector6::zeros()), m.net_force(&nu, &r, &u));
    }

    #[test]
    fn signature_names_limits_and_signs() {
        use crate::model::Role;
        let m = auv();
        let sig = m.euler().signature();
        assert_eq!(sig.input_index(Role::Force(0)), Some(2));
        assert_eq!(sig.inputs[0].max, MAX_FIN_ANGLE);
        assert_eq!(sig.inputs[1].min, -MAX_FIN_ANGLE);
        assert_eq!(sig.inputs[2].max, f64::INFINITY);
        // Each sign from the derivative at 1.5 m/s: a positive rudder turns to port (ṙ < 0), a
        // positive stern plane pitches the nose down (q̇ < 0).
        let mut x0 = SVector::<f64, 12>::zeros();
        x0[2] = 5.0;
        x0[6] = 1.5;
        let u0 = Vector3::new(0.0, 0.0, PRESTERO_THRUST);
        check_input_signs(&m.euler(), &x0, &u0, &[(0, 0.1), (1, 0.1)]);
        assert_eq!((sig.inputs[0].sign, sig.inputs[1].sign), (-1, -1));
    }

    #[test]
    fn drifting_with_the_current_is_force_free() {
        // At ν = ν_c (no relative motion), level, W = B: ν̇ = ν̇_c = 0 for ω = 0.
        let env = Environment {
            gravity: 306.0 / 30.51,
            current: crate::Current {
                speed: 0.5,
                direction: 0.3,
                vertical: 0.0,
            },
            ..Default::default()
        };
        let m = Remus100Prestero::new(env).unwrap();
        let mut x = SVector::<f64, 12>::zeros();
        x[5] = 1.0;
        x[6] = 0.5 * (0.3f64 - 1.0).cos();
        x[7] = 0.5 * (0.3f64 - 1.0).sin();
        let f = Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &Vector3::zeros()).unwrap();
        for i in 6..12 {
            assert!(f[i].abs() < 1e-12, "{}", f[i]);
        }
    }

    #[test]
    fn rudder_turns_to_port_or_starboard_consistently() {
        // A positive rudder angle gives +Y at the tail and therefore a negative yaw moment.
        let m = auv();
        let nu = Vector6::new(1.5, 0.0, 0.0, 0.0, 0.0, 0.0);
        let f0 = m.net_force(&nu, &Matrix3::identity(), &Vector3::new(0.0, 0.0, 3.86));
        let f1 = m.net_force(&nu, &Matrix3::identity(), &Vector3::new(0.1, 0.0, 3.86));
        assert!(f1[1] - f0[1] > 0.0 && f1[5] - f0[5] < 0.0);
        let f2 = m.net_force(&nu, &Matrix3::identity(), &Vector3::new(0.0, 0.1, 3.86));
        assert!(f2[2] - f0[2] < 0.0 && f2[4] - f0[4] < 0.0);
    }

    #[test]
    fn errors_and_f32() {
        let bad = Coefficients {
            x_udot: f64::NAN,
            ..Coefficients::default()
        };
        assert!(Remus100Prestero::with_coefficients(bad, Environment::default()).is_err());
        let bad = Coefficients {
            m_qdot: 100.0,
            ..Coefficients::default()
        };
        assert!(matches!(
            Remus100Prestero::with_coefficients(bad, Environment::default()),
            Err(Error::NotPositiveDefinite { .. })
        ));
        let m = auv();
        let mut x = SVector::<f64, 12>::zeros();
        x[4] = core::f64::consts::FRAC_PI_2;
        assert!(Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &Vector3::zeros()).is_err());
        let m32 = Remus100Prestero::<f32>::new(Environment::default()).unwrap();
        finite_f32_derivative::<_, 12, 3>(&m32, 1.5, &[], &Vector3::new(0.1, 0.1, 3.86));
    }
}
