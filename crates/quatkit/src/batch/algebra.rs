//! Batch quaternion algebra.
//!
//! This file provides: `compose`, `compose_normalized`, `conjugate`, `inverse`,
//! `normalize`, `canonical`, `magnitude`, `angle_between`, `exp`, `ln`, `powf`,
//! `rotation_pow`, `norm`.

use super::{check_finite, map, zip2};
use crate::error::{Error, Result};
use crate::quat::Quat;
use crate::real::Real;

/// Hamilton products `out[i] = a[i] * b[i]` (either side may be a single quaternion).
///
/// ```
/// let a = [0.0f64, 0.0, 0.0, 1.0];
/// let b = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
/// let mut out = [0.0; 8];
/// quatkit::batch::compose(&a, &b, &mut out).unwrap();
/// assert_eq!(out, b);
/// ```
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::Broadcast`], [`Error::NonFinite`]
/// or [`Error::Overflow`].
pub fn compose<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> Result<()> {
    super::zip2_blocks(
        a,
        4,
        b,
        4,
        out,
        4,
        |_, x, y, o| {
            (Quat::load(x) * Quat::load(y)).store(o);
            Ok(())
        },
        // pairs one-to-one: the whole block as one loop of fixed-width rows (vectorizes)
        |a, b, strides, first, rows| {
            if strides != (1, 1) {
                return 0;
            }
            let pairs = a[4 * first..].chunks_exact(4).zip(b[4 * first..].chunks_exact(4));
            for (o, (x, y)) in rows.chunks_exact_mut(4).zip(pairs) {
                (Quat::load(x) * Quat::load(y)).store(o);
            }
            rows.len() / 4
        },
    )
}

/// Hamilton products of unit quaternions, renormalized so that rounding does not
/// accumulate over long chains of compositions (the policy of `Rotation.__mul__`).
///
/// See [`Quat::renormalize`]: one Newton step, no square root or division.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::Broadcast`], [`Error::NonFinite`]
/// or [`Error::Overflow`].
///
/// ```
/// let mut out = [0.0; 4];
/// quatkit::batch::compose_normalized(&[0.0f64, 0.0, 0.0, 1.0], &[1.0, 0.0, 0.0, 0.0], &mut out).unwrap();
/// assert_eq!(out, [1.0, 0.0, 0.0, 0.0]);
/// ```
pub fn compose_normalized<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> Result<()> {
    super::zip2_blocks(
        a,
        4,
        b,
        4,
        out,
        4,
        |_, x, y, o| {
            (Quat::load(x) * Quat::load(y)).renormalize().store(o);
            Ok(())
        },
        super::streaming::compose_normalized_rows,
    )
}

/// Conjugates `(-v, w)`.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let mut out = [0.0; 4];
/// quatkit::batch::conjugate(&[1.0f64, 2.0, 3.0, 4.0], &mut out).unwrap();
/// assert_eq!(out, [-1.0, -2.0, -3.0, 4.0]);
/// ```
pub fn conjugate<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    super::map_blocks(
        q,
        4,
        out,
        4,
        |_, x, o| {
            Quat::load(x).conjugate().store(o);
            Ok(())
        },
        // the whole block as one loop of fixed-width rows, which vectorizes
        |input, first, rows| {
            for (o, x) in rows.chunks_exact_mut(4).zip(input[4 * first..].chunks_exact(4)) {
                o.copy_from_slice(&[-x[0], -x[1], -x[2], x[3]]);
            }
            rows.len() / 4
        },
    )
}

/// Inverses `q*/|q|²` of general quaternions; errors on zero or non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index). A zero quaternion gives [`Error::ZeroNorm`] at its index (see
/// [`Quat::try_inverse`]).
///
/// ```
/// let mut out = [0.0; 4];
/// quatkit::batch::inverse(&[0.0f64, 0.0, 0.0, 2.0], &mut out).unwrap();
/// assert_eq!(out, [0.0, 0.0, 0.0, 0.5]);
/// assert!(quatkit::batch::inverse(&[0.0f64; 4], &mut out).is_err());
/// ```
pub fn inverse<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    map(q, 4, out, 4, |i, x, o| {
        Quat::load(x).try_inverse().map_err(|e| e.at(i))?.store(o);
        Ok(())
    })
}

/// Unit quaternions `q/|q|`; errors (with the index) on zero norm or non-finite input.
///
/// ```
/// let mut out = [0.0f64; 8];
/// let q = [0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0];
/// let err = quatkit::batch::normalize(&q, &mut out).unwrap_err();
/// assert_eq!(err.index(), Some(1));
/// ```
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index). A zero quaternion gives [`Error::ZeroNorm`] at its index.
pub fn normalize<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    check_finite("quaternion", q, 4)?;
    map(q, 4, out, 4, |i, x, o| {
        Quat::load(x).try_normalize().map_err(|e| e.at(i))?.store(o);
        Ok(())
    })
}

/// The `w > 0` representatives (see [`Quat::canonical`]).
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// let mut out = [0.0; 4];
/// quatkit::batch::canonical(&[0.0, 0.0, -h, -h], &mut out).unwrap();
/// assert_eq!(out, [0.0, 0.0, h, h]);
/// ```
pub fn canonical<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    map(q, 4, out, 4, |_, x, o| {
        Quat::load(x).canonical().store(o);
        Ok(())
    })
}

/// Rotation angles in `[0, π]`, `2·atan2(|v|, |w|)`.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// // a quarter turn about z
/// let h = 0.5f64.sqrt();
/// let mut out = [0.0];
/// quatkit::batch::magnitude(&[0.0, 0.0, h, h], &mut out).unwrap();
/// assert!((out[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn magnitude<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    map(q, 4, out, 1, |_, x, o| {
        o[0] = Quat::load(x).angle();
        Ok(())
    })
}

/// Angles in `[0, π]` of the rotations between paired unit quaternions.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::Broadcast`], [`Error::NonFinite`]
/// or [`Error::Overflow`].
///
/// ```
/// // the identity against a quarter turn about z
/// let h = 0.5f64.sqrt();
/// let mut out = [0.0];
/// quatkit::batch::angle_between(&[0.0, 0.0, 0.0, 1.0], &[0.0, 0.0, h, h], &mut out).unwrap();
/// assert!((out[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn angle_between<T: Real>(a: &[T], b: &[T], out: &mut [T]) -> Result<()> {
    zip2(a, 4, b, 4, out, 1, |_, x, y, o| {
        o[0] = Quat::load(x).angle_between(Quat::load(y));
        Ok(())
    })
}

/// Norms `|q|` (overflow-safe).
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let mut out = [0.0];
/// quatkit::batch::norm(&[0.0f64, 0.0, 3.0, 4.0], &mut out).unwrap();
/// assert!((out[0] - 5.0).abs() < 1e-15);
/// ```
pub fn norm<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    map(q, 4, out, 1, |_, x, o| {
        o[0] = Quat::load(x).length();
        Ok(())
    })
}

/// Exponentials of general quaternions; errors on non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// // exp of the pure quaternion (0, 0, π/4, 0) is a quarter turn about z
/// let mut out = [0.0; 4];
/// quatkit::batch::exp(&[0.0, 0.0, std::f64::consts::FRAC_PI_4, 0.0], &mut out).unwrap();
/// let h = 0.5f64.sqrt();
/// assert!(out.iter().zip([0.0, 0.0, h, h]).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn exp<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    check_finite("quaternion", q, 4)?;
    map(q, 4, out, 4, |_, x, o| {
        Quat::load(x).exp().store(o);
        Ok(())
    })
}

/// Principal logarithms of general quaternions; errors on zero or non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index). A zero quaternion gives [`Error::ZeroNorm`] at its index.
///
/// ```
/// // ln of a quarter turn about z is the pure quaternion (0, 0, π/4, 0)
/// let h = 0.5f64.sqrt();
/// let mut out = [0.0; 4];
/// quatkit::batch::ln(&[0.0, 0.0, h, h], &mut out).unwrap();
/// let expected = [0.0, 0.0, std::f64::consts::FRAC_PI_4, 0.0];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn ln<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    check_finite("quaternion", q, 4)?;
    map(q, 4, out, 4, |i, x, o| {
        let q = Quat::load(x);
        if q.length_squared() == T::ZERO && q.length() == T::ZERO {
            return Err(Error::ZeroNorm { what: "quaternion", index: Some(i) });
        }
        q.ln().store(o);
        Ok(())
    })
}

/// General powers `q[i]^t[i]` (either side may be a single element); errors on a zero
/// quaternion with a non-positive exponent and on non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::Broadcast`], [`Error::NonFinite`]
/// or [`Error::Overflow`]. A zero quaternion gives [`Error::ZeroNorm`] at its index.
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // the square root of a quarter turn about z is an eighth turn
/// let mut out = [0.0; 4];
/// quatkit::batch::powf(&[0.0, 0.0, h, h], &[0.5], &mut out).unwrap();
/// let (s, c) = std::f64::consts::FRAC_PI_8.sin_cos();
/// let expected = [0.0, 0.0, s, c];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn powf<T: Real>(q: &[T], t: &[T], out: &mut [T]) -> Result<()> {
    check_finite("quaternion", q, 4)?;
    check_finite("exponent", t, 1)?;
    zip2(q, 4, t, 1, out, 4, |i, x, e, o| {
        let q = Quat::load(x);
        if q.length() == T::ZERO && !(e[0] > T::ZERO) {
            return Err(Error::ZeroNorm { what: "quaternion", index: Some(i) });
        }
        q.powf(e[0]).store(o);
        Ok(())
    })
}

/// Rotation powers: the rotation about the same axis by `n` times the (shortest) angle,
/// i.e. `from_rotvec(n·as_rotvec(q))` for unit quaternions, with scipy's exact special
/// cases (`n = 0` identity, `n = 1` unchanged, `n = −1` conjugate).
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index). A non-finite `n` gives [`Error::NonFinite`] (`exponent`, no index).
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // two quarter turns about z make a half turn
/// let mut out = [0.0; 4];
/// quatkit::batch::rotation_pow(&[0.0, 0.0, h, h], 2.0, &mut out).unwrap();
/// let expected = [0.0, 0.0, 1.0, 0.0];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn rotation_pow<T: Real>(q: &[T], n: T, out: &mut [T]) -> Result<()> {
    if !n.is_finite() {
        return Err(Error::NonFinite { what: "exponent", index: None });
    }
    map(q, 4, out, 4, |_, x, o| {
        let q = Quat::load(x);
        let r = if n == T::ZERO {
            Quat::IDENTITY
        } else if n == T::ONE {
            q
        } else if n == -T::ONE {
            q.conjugate()
        } else {
            let c = if q.w < T::ZERO { -q } else { q };
            c.powf(n)
        };
        r.store(o);
        Ok(())
    })
}
