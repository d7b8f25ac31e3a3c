//! Kernels over slices: the layer the Python bindings call.
//!
//! Every kernel takes flat, contiguous slices of `f32` or `f64` (quaternions as 4 scalars
//! `[x, y, z, w]`, vectors as 3, matrices as 9 row-major, ...) and an output slice, checks
//! the lengths, and returns `Err` rather than panicking on anything a caller can get wrong.
//! Binary operations pair elements one-to-one or broadcast a single element against many.
//!
//! Kernels that build rotations from user data (`normalize`, `from_matrix`, `from_rotvec`,
//! `from_euler`, `from_mrp`, `rotate`, ...) validate it and report the first bad element's
//! index; kernels on rotations the library made itself trust them.
//!
//! The loop bodies are the scalar `Quat` methods, so batch and scalar results are
//! identical; a later SIMD or threaded version replaces the loops here without touching
//! callers.
//!
//! This module provides:
//! - `algebra.rs`: compose, conjugate, inverse, normalize, canonical, magnitude,
//!   angle_between, exp, ln, powf, rotation power, norms;
//! - `rotate.rs`: rotating vectors;
//! - `convert.rs`: matrices (3×3, 4×4), rotation vectors, MRPs, Euler and Davenport angles;
//! - `interp.rs`: slerp, nlerp and lerp with per-element `t`;
//! - `stats.rs`: chordal mean, reduction by symmetry groups, vector alignment (Wahba);
//! - `matrix.rs`: polar decomposition, nearest rotations, affine decomposition.

mod algebra;
mod convert;
mod interp;
mod matrix;
mod rotate;
mod stats;

pub use algebra::*;
pub use convert::*;
pub use interp::*;
pub use matrix::*;
pub use rotate::*;
pub use stats::*;

use crate::error::{Error, Result};

/// Number of elements of `width` scalars in `s`, or a length error.
#[inline]
pub(crate) fn count(what: &'static str, s: usize, width: usize) -> Result<usize> {
    if s % width == 0 {
        Ok(s / width)
    } else {
        Err(Error::Length { what, expected: (s / width + 1) * width, got: s })
    }
}

/// The broadcast element count of operands with `counts` elements each (each must be the
/// common count or 1), and the per-operand stride multiplier (0 for a broadcast single).
#[inline]
pub(crate) fn broadcast<const K: usize>(counts: [usize; K]) -> Result<(usize, [usize; K])> {
    let n = counts.iter().copied().fold(1usize, |acc, c| if c != 1 { c } else { acc });
    let n = if counts.contains(&0) { 0 } else { n };
    let mut strides = [0usize; K];
    for (k, &c) in counts.iter().enumerate() {
        if c != n && c != 1 {
            return Err(Error::Broadcast { left: counts[0], right: c });
        }
        strides[k] = usize::from(c != 1);
    }
    Ok((n, strides))
}

/// Checks that `out` holds exactly `n` elements of `width` scalars.
#[inline]
pub(crate) fn check_out(out: usize, n: usize, width: usize) -> Result<()> {
    if out == n * width {
        Ok(())
    } else {
        Err(Error::Length { what: "out", expected: n * width, got: out })
    }
}

/// Applies `f` to each element of `input` (width `wi`) writing `out` (width `wo`).
#[inline]
pub(crate) fn map<T: Copy, F>(input: &[T], wi: usize, out: &mut [T], wo: usize, mut f: F) -> Result<()>
where
    F: FnMut(usize, &[T], &mut [T]) -> Result<()>,
{
    let n = count("input", input.len(), wi)?;
    check_out(out.len(), n, wo)?;
    for (i, (x, y)) in input.chunks_exact(wi).zip(out.chunks_exact_mut(wo)).enumerate() {
        f(i, x, y)?;
    }
    Ok(())
}

/// Applies `f` to paired (or broadcast) elements of `a` (width `wa`) and `b` (width `wb`).
#[inline]
pub(crate) fn zip2<T: Copy, F>(a: &[T], wa: usize, b: &[T], wb: usize, out: &mut [T], wo: usize, mut f: F) -> Result<()>
where
    F: FnMut(usize, &[T], &[T], &mut [T]) -> Result<()>,
{
    let (n, [sa, sb]) = broadcast([count("a", a.len(), wa)?, count("b", b.len(), wb)?])?;
    check_out(out.len(), n, wo)?;
    for (i, y) in out.chunks_exact_mut(wo).enumerate() {
        let (ia, ib) = (i * sa * wa, i * sb * wb);
        f(i, &a[ia..ia + wa], &b[ib..ib + wb], y)?;
    }
    Ok(())
}

/// Checks every scalar of `s` is finite; the error names the element of width `width`.
#[inline]
pub(crate) fn check_finite<T: crate::Real>(what: &'static str, s: &[T], width: usize) -> Result<()> {
    match s.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(p) => Err(Error::NonFinite { what, index: p / width }),
    }
}
