//! The encounter frequency of a vessel moving through waves, and its inverse.

use crate::error::{Error, Result};
use crate::real::{Real, to_f64};

fn finite<T: Real>(name: &'static str, v: T) -> Result<T> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NonFinite { name })
    }
}

/// The encounter frequency `ω_e = ω − ω² U cos χ / g` (rad/s) of a vessel at speed `U` (m/s)
/// in deep-water waves of frequency `ω ≥ 0` (rad/s), `χ` (rad) the angle between the vessel's
/// heading and the direction the waves travel: `χ = 0` following seas, `χ = π` head seas
/// (Fossen 2021, §10.2.3; MSS `encounter(chi, U, Omega)`, MSS's convention). `g` in m/s² (MSS
/// 9.81).
///
/// The value is signed, as in MSS: in following and quartering seas (`cos χ > 0`) it falls to
/// zero at `ω = g/(U cos χ)` (the vessel rides with the wave, whose phase speed `g/ω` equals
/// `U cos χ`) and is negative beyond it (the vessel overtakes the waves, which pass it from bow
/// to stern). The frequency an observer on board sees is `|ω_e|`; [`wave_frequencies`] returns
/// every `ω` that produces a given `|ω_e|`.
///
/// # Example
/// ```
/// use marine_core::waves::encounter_frequency;
/// let (g, u) = (9.81, 5.0);
/// assert!(encounter_frequency(0.8, u, core::f64::consts::PI, g).unwrap() > 0.8); // head seas
/// assert!(encounter_frequency(0.8, u, 0.0, g).unwrap() < 0.8);                     // following
/// assert_eq!(encounter_frequency(g / u, u, 0.0, g).unwrap(), 0.0);
/// ```
///
/// # Errors
/// [`Error::NonFinite`] (`"Omega"`, `"U"`, `"chi"`, `"g"`), [`Error::OutOfRange`] for `ω < 0`
/// or `g ≤ 0`.
pub fn encounter_frequency<T: Real>(omega: T, speed: T, chi: T, g: T) -> Result<T> {
    let a = encounter_coefficient(speed, chi, g)?;
    let w = finite("Omega", omega)?;
    if w < T::zero() {
        return Err(Error::OutOfRange {
            name: "Omega",
            value: to_f64(w),
            expected: ">= 0",
        });
    }
    Ok(w - a * w * w)
}

/// `a = U cos χ / g` (s), checked.
fn encounter_coefficient<T: Real>(speed: T, chi: T, g: T) -> Result<T> {
    let u = finite("U", speed)?;
    let chi = finite("chi", chi)?;
    let g = finite("g", g)?;
    if g <= T::zero() {
        return Err(Error::OutOfRange {
            name: "g",
            value: to_f64(g),
            expected: "> 0",
        });
    }
    Ok(u * chi.cos() / g)
}

/// The wave frequencies `ω > 0` (rad/s, ascending, at most three) that a vessel at speed `U`
/// (m/s) and wave angle `χ` (rad, [`encounter_frequency`]'s convention) encounters at the
/// observed frequency `|ω_e| = ω_obs > 0` (rad/s): the roots of `ω − a ω² = ±ω_obs`,
/// `a = U cos χ / g`.
///
/// * `a ≤ 0` (head and beam seas, or at rest): one root,
///   `ω = (√(1 + 4|a| ω_obs) − 1)/(2|a|)` (`ω = ω_obs` at `a = 0`).
/// * `a > 0` (following and quartering seas): `ω − aω²` rises to `1/(4a)` at `ω = 1/(2a)` and
///   then falls through zero, so `ω_obs < 1/(4a)` has three roots
///   `(1 ∓ √(1 − 4a ω_obs))/(2a)` and `(1 + √(1 + 4a ω_obs))/(2a)` (the last one overtaken by
///   the vessel, `ω_e < 0`), `ω_obs = 1/(4a)` two and `ω_obs > 1/(4a)` one, the overtaken wave.
///
/// # Errors
/// [`Error::NonFinite`] (`"Omega_e"`, `"U"`, `"chi"`, `"g"`), [`Error::OutOfRange`] for
/// `ω_obs ≤ 0` or `g ≤ 0`.
pub fn wave_frequencies<T: Real>(omega_e: T, speed: T, chi: T, g: T) -> Result<WaveFrequencies<T>> {
    let a = encounter_coefficient(speed, chi, g)?;
    let we = finite("Omega_e", omega_e)?;
    if we <= T::zero() {
        return Err(Error::OutOfRange {
            name: "Omega_e",
            value: to_f64(we),
            expected: "> 0",
        });
    }
    let mut out = WaveFrequencies {
        roots: [T::zero(); 3],
        len: 0,
    };
    let two = T::one() + T::one();
    let four = two + two;
    if a == T::zero() {
        out.push(we);
        return Ok(out);
    }
    if a < T::zero() {
        let b = -a;
        // (√(1 + 4bω) − 1)/(2b) written without cancellation.
        out.push(two * we / (T::one() + (T::one() + four * b * we).sqrt()));
        return Ok(out);
    }
    let disc = T::one() - four * a * we;
    if disc >= T::zero() {
        let r = disc.sqrt();
        out.push(two * we / (T::one() + r)); // = (1 − r)/(2a) without cancellation
        if disc > T::zero() {
            out.push((T::one() + r) / (two * a));
        }
    }
    out.push((T::one() + (T::one() + four * a * we).sqrt()) / (two * a));
    Ok(out)
}

/// Up to three wave frequencies (rad/s, ascending), from [`wave_frequencies`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveFrequencies<T: Real = f64> {
    roots: [T; 3],
    len: usize,
}

impl<T: Real> WaveFrequencies<T> {
    fn push(&mut self, w: T) {
        self.roots[self.len] = w;
        self.len += 1;
    }

    /// The frequencies, ascending.
    pub fn as_slice(&self) -> &[T] {
        &self.roots[..self.len]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use core::f64::consts::PI;

    const G: f64 = 9.81;

    #[test]
    fn head_seas_raise_and_following_seas_lower_the_frequency() {
        for w in [0.2, 0.5, 1.0, 2.0] {
            assert!(encounter_frequency(w, 6.0, PI, G).unwrap() > w);
            assert!(encounter_frequency(w, 6.0, 0.0, G).unwrap() < w);
            assert_relative_eq!(
                encounter_frequency(w, 6.0, PI / 2.0, G).unwrap(),
                w,
                max_relative = 1e-15
            );
            assert_relative_eq!(encounter_frequency(w, 0.0, 0.3, G).unwrap(), w);
        }
        // The zero at ω = g/(U cos χ) and the sign change past it.
        let (u, chi) = (4.0, 0.6);
        let w0 = G / (u * f64::cos(chi));
        assert!(encounter_frequency(w0, u, chi, G).unwrap().abs() < 1e-14);
        assert!(encounter_frequency(0.99 * w0, u, chi, G).unwrap() > 0.0);
        assert!(encounter_frequency(1.01 * w0, u, chi, G).unwrap() < 0.0);
        assert!(encounter_frequency(-1.0, u, chi, G).is_err());
        assert!(encounter_frequency(1.0, f64::NAN, chi, G).is_err());
    }

    #[test]
    fn inverse_gives_every_wave_frequency_with_that_observed_encounter_frequency() {
        for (u, chi) in [
            (5.0, PI),
            (5.0, 2.0),
            (0.0, 0.0),
            (5.0, 0.0),
            (3.0, 0.8),
            (8.0, 0.0),
        ] {
            for we in [0.05, 0.2, 0.4, 0.6, 1.0, 3.0] {
                let ws = wave_frequencies(we, u, chi, G).unwrap();
                assert!(!ws.as_slice().is_empty());
                for &w in ws.as_slice() {
                    assert!(w > 0.0);
                    assert_relative_eq!(
                        encounter_frequency(w, u, chi, G).unwrap().abs(),
                        we,
                        max_relative = 1e-12
                    );
                }
                assert!(ws.as_slice().windows(2).all(|p| p[0] < p[1]));
                let a = u * f64::cos(chi) / G;
                let expected = if a <= 1e-12 {
                    1
                } else if we < 0.25 / a {
                    3
                } else {
                    1
                };
                assert_eq!(ws.as_slice().len(), expected, "u {u} chi {chi} we {we}");
            }
        }
        // The tangent case ω_obs = 1/(4a): two roots.
        let a = 5.0 / G;
        assert_eq!(
            wave_frequencies(0.25 / a, 5.0, 0.0, G)
                .unwrap()
                .as_slice()
                .len(),
            2
        );
        assert!(wave_frequencies(0.0, 5.0, 0.0, G).is_err());
    }
}
