//! Batch interpolation between pairs of quaternions with per-element parameters.
//!
//! This file provides `slerp`, `slerp_long`, `nlerp` and `lerp`; each of `q0`, `q1` and
//! `t` may hold one element (broadcast) or `n`.

use super::{broadcast, check_finite, check_out, count};
use crate::error::Result;
use crate::quat::Quat;
use crate::real::Real;

fn interp3<T: Real>(
    q0: &[T],
    q1: &[T],
    t: &[T],
    out: &mut [T],
    f: impl Fn(Quat<T>, Quat<T>, T) -> Quat<T>,
) -> Result<()> {
    check_finite("t", t, 1)?;
    let (n, [s0, s1, st]) = broadcast([count("q0", q0.len(), 4)?, count("q1", q1.len(), 4)?, t.len()])?;
    check_out(out.len(), n, 4)?;
    for (i, o) in out.chunks_exact_mut(4).enumerate() {
        f(Quat::load(&q0[4 * s0 * i..]), Quat::load(&q1[4 * s1 * i..]), t[st * i]).store(o);
    }
    Ok(())
}

/// Shortest-arc slerp between unit quaternions (see [`Quat::slerp`]).
///
/// ```
/// let q0 = [0.0f64, 0.0, 0.0, 1.0];
/// let q1 = [1.0f64, 0.0, 0.0, 0.0];
/// let mut out = [0.0; 8];
/// quatkit::batch::slerp(&q0, &q1, &[0.0, 1.0], &mut out).unwrap();
/// assert_eq!(out, [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]);
/// ```
pub fn slerp<T: Real>(q0: &[T], q1: &[T], t: &[T], out: &mut [T]) -> Result<()> {
    interp3(q0, q1, t, out, |a, b, t| a.slerp(b, t))
}

/// Slerp along the arc as given, without the hemisphere flip (see [`Quat::slerp_long`]).
pub fn slerp_long<T: Real>(q0: &[T], q1: &[T], t: &[T], out: &mut [T]) -> Result<()> {
    interp3(q0, q1, t, out, |a, b, t| a.slerp_long(b, t))
}

/// Normalized lerp along the shorter arc (see [`Quat::nlerp`]).
pub fn nlerp<T: Real>(q0: &[T], q1: &[T], t: &[T], out: &mut [T]) -> Result<()> {
    interp3(q0, q1, t, out, |a, b, t| a.nlerp(b, t))
}

/// Component-wise lerp, not normalized (see [`Quat::lerp`]).
pub fn lerp<T: Real>(q0: &[T], q1: &[T], t: &[T], out: &mut [T]) -> Result<()> {
    interp3(q0, q1, t, out, |a, b, t| a.lerp(b, t))
}

/// Slerp of unit vectors of dimension `dim` (see [`crate::slerp_nd`]), with `a`, `b`, `t`
/// each one element (broadcast) or `n`. Errors on antiparallel pairs and non-finite input.
pub fn slerp_nd<T: Real>(a: &[T], b: &[T], t: &[T], dim: usize, out: &mut [T]) -> Result<()> {
    if dim == 0 {
        return Err(crate::Error::Domain { message: "vectors must have at least one component", index: 0 });
    }
    check_finite("a", a, dim)?;
    check_finite("b", b, dim)?;
    check_finite("t", t, 1)?;
    let (n, [sa, sb, st]) = broadcast([count("a", a.len(), dim)?, count("b", b.len(), dim)?, t.len()])?;
    check_out(out.len(), n, dim)?;
    for (i, o) in out.chunks_exact_mut(dim).enumerate() {
        crate::slerp_nd(&a[dim * sa * i..][..dim], &b[dim * sb * i..][..dim], t[st * i], o).map_err(|e| e.at(i))?;
    }
    Ok(())
}
