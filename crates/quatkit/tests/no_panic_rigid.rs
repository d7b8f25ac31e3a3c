//! The rigid-motion kernels (`batch::pose_*`, `batch::dq_*`) and `DualQuat` methods on bad
//! data: empty, mismatched and ragged lengths, NaN, inf, zeros, subnormal and huge values,
//! for f64 and f32. Each call must return (never panic), and an `Ok` must be finite output.

use quatkit::{batch, DualQuat, Quat, Real, Vec3};

fn values<T: Real>() -> Vec<T> {
    [0.0, 1.0, -1.0, 0.5, 1e-310, 1e300, -1e300, f64::NAN, f64::INFINITY, 3.0].iter().map(|&x| T::from_f64(x)).collect()
}

/// `n` elements of `w` scalars drawn cyclically from the value set (offset `k`).
fn data<T: Real>(n: usize, w: usize, k: usize) -> Vec<T> {
    let v = values::<T>();
    (0..n * w).map(|i| v[(i * 7 + k) % v.len()]).collect()
}

fn finite<T: Real>(out: &[T]) -> bool {
    out.iter().all(|x| x.is_finite())
}

fn check<T: Real>(name: &str, r: quatkit::Result<()>, out: &[T]) {
    if r.is_ok() {
        assert!(finite(out), "{name}: Ok with non-finite output");
    }
}

/// A unary kernel with its name and input/output widths.
type Unary<T> = (&'static str, fn(&[T], &mut [T]) -> quatkit::Result<()>, usize, usize);

fn run<T: Real>() {
    let unary: [Unary<T>; 11] = [
        ("pose_inverse", batch::pose_inverse, 7, 7),
        ("pose_from_matrix", batch::pose_from_matrix, 16, 7),
        ("pose_to_matrix", batch::pose_to_matrix, 7, 16),
        ("pose_to_dual_quat", batch::pose_to_dual_quat, 7, 8),
        ("pose_from_dual_quat", batch::pose_from_dual_quat, 8, 7),
        ("pose_to_exp_coords", batch::pose_to_exp_coords, 7, 6),
        ("pose_from_exp_coords", batch::pose_from_exp_coords, 6, 7),
        ("dq_inverse", batch::dq_inverse, 8, 8),
        ("dq_normalize", batch::dq_normalize, 8, 8),
        ("dq_exp", batch::dq_exp, 8, 8),
        ("dq_ln", batch::dq_ln, 8, 8),
    ];
    for (name, f, wi, wo) in unary {
        for n in [0usize, 1, 3, 40] {
            for k in 0..10 {
                let x = data::<T>(n, wi, k);
                let mut out = vec![T::ZERO; n * wo];
                check(name, f(&x, &mut out), &out);
                // ragged input and wrong output length
                let _ = f(&x[..x.len().saturating_sub(1)], &mut out);
                let _ = f(&x, &mut vec![T::ZERO; n * wo + 1]);
            }
        }
    }
    for n in [0usize, 1, 5] {
        for k in 0..10 {
            let a = data::<T>(n, 7, k);
            let b = data::<T>(n, 7, k + 3);
            let v = data::<T>(n, 3, k + 1);
            let t = data::<T>(n, 1, k + 2);
            let mut o7 = vec![T::ZERO; n * 7];
            let mut o3 = vec![T::ZERO; n * 3];
            let mut o8 = vec![T::ZERO; n * 8];
            check("pose_compose", batch::pose_compose(&a, &b, &mut o7), &o7);
            check("pose_apply", batch::pose_apply(&a, &v, false, &mut o3), &o3);
            check("pose_apply inv", batch::pose_apply(&a, &v, true, &mut o3), &o3);
            check("pose_pow", batch::pose_pow(&a, &t, &mut o7), &o7);
            check("pose_sclerp", batch::pose_sclerp(&a, &b, &t, &mut o7), &o7);
            let da = data::<T>(n, 8, k);
            let db = data::<T>(n, 8, k + 5);
            check("dq_mul", batch::dq_mul(&da, &db, &mut o8), &o8);
            check("dq_pow", batch::dq_pow(&da, &t, &mut o8), &o8);
            let mut o2 = vec![T::ZERO; n * 2];
            check("dq_norm", batch::dq_norm(&da, &mut o2), &o2);
            // mismatched counts
            let _ = batch::pose_compose(&a, &data::<T>(n + 2, 7, k), &mut o7);
            let _ = batch::pose_sclerp(&a, &b, &data::<T>(n + 2, 1, k), &mut o7);
            let w = data::<T>(n, 3, k);
            let mut ob = vec![T::ZERO; n * 7];
            let bones = data::<T>(3, 7, k);
            check("pose_blend", batch::pose_blend(&bones, &w, 5, &mut ob), &ob);
            let _ = batch::pose_blend(&bones, &w[..w.len().saturating_sub(1)], 0, &mut ob);
            let _ = batch::pose_blend(&[], &w, 0, &mut ob);
            check("pose_skin", batch::pose_skin(&bones, &w, &v, &mut o3), &o3);
            let _ = batch::pose_skin(&bones, &w[..w.len().saturating_sub(1)], &v, &mut o3);
            let _ = batch::pose_skin(&bones, &w, &v[..v.len().saturating_sub(1)], &mut o3);
            let _ = batch::pose_skin(&[], &w, &v, &mut o3);
            let _ = batch::pose_skin(&bones, &w, &v, &mut o7);
        }
    }
    // DualQuat methods on every value combination of a few patterns
    let v = values::<T>();
    for &x in &v {
        for &y in &v {
            let d = DualQuat::new(Quat::from_array([x, y, T::ZERO, T::ONE]), Quat::from_array([y, x, x, y]));
            let _ = d.exp();
            let _ = d.ln();
            let _ = d.try_normalize();
            let _ = d.inverse();
            let _ = d.powf(y);
            let _ = d.screw();
            let _ = d.sclerp(d.conjugate(), x);
            let _ = d.to_exp_coords();
            let _ = DualQuat::from_exp_coords(Vec3::new(x, y, x), Vec3::new(y, x, y));
            let _ = DualQuat::<T>::from_screw(d.screw());
        }
    }
}

#[test]
fn rigid_kernels_never_panic_f64() {
    run::<f64>();
}

#[test]
fn rigid_kernels_never_panic_f32() {
    run::<f32>();
}
