//! Batch conversions between unit quaternions and other rotation representations.
//!
//! This file provides: `to_matrix` / `from_matrix` (3×3, validated or trusted),
//! `to_matrix4` (row-major or OpenGL column-major), `to_rotvec` / `from_rotvec`,
//! `to_mrp` / `from_mrp`, `to_euler` / `from_euler`, `to_davenport` / `from_davenport`.

use super::{broadcast, check_finite, check_out, count, map, map_blocks};
use crate::error::{Error, Result};
use crate::euler::EulerSeq;
use crate::mat3::Mat3;
use crate::quat::Quat;
use crate::real::Real;
use crate::vec3::Vec3;
use std::sync::atomic::{AtomicUsize, Ordering};

/// 3×3 rotation matrices (9 scalars each, row-major) of unit quaternions.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let mut out = [0.0; 9];
/// quatkit::batch::to_matrix(&[0.0f64, 0.0, 0.0, 1.0], &mut out).unwrap();
/// assert_eq!(out, [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
/// ```
pub fn to_matrix<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    super::map_blocks(
        q,
        4,
        out,
        9,
        |_, x, o| {
            Quat::load(x).to_mat3().store(o);
            Ok(())
        },
        super::streaming::to_matrix_rows,
    )
}

/// 4×4 homogeneous matrices (16 scalars each): row-major, or column-major as OpenGL takes
/// them when `column_major`.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // a quarter turn about z; column-major is the transpose
/// let (mut rows, mut cols) = ([0.0; 16], [0.0; 16]);
/// quatkit::batch::to_matrix4(&[0.0, 0.0, h, h], false, &mut rows).unwrap();
/// quatkit::batch::to_matrix4(&[0.0, 0.0, h, h], true, &mut cols).unwrap();
/// let expected = [0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// assert!(rows.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-15));
/// assert!((0..16).all(|i| cols[i] == rows[4 * (i % 4) + i / 4]));
/// ```
pub fn to_matrix4<T: Real>(q: &[T], column_major: bool, out: &mut [T]) -> Result<()> {
    map(q, 4, out, 16, |_, x, o| {
        let m = Quat::load(x).to_mat4();
        let a = if column_major { m.to_cols_array_opengl() } else { m.to_row_major() };
        o.copy_from_slice(&a);
        Ok(())
    })
}

/// Unit quaternions of 3×3 matrices.
///
/// With `assume_valid` the matrices are trusted to be rotations (Shepperd's method only).
/// Otherwise each must be finite with `det > 0`; matrices that are not orthogonal to within
/// a few eps are replaced by their nearest rotation (see [`Quat::from_mat3_nearest`]).
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index). Unless `assume_valid`, a matrix with `det <= 0` gives
/// [`Error::NonPositiveDeterminant`] at its index (see [`Quat::try_from_mat3`]).
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // a quarter turn about z
/// let m = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// let mut out = [0.0; 4];
/// quatkit::batch::from_matrix(&m, false, &mut out).unwrap();
/// let expected = [0.0, 0.0, h, h];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn from_matrix<T: Real>(m: &[T], assume_valid: bool, out: &mut [T]) -> Result<()> {
    if !assume_valid {
        check_finite("matrix", m, 9)?;
    }
    map(m, 9, out, 4, |i, x, o| {
        let m = Mat3::load(x);
        let q = if assume_valid { Quat::from_mat3(&m) } else { Quat::try_from_mat3(&m).map_err(|e| e.at(i))? };
        q.store(o);
        Ok(())
    })
}

/// Rotation vectors (axis × angle, `|r| ≤ π`) of unit quaternions.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let h = 0.5f64.sqrt();
/// let mut out = [0.0; 3];
/// quatkit::batch::to_rotvec(&[0.0, 0.0, h, h], &mut out).unwrap();
/// assert!((out[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && out[0] == 0.0 && out[1] == 0.0);
/// ```
pub fn to_rotvec<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    map(q, 4, out, 3, |_, x, o| {
        Quat::load(x).to_scaled_axis().store(o);
        Ok(())
    })
}

/// Unit quaternions of rotation vectors; errors on non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// // a quarter turn about z: (0, 0, sin 45°, cos 45°)
/// let mut out = [0.0; 4];
/// quatkit::batch::from_rotvec(&[0.0, 0.0, std::f64::consts::FRAC_PI_2], &mut out).unwrap();
/// let h = 0.5f64.sqrt();
/// assert!(out.iter().zip([0.0, 0.0, h, h]).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn from_rotvec<T: Real>(r: &[T], out: &mut [T]) -> Result<()> {
    check_finite("rotvec", r, 3)?;
    map_blocks(
        r,
        3,
        out,
        4,
        |_, x, o| {
            Quat::from_scaled_axis(Vec3::load(x)).store(o);
            Ok(())
        },
        super::lanes::from_rotvec_rows,
    )
}

/// Modified Rodrigues parameters (shortest, `|p| ≤ 1`) of unit quaternions.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // a quarter turn about z: axis · tan(θ/4) = (0, 0, √2 − 1)
/// let mut out = [0.0; 3];
/// quatkit::batch::to_mrp(&[0.0, 0.0, h, h], &mut out).unwrap();
/// let expected = [0.0, 0.0, 2.0f64.sqrt() - 1.0];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn to_mrp<T: Real>(q: &[T], out: &mut [T]) -> Result<()> {
    map(q, 4, out, 3, |_, x, o| {
        Quat::load(x).to_mrp().store(o);
        Ok(())
    })
}

/// Unit quaternions of modified Rodrigues parameters; errors on non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// let mut out = [0.0; 4];
/// quatkit::batch::from_mrp(&[0.0, 0.0, 2.0f64.sqrt() - 1.0], &mut out).unwrap();
/// let expected = [0.0, 0.0, h, h];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn from_mrp<T: Real>(p: &[T], out: &mut [T]) -> Result<()> {
    check_finite("mrp", p, 3)?;
    map(p, 3, out, 4, |_, x, o| {
        Quat::from_mrp(Vec3::load(x)).store(o);
        Ok(())
    })
}

/// Unit quaternions of Euler angles (3 per element) for `seq`; errors on non-finite input.
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index).
///
/// ```
/// use quatkit::EulerSeq;
/// let mut out = [0.0; 4];
/// quatkit::batch::from_euler(&[std::f64::consts::FRAC_PI_2, 0.0, 0.0], EulerSeq::parse("ZYX").unwrap(), &mut out)
///     .unwrap();
/// let h = 0.5f64.sqrt();
/// assert!(out.iter().zip([0.0, 0.0, h, h]).all(|(a, b)| (a - b).abs() < 1e-15));
/// ```
pub fn from_euler<T: Real>(angles: &[T], seq: EulerSeq, out: &mut [T]) -> Result<()> {
    check_finite("angles", angles, 3)?;
    let scalar = |_: usize, x: &[T], o: &mut [T]| {
        Quat::from_euler(seq, [x[0], x[1], x[2]]).store(o);
        Ok(())
    };
    // On lane blocks where fma is in hardware: the lane sine/cosine is libm's to the last bit
    // but for 0.4% of inputs (an ulp off at rounding boundaries; a plain series differed in
    // 11% and moved the near-gimbal-lock round trip of tests/test_accuracy.py over its bound).
    // The baseline build has no fma instruction: libm there.
    if crate::simd::level() == crate::simd::SimdLevel::Baseline {
        return map(angles, 3, out, 4, scalar);
    }
    map_blocks(angles, 3, out, 4, scalar, |input, first, rows| {
        super::euler_lanes::from_euler_rows(input, seq, first, rows)
    })
}

/// Euler angles (3 per element) of unit quaternions for `seq`. Returns the index of the
/// first rotation at gimbal lock, if any (its third angle is then set to zero).
///
/// # Errors
/// The [batch contract](crate::batch#errors): [`Error::Length`], [`Error::NonFinite`] or [`Error::Overflow`]
/// (with the element index). A gimbal lock is not an error: it is reported in the returned index.
///
/// ```
/// use quatkit::EulerSeq;
/// // a quarter turn about z is (π/2, 0, 0) in the intrinsic z-y-x sequence, no gimbal lock
/// let h = 0.5f64.sqrt();
/// let mut out = [0.0; 3];
/// let lock = quatkit::batch::to_euler(&[0.0, 0.0, h, h], EulerSeq::parse("ZYX").unwrap(), &mut out).unwrap();
/// assert_eq!(lock, None);
/// assert!((out[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && out[1].abs() < 1e-15 && out[2].abs() < 1e-15);
/// ```
pub fn to_euler<T: Real>(q: &[T], seq: EulerSeq, out: &mut [T]) -> Result<Option<usize>> {
    let first_lock = AtomicUsize::new(usize::MAX);
    let note_lock = |i: usize| {
        first_lock.fetch_min(i, Ordering::Relaxed);
    };
    map_blocks(
        q,
        4,
        out,
        3,
        |i, x, o| {
            let (a, locked) = Quat::load(x).to_euler(seq);
            if locked {
                note_lock(i);
            }
            o.copy_from_slice(&a);
            Ok(())
        },
        |input, first, rows| {
            let (done, lock) = super::euler_lanes::to_euler_rows(input, seq, first, rows);
            lock.into_iter().for_each(note_lock);
            done
        },
    )?;
    let i = first_lock.into_inner();
    Ok((i != usize::MAX).then_some(i))
}

/// Unit quaternions of Davenport angles about `k` unit axes (`1 ≤ k ≤ 3`). `axes` holds
/// `k` axes (3·k scalars) shared by all elements or one set per element; `angles` holds `k`
/// angles per element.
///
/// # Errors
/// [`Error::Domain`] unless `1 <= k <= 3`; [`Error::NonFinite`] for a NaN or infinity in `axes` or `angles`;
/// [`Error::Length`] / [`Error::Broadcast`] for lengths that are not whole elements, counts that cannot be
/// paired or a wrong `out` length; [`Error::ZeroNorm`] for a zero axis.
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // one axis (z), a quarter turn
/// let mut out = [0.0; 4];
/// quatkit::batch::from_davenport(&[0.0, 0.0, 1.0], &[std::f64::consts::FRAC_PI_2], 1, false, &mut out).unwrap();
/// let expected = [0.0, 0.0, h, h];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn from_davenport<T: Real>(axes: &[T], angles: &[T], k: usize, extrinsic: bool, out: &mut [T]) -> Result<()> {
    if !(1..=3).contains(&k) {
        return Err(Error::Domain { message: "between 1 and 3 axes are needed", index: None });
    }
    check_finite("axes", axes, 3 * k)?;
    check_finite("angles", angles, k)?;
    let (n, [sa, sg]) = broadcast([count("axes", axes.len(), 3 * k)?, count("angles", angles.len(), k)?])?;
    check_out(out.len(), n, 4)?;
    for (i, o) in out.chunks_exact_mut(4).enumerate() {
        let ax = &axes[i * sa * 3 * k..][..3 * k];
        let an = &angles[i * sg * k..][..k];
        let mut unit = [Vec3::ZERO; 3];
        for j in 0..k {
            unit[j] =
                Vec3::load(&ax[3 * j..]).try_normalize().ok_or(Error::ZeroNorm { what: "axes", index: Some(i) })?;
        }
        Quat::from_davenport(&unit[..k], an, extrinsic).map_err(|e| e.at(i))?.store(o);
    }
    Ok(())
}

/// Davenport angles of unit quaternions about three unit axes per element (9 scalars,
/// shared or one set per element). Returns the first gimbal-lock index, if any.
///
/// # Errors
/// [`Error::NonFinite`] for a NaN or infinity in `q` or `axes`; [`Error::Length`] / [`Error::Broadcast`] for lengths
/// that are not whole elements, counts that cannot be paired or a wrong `out` length; [`Error::ZeroNorm`] for
/// a zero axis. A gimbal lock is not an error: its first index is returned.
///
/// ```
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// // a quarter turn about z in extrinsic x, y, z angles: (0, 0, π/2), no gimbal lock
/// let axes = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// let mut out = [0.0; 3];
/// let lock = quatkit::batch::to_davenport(&[0.0, 0.0, h, h], &axes, true, &mut out).unwrap();
/// assert_eq!(lock, None);
/// let expected = [0.0, 0.0, std::f64::consts::FRAC_PI_2];
/// assert!(out.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// ```
pub fn to_davenport<T: Real>(q: &[T], axes: &[T], extrinsic: bool, out: &mut [T]) -> Result<Option<usize>> {
    check_finite("axes", axes, 9)?;
    // a NaN quaternion would come out as NaN angles: an error instead, as in every kernel
    check_finite("quaternions", q, 4)?;
    let (n, [sq, sa]) = broadcast([count("quaternions", q.len(), 4)?, count("axes", axes.len(), 9)?])?;
    check_out(out.len(), n, 3)?;
    let mut first_lock = None;
    for (i, o) in out.chunks_exact_mut(3).enumerate() {
        let ax = &axes[i * sa * 9..][..9];
        let mut unit = [Vec3::ZERO; 3];
        for j in 0..3 {
            unit[j] =
                Vec3::load(&ax[3 * j..]).try_normalize().ok_or(Error::ZeroNorm { what: "axes", index: Some(i) })?;
        }
        let (a, locked) = Quat::load(&q[i * sq * 4..]).to_davenport(unit, extrinsic);
        if locked && first_lock.is_none() {
            first_lock = Some(i);
        }
        o.copy_from_slice(&a);
    }
    Ok(first_lock)
}
