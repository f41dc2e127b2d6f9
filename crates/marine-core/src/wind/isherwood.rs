//! Isherwood's (1972) wind loads on merchant ships (MSS `isherwood72`; Fossen 2021, §10.1.2).
//!
//! R. M. Isherwood, "Wind resistance of merchant ships", *Trans. RINA* 115 (1972) 327–338, fitted
//! the wind-tunnel data of 49 merchant-ship models by multiple regression, for relative wind
//! angles `γ = 0°, 10°, …, 180°` (his three tables of regression coefficients):
//!
//! ```text
//! C_X = −(A₀ + A₁ 2A_L/L² + A₂ 2A_T/B² + A₃ L/B + A₄ S/L + A₅ C/L + A₆ M)
//! C_Y =   B₀ + B₁ 2A_L/L² + B₂ 2A_T/B² + B₃ L/B + B₄ S/L + B₅ C/L + B₆ A_SS/A_L
//! C_N =   C₀ + C₁ 2A_L/L² + C₂ 2A_T/B² + C₃ L/B + C₄ S/L + C₅ C/L
//! ```
//!
//! with `L` the length overall, `B` the beam, `A_L`, `A_T` the lateral and transverse (frontal)
//! projected areas, `A_SS` the lateral projected area of the superstructure, `S` the length of the
//! perimeter of the lateral projection (waterline and slender bodies such as masts excluded), `C`
//! the distance of the centroid of the lateral area from the bow, and `M` the number of distinct
//! groups of masts or king posts seen in the lateral projection. The minus sign of `C_X` and the
//! signs of `C_Y`, `C_N` for `γ < 0` put the coefficients in the convention of the
//! [module](super) (Blendermann's, adopted by MSS in 2008): Isherwood's table is for a wind on
//! one side, `0 ≤ γ ≤ π`; for `γ < 0` (the other side) `C_X` is even and `C_Y, C_N` are odd in
//! `γ`. Between the tabulated angles the regression coefficients are interpolated linearly (as
//! MSS does; the coefficients are linear in them, so this is the linear interpolation of
//! `C_X, C_Y, C_N` between the tabulated angles). Isherwood gives no roll moment: `C_K = 0`.
//!
//! The loads are `τ = ½ ρ_a V_rw² [C_X A_T, C_Y A_L, 0, 0, 0, C_N A_L L]`.
//!
//! **Where this differs from MSS.** MSS wraps the angle to `[0°, 180°]` by `mod` and mirrors it,
//! but takes the sign of `τ_Y, τ_N` from the *raw* angle, so an angle in `(π, 2π)` (a wind from
//! starboard written as a positive angle) gets the loads of a wind from port. Here the angle is
//! wrapped to `(−π, π]` first and the sign follows it; for `γ ∈ [−π, π]` both agree.

use super::coefficients::{WindAreas, WindCoefficientModel, WindCoefficients, finite_angle};
use super::relative::wrap_angle;
use crate::error::{Error, Result, positive};
use crate::real::{Real, cst, to_f64};

/// The relative wind angles of Isherwood's tables, `0°, 10°, …, 180°`.
pub const ISHERWOOD_ANGLES_DEG: [f64; 19] = [
    0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0,
    150.0, 160.0, 170.0, 180.0,
];

/// Isherwood (1972), the table of `C_X`: the surge coefficients `A₀ … A₆` per angle of
/// [`ISHERWOOD_ANGLES_DEG`].
#[allow(clippy::approx_constant)] // 3.14 is Isherwood's A₁ at 150°, not π
pub const ISHERWOOD_A: [[f64; 7]; 19] = [
    [2.152, -5.00, 0.243, -0.164, 0.0, 0.0, 0.0],
    [1.714, -3.33, 0.145, -0.121, 0.0, 0.0, 0.0],
    [1.818, -3.97, 0.211, -0.143, 0.0, 0.0, 0.033],
    [1.965, -4.81, 0.243, -0.154, 0.0, 0.0, 0.041],
    [2.333, -5.99, 0.247, -0.190, 0.0, 0.0, 0.042],
    [1.726, -6.54, 0.189, -0.173, 0.348, 0.0, 0.048],
    [0.913, -4.68, 0.0, -0.104, 0.482, 0.0, 0.052],
    [0.457, -2.88, 0.0, -0.068, 0.346, 0.0, 0.043],
    [0.341, -0.91, 0.0, -0.031, 0.0, 0.0, 0.032],
    [0.355, 0.0, 0.0, 0.0, -0.247, 0.0, 0.018],
    [0.601, 0.0, 0.0, 0.0, -0.372, 0.0, -0.020],
    [0.651, 1.29, 0.0, 0.0, -0.582, 0.0, -0.031],
    [0.564, 2.54, 0.0, 0.0, -0.748, 0.0, -0.024],
    [-0.142, 3.58, 0.0, 0.047, -0.700, 0.0, -0.028],
    [-0.677, 3.64, 0.0, 0.069, -0.529, 0.0, -0.032],
    [-0.723, 3.14, 0.0, 0.064, -0.475, 0.0, -0.032],
    [-2.148, 2.56, 0.0, 0.081, 0.0, 1.27, -0.027],
    [-2.707, 3.97, -0.175, 0.126, 0.0, 1.81, 0.0],
    [-2.529, 3.76, -0.174, 0.128, 0.0, 1.55, 0.0],
];

/// Isherwood (1972), the table of `C_Y`: the sway coefficients `B₀ … B₆` per angle of
/// [`ISHERWOOD_ANGLES_DEG`] (zero at 0° and 180°, where the lateral force vanishes by symmetry).
pub const ISHERWOOD_B: [[f64; 7]; 19] = [
    [0.0; 7],
    [0.096, 0.22, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.176, 0.71, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.225, 1.38, 0.0, 0.023, 0.0, -0.29, 0.0],
    [0.329, 1.82, 0.0, 0.043, 0.0, -0.59, 0.0],
    [1.164, 1.26, 0.121, 0.0, -0.242, -0.95, 0.0],
    [1.163, 0.96, 0.101, 0.0, -0.177, -0.88, 0.0],
    [0.916, 0.53, 0.069, 0.0, 0.0, -0.65, 0.0],
    [0.844, 0.55, 0.082, 0.0, 0.0, -0.54, 0.0],
    [0.889, 0.0, 0.138, 0.0, 0.0, -0.66, 0.0],
    [0.799, 0.0, 0.155, 0.0, 0.0, -0.55, 0.0],
    [0.797, 0.0, 0.151, 0.0, 0.0, -0.55, 0.0],
    [0.996, 0.0, 0.184, 0.0, -0.212, -0.66, 0.34],
    [1.014, 0.0, 0.191, 0.0, -0.280, -0.69, 0.44],
    [0.784, 0.0, 0.166, 0.0, -0.209, -0.53, 0.38],
    [0.536, 0.0, 0.176, -0.029, -0.163, 0.0, 0.27],
    [0.251, 0.0, 0.106, -0.022, 0.0, 0.0, 0.0],
    [0.125, 0.0, 0.046, -0.012, 0.0, 0.0, 0.0],
    [0.0; 7],
];

/// Isherwood (1972), the table of `C_N`: the yaw coefficients `C₀ … C₅` per angle of
/// [`ISHERWOOD_ANGLES_DEG`] (zero at 0° and 180°).
pub const ISHERWOOD_C: [[f64; 6]; 19] = [
    [0.0; 6],
    [0.0596, 0.061, 0.0, 0.0, 0.0, -0.074],
    [0.1106, 0.204, 0.0, 0.0, 0.0, -0.170],
    [0.2258, 0.245, 0.0, 0.0, 0.0, -0.380],
    [0.2017, 0.457, 0.0, 0.0067, 0.0, -0.472],
    [0.1759, 0.573, 0.0, 0.0118, 0.0, -0.523],
    [0.1925, 0.480, 0.0, 0.0115, 0.0, -0.546],
    [0.2133, 0.315, 0.0, 0.0081, 0.0, -0.526],
    [0.1827, 0.254, 0.0, 0.0053, 0.0, -0.443],
    [0.2627, 0.0, 0.0, 0.0, 0.0, -0.508],
    [0.2102, 0.0, -0.0195, 0.0, 0.0335, -0.492],
    [0.1567, 0.0, -0.0258, 0.0, 0.0497, -0.457],
    [0.0801, 0.0, -0.0311, 0.0, 0.0740, -0.396],
    [-0.0189, 0.0, -0.0488, 0.0101, 0.1128, -0.420],
    [0.0256, 0.0, -0.0422, 0.0100, 0.0889, -0.463],
    [0.0552, 0.0, -0.0381, 0.0109, 0.0689, -0.476],
    [0.0881, 0.0, -0.0306, 0.0091, 0.0366, -0.415],
    [0.0851, 0.0, -0.0122, 0.0025, 0.0, -0.220],
    [0.0; 6],
];

/// A merchant ship described by Isherwood's (1972) parameters (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isherwood<T: Real = f64> {
    areas: WindAreas<T>,
    /// The regressors `[1, 2A_L/L², 2A_T/B², L/B, S/L, C/L, M, A_SS/A_L]`.
    x: [T; 8],
    /// `C_X, C_Y, C_N` (unsigned: the side `0 ≤ γ ≤ π`) at the 19 tabulated angles.
    nodes: [[T; 3]; 19],
}

impl<T: Real> Isherwood<T> {
    /// A ship of length overall `L > 0` (m), beam `B > 0` (m), lateral and frontal projected
    /// areas `A_L, A_T > 0` (m²), superstructure lateral area `A_SS ≥ 0` (m²), lateral perimeter
    /// `S > 0` (m), centroid distance from the bow `C ≥ 0` (m) and mast groups `M ≥ 0`
    /// (MSS `isherwood72`'s `Loa, B, ALw, AFw, A_SS, S, C, M`, same order).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or out-of-range parameter.
    #[allow(clippy::too_many_arguments)] // Isherwood's eight parameters, in MSS's order
    pub fn new(
        length_overall: T,
        beam: T,
        lateral_area: T,
        frontal_area: T,
        superstructure_area: T,
        perimeter: T,
        centroid_from_bow: T,
        masts: T,
    ) -> Result<Self> {
        let l = positive("length_overall", length_overall)?;
        let b = positive("beam", beam)?;
        let al = positive("lateral_area", lateral_area)?;
        let at = positive("frontal_area", frontal_area)?;
        let s = positive("perimeter", perimeter)?;
        for (name, v) in [
            ("superstructure_area", superstructure_area),
            ("centroid_from_bow", centroid_from_bow),
            ("masts", masts),
        ] {
            if !v.is_finite() {
                return Err(Error::NonFinite { name });
            }
            if v < T::zero() {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(v),
                    expected: ">= 0",
                });
            }
        }
        let two: T = cst(2.0);
        let x = [
            T::one(),
            two * al / (l * l),
            two * at / (b * b),
            l / b,
            s / l,
            centroid_from_bow / l,
            masts,
            superstructure_area / al,
        ];
        let mut nodes = [[T::zero(); 3]; 19];
        for (k, node) in nodes.iter_mut().enumerate() {
            let mut cx = T::zero();
            let mut cy = T::zero();
            let mut cn = T::zero();
            for i in 0..7 {
                cx += cst::<T>(ISHERWOOD_A[k][i]) * x[i];
                // B₆ multiplies A_SS/A_L, not M.
                let xi = if i == 6 { x[7] } else { x[i] };
                cy += cst::<T>(ISHERWOOD_B[k][i]) * xi;
                if i < 6 {
                    cn += cst::<T>(ISHERWOOD_C[k][i]) * x[i];
                }
            }
            *node = [-cx, cy, cn];
        }
        Ok(Self {
            areas: WindAreas::new(at, al, l, T::zero())?,
            x,
            nodes,
        })
    }

    /// The regressors `[1, 2A_L/L², 2A_T/B², L/B, S/L, C/L, M, A_SS/A_L]` (—).
    pub fn regressors(&self) -> &[T; 8] {
        &self.x
    }
}

impl<T: Real> WindCoefficientModel<T> for Isherwood<T> {
    /// Isherwood's coefficients at `γ_rw` (rad), wrapped to `(−π, π]`; `C_K = 0`.
    fn coefficients(&self, gamma_rw: T) -> Result<WindCoefficients<T>> {
        let g = wrap_angle(finite_angle(gamma_rw)?);
        let sign = if g < T::zero() { -T::one() } else { T::one() };
        // Position in the 10° table, in [0, 18].
        let pos = g.abs() * cst::<T>(18.0) / T::pi();
        let mut k = 0usize;
        while k < 17 && cst::<T>((k + 1) as f64) <= pos {
            k += 1;
        }
        let w = pos - cst::<T>(k as f64);
        let (a, b) = (&self.nodes[k], &self.nodes[k + 1]);
        let lerp = |i: usize| a[i] + (b[i] - a[i]) * w;
        Ok(WindCoefficients {
            cx: lerp(0),
            cy: sign * lerp(1),
            ck: T::zero(),
            cn: sign * lerp(2),
        })
    }

    fn areas(&self) -> &WindAreas<T> {
        &self.areas
    }
}
