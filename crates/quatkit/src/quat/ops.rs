//! Operator traits for [`Quat`].
//!
//! This file provides `*` (Hamilton product; `q1 * q0` applies `q0` first), `+`, `-`,
//! unary `-`, and multiplication/division by a scalar; `q * v` (rotating a [`Vec3`]); the
//! assigning forms (`*=`, `+=`, `-=`, and by a scalar); `Sum` and `Product` over iterators;
//! `Default` (the identity, as glam's); `Display`; and `From` conversions to and from
//! `[x, y, z, w]` arrays.

use super::Quat;
use crate::real::Real;
use crate::vec3::Vec3;
use core::iter::{Product, Sum};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

impl<T: Real> Mul for Quat<T> {
    type Output = Self;
    /// Hamilton product `self·rhs` (`i·j = k`).
    ///
    /// ```
    /// use quatkit::Quat;
    /// let i = Quat::from_xyzw(1.0f64, 0.0, 0.0, 0.0);
    /// let j = Quat::from_xyzw(0.0, 1.0, 0.0, 0.0);
    /// assert_eq!(i * j, Quat::from_xyzw(0.0, 0.0, 1.0, 0.0));
    /// ```
    #[inline]
    fn mul(self, r: Self) -> Self {
        let p = self;
        Self {
            x: p.w * r.x + p.x * r.w + (p.y * r.z - p.z * r.y),
            y: p.w * r.y + p.y * r.w + (p.z * r.x - p.x * r.z),
            z: p.w * r.z + p.z * r.w + (p.x * r.y - p.y * r.x),
            w: p.w * r.w - (p.x * r.x + p.y * r.y + p.z * r.z),
        }
    }
}

impl<T: Real> Add for Quat<T> {
    type Output = Self;
    #[inline]
    fn add(self, r: Self) -> Self {
        Self { x: self.x + r.x, y: self.y + r.y, z: self.z + r.z, w: self.w + r.w }
    }
}

impl<T: Real> Sub for Quat<T> {
    type Output = Self;
    #[inline]
    fn sub(self, r: Self) -> Self {
        Self { x: self.x - r.x, y: self.y - r.y, z: self.z - r.z, w: self.w - r.w }
    }
}

impl<T: Real> Neg for Quat<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { x: -self.x, y: -self.y, z: -self.z, w: -self.w }
    }
}

impl<T: Real> Mul<T> for Quat<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self { x: self.x * s, y: self.y * s, z: self.z * s, w: self.w * s }
    }
}

impl<T: Real> Div<T> for Quat<T> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        Self { x: self.x / s, y: self.y / s, z: self.z / s, w: self.w / s }
    }
}

impl<T: Real> Mul<Vec3<T>> for Quat<T> {
    type Output = Vec3<T>;
    /// `q * v` rotates `v` by `q`: the same as [`Quat::mul_vec3`].
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// let q = Quat::from_axis_angle(Vec3::Z, std::f64::consts::FRAC_PI_2);
    /// assert!((q * Vec3::X - Vec3::Y).length() < 1e-15);
    /// ```
    #[inline]
    fn mul(self, v: Vec3<T>) -> Vec3<T> {
        self.mul_vec3(v)
    }
}

impl<T: Real> MulAssign for Quat<T> {
    /// `q *= r` is `q = q * r` (`r` applied first, then the old `q`).
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// let (a, b) = (Quat::from_axis_angle(Vec3::X, 0.3f64), Quat::from_axis_angle(Vec3::Y, 0.2));
    /// let mut q = a;
    /// q *= b;
    /// assert_eq!(q, a * b);
    /// ```
    #[inline]
    fn mul_assign(&mut self, r: Self) {
        *self = *self * r;
    }
}

impl<T: Real> MulAssign<T> for Quat<T> {
    /// Scales every component.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let mut q = Quat::from_xyzw(1.0f64, 2.0, 3.0, 4.0);
    /// q *= 0.5;
    /// assert_eq!(q.to_array(), [0.5, 1.0, 1.5, 2.0]);
    /// ```
    #[inline]
    fn mul_assign(&mut self, s: T) {
        *self = *self * s;
    }
}

impl<T: Real> DivAssign<T> for Quat<T> {
    /// Divides every component.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let mut q = Quat::from_xyzw(1.0f64, 2.0, 3.0, 4.0);
    /// q /= 2.0;
    /// assert_eq!(q.to_array(), [0.5, 1.0, 1.5, 2.0]);
    /// ```
    #[inline]
    fn div_assign(&mut self, s: T) {
        *self = *self / s;
    }
}

impl<T: Real> AddAssign for Quat<T> {
    /// Component-wise sum.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let mut q = Quat::<f64>::IDENTITY;
    /// q += Quat::from_xyzw(1.0, 0.0, 0.0, 0.0);
    /// assert_eq!(q.to_array(), [1.0, 0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    fn add_assign(&mut self, r: Self) {
        *self = *self + r;
    }
}

impl<T: Real> SubAssign for Quat<T> {
    /// Component-wise difference.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let mut q = Quat::<f64>::IDENTITY;
    /// q -= Quat::IDENTITY;
    /// assert_eq!(q.to_array(), [0.0; 4]);
    /// ```
    #[inline]
    fn sub_assign(&mut self, r: Self) {
        *self = *self - r;
    }
}

impl<T: Real> Default for Quat<T> {
    /// The identity rotation, as glam's `Quat::default()` (not the zero quaternion).
    ///
    /// ```
    /// use quatkit::Quat;
    /// assert_eq!(Quat::<f32>::default(), Quat::IDENTITY);
    /// ```
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl<T: Real> Sum for Quat<T> {
    /// The component-wise sum; zero for no items.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let s: Quat<f64> = [Quat::IDENTITY, Quat::from_xyzw(1.0, 0.0, 0.0, 1.0)].into_iter().sum();
    /// assert_eq!(s.to_array(), [1.0, 0.0, 0.0, 2.0]);
    /// ```
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::from_xyzw(T::ZERO, T::ZERO, T::ZERO, T::ZERO), |a, b| a + b)
    }
}

impl<'a, T: Real> Sum<&'a Quat<T>> for Quat<T> {
    /// The component-wise sum of borrowed quaternions.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let keys = vec![Quat::<f64>::IDENTITY; 3];
    /// assert_eq!(keys.iter().sum::<Quat<f64>>().w, 3.0);
    /// ```
    fn sum<I: Iterator<Item = &'a Self>>(iter: I) -> Self {
        iter.copied().sum()
    }
}

impl<T: Real> Product for Quat<T> {
    /// The Hamilton product in iteration order, `q0 * q1 * ...` (so the last item is applied
    /// first); the identity for no items.
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// let (a, b) = (Quat::from_axis_angle(Vec3::X, 0.3f64), Quat::from_axis_angle(Vec3::Y, 0.2));
    /// assert_eq!([a, b].into_iter().product::<Quat<f64>>(), a * b);
    /// assert_eq!(std::iter::empty::<Quat<f64>>().product::<Quat<f64>>(), Quat::IDENTITY);
    /// ```
    fn product<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::IDENTITY, |a, b| a * b)
    }
}

impl<'a, T: Real> Product<&'a Quat<T>> for Quat<T> {
    /// The Hamilton product of borrowed quaternions in iteration order.
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// let steps = vec![Quat::from_axis_angle(Vec3::Z, 0.25f64); 4];
    /// let q: Quat<f64> = steps.iter().product();
    /// assert!(q.angle_between(Quat::from_axis_angle(Vec3::Z, 1.0)) < 1e-15);
    /// ```
    fn product<I: Iterator<Item = &'a Self>>(iter: I) -> Self {
        iter.copied().product()
    }
}

impl<T: Real> From<[T; 4]> for Quat<T> {
    /// From `[x, y, z, w]` (scalar last, as [`Quat::from_array`]).
    ///
    /// ```
    /// use quatkit::Quat;
    /// let q: Quat<f64> = [0.0, 0.0, 0.0, 1.0].into();
    /// assert_eq!(q, Quat::IDENTITY);
    /// ```
    #[inline]
    fn from(a: [T; 4]) -> Self {
        Self::from_array(a)
    }
}

impl<T: Real> From<Quat<T>> for [T; 4] {
    /// To `[x, y, z, w]` (as [`Quat::to_array`]).
    ///
    /// ```
    /// use quatkit::Quat;
    /// let a: [f32; 4] = Quat::<f32>::IDENTITY.into();
    /// assert_eq!(a, [0.0, 0.0, 0.0, 1.0]);
    /// ```
    #[inline]
    fn from(q: Quat<T>) -> Self {
        q.to_array()
    }
}

impl<T: Real> core::fmt::Display for Quat<T> {
    /// `[x, y, z, w]`, each component formatted with the given precision and width, if any.
    ///
    /// ```
    /// use quatkit::Quat;
    /// let q = Quat::from_xyzw(0.0f64, 0.0, 0.6, 0.8);
    /// assert_eq!(q.to_string(), "[0, 0, 0.6, 0.8]");
    /// assert_eq!(format!("{q:.2}"), "[0.00, 0.00, 0.60, 0.80]");
    /// ```
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("[")?;
        for (k, c) in self.to_array().iter().enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            core::fmt::Display::fmt(c, f)?;
        }
        f.write_str("]")
    }
}
