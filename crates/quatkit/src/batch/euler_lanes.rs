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
//!
//! The other way, `from_euler_rows` builds the quaternions of Euler angles from half-angle
//! sines and cosines on all lanes (`sin_cos_lanes`, libm's values but for 0.4% of inputs,
//! then one ulp off) and multiplies the three elementary quaternions on lanes.

use core::f64::consts::{FRAC_2_PI, FRAC_PI_2, PI};

use super::lanes::{atan_unit, load_rows, load_rows_padded, mul_lanes, Lane, LANES, T_LIMIT};
use crate::euler::EulerSeq;
use crate::quat::Quat;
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

/// `π/2` in three parts of 33 significant bits and the remainder of the last (fdlibm's
/// `pio2_1`, `pio2_2`, `pio2_2t`): `k·PIO2_1` and `k·PIO2_2` are exact for `|k| < 2²⁰`.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_6e-21;
/// `1/6` and `1/24` as double-doubles (high part, rounding remainder).
const SIXTH: (f64, f64) = (0.166_666_666_666_666_66, 9.251_858_538_542_97e-18);
const TWENTY_FOURTH: (f64, f64) = (0.041_666_666_666_666_664, 2.312_964_634_635_742_7e-18);

/// `(a·b)` as `(rounded, error)`: the error term by a fused multiply-add (exact).
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// `Σ c[i]·z^i` by Horner.
#[inline(always)]
fn horner(z: f64, c: &[f64]) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc * z + ci)
}

/// `(sin x, cos x)` on every lane for `|x| ≤ T_LIMIT`, rounded once at the end: the reduction
/// `x = k·π/2 + r + r_lo` keeps the part of `r` that rounding drops (Cody–Waite in fdlibm's
/// three-part constant, then a two-sum), and the leading terms `r³/6` and `r⁴/24` of the
/// series are double-double products (`fma`), so the error before the last rounding is about
/// 0.01 ulp: the result is the correctly rounded value except within that distance of a
/// rounding boundary, and then one ulp off. A plain series (fdlibm's kernels) is off by its
/// correction term's rounding and the dropped reduction tail, up to 0.3 ulp before the last
/// rounding; it differed from libm in 11% of `from_euler`'s half angles, which moved
/// the near-gimbal-lock round trip of `tests/test_accuracy.py` over its 1e-15 rad bound.
/// Needs a hardware `fma` (the AVX2 and AVX-512 builds).
#[inline(always)]
pub(crate) fn sin_cos_lanes(x: &Lane) -> (Lane, Lane) {
    // r⁵·(1/120 − r²/5040 + …) and z³·(−1/720 + z/40320 − …), to r¹⁹ and z⁹ (truncation
    // below 1e-20 at |r| = π/4)
    const SIN_REST: [f64; 8] = [
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
        1.0 / 355_687_428_096_000.0,
        -1.0 / 121_645_100_408_832_000.0,
    ];
    const COS_REST: [f64; 7] = [
        -1.0 / 720.0,
        1.0 / 40320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
        -1.0 / 6_402_373_705_728_000.0,
    ];
    let (mut sin_out, mut cos_out) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        let k = (x[l] * FRAC_2_PI).round();
        // exact: k·PIO2_1 is, and x is within a factor 2 of it (Sterbenz) or k = 0
        let t = x[l] - k * PIO2_1;
        let w = k * PIO2_2;
        let y0 = t - w;
        let y1 = ((t - y0) - w) - k * PIO2_2T;
        let r = y0 + y1;
        let rl = (y0 - r) + y1;
        let (z, zl) = two_prod(r, r);
        // sin r = r − r³/6 + r⁵·S(z), with r³/6 = (v + vl)/6 in double-double
        let (v, vl0) = two_prod(z, r);
        let vl = vl0 + zl * r;
        let (c, cl0) = two_prod(v, -SIXTH.0);
        let cl = cl0 - (v * SIXTH.1 + vl * SIXTH.0);
        let h = v * z * horner(z, &SIN_REST);
        let s1 = r + c;
        let e1 = (r - s1) + c;
        let sin_r = s1 + (e1 + (cl + h + rl * (1.0 - 0.5 * z)));
        // sin(±0) = ±0, as libm (the reduction turned −0 into +0)
        let sin_r = if x[l] == 0.0 { x[l] } else { sin_r };
        // cos r = 1 − z/2 + z²/24 + z³·C(z), 1 − z/2 split as w + ew (exact, fdlibm's trick)
        let hz = 0.5 * z;
        let wc = 1.0 - hz;
        let ew = (1.0 - wc) - hz;
        let (zz, zzl0) = two_prod(z, z);
        let zzl = zzl0 + 2.0 * z * zl;
        let (p, pl0) = two_prod(zz, TWENTY_FOURTH.0);
        let pl = pl0 + (zz * TWENTY_FOURTH.1 + zzl * TWENTY_FOURTH.0);
        let g = zz * z * horner(z, &COS_REST);
        let u = wc + p;
        let eu = (wc - u) + p;
        let cos_r = u + (eu + ((ew - 0.5 * zl) + pl + g - rl * r));
        let quadrant = k - 4.0 * (k * 0.25).floor(); // 0, 1, 2 or 3
        (sin_out[l], cos_out[l]) = if quadrant == 0.0 {
            (sin_r, cos_r)
        } else if quadrant == 1.0 {
            (cos_r, -sin_r)
        } else if quadrant == 2.0 {
            (-sin_r, -cos_r)
        } else {
            (-cos_r, sin_r)
        };
    }
    (sin_out, cos_out)
}

crate::simd::simd_kernel! {
    /// Unit quaternions of Euler angles (3 per row) for the rows `start..start + out.len()/4`,
    /// on lane blocks: `Quat::from_euler`'s three elementary rotations, their half-angle sines
    /// and cosines by [`sin_cos_lanes`] (libm's, which do not vectorize, were the whole cost),
    /// multiplied in `Quat::from_euler`'s order. In f64 for both float types. Returns the rows
    /// written: all of them. The last short block is padded with zero angles; a row with a
    /// half angle beyond `T_LIMIT` takes the scalar formula on its own, so a row's result does
    /// not depend on its position. Call it only where `fma` is in hardware (not the baseline
    /// build, where `f64::mul_add` is a library call).
    pub(crate) fn from_euler_rows<T: Real>(angles: &[T], seq: EulerSeq, start: usize, out: &mut [T]) -> usize {
        let axes = seq.axes();
        let rows = out.len() / 4;
        let mut done = 0;
        while done < rows {
            let m = (rows - done).min(LANES);
            let a: [[T; LANES]; 3] =
                if m == LANES { load_rows(angles, 1, start + done) } else { load_rows_padded(angles, start + done, m, [T::ZERO; 3]) };
            let mut far = false;
            let mut q = [[[0.0; LANES]; 4]; 3];
            for (e, qe) in q.iter_mut().enumerate() {
                let mut h: Lane = [0.0; LANES];
                for l in 0..LANES {
                    let half = a[e][l].to_f64() * 0.5;
                    let bad = !(half.abs() <= T_LIMIT);
                    far |= bad;
                    h[l] = if bad { 0.0 } else { half };
                }
                let (sin, cos) = sin_cos_lanes(&h);
                qe[axes[e]] = sin;
                qe[3] = cos;
            }
            let r = if seq.extrinsic() { mul_lanes(&q[2], &mul_lanes(&q[1], &q[0])) } else { mul_lanes(&mul_lanes(&q[0], &q[1]), &q[2]) };
            let rows_out = &mut out[4 * done..4 * (done + m)];
            for (l, o) in rows_out.chunks_exact_mut(4).enumerate() {
                for c in 0..4 {
                    o[c] = T::from_f64(r[c][l]);
                }
            }
            if far {
                for (l, o) in rows_out.chunks_exact_mut(4).enumerate() {
                    if (0..3).any(|e| !((a[e][l].to_f64() * 0.5).abs() <= T_LIMIT)) {
                        Quat::from_euler(seq, [a[0][l], a[1][l], a[2][l]]).store(o);
                    }
                }
            }
            done += m;
        }
        done
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    #[test]
    fn lane_sin_cos_is_libm_to_the_last_bit_but_for_rare_boundary_cases() {
        // half Euler angles over [-2pi, 2pi] and some far ones; libm (glibc) is correctly
        // rounded but for rare cases, so the two may differ only where the exact value is
        // within our ~0.01 ulp of a rounding boundary
        let mut s = 5;
        let (mut n, mut differ) = (0usize, 0usize);
        for block in 0..400 {
            let mut x = [0.0; LANES];
            for v in x.iter_mut() {
                let scale = if block % 10 == 9 { 2e4 } else { 2.0 * PI };
                *v = (2.0 * lcg(&mut s) - 1.0) * scale;
            }
            if block == 0 {
                x[..8].copy_from_slice(&[0.0, -0.0, 1e-300, FRAC_PI_2, PI, -PI, 40f64.to_radians() * 0.5, 1e-8]);
            }
            let (sn, cs) = sin_cos_lanes(&x);
            for l in 0..LANES {
                for (got, want) in [(sn[l], x[l].sin()), (cs[l], x[l].cos())] {
                    n += 1;
                    if got != want {
                        differ += 1;
                        let ulp = f64::EPSILON * want.abs().max(f64::MIN_POSITIVE);
                        assert!((got - want).abs() <= ulp, "x = {:e}: {got:e} vs libm {want:e}", x[l]);
                    }
                }
            }
        }
        eprintln!("{differ} of {n} differ from libm by an ulp");
        assert!(differ * 200 <= n, "{differ} of {n} differ from libm");
        let (sn, _) = sin_cos_lanes(&[-0.0; LANES]);
        assert!(sn[0] == 0.0 && sn[0].is_sign_negative(), "sin(-0) = -0");
    }

    #[test]
    fn lane_from_euler_equals_the_libm_product_for_every_sequence() {
        let mut s = 3;
        for seq in EulerSeq::all() {
            for n in [1, 63, 64, 130] {
                let mut angles: Vec<f64> = (0..3 * n).map(|_| (2.0 * lcg(&mut s) - 1.0) * 2.0 * PI).collect();
                if n == 130 {
                    angles[7] = 3e5; // beyond T_LIMIT: the scalar formula
                    angles[8] = FRAC_PI_2;
                }
                let mut out = vec![0.0; 4 * n];
                assert_eq!(from_euler_rows(&angles, seq, 0, &mut out), n);
                for r in 0..n {
                    let want = Quat::from_euler(seq, [angles[3 * r], angles[3 * r + 1], angles[3 * r + 2]]);
                    for c in 0..4 {
                        let d = (out[4 * r + c] - want.to_array()[c]).abs();
                        assert!(d <= 4.0 * f64::EPSILON, "{seq:?} row {r}: {:?} vs {want:?}", &out[4 * r..4 * r + 4]);
                    }
                }
            }
        }
    }
}
