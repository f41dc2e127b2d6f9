//! Composite Gauss–Legendre quadrature with a fixed number of points (no allocation).
//!
//! On `[a, b]` split into `m` equal segments, each with the `n`-point Gauss–Legendre rule
//! (Abramowitz & Stegun 1964, §25.4.29):
//!
//! ```text
//! ∫ₐᵇ f(s) ds ≈ Σⱼ₌₁ᵐ Σᵢ₌₁ⁿ (hⱼ/2) wᵢ f(cⱼ + (hⱼ/2) xᵢ),    hⱼ = (b − a)/m
//! ```
//!
//! exact for polynomials of degree `≤ 2n − 1` on every segment. The nodes `xᵢ` are the roots of
//! the Legendre polynomial `Pₙ`, found once when the rule is built by Newton's method from
//! Tricomi's start `cos(π (i − ¼)/(n + ½))` (at most [`MAX_NEWTON`] steps each), and
//! `wᵢ = 2 / ((1 − xᵢ²) Pₙ′(xᵢ)²)`.

use crate::error::{Error, Result};
use crate::real::{Real, cst};

/// The largest number of points per segment.
pub const MAX_ORDER: usize = 8;
/// The largest number of segments.
pub const MAX_SEGMENTS: usize = 64;
/// The Newton steps per node when a rule is built (converges in fewer than 6).
pub const MAX_NEWTON: usize = 30;

/// A composite Gauss–Legendre rule: `order` points (1 to [`MAX_ORDER`]) on each of `segments`
/// (1 to [`MAX_SEGMENTS`]) equal segments of the interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature<T: Real = f64> {
    nodes: [T; MAX_ORDER],
    weights: [T; MAX_ORDER],
    order: usize,
    segments: usize,
}

impl<T: Real> Quadrature<T> {
    /// The rule of `order` points on each of `segments` segments.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `order` outside `1..=8` or `segments` outside `1..=64`.
    ///
    /// # Example
    /// ```
    /// use marine_core::waves::loads::Quadrature;
    /// let q = Quadrature::<f64>::new(3, 2).unwrap();
    /// // Exact for degree 5: ∫₀² s⁵ ds = 64/6.
    /// approx::assert_relative_eq!(q.integrate(0.0, 2.0, |s| s.powi(5)), 64.0 / 6.0, epsilon = 1e-12);
    /// ```
    pub fn new(order: usize, segments: usize) -> Result<Self> {
        if !(1..=MAX_ORDER).contains(&order) {
            return Err(Error::OutOfRange {
                name: "order",
                value: order as f64,
                expected: "1 to 8 Gauss–Legendre points",
            });
        }
        if !(1..=MAX_SEGMENTS).contains(&segments) {
            return Err(Error::OutOfRange {
                name: "segments",
                value: segments as f64,
                expected: "1 to 64 segments",
            });
        }
        let mut nodes = [T::zero(); MAX_ORDER];
        let mut weights = [T::zero(); MAX_ORDER];
        let one = T::one();
        let nf: T = cst(order as f64);
        let pi = T::pi();
        let tol: T = cst(4.0 * f64::EPSILON);
        for i in 0..order {
            // Tricomi's approximation to the (i+1)-th largest root.
            let mut x = (pi * (cst::<T>(i as f64) + cst(0.75)) / (nf + cst(0.5))).cos();
            let mut dp = one;
            for _ in 0..MAX_NEWTON {
                let (p, d) = legendre(order, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() <= tol {
                    break;
                }
            }
            let (_, d) = legendre(order, x);
            if d != T::zero() {
                dp = d;
            }
            nodes[i] = x;
            weights[i] = cst::<T>(2.0) / ((one - x * x) * dp * dp);
        }
        Ok(Self {
            nodes,
            weights,
            order,
            segments,
        })
    }

    /// Points per segment.
    pub fn order(&self) -> usize {
        self.order
    }
    /// Number of segments.
    pub fn segments(&self) -> usize {
        self.segments
    }
    /// Number of evaluation points, `order · segments`.
    pub fn points(&self) -> usize {
        self.order * self.segments
    }
    /// The nodes `xᵢ` on `[−1, 1]` (descending) and weights `wᵢ` (`Σ wᵢ = 2`) of one segment.
    pub fn rule(&self) -> (&[T], &[T]) {
        (&self.nodes[..self.order], &self.weights[..self.order])
    }

    /// Calls `f(s, w)` at every node `s` in `[a, b]` with its weight `w` (m for a length).
    #[inline]
    pub fn for_each(&self, a: T, b: T, mut f: impl FnMut(T, T)) {
        let m: T = cst(self.segments as f64);
        let half = (b - a) / (m + m);
        for j in 0..self.segments {
            let c = a + half * (cst::<T>((2 * j + 1) as f64));
            for i in 0..self.order {
                f(c + half * self.nodes[i], half * self.weights[i]);
            }
        }
    }

    /// `∫ₐᵇ f(s) ds` by the rule.
    pub fn integrate(&self, a: T, b: T, mut f: impl FnMut(T) -> T) -> T {
        let mut sum = T::zero();
        self.for_each(a, b, |s, w| sum += w * f(s));
        sum
    }
}

/// `(Pₙ(x), Pₙ′(x))` by the three-term recurrence `k P_k = (2k−1) x P_{k−1} − (k−1) P_{k−2}`.
fn legendre<T: Real>(n: usize, x: T) -> (T, T) {
    let one = T::one();
    let (mut p0, mut p1) = (one, x);
    for k in 2..=n {
        let kf: T = cst(k as f64);
        let p2 = ((kf + kf - one) * x * p1 - (kf - one) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    if n == 0 {
        return (one, T::zero());
    }
    let nf: T = cst(n as f64);
    // P′ₙ = n (x Pₙ − Pₙ₋₁) / (x² − 1).
    (p1, nf * (x * p1 - p0) / (x * x - one))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn exact_to_degree_2n_minus_1_and_known_nodes() {
        for n in 1..=MAX_ORDER {
            let q = Quadrature::<f64>::new(n, 1).unwrap();
            let (x, w) = q.rule();
            assert_relative_eq!(w.iter().sum::<f64>(), 2.0, epsilon = 1e-14);
            for d in 0..2 * n {
                // ∫₋₁¹ sᵈ ds = (1 − (−1)^(d+1)) / (d + 1).
                let exact = if d % 2 == 0 {
                    2.0 / (d as f64 + 1.0)
                } else {
                    0.0
                };
                let got: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(d as i32)).sum();
                assert_relative_eq!(got, exact, epsilon = 1e-14);
            }
            // …and not for degree 2n (the rule is exactly Gauss–Legendre, not better).
            let d = 2 * n as i32;
            let got: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(d)).sum();
            assert!((got - 2.0 / (d as f64 + 1.0)).abs() > 1e-6);
        }
        // Published nodes (Abramowitz & Stegun table 25.4).
        let q2 = Quadrature::<f64>::new(2, 1).unwrap();
        assert_relative_eq!(q2.rule().0[0], 1.0 / 3f64.sqrt(), epsilon = 1e-15);
        let q8 = Quadrature::<f64>::new(8, 1).unwrap();
        assert_relative_eq!(q8.rule().0[0], 0.960_289_856_497_536_2, epsilon = 1e-15);
        assert_relative_eq!(q8.rule().1[0], 0.101_228_536_290_376_3, epsilon = 1e-15);
    }

    #[test]
    fn composite_rule_and_limits() {
        // The composite error falls as h^(2n): 4 points, twice the segments, 2⁸ times smaller.
        let exact = 7f64.exp() - 0.3f64.exp();
        let err = |m: usize| {
            let q = Quadrature::<f64>::new(4, m).unwrap();
            (q.integrate(0.3, 7.0, f64::exp) - exact).abs() / exact
        };
        assert!(err(5) < 1e-8 && err(5) > 1e-12);
        let ratio = err(5) / err(10);
        assert!((200.0..300.0).contains(&ratio), "{ratio}");
        let q = Quadrature::<f64>::new(4, 5).unwrap();
        assert_eq!(q.points(), 20);
        assert_eq!(q.integrate(1.0, 1.0, |_| 1.0), 0.0);
        assert!(Quadrature::<f64>::new(0, 1).is_err());
        assert!(Quadrature::<f64>::new(9, 1).is_err());
        assert!(Quadrature::<f64>::new(2, 0).is_err());
        assert!(Quadrature::<f64>::new(2, 65).is_err());
        let q32 = Quadrature::<f32>::new(8, 2).unwrap();
        assert!((q32.integrate(0.0, 1.0, |s| s * s) - 1.0 / 3.0).abs() < 1e-6);
    }
}
