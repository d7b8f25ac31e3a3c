//! Operator traits for [`Quat`].
//!
//! This file provides `*` (Hamilton product; `q1 * q0` applies `q0` first), `+`, `-`,
//! unary `-`, and multiplication/division by a scalar.

use super::Quat;
use crate::real::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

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
