//! The cross-flow drag principle (Faltinsen 1990, *Sea Loads on Ships and Offshore Structures*;
//! Fossen 2021, §6.4.3; seed notes ch. 6, §6.4.3; MSS `crossFlowDrag`): strip theory for the
//! nonlinear damping in sway/yaw and heave/pitch,
//!
//! ```text
//! Y = −½ρ ∫ T(x) C_d^2D(x) |v_r + x r| (v_r + x r) dx,         N = ∫ x dY
//! Z = −½ρ ∫ T(x) C_d^2D(x) |w_r − x q| (w_r − x q) dx,         M = −∫ x dZ
//! ```
//!
//! over `x ∈ [−L/2, L/2]` (m), with the relative velocities `ν_r = ν − ν_c` (m/s, rad/s), the
//! draft/projected height `T(x)` (m) and the 2-D drag coefficient `C_d^2D(x)`. As in MSS the same
//! projected height `T` is used for sway and heave. The result is the force on the craft
//! (right-hand side of the equations of motion); it opposes the cross-flow.
//!
//! **Stations (no allocation).** MSS sums 21 stations spaced `L/20`. Here the integral is the
//! trapezoidal rule over a fixed-size array of `N` equally spaced stations (a `const` generic, so
//! no heap): [`cross_flow_drag_sections`] takes `T(x_i) C_d(x_i)` per station,
//! [`cross_flow_drag`] uses 21 stations with a constant section.

use nalgebra::{Matrix2, Vector2, Vector6};

use super::{density, hoerner, positive, viscosity};
use crate::Environment;
use crate::error::{Error, Result, check_finite};
use crate::real::{Real, cst};

/// The number of stations used by [`cross_flow_drag`] (MSS: 21 stations, 20 strips).
pub const CROSS_FLOW_STATIONS: usize = 21;

/// Where [`cross_flow_drag`] gets its 2-D drag coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CrossFlowDragModel<T: Real = f64> {
    /// Hoerner's curve `C_d^2D(B/2T)` ([`hoerner`](super::hoerner())); MSS `'Hoerner'` (default).
    Hoerner,
    /// A finite circular cylinder of diameter `B` ([`cylinder_drag_2d`](super::cylinder_drag_2d())),
    /// with the cross-flow Reynolds number `Re = √(v_r² + w_r²) B / ν`; MSS `'cylinder'`.
    ///
    /// **Difference from MSS:** MSS forms this Reynolds number with the body length `L` instead of
    /// the diameter, which puts a 1.6 m AUV at 0.3 m/s past the drag crisis (`C_d ≈ 0.5` instead
    /// of 1.2). Hoerner's cylinder curve is for `Re` based on the diameter. To reproduce MSS, call
    /// [`cylinder_drag_2d`](super::cylinder_drag_2d) with `U L / ν` and pass the result as
    /// [`CrossFlowDragModel::Constant`].
    Cylinder,
    /// A given constant `C_d^2D` (dimensionless).
    Constant(T),
}

/// Cross-flow drag `τ = [0, Y, Z, 0, M, N]` (N, N·m) of a hull of length `L` (m), beam or
/// diameter `B` (m) and draft/projected height `T` (m) at the relative velocity `ν_r`, with a
/// constant section `T C_d^2D` over [`CROSS_FLOW_STATIONS`] stations (see the module
/// documentation). `ρ` and, for the cylinder model, `ν` come from `env` (MSS hard-codes
/// ρ = 1025 kg/m³ and ν = 10⁻⁶ m²/s).
///
/// **Difference from MSS:** MSS weights all 21 stations by the full `L/20`, a rectangle rule over
/// an effective length of 1.05 `L`; here the end stations get `L/40` (trapezoidal rule), so pure
/// sway gives exactly `Y = −½ ρ T C_d L |v| v`. MSS's value is this one plus the two end terms
/// `−½ ρ T C_d (L/40) (|v ± rL/2|(v ± rL/2))` (and the same for heave and the moments). See also
/// [`CrossFlowDragModel::Cylinder`] for the cylinder model's Reynolds number.
///
/// # Errors
/// [`Error::OutOfRange`] unless `L`, `B`, `T`, `ρ` (and `ν` for the cylinder) are `> 0`;
/// [`Error::NonFinite`] for a non-finite `nu_r`.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::{cross_flow_drag, CrossFlowDragModel}, Environment};
/// use nalgebra::Vector6;
/// let env = Environment::default();
/// let nu_r = Vector6::new(1.0, 0.3, 0.0, 0.0, 0.0, 0.0);            // pure sway
/// let tau = cross_flow_drag(5.0, 2.0, 0.4, &nu_r, CrossFlowDragModel::Constant(0.8), &env).unwrap();
/// approx::assert_relative_eq!(tau[1], -0.5 * 1025.0 * 0.4 * 0.8 * 5.0 * 0.09, epsilon = 1e-9);
/// assert!(f64::abs(tau[5]) < 1e-9);
/// ```
#[doc(alias = "crossFlowDrag")]
#[inline(always)]
pub fn cross_flow_drag<T: Real>(
    length: T,
    beam: T,
    draft: T,
    nu_r: &Vector6<T>,
    model: CrossFlowDragModel<T>,
    env: &Environment<T>,
) -> Result<Vector6<T>> {
    let l = positive("L", length)?;
    let b = positive("B", beam)?;
    let t = positive("T", draft)?;
    check_finite("nu_r", nu_r.iter())?;
    let cd = match model {
        CrossFlowDragModel::Hoerner => hoerner(b, t)?,
        CrossFlowDragModel::Cylinder => {
            let u = (nu_r[1] * nu_r[1] + nu_r[2] * nu_r[2]).sqrt();
            super::cylinder_drag_2d(u * b / viscosity(env)?, l / b)?
        }
        CrossFlowDragModel::Constant(cd) => positive("C_d", cd)?,
    };
    cross_flow_drag_uniform::<T, CROSS_FLOW_STATIONS>(l, t * cd, nu_r, density(env)?)
}

/// The trapezoidal strip sum of [`cross_flow_drag_sections`] for a constant section
/// `c = T C_d^2D` (m) over `N` stations, evaluated in closed form (no loop over the stations).
///
/// With the stations `x_i = −L/2 + i h`, `h = L/(N − 1)`, the sway velocity at a station is
/// linear in the index, `f_i = v_r + x_i r = a + b i`; it changes sign at most once, at
/// `i* = −a/b`. On each side the sums of `f_i²` and `x_i f_i²` over `m` consecutive indices
/// about their centre `i_c` (`f_c = a + b i_c`, `x_c = −L/2 + h i_c`) are
///
/// ```text
/// Σ f² = m f_c² + b² S₂,     Σ x f² = x_c Σ f² + 2 h b f_c S₂,     S₂ = m (m² − 1)/12,
/// ```
///
/// and the trapezoidal rule halves the two end stations. Heave and pitch use `w_r − x_i q` the
/// same way. The result equals the station loop to rounding (tested); it costs a fixed ≈ 60
/// flops instead of ≈ 12 per station, and needs no `f64`.
#[inline(always)]
fn cross_flow_drag_uniform<T: Real, const N: usize>(
    l: T,
    section: T,
    nu_r: &Vector6<T>,
    rho: T,
) -> Result<Vector6<T>> {
    let half = cst::<T>(0.5);
    let h = l / cst::<T>((N - 1) as f64);
    let x0 = -half * l;
    let k = -half * rho * h * section;
    let (v, w, q, r) = (nu_r[1], nu_r[2], nu_r[4], nu_r[5]);
    let (y, yn) = signed_square_sums::<T, N>(v + x0 * r, r * h, x0, h);
    let (z, zm) = signed_square_sums::<T, N>(w - x0 * q, -q * h, x0, h);
    Ok(Vector6::new(
        T::zero(),
        k * y,
        k * z,
        T::zero(),
        -k * zm,
        k * yn,
    ))
}

/// `(Σ' |f_i| f_i, Σ' x_i |f_i| f_i)` over the `N` stations `i = 0 … N − 1` for `f_i = a + b i`
/// and `x_i = x₀ + h i`, with the trapezoidal weights (the two end stations halved).
#[inline]
fn signed_square_sums<T: Real, const N: usize>(a: T, b: T, x0: T, h: T) -> (T, T) {
    let zero = T::zero();
    let n = cst::<T>(N as f64);
    // The number of leading stations on the first side of the sign change.
    let half = cst::<T>(0.5);
    // `j = ⌈−a/b⌉` clamped to `[0, N]`, the number of indices `i < −a/b`, by a binary search
    // over the bits of the largest index below `−a/b` (`ceil` is not defined for dual numbers,
    // and no integer conversion is needed).
    let mut j = zero;
    if b != zero {
        let z = -a / b;
        if z > zero {
            let (mut bit, mut bits) = (T::one(), 0);
            while (2usize << bits) <= N {
                bit += bit;
                bits += 1;
            }
            let mut k = zero;
            for _ in 0..=bits {
                if k + bit < z {
                    k += bit;
                }
                bit *= half;
            }
            j = (k + T::one()).min(n);
        }
    }
    let (s1, m1) = run_sums(a, b, zero, j, x0, h);
    let (s2, m2) = run_sums(a, b, j, n - j, x0, h);
    let end = a + b * (n - T::one());
    let (g0, ge) = (a.abs() * a, end.abs() * end);
    let x_end = x0 + h * (n - T::one());
    (
        s1 + s2 - half * (g0 + ge),
        m1 + m2 - half * (x0 * g0 + x_end * ge),
    )
}

/// `(Σ |f| f, Σ x |f| f)` over the `m` indices `p … p + m − 1` on which `f = a + b i` keeps one
/// sign (zero for `m = 0`).
#[inline]
fn run_sums<T: Real>(a: T, b: T, p: T, m: T, x0: T, h: T) -> (T, T) {
    let half = cst::<T>(0.5);
    let centre = p + half * (m - T::one());
    let fc = a + b * centre;
    let s2 = m * (m * m - T::one()) * cst::<T>(1.0 / 12.0);
    let sum = m * fc * fc + b * b * s2;
    let moment = (x0 + h * centre) * sum + cst::<T>(2.0) * h * b * fc * s2;
    if fc < T::zero() {
        (-sum, -moment)
    } else {
        (sum, moment)
    }
}

/// Strip-theory cross-flow drag `τ = [0, Y, Z, 0, M, N]` (N, N·m) with a section
/// `c_i = T(x_i) C_d^2D(x_i)` (m) given at `N ≥ 2` equally spaced stations
/// `x_i = −L/2 + i L/(N − 1)` (stern to bow), integrated with the trapezoidal rule (weights
/// `L/(N − 1)`, halved at the ends). Equations in the module documentation; `ρ` from `env`.
///
/// # Errors
/// [`Error::Shape`] for `N < 2`; [`Error::OutOfRange`] for `L ≤ 0`, `ρ ≤ 0` or a negative
/// section; [`Error::NonFinite`] for non-finite input.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::cross_flow_drag_sections, Environment};
/// use nalgebra::Vector6;
/// // A bow-heavy section distribution turns a pure sway velocity into a yaw moment.
/// let sections = [0.2, 0.3, 0.4, 0.5, 0.6];
/// let nu_r = Vector6::new(0.0, 0.5, 0.0, 0.0, 0.0, 0.0);
/// let tau = cross_flow_drag_sections(4.0, &sections, &nu_r, &Environment::default()).unwrap();
/// assert!(tau[1] < 0.0 && tau[5] < 0.0);
/// ```
pub fn cross_flow_drag_sections<T: Real, const N: usize>(
    length: T,
    sections: &[T; N],
    nu_r: &Vector6<T>,
    env: &Environment<T>,
) -> Result<Vector6<T>> {
    if N < 2 {
        return Err(Error::Shape {
            name: "sections",
            expected: 2,
            got: N,
        });
    }
    let l = positive("L", length)?;
    let rho = density(env)?;
    check_finite("nu_r", nu_r.iter())?;
    check_finite("sections", sections.iter())?;
    if let Some(c) = sections.iter().find(|c| **c < T::zero()) {
        return Err(Error::OutOfRange {
            name: "sections",
            value: crate::real::to_f64(*c),
            expected: ">= 0",
        });
    }
    let half = cst::<T>(0.5);
    let dx = l / nalgebra::convert::<f64, T>((N - 1) as f64);
    let (v, w, q, r) = (nu_r[1], nu_r[2], nu_r[4], nu_r[5]);
    let (mut y, mut z, mut m, mut n) = (T::zero(), T::zero(), T::zero(), T::zero());
    // −½ ρ Δx, halved again at the two end stations (trapezoidal weights).
    let k_inner = -half * rho * dx;
    let mut x = -half * l;
    for (i, c) in sections.iter().enumerate() {
        let k = if i == 0 || i == N - 1 {
            half * k_inner
        } else {
            k_inner
        } * *c;
        let vx = v + x * r;
        let wx = w - x * q;
        let dy = k * vx.abs() * vx;
        let dz = k * wx.abs() * wx;
        y += dy;
        n += x * dy;
        z += dz;
        m -= x * dz;
        x += dx;
    }
    Ok(Vector6::new(T::zero(), y, z, T::zero(), m, n))
}

/// Second-order modulus coefficients fitted to the cross-flow integrals (seed notes §6.4.3,
/// "3-D theory"; Fedyaevsky and Sobolev 1963), SNAME names and signs:
///
/// ```text
/// Y ≈ Y_|v|v |v_r|v_r + Y_|v|r |v_r| r + Y_v|r| v_r |r| + Y_|r|r |r| r
/// N ≈ N_|v|v |v_r|v_r + N_|v|r |v_r| r + N_v|r| v_r |r| + N_|r|r |r| r
/// ```
///
/// Units: `Y_|v|v` kg/m, `Y_|v|r`, `Y_v|r|` kg, `Y_|r|r` kg·m; `N_|v|v` kg,
/// `N_|v|r`, `N_v|r|` kg·m, `N_|r|r` kg·m².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossFlowModulusCoefficients<T: Real = f64> {
    /// `Y_|v|v` (kg/m).
    pub y_vv: T,
    /// `Y_|v|r` (kg).
    pub y_vr: T,
    /// `Y_v|r|` (kg).
    pub y_v_r: T,
    /// `Y_|r|r` (kg·m).
    pub y_rr: T,
    /// `N_|v|v` (kg).
    pub n_vv: T,
    /// `N_|v|r` (kg·m).
    pub n_vr: T,
    /// `N_v|r|` (kg·m).
    pub n_v_r: T,
    /// `N_|r|r` (kg·m²).
    pub n_rr: T,
}

impl<T: Real> CrossFlowModulusCoefficients<T> {
    /// The fitted sway force and yaw moment `(Y, N)` (N, N·m) at `v_r` (m/s) and `r` (rad/s).
    pub fn force(&self, v_r: T, r: T) -> (T, T) {
        let (av, ar) = (v_r.abs(), r.abs());
        (
            self.y_vv * av * v_r + self.y_vr * av * r + self.y_v_r * v_r * ar + self.y_rr * ar * r,
            self.n_vv * av * v_r + self.n_vr * av * r + self.n_v_r * v_r * ar + self.n_rr * ar * r,
        )
    }
}

/// The number of directions on the half circle used by [`cross_flow_modulus_coefficients`].
pub const MODULUS_FIT_SAMPLES: usize = 36;

/// The second-order modulus coefficients ([`CrossFlowModulusCoefficients`]) of the cross-flow
/// integrals of a constant section `T C_d^2D` (m) over `x ∈ [−L/2, L/2]`, `ρ` from `env`.
///
/// The pure-sway and pure-yaw terms are exact: `Y_|v|v = −½ρ T C_d L`,
/// `N_|r|r = −½ρ T C_d L⁴/32`, and `Y_|r|r = N_|v|v = 0` (the section is fore–aft symmetric). The
/// cross terms `Y_|v|r`, `Y_v|r|`, `N_|v|r`, `N_v|r|` are a least-squares fit of the remainder.
/// Both the integrals and the basis functions are homogeneous of degree 2 and odd in `(v_r, r)`,
/// so the fit over the plane reduces to a fit over directions: the integrals are evaluated in
/// closed form (with `s = v + x r` and the antiderivatives `s²|s|/3`, `s³|s|/4`) at
/// [`MODULUS_FIT_SAMPLES`] directions `(v_r, rL/2) = (cos θ_k, sin θ_k)`,
/// `θ_k = (k + ½) π / K`, and the 2 × 2 normal equations are solved by Cholesky (no allocation).
/// By symmetry `Y_|v|r` and `N_v|r|` come out zero (to rounding).
///
/// # Errors
/// [`Error::OutOfRange`] unless `L`, the section and `ρ` are `> 0`.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::cross_flow_modulus_coefficients, Environment};
/// let c = cross_flow_modulus_coefficients(5.0, 0.4 * 0.6, &Environment::default()).unwrap();
/// approx::assert_relative_eq!(c.y_vv, -0.5 * 1025.0 * 0.24 * 5.0);   // exact in pure sway
/// assert!(c.y_v_r < 0.0 && c.n_rr < 0.0);      // dissipative signs
/// assert!(f64::abs(c.y_vr) < 1e-9 * f64::abs(c.y_vv)); // fore–aft symmetry
/// ```
pub fn cross_flow_modulus_coefficients<T: Real>(
    length: T,
    section: T,
    env: &Environment<T>,
) -> Result<CrossFlowModulusCoefficients<T>> {
    let l = positive("L", length)?;
    let c = positive("section", section)?;
    let rho = density(env)?;
    let half = cst::<T>(0.5);
    let k = -half * rho * c;
    let (y_vv, n_rr) = (k * l, k * l * l * l * l / cst::<T>(32.0));
    let f = |s: T| s * s * s.abs() / cst::<T>(3.0);
    let g = |s: T| s * s * s * s.abs() / cst::<T>(4.0);
    let mut ata = Matrix2::<T>::zeros();
    let (mut aty, mut atn) = (Vector2::<T>::zeros(), Vector2::<T>::zeros());
    for i in 0..MODULUS_FIT_SAMPLES {
        let theta = T::pi() * nalgebra::convert::<f64, T>(i as f64 + 0.5)
            / nalgebra::convert::<f64, T>(MODULUS_FIT_SAMPLES as f64);
        let v = theta.cos();
        let r = theta.sin() / (half * l);
        let (s1, s2) = (v - half * l * r, v + half * l * r);
        let i0 = (f(s2) - f(s1)) / r;
        let i1 = (g(s2) - g(s1) - v * (f(s2) - f(s1))) / (r * r);
        let y = k * i0 - y_vv * v.abs() * v;
        let n = k * i1 - n_rr * r.abs() * r;
        let a = Vector2::new(v.abs() * r, v * r.abs());
        ata += a * a.transpose();
        aty += a * y;
        atn += a * n;
    }
    let chol = ata.cholesky().ok_or(Error::Infeasible {
        name: "cross_flow_modulus_coefficients",
        reason: "the normal equations of the fit are singular",
    })?;
    let (yc, nc) = (chol.solve(&aty), chol.solve(&atn));
    Ok(CrossFlowModulusCoefficients {
        y_vv,
        y_vr: yc[0],
        y_v_r: yc[1],
        y_rr: T::zero(),
        n_vv: T::zero(),
        n_vr: nc[0],
        n_v_r: nc[1],
        n_rr,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn env() -> Environment<f64> {
        Environment::default()
    }

    #[test]
    fn cylinder_in_pure_sway_is_half_rho_cd_d_l() {
        let (l, d) = (1.6, 0.19);
        let v = -0.4;
        let nu = Vector6::new(1.5, v, 0.0, 0.0, 0.0, 0.0);
        let tau = cross_flow_drag(l, d, d, &nu, CrossFlowDragModel::Cylinder, &env()).unwrap();
        let re = 0.4 * d / env().kinematic_viscosity;
        let cd = cylinder_drag_2d_ref(re, l / d);
        assert_relative_eq!(
            tau[1],
            -0.5 * 1025.0 * cd * d * l * v.abs() * v,
            epsilon = 1e-10
        );
        assert!(tau[1] > 0.0); // opposes v < 0
        assert!(tau[5].abs() < 1e-12);
    }

    fn cylinder_drag_2d_ref(re: f64, ld: f64) -> f64 {
        super::super::cylinder_drag_2d(re, ld).unwrap()
    }

    #[test]
    fn heave_pitch_mirror_sway_yaw_and_dissipate() {
        let nu = Vector6::new(0.0, 0.3, 0.3, 0.0, -0.1, 0.1);
        let tau = cross_flow_drag(5.0, 2.0, 0.4, &nu, CrossFlowDragModel::Hoerner, &env()).unwrap();
        // w − x q with q = −r equals v + x r, so Z = Y and M = −N.
        assert_relative_eq!(tau[2], tau[1], epsilon = 1e-12);
        assert_relative_eq!(tau[4], -tau[5], epsilon = 1e-12);
        assert!(tau.dot(&nu) < 0.0);
    }

    #[test]
    fn closed_form_equals_the_station_loop() {
        // The closed form of the uniform section against the loop of `cross_flow_drag_sections`,
        // at random velocities, with the sign change inside, at a station, outside, and without
        // rotation.
        let e = env();
        let (l, c) = (1.6, 0.19 * 1.1);
        let mut rng = crate::model::testing::Rng::new(0x2545_f491);
        let mut rnd = move || rng.uniform(-1.0, 1.0);
        let h = l / 20.0;
        let mut cases = vec![
            [0.3, -0.2, 0.0, 0.0],
            [0.0, 0.0, 0.5, 0.5],
            [0.0, 0.0, 0.0, 0.0],
            [0.1, 0.0, 0.0, 0.0],
            // f = 0 exactly at station 4 (sway) and 15 (heave).
            [-(-0.8 + 4.0 * h) * 0.25, (-0.8 + 15.0 * h) * 0.5, 0.5, 0.25],
            [1e-300, 0.0, 1e-310, 0.0],
        ];
        for _ in 0..500 {
            cases.push([rnd(), rnd(), rnd() * 2.0, rnd() * 2.0]);
        }
        for [v, w, q, r] in cases {
            let nu = Vector6::new(1.0, v, w, 0.2, q, r);
            let closed =
                cross_flow_drag_uniform::<f64, CROSS_FLOW_STATIONS>(l, c, &nu, 1025.0).unwrap();
            let looped = cross_flow_drag_sections(l, &[c; CROSS_FLOW_STATIONS], &nu, &e).unwrap();
            let scale =
                0.5 * 1025.0 * c * l * (v * v + w * w + (q * l) * (q * l) + (r * l) * (r * l));
            for i in 0..6 {
                assert!(
                    (closed[i] - looped[i]).abs() <= 1e-13 * scale * l.max(1.0) + 1e-300,
                    "{i}: {} vs {} at {v} {w} {q} {r}",
                    closed[i],
                    looped[i]
                );
            }
        }
        // Exact derivatives (dual numbers) agree with those of the loop.
        use num_dual::Dual64;
        let nu = Vector6::new(1.0, 0.1, -0.05, 0.0, 0.3, -0.4).map(Dual64::from);
        for k in [1, 2, 4, 5] {
            let mut nd = nu;
            nd[k] = nd[k].derivative();
            let ed = Environment::<Dual64>::default();
            let closed = cross_flow_drag_uniform::<Dual64, CROSS_FLOW_STATIONS>(
                Dual64::from(l),
                Dual64::from(c),
                &nd,
                Dual64::from(1025.0),
            )
            .unwrap();
            let looped = cross_flow_drag_sections(
                Dual64::from(l),
                &[Dual64::from(c); CROSS_FLOW_STATIONS],
                &nd,
                &ed,
            )
            .unwrap();
            for i in 0..6 {
                assert_relative_eq!(
                    closed[i].eps,
                    looped[i].eps,
                    epsilon = 1e-9,
                    max_relative = 1e-12
                );
                assert_relative_eq!(
                    closed[i].re,
                    looped[i].re,
                    epsilon = 1e-9,
                    max_relative = 1e-12
                );
            }
        }
    }

    #[test]
    fn trapezoid_converges_to_exact_integral() {
        // Exact integral of |v + x r|(v + x r) for v > r L/2 (no sign change): ∫(v + xr)² dx.
        let (l, v, r) = (4.0, 1.0, 0.2);
        let nu = Vector6::new(0.0, v, 0.0, 0.0, 0.0, r);
        let tau = cross_flow_drag_sections(l, &[1.0; 401], &nu, &env()).unwrap();
        let exact = -0.5 * 1025.0 * (v * v * l + r * r * l * l * l / 12.0);
        assert_relative_eq!(tau[1], exact, max_relative = 1e-4);
        let exact_n = -0.5 * 1025.0 * (2.0 * v * r * l * l * l / 12.0);
        assert_relative_eq!(tau[5], exact_n, max_relative = 1e-4);
        assert!(cross_flow_drag_sections(l, &[1.0; 1], &nu, &env()).is_err());
        assert!(cross_flow_drag_sections(l, &[1.0, -1.0], &nu, &env()).is_err());
    }

    #[test]
    fn modulus_fit_matches_strip_theory_and_symmetry() {
        let (l, c) = (5.0, 0.4 * 0.6);
        let k = cross_flow_modulus_coefficients(l, c, &env()).unwrap();
        let scale = k.y_vv.abs();
        assert!(k.y_vr.abs() < 1e-9 * scale && k.y_rr.abs() < 1e-9 * scale * l);
        assert!(k.n_vv.abs() < 1e-9 * scale * l && k.n_v_r.abs() < 1e-9 * scale * l * l);
        // Against 2001-station strip theory: the modulus model is within 15 % of
        // |Y_|v|v| (v² + (rL/2)²) (and L times that for N).
        for &(v, r) in &[(1.0, 0.0), (0.5, 0.2), (-0.3, 0.4), (0.0, -0.4), (0.2, 0.1)] {
            let nu = Vector6::new(0.0, v, 0.0, 0.0, 0.0, r);
            let tau = cross_flow_drag_sections(l, &[c; 2001], &nu, &env()).unwrap();
            let (y, n) = k.force(v, r);
            let mag = scale * (v * v + (0.5 * r * l) * (0.5 * r * l));
            assert!(
                (y - tau[1]).abs() < 0.15 * mag,
                "Y({v}, {r}): {y} vs {}",
                tau[1]
            );
            assert!(
                (n - tau[5]).abs() < 0.15 * mag * l,
                "N({v}, {r}): {n} vs {}",
                tau[5]
            );
        }
        let k32 = cross_flow_modulus_coefficients(5.0f32, 0.24, &Environment::default()).unwrap();
        assert_relative_eq!(k32.y_vv as f64, k.y_vv, max_relative = 1e-4);
    }
}
