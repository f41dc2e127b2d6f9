//! The scalar type of every formula in the crate.
//!
//! All physics is written once, generic over [`Real`]: `f64` (the default everywhere), `f32` for
//! single-precision FPUs such as the Cortex-M4F, and dual numbers for exact Jacobians.
//!
//! **The maths backend.** [`Real`]'s `sin`, `cos`, `sqrt`, `exp`, … are nalgebra's
//! `RealField`/`ComplexField` from simba, implemented for `f32`/`f64` by the standard library
//! (feature `std`) or by the `libm` crate (feature `libm`, for `no_std`). One of the two features
//! must be on; with both (feature unification), simba uses `std` and `libm` is inert, so the
//! numbers of a `std` build do not depend on `libm`. (nalgebra's separate `libm-force` would
//! make `libm` win even with `std`; this crate does not enable it.)

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "marine-core needs a maths backend for sin, cos, sqrt, …: enable the `std` feature (the \
     default) or, without the standard library, the `libm` feature: \
     marine-core = { version = \"0.1\", default-features = false, features = [\"libm\"] }"
);

use nalgebra::RealField;

/// A real scalar: `nalgebra::RealField + Copy`.
///
/// Implemented for every type that satisfies the bounds (`f32`, `f64`, dual numbers, …).
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// Converts an `f64` constant to the scalar type `T` (exact for `f64`, rounded for `f32`).
#[inline(always)]
pub fn cst<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// Converts a scalar to `f64` for error reports (the real part for dual numbers; NaN if impossible).
#[inline]
pub fn to_f64<T: Real>(x: T) -> f64 {
    x.to_subset().unwrap_or(f64::NAN)
}

/// `true` when every element of the slice-like iterator is finite.
#[inline]
pub(crate) fn all_finite<'a, T: Real + 'a>(mut it: impl Iterator<Item = &'a T>) -> bool {
    it.all(|v| v.is_finite())
}
