//! The batch kernels for Rust callers whose data is not flat: the same functions as
//! [`crate::batch`], with every slice argument any [`AsScalars`] (`&[Quat<T>]`,
//! `&[Vec3<T>]`, `&[[T; N]]`, `Vec`s and arrays of them, or flat `&[T]`) and the output
//! any [`AsScalarsMut`]. Each function converts (zero-copy where the layout allows, see
//! [`crate::slices`]) and calls the flat kernel of the same name, so results, errors and
//! the thread setting are the flat kernel's.
//!
//! ```
//! use quatkit::batch::typed as batch;
//! use quatkit::{EulerRot, Quat, Vec3};
//! let mut qs = vec![Quat::IDENTITY; 2];
//! batch::from_euler(&[[0.5f64, 0.0, 0.0], [1.0, 0.0, 0.0]], EulerRot::ZYX, &mut qs).unwrap();
//! let mut m = vec![[0.0; 9]; 2];
//! batch::to_matrix(&qs, &mut m).unwrap();
//! assert!((m[1][0] - 1.0f64.cos()).abs() < 1e-15);
//! let mut back = vec![Quat::IDENTITY; 2];
//! batch::compose(&qs, &[qs[0].conjugate()], &mut back).unwrap();
//! assert!(back[1].angle_between(Quat::from_axis_angle(Vec3::Z, 0.5)) < 1e-15);
//! ```

use crate::error::Result;
use crate::euler::EulerRot;
use crate::real::Real;
use crate::slices::{AsScalars, AsScalarsMut};

macro_rules! unary {
    ($($(#[$doc:meta])* $name:ident;)*) => {$(
        $(#[$doc])*
        ///
        /// # Errors
        #[doc = concat!("Those of the flat [`crate::batch::", stringify!($name), "`].")]
        pub fn $name<T: Real>(q: &(impl AsScalars<T> + ?Sized), out: &mut (impl AsScalarsMut<T> + ?Sized)) -> Result<()> {
            let q = q.as_scalars();
            out.with_scalars_mut(|o| super::$name(&q, o))
        }
    )*};
}

unary! {
    /// Conjugates (see [`crate::batch::conjugate`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat};
    /// let mut out = [Quat::IDENTITY];
    /// typed::conjugate(&[Quat::from_xyzw(1.0f64, 0.0, 0.0, 0.0)], &mut out).unwrap();
    /// assert_eq!(out[0].x, -1.0);
    /// ```
    conjugate;
    /// Inverses (see [`crate::batch::inverse`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat};
    /// let mut out = [Quat::IDENTITY];
    /// typed::inverse(&[Quat::from_xyzw(0.0f64, 0.0, 0.0, 2.0)], &mut out).unwrap();
    /// assert_eq!(out[0].w, 0.5);
    /// ```
    inverse;
    /// Unit quaternions (see [`crate::batch::normalize`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat};
    /// let mut out = vec![Quat::IDENTITY; 1];
    /// typed::normalize(&[[0.0f32, 0.0, 0.0, 3.0]], &mut out).unwrap();
    /// assert_eq!(out[0], Quat::IDENTITY);
    /// ```
    normalize;
    /// The `w > 0` representatives (see [`crate::batch::canonical`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat};
    /// let mut out = [Quat::IDENTITY];
    /// typed::canonical(&[-Quat::<f64>::IDENTITY], &mut out).unwrap();
    /// assert_eq!(out[0], Quat::IDENTITY);
    /// ```
    canonical;
    /// Rotation matrices, 9 row-major scalars each (see [`crate::batch::to_matrix`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat};
    /// let mut m = [[0.0f64; 9]];
    /// typed::to_matrix(&[Quat::IDENTITY], &mut m).unwrap();
    /// assert_eq!(m[0][4], 1.0);
    /// ```
    to_matrix;
    /// Rotation vectors (see [`crate::batch::to_rotvec`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat, Vec3};
    /// let mut r = [Vec3::ZERO];
    /// typed::to_rotvec(&[Quat::from_axis_angle(Vec3::Y, 0.5f64)], &mut r).unwrap();
    /// assert!((r[0] - Vec3::new(0.0, 0.5, 0.0)).length() < 1e-16);
    /// ```
    to_rotvec;
    /// Quaternions of rotation vectors (see [`crate::batch::from_rotvec`]).
    ///
    /// ```
    /// use quatkit::{batch::typed, Quat, Vec3};
    /// let mut q = [Quat::IDENTITY];
    /// typed::from_rotvec(&[Vec3::new(0.0, 0.5f64, 0.0)], &mut q).unwrap();
    /// assert!(q[0].angle_between(Quat::from_axis_angle(Vec3::Y, 0.5)) < 1e-16);
    /// ```
    from_rotvec;
}

/// Hamilton products `a[i]·b[i]`, either side broadcast (see [`crate::batch::compose`]).
///
/// # Errors
/// Those of the flat [`crate::batch::compose`].
///
/// ```
/// use quatkit::{batch::typed, Quat, Vec3};
/// let a = vec![Quat::from_axis_angle(Vec3::Z, 0.25f64); 4];
/// let mut out = vec![Quat::IDENTITY; 4];
/// typed::compose(&a, &a, &mut out).unwrap();
/// assert!((out[3].angle() - 0.5).abs() < 1e-15);
/// ```
pub fn compose<T: Real>(
    a: &(impl AsScalars<T> + ?Sized),
    b: &(impl AsScalars<T> + ?Sized),
    out: &mut (impl AsScalarsMut<T> + ?Sized),
) -> Result<()> {
    let (a, b) = (a.as_scalars(), b.as_scalars());
    out.with_scalars_mut(|o| super::compose(&a, &b, o))
}

/// Rotated vectors (see [`crate::batch::rotate`]).
///
/// # Errors
/// Those of the flat [`crate::batch::rotate`].
///
/// ```
/// use quatkit::{batch::typed, Quat, Vec3};
/// let mut out = [Vec3::ZERO; 2];
/// typed::rotate(&[Quat::from_axis_angle(Vec3::Z, std::f64::consts::FRAC_PI_2)], &[Vec3::X, Vec3::Y], false, &mut out).unwrap();
/// assert!((out[1] + Vec3::X).length() < 1e-15);
/// ```
pub fn rotate<T: Real>(
    q: &(impl AsScalars<T> + ?Sized),
    v: &(impl AsScalars<T> + ?Sized),
    inverse: bool,
    out: &mut (impl AsScalarsMut<T> + ?Sized),
) -> Result<()> {
    let (q, v) = (q.as_scalars(), v.as_scalars());
    out.with_scalars_mut(|o| super::rotate(&q, &v, inverse, o))
}

/// Slerp from `q0[i]` to `q1[i]` at `t[i]`, any of them broadcast (see [`crate::batch::slerp`]).
///
/// # Errors
/// Those of the flat [`crate::batch::slerp`].
///
/// ```
/// use quatkit::{batch::typed, Quat, Vec3};
/// let mut out = [Quat::IDENTITY; 3];
/// let end = Quat::from_axis_angle(Vec3::X, 1.0f64);
/// typed::slerp(&[Quat::IDENTITY], &[end], &[0.0, 0.5, 1.0], &mut out).unwrap();
/// assert!((out[1].angle() - 0.5).abs() < 1e-15);
/// ```
pub fn slerp<T: Real>(
    q0: &(impl AsScalars<T> + ?Sized),
    q1: &(impl AsScalars<T> + ?Sized),
    t: &[T],
    out: &mut (impl AsScalarsMut<T> + ?Sized),
) -> Result<()> {
    let (q0, q1) = (q0.as_scalars(), q1.as_scalars());
    out.with_scalars_mut(|o| super::slerp(&q0, &q1, t, o))
}

/// Quaternions of Euler angles, 3 per element (see [`crate::batch::from_euler`]).
///
/// # Errors
/// Those of the flat [`crate::batch::from_euler`].
///
/// ```
/// use quatkit::{batch::typed, EulerRot, Quat, Vec3};
/// let mut q = [Quat::IDENTITY];
/// typed::from_euler(&[Vec3::new(0.5f64, 0.0, 0.0)], EulerRot::ZYX, &mut q).unwrap();
/// assert!(q[0].angle_between(Quat::from_axis_angle(Vec3::Z, 0.5)) < 1e-16);
/// ```
pub fn from_euler<T: Real>(
    angles: &(impl AsScalars<T> + ?Sized),
    seq: EulerRot,
    out: &mut (impl AsScalarsMut<T> + ?Sized),
) -> Result<()> {
    let angles = angles.as_scalars();
    out.with_scalars_mut(|o| super::from_euler(&angles, seq, o))
}

/// Euler angles, 3 per element, and the first element at gimbal lock, if any (see
/// [`crate::batch::to_euler`]).
///
/// # Errors
/// Those of the flat [`crate::batch::to_euler`].
///
/// ```
/// use quatkit::{batch::typed, EulerRot, Quat, Vec3};
/// let mut a = [[0.0; 3]];
/// let lock = typed::to_euler(&[Quat::from_axis_angle(Vec3::Z, 0.5f64)], EulerRot::ZYX, &mut a).unwrap();
/// assert!(lock.is_none() && (a[0][0] - 0.5).abs() < 1e-16);
/// ```
pub fn to_euler<T: Real>(
    q: &(impl AsScalars<T> + ?Sized),
    seq: EulerRot,
    out: &mut (impl AsScalarsMut<T> + ?Sized),
) -> Result<Option<usize>> {
    let q = q.as_scalars();
    out.with_scalars_mut(|o| super::to_euler(&q, seq, o))
}

/// The chordal mean of each of `groups` equal groups of rotations, with optional weights
/// (see [`crate::batch::mean`]).
///
/// # Errors
/// Those of the flat [`crate::batch::mean`].
///
/// ```
/// use quatkit::{batch::typed, Quat, Vec3};
/// let q = [Quat::from_axis_angle(Vec3::Z, 0.2f64), Quat::from_axis_angle(Vec3::Z, -0.2)];
/// let mut m = [Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)];
/// typed::mean(&q, None, 1, &mut m).unwrap();
/// assert!(m[0].angle_between(Quat::IDENTITY) < 1e-15);
/// ```
pub fn mean<T: Real>(
    q: &(impl AsScalars<T> + ?Sized),
    weights: Option<&[T]>,
    groups: usize,
    out: &mut (impl AsScalarsMut<T> + ?Sized),
) -> Result<()> {
    let q = q.as_scalars();
    out.with_scalars_mut(|o| super::mean(&q, weights, groups, o))
}
