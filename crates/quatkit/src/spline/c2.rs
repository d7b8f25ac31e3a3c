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
            acc = acc * t2 + sign * T::from_f64(1.0 / f);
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
            acc = acc * t2 + T::from_f64(1.0 / f);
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

/// The linear part of the knot-rate equations: one row per unknown key `k`, the blocks of
/// `ω_{k−1}`, `ω_k`, `ω_{k+1}` and the right-hand side without the nonlinear term (fixed
/// neighbours' velocities moved to it). Row `k` (k > 0) also has `+N(r_{k−1}, A_{k−1}·ω_k)`.
struct RateSystem<T> {
    lo: Vec<Mat3<T>>,
    di: Vec<Mat3<T>>,
    up: Vec<Mat3<T>>,
    rhs: Vec<Vec3<T>>,
}

/// What the knot-rate equations are made of: per segment its duration `Δ`, rotation vector
/// `r`, `A = J_r(r)⁻¹` and `A⁻¹`; per key its prescribed rate, if any.
struct RateInputs<'a, T> {
    fixed: &'a [Option<Vec3<T>>],
    dt: &'a [T],
    r: &'a [Vec3<T>],
    a: &'a [Mat3<T>],
    ainv: &'a [Mat3<T>],
}

fn rate_system<T: Real>(unknown: &[usize], inputs: &RateInputs<'_, T>) -> RateSystem<T> {
    let RateInputs { fixed, dt, r, a, ainv } = *inputs;
    let n = fixed.len();
    let (two, zero) = (T::TWO, mat_scale(Mat3::IDENTITY, T::ZERO));
    let (four, six) = (two + two, two + two + two);
    let m = unknown.len();
    let mut sys = RateSystem { lo: vec![zero; m], di: vec![zero; m], up: vec![zero; m], rhs: vec![Vec3::ZERO; m] };
    for (row, &k) in unknown.iter().enumerate() {
        // The neighbours' blocks couple to the adjacent unknown rows, or, for a key with a
        // fixed velocity, move to the right-hand side.
        let (mut l_blk, mut u_blk, mut diag, mut b) = (zero, zero, zero, Vec3::ZERO);
        if k > 0 {
            // end of segment k−1: 2A_inv/Δ ω_{k−1} + 4/Δ ω_k = 6r/Δ² − N
            let d = dt[k - 1];
            let blk = mat_scale(ainv[k - 1], two / d);
            diag = add(diag, Mat3::IDENTITY, four / d);
            b = b + r[k - 1] * (six / (d * d));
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
        (sys.lo[row], sys.di[row], sys.up[row], sys.rhs[row]) = (l_blk, diag, u_blk, b);
    }
    sys
}

/// A block-tridiagonal matrix factored for repeated solves (block Thomas algorithm: the
/// systems here are block diagonally dominant).
struct BlockThomas<T> {
    /// `L_k · D'_{k−1}⁻¹` (row 0 unused).
    f: Vec<Mat3<T>>,
    /// `D'_k⁻¹`, the inverses of the eliminated diagonal blocks.
    dinv: Vec<Mat3<T>>,
    up: Vec<Mat3<T>>,
}

impl<T: Real> BlockThomas<T> {
    fn new(lo: &[Mat3<T>], di: &[Mat3<T>], up: &[Mat3<T>]) -> Result<Self> {
        let n = di.len();
        let singular = |index| Error::Domain { message: "singular C2 system", index };
        let mut f = vec![Mat3::IDENTITY; n];
        let mut dinv = Vec::with_capacity(n);
        dinv.push(inverse3(&di[0]).ok_or(singular(0))?);
        for k in 1..n {
            f[k] = lo[k] * dinv[k - 1];
            let dp = add(di[k], f[k] * up[k - 1], -T::ONE);
            dinv.push(inverse3(&dp).ok_or(singular(k))?);
        }
        Ok(BlockThomas { f, dinv, up: up.to_vec() })
    }

    fn solve(&self, b: &mut [Vec3<T>]) {
        let n = b.len();
        for k in 1..n {
            b[k] = b[k] - self.f[k] * b[k - 1];
        }
        b[n - 1] = self.dinv[n - 1] * b[n - 1];
        for k in (0..n - 1).rev() {
            b[k] = self.dinv[k] * (b[k] - self.up[k] * b[k + 1]);
        }
    }
}

/// `∂N(p, v)/∂v`. `N` is a quadratic form in `v` (`α = J_r(p)·p̈ + Σᵢ ∂ᵢJ_r(p)·vᵢ·v`), so the
/// central difference `[N(v + h·e) − N(v − h·e)]/2h` is its exact directional derivative for
/// any `h`; `h = |v|` balances the rounding of the two terms.
fn nonlinear_jacobian<T: Real>(p: Vec3<T>, v: Vec3<T>) -> Mat3<T> {
    let h = v.length().max(T::from_f64(1e-3));
    let mut cols = [Vec3::ZERO; 3];
    for (j, col) in cols.iter_mut().enumerate() {
        let mut e = [T::ZERO; 3];
        e[j] = h;
        let e = Vec3::new(e[0], e[1], e[2]);
        *col = (nonlinear_term(p, v + e) - nonlinear_term(p, v - e)) / (T::TWO * h);
    }
    Mat3::from_rows([
        [cols[0].x, cols[1].x, cols[2].x],
        [cols[0].y, cols[1].y, cols[2].y],
        [cols[0].z, cols[1].z, cols[2].z],
    ])
}

/// Solves the knot-rate equations for the `unknown` rates in `omega` (the others fixed): a
/// Newton iteration whose Jacobian (the linear blocks plus `∂N/∂ω` on the diagonal) is
/// factored once and kept while it converges fast, refactored when the step shrinks by less
/// than 8× (Shamanskii's variant of Newton). scipy iterates on `N` alone (a fixed point
/// whose error shrinks by ~0.6 per step on keys a radian or more apart, so 64 steps did not
/// reach 4 eps on 10⁴ random keys); this reaches it in about ten steps of one evaluation of
/// `N` per key, and the answer solves the same equations.
fn solve_rates<T: Real>(unknown: &[usize], inputs: &RateInputs<'_, T>, omega: &mut [Vec3<T>]) -> Result<()> {
    let sys = rate_system(unknown, inputs);
    let (r, a) = (inputs.r, inputs.a);
    let m = unknown.len();
    let nl_arg = |k: usize, w: &[Vec3<T>]| a[k - 1] * w[k];
    let mut factor: Option<BlockThomas<T>> = None;
    let mut previous = T::INFINITY;
    let mut step = vec![Vec3::ZERO; m];
    let not_converged = |index| Error::Domain {
        message: "the C2 spline's angular-rate iteration did not converge (keys too far apart for their time spacing?)",
        index,
    };
    for _iteration in 0..64 {
        if factor.is_none() {
            let di: Vec<Mat3<T>> = unknown
                .iter()
                .enumerate()
                .map(|(row, &k)| {
                    if k == 0 {
                        sys.di[row]
                    } else {
                        add(sys.di[row], nonlinear_jacobian(r[k - 1], nl_arg(k, omega)) * a[k - 1], T::ONE)
                    }
                })
                .collect();
            factor = Some(BlockThomas::new(&sys.lo, &di, &sys.up)?);
        }
        // residual F(ω) = L ω_{k−1} + D ω_k + U ω_{k+1} + N_k − b, and the step −J⁻¹F
        for (row, &k) in unknown.iter().enumerate() {
            let mut f = sys.di[row] * omega[k] - sys.rhs[row];
            if k > 0 {
                f = f + sys.lo[row] * omega[k - 1] + nonlinear_term(r[k - 1], nl_arg(k, omega));
            }
            if k + 1 < omega.len() {
                f = f + sys.up[row] * omega[k + 1];
            }
            step[row] = -f;
        }
        if let Some(f) = &factor {
            f.solve(&mut step);
        }
        let (mut change, mut size) = (T::ZERO, T::ZERO);
        for (row, &k) in unknown.iter().enumerate() {
            if !step[row].is_finite() {
                // diverged (keys far apart for their spacing in time): an error naming the
                // key, not a curve of NaN controls
                return Err(not_converged(k));
            }
            omega[k] = omega[k] + step[row];
            change = change.max(step[row].length());
            size = size.max(omega[k].length());
        }
        if change <= T::from_f64(4.0) * T::EPSILON * (T::ONE + size) {
            return Ok(());
        }
        if change > previous * T::from_f64(0.125) {
            factor = None; // slow progress: a fresh Jacobian at the current rates
        }
        previous = change;
    }
    // Newton converges quadratically where it converges; a last step still above rounding
    // level means rates that do not solve the equations: an error, not a wrong curve.
    let size = unknown.iter().fold(T::ZERO, |s, &k| s.max(omega[k].length()));
    if previous <= T::from_f64(64.0) * T::EPSILON * (T::ONE + size) {
        Ok(())
    } else {
        Err(not_converged(0))
    }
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
    // Solved in a time unit of the order of the mean key spacing, a power of two `2^e` (the
    // rescaled durations are exact): the equations' coefficients go as 1/Δ and 1/Δ², so at
    // spacings of 1e150 or 1e-200 they under- or overflowed ("singular C2 system"), and the
    // absolute convergence test (a few eps) stopped at the first guess for rates of 1e-20
    // (3.5e-3 rad off at a time scale of 1e20). The curve is the same in any unit.
    let mean = (times[n - 1] - times[0]) / T::from_f64((n - 1) as f64);
    let e = crate::real::exponent_of(mean);
    let unit = |x: T| crate::real::mul_pow2(x, -e);
    let dt: Vec<T> = times.windows(2).map(|w| unit(w[1] - w[0])).collect();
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
            // prescribed rates per time unit, to rates per internal unit (·2^e)
            p.iter().map(|w| w.map(|w| Vec3::from_array(w.to_array().map(|c| crate::real::mul_pow2(c, e))))).collect()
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
        let inputs = RateInputs { fixed: &fixed, dt: &dt, r: &r, a: &a, ainv: &ainv };
        solve_rates(&unknown, &inputs, &mut omega)?;
    }
    // The cubic in the segment parameter u = τ/Δ ∈ [0, 1] (coefficients in radians, free of
    // the time unit): p(u) = c1·u³ + c2·u² + c3·u.
    let controls = (0..n - 1)
        .map(|k| {
            let d = dt[k];
            let (wd, rd) = (omega[k] * d, a[k] * omega[k + 1] * d);
            let c1 = r[k] * (-T::TWO) + wd + rd;
            let c2 = r[k] * (T::TWO + T::ONE) - wd * T::TWO - rd;
            let pure = |v: Vec3<T>| Quat::from_vector_scalar(v, T::ZERO);
            [keys[k], pure(c1), pure(c2), pure(wd)]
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
