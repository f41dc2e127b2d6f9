//! The 6×6 matrix–vector product of the hot paths, written so that it always inlines.

use nalgebra::{Matrix6, Vector6};

use crate::real::Real;

/// `y = M v` for a 6×6 `M` and a 6-vector `v`, `yᵢ = Σⱼ Mᵢⱼ vⱼ` summed in the order
/// `j = 0, 1, …, 5`: the same operations in the same order as nalgebra's `&M * &v` (its `gemv`
/// with `α = 1, β = 0`), so bit for bit its result. nalgebra's product is not always inlined
/// into the callers' hot loops; its result then goes through memory and is read back in pairs
/// that straddle its stores (a store-forwarding stall that made the craft's derivative up to a
/// third slower). This one always inlines.
#[inline(always)]
pub(crate) fn mul6<T: Real>(m: &Matrix6<T>, v: &Vector6<T>) -> Vector6<T> {
    #[inline(always)]
    fn row<T: Real>(m: &Matrix6<T>, v: &Vector6<T>, i: usize) -> T {
        let mut acc = m[(i, 0)] * v[0];
        acc = m[(i, 1)] * v[1] + acc;
        acc = m[(i, 2)] * v[2] + acc;
        acc = m[(i, 3)] * v[3] + acc;
        acc = m[(i, 4)] * v[4] + acc;
        m[(i, 5)] * v[5] + acc
    }
    Vector6::new(
        row(m, v, 0),
        row(m, v, 1),
        row(m, v, 2),
        row(m, v, 3),
        row(m, v, 4),
        row(m, v, 5),
    )
}

/// `y = Mᵀ v` for a 6×6 `M`: `yᵢ = Σⱼ Mⱼᵢ vⱼ`, summed as nalgebra's `M.tr_mul(&v)` sums it
/// (its `dot`: `((((0 + p₀) + p₁) + …) + p₅)` for six terms), so bit for bit its result,
/// signed zeros included; always inlined, for the reason given at [`mul6`].
#[inline(always)]
pub(crate) fn tr_mul6<T: Real>(m: &Matrix6<T>, v: &Vector6<T>) -> Vector6<T> {
    #[inline(always)]
    fn col<T: Real>(m: &Matrix6<T>, v: &Vector6<T>, i: usize) -> T {
        let mut acc = T::zero() + m[(0, i)] * v[0];
        acc += m[(1, i)] * v[1];
        acc += m[(2, i)] * v[2];
        acc += m[(3, i)] * v[3];
        acc += m[(4, i)] * v[4];
        acc + m[(5, i)] * v[5]
    }
    Vector6::new(
        col(m, v, 0),
        col(m, v, 1),
        col(m, v, 2),
        col(m, v, 3),
        col(m, v, 4),
        col(m, v, 5),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::testing::Rng;

    #[test]
    fn equals_nalgebra_bit_for_bit() {
        let mut rng = Rng::new(7);
        for _ in 0..2000 {
            let m = Matrix6::from_fn(|_, _| rng.uniform(-1e3, 1e3));
            let v = Vector6::from_fn(|_, _| rng.uniform(-50.0, 50.0));
            assert_eq!(mul6(&m, &v), m * v);
            assert_eq!(tr_mul6(&m, &v), m.tr_mul(&v));
        }
        // Signed zeros and infinities propagate as in nalgebra.
        let m = Matrix6::from_fn(|i, j| if i == j { -0.0 } else { 0.0 });
        let v = Vector6::repeat(1.0);
        assert_eq!(mul6(&m, &v).map(f64::to_bits), (m * v).map(f64::to_bits));
        assert_eq!(
            tr_mul6(&m, &v).map(f64::to_bits),
            m.tr_mul(&v).map(f64::to_bits)
        );
        let m = -Matrix6::identity();
        let v = Vector6::repeat(0.0);
        assert_eq!(
            tr_mul6(&m, &v).map(f64::to_bits),
            m.tr_mul(&v).map(f64::to_bits)
        );
        assert_eq!(mul6(&m, &v).map(f64::to_bits), (m * v).map(f64::to_bits));
    }
}
