//! Euler and Davenport angles.
//!
//! This file provides [`EulerSeq`] (the 12 axis sequences, each intrinsic or extrinsic),
//! `Quat::from_euler` / `Quat::to_euler`, and the generalisation to arbitrary axes,
//! `Quat::from_davenport` / `Quat::to_davenport`.
//!
//! Quaternion → angles follows Bernardes & Viollet 2022 ("Quaternion to Euler angles
//! conversion: a direct, general and computationally efficient method", PLoS ONE 17(11)
//! e0276302): permute the quaternion so every sequence looks like the symmetric case, then
//! the middle angle is `2·atan2(hypot(c, d), hypot(a, b))` and the outer angles are sums and
//! differences of `atan2(b, a)` and `atan2(d, c)`. No `acos`, no matrix.
//!
//! Angle ranges and the output order match scipy's: first and third angles in `[-π, π)`,
//! the middle in `[0, π]` for symmetric sequences (`zxz`) and `[-π/2, π/2]` otherwise.
//!
//! Gimbal lock: only when the middle angle is within an ulp or two of its singular value are
//! the outer angles inseparable; then the third angle is set to zero (scipy's convention) and
//! the lock is reported. Elsewhere no threshold is applied, so the round trip stays at a few
//! eps right up to the singularity (scipy's 1e-7 threshold costs it ~2e-7 rad there).

use crate::error::{Error, Result};
use crate::quat::Quat;
use crate::real::{wrap_angle, Real};
use crate::vec3::Vec3;

/// An Euler axis sequence: three axes (0 = x, 1 = y, 2 = z), consecutive ones different,
/// and whether they are extrinsic (fixed frame, lower case `"xyz"`) or intrinsic (moving
/// frame, upper case `"XYZ"`).
///
/// The fields are private so that every value is a valid sequence: made only by
/// [`EulerSeq::new`], [`EulerSeq::parse`] or [`EulerSeq::all`] (an axis 5 or `[0, 0, 1]`
/// built from public fields made `from_euler` index out of bounds).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EulerSeq {
    axes: [usize; 3],
    extrinsic: bool,
}

impl EulerSeq {
    /// The sequence of `axes` (each 0, 1 or 2, consecutive ones different); an error
    /// otherwise.
    ///
    /// ```
    /// use quatkit::EulerSeq;
    /// assert_eq!(EulerSeq::new([2, 1, 0], false).unwrap(), EulerSeq::parse("ZYX").unwrap());
    /// assert!(EulerSeq::new([0, 0, 5], true).is_err());
    /// assert!(EulerSeq::new([0, 0, 1], true).is_err());
    /// ```
    pub fn new(axes: [usize; 3], extrinsic: bool) -> Result<Self> {
        if axes.iter().any(|&a| a > 2) || axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(Error::Domain { message: "invalid Euler sequence", index: None });
        }
        Ok(Self { axes, extrinsic })
    }

    /// The axes in the order the angles are given (0 = x, 1 = y, 2 = z).
    #[must_use]
    pub fn axes(self) -> [usize; 3] {
        self.axes
    }

    /// `true` for extrinsic rotations (about the fixed axes).
    #[must_use]
    pub fn extrinsic(self) -> bool {
        self.extrinsic
    }

    /// The axes `(i, j, k)` of the extraction (Bernardes & Viollet 2022, step 1: the
    /// sequence read in extrinsic order, `k` the third axis of a symmetric sequence), whether
    /// the sequence is symmetric (`i == k` as given), and whether `(i, j, k)` is in cyclic
    /// order (its Levi-Civita symbol is +1).
    pub(crate) fn permutation(self) -> ([usize; 3], bool, bool) {
        let [mut i, j, mut k] = self.axes;
        if !self.extrinsic {
            core::mem::swap(&mut i, &mut k);
        }
        let symmetric = i == k;
        if symmetric {
            k = 3 - i - j;
        }
        ([i, j, k], symmetric, (i + 1) % 3 == j)
    }

    /// Parses scipy's notation: three of `xyz` (extrinsic) or three of `XYZ` (intrinsic),
    /// no two consecutive equal.
    ///
    /// ```
    /// use quatkit::EulerSeq;
    /// assert!(!EulerSeq::parse("ZYX").unwrap().extrinsic());
    /// assert!(EulerSeq::parse("xxy").is_err());
    /// assert!(EulerSeq::parse("xYz").is_err());
    /// ```
    pub fn parse(seq: &str) -> Result<Self> {
        const BAD: Error = Error::Domain { message: "invalid Euler sequence", index: None };
        let b = seq.as_bytes();
        if b.len() != 3 {
            return Err(BAD);
        }
        let extrinsic = b.iter().all(|c| matches!(c, b'x' | b'y' | b'z'));
        let intrinsic = b.iter().all(|c| matches!(c, b'X' | b'Y' | b'Z'));
        if !(extrinsic || intrinsic) {
            return Err(BAD);
        }
        let mut axes = [0usize; 3];
        for (a, c) in axes.iter_mut().zip(b) {
            *a = usize::from(c.to_ascii_lowercase() - b'x');
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(BAD);
        }
        Ok(Self { axes, extrinsic })
    }

    /// All 24 sequences (12 extrinsic, then the same 12 intrinsic).
    #[must_use]
    pub fn all() -> Vec<Self> {
        let mut out = Vec::with_capacity(24);
        for extrinsic in [true, false] {
            for a in 0..3 {
                for b in 0..3 {
                    for c in 0..3 {
                        if a != b && b != c {
                            out.push(Self { axes: [a, b, c], extrinsic });
                        }
                    }
                }
            }
        }
        out
    }
}

/// The quaternion of a rotation by `angle` about basis axis `axis` (0, 1, 2).
#[inline]
fn elementary<T: Real>(axis: usize, angle: T) -> Quat<T> {
    let (s, c) = (angle * T::HALF).sin_cos();
    let mut v = [T::ZERO; 3];
    v[axis] = s;
    Quat::from_xyzw(v[0], v[1], v[2], c)
}

/// Outer angles from the permuted components `(a, b, c, d)` (Bernardes & Viollet, step 3),
/// with scipy's placement of angles for intrinsic sequences and at gimbal lock.
/// Returns the three angles and whether the rotation is at gimbal lock.
#[inline]
fn angles_from_permuted<T: Real>(
    extrinsic: bool,
    symmetric: bool,
    sign: T,
    lambda: T,
    [a, b, c, d]: [T; 4],
) -> ([T; 3], bool) {
    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);
    // Plain square roots: the components are those of a unit quaternion (scaled by at most
    // √2), far from overflow, and hypot costs several times more.
    let (ab, cd) = ((a * a + b * b).sqrt(), (c * c + d * d).sqrt());
    let mut angles = [T::ZERO; 3];
    angles[1] = T::TWO * cd.atan2(ab);
    // Locked when the smaller pair is below the rounding noise of forming (a, b, c, d) from
    // a quaternion made of floats: measured at most 0.9 eps (relative) for rotations built
    // from angles exactly at the singularity, so 2 eps catches them with margin, and the
    // error of zeroing the third angle there is ~4 eps.
    let noise = T::TWO * T::EPSILON;
    let lock_zero = cd <= noise * ab;
    let lock_pi = !lock_zero && ab <= noise * cd;
    let locked = lock_zero || lock_pi;
    let (first, third) = if extrinsic { (0, 2) } else { (2, 0) };
    if lock_zero {
        angles[0] = T::TWO * half_sum;
    } else if lock_pi {
        angles[0] = T::TWO * half_diff * if extrinsic { -T::ONE } else { T::ONE };
    } else {
        angles[first] = half_sum - half_diff;
        angles[third] = half_sum + half_diff;
    }
    if !symmetric {
        angles[third] *= sign;
        angles[1] -= lambda;
    }
    (angles.map(wrap_angle), locked)
}

/// # Euler and Davenport angles
impl<T: Real> Quat<T> {
    /// The rotation given by three Euler angles (radians) about the axes of `seq`.
    ///
    /// Extrinsic `"xyz"` rotates about fixed x, then fixed y, then fixed z
    /// (`q = qz·qy·qx`); intrinsic `"XYZ"` about x, then the new y, then the new z
    /// (`q = qx·qy·qz`).
    ///
    /// ```
    /// use quatkit::{EulerSeq, Quat, Vec3};
    /// let seq = EulerSeq::parse("xyz").unwrap();
    /// let q = Quat::from_euler(seq, [0.0f64, 0.0, 0.5]);
    /// assert!(q.angle_between(Quat::from_axis_angle(Vec3::Z, 0.5)) < 1e-16);
    /// ```
    #[must_use]
    pub fn from_euler(seq: EulerSeq, angles: [T; 3]) -> Self {
        let [a0, a1, a2] = seq.axes;
        let (q0, q1, q2) = (elementary(a0, angles[0]), elementary(a1, angles[1]), elementary(a2, angles[2]));
        if seq.extrinsic {
            q2 * (q1 * q0)
        } else {
            (q0 * q1) * q2
        }
    }

    /// Euler angles of a unit quaternion for `seq`, and whether it is at gimbal lock (then
    /// the third angle is zero and the first carries the combined rotation).
    ///
    /// ```
    /// use quatkit::{EulerSeq, Quat};
    /// let seq = EulerSeq::parse("ZYX").unwrap();
    /// let angles = [0.3f64, -1.2, 2.0];
    /// let (back, locked) = Quat::from_euler(seq, angles).to_euler(seq);
    /// assert!(!locked);
    /// for k in 0..3 { assert!((back[k] - angles[k]).abs() < 1e-15); }
    /// ```
    #[must_use]
    pub fn to_euler(self, seq: EulerSeq) -> ([T; 3], bool) {
        let q = [self.x, self.y, self.z];
        let ([i, j, k], symmetric, cyclic) = seq.permutation();
        let sign = if cyclic { T::ONE } else { -T::ONE };
        let permuted = if symmetric {
            [self.w, q[i], q[j], q[k] * sign]
        } else {
            [self.w - q[j], q[i] + q[k] * sign, q[j] + self.w, q[k] * sign - q[i]]
        };
        angles_from_permuted(seq.extrinsic, symmetric, sign, T::FRAC_PI_2, permuted)
    }

    /// The rotation given by angles about up to three arbitrary unit axes (Davenport
    /// angles); extrinsic applies the first axis first about the fixed frame, intrinsic
    /// about the moving frame. `axes` and `angles` must have the same length (an error
    /// otherwise, instead of silently dropping the unpaired ones).
    pub fn from_davenport(axes: &[Vec3<T>], angles: &[T], extrinsic: bool) -> Result<Self> {
        if axes.len() != angles.len() {
            return Err(Error::Length { what: "angles", expected: axes.len(), got: angles.len() });
        }
        let mut q = Self::IDENTITY;
        for (axis, &angle) in axes.iter().zip(angles) {
            let qi = Self::from_axis_angle(*axis, angle);
            q = if extrinsic { qi * q } else { q * qi };
        }
        Ok(q)
    }

    /// Davenport angles of a unit quaternion about unit axes `n1, n2, n3` (with `n1 ⊥ n2`
    /// and `n2 ⊥ n3`), by Bernardes & Viollet's general method: a fixed rotation by the
    /// angle λ between `n1` and `n3` about `n2` reduces it to the permuted-symmetric case.
    ///
    /// ```
    /// use quatkit::{Quat, Vec3};
    /// let axes = [Vec3::Z, Vec3::X, Vec3::Z];
    /// let q = Quat::from_davenport(&axes, &[0.1f64, 0.7, -0.4], true).unwrap();
    /// let (angles, _) = q.to_davenport(axes, true);
    /// assert!((angles[1] - 0.7).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn to_davenport(self, axes: [Vec3<T>; 3], extrinsic: bool) -> ([T; 3], bool) {
        let (n1, mut n2, n3) = if extrinsic { (axes[0], axes[1], axes[2]) } else { (axes[2], axes[1], axes[0]) };
        let mut n_cross = n1.cross(n2);
        let mut lambda = n3.dot(n_cross).atan2(n3.dot(n1));
        let flipped = lambda < T::ZERO;
        if flipped {
            n2 = -n2;
            n_cross = -n_cross;
            lambda = -lambda;
        }
        let t = Quat::from_axis_angle(n2, lambda) * self;
        let v = t.vector();
        let (mut angles, locked) =
            angles_from_permuted(extrinsic, false, T::ONE, lambda, [t.w, v.dot(n1), v.dot(n2), v.dot(n_cross)]);
        if flipped {
            angles[1] = -angles[1];
        }
        (angles, locked)
    }
}
