//! The Torsethaugen two-peaked spectrum's parameters (wind sea + swell).
//!
//! Torsethaugen, K. (1996), *Model for a doubly peaked wave spectrum*, SINTEF report STF22 A96204
//! (for Norsk Hydro); Torsethaugen, K. and Haver, S. (2004), "Simplified double peak spectral
//! model for ocean waves", ISOPE 2004. MSS `LIBRARY/environment/torsetSpectrum.m` (commit
//! 736a3d1, the Norsk Hydro code of G. Kleiven) computes the same quantities; the formulas below
//! were checked against its output (`tests/reference/mss_waves.json`).
//!
//! With `T_p = 2π/ω₀` and `T_f = 6.6 H_s^(1/3)` (the peak period of a fully developed sea):
//!
//! * **Wind sea dominates** (`T_p < T_f`): `T_l = 2 √H_s`, `ε_l = (T_f − T_p)/(T_f − T_l)`,
//!   `R_pw = 0.3 e^(−(ε_l/0.5)²) + 0.7`, `H_w = R_pw H_s`, `H_s,swell = √(1 − R_pw²) H_s`;
//!   `T_pw = T_p`, `T_ps = T_f + 2`; `γ_w = 35 (1 + 3.5 e^(−H_s)) (2π H_w/(g T_p²))^0.857`,
//!   `γ_s = 1`; `N_w = N_s = 0.5 √H_s + 3.2`, `M_w = M_s = 4`.
//! * **Swell dominates** (`T_p ≥ T_f`): `ε_u = (T_p − T_f)/(25 − T_f)`,
//!   `R_ps = 0.4 e^(−(ε_u/0.3)²) + 0.6`, `H_swell = R_ps H_s`, `H_w = √(1 − R_ps²) H_s`;
//!   `T_ps = T_p`, `N = 0.5 √H_s + 3.2`, `M_s = 4`, `M_w = 4 (1 − 0.7 e^(−H_s/3))`,
//!   `T_pw = (G₀w H_w² / (16 s₄ 0.4^N))^(1/(N−1))` with `s₄ = 0.08 (1 − e^(−H_s/3))`;
//!   `γ_w = 1`, `γ_s = 35 (1 + 3.5 e^(−H_s)) (2π H_s/(g T_f²))^0.857 (1 + 6 ε_u)`.
//!
//! Each part is a [`Peak`] in `f_n = f T_p,j = ω/ω_p,j` with
//! `K_j = G₀ A_γ T_p,j H_j² / (16 · 2π)` (the `1/2π` turns `S(f)` into `S(ω)`), the
//! normalisation `G₀ = [(1/M) (N/M)^(−(N−1)/M) Γ((N−1)/M)]^(−1)` (so that the `γ = 1` shape
//! integrates to `H_j²/16`), and Torsethaugen's approximate peak-enhancement normalisation
//! `A_γ = (1 + f₁ (ln γ)^f₂)/γ` with `f₁ = 4.1 (N − 2 M^0.28 + 5.3)^(0.96 − 1.45 M^0.1)`,
//! `f₂ = (2.2 M^(−3.3) + 0.57) N^(0.53 − 0.58 M^0.37) + 0.94 − 1.04 M^(−1.9)`.
//! `A_γ` is an approximation: `m₀` comes back as `H_s²/16` to within 5 % for `H_s` 0.5–14 m and
//! `T_p` 3–20 s (4.6 % at worst, unit tests).

use crate::error::{Error, Result};
use crate::real::{Real, cst};

use super::peak::Peak;
use super::special::gamma;

/// The two peaks (wind sea, swell; `None` for a part of zero height) of the Torsethaugen spectrum for `H_s` (m), `ω₀` (rad/s) and
/// gravity `g` (m/s², MSS: 9.81).
pub(crate) fn torsethaugen_peaks<T: Real>(hs: T, omega0: T, g: T) -> Result<[Option<Peak<T>>; 2]> {
    let c = |x: f64| cst::<T>(x);
    let two_pi = T::two_pi();
    let tp = two_pi / omega0;
    let tf = c(6.6) * hs.powf(c(1.0 / 3.0));
    let n_both = c(0.5) * hs.sqrt() + c(3.2);
    let steep_gamma = |h: T, t: T| {
        c(35.0) * (T::one() + c(3.5) * (-hs).exp()) * (two_pi / g * h / (t * t)).powf(c(0.857))
    };
    let (hw, hsw, tpw, tps, gw, gs, mw) = if tp < tf {
        // Wind sea dominates.
        let tl = c(2.0) * hs.sqrt();
        let eps = (tf - tp) / (tf - tl);
        let rpw = c(0.3) * (-(eps / c(0.5)).powi(2)).exp() + c(0.7);
        let hw = rpw * hs;
        let hsw = (T::one() - rpw * rpw).sqrt() * hs;
        (
            hw,
            hsw,
            tp,
            tf + c(2.0),
            steep_gamma(hw, tp),
            T::one(),
            c(4.0),
        )
    } else {
        // Swell dominates.
        let eps = (tp - tf) / (c(25.0) - tf);
        let rps = c(0.4) * (-(eps / c(0.3)).powi(2)).exp() + c(0.6);
        let hsw = rps * hs;
        let hw = (T::one() - rps * rps).sqrt() * hs;
        let mw = c(4.0) * (T::one() - c(0.7) * (-hs / c(3.0)).exp());
        let s4 = c(0.08) * (T::one() - (-hs / c(3.0)).exp());
        let tpw = (g0(n_both, mw) * hw * hw / (c(16.0) * s4 * c(0.4).powf(n_both)))
            .powf(T::one() / (n_both - T::one()));
        let gs = steep_gamma(hs, tf) * (T::one() + c(6.0) * eps);
        (hw, hsw, tpw, tp, T::one(), gs, mw)
    };
    let peak = |h: T, t: T, m: T, gam: T| Peak {
        scale: g0(n_both, m) * a_gamma(n_both, m, gam) * t * h * h / (c(16.0) * two_pi),
        omega_p: two_pi / t,
        n: n_both,
        m,
        gamma: gam,
    };
    // A part of height 0 (at `T_p = T_f` exactly) is dropped: its peak period may be 0.
    let part = |h: T, t: T, m: T, gam: T| -> Result<Option<Peak<T>>> {
        if h > T::zero() {
            let p = peak(h, t, m, gam);
            p.validate("Hs, w0")?;
            Ok(Some(p))
        } else if h == T::zero() {
            Ok(None)
        } else {
            Err(Error::NonFinite { name: "Hs, w0" })
        }
    };
    Ok([part(hw, tpw, mw, gw)?, part(hsw, tps, c(4.0), gs)?])
}

/// `G₀ = [(1/M) (N/M)^(−(N−1)/M) Γ((N−1)/M)]^(−1)`.
fn g0<T: Real>(n: T, m: T) -> T {
    let a = (n - T::one()) / m;
    m * (n / m).powf(a) / gamma(a)
}

/// `A_γ = (1 + f₁ (ln γ)^f₂)/γ`.
fn a_gamma<T: Real>(n: T, m: T, gam: T) -> T {
    let c = |x: f64| cst::<T>(x);
    let f1 =
        c(4.1) * (n - (c(2.0) * m.powf(c(0.28)) - c(5.3))).powf(c(0.96) - c(1.45) * m.powf(c(0.1)));
    let f2 = (c(2.2) / m.powf(c(3.3)) + c(0.57)) * n.powf(c(0.53) - c(0.58) * m.powf(c(0.37)))
        + c(0.94)
        - c(1.04) / m.powf(c(1.9));
    let lg = gam.ln();
    let term = if lg == T::zero() {
        T::zero()
    } else {
        f1 * lg.powf(f2)
    };
    (T::one() + term) / gam
}
