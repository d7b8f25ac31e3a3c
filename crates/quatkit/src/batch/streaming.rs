//! The streaming kernels' block loops — renormalized composition, rotating vectors, rotation
//! matrices — as plain loops over fixed-width rows, compiled for AVX-512 and AVX2 as well as
//! the baseline (`multiversion`); the matrix formula they share with `Quat::to_mat3` is
//! `crate::quat::matrix_entries` (the core owns it; batch kernels call down into it).
//!
//! Why plain loops: these kernels are a few dozen multiply-adds per row, so moving the data
//! costs as much as the arithmetic. An earlier version transposed 64 rows into per-component
//! lane arrays and back (as `lanes.rs` does for slerp, where the transcendental work is worth
//! it); measured on 1000 rows in cache that was slower than letting the compiler vectorize
//! the row loop itself: compose 5.0 → 2.6, rotate 5.3 → 3.0, to_matrix 7.2 → 4.6 ns per row.
//!
//! Each function does all rows of its block and returns how many it wrote (the block-kernel
//! convention of `zip2_blocks`/`map_blocks`); the rows are the scalar methods'
//! (`Quat::renormalize` of a product, `Quat::mul_vec3`, `Quat::to_mat3`) written out in the
//! same operation order, so results are bit-for-bit those of the scalar code (tested).

use crate::quat::matrix_entries;
use crate::real::Real;

/// Calls `f(a_row, b_row, out_row)` for the rows `start..start + out.len()/WO` of operands of
/// widths `WA`, `WB` given once (stride 0) or per row (1). Rows paired one to one are walked
/// with `chunks_exact`, which the compiler vectorizes; a broadcast operand is indexed.
#[inline(always)]
fn each_row<T: Real, const WA: usize, const WB: usize, const WO: usize>(
    (a, sa): (&[T], usize),
    (b, sb): (&[T], usize),
    start: usize,
    out: &mut [T],
    f: impl Fn(&[T], &[T], &mut [T]),
) -> usize {
    let rows = out.len() / WO;
    if (sa, sb) == (1, 1) {
        let pairs = a[WA * start..].chunks_exact(WA).zip(b[WB * start..].chunks_exact(WB));
        for (o, (x, y)) in out.chunks_exact_mut(WO).zip(pairs) {
            f(x, y, o);
        }
    } else {
        for (k, o) in out.chunks_exact_mut(WO).enumerate() {
            let (i, j) = (WA * sa * (start + k), WB * sb * (start + k));
            f(&a[i..i + WA], &b[j..j + WB], o);
        }
    }
    rows
}

crate::simd::simd_kernel! {
    /// Hamilton products `a·b` renormalized like `Quat::renormalize` (one Newton step when
    /// `| |q|² − 1 | < 1e-6`, else a division by the norm; both computed, one selected) for the
    /// rows `start..start + out.len()/4`. Returns the rows written (all of them).
    pub(crate) fn compose_normalized_rows<T: Real>(
        a: &[T],
        b: &[T],
        (sa, sb): (usize, usize),
        start: usize,
        out: &mut [T],
    ) -> usize {
        let (half, one, tiny) = (T::HALF, T::ONE, T::from_f64(1e-6));
        // `Quat::mul` then `Quat::renormalize`, written out in the same operation order (so the
        // results are the same bits) on plain locals, which the compiler vectorizes better
        each_row::<T, 4, 4, 4>((a, sa), (b, sb), start, out, |p, q, o| {
            let (px, py, pz, pw) = (p[0], p[1], p[2], p[3]);
            let (qx, qy, qz, qw) = (q[0], q[1], q[2], q[3]);
            let x = pw * qx + px * qw + (py * qz - pz * qy);
            let y = pw * qy + py * qw + (pz * qx - px * qz);
            let z = pw * qz + pz * qw + (px * qy - py * qx);
            let w = pw * qw - (px * qx + py * qy + pz * qz);
            let n2 = x * x + y * y + z * z + w * w;
            let delta = n2 - one;
            let (newton, exact) = (one - half * delta, one / n2.sqrt());
            let s = if delta.abs() < tiny { newton } else { exact };
            o.copy_from_slice(&[x * s, y * s, z * s, w * s]);
        })
    }
}

crate::simd::simd_kernel! {
    /// `q·v·q*` (or with `q*` when `inverse`), `Quat::mul_vec3`'s form: the rotation matrix
    /// (`s = 2/|q|²`) times `v`, for the rows `start..start + out.len()/3`. Returns the rows
    /// written (all of them).
    pub(crate) fn rotate_rows<T: Real>(
        q: &[T],
        v: &[T],
        (sq, sv): (usize, usize),
        inverse: bool,
        start: usize,
        out: &mut [T],
    ) -> usize {
        // `q*` is `q` with the vector part negated (exact), so one loop serves both directions
        let sign = if inverse { -T::ONE } else { T::ONE };
        // `Quat::mul_vec3` (`to_mat3` times `v`) written out in the same operation order
        each_row::<T, 4, 3, 3>((q, sq), (v, sv), start, out, |u, x, o| {
            let m = matrix_entries(u[0] * sign, u[1] * sign, u[2] * sign, u[3]);
            let (vx, vy, vz) = (x[0], x[1], x[2]);
            o.copy_from_slice(&[
                m[0] * vx + m[1] * vy + m[2] * vz,
                m[3] * vx + m[4] * vy + m[5] * vz,
                m[6] * vx + m[7] * vy + m[8] * vz,
            ]);
        })
    }
}

crate::simd::simd_kernel! {
    /// Rotation matrices of (not necessarily unit) quaternions, `Quat::to_mat3`'s formula, for
    /// the rows `start..start + out.len()/9`. Returns the rows written (all of them).
    pub(crate) fn to_matrix_rows<T: Real>(q: &[T], start: usize, out: &mut [T]) -> usize {
        for (o, u) in out.chunks_exact_mut(9).zip(q[4 * start..].chunks_exact(4)) {
            o.copy_from_slice(&matrix_entries(u[0], u[1], u[2], u[3]));
        }
        out.len() / 9
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quat::Quat;

    fn quats<T: Real>(n: usize, seed: u64) -> Vec<T> {
        let mut s = seed;
        let mut next = || {
            s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            ((s >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        };
        (0..n)
            .flat_map(|_| {
                let q = [next(), next(), next(), next()];
                let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
                q.map(|x| x / norm)
            })
            .map(T::from_f64)
            .collect()
    }

    fn same<T: Real>(fast: &[T], slow: &[T], what: &str) {
        for (i, (f, w)) in fast.iter().zip(slow).enumerate() {
            assert_eq!(f.to_f64().to_bits(), w.to_f64().to_bits(), "{what} [{i}]");
        }
    }

    fn block_loops_match_the_scalar_methods<T: Real>() {
        for n in [0usize, 1, 63, 64, 65, 200, 1000] {
            let (a, b) = (quats::<T>(n + 2, 3), quats::<T>(n + 2, 5));
            let (a, b) = (&a[4..], &b[4..]); // unaligned
            let v: Vec<T> = quats::<T>(n + 1, 9).chunks(4).flat_map(|c| [c[0], c[1], c[2]]).collect();
            for (sa, sb) in [(1, 1), (0, 1), (1, 0)] {
                let (a1, b1) = (if sa == 0 { &a[..4] } else { a }, if sb == 0 { &b[..4] } else { b });
                // rows from an offset `start`, as a thread's share of a batch
                let start = usize::from(n > 1);
                let m = n - start;
                let mut fast = vec![T::ZERO; 4 * m];
                assert_eq!(compose_normalized_rows(a1, b1, (sa, sb), start, &mut fast), m);
                for k in 0..m {
                    let i = start + k;
                    let want = (Quat::load(&a1[4 * sa * i..]) * Quat::load(&b1[4 * sb * i..])).renormalize();
                    same(&fast[4 * k..4 * k + 4], &want.to_array(), "compose");
                }
                let vs = if sb == 0 { &v[..3] } else { &v[..] };
                for inverse in [false, true] {
                    let mut fast = vec![T::ZERO; 3 * m];
                    assert_eq!(rotate_rows(a1, vs, (sa, sb), inverse, start, &mut fast), m);
                    for k in 0..m {
                        let i = start + k;
                        let q = Quat::load(&a1[4 * sa * i..]);
                        let q = if inverse { q.conjugate() } else { q };
                        let want = q.mul_vec3(crate::vec3::Vec3::load(&vs[3 * sb * i..]));
                        same(&fast[3 * k..3 * k + 3], &want.to_array(), "rotate");
                    }
                }
            }
            let mut fast = vec![T::ZERO; 9 * n];
            assert_eq!(to_matrix_rows(a, 0, &mut fast), n);
            for i in 0..n {
                let want: Vec<T> = Quat::load(&a[4 * i..]).to_mat3().m.iter().flatten().copied().collect();
                same(&fast[9 * i..9 * i + 9], &want, "to_matrix");
            }
        }
    }

    #[test]
    fn block_loops_equal_the_scalar_methods() {
        block_loops_match_the_scalar_methods::<f64>();
        block_loops_match_the_scalar_methods::<f32>();
    }
}
