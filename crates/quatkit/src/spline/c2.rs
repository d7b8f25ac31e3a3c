//! C2 splines in local rotation-vector coordinates.
//!
//! Each segment is `q(t) = q_i·exp(p_i(τ))`, `τ = t − t_i`, with `p_i` a cubic in R³,
//! `p_i(0) = 0`, `p_i(Δ_i) = r_i` (the rotation vector from key `i` to key `i+1`),
//! `p_i'(0) = ω_i` (the body angular velocity at key `i`) and `p_i'(Δ_i) = J_r(r_i)⁻¹·ω_{i+1}`.
//! The knot velocities `ω` are chosen so that the angular acceleration is continuous: a
//! block-tridiagonal system in the `ω`, nonlinear through the term `N(p, ṗ)` of the angular
//! acceleration `α = J_r(p)·p̈ + N(p, ṗ)`, solved by fixed-point iteration on `N`.
//!
//! This file provides [`build`] with two boundary treatments:
//! - [`Boundary::ChordRates`]: the end velocities are the end segments' mean rates
//!   `r/Δ` — scipy's `RotationSpline`;
//! - [`Boundary::Natural`]: zero angular acceleration at free ends, and any key may have a
//!   prescribed angular velocity (Barr, Currin, Gabriel & Hughes 1992's constraints) — the
//!   minimum-acceleration spline: in the limit of small rotations these are the Euler–Lagrange
//!   conditions of minimizing `∫|α|² dt` (the natural cubic spline), the starting point of
//!   Ramamoorthi & Barr 1997.
//!
//! Differences from scipy: `N` is evaluated exactly by automatic differentiation (scipy's
//! closed forms switch to short series at |r| = 1e-4 and lose digits just above), `J_r` and
//! its inverse use series below |r| = 0.1, and the iteration runs to a few eps instead of
//! 1e-9.

use super::piecewise::{Piecewise, SegmentKind};
use crate::error::{Error, Result};
use crate::jet::Jet;
use crate::mat3::Mat3;
use crate::quat::Quat;
use crate::real::Real;
use crate::vec3::Vec3;

/// End conditions of the C2 spline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Boundary {
    /// End velocities fixed to the end segments' mean rates (scipy's `RotationSpline`).
    ChordRates,
    /// Zero angular acceleration at ends whose velocity is not prescribed.
    Natural,
}

fn skew<T: Real>(v: Vec3<T>) -> Mat3<T> {
    let z = T::ZERO;
    Mat3::from_rows([[z, -v.z, v.y], [v.z, z, -v.x], [-v.y, v.x, z]])
}

fn add<T: Real>(a: Mat3<T>, b: Mat3<T>, s: T) -> Mat3<T> {
    let mut m = a;
    for r in 0..3 {
        for c in 0..3 {
            m.m[r][c] += s * b.m[r][c];
        }
    }
    m
}

/// `J_r(p) = I − (1 − cos θ)/θ²·[p]× + (θ − sin θ)/θ³·[p]×²`: maps `ṗ` to the body angular
/// velocity of `exp(p)`.
fn right_jacobian<T: Real>(p: Vec3<T>) -> Mat3<T> {
    let t2 = p.length_squared();
    let (c, s) = crate::real::cos_sinc_from_sq(t2 * T::from_f64(0.25));
    let k1 = T::HALF * s * s; // (1 − cos θ)/θ² = ½·sinc²(θ/2)
    let k2 = if t2 < T::from_f64(1e-2) {
        // (θ − sin θ)/θ³ = 1/6 − θ²/120 + θ⁴/5040 − θ⁶/362880 + θ⁸/39916800
        let mut acc = T::ZERO;
        for (k, f) in [(4, 39916800.0), (3, 362880.0), (2, 5040.0), (1, 120.0), (0, 6.0)] {
            let sign = if k % 2 == 0 { T::ONE } else { -T::ONE };
            acc = acc * t2 + sign / T::from_f64(f);
        }
        acc
    } else {
        let t = t2.sqrt();
        let _ = c;
        (t - t.sin()) / (t2 * t)
    };
    let k = skew(p);
    add(add(Mat3::IDENTITY, k, -k1), k * k, k2)
}

/// `J_r(p)⁻¹ = I + ½[p]× + (1 − (θ/2)·cot(θ/2))/θ²·[p]×²`: body angular velocity to `ṗ`.
fn right_jacobian_inverse<T: Real>(p: Vec3<T>) -> Mat3<T> {
    let t2 = p.length_squared();
    let k = if t2 < T::from_f64(1e-2) {
        // 1/12 + θ²/720 + θ⁴/30240 + θ⁶/1209600 + θ⁸/47900160
        let mut acc = T::ZERO;
        for f in [47900160.0, 1209600.0, 30240.0, 720.0, 12.0] {
            acc = acc * t2 + T::ONE / T::from_f64(f);
        }
        acc
    } else {
        let t = t2.sqrt();
        let h = t * T::HALF;
        (T::ONE - h * h.cos() / h.sin()) / t2
    };
    let s = skew(p);
    add(add(Mat3::IDENTITY, s, T::HALF), s * s, k)
}

/// `N(p, ṗ)`: the angular acceleration of `exp(p + ṗ·τ)` at `τ = 0` (body frame), exact by
/// automatic differentiation.
fn nonlinear_term<T: Real>(p: Vec3<T>, pd: Vec3<T>) -> Vec3<T> {
    let jv = |a: T, b: T| Jet { v: a, d: b, dd: T::ZERO };
    let r = Vec3::new(jv(p.x, pd.x), jv(p.y, pd.y), jv(p.z, pd.z));
    super::kinematics::angular(Quat::from_scaled_axis(r), 2, super::kinematics::Frame::Body)
}

fn inverse3<T: Real>(m: &Mat3<T>) -> Option<Mat3<T>> {
    let a = &m.m;
    let det = m.determinant();
    if !(det.abs() > T::ZERO) || !det.is_finite() {
        return None;
    }
    let c = |r0: usize, c0: usize, r1: usize, c1: usize| a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0];
    let inv = [
        [c(1, 1, 2, 2), -c(0, 1, 2, 2), c(0, 1, 1, 2)],
        [-c(1, 0, 2, 2), c(0, 0, 2, 2), -c(0, 0, 1, 2)],
        [c(1, 0, 2, 1), -c(0, 0, 2, 1), c(0, 0, 1, 1)],
    ];
    let mut out = Mat3::from_rows(inv);
    for r in 0..3 {
        for cc in 0..3 {
            out.m[r][cc] /= det;
        }
    }
    Some(out)
}

/// Solves the block-tridiagonal system `L_k x_{k−1} + D_k x_k + U_k x_{k+1} = b_k` (block
/// Thomas algorithm; the systems here are block diagonally dominant).
fn solve_block_tridiagonal<T: Real>(
    l: &[Mat3<T>],
    d: &[Mat3<T>],
    u: &[Mat3<T>],
    b: &[Vec3<T>],
) -> Result<Vec<Vec3<T>>> {
    let n = d.len();
    let mut dp = d.to_vec();
    let mut bp = b.to_vec();
    for k in 1..n {
        let inv = inverse3(&dp[k - 1]).ok_or(Error::Domain { message: "singular C2 system", index: k - 1 })?;
        let f = l[k] * inv;
        dp[k] = add(dp[k], f * u[k - 1], -T::ONE);
        bp[k] = bp[k] - f * bp[k - 1];
    }
    let mut x = vec![Vec3::ZERO; n];
    for k in (0..n).rev() {
        let rhs = if k + 1 < n { bp[k] - u[k] * x[k + 1] } else { bp[k] };
        let inv = inverse3(&dp[k]).ok_or(Error::Domain { message: "singular C2 system", index: k })?;
        x[k] = inv * rhs;
    }
    Ok(x)
}

/// The C2 spline through `keys` (normalized) at `times`. `prescribed[i]`, if given, fixes the
/// body angular velocity at key `i` (only with [`Boundary::Natural`]).
pub fn build<T: Real>(
    times: &[T],
    keys: &[Quat<T>],
    boundary: Boundary,
    prescribed: Option<&[Option<Vec3<T>>]>,
) -> Result<Piecewise<T>> {
    super::keys::validate_keys(times, keys, 2)?;
    let n = keys.len();
    let dt: Vec<T> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let r: Vec<Vec3<T>> = keys.windows(2).map(|w| (w[0].conjugate() * w[1]).to_scaled_axis()).collect();
    let a: Vec<Mat3<T>> = r.iter().map(|&ri| right_jacobian_inverse(ri)).collect();
    let ainv: Vec<Mat3<T>> = r.iter().map(|&ri| right_jacobian(ri)).collect();
    let fixed: Vec<Option<Vec3<T>>> = match (boundary, prescribed) {
        (Boundary::ChordRates, _) => (0..n)
            .map(|i| {
                if i == 0 {
                    Some(r[0] / dt[0])
                } else if i == n - 1 {
                    Some(r[n - 2] / dt[n - 2])
                } else {
                    None
                }
            })
            .collect(),
        (Boundary::Natural, Some(p)) => {
            if p.len() != n {
                return Err(Error::Length { what: "angular velocities", expected: n, got: p.len() });
            }
            p.to_vec()
        }
        (Boundary::Natural, None) => vec![None; n],
    };
    if let Some(i) = fixed.iter().position(|w| w.is_some_and(|w| !w.is_finite())) {
        return Err(Error::NonFinite { what: "angular velocities", index: i });
    }
    // Initial guess: the mean rates; fixed velocities as given.
    let mut omega: Vec<Vec3<T>> = (0..n).map(|i| fixed[i].unwrap_or(r[i.min(n - 2)] / dt[i.min(n - 2)])).collect();
    let unknown: Vec<usize> = (0..n).filter(|&i| fixed[i].is_none()).collect();
    if !unknown.is_empty() {
        let two = T::TWO;
        let four = two + two;
        let six = four + two;
        for _iteration in 0..64 {
            // N at the end of every segment with the current velocities
            let nl: Vec<Vec3<T>> = (0..n - 1).map(|k| nonlinear_term(r[k], a[k] * omega[k + 1])).collect();
            // One row per key: the acceleration condition there (continuity inside, zero
            // at a natural free end), unknowns ω_{k−1}, ω_k, ω_{k+1}.
            let m = unknown.len();
            let (mut lo, mut di, mut up, mut rhs) =
                (vec![Mat3::IDENTITY; m], vec![Mat3::IDENTITY; m], vec![Mat3::IDENTITY; m], vec![Vec3::ZERO; m]);
            let zero = mat_scale(Mat3::IDENTITY, T::ZERO);
            for (row, &k) in unknown.iter().enumerate() {
                // The neighbours' blocks couple to the adjacent unknown rows, or, for a key
                // with a fixed velocity, move to the right-hand side.
                let (mut l_blk, mut u_blk, mut diag, mut b) = (zero, zero, zero, Vec3::ZERO);
                if k > 0 {
                    // end of segment k−1: 2A_inv/Δ ω_{k−1} + 4/Δ ω_k = 6r/Δ² − N
                    let d = dt[k - 1];
                    let blk = mat_scale(ainv[k - 1], two / d);
                    diag = add(diag, Mat3::IDENTITY, four / d);
                    b = b + r[k - 1] * (six / (d * d)) - nl[k - 1];
                    match fixed[k - 1] {
                        Some(w) => b = b - blk * w,
                        None => l_blk = blk,
                    }
                }
                if k + 1 < n {
                    // start of segment k: 4/Δ ω_k + 2A/Δ ω_{k+1} = 6r/Δ²
                    let d = dt[k];
                    let blk = mat_scale(a[k], two / d);
                    diag = add(diag, Mat3::IDENTITY, four / d);
                    b = b + r[k] * (six / (d * d));
                    match fixed[k + 1] {
                        Some(w) => b = b - blk * w,
                        None => u_blk = blk,
                    }
                }
                lo[row] = l_blk;
                di[row] = diag;
                up[row] = u_blk;
                rhs[row] = b;
            }
            let x = solve_block_tridiagonal(&lo, &di, &up, &rhs)?;
            if let Some(row) = x.iter().position(|w| !w.is_finite()) {
                // the fixed-point iteration diverged (keys far apart for their spacing in
                // time): an error naming the key, not a curve of NaN controls
                return Err(Error::Domain {
                    message:
                        "the C2 spline's angular-rate iteration diverged (keys too far apart for their time spacing?)",
                    index: unknown[row],
                });
            }
            let mut change = T::ZERO;
            let mut size = T::ZERO;
            for (row, &k) in unknown.iter().enumerate() {
                change = change.max((x[row] - omega[k]).length());
                size = size.max(x[row].length());
                omega[k] = x[row];
            }
            if change <= T::from_f64(4.0) * T::EPSILON * (T::ONE + size) {
                break;
            }
        }
    }
    let controls = (0..n - 1)
        .map(|k| {
            let d = dt[k];
            let rd = a[k] * omega[k + 1];
            let c3 = (r[k] * (-T::TWO) + omega[k] * d + rd * d) / (d * d * d);
            let c2 = (r[k] * (T::TWO + T::ONE) - omega[k] * (T::TWO * d) - rd * d) / (d * d);
            let pure = |v: Vec3<T>| Quat::from_vector_scalar(v, T::ZERO);
            [keys[k], pure(c3), pure(c2), pure(omega[k])]
        })
        .collect();
    Piecewise::new(times.to_vec(), SegmentKind::RotvecCubic, controls, vec![])
}

fn mat_scale<T: Real>(m: Mat3<T>, s: T) -> Mat3<T> {
    let mut o = m;
    for r in 0..3 {
        for c in 0..3 {
            o.m[r][c] *= s;
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobian_and_inverse_are_inverse_across_the_series_switch() {
        for &t in &[0.0, 1e-6, 0.05, 0.0999, 0.1001, 1.0, 3.0] {
            let p = Vec3::new(0.6f64, 0.0, 0.8) * t;
            let prod = right_jacobian(p) * right_jacobian_inverse(p);
            for r in 0..3 {
                for c in 0..3 {
                    let e = if r == c { 1.0 } else { 0.0 };
                    assert!((prod.m[r][c] - e).abs() < 4e-16, "{t}: {:?}", prod);
                }
            }
        }
    }
}
