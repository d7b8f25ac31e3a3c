//! Keyframes: validation, hemisphere alignment, and where a time falls.
//!
//! This file provides [`validate_times`] (strictly increasing, finite), [`align_hemispheres`]
//! (each key on the side of the previous one, so that no segment takes the long way round),
//! [`Extrapolate`] (what happens outside the key times) and [`locate`] (segment index and
//! local parameter of a time).

use crate::error::{Error, Result};
use crate::quat::Quat;
use crate::real::Real;

/// Behaviour for times outside `[t_first, t_last]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extrapolate {
    /// Hold the end rotation (angular velocity and acceleration zero outside).
    Clamp,
    /// Continue the first/last segment's formula beyond its ends.
    Extrapolate,
    /// Report an error for the first time outside.
    Error,
}

/// Checks the builders' inputs: `times` as [`validate_times`] does, one key per time, and
/// every key finite.
pub fn validate_keys<T: Real>(times: &[T], keys: &[Quat<T>], min: usize) -> Result<()> {
    validate_times(times, min)?;
    if keys.len() != times.len() {
        return Err(Error::Length { what: "keys", expected: 4 * times.len(), got: 4 * keys.len() });
    }
    match keys.iter().position(|k| !k.is_finite()) {
        Some(i) => Err(Error::NonFinite { what: "keys", index: i }),
        None => Ok(()),
    }
}

/// Checks that there are at least `min` times, all finite and strictly increasing.
pub fn validate_times<T: Real>(times: &[T], min: usize) -> Result<()> {
    if times.len() < min {
        return Err(Error::Domain { message: "too few keyframes for this method", index: times.len() });
    }
    for (i, t) in times.iter().enumerate() {
        if !t.is_finite() {
            return Err(Error::NonFinite { what: "times", index: i });
        }
        if i > 0 && !(*t > times[i - 1]) {
            return Err(Error::Domain { message: "times must be strictly increasing", index: i });
        }
    }
    // The span must be finite, or the segment parameter (t - t0) / dt overflows.
    if let (Some(&first), Some(&last)) = (times.first(), times.last()) {
        if !(last - first).is_finite() {
            return Err(Error::Domain { message: "the key times span more than the float range", index: 0 });
        }
    }
    Ok(())
}

/// Normalizes keys and flips each to the hemisphere of its predecessor (`q` and `-q` are the
/// same rotation; without this a spline through keys whose signs alternate spins the long
/// way). Errors on non-finite or zero keys. `align = false` keeps the signs as given.
pub fn align_hemispheres<T: Real>(keys: &mut [Quat<T>], align: bool) -> Result<()> {
    for i in 0..keys.len() {
        let q = keys[i].try_normalize().map_err(|e| e.at(i))?;
        keys[i] = if align && i > 0 && q.dot(keys[i - 1]) < T::ZERO { -q } else { q };
    }
    Ok(())
}

/// Segment index and local parameter `u = (t − t_i)/(t_{i+1} − t_i)` for time `t`.
/// Outside the knots: `Clamp` gives `u` clamped to the end segment's 0 or 1, `Extrapolate`
/// gives `u` outside [0, 1] on the end segment, `Error` fails. Needs at least 2 knots.
#[inline]
pub(crate) fn locate<T: Real>(knots: &[T], t: T, mode: Extrapolate, index: usize) -> Result<(usize, T, bool)> {
    let n = knots.len();
    let (first, last) = (knots[0], knots[n - 1]);
    if !t.is_finite() {
        return Err(Error::NonFinite { what: "t", index });
    }
    let outside = t < first || t > last;
    if outside && mode == Extrapolate::Error {
        return Err(Error::Domain { message: "time outside the key range", index });
    }
    // Largest i with knots[i] <= t, limited to the segments 0..n-2.
    let i = match knots.binary_search_by(|k| k.partial_cmp(&t).unwrap_or(core::cmp::Ordering::Less)) {
        Ok(i) => i,
        Err(i) => i.saturating_sub(1),
    }
    .min(n - 2);
    let u = (t - knots[i]) / (knots[i + 1] - knots[i]);
    let clamped = outside && mode == Extrapolate::Clamp;
    let u = if clamped { u.max(T::ZERO).min(T::ONE) } else { u };
    Ok((i, u, clamped))
}
