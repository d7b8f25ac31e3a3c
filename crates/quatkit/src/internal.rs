//! Entry points for the Python bindings (`crates/quatkit-py`) and the crate's own tests:
//! **unstable**, outside any compatibility promise, and not meant for Rust users, whose
//! forms are in [`crate::spline::Curve`] (`eval`, `angular_velocity`,
//! `angular_acceleration`).
//!
//! This file provides the one-time evaluation of a [`Piecewise`] with the batch index an
//! error should carry and the derivative order as a number, which the batch evaluator and
//! its tests need and a Rust user does not.
//!
//! ```
//! use quatkit::internal;
//! use quatkit::spline::{Extrapolate, Frame, Piecewise, SegmentKind};
//! use quatkit::Quat;
//! let (a, b) = (Quat::<f64>::IDENTITY, Quat::from_xyzw(0.0, 0.0, 1.0, 0.0));
//! let c = Piecewise::new(vec![0.0, 1.0], SegmentKind::Slerp, vec![[a, b, a, b]], vec![]).unwrap();
//! assert_eq!(internal::eval_one(&c, 2.0, Extrapolate::Error, 7).unwrap_err().index(), Some(7));
//! let w = internal::eval_angular_one(&c, 0.5, 1, Frame::Body, Extrapolate::Error, 0).unwrap();
//! assert!((w.z - std::f64::consts::PI).abs() < 1e-15);
//! ```

use crate::error::Result;
use crate::quat::Quat;
use crate::real::Real;
use crate::spline::{Extrapolate, Frame, Piecewise};
use crate::vec3::Vec3;

/// The rotation of `curve` at `t`; errors name element `index` of a batch.
///
/// # Errors
/// A non-finite `t`; `t` outside the knots with [`Extrapolate::Error`].
///
/// ```
/// use quatkit::{internal, spline::{Extrapolate, Piecewise, SegmentKind}, Quat};
/// let a = Quat::<f64>::IDENTITY;
/// let c = Piecewise::new(vec![0.0, 1.0], SegmentKind::Slerp, vec![[a, a, a, a]], vec![]).unwrap();
/// assert_eq!(internal::eval_one(&c, 0.5, Extrapolate::Clamp, 0).unwrap(), a);
/// ```
pub fn eval_one<T: Real>(curve: &Piecewise<T>, t: T, mode: Extrapolate, index: usize) -> Result<Quat<T>> {
    curve.eval_one(t, mode, index)
}

/// The angular velocity (`order` 1) or acceleration (`order` 2, any other value is treated
/// as 2) of `curve` at `t` in `frame`; errors name element `index` of a batch.
///
/// # Errors
/// As [`eval_one`].
///
/// ```
/// use quatkit::{internal, spline::{Extrapolate, Frame, Piecewise, SegmentKind}, Quat};
/// let a = Quat::<f64>::IDENTITY;
/// let c = Piecewise::new(vec![0.0, 1.0], SegmentKind::Slerp, vec![[a, a, a, a]], vec![]).unwrap();
/// assert!(internal::eval_angular_one(&c, f64::NAN, 1, Frame::World, Extrapolate::Clamp, 3).is_err());
/// ```
pub fn eval_angular_one<T: Real>(
    curve: &Piecewise<T>,
    t: T,
    order: u8,
    frame: Frame,
    mode: Extrapolate,
    index: usize,
) -> Result<Vec3<T>> {
    curve.eval_angular_one(t, order, frame, mode, index)
}
