//! Checks and stage arithmetic shared by the integrators (crate-private).

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};

use super::OdeSystem;
use crate::error::{Error, Result, check_finite};
use crate::real::{Real, to_f64};

/// `Ok` when the step size is finite and `> 0`.
#[inline]
pub(crate) fn step_size<T: Real>(h: T) -> Result<()> {
    if h.is_finite() && h > T::zero() {
        Ok(())
    } else {
        Err(Error::OutOfRange {
            name: "h",
            value: to_f64(h),
            expected: "finite and > 0",
        })
    }
}

/// Checks the arguments of one fixed step from `(t, x)` with step `h`.
#[inline]
pub(crate) fn step_start<T: Real, D: Dim>(t: T, x: &OVector<T, D>, h: T) -> Result<()>
where
    DefaultAllocator: Allocator<D>,
{
    if !t.is_finite() {
        return Err(Error::NonFinite { name: "t" });
    }
    step_size(h)?;
    check_finite("x", x.iter())
}

/// Returns the state of a step that started at `t`, or `NonFiniteState { t }`.
#[inline]
pub(crate) fn finite_state<T: Real, D: Dim>(t: T, x: OVector<T, D>) -> Result<OVector<T, D>>
where
    DefaultAllocator: Allocator<D>,
{
    if x.iter().all(|v| v.is_finite()) {
        Ok(x)
    } else {
        Err(Error::NonFiniteState { t: to_f64(t) })
    }
}

/// `f(t, x)`, checking that a dynamically sized derivative has the length of the state.
#[inline(always)]
pub(crate) fn derivative<T, D, S>(sys: &mut S, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>>
where
    T: Real,
    D: Dim,
    S: OdeSystem<T, D> + ?Sized,
    DefaultAllocator: Allocator<D>,
{
    let k = sys.derivative(t, x)?;
    same_length("derivative", x.len(), k.len())?;
    Ok(k)
}

/// [`OdeSystem::position_derivative`], checking the length of a dynamically sized result.
#[inline]
pub(crate) fn position_derivative<T, D, S>(
    sys: &mut S,
    t: T,
    x: &OVector<T, D>,
) -> Result<OVector<T, D>>
where
    T: Real,
    D: Dim,
    S: OdeSystem<T, D> + ?Sized,
    DefaultAllocator: Allocator<D>,
{
    let k = sys.position_derivative(t, x)?;
    same_length("derivative", x.len(), k.len())?;
    Ok(k)
}

/// Projects `x` in place, checking that a dynamically sized projection kept the length.
#[inline]
pub(crate) fn project<T, D, S>(sys: &S, x: &mut OVector<T, D>) -> Result<()>
where
    T: Real,
    D: Dim,
    S: OdeSystem<T, D> + ?Sized,
    DefaultAllocator: Allocator<D>,
{
    let n = x.len();
    sys.project(x)?;
    same_length("projected state", n, x.len())
}

/// The projected stage state `x + Σᵢ cᵢ kᵢ` (the coefficients `cᵢ` already include `h`).
#[inline]
pub(crate) fn stage<T, D, S>(
    sys: &S,
    x: &OVector<T, D>,
    terms: &[(T, &OVector<T, D>)],
) -> Result<OVector<T, D>>
where
    T: Real,
    D: Dim,
    S: OdeSystem<T, D> + ?Sized,
    DefaultAllocator: Allocator<D>,
{
    let mut y = x.clone();
    for (c, k) in terms {
        y.axpy(*c, *k, T::one());
    }
    project(sys, &mut y)?;
    Ok(y)
}

#[inline]
fn same_length(name: &'static str, expected: usize, got: usize) -> Result<()> {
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
