//! 3×3 matrices, stored row-major to match numpy's C order.
//!
//! This file provides [`Mat3`] (products, transpose, determinant, orthogonality error) and
//! [`Mat4`] for homogeneous transforms, with an explicit column-major export for OpenGL.

use crate::real::Real;
use crate::vec3::Vec3;
use core::ops::Mul;

/// A 3×3 matrix; `m[r][c]` is row `r`, column `c`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[repr(C)]
pub struct Mat3<T> {
    /// Rows.
    pub m: [[T; 3]; 3],
}

impl<T: Real> Mat3<T> {
    /// The identity matrix.
    pub const IDENTITY: Self =
        Self { m: [[T::ONE, T::ZERO, T::ZERO], [T::ZERO, T::ONE, T::ZERO], [T::ZERO, T::ZERO, T::ONE]] };

    /// From rows.
    #[inline]
    #[must_use]
    pub const fn from_rows(m: [[T; 3]; 3]) -> Self {
        Self { m }
    }
    /// From nine scalars in row-major (C) order.
    #[inline]
    #[must_use]
    pub fn from_row_major(s: &[T; 9]) -> Self {
        Self { m: [[s[0], s[1], s[2]], [s[3], s[4], s[5]], [s[6], s[7], s[8]]] }
    }
    /// Reads nine scalars from the front of a slice (the caller checks the length).
    #[inline]
    #[must_use]
    pub(crate) fn load(s: &[T]) -> Self {
        Self { m: [[s[0], s[1], s[2]], [s[3], s[4], s[5]], [s[6], s[7], s[8]]] }
    }
    /// Writes nine scalars, row-major, to the front of a slice.
    #[inline]
    pub(crate) fn store(&self, s: &mut [T]) {
        for r in 0..3 {
            for c in 0..3 {
                s[3 * r + c] = self.m[r][c];
            }
        }
    }
    /// Nine scalars in row-major order.
    #[inline]
    #[must_use]
    pub fn to_row_major(&self) -> [T; 9] {
        let mut out = [T::ZERO; 9];
        self.store(&mut out);
        out
    }
    /// Transpose.
    #[inline]
    #[must_use]
    pub fn transpose(&self) -> Self {
        let m = &self.m;
        Self { m: [[m[0][0], m[1][0], m[2][0]], [m[0][1], m[1][1], m[2][1]], [m[0][2], m[1][2], m[2][2]]] }
    }
    /// Determinant (cofactor expansion along the first row).
    #[inline]
    #[must_use]
    pub fn determinant(&self) -> T {
        let m = &self.m;
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    }
    /// Trace.
    #[inline]
    #[must_use]
    pub fn trace(&self) -> T {
        self.m[0][0] + self.m[1][1] + self.m[2][2]
    }
    /// Matrix–vector product `M·v`.
    #[inline]
    #[must_use]
    pub fn mul_vec3(&self, v: Vec3<T>) -> Vec3<T> {
        let m = &self.m;
        Vec3::new(
            m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
        )
    }
    /// `true` if every entry is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.m.iter().all(|r| r.iter().all(|v| v.is_finite()))
    }
    /// Largest absolute entry of `M·Mᵀ − I`: how far the matrix is from orthogonal.
    #[inline]
    #[must_use]
    pub fn orthogonality_error(&self) -> T {
        let mut worst = T::ZERO;
        for r in 0..3 {
            for c in 0..3 {
                let mut g = T::ZERO;
                for k in 0..3 {
                    g += self.m[r][k] * self.m[c][k];
                }
                let target = if r == c { T::ONE } else { T::ZERO };
                worst = worst.max((g - target).abs());
            }
        }
        worst
    }
}

impl<T: Real> Mul for Mat3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut m = [[T::ZERO; 3]; 3];
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] = self.m[r][0] * o.m[0][c] + self.m[r][1] * o.m[1][c] + self.m[r][2] * o.m[2][c];
            }
        }
        Self { m }
    }
}

impl<T: Real> Mul<Vec3<T>> for Mat3<T> {
    type Output = Vec3<T>;
    #[inline]
    fn mul(self, v: Vec3<T>) -> Vec3<T> {
        self.mul_vec3(v)
    }
}

/// A 4×4 homogeneous matrix, row-major; `m[r][c]`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[repr(C)]
pub struct Mat4<T> {
    /// Rows.
    pub m: [[T; 4]; 4],
}

impl<T: Real> Mat4<T> {
    /// The homogeneous matrix of a linear map `a` and translation `t`:
    /// `[[a, t], [0, 0, 0, 1]]`.
    #[inline]
    #[must_use]
    pub fn from_mat3_translation(a: &Mat3<T>, t: Vec3<T>) -> Self {
        let z = T::ZERO;
        let tv = t.to_array();
        let mut m = [[z; 4]; 4];
        for r in 0..3 {
            m[r][..3].copy_from_slice(&a.m[r]);
            m[r][3] = tv[r];
        }
        m[3][3] = T::ONE;
        Self { m }
    }
    /// Sixteen scalars in row-major (C, numpy) order.
    #[inline]
    #[must_use]
    pub fn to_row_major(&self) -> [T; 16] {
        let mut out = [T::ZERO; 16];
        for r in 0..4 {
            out[4 * r..4 * r + 4].copy_from_slice(&self.m[r]);
        }
        out
    }
    /// Sixteen scalars in column-major order, the layout `glUniformMatrix4fv(..., GL_FALSE, ..)`
    /// expects (the translation ends up in elements 12, 13, 14).
    #[inline]
    #[must_use]
    pub fn to_cols_array_opengl(&self) -> [T; 16] {
        let mut out = [T::ZERO; 16];
        for c in 0..4 {
            for r in 0..4 {
                out[4 * c + r] = self.m[r][c];
            }
        }
        out
    }
}
