//! Euler angles of quaternions on lane blocks: the formula of `Quat::to_euler` (Bernardes &
//! Viollet 2022: permuted components, three `atan2`, no `acos`, no matrix) with its `atan2`
//! evaluated on all lanes at once from the polynomial `atan` of `lanes.rs`, in f64 for both
//! float types. The three libm `atan2` calls were ~80% of the scalar path's time and do not
//! vectorize.
//!
//! Everything but the `atan2` is the scalar code's arithmetic in the same order (the gimbal
//! lock tests, the placement of the angles, the wrapping to `[-π, π)`), so lock decisions are
//! identical for f64 and angles agree to the polynomial's ulp or two; the tests compare the
//! two paths element by element.

use core::f64::consts::{FRAC_PI_2, PI};

use super::lanes::{atan_unit, load_rows, load_rows_padded, Lane, LANES};
use crate::euler::EulerSeq;
use crate::real::Real;

/// `atan2(y, x)` on every lane, with libm's signed-zero conventions (`atan2(±0, −0) = ±π`):
/// `atan` of the smaller magnitude over the larger, then reflected into the octant.
#[inline(always)]
fn atan2_lanes(y: &Lane, x: &Lane) -> Lane {
    let mut r = [0.0; LANES];
    for l in 0..LANES {
        let (ax, ay) = (x[l].abs(), y[l].abs());
        let (lo, hi) = (ax.min(ay), ax.max(ay));
        r[l] = if hi == 0.0 { 0.0 } else { lo / hi };
    }
    let base = atan_unit(&r);
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        let a = if y[l].abs() > x[l].abs() { FRAC_PI_2 - base[l] } else { base[l] };
        let a = if x[l].is_sign_negative() { PI - a } else { a };
        out[l] = a.copysign(y[l]);
    }
    out
}

/// `real::wrap_angle` in f64, branch-free: values in `[-π, π)` unchanged, others reduced.
#[inline(always)]
fn wrap(x: f64) -> f64 {
    let two_pi = 2.0 * PI;
    let mut y = x + PI;
    y -= (y / two_pi).floor() * two_pi;
    let y = if y >= two_pi { y - two_pi } else { y };
    if (-PI..PI).contains(&x) {
        x
    } else {
        y - PI
    }
}

crate::simd::simd_kernel! {
    /// Euler angles (3 per row) of the quaternion rows `start..start + out.len()/3` of `q`, in
    /// lane blocks. Returns the rows written (all of them) and the first at gimbal lock, if any.
    /// The last, short block is padded with identity rows (their angles and locks discarded), so
    /// a row's angles do not depend on its position in the batch or the batch's length: a batch
    /// split in chunks gives bit-identical angles (the scalar tail differed by up to 1.8e-15).
    pub(crate) fn to_euler_rows<T: Real>(q: &[T], seq: EulerSeq, start: usize, out: &mut [T]) -> (usize, Option<usize>) {
        // the constants of `Quat::to_euler` for this sequence
        let ([i, j, k], symmetric, cyclic) = seq.permutation();
        let sign = if cyclic { 1.0 } else { -1.0 };
        let extrinsic = seq.extrinsic();
        let noise = 2.0 * T::EPSILON.to_f64();
        let rows = out.len() / 3;
        let (mut done, mut first_lock) = (0, None);
        while done < rows {
            let m = (rows - done).min(LANES);
            let u: [[T; LANES]; 4] = if m == LANES {
                load_rows(q, 1, start + done)
            } else {
                load_rows_padded(q, start + done, m, [T::ZERO, T::ZERO, T::ZERO, T::ONE])
            };
            let (mut a, mut b, mut c, mut d) = ([0.0; LANES], [0.0; LANES], [0.0; LANES], [0.0; LANES]);
            let (mut ab, mut cd) = ([0.0; LANES], [0.0; LANES]);
            for l in 0..LANES {
                let (qi, qj, qk, w) = (u[i][l].to_f64(), u[j][l].to_f64(), u[k][l].to_f64(), u[3][l].to_f64());
                (a[l], b[l], c[l], d[l]) =
                    if symmetric { (w, qi, qj, qk * sign) } else { (w - qj, qi + qk * sign, qj + w, qk * sign - qi) };
                ab[l] = (a[l] * a[l] + b[l] * b[l]).sqrt();
                cd[l] = (c[l] * c[l] + d[l] * d[l]).sqrt();
            }
            let (half_sum, half_diff, middle) = (atan2_lanes(&b, &a), atan2_lanes(&d, &c), atan2_lanes(&cd, &ab));
            let mut locked = [false; LANES];
            // a short block writes into a scratch block, copied out below (the full ones directly)
            let mut scratch = [T::ZERO; 3 * LANES];
            let rows_out = if m == LANES { &mut out[3 * done..3 * (done + LANES)] } else { &mut scratch[..] };
            for l in 0..LANES {
                let lock_zero = cd[l] <= noise * ab[l];
                let lock_pi = !lock_zero && ab[l] <= noise * cd[l];
                locked[l] = lock_zero || lock_pi;
                let (sum, diff) = (half_sum[l] - half_diff[l], half_sum[l] + half_diff[l]);
                let (free0, free2) = if extrinsic { (sum, diff) } else { (diff, sum) };
                let at_pi = 2.0 * half_diff[l] * if extrinsic { -1.0 } else { 1.0 };
                let mut angles = [
                    if lock_zero {
                        2.0 * half_sum[l]
                    } else if lock_pi {
                        at_pi
                    } else {
                        free0
                    },
                    2.0 * middle[l],
                    if locked[l] { 0.0 } else { free2 },
                ];
                if !symmetric {
                    angles[if extrinsic { 2 } else { 0 }] *= sign;
                    angles[1] -= FRAC_PI_2;
                }
                for (o, v) in rows_out[3 * l..3 * l + 3].iter_mut().zip(angles) {
                    *o = T::from_f64(wrap(v));
                }
            }
            if m < LANES {
                out[3 * done..3 * (done + m)].copy_from_slice(&scratch[..3 * m]);
            }
            if first_lock.is_none() {
                first_lock = locked[..m].iter().position(|&x| x).map(|l| start + done + l);
            }
            done += m;
        }
        (done, first_lock)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quat::Quat;

    fn lcg(state: &mut u64) -> f64 {
        *state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((*state >> 11) as f64) / ((1u64 << 53) as f64)
    }

    /// Random unit quaternions, every eighth exactly at a gimbal lock of `seq` and every
    /// eighth within a few eps of one, some with signed-zero components.
    fn inputs(seq: EulerSeq, n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        let mut out = Vec::with_capacity(4 * n);
        for m in 0..n {
            let mut angles = [0.0; 3].map(|_| (2.0 * lcg(&mut s) - 1.0) * PI);
            let lock = if seq.axes()[0] == seq.axes()[2] { [0.0, PI] } else { [-FRAC_PI_2, FRAC_PI_2] };
            match m % 8 {
                0 => angles[1] = lock[m / 8 % 2],
                1 => angles[1] = lock[m / 8 % 2] + (lcg(&mut s) - 0.5) * 1e-15,
                2 => angles = [0.0, 0.0, 0.0],
                _ => {}
            }
            let q = Quat::from_euler(seq, angles);
            let q = if m % 16 == 5 { -q } else { q };
            out.extend(q.to_array());
        }
        out
    }

    fn compare<T: Real>(seq: EulerSeq, n: usize, offset: usize) {
        let q64 = inputs(seq, n + offset, 11 + n as u64);
        let q: Vec<T> = q64.iter().map(|&v| T::from_f64(v)).collect();
        let q = &q[4 * offset..];
        let mut lanes = vec![T::ZERO; 3 * n];
        let (done, lock) = to_euler_rows(q, seq, 0, &mut lanes);
        assert_eq!(done, n);
        let mut first = None;
        for r in 0..done {
            let (expected, locked) = Quat::load(&q[4 * r..]).to_euler(seq);
            if locked && first.is_none() {
                first = Some(r);
            }
            for c in 0..3 {
                let (got, want) = (lanes[3 * r + c].to_f64(), expected[c].to_f64());
                // angles at ±π may wrap to either end: compare on the circle
                let d = (got - want).abs();
                let diff = d.min((d - 2.0 * PI).abs());
                let tol = 8.0 * T::EPSILON.to_f64() * PI;
                assert!(diff <= tol, "{seq:?} row {r} angle {c}: lanes {got:e} vs scalar {want:e}");
            }
        }
        if T::EPSILON.to_f64() < 1e-10 {
            assert_eq!(lock, first, "{seq:?}: first gimbal lock");
        }
    }

    #[test]
    fn lane_euler_equals_the_scalar_path_for_every_sequence_length_and_dtype() {
        for seq in EulerSeq::all() {
            for (n, offset) in [(0, 0), (63, 1), (64, 0), (200, 3), (1000, 5)] {
                compare::<f64>(seq, n, offset);
                compare::<f32>(seq, n, offset);
            }
        }
    }

    #[test]
    fn lane_atan2_follows_libm_on_signed_zeros_and_axes() {
        let ys = [0.0, -0.0, 1.0, -1.0, 0.0, -0.0, 3.0, -2.0, 1e-300, 5.0];
        let xs = [0.0, 0.0, 0.0, 0.0, -0.0, -0.0, -3.0, -2.0, -1.0, 1e-300];
        let (mut y, mut x) = ([0.0; LANES], [1.0; LANES]);
        y[..ys.len()].copy_from_slice(&ys);
        x[..xs.len()].copy_from_slice(&xs);
        let got = atan2_lanes(&y, &x);
        for l in 0..ys.len() {
            let want = ys[l].atan2(xs[l]);
            assert!((got[l] - want).abs() <= 4.0 * f64::EPSILON, "atan2({}, {})", ys[l], xs[l]);
            assert_eq!(got[l].is_sign_negative(), want.is_sign_negative(), "sign of atan2({}, {})", ys[l], xs[l]);
        }
    }
}
