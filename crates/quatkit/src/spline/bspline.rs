//! Cumulative cubic B-splines on S³ (Kim, Kim & Shin 1995, "A General Construction Scheme
//! for Unit Quaternion Curves with Simple High Order Derivatives").
//!
//! `q(t) = c_{j−3}·Π_{l=1..3} exp(ω_l·B̃_l(t))`, `ω_l = log(c_{j−4+l}* c_{j−3+l})`, with
//! `B̃_l = Σ_{m ≥ l} B_m` the cumulative basis of the cubic B-spline: C2 wherever the basis
//! is, and derivatives by the product rule (here: by the jets of the evaluator).
//!
//! This file provides [`knot_vector`] (clamped, interior knots by de Boor's averaging of the
//! key times, so the curve spans the keys' time range and interpolates the end keys),
//! [`build`] (the keys are the control points: approximating) and [`build_interpolating`]
//! (control points solved so that the curve passes through every key at its time).

use super::keys::validate_times;
use super::piecewise::{Piecewise, SegmentKind};
use crate::error::{Error, Result};
use crate::quat::Quat;
use crate::real::Real;

/// Clamped cubic knot vector for `n ≥ 4` control points over the key times: four copies of
/// each end time and interior knots `(τ_j + τ_{j+1} + τ_{j+2})/3`, `j = 1..n−4` (de Boor's
/// averaging, which satisfies the Schoenberg–Whitney condition for interpolation at `τ`).
pub fn knot_vector<T: Real>(times: &[T]) -> Vec<T> {
    let n = times.len();
    let third = T::ONE / (T::TWO + T::ONE);
    let mut k = vec![times[0]; 4];
    for j in 1..n - 3 {
        k.push((times[j] + times[j + 1] + times[j + 2]) * third);
    }
    k.extend([times[n - 1]; 4]);
    k
}

/// The piecewise curve of control points `ctrl` on knot vector `knots` (`len = n + 4`).
fn assemble<T: Real>(knots: &[T], ctrl: &[Quat<T>]) -> Piecewise<T> {
    let n = ctrl.len();
    let mut seg_knots = vec![knots[3]];
    let mut controls = vec![];
    let mut local = vec![];
    for j in 3..n {
        if !(knots[j + 1] > knots[j]) {
            continue;
        }
        seg_knots.push(knots[j + 1]);
        controls.push([ctrl[j - 3], ctrl[j - 2], ctrl[j - 1], ctrl[j]]);
        local.push([knots[j - 2], knots[j - 1], knots[j], knots[j + 1], knots[j + 2], knots[j + 3]]);
    }
    Piecewise { knots: seg_knots, kind: SegmentKind::CumulativeBSpline, controls, local_knots: local }
}

/// The approximating cumulative B-spline with the keys as control points (at least 4).
pub fn build<T: Real>(times: &[T], keys: &[Quat<T>]) -> Result<Piecewise<T>> {
    validate_times(times, 4)?;
    Ok(assemble(&knot_vector(times), keys))
}

/// The interpolating cumulative B-spline: control points `c` such that `q(τ_k) = key_k`.
///
/// Newton-like iteration on the sphere: the residual `e_k = log(q(τ_k)* key_k)` is spread
/// back to the control points through the B-spline collocation matrix (a banded, totally
/// positive system, solved without pivoting), `c_j ← c_j·exp(δ_j)`, until the residual is at
/// rounding level. Errors if it does not converge (keys too far apart for the linearization,
/// e.g. consecutive keys more than about 120° apart).
pub fn build_interpolating<T: Real>(times: &[T], keys: &[Quat<T>]) -> Result<Piecewise<T>> {
    validate_times(times, 4)?;
    let n = keys.len();
    let knots = knot_vector(times);
    // Collocation matrix rows: basis values of the 4 active control points at τ_k.
    let mut rows: Vec<(usize, [T; 4])> = Vec::with_capacity(n);
    let probe = assemble(&knots, keys);
    for k in 0..n {
        let (span, b) = basis_at(&knots, n, times[k]);
        let _ = &probe;
        rows.push((span, b));
    }
    let mut ctrl = keys.to_vec();
    for _iteration in 0..100 {
        let curve = assemble(&knots, &ctrl);
        let mut worst = T::ZERO;
        let mut e = vec![[T::ZERO; 3]; n];
        for k in 0..n {
            let q = curve.eval_one(times[k], super::keys::Extrapolate::Clamp, k)?;
            let d = (q.conjugate() * keys[k]).ln().vector();
            worst = worst.max(d.length());
            e[k] = d.to_array();
        }
        if worst <= T::from_f64(8.0) * T::EPSILON {
            return Ok(curve);
        }
        let delta = solve_collocation(&rows, n, &e)?;
        for j in 0..n {
            let d = crate::vec3::Vec3::from_array(delta[j]);
            ctrl[j] = (ctrl[j] * Quat::from_vector_scalar(d, T::ZERO).exp()).normalize();
        }
    }
    Err(Error::Domain { message: "interpolating B-spline did not converge (keys too far apart?)", index: 0 })
}

/// Span index `j` (control points `j−3..=j` active) and the four basis values at `t`.
fn basis_at<T: Real>(knots: &[T], n: usize, t: T) -> (usize, [T; 4]) {
    let mut j = 3;
    while j + 1 < n && !(t < knots[j + 1]) {
        j += 1;
    }
    let local = [knots[j - 2], knots[j - 1], knots[j], knots[j + 1], knots[j + 2], knots[j + 3]];
    (j, super::piecewise::bspline_basis(&local, t))
}

/// Solves `Σ_j N_j(τ_k)·δ_j = e_k` for the 3-vectors `δ` (Gaussian elimination without
/// pivoting on the dense matrix of the banded collocation system).
fn solve_collocation<T: Real>(rows: &[(usize, [T; 4])], n: usize, e: &[[T; 3]]) -> Result<Vec<[T; 3]>> {
    let mut m = vec![vec![T::ZERO; n]; n];
    let mut b = e.to_vec();
    for (k, (span, vals)) in rows.iter().enumerate() {
        for (l, &v) in vals.iter().enumerate() {
            m[k][span - 3 + l] = v;
        }
    }
    for p in 0..n {
        let piv = m[p][p];
        if !(piv.abs() > T::ZERO) {
            return Err(Error::Domain { message: "singular B-spline collocation matrix", index: p });
        }
        for r in p + 1..(p + 4).min(n) {
            let f = m[r][p] / piv;
            if f == T::ZERO {
                continue;
            }
            for c in p..(p + 4).min(n) {
                let v = m[p][c];
                m[r][c] -= f * v;
            }
            for c in 0..3 {
                let v = b[p][c];
                b[r][c] -= f * v;
            }
        }
    }
    let mut x = vec![[T::ZERO; 3]; n];
    for p in (0..n).rev() {
        for c in 0..3 {
            let mut s = b[p][c];
            for q in p + 1..(p + 4).min(n) {
                s -= m[p][q] * x[q][c];
            }
            x[p][c] = s / m[p][p];
        }
    }
    Ok(x)
}
