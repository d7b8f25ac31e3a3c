//! Bézier curves on spheres by De Casteljau's construction with slerp (the lecture's
//! construction slides; Shoemake 1985): repeated slerps between consecutive control points
//! until one point is left. Any degree.
//!
//! This file provides [`bezier`] for unit quaternions (each slerp takes the shorter arc) and
//! [`bezier_nd`] for unit vectors of any dimension (no sign flips; antiparallel neighbours
//! are an error).

use crate::error::{Error, Result};
use crate::quat::Quat;
use crate::real::Real;

/// The point at parameter `u` of the Bézier curve with the given unit-quaternion control
/// points (at least one). `u = 0` and `u = 1` give the first and last control point.
///
/// # Errors
/// [`Error::Domain`] for no control point; [`Error::NonFinite`] for a non-finite `u` or control.
///
/// ```
/// use quatkit::{Quat, Vec3, spline::bezier::bezier};
/// let c = [Quat::IDENTITY, Quat::from_axis_angle(Vec3::Z, 0.5f64), Quat::from_axis_angle(Vec3::Z, 1.0)];
/// // control points on one great circle, evenly spaced: the curve is that slerp
/// assert!(bezier(&c, 0.3).unwrap().angle_between(Quat::from_axis_angle(Vec3::Z, 0.3)) < 1e-15);
/// ```
pub fn bezier<T: Real>(controls: &[Quat<T>], u: T) -> Result<Quat<T>> {
    if controls.is_empty() {
        return Err(Error::Domain { message: "a Bézier curve needs at least one control point", index: None });
    }
    let mut pts = controls.to_vec();
    for level in (1..pts.len()).rev() {
        for i in 0..level {
            pts[i] = pts[i].slerp(pts[i + 1], u);
        }
    }
    Ok(pts[0])
}

/// De Casteljau on unit vectors of dimension `dim`: `controls` holds `k ≥ 1` points
/// (`k·dim` scalars); writes the point at `u` to `out`.
///
/// # Errors
/// [`Error::Domain`] / [`Error::Length`] for no control point, `dim` 0, or `out` not `dim`
/// long; [`Error::NonFinite`] for a non-finite `u` or control.
///
/// ```
/// use quatkit::spline::bezier::bezier_nd;
/// let mut out = [0.0f64; 2];
/// bezier_nd(&[1.0, 0.0, 0.0, 1.0], 2, 0.5, &mut out).unwrap();
/// assert!((out[0] - out[1]).abs() < 1e-16);
/// ```
pub fn bezier_nd<T: Real>(controls: &[T], dim: usize, u: T, out: &mut [T]) -> Result<()> {
    if dim == 0 || controls.is_empty() || !controls.len().is_multiple_of(dim) {
        return Err(Error::Length { what: "controls", expected: dim.max(1), got: controls.len() });
    }
    if out.len() != dim {
        return Err(Error::Length { what: "out", expected: dim, got: out.len() });
    }
    let mut pts = controls.to_vec();
    let k = controls.len() / dim;
    let mut tmp = vec![T::ZERO; dim];
    for level in (1..k).rev() {
        for i in 0..level {
            crate::slerp_nd(&pts[i * dim..(i + 1) * dim], &pts[(i + 1) * dim..(i + 2) * dim], u, &mut tmp)
                .map_err(|e| e.at(i))?;
            pts[i * dim..(i + 1) * dim].copy_from_slice(&tmp);
        }
    }
    out.copy_from_slice(&pts[..dim]);
    Ok(())
}
