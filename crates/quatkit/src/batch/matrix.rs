//! Batch polar decomposition, nearest rotations and affine decomposition.
//!
//! This file provides `polar`, `nearest_rotation`, `decompose_affine` (snuggling each key's
//! stretch rotation towards the previous one) and `compose_affine`.

use super::{check_finite, check_out, count};
use crate::affine::{compose_affine as compose_one, decompose_affine as decompose_one, AffineParts};
use crate::error::{Error, Result};
use crate::mat3::Mat3;
use crate::quat::Quat;
use crate::real::Real;
use crate::vec3::Vec3;

/// Polar decompositions of 3×3 matrices (9 scalars each): `q_out`, `s_out` (9 each) and the
/// Newton iteration count per matrix (0 where the SVD was used); `newton` selects the
/// lecture's scaled iteration instead of the (default, backward stable) SVD.
///
/// # Errors
/// [`Error::Length`] for `m` not a whole number of matrices or an output not one result per matrix;
/// [`Error::NonFinite`] for a NaN or infinity in `m`; [`Error::Overflow`] as [`polar`](crate::polar::polar),
/// at the matrix's index.
///
/// ```
/// // a diagonal stretch with positive entries is its own symmetric factor, Q = I
/// let m = [2.0f64, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 4.0];
/// let (mut q, mut s, mut it) = ([0.0; 9], [0.0; 9], [0]);
/// quatkit::batch::polar(&m, true, false, &mut q, &mut s, &mut it).unwrap();
/// let eye = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// assert!(q.iter().zip(eye).all(|(a, b)| (a - b).abs() < 1e-12));
/// assert!(s.iter().zip(m).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn polar<T: Real>(
    m: &[T],
    rotation_only: bool,
    newton: bool,
    q_out: &mut [T],
    s_out: &mut [T],
    iterations: &mut [usize],
) -> Result<()> {
    let n = count("matrices", m.len(), 9)?;
    check_finite("matrix", m, 9)?;
    check_out(q_out.len(), n, 9)?;
    check_out(s_out.len(), n, 9)?;
    check_out(iterations.len(), n, 1)?;
    for i in 0..n {
        let method = if newton { crate::polar::Method::Newton } else { crate::polar::Method::Svd };
        let p = crate::polar::polar(&Mat3::load(&m[9 * i..]), rotation_only, method).map_err(|e| e.at(i))?;
        p.q.store(&mut q_out[9 * i..]);
        p.s.store(&mut s_out[9 * i..]);
        iterations[i] = p.iterations as usize;
    }
    Ok(())
}

/// The rotation matrices nearest (Frobenius norm) to each matrix: the orthogonal Procrustes
/// solution `U·diag(1, 1, det(U·Vᵀ))·Vᵀ`, via Bar-Itzhack's eigenvector (valid for any
/// determinant). Errors on non-finite and zero matrices.
///
/// # Errors
/// [`Error::Length`] for `m` not a whole number of matrices or `out` not one per matrix; [`Error::NonFinite`]
/// for a NaN or infinity in `m`; [`Error::Domain`] for a zero matrix (it has no nearest rotation).
///
/// ```
/// // twice a quarter turn about z: the nearest rotation drops the scale
/// let m = [0.0f64, -2.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0];
/// let mut out = [0.0; 9];
/// quatkit::batch::nearest_rotation(&m, &mut out).unwrap();
/// let expected = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn nearest_rotation<T: Real>(m: &[T], out: &mut [T]) -> Result<()> {
    let n = count("matrices", m.len(), 9)?;
    check_finite("matrix", m, 9)?;
    check_out(out.len(), n, 9)?;
    for i in 0..n {
        let mi = Mat3::load(&m[9 * i..]);
        if mi.m.iter().flatten().all(|&v| v == T::ZERO) {
            return Err(Error::Domain { message: "the zero matrix has no nearest rotation", index: Some(i) });
        }
        Quat::from_mat3_nearest(&mi).to_mat3().store(&mut out[9 * i..]);
    }
    Ok(())
}

/// Decomposes affine maps `(M, t)` (9 + 3 scalars each) into `A = T·F·R·U·K·Uᵀ`, snuggling
/// each `U` towards the previous one (the first towards the identity), so that a key
/// sequence's stretch rotations stay continuous.
///
/// # Errors
/// [`Error::Length`] for `m` not a whole number of matrices, `t` not one translation per matrix or an output
/// not one result per matrix; the errors of [`decompose_affine`](crate::affine::decompose_affine) for each
/// element, at its index.
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // a quarter turn about z with a translation: no flip, no stretch
/// let m = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// let (mut t, mut f, mut r, mut u, mut k) = ([0.0; 3], [0.0], [0.0; 4], [0.0; 4], [0.0; 3]);
/// quatkit::batch::decompose_affine(&m, &[1.0, 2.0, 3.0], &mut t, &mut f, &mut r, &mut u, &mut k).unwrap();
/// assert_eq!((t, f), ([1.0, 2.0, 3.0], [1.0]));
/// assert!(r.iter().zip([0.0, 0.0, h, h]).all(|(a, b)| (a - b).abs() < 1e-12));
/// assert!(k.iter().all(|s| (s - 1.0).abs() < 1e-12));
/// ```
pub fn decompose_affine<T: Real>(
    m: &[T],
    t: &[T],
    t_out: &mut [T],
    f_out: &mut [T],
    r_out: &mut [T],
    u_out: &mut [T],
    k_out: &mut [T],
) -> Result<()> {
    let n = count("matrices", m.len(), 9)?;
    if count("translations", t.len(), 3)? != n {
        return Err(Error::Length { what: "translations", expected: 3 * n, got: t.len() });
    }
    for (len, w) in [(t_out.len(), 3), (f_out.len(), 1), (r_out.len(), 4), (u_out.len(), 4), (k_out.len(), 3)] {
        check_out(len, n, w)?;
    }
    let mut reference = Quat::IDENTITY;
    for i in 0..n {
        let p = decompose_one(&Mat3::load(&m[9 * i..]), Vec3::load(&t[3 * i..]), reference).map_err(|e| e.at(i))?;
        reference = p.u;
        p.t.store(&mut t_out[3 * i..]);
        f_out[i] = p.f;
        p.r.store(&mut r_out[4 * i..]);
        p.u.store(&mut u_out[4 * i..]);
        p.k.store(&mut k_out[3 * i..]);
    }
    Ok(())
}

/// Composes 4×4 affine matrices (16 scalars, row-major) from their parts; `r` and `u` are
/// normalized first.
///
/// # Errors
/// [`Error::Length`] when the five inputs differ in element count or `out` does not hold 16 scalars per
/// element; [`Error::NonFinite`] for a NaN or infinity in an input; [`Error::ZeroNorm`] for a zero quaternion
/// in `r` or `u`.
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // a quarter turn about z, no stretch, then a translation by (1, 2, 3)
/// let (t, f, r, u, k) = ([1.0, 2.0, 3.0], [1.0], [0.0, 0.0, h, h], [0.0, 0.0, 0.0, 1.0], [1.0; 3]);
/// let mut out = [0.0; 16];
/// quatkit::batch::compose_affine(&t, &f, &r, &u, &k, &mut out).unwrap();
/// let expected = [0.0, -1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 1.0, 3.0, 0.0, 0.0, 0.0, 1.0];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn compose_affine<T: Real>(t: &[T], f: &[T], r: &[T], u: &[T], k: &[T], out: &mut [T]) -> Result<()> {
    let n = count("f", f.len(), 1)?;
    for (what, len, w) in [("t", t.len(), 3), ("r", r.len(), 4), ("u", u.len(), 4), ("k", k.len(), 3)] {
        if len != n * w {
            return Err(Error::Length { what, expected: n * w, got: len });
        }
    }
    check_out(out.len(), n, 16)?;
    for (what, s, w) in [("t", t, 3), ("f", f, 1), ("r", r, 4), ("u", u, 4), ("k", k, 3)] {
        check_finite(what, s, w)?;
    }
    for i in 0..n {
        let parts = AffineParts {
            t: Vec3::load(&t[3 * i..]),
            f: f[i],
            r: Quat::load(&r[4 * i..]).try_normalize().map_err(|e| e.at(i))?,
            u: Quat::load(&u[4 * i..]).try_normalize().map_err(|e| e.at(i))?,
            k: Vec3::load(&k[3 * i..]),
        };
        let (m, tr) = compose_one(&parts);
        let a = crate::mat3::Mat4::from_mat3_translation(&m, tr).to_row_major();
        out[16 * i..16 * i + 16].copy_from_slice(&a);
    }
    Ok(())
}
