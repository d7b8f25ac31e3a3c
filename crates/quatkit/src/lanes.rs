//! Lane primitives and the lane kernels built on them: many elements at a time, written as
//! loops over fixed-size lane arrays that the compiler turns into SIMD instructions. The
//! kernels are compiled for AVX-512, AVX2+FMA and the baseline and the build is chosen at run
//! time by [`crate::simd`] (which `QUATKIT_SIMD` can lower). The primitives (`atan_unit`,
//! `sinc_cos`, `mul_lanes`, `exp_pure_lanes`, the slerps) are `#[inline(always)]` so each
//! build compiles them with its own instructions; both `batch` (element-wise slerp, rotation
//! vectors, Euler angles) and `spline` (the curve evaluator) use them, which is why they live
//! here and not in either.
//!
//! The scalar slerp spends its time in `atan2` and two `sin` calls from libm, which do not
//! vectorize. Here they are replaced by polynomials evaluated on all lanes at once:
//!
//! - the half angle `u = atan(r)`, `r = |q1 − q0| / |q1 + q0| ∈ [0, 1]`, by reduction to
//!   `|z| ≤ tan(π/16)` around `0`, `π/8` or `π/4` (`atan r = φ + atan((r − tan φ)/(1 + r tan φ))`)
//!   and the Taylor series of `atan z` to `z²⁵` (truncation below 1e-19);
//! - `sinc x = sin x / x`: its Taylor series to `x¹⁶` for `|x| ≤ π/4` (no division, exact at
//!   0), otherwise Cody–Waite reduction by `π/2` (two-part constant, exact for the `|x| ≤ 1e5`
//!   handled here) and the sine or cosine series of the remainder by quadrant.
//!
//! The arithmetic is done in f64 for both float types (f32 inputs are widened), so the lane
//! path is as accurate as the scalar one: the tests compare them element by element (within
//! 4 eps·(|1 − t| + |t|) per component, and bit-equal ends), and the mpmath accuracy tests run on this path. Chunks whose
//! `t` is beyond ±1e5 (extrapolation far outside the keys) go through the scalar code one by
//! one; a batch's last, short block is padded and runs the lanes (so an element's result
//! does not depend on where it sits in the batch or how long the batch is).

use crate::quat::Quat;
use crate::real::Real;

/// Elements per block: long enough that each lane loop is a real loop, which the compiler
/// vectorizes (eight-element arrays were unrolled into scalar code instead).
pub(crate) const LANES: usize = 64;

/// Largest `|t|` the lane path takes (then `|tθ| ≤ 1e5·π/2`, inside the reduction's range).
pub(crate) const T_LIMIT: f64 = 1e5;

const TAN_PI_16: f64 = 0.198_912_367_379_658_02;
const TAN_3PI_16: f64 = 0.668_178_637_919_298_9;
const TAN_PI_8: f64 = 0.414_213_562_373_095_03;
const FRAC_PI_8: f64 = core::f64::consts::FRAC_PI_8;
const FRAC_PI_4: f64 = core::f64::consts::FRAC_PI_4;
const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
/// `π/2` in two parts: 33 significant bits (so `k·PIO2_HI` is exact for `|k| < 2²⁰`) and
/// the rest (fdlibm's `pio2_1`, `pio2_1t`).
const PIO2_HI: f64 = 1.570_796_326_734_125_6;
const PIO2_LO: f64 = 6.077_100_506_506_192e-11;

pub(crate) type Lane = [f64; LANES];

/// `atan r` for `r ∈ [0, 1]`, every lane: reduction to `|z| ≤ tan(π/16)` around `φ = 0`,
/// `π/8` or `π/4`, then `Σ (−1)ʲ z²ʲ⁺¹/(2j + 1)`, j = 0..12. Branch-free (selects), so the
/// lane loops vectorize.
#[inline(always)]
pub(crate) fn atan_unit(r: &Lane) -> Lane {
    let mut phi = [0.0; LANES];
    let mut z = [0.0; LANES];
    for l in 0..LANES {
        let high = r[l] > TAN_3PI_16;
        let mid = r[l] > TAN_PI_16;
        let tan_phi = if high {
            1.0
        } else if mid {
            TAN_PI_8
        } else {
            0.0
        };
        phi[l] = if high {
            FRAC_PI_4
        } else if mid {
            FRAC_PI_8
        } else {
            0.0
        };
        let reduced = (r[l] - tan_phi) / (1.0 + r[l] * tan_phi);
        // exact (z = r) on the first interval, where small angles need full relative accuracy
        z[l] = if mid { reduced } else { r[l] };
    }
    let mut acc = [0.0; LANES];
    for j in (0..13).rev() {
        let c = if j % 2 == 0 { 1.0 } else { -1.0 } / (2 * j + 1) as f64;
        for l in 0..LANES {
            acc[l] = acc[l] * (z[l] * z[l]) + c;
        }
    }
    let mut out = [0.0; LANES];
    for l in 0..LANES {
        out[l] = phi[l] + acc[l] * z[l];
    }
    out
}

/// `(sin r / r, cos r)` for `|r| ≤ π/4` from `r²`: Taylor to `r¹⁸`, every lane.
#[inline(always)]
pub(crate) fn sinc_cos_small(r2: &Lane) -> (Lane, Lane) {
    let (mut s, mut c) = ([0.0; LANES], [0.0; LANES]);
    for k in (0..=9).rev() {
        let k2 = (2 * k) as f64;
        let (ds, dc) = (1.0 / ((k2 + 2.0) * (k2 + 3.0)), 1.0 / ((k2 + 1.0) * (k2 + 2.0)));
        for l in 0..LANES {
            s[l] = 1.0 - r2[l] * s[l] * ds;
            c[l] = 1.0 - r2[l] * c[l] * dc;
        }
    }
    (s, c)
}

/// `(sin x / x, cos x)` for `|x| ≤ 1e5·π/2`, every lane: Cody–Waite reduction by `π/2` to
/// `|r| ≤ π/4` and the series of the remainder by quadrant. Where `|x| < π/4` the reduction
/// leaves `r = x` exactly (`k = 0`) and the series of `x` itself is the result (no division,
/// exact at 0), so one series pair serves both ranges.
#[inline(always)]
pub(crate) fn sinc_cos(x: &Lane) -> (Lane, Lane) {
    let mut r = [0.0; LANES];
    let mut k = [0.0; LANES];
    let mut r2 = [0.0; LANES];
    for l in 0..LANES {
        k[l] = (x[l] * FRAC_2_PI).round();
        r[l] = (x[l] - k[l] * PIO2_HI) - k[l] * PIO2_LO;
        r2[l] = r[l] * r[l];
    }
    let (s, c) = sinc_cos_small(&r2);
    let (mut sinc_out, mut cos_out) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        let quadrant = k[l] - 4.0 * (k[l] * 0.25).floor(); // 0, 1, 2 or 3
        let sin_r = s[l] * r[l];
        let (sin_x, cos_x) = if quadrant == 0.0 {
            (sin_r, c[l])
        } else if quadrant == 1.0 {
            (c[l], -sin_r)
        } else if quadrant == 2.0 {
            (-sin_r, -c[l])
        } else {
            (-c[l], sin_r)
        };
        sinc_out[l] = if k[l] == 0.0 { s[l] } else { sin_x / x[l] };
        cos_out[l] = cos_x;
    }
    (sinc_out, cos_out)
}

/// `sin x / x` (see [`sinc_cos`]).
#[inline(always)]
fn sinc(x: &Lane) -> Lane {
    sinc_cos(x).0
}

/// Slerp on eight f64 elements (components by lane: `a[c][l]`), the same formula as
/// `Quat::slerp`: shorter arc, `θ = 2·atan2(|b − a|, |b + a|)`, sinc weights, lerp for
/// coincident ends.
#[inline(always)]
fn slerp_lanes(a: &[Lane; 4], b: &[Lane; 4], t: &Lane) -> [Lane; 4] {
    let mut b = *b;
    let (mut minus, mut plus) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        let d = a[0][l] * b[0][l] + a[1][l] * b[1][l] + a[2][l] * b[2][l] + a[3][l] * b[3][l];
        let sign = if d < 0.0 { -1.0 } else { 1.0 };
        for bc in b.iter_mut() {
            bc[l] *= sign;
        }
        let (mut m, mut p) = (0.0, 0.0);
        for c in 0..4 {
            m += (b[c][l] - a[c][l]) * (b[c][l] - a[c][l]);
            p += (b[c][l] + a[c][l]) * (b[c][l] + a[c][l]);
        }
        minus[l] = m.sqrt() / p.sqrt();
        plus[l] = p;
    }
    let half = atan_unit(&minus);
    let mut theta = [0.0; LANES];
    let (mut ut, mut tt) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        theta[l] = 2.0 * half[l];
        ut[l] = (1.0 - t[l]) * theta[l];
        tt[l] = t[l] * theta[l];
    }
    let (s, su, st) = (sinc(&theta), sinc(&ut), sinc(&tt));
    let mut out = [[0.0; LANES]; 4];
    for l in 0..LANES {
        let (w0, w1) = ((1.0 - t[l]) * su[l] / s[l], t[l] * st[l] / s[l]);
        for c in 0..4 {
            let lerp = a[c][l] + (b[c][l] - a[c][l]) * t[l];
            out[c][l] = if theta[l] == 0.0 { lerp } else { a[c][l] * w0 + b[c][l] * w1 };
        }
    }
    out
}

/// The slerp of `a` and `b` (`slerp_long`'s curve) in the exponential form, from the
/// nearer end: `a·exp(u·ω)` for `u ≤ ½`, `b·exp((u − 1)·ω)` beyond (`log(b*·a) = −ω`), one
/// sine and cosine per time instead of three sines, and `u = 0`, `u = 1` give `a`, `b`
/// exactly. `ω = log(a*·b)` is fixed per segment (`w[0..3]`, and `w[3] = |ω| = θ`, the arc
/// angle): the spline evaluators keep it for their fixed control pairs. Lanes with `θ` NaN
/// (the builder's mark for antipodal ends) or `|u|` beyond `FAR_T` get `scalar[l] = true`
/// and a placeholder.
#[inline(always)]
pub(crate) fn slerp_exp_lanes(
    a: &[Lane; 4],
    b: &[Lane; 4],
    w: &[Lane; 4],
    u: &Lane,
    scalar: &mut [bool; LANES],
) -> [Lane; 4] {
    let (mut x, mut f) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        let bad = w[3][l].is_nan() || !(u[l].abs() <= crate::quat::interpolation::FAR_T);
        scalar[l] |= bad;
        f[l] = if bad {
            0.0
        } else if u[l] > 0.5 {
            u[l] - 1.0
        } else {
            u[l]
        };
        x[l] = f[l] * if bad { 0.0 } else { w[3][l] };
    }
    exp_from_nearer_end(a, b, w, &f, &x, u)
}

/// `base·(v·f·sinc x, cos x)` with `base = a` where `u ≤ ½` and `b` beyond: the last step
/// of the exponential-form slerps (`x = f·|v|`).
#[inline(always)]
fn exp_from_nearer_end(a: &[Lane; 4], b: &[Lane; 4], v: &[Lane; 4], f: &Lane, x: &Lane, u: &Lane) -> [Lane; 4] {
    let (s, c) = sinc_cos(x);
    let mut e = [[0.0; LANES]; 4];
    let mut base = [[0.0; LANES]; 4];
    for l in 0..LANES {
        let k = f[l] * s[l];
        for j in 0..3 {
            e[j][l] = v[j][l] * k;
        }
        e[3][l] = c[l];
        for j in 0..4 {
            base[j][l] = if u[l] > 0.5 { b[j][l] } else { a[j][l] };
        }
    }
    mul_lanes(&base, &e)
}

/// `Quat::slerp_long(p, q, u)` on lane blocks in the exponential form from the nearer end
/// (see [`slerp_exp_lanes`]): `d = p*·q`, its angle `φ = atan2(|d.v|, d.w)` by the lane
/// atan, `ω = d.v·φ/|d.v|`, then one sine and cosine (the ratio form takes three sines).
/// Lanes with exactly antipodal ends (the scalar tie-break) or `|u|` beyond `FAR_T` get
/// `scalar[l] = true` and a placeholder. `u = 0`, `u = 1` give `p`, `q` exactly.
#[inline(always)]
pub(crate) fn slerp_log_lanes(p: &[Lane; 4], q: &[Lane; 4], u: &Lane, scalar: &mut [bool; LANES]) -> [Lane; 4] {
    let pc = [p[0].map(|x| -x), p[1].map(|x| -x), p[2].map(|x| -x), p[3]];
    let d = mul_lanes(&pc, q);
    let (mut ratio, mut vn) = ([0.0; LANES], [0.0; LANES]);
    let (mut wide, mut neg) = ([false; LANES], [false; LANES]);
    for l in 0..LANES {
        let n = (d[0][l] * d[0][l] + d[1][l] * d[1][l] + d[2][l] * d[2][l]).sqrt();
        let dw = d[3][l];
        let bad = (n == 0.0 && dw < 0.0) || !(u[l].abs() <= crate::quat::interpolation::FAR_T);
        scalar[l] |= bad;
        vn[l] = n;
        // atan2(n, dw) from the atan of a ratio in [0, 1]
        wide[l] = n > dw.abs();
        neg[l] = dw < 0.0;
        ratio[l] = if bad || (n == 0.0 && dw == 0.0) {
            0.0
        } else if wide[l] {
            dw.abs() / n
        } else {
            n / dw.abs()
        };
    }
    let at = atan_unit(&ratio);
    let (mut x, mut f) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        let half_pi = core::f64::consts::FRAC_PI_2;
        let phi = match (wide[l], neg[l]) {
            (false, false) => at[l],
            (false, true) => core::f64::consts::PI - at[l],
            (true, false) => half_pi - at[l],
            (true, true) => half_pi + at[l],
        };
        let g = if scalar[l] {
            0.0
        } else if u[l] > 0.5 {
            u[l] - 1.0
        } else {
            u[l]
        };
        x[l] = g * phi;
        // φ/|d.v| → 1 as the ends meet (d = identity)
        f[l] = if vn[l] == 0.0 { g } else { g * phi / vn[l] };
    }
    exp_from_nearer_end(p, q, &d, &f, &x, u)
}

/// Hamilton products `a·b` on lane blocks (`Quat`'s `Mul`, same order of operations).
#[inline(always)]
pub(crate) fn mul_lanes(a: &[Lane; 4], b: &[Lane; 4]) -> [Lane; 4] {
    let mut o = [[0.0; LANES]; 4];
    for l in 0..LANES {
        let (px, py, pz, pw) = (a[0][l], a[1][l], a[2][l], a[3][l]);
        let (rx, ry, rz, rw) = (b[0][l], b[1][l], b[2][l], b[3][l]);
        o[0][l] = pw * rx + px * rw + (py * rz - pz * ry);
        o[1][l] = pw * ry + py * rw + (pz * rx - px * rz);
        o[2][l] = pw * rz + pz * rw + (px * ry - py * rx);
        o[3][l] = pw * rw - (px * rx + py * ry + pz * rz);
    }
    o
}

/// `exp` of pure quaternions `(v, 0)`, `(v·sinc|v|, cos|v|)`, on lane blocks; lanes with
/// `|v|` beyond the reduction's range (or NaN) get `scalar[l] = true` and a placeholder.
#[inline(always)]
pub(crate) fn exp_pure_lanes(v: &[Lane; 3], scalar: &mut [bool; LANES]) -> [Lane; 4] {
    let mut a = [0.0; LANES];
    for l in 0..LANES {
        let n = (v[0][l] * v[0][l] + v[1][l] * v[1][l] + v[2][l] * v[2][l]).sqrt();
        let bad = !(n <= T_LIMIT);
        scalar[l] |= bad;
        a[l] = if bad { 0.0 } else { n };
    }
    let (s, c) = sinc_cos(&a);
    let mut o = [[0.0; LANES]; 4];
    for l in 0..LANES {
        for k in 0..3 {
            o[k][l] = v[k][l] * s[l];
        }
        o[3][l] = c[l];
    }
    o
}

crate::simd::simd_kernel! {
    /// Slerps the elements `start..start + out.len()/4` (of the broadcast batch: `s0`, `s1`,
    /// `st` are 0 for an operand given once, 1 otherwise) in lane arrays; returns how many
    /// leading elements it wrote: all of them.
    ///
    /// An element's result depends only on its own inputs, never on its position or the batch
    /// length (so a batch split into chunks gives bit-identical results, the contract of
    /// `quatkit.dask`): the last, short block runs the same lane code padded with identity
    /// rows, and an element whose `|t|` is beyond [`T_LIMIT`] (or NaN) takes the scalar slerp on
    /// its own instead of sending its whole block (and every later one) to the scalar path.
    pub(crate) fn slerp_rows<T: Real>(
        q0: &[T],
        q1: &[T],
        t: &[T],
        (s0, s1, st): (usize, usize, usize),
        start: usize,
        out: &mut [T],
    ) -> usize {
        let rows = out.len() / 4;
        let mut done = 0;
        while done < rows {
            let base = start + done;
            let m = (rows - done).min(LANES);
            let mut tl = [0.0f64; LANES];
            for (l, x) in tl.iter_mut().enumerate().take(m) {
                *x = t[st * (base + l)].to_f64();
            }
            let far = tl.iter().any(|x| !(x.abs() <= T_LIMIT));
            if far {
                // the lanes compute garbage-free values at t = 0 there; overwritten below
                tl.iter_mut().for_each(|x| *x = if x.abs() <= T_LIMIT { *x } else { 0.0 });
            }
            let mut a = [[0.0f64; LANES]; 4];
            let mut b = [[0.0f64; LANES]; 4];
            a[3] = [1.0; LANES];
            b[3] = [1.0; LANES];
            for l in 0..m {
                for c in 0..4 {
                    a[c][l] = q0[4 * s0 * (base + l) + c].to_f64();
                    b[c][l] = q1[4 * s1 * (base + l) + c].to_f64();
                }
            }
            let r = slerp_lanes(&a, &b, &tl);
            for l in 0..m {
                for c in 0..4 {
                    out[4 * (done + l) + c] = T::from_f64(r[c][l]);
                }
            }
            if far {
                for l in 0..m {
                    let i = base + l;
                    if !(t[st * i].to_f64().abs() <= T_LIMIT) {
                        let o = &mut out[4 * (done + l)..4 * (done + l + 1)];
                        Quat::load(&q0[4 * s0 * i..]).slerp(Quat::load(&q1[4 * s1 * i..]), t[st * i]).store(o);
                    }
                }
            }
            done += m;
        }
        done
    }
}

crate::simd::simd_kernel! {
    /// Unit quaternions of rotation vectors, `Quat::from_scaled_axis`'s formula
    /// `(r·sinc(|r|/2)/2, cos(|r|/2))` with [`sinc_cos`] on lane blocks, in f64 for both float
    /// types (libm's `sin`/`cos` and the scalar series were ~90% of the time). Returns the rows
    /// written: all of them. As in [`slerp_rows`], the last short block is padded (zero vectors)
    /// and a row whose half angle is beyond the reduction's range (or NaN) takes the scalar
    /// formula on its own, so every row's result is independent of its position in the batch.
    pub(crate) fn from_rotvec_rows<T: Real>(r: &[T], start: usize, out: &mut [T]) -> usize {
        let rows = out.len() / 4;
        let mut done = 0;
        while done < rows {
            let m = (rows - done).min(LANES);
            let v: [[T; LANES]; 3] =
                if m == LANES { load_rows(r, 1, start + done) } else { load_rows_padded(r, start + done, m, [T::ZERO; 3]) };
            let mut vf = [[0.0f64; LANES]; 3];
            let mut half = [0.0; LANES];
            for l in 0..LANES {
                for c in 0..3 {
                    vf[c][l] = v[c][l].to_f64();
                }
                half[l] = (vf[0][l] * vf[0][l] + vf[1][l] * vf[1][l] + vf[2][l] * vf[2][l]).sqrt() * 0.5;
            }
            let far = half.iter().any(|h| !(*h <= T_LIMIT));
            if far {
                half.iter_mut().for_each(|h| *h = if *h <= T_LIMIT { *h } else { 0.0 });
            }
            let (s, c) = sinc_cos(&half);
            let rows_out = &mut out[4 * done..4 * (done + m)];
            for l in 0..m {
                let k = 0.5 * s[l];
                rows_out[4 * l..4 * l + 4].copy_from_slice(&[
                    T::from_f64(vf[0][l] * k),
                    T::from_f64(vf[1][l] * k),
                    T::from_f64(vf[2][l] * k),
                    T::from_f64(c[l]),
                ]);
            }
            if far {
                for l in 0..m {
                    let h = (vf[0][l] * vf[0][l] + vf[1][l] * vf[1][l] + vf[2][l] * vf[2][l]).sqrt() * 0.5;
                    if !(h <= T_LIMIT) {
                        let row = &r[3 * (start + done + l)..];
                        Quat::from_scaled_axis(crate::vec3::Vec3::load(row)).store(&mut rows_out[4 * l..4 * l + 4]);
                    }
                }
            }
            done += m;
        }
        done
    }
}

/// The scalar slerp for the rows the lane path left (see [`slerp_rows`]).
pub(crate) fn slerp_rest<T: Real>(
    q0: &[T],
    q1: &[T],
    t: &[T],
    (s0, s1, st): (usize, usize, usize),
    start: usize,
    out: &mut [T],
) {
    for (k, o) in out.chunks_exact_mut(4).enumerate() {
        let i = start + k;
        Quat::load(&q0[4 * s0 * i..]).slerp(Quat::load(&q1[4 * s1 * i..]), t[st * i]).store(o);
    }
}

/// Rows `base..base + LANES` of an operand of width `W` with stride 0 (one element, given
/// once) or 1, transposed to lanes (`out[c][l]`). The stride test is outside the lane loop,
/// so each case is a plain loop the compiler vectorizes.
#[inline(always)]
pub(crate) fn load_rows<T: Real, const W: usize>(x: &[T], stride: usize, base: usize) -> [[T; LANES]; W] {
    let mut out = [[T::ZERO; LANES]; W];
    if stride == 0 {
        for (c, lane) in out.iter_mut().enumerate() {
            *lane = [x[c]; LANES];
        }
    } else {
        let rows = &x[W * base..W * (base + LANES)];
        for l in 0..LANES {
            for c in 0..W {
                out[c][l] = rows[W * l + c];
            }
        }
    }
    out
}

/// Rows `base..base + m` (`m ≤ LANES`) of a stride-1 operand of width `W` transposed to
/// lanes, the lanes past `m` filled with `pad`: the last, short block of a batch runs the
/// lane code like every other block.
#[inline(always)]
pub(crate) fn load_rows_padded<T: Real, const W: usize>(
    x: &[T],
    base: usize,
    m: usize,
    pad: [T; W],
) -> [[T; LANES]; W] {
    let mut out = [[T::ZERO; LANES]; W];
    for l in 0..LANES {
        for c in 0..W {
            out[c][l] = if l < m { x[W * (base + l) + c] } else { pad[c] };
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(state: &mut u64) -> f64 {
        *state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((*state >> 11) as f64) / ((1u64 << 53) as f64)
    }

    fn unit(state: &mut u64) -> [f64; 4] {
        let mut q = [0.0; 4];
        for c in &mut q {
            *c = 2.0 * lcg(state) - 1.0;
        }
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.map(|x| x / n)
    }

    #[test]
    fn polynomial_pieces_match_libm_to_an_ulp_or_two() {
        let mut s = 7u64;
        for _ in 0..300 {
            let r: Lane = core::array::from_fn(|_| lcg(&mut s));
            let x: Lane = core::array::from_fn(|_| (lcg(&mut s) - 0.5) * 2.0e3);
            let (at, sc) = (atan_unit(&r), sinc(&x));
            for l in 0..LANES {
                let e = (at[l] - r[l].atan()).abs();
                assert!(e <= 2.0 * f64::EPSILON * r[l].atan().max(f64::MIN_POSITIVE), "atan {}: {e}", r[l]);
                let want = x[l].sin() / x[l];
                let tol = 4.0 * f64::EPSILON * (1.0 / x[l].abs()).max(want.abs());
                assert!((sc[l] - want).abs() <= tol, "sinc {}", x[l]);
            }
        }
        let edges = [0.0, 1e-300, 1e-8, 0.785, 0.786, core::f64::consts::FRAC_PI_2, core::f64::consts::PI, 1e5];
        let x: Lane = core::array::from_fn(|l| edges[l % edges.len()]);
        let sc = sinc(&x);
        for l in 0..LANES {
            let want = if x[l] == 0.0 { 1.0 } else { f64::sin(x[l]) / x[l] };
            assert!((sc[l] - want).abs() <= 4.0 * f64::EPSILON * want.abs().max(1.0 / x[l].max(1.0)));
        }
    }

    type SlerpKernel<T> = fn(&[T], &[T], &[T], (usize, usize, usize), usize, &mut [T]) -> usize;

    fn compare<T: Real>(kernel: SlerpKernel<T>, n: usize, offset: usize, scalar_t: bool, tol_ulps: f64) {
        let mut s = 11u64 + n as u64;
        let mut q0 = vec![T::from_f64(0.0); 4 * (n + offset)];
        let mut q1 = q0.clone();
        let mut t = vec![T::from_f64(0.0); n + offset + 4];
        for i in 0..n + offset + 4 {
            if i >= n + offset {
                t[i] = T::from_f64(0.3);
                continue;
            }
            let (a, b) = (unit(&mut s), unit(&mut s));
            for c in 0..4 {
                q0[4 * i + c] = T::from_f64(a[c]);
                q1[4 * i + c] = T::from_f64(if i % 5 == 0 { a[c] } else { b[c] });
            }
            t[i] = T::from_f64(match i % 7 {
                0 => 0.0,
                1 => 1.0,
                2 => -3.5,
                _ => lcg(&mut s) * 1.5 - 0.25,
            });
        }
        // unaligned: start `offset` elements in
        let (a, b, tt) = (&q0[4 * offset..], &q1[4 * offset..], &t[offset..offset + n.max(4)]);
        let strides = (1, 1, usize::from(!scalar_t));
        let tt = if scalar_t { &tt[3..4] } else { tt };
        let mut fast = vec![T::from_f64(0.0); 4 * n];
        let mut slow = fast.clone();
        let done = kernel(a, b, tt, strides, 0, &mut fast);
        assert_eq!(done, n);
        slerp_rest(a, b, tt, strides, done, &mut fast[4 * done..]);
        slerp_rest(a, b, tt, strides, 0, &mut slow);
        for i in 0..n {
            // components of unit quaternions: absolute error, scaled by the weights' size
            // (|1 − t| + |t|, which grows when slerp extrapolates)
            let ti = tt[strides.2 * i].to_f64();
            let ulp = T::EPSILON.to_f64() * ((1.0 - ti).abs() + ti.abs());
            for c in 0..4 {
                let (f, w) = (fast[4 * i + c].to_f64(), slow[4 * i + c].to_f64());
                assert!((f - w).abs() <= tol_ulps * ulp, "n {n} elem {i} comp {c}: {f} vs {w}");
            }
            // t = 0 and t = 1 give the ends exactly, like the scalar path
            if ti == 0.0 || ti == 1.0 {
                for c in 0..4 {
                    assert_eq!(fast[4 * i + c], slow[4 * i + c], "end at elem {i}");
                }
            }
        }
    }

    #[test]
    fn lane_path_equals_the_scalar_path_for_any_length_alignment_and_dtype() {
        for n in [0, 1, 7, 8, 9, 15, 16, 17, 100, 1003] {
            for offset in [0, 1, 3] {
                compare::<f64>(slerp_rows, n, offset, false, 4.0);
                compare::<f64>(slerp_rows, n, offset, true, 4.0);
                compare::<f32>(slerp_rows, n, offset, false, 4.0);
            }
        }
    }

    /// The AVX-512, AVX2 and baseline builds that `QUATKIT_SIMD` chooses between, each
    /// called directly (on a CPU without a build's instructions, its portable fallback runs).
    #[test]
    fn every_simd_build_stays_within_the_bound_of_the_scalar_path() {
        let f64_builds: [SlerpKernel<f64>; 3] =
            [slerp_rows::avx512::slerp_rows, slerp_rows::avx2::slerp_rows, slerp_rows::baseline::slerp_rows];
        let f32_builds: [SlerpKernel<f32>; 3] =
            [slerp_rows::avx512::slerp_rows, slerp_rows::avx2::slerp_rows, slerp_rows::baseline::slerp_rows];
        for n in [1, 64, 130, 1003] {
            for k in 0..3 {
                compare::<f64>(f64_builds[k], n, 1, false, 4.0);
                compare::<f64>(f64_builds[k], n, 0, true, 4.0);
                compare::<f32>(f32_builds[k], n, 0, false, 4.0);
            }
        }
        let mut s = 5u64;
        let r: Vec<f64> = (0..3 * 200).map(|i| (2.0 * lcg(&mut s) - 1.0) * [1e-9, 0.5, 3.0, 2e3][i % 4]).collect();
        type RotvecBuild = fn(&[f64], usize, &mut [f64]) -> usize;
        let rotvec_builds: [RotvecBuild; 3] = [
            from_rotvec_rows::avx512::from_rotvec_rows,
            from_rotvec_rows::avx2::from_rotvec_rows,
            from_rotvec_rows::baseline::from_rotvec_rows,
        ];
        for build in rotvec_builds {
            let mut out = vec![0.0; 4 * 200];
            assert_eq!(build(&r, 0, &mut out), 200);
            for i in 0..200 {
                let want = Quat::from_scaled_axis(crate::vec3::Vec3::load(&r[3 * i..])).to_array();
                for c in 0..4 {
                    let scale = if c == 3 { 1.0 } else { want[c].abs() };
                    assert!((out[4 * i + c] - want[c]).abs() <= 4.0 * f64::EPSILON * scale, "row {i} comp {c}");
                }
            }
        }
    }

    #[test]
    fn lane_from_rotvec_matches_the_scalar_path() {
        let mut s = 21u64;
        for n in [0usize, 63, 64, 130, 1000] {
            // magnitudes from 1e-12 to 3e4 rad, signed zeros, whole and quarter turns
            let mut r = Vec::with_capacity(3 * n);
            for m in 0..n {
                let scale = [1e-12, 1e-6, 0.3, 1.0, core::f64::consts::PI, core::f64::consts::TAU, 40.0, 3e4][m % 8];
                r.extend([0; 3].map(|_| (2.0 * lcg(&mut s) - 1.0) * scale));
                if m % 17 == 3 {
                    r[3 * m..3 * m + 3].copy_from_slice(&[-0.0, 0.0, -0.0]);
                }
            }
            for offset in [0usize, 1] {
                let r = &r[3 * offset.min(n)..];
                let m = r.len() / 3;
                let mut fast = vec![0.0; 4 * m];
                let done = from_rotvec_rows(r, 0, &mut fast);
                assert_eq!(done, m);
                for i in 0..done {
                    let want = Quat::from_scaled_axis(crate::vec3::Vec3::load(&r[3 * i..])).to_array();
                    for c in 0..4 {
                        let (f, w) = (fast[4 * i + c], want[c]);
                        // relative, so tiny angles keep their digits; w near 0 absolute
                        let scale = if c == 3 { 1.0 } else { w.abs() };
                        assert!((f - w).abs() <= 4.0 * f64::EPSILON * scale, "row {i} comp {c}: {f:e} vs {w:e}");
                    }
                }
            }
        }
    }

    #[test]
    fn far_extrapolation_falls_back_to_the_scalar_path_element_by_element() {
        let q0 = [0.0f64, 0.0, 0.0, 1.0].repeat(LANES);
        let q1 = [0.0f64, 0.0, 1.0, 0.0].repeat(LANES);
        let mut t = [0.25f64; LANES];
        t[5] = 1e6;
        let mut out = vec![0.0; 4 * LANES];
        assert_eq!(slerp_rows(&q0, &q1, &t, (1, 1, 1), 0, &mut out), LANES);
        let far = Quat::load(&q0[..]).slerp(Quat::load(&q1[..]), 1e6).to_array();
        assert_eq!(&out[20..24], &far[..]);
        // the in-range neighbours keep the lane result they have in a block without it
        let mut alone = vec![0.0; 4];
        slerp_rows(&q0[..4], &q1[..4], &t[..1], (1, 1, 1), 0, &mut alone);
        assert_eq!(&out[..4], &alone[..]);
    }
}
