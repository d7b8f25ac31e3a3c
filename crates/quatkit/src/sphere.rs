//! Slerp for unit vectors of any dimension: the lecture's "works on the sphere in any
//! dimension" (S¹ for planar directions, S² for 2-DOF orientations, S³ for quaternions).
//!
//! This file provides [`slerp_nd`]. Unlike quaternion slerp there is no sign flip (a
//! direction and its negative differ), and antiparallel inputs, whose arc is not unique,
//! are an error rather than a NaN.

use crate::error::{Error, Result};
use crate::quat::interpolation::{arc_angle, far_slerp, slerp_weights, FAR_T};
use crate::real::Real;

/// Writes `slerp(a, b, t)` into `out` for unit vectors `a`, `b` of the same dimension.
///
/// ```
/// let a = [1.0f64, 0.0, 0.0];
/// let b = [0.0f64, 1.0, 0.0];
/// let mut m = [0.0; 3];
/// quatkit::slerp_nd(&a, &b, 0.5, &mut m).unwrap();
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// assert!((m[0] - h).abs() < 2e-16 && (m[1] - h).abs() < 2e-16);
/// assert!(quatkit::slerp_nd(&a, &[-1.0, 0.0, 0.0], 0.5, &mut m).is_err());
/// ```
///
/// # Errors
/// [`Error::Length`] when `b` or `out` is not as long as `a`; [`Error::Antiparallel`] for antiparallel `a`
/// and `b`.
pub fn slerp_nd<T: Real>(a: &[T], b: &[T], t: T, out: &mut [T]) -> Result<()> {
    let n = a.len();
    if b.len() != n {
        return Err(Error::Length { what: "b", expected: n, got: b.len() });
    }
    if out.len() != n {
        return Err(Error::Length { what: "out", expected: n, got: out.len() });
    }
    let (mut minus, mut plus) = (T::ZERO, T::ZERO);
    for k in 0..n {
        minus = minus.hypot(b[k] - a[k]);
        plus = plus.hypot(b[k] + a[k]);
    }
    if plus == T::ZERO {
        return Err(Error::Antiparallel { index: None });
    }
    let theta = arc_angle(minus, plus);
    if theta == T::ZERO {
        out.copy_from_slice(a);
        return Ok(());
    }
    if t.abs() > T::from_f64(FAR_T) {
        // the far form, as in `Quat::slerp` (the weights form is NaN at t = 1.7e308)
        far_slerp(a, b, t, out);
        return Ok(());
    }
    let (w0, w1) = slerp_weights(theta, t);
    for k in 0..n {
        out[k] = w0 * a[k] + w1 * b[k];
    }
    Ok(())
}
