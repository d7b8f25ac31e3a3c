//! The quaternion type [`Quat`].
//!
//! This file provides the struct, its storage accessors and the module map:
//! - `construction.rs`: identity, from components, axis-angle, rotation vectors, rotation
//!   arcs, matrices (Shepperd/Markley and nearest rotation), MRPs;
//! - `conversion.rs`: to axis-angle, rotation vectors, 3×3 and 4×4 matrices, MRPs;
//! - `algebra.rs`: conjugate, inverse, norm, dot, exp, ln, powf, angles, rotating vectors;
//! - `ops.rs`: the operator traits (`*` is the Hamilton product);
//! - `interpolation.rs`: lerp, nlerp, slerp (short and long arc).
//!
//! Euler and Davenport angles live in `crate::euler`.

mod algebra;
mod construction;
mod conversion;
pub(crate) mod interpolation;
mod ops;

pub(crate) use conversion::matrix_entries;

use crate::real::Real;
use crate::vec3::Vec3;

/// A quaternion `x·i + y·j + z·k + w`, stored scalar-last as `[x, y, z, w]`.
///
/// Unit quaternions represent rotations (the lecture's `q = (v·sin(θ/2), cos(θ/2))`); `q`
/// and `-q` are the same rotation. General (non-unit) quaternions are supported by the
/// algebra (`+`, `*`, `inverse`, `exp`, `ln`).
///
/// ```
/// use quatkit::Quat;
/// let q = Quat::from_xyzw(0.0f64, 0.0, 0.0, 1.0);
/// assert_eq!(q, Quat::IDENTITY);
/// assert_eq!(q.to_array(), [0.0, 0.0, 0.0, 1.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub struct Quat<T> {
    /// i component
    pub x: T,
    /// j component
    pub y: T,
    /// k component
    pub z: T,
    /// scalar (real) part
    pub w: T,
}

impl<T: Real> Quat<T> {
    /// The vector (imaginary) part `(x, y, z)`.
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// assert_eq!(Quat::from_xyzw(1.0f64, 2.0, 3.0, 4.0).vector(), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn vector(self) -> Vec3<T> {
        Vec3::new(self.x, self.y, self.z)
    }
    /// The scalar (real) part `w`.
    ///
    /// ```
    /// use quatkit::Quat;
    /// assert_eq!(Quat::from_xyzw(1.0f64, 2.0, 3.0, 4.0).scalar(), 4.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn scalar(self) -> T {
        self.w
    }
    /// Builds from a vector part and a scalar part.
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// assert_eq!(Quat::from_vector_scalar(Vec3::new(1.0f64, 2.0, 3.0), 4.0), Quat::from_xyzw(1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn from_vector_scalar(v: Vec3<T>, w: T) -> Self {
        Self { x: v.x, y: v.y, z: v.z, w }
    }
    /// `[x, y, z, w]`.
    ///
    /// ```
    /// use quatkit::Quat;
    /// assert_eq!(Quat::from_xyzw(1.0f64, 2.0, 3.0, 4.0).to_array(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_array(self) -> [T; 4] {
        [self.x, self.y, self.z, self.w]
    }
    /// `true` if all four components are finite.
    ///
    /// ```
    /// use quatkit::Quat;
    /// assert!(Quat::<f64>::IDENTITY.is_finite());
    /// assert!(!Quat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0).is_finite());
    /// ```
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite() && self.w.is_finite()
    }
    /// Reads `[x, y, z, w]` from the front of a slice (the caller checks the length).
    #[inline]
    #[must_use]
    pub(crate) fn load(s: &[T]) -> Self {
        Self { x: s[0], y: s[1], z: s[2], w: s[3] }
    }
    /// Writes `[x, y, z, w]` to the front of a slice.
    #[inline]
    pub(crate) fn store(self, s: &mut [T]) {
        s[0] = self.x;
        s[1] = self.y;
        s[2] = self.z;
        s[3] = self.w;
    }
}
