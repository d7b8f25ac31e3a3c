//! Polar and affine decomposition: reconstruction, orthogonality, special cases.

use proptest::prelude::*;
use quatkit::affine::{compose_affine, decompose_affine};
use quatkit::polar::{polar, svd3, Method};
use quatkit::{Mat3, Quat, Vec3};

fn frob(m: &Mat3<f64>) -> f64 {
    m.m.iter().flatten().map(|v| v * v).sum::<f64>().sqrt()
}

fn diff(a: &Mat3<f64>, b: &Mat3<f64>) -> f64 {
    let mut d = *a;
    for r in 0..3 {
        for c in 0..3 {
            d.m[r][c] -= b.m[r][c];
        }
    }
    frob(&d)
}

fn matrix() -> impl Strategy<Value = Mat3<f64>> {
    prop::array::uniform9(-3.0f64..3.0).prop_map(|a| Mat3::from_row_major(&a))
}

proptest! {
    #[test]
    fn polar_reconstructs_for_both_methods(m in matrix()) {
        for method in [Method::Svd, Method::Newton] {
            let p = polar(&m, false, method).unwrap();
            prop_assert!(diff(&(p.q * p.s), &m) <= 64.0 * f64::EPSILON * frob(&m).max(1e-300));
            prop_assert!(diff(&(p.q.transpose() * p.q), &Mat3::IDENTITY) <= 32.0 * f64::EPSILON);
            prop_assert!(diff(&p.s, &p.s.transpose()) == 0.0);
        }
    }

    #[test]
    fn svd_reconstructs(m in matrix()) {
        let (u, s, v) = svd3(&m);
        let mut us = u;
        for r in 0..3 { for c in 0..3 { us.m[r][c] *= s[c]; } }
        prop_assert!(diff(&(us * v.transpose()), &m) <= 64.0 * f64::EPSILON * frob(&m).max(1e-300));
        prop_assert!(s[0] >= s[1] && s[1] >= s[2] && s[2] >= 0.0);
    }

    #[test]
    fn affine_round_trip(m in matrix(), t in prop::array::uniform3(-5.0f64..5.0)) {
        prop_assume!(m.determinant().abs() > 1e-3);
        let p = decompose_affine(&m, Vec3::from_array(t), Quat::IDENTITY).unwrap();
        let (back, tb) = compose_affine(&p);
        prop_assert!(diff(&back, &m) <= 1e-13 * frob(&m));
        prop_assert!((tb - Vec3::from_array(t)).length() == 0.0);
        prop_assert!(p.f == 1.0 || p.f == -1.0);
        prop_assert!((m.determinant() < 0.0) == (p.f < 0.0));
    }
}

#[test]
fn singular_matrices_take_the_svd_path_without_nan() {
    let rank1 = Mat3::from_rows([[1.0, 0.0, 2.0], [2.0, 0.0, 4.0], [3.0, 0.0, 6.0]]);
    let zero = Mat3::from_rows([[0.0f64; 3]; 3]);
    for m in [rank1, zero] {
        let p = polar(&m, false, Method::Newton).unwrap();
        assert!(p.used_svd && p.iterations == 0);
        assert!(p.q.is_finite() && p.s.is_finite());
        assert!((p.q.determinant() - 1.0).abs() < 1e-14);
    }
    assert!(polar(&Mat3::from_rows([[f64::NAN; 3]; 3]), false, Method::Svd).is_err());
}
