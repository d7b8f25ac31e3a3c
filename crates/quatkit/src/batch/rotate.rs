//! Rotating vectors in bulk.
//!
//! This file provides [`rotate`]: `out[i] = q[i]·v[i]·q[i]⁻¹` (or by the inverse rotation),
//! with either operand broadcast.

use super::check_finite;
use crate::error::Result;
use crate::quat::Quat;
use crate::real::Real;
use crate::vec3::Vec3;

/// Rotates vectors `v` (3 scalars each) by unit quaternions `q` (4 each); `inverse`
/// applies the inverse rotations. Errors on non-finite vectors.
///
/// ```
/// let q = [0.0f64, 0.0, std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2];
/// let mut out = [0.0; 3];
/// quatkit::batch::rotate(&q, &[1.0, 0.0, 0.0], false, &mut out).unwrap();
/// assert!((out[1] - 1.0).abs() < 1e-15);
/// ```
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`](crate::Error::Length),
/// [`Error::Broadcast`](crate::Error::Broadcast), [`Error::NonFinite`](crate::Error::NonFinite) or
/// [`Error::Overflow`](crate::Error::Overflow).
pub fn rotate<T: Real>(q: &[T], v: &[T], inverse: bool, out: &mut [T]) -> Result<()> {
    check_finite("vectors", v, 3)?;
    super::zip2_blocks(
        q,
        4,
        v,
        3,
        out,
        3,
        |_, a, b, o| {
            let q = Quat::load(a);
            let q = if inverse { q.conjugate() } else { q };
            q.mul_vec3(Vec3::load(b)).store(o);
            Ok(())
        },
        |q, v, strides, start, rows| super::streaming::rotate_rows(q, v, strides, inverse, start, rows),
    )
}
