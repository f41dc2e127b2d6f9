//! Tests of the constant-current terms (the regressors, `ν_r`, `ν̇_c`).

use super::*;
use crate::kinematics::euler;
use approx::assert_relative_eq;
use nalgebra::SVector;
use proptest::prelude::*;

/// Restoring forces from first principles: g = −[Rᵀ(f_g + f_b); r_g × Rᵀf_g + r_b × Rᵀf_b].
fn restoring(
    r: &Matrix3<f64>,
    w: f64,
    b: f64,
    rg: &Vector3<f64>,
    rb: &Vector3<f64>,
) -> Vector6<f64> {
    let fg = r.transpose() * Vector3::new(0.0, 0.0, w);
    let fb = r.transpose() * Vector3::new(0.0, 0.0, -b);
    let f = -(fg + fb);
    let m = -(rg.cross(&fg) + rb.cross(&fb));
    Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
}

fn angles() -> impl Strategy<Value = Vector3<f64>> {
    (-3.0..3.0f64, -1.5..1.5f64, -3.0..3.0f64).prop_map(|(a, b, c)| Vector3::new(a, b, c))
}

proptest! {
    #[test]
    fn current_acceleration_is_the_rate_of_the_body_current(t in angles(), w in prop::array::uniform3(-0.5..0.5f64)) {
        // Rotate with constant body rate ω and difference Rᵀ v_c.
        let vc = Vector3::new(0.4, -0.3, 0.05);
        let omega = Vector3::from(w);
        let nu = Vector6::new(1.0, 0.0, 0.0, omega.x, omega.y, omega.z);
        let r0 = euler::rotation(&t);
        let h = 1e-6;
        let rot = |s: f64| r0 * nalgebra::Rotation3::from_scaled_axis(omega * s).matrix();
        let fd = (current_velocity(&rot(h), &vc) - current_velocity(&rot(-h), &vc)) / (2.0 * h);
        assert_relative_eq!(current_acceleration(&nu, &r0, &vc), fd, epsilon = 1e-8);
    }

    #[test]
    fn persistent_regressors_reproduce_restoring_plus_current(t in angles(), c in prop::array::uniform6(-10.0..10.0f64)) {
        let r = euler::rotation(&t);
        let (w, b) = (300.0, 310.0);
        let (rg, rb) = (Vector3::new(0.01, -0.02, 0.05), Vector3::new(0.0, 0.01, -0.01));
        let g = restoring(&r, w, b, &rg, &rb);
        // The restoring regressor part checks the sign of the first column.
        let m = rg * w - rb * b;
        let tau_c_body = Vector6::from(c);
        let mut theta = SVector::<f64, 10>::zeros();
        theta[0] = w - b;
        theta.fixed_rows_mut::<3>(1).copy_from(&m);
        theta.fixed_rows_mut::<6>(4).copy_from(&tau_c_body);
        assert_relative_eq!(persistent_regressor_body(&r) * theta, g + tau_c_body, epsilon = 1e-9);
        // Current constant in {n}.
        let (fc, mc) = (Vector3::new(c[0], c[1], c[2]), Vector3::new(c[3], c[4], c[5]));
        let tau_c = disturbance_regressor(&r) * Vector6::new(fc.x, fc.y, fc.z, mc.x, mc.y, mc.z);
        let mut th = SVector::<f64, 9>::zeros();
        th.fixed_rows_mut::<3>(0).copy_from(&m);
        th.fixed_rows_mut::<3>(3).copy_from(&(fc - Vector3::z() * (w - b)));
        th.fixed_rows_mut::<3>(6).copy_from(&mc);
        assert_relative_eq!(persistent_regressor_ned(&r) * th, g + tau_c, epsilon = 1e-9);
    }
}

#[test]
fn relative_velocity_removes_the_current_in_body_axes() {
    // Heading east (ψ = 90°) in a current flowing north: the current is on the port side.
    let r = euler::rotation(&Vector3::new(0.0, 0.0, core::f64::consts::FRAC_PI_2));
    let nu = Vector6::new(2.0, 0.0, 0.0, 0.0, 0.0, 0.1);
    let nu_r = relative_velocity(&nu, &r, &Vector3::new(1.0, 0.0, 0.0));
    assert_relative_eq!(
        nu_r,
        Vector6::new(2.0, 1.0, 0.0, 0.0, 0.0, 0.1),
        epsilon = 1e-12
    );
}

/// The Gauss–Markov processes against their closed forms.
mod gauss_markov {
    use crate::Current;
    use crate::current::{Discretisation, GaussMarkov, GaussMarkovCurrent, Limiter};
    use crate::error::Error;
    use crate::random::Rng;

    const INF: f64 = f64::INFINITY;

    /// A long stationary run: the sample mean, variance and autocorrelations against
    /// `x̄`, `σ²/(2μ)` and `e^{−μτ}`, each within five standard errors of its estimator for an
    /// AR(1) sequence `x_{k+1} = a x_k + s n_k` with `a = e^{−μh}`:
    /// mean `σ_x √((1 + a)/((1 − a) N))`, variance `σ_x² √(2 (1 + a²)/((1 − a²) N))`, lag-k
    /// autocorrelation (Bartlett) `√(((1 + a²)(1 − a^{2k})/(1 − a²) − 2k a^{2k})/N)`.
    #[test]
    fn stationary_variance_and_correlation_time_of_a_long_run() {
        let (mu, sigma, mean, h) = (0.1, 0.05, 0.5, 1.0);
        let p = GaussMarkov::new(mu, sigma, mean, -INF, INF).unwrap();
        let var = sigma * sigma / (2.0 * mu); // closed form, 0.0125 m²/s²
        assert!((p.stationary_variance() - var).abs() < 1e-16);
        assert_eq!(p.correlation_time(), 10.0);
        let mut rng = Rng::new(2026);
        let n = 1_000_000;
        let burn = 500; // 50 correlation times
        let mut x = mean;
        let mut xs = Vec::with_capacity(n);
        for k in 0..n + burn {
            x = p.step(x, h, rng.standard_normal()).unwrap();
            if k >= burn {
                xs.push(x);
            }
        }
        let nf = n as f64;
        let m = xs.iter().sum::<f64>() / nf;
        let v = xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / nf;
        let a = (-mu * h).exp();
        let se_mean = (var * (1.0 + a) / ((1.0 - a) * nf)).sqrt();
        assert!((m - mean).abs() < 5.0 * se_mean, "mean {m}, se {se_mean}");
        let se_var = var * (2.0 * (1.0 + a * a) / ((1.0 - a * a) * nf)).sqrt();
        assert!(
            (v - var).abs() < 5.0 * se_var,
            "var {v} vs {var}, se {se_var}"
        );
        for lag in [1usize, 5, 10, 20] {
            let c = xs
                .iter()
                .zip(&xs[lag..])
                .map(|(x, y)| (x - m) * (y - m))
                .sum::<f64>()
                / nf;
            let r = c / v;
            let tau = lag as f64 * h;
            let expected = (-mu * tau).exp(); // e^{−τ/T}, T = 1/μ
            assert!((p.autocovariance(tau) / var - expected).abs() < 1e-15);
            let a2k = a.powi(2 * lag as i32);
            let se = (((1.0 + a * a) * (1.0 - a2k) / (1.0 - a * a) - 2.0 * lag as f64 * a2k) / nf)
                .sqrt();
            assert!(
                (r - expected).abs() < 5.0 * se,
                "lag {lag}: r = {r}, e^(-mu tau) = {expected}, se = {se}"
            );
        }
        // The correlation time from the lag-1 autocorrelation, T̂ = −h / ln r₁, within 5σ
        // (delta method: σ(μ̂) = √((1 − a²)/N) / (a h)).
        let c1 = xs
            .iter()
            .zip(&xs[1..])
            .map(|(x, y)| (x - m) * (y - m))
            .sum::<f64>()
            / nf;
        let mu_hat = -(c1 / v).ln() / h;
        let se_mu = ((1.0 - a * a) / nf).sqrt() / (a * h);
        assert!((mu_hat - mu).abs() < 5.0 * se_mu, "mu_hat {mu_hat}");
        println!(
            "GM run: var {v:.6} (closed form {var}), T = {:.3} s (1/mu = 10 s)",
            1.0 / mu_hat
        );
    }

    /// One exact step from a fixed state: mean `x̄ + e^{−μh}(x₀ − x̄)`, variance
    /// `σ² (1 − e^{−2μh})/(2μ)` (written out here, not through `coefficients`), within 5σ over
    /// 400 000 independent draws.
    #[test]
    fn exact_step_has_the_transition_mean_and_variance() {
        let (mu, sigma, mean, h, x0) = (0.2, 0.3, 0.5, 0.5, 0.9);
        let p = GaussMarkov::new(mu, sigma, mean, -INF, INF).unwrap();
        let m_exp = mean + (-mu * h).exp() * (x0 - mean);
        let v_exp = sigma * sigma * (1.0 - (-2.0 * mu * h).exp()) / (2.0 * mu);
        let mut rng = Rng::new(5);
        let n = 400_000;
        let (mut s, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let x = p.step(x0, h, rng.standard_normal()).unwrap();
            s += x;
            s2 += x * x;
        }
        let nf = n as f64;
        let m = s / nf;
        let v = s2 / nf - m * m;
        assert!(
            (m - m_exp).abs() < 5.0 * (v_exp / nf).sqrt(),
            "{m} vs {m_exp}"
        );
        assert!(
            (v - v_exp).abs() < 5.0 * v_exp * (2.0 / nf).sqrt(),
            "{v} vs {v_exp}"
        );
        // The coefficients themselves, against the same closed form to rounding.
        let (a, sd) = p.coefficients(h).unwrap();
        assert!((a - (-mu * h).exp()).abs() < 1e-16);
        assert!((sd * sd - v_exp).abs() < 1e-16);
    }

    #[test]
    fn small_mu_h_and_the_random_walk_limit() {
        // μh = 1e-12: s² = σ²h (1 − μh + …), which the naive 1 − e^{−2μh} would get to ~1e-4.
        let (sigma, h) = (0.2, 0.1);
        let p = GaussMarkov::new(1e-11, sigma, 0.0, -INF, INF).unwrap();
        let (a, s) = p.coefficients(h).unwrap();
        assert!((s * s / (sigma * sigma * h) - (1.0 - 1e-12)).abs() < 1e-15);
        assert!((a - (1.0 - 1e-12)).abs() < 1e-16);
        // μ = 0: a pure random walk, Var x(t) = σ² t, identical in both discretisations.
        let w = GaussMarkov::new(0.0, sigma, 0.0, -INF, INF).unwrap();
        assert_eq!(w.coefficients(h).unwrap(), (1.0, sigma * h.sqrt()));
        let e = w.with_discretisation(Discretisation::Euler);
        assert_eq!(e.coefficients(h).unwrap(), (1.0, sigma * h.sqrt()));
        assert_eq!(w.stationary_variance(), INF);
        assert_eq!(w.correlation_time(), INF);
        // The variance after 50 steps over 100 000 paths: σ² · 5 s.
        let mut rng = Rng::new(9);
        let (n, steps) = (100_000, 50);
        let mut s2 = 0.0;
        for _ in 0..n {
            let mut x = 0.0;
            for _ in 0..steps {
                x = w.step(x, h, rng.standard_normal()).unwrap();
            }
            s2 += x * x;
        }
        let var = sigma * sigma * steps as f64 * h;
        let v = s2 / n as f64;
        assert!(
            (v - var).abs() < 5.0 * var * (2.0 / n as f64).sqrt(),
            "{v} vs {var}"
        );
    }

    /// Euler–Maruyama and the exact update driven by the same normals: the path difference
    /// at t = 20 s falls linearly with h (strong order 1 for additive noise).
    #[test]
    fn euler_converges_to_the_exact_update() {
        let p = GaussMarkov::new(0.3, 0.2, 0.4, -INF, INF).unwrap();
        let e = p.with_discretisation(Discretisation::Euler);
        let run = |h: f64| {
            let steps = (20.0 / h).round() as usize;
            let mut rng = Rng::new(77);
            let (mut x, mut y) = (1.0, 1.0);
            let mut worst: f64 = 0.0;
            for _ in 0..steps {
                let n = rng.standard_normal();
                x = p.step(x, h, n).unwrap();
                y = e.step(y, h, n).unwrap();
                worst = worst.max((x - y).abs());
            }
            worst
        };
        let d = [run(0.1), run(0.01), run(0.001)];
        println!("Euler vs exact, max |difference|: {d:?}");
        assert!(d[0] > 0.0);
        assert!(d[1] < d[0] / 4.0 && d[2] < d[1] / 4.0, "{d:?}");
        assert!(d[2] < 1e-3, "{d:?}");
        // And the one-step coefficients agree to first order: a_E − a = O((μh)²).
        let h = 1e-4;
        let (a, s) = p.coefficients(h).unwrap();
        let (ae, se) = e.coefficients(h).unwrap();
        assert!((a - ae).abs() < (0.3 * h) * (0.3 * h));
        assert!((s - se).abs() < 0.2 * h.sqrt() * 0.3 * h);
    }

    #[test]
    fn fossen_limiter_and_clamp() {
        let p = GaussMarkov::<f64>::new(0.0, 1.0, 0.5, 0.0, 1.0).unwrap();
        // Fossen: a step that leaves [V_min, V_max] is reversed: 0.9 + 0.2 → 0.9 − 0.2.
        assert!((p.limit(0.9, 1.1) - 0.7).abs() < 1e-15);
        assert!((p.limit(0.1, -0.2) - 0.4).abs() < 1e-15);
        // A reversed step that leaves the other side is clamped (the addition to Fossen).
        assert_eq!(p.limit(0.5, 2.0), 0.0);
        assert_eq!(p.limit(0.5, -1.0), 1.0);
        assert_eq!(p.limit(0.5, 0.7), 0.7); // inside: untouched
        let c = p.with_limiter(Limiter::Clamp);
        assert_eq!(c.limit(0.9, 1.1), 1.0);
        assert_eq!(c.limit(0.1, -0.2), 0.0);
        // Long runs with a noise far larger than the interval stay inside, both limiters, both
        // discretisations, and reach both limits.
        for lim in [Limiter::Reverse, Limiter::Clamp] {
            for d in [Discretisation::Exact, Discretisation::Euler] {
                let q = GaussMarkov::new(0.05, 0.8, 0.5, 0.0, 1.0)
                    .unwrap()
                    .with_limiter(lim)
                    .with_discretisation(d);
                let mut rng = Rng::new(3);
                let (mut x, mut lo, mut hi) = (0.5, 1.0f64, 0.0f64);
                for _ in 0..100_000 {
                    x = q.step(x, 0.5, rng.standard_normal()).unwrap();
                    assert!((0.0..=1.0).contains(&x), "{x}");
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
                assert!(lo < 0.01 && hi > 0.99, "{lo} {hi}");
            }
        }
    }

    #[test]
    fn bad_parameters_are_errors() {
        let ok = GaussMarkov::new(0.1, 0.1, 0.0, -1.0, 1.0).unwrap();
        assert!(matches!(
            GaussMarkov::new(-0.1, 0.1, 0.0, -1.0, 1.0),
            Err(Error::OutOfRange { name: "mu", .. })
        ));
        assert!(matches!(
            GaussMarkov::new(0.1, f64::NAN, 0.0, -1.0, 1.0),
            Err(Error::NonFinite { name: "sigma" })
        ));
        assert!(matches!(
            GaussMarkov::new(0.1, 0.1, 0.0, 1.0, -1.0),
            Err(Error::OutOfRange { name: "max", .. })
        ));
        assert!(matches!(
            GaussMarkov::new(0.1, 0.1, 2.0, -1.0, 1.0),
            Err(Error::OutOfRange { name: "mean", .. })
        ));
        assert!(matches!(
            GaussMarkov::new(0.1, 0.1, 0.0, f64::NAN, 1.0),
            Err(Error::NonFinite { name: "min" })
        ));
        for h in [0.0, -1.0, f64::NAN, INF] {
            assert!(ok.step(0.0, h, 0.0).is_err());
        }
        assert!(matches!(
            ok.step(f64::NAN, 1.0, 0.0),
            Err(Error::NonFinite { name: "x" })
        ));
        let speed = GaussMarkov::new(0.1, 0.1, 0.5, 0.0, 1.0).unwrap();
        let k = GaussMarkov::constant(0.0).unwrap();
        let c = |s: f64| Current {
            speed: s,
            direction: 0.0,
            vertical: 0.0,
        };
        assert!(matches!(
            GaussMarkovCurrent::new(speed, k, k, c(1.5), 0),
            Err(Error::OutOfRange {
                name: "initial.speed",
                ..
            })
        ));
        assert!(matches!(
            GaussMarkovCurrent::new(ok, k, k, c(0.5), 0),
            Err(Error::OutOfRange {
                name: "speed.min",
                ..
            })
        ));
        let mut g = GaussMarkovCurrent::new(speed, k, k, c(0.5), 0).unwrap();
        let before = g.clone();
        assert!(g.step(-1.0).is_err());
        assert_eq!(g, before, "a failed step changes nothing");
        let (mut a, mut b, mut d) = ([0.0; 3], [0.0; 3], [0.0; 2]);
        assert!(matches!(
            g.record(0.1, &mut a, &mut b, &mut d),
            Err(Error::Shape {
                name: "vertical",
                ..
            })
        ));
    }

    #[test]
    fn seeded_current_is_reproducible_and_record_equals_steps() {
        let speed = GaussMarkov::new(0.01, 0.02, 0.5, 0.0, 1.0).unwrap();
        let dir = GaussMarkov::new(0.0, 0.01, 0.3, -INF, INF).unwrap();
        let vert = GaussMarkov::new(0.1, 0.001, 0.0, -0.05, 0.05).unwrap();
        let c0 = Current {
            speed: 0.5,
            direction: 0.3,
            vertical: 0.0,
        };
        let mut a = GaussMarkovCurrent::new(speed, dir, vert, c0, 11).unwrap();
        let mut b = a.clone();
        let (mut s, mut d, mut v) = ([0.0; 200], [0.0; 200], [0.0; 200]);
        a.record(0.2, &mut s, &mut d, &mut v).unwrap();
        assert_eq!((s[0], d[0], v[0]), (0.5, 0.3, 0.0));
        for k in 1..200 {
            let c = b.step(0.2).unwrap();
            assert_eq!((c.speed, c.direction, c.vertical), (s[k], d[k], v[k]));
        }
        assert!((a.time() - 199.0 * 0.2).abs() < 1e-10);
        // Exactly three normals per step, in the order speed, direction, vertical.
        let mut rng = Rng::new(11);
        let n: [f64; 3] = [
            rng.standard_normal(),
            rng.standard_normal(),
            rng.standard_normal(),
        ];
        assert_eq!(s[1], speed.step(0.5, 0.2, n[0]).unwrap());
        assert_eq!(d[1], dir.step(0.3, 0.2, n[1]).unwrap());
        assert_eq!(v[1], vert.step(0.0, 0.2, n[2]).unwrap());
        let mut other = GaussMarkovCurrent::new(speed, dir, vert, c0, 12).unwrap();
        assert_ne!(other.step(0.2).unwrap().speed, s[1]);
        // f32 runs too.
        let p32 = GaussMarkov::<f32>::new(0.1, 0.1, 0.0, -1.0, 1.0).unwrap();
        let x: f32 = p32.step(0.0, 0.1, 1.0).unwrap();
        assert!((f64::from(x) - 0.1 * ((1.0 - (-0.02f64).exp()) / 0.2).sqrt()).abs() < 1e-6);
    }
}

/// The depth profiles: closed forms and finite differences of the shear.
mod profiles {
    use crate::Current;
    use crate::current::{CurrentField, DepthScaled, PowerLaw, TabulatedProfile};
    use crate::error::Error;
    use approx::assert_relative_eq;
    use nalgebra::Vector3;

    fn at_depth(z: f64) -> Vector3<f64> {
        Vector3::new(3.0, -2.0, z)
    }

    #[test]
    fn power_law_closed_forms_and_slope() {
        let p = PowerLaw::tidal(80.0).unwrap();
        assert_eq!(p.exponent(), 1.0 / 7.0);
        for z in [0.0, 10.0, 40.0, 79.0] {
            assert_relative_eq!(
                p.factor(z),
                ((80.0 - z) / 80.0f64).powf(1.0 / 7.0),
                epsilon = 1e-15
            );
        }
        // (1/2)^(1/7) at mid-depth: 0.905723664263…
        assert!((p.factor(40.0) - 0.905_723_664_263_906_8).abs() < 1e-15);
        assert_eq!(
            (p.factor(-3.0), p.factor(80.0), p.factor(100.0)),
            (1.0, 0.0, 0.0)
        );
        // The slope against a central difference of the factor.
        for z in [1.0, 20.0, 60.0, 79.0] {
            let e = 1e-6;
            let fd = (p.factor(z + e) - p.factor(z - e)) / (2.0 * e);
            assert_relative_eq!(p.slope(z), fd, max_relative = 1e-6);
        }
        // The wind-generated law is DNV's linear profile (d₀ − z)/d₀ over d₀ = 50 m.
        let w = PowerLaw::wind_generated(50.0).unwrap();
        for z in [0.0, 10.0, 25.0, 49.0] {
            assert_relative_eq!(w.factor(z), (50.0 - z) / 50.0, epsilon = 1e-15);
            assert_relative_eq!(w.slope(z + 0.5), -1.0 / 50.0, epsilon = 1e-15);
        }
        assert_eq!(w.factor(60.0), 0.0);
        assert!(matches!(
            PowerLaw::new(0.0, 1.0),
            Err(Error::OutOfRange { name: "depth", .. })
        ));
        assert!(matches!(
            PowerLaw::new(10.0, f64::NAN),
            Err(Error::NonFinite { name: "exponent" })
        ));
    }

    #[test]
    fn depth_scaled_current_and_dnv_sum() {
        let tide = DepthScaled {
            surface: Current {
                speed: 1.2,
                direction: 0.4,
                vertical: 0.0,
            },
            law: PowerLaw::tidal(100.0).unwrap(),
        };
        let wind = DepthScaled {
            surface: Current {
                speed: 0.3,
                direction: 1.5,
                vertical: 0.0,
            },
            law: PowerLaw::wind_generated(50.0).unwrap(),
        };
        let total = (tide, wind);
        for z in [0.5, 20.0, 49.0, 70.0] {
            let s = total.at(0.0, &at_depth(z));
            let f = ((100.0 - z) / 100.0f64).powf(1.0 / 7.0);
            let g = ((50.0 - z) / 50.0f64).max(0.0);
            let expected = Vector3::new(1.2 * 0.4f64.cos(), 1.2 * 0.4f64.sin(), 0.0) * f
                + Vector3::new(0.3 * 1.5f64.cos(), 0.3 * 1.5f64.sin(), 0.0) * g;
            assert_relative_eq!(s.velocity, expected, epsilon = 1e-15);
            let e = 1e-6;
            let fd = (total.at(0.0, &at_depth(z + e)).velocity
                - total.at(0.0, &at_depth(z - e)).velocity)
                / (2.0 * e);
            assert_relative_eq!(s.shear, fd, epsilon = 1e-8);
            assert_eq!(s.rate, Vector3::zeros());
        }
    }

    #[test]
    fn tabulated_profile_rows_midpoints_wrap_and_shear() {
        let z = [0.0, 10.0, 30.0, 60.0];
        let v = [1.0, 0.8, 0.4, 0.1];
        let b = [
            350f64.to_radians(),
            10f64.to_radians(),
            40f64.to_radians(),
            40f64.to_radians(),
        ];
        let p = TabulatedProfile::new(&z, &v, &b).unwrap();
        for i in 0..4 {
            let s = p.at(0.0, &at_depth(z[i]));
            assert_relative_eq!(
                s.velocity,
                Vector3::new(v[i] * b[i].cos(), v[i] * b[i].sin(), 0.0),
                epsilon = 1e-15
            );
        }
        // Midway from 350° to 10° is North (the shorter arc), at the mean speed.
        let (sp, dir) = p.speed_direction(5.0);
        assert_relative_eq!(sp, 0.9, epsilon = 1e-15);
        assert!(crate::math::ssa(dir).abs() < 1e-15, "{dir}");
        // Shear against a central difference inside each segment.
        for zz in [2.0, 17.0, 45.0] {
            let e = 1e-6;
            let fd = (p.at(0.0, &at_depth(zz + e)).velocity
                - p.at(0.0, &at_depth(zz - e)).velocity)
                / (2.0 * e);
            assert_relative_eq!(p.at(0.0, &at_depth(zz)).shear, fd, epsilon = 1e-8);
        }
        // Outside the table the end rows hold, without shear.
        for (zz, i) in [(-5.0, 0), (60.0, 3), (500.0, 3)] {
            let s = p.at(0.0, &at_depth(zz));
            assert_relative_eq!(
                s.velocity,
                p.at(0.0, &at_depth(z[i])).velocity,
                epsilon = 1e-15
            );
            assert_eq!(s.shear, Vector3::zeros());
        }
        // One row: a constant current.
        let one = TabulatedProfile::new(&[5.0], &[0.5], &[0.0]).unwrap();
        assert_eq!(
            one.at(0.0, &at_depth(100.0)).velocity,
            Vector3::new(0.5, 0.0, 0.0)
        );
    }

    #[test]
    fn tabulated_profile_validation() {
        let ok = [0.0, 1.0];
        assert!(matches!(
            TabulatedProfile::new(&[1.0, 0.0], &ok, &ok),
            Err(Error::OutOfRange { name: "depth", .. })
        ));
        assert!(matches!(
            TabulatedProfile::new(&[1.0, 1.0], &ok, &ok),
            Err(Error::OutOfRange { name: "depth", .. })
        ));
        assert!(matches!(
            TabulatedProfile::new(&ok, &[0.1, -0.1], &ok),
            Err(Error::OutOfRange { name: "speed", .. })
        ));
        assert!(matches!(
            TabulatedProfile::new(&ok, &ok, &[0.0, f64::NAN]),
            Err(Error::NonFinite { name: "direction" })
        ));
        assert!(matches!(
            TabulatedProfile::new(&ok, &[0.1], &ok),
            Err(Error::Shape { name: "speed", .. })
        ));
        assert!(matches!(
            TabulatedProfile::<f64>::new(&[], &[], &[]),
            Err(Error::Shape { name: "depth", .. })
        ));
    }
}

/// The time-varying current in the relative-velocity path: ν̇_c against a finite difference of
/// ν_c(t) along a trajectory.
mod varying {
    use super::*;
    use crate::Current;
    use crate::current::{
        CurrentField, CurrentSegment, CurrentSeries, DepthScaled, GaussMarkov, GaussMarkovCurrent,
        PowerLaw, TabulatedProfile, current_acceleration_varying, current_in_body_field,
    };
    use nalgebra::Rotation3;

    /// A trajectory with vertical motion: `p(t) = p₀ + a t + b t²`, `R(t) = R₀ exp(S(ω) t)`,
    /// `ν(t) = [R(t)ᵀ ṗ(t); ω]` (so `ż = ṗ_z` exactly).
    struct Path {
        r0: Matrix3<f64>,
        omega: Vector3<f64>,
        p0: Vector3<f64>,
        a: Vector3<f64>,
        b: Vector3<f64>,
    }

    impl Path {
        fn r(&self, t: f64) -> Matrix3<f64> {
            self.r0 * Rotation3::from_scaled_axis(self.omega * t).matrix()
        }
        fn p(&self, t: f64) -> Vector3<f64> {
            self.p0 + self.a * t + self.b * (t * t)
        }
        fn nu(&self, t: f64) -> Vector6<f64> {
            let v = self.r(t).transpose() * (self.a + self.b * (2.0 * t));
            Vector6::new(v.x, v.y, v.z, self.omega.x, self.omega.y, self.omega.z)
        }
        /// ν̇_c by a central difference of ν_c(t) = [R(t)ᵀ v_cⁿ(t, p(t)); 0].
        fn fd<F: CurrentField<f64>>(&self, f: &F, t: f64) -> Vector6<f64> {
            let e = 1e-6;
            let nu_c = |s: f64| current_velocity(&self.r(s), &f.at(s, &self.p(s)).velocity);
            (nu_c(t + e) - nu_c(t - e)) / (2.0 * e)
        }
        fn check<F: CurrentField<f64>>(&self, f: &F, t: f64) {
            let (nu_c, nu_c_dot) = current_in_body_field(f, t, &self.p(t), &self.r(t), &self.nu(t));
            assert_relative_eq!(
                nu_c,
                current_velocity(&self.r(t), &f.at(t, &self.p(t)).velocity),
                epsilon = 1e-15
            );
            assert_relative_eq!(nu_c_dot, self.fd(f, t), epsilon = 2e-8);
        }
    }

    fn path(t: &Vector3<f64>, w: [f64; 3]) -> Path {
        Path {
            r0: euler::rotation(t),
            omega: Vector3::from(w),
            p0: Vector3::new(10.0, -5.0, 20.0),
            a: Vector3::new(1.5, 0.4, 0.6),     // diving at 0.6 m/s …
            b: Vector3::new(-0.02, 0.03, 0.05), // … and accelerating down
        }
    }

    proptest! {
        #[test]
        fn varying_rate_reduces_to_the_constant_one(t in prop::array::uniform3(-1.4..1.4f64), w in prop::array::uniform3(-0.5..0.5f64)) {
            let r = euler::rotation(&Vector3::from(t));
            let nu = Vector6::new(1.0, 0.2, -0.1, w[0], w[1], w[2]);
            let vc = Vector3::new(0.4, -0.3, 0.05);
            assert_relative_eq!(
                current_acceleration_varying(&nu, &r, &vc, &Vector3::zeros()),
                current_acceleration(&nu, &r, &vc),
                epsilon = 1e-15
            );
        }

        #[test]
        fn nu_c_dot_is_the_rate_along_a_diving_path(t in prop::array::uniform3(-1.4..1.4f64), w in prop::array::uniform3(-0.3..0.3f64)) {
            let pth = path(&Vector3::from(t), w);
            // A Gauss–Markov record at the surface, scaled by the 1/7 power law in 60 m of water,
            // plus a tabulated profile: time rate and depth shear together.
            let speed = GaussMarkov::new(0.05, 0.05, 0.6, 0.0, 1.5).unwrap();
            let dir = GaussMarkov::new(0.0, 0.05, 0.3, -10.0, 10.0).unwrap();
            let vert = GaussMarkov::new(0.1, 0.005, 0.0, -0.1, 0.1).unwrap();
            let c0 = Current { speed: 0.6, direction: 0.3, vertical: 0.0 };
            let mut g = GaussMarkovCurrent::new(speed, dir, vert, c0, 4).unwrap();
            let (mut s, mut d, mut v) = ([0.0; 40], [0.0; 40], [0.0; 40]);
            g.record(0.5, &mut s, &mut d, &mut v).unwrap();
            let times: [f64; 40] = core::array::from_fn(|k| 0.5 * k as f64);
            let series = CurrentSeries::new(&times, &s, &d, &v).unwrap();
            let surface = DepthScaled { surface: series, law: PowerLaw::tidal(60.0).unwrap() };
            let (z, sp, b) = ([0.0, 15.0, 25.0, 50.0], [0.3, 0.2, 0.25, 0.0], [1.0, 1.4, 2.0, 2.2]);
            let table = TabulatedProfile::new(&z, &sp, &b).unwrap();
            let field = (surface, table);
            // Away from the sample times (a kink there) and from the table's rows.
            for tt in [0.2, 3.3, 7.6, 12.1] {
                pth.check(&field, tt);
            }
            // The constant current alone: the old formula.
            pth.check(&c0, 1.0);
            let (_, a) = current_in_body_field(&c0, 1.0, &pth.p(1.0), &pth.r(1.0), &pth.nu(1.0));
            assert_relative_eq!(a, current_acceleration(&pth.nu(1.0), &pth.r(1.0), &c0.velocity_ned()), epsilon = 1e-15);
        }
    }

    #[test]
    fn segment_of_a_stepped_current_interpolates_its_samples() {
        let speed = GaussMarkov::new(0.05, 0.1, 0.6, 0.0, 1.5).unwrap();
        let dir = GaussMarkov::new(0.0, 0.1, 0.3, -10.0, 10.0).unwrap();
        let vert = GaussMarkov::constant(0.0).unwrap();
        let c0 = Current {
            speed: 0.6,
            direction: 0.3,
            vertical: 0.0,
        };
        let mut g = GaussMarkovCurrent::new(speed, dir, vert, c0, 8).unwrap();
        let p = Vector3::zeros();
        // Before any step: a constant current.
        assert_eq!(
            g.segment().at(0.3, &p),
            CurrentState::constant(c0.velocity_ned())
        );
        g.step(1.0).unwrap();
        let c1 = g.step(1.0).unwrap();
        let seg: CurrentSegment<f64> = g.segment();
        assert_eq!((seg.t0, seg.t1), (1.0, 2.0));
        assert_relative_eq!(
            seg.at(1.0, &p).velocity,
            seg.start.velocity_ned(),
            epsilon = 1e-15
        );
        assert_relative_eq!(seg.at(2.0, &p).velocity, c1.velocity_ned(), epsilon = 1e-15);
        // The rate integrates to the change over the segment (Simpson on the smooth
        // interpolant, 200 panels).
        let n = 200;
        let hh = 1.0 / n as f64;
        let mut integral = Vector3::zeros();
        for k in 0..=n {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let t = (1.0 + k as f64 * hh).min(2.0 - 1e-12);
            integral += seg.at(t, &p).rate * (w * hh / 3.0);
        }
        assert_relative_eq!(
            integral,
            c1.velocity_ned() - seg.start.velocity_ned(),
            epsilon = 1e-9
        );
    }
}
