//! Property tests shared by f32 and f64: one body per property, instantiated for both
//! types by `properties!`. Tolerances are multiples of each type's epsilon.

use proptest::prelude::*;
use quatkit::{batch, EulerSeq, Mat3, Quat, Real, Vec3};

/// Uniform unit quaternions (normalized 4-D Gaussian-like samples from bounded uniforms,
/// rejecting tiny norms).
fn unit_quat<T: Real>() -> impl Strategy<Value = Quat<T>> {
    prop::array::uniform4(-1.0f64..1.0).prop_filter("norm", |a| a.iter().map(|v| v * v).sum::<f64>() > 1e-2).prop_map(
        |a| {
            let n = a.iter().map(|v| v * v).sum::<f64>().sqrt();
            Quat::from_xyzw(T::from_f64(a[0] / n), T::from_f64(a[1] / n), T::from_f64(a[2] / n), T::from_f64(a[3] / n))
        },
    )
}

fn vec3<T: Real>() -> impl Strategy<Value = Vec3<T>> {
    prop::array::uniform3(-10.0f64..10.0)
        .prop_map(|a| Vec3::new(T::from_f64(a[0]), T::from_f64(a[1]), T::from_f64(a[2])))
}

fn eps<T: Real>(k: f64) -> f64 {
    k * T::EPSILON.to_f64()
}

/// Component-wise `|a - b| <= tol` (as a proptest failure, not a panic).
fn close<T: Real>(a: &[T], b: &[T], tol: f64) -> Result<(), TestCaseError> {
    for (x, y) in a.iter().zip(b) {
        prop_assert!((x.to_f64() - y.to_f64()).abs() <= tol, "{a:?} vs {b:?}");
    }
    Ok(())
}

fn vdist<T: Real>(a: Vec3<T>, b: Vec3<T>) -> f64 {
    (a - b).length().to_f64()
}

macro_rules! properties {
    ($modname:ident, $t:ty) => {
        mod $modname {
            use super::*;
            type T = $t;

            proptest! {
                #[test]
                fn q_and_minus_q_rotate_alike(q in unit_quat::<T>(), v in vec3::<T>()) {
                    let scale = 1.0 + v.length().to_f64();
                    prop_assert!(vdist(q.mul_vec3(v), (-q).mul_vec3(v)) <= eps::<T>(8.0) * scale);
                }

                #[test]
                fn q_times_inverse_is_identity(q in unit_quat::<T>(), s in 0.1f64..10.0) {
                    let g = q * T::from_f64(s);
                    let one = g * g.inverse();
                    prop_assert!((one.w.to_f64() - 1.0).abs() <= eps::<T>(8.0));
                    prop_assert!(one.vector().length().to_f64() <= eps::<T>(8.0));
                }

                #[test]
                fn mul_vec3_equals_matrix_product(q in unit_quat::<T>(), v in vec3::<T>()) {
                    let scale = 1.0 + v.length().to_f64();
                    prop_assert!(vdist(q.mul_vec3(v), q.to_mat3() * v) <= eps::<T>(16.0) * scale);
                }

                #[test]
                fn composition_applies_right_operand_first(a in unit_quat::<T>(), b in unit_quat::<T>(), v in vec3::<T>()) {
                    let scale = 1.0 + v.length().to_f64();
                    prop_assert!(vdist((a * b).mul_vec3(v), a.mul_vec3(b.mul_vec3(v))) <= eps::<T>(32.0) * scale);
                }

                #[test]
                fn matrix_round_trip(q in unit_quat::<T>()) {
                    let back = Quat::from_mat3(&q.to_mat3());
                    prop_assert!(back.angle_between(q).to_f64() <= eps::<T>(8.0));
                    let checked = Quat::try_from_mat3(&q.to_mat3()).unwrap();
                    prop_assert!(checked.angle_between(q).to_f64() <= eps::<T>(8.0));
                }

                #[test]
                fn nearest_rotation_of_a_scaled_rotation_is_the_rotation(q in unit_quat::<T>(), s in 0.5f64..2.0) {
                    let r = q.to_mat3();
                    let mut m = r;
                    for row in m.m.iter_mut() { for v in row.iter_mut() { *v *= T::from_f64(s); } }
                    prop_assert!(Quat::from_mat3_nearest(&m).angle_between(q).to_f64() <= eps::<T>(32.0));
                }

                #[test]
                fn euler_round_trip_all_sequences(q in unit_quat::<T>()) {
                    for seq in EulerSeq::all() {
                        let (angles, _) = q.to_euler(seq);
                        let back = Quat::from_euler(seq, angles);
                        prop_assert!(back.angle_between(q).to_f64() <= eps::<T>(16.0), "{:?}", seq);
                    }
                }

                #[test]
                fn davenport_matches_euler_for_basis_axes(q in unit_quat::<T>()) {
                    let basis = [Vec3::<T>::X, Vec3::Y, Vec3::Z];
                    for seq in EulerSeq::all() {
                        let axes = seq.axes().map(|a| basis[a]);
                        let (angles, _) = q.to_davenport(axes, seq.extrinsic());
                        let back = Quat::from_davenport(&axes, &angles, seq.extrinsic()).unwrap();
                        prop_assert!(back.angle_between(q).to_f64() <= eps::<T>(32.0), "{:?}", seq);
                    }
                }

                #[test]
                fn rotation_vector_round_trip(q in unit_quat::<T>()) {
                    let back = Quat::from_scaled_axis(q.to_scaled_axis());
                    prop_assert!(back.angle_between(q).to_f64() <= eps::<T>(16.0));
                    prop_assert!(q.to_scaled_axis().length().to_f64() <= std::f64::consts::PI * (1.0 + eps::<T>(4.0)));
                }

                #[test]
                fn mrp_round_trip(q in unit_quat::<T>()) {
                    let back = Quat::from_mrp(q.to_mrp());
                    prop_assert!(back.angle_between(q).to_f64() <= eps::<T>(16.0));
                }

                #[test]
                fn exp_inverts_ln(q in unit_quat::<T>(), s in 0.2f64..5.0) {
                    let g = q * T::from_f64(s);
                    let back = g.ln().exp();
                    prop_assert!((back - g).length().to_f64() <= eps::<T>(16.0) * s);
                }

                #[test]
                fn slerp_is_unit_hits_ends_and_has_constant_speed(a in unit_quat::<T>(), b in unit_quat::<T>()) {
                    prop_assert_eq!(a.slerp(b, T::ZERO), a);
                    let end = if a.dot(b) < T::ZERO { -b } else { b };
                    prop_assert_eq!(a.slerp(b, T::ONE), end);
                    let total = a.angle_between(b).to_f64();
                    let n = 8;
                    let mut prev = a;
                    for k in 1..=n {
                        let q = a.slerp(b, T::from_f64(k as f64 / n as f64));
                        prop_assert!((q.length().to_f64() - 1.0).abs() <= eps::<T>(8.0));
                        let step = prev.angle_between(q).to_f64();
                        prop_assert!((step - total / n as f64).abs() <= eps::<T>(64.0), "step {} of {}", step, total);
                        prev = q;
                    }
                }

                #[test]
                fn rotation_arc_maps_from_to_to(a in vec3::<T>(), b in vec3::<T>()) {
                    prop_assume!(a.length().to_f64() > 0.1 && b.length().to_f64() > 0.1);
                    let q = Quat::try_from_rotation_arc(a, b).unwrap();
                    let (ua, ub) = (a.try_normalize().unwrap(), b.try_normalize().unwrap());
                    prop_assert!(vdist(q.mul_vec3(ua), ub) <= eps::<T>(64.0) / (1.0 + ua.dot(ub).to_f64()).max(1e-3));
                }

                #[test]
                fn batch_kernels_equal_scalar_loops(qs in prop::collection::vec(unit_quat::<T>(), 1..20), v in vec3::<T>()) {
                    let flat: Vec<T> = qs.iter().flat_map(|q| q.to_array()).collect();
                    let n = qs.len();
                    let mut out4 = vec![T::ZERO; 4 * n];
                    batch::compose(&flat, &flat, &mut out4).unwrap();
                    for i in 0..n { prop_assert_eq!(&out4[4 * i..4 * i + 4], &(qs[i] * qs[i]).to_array()[..]); }
                    let mut out3 = vec![T::ZERO; 3 * n];
                    batch::rotate(&flat, &v.to_array(), false, &mut out3).unwrap();
                    for i in 0..n { prop_assert_eq!(&out3[3 * i..3 * i + 3], &qs[i].mul_vec3(v).to_array()[..]); }
                    let mut out9 = vec![T::ZERO; 9 * n];
                    batch::to_matrix(&flat, &mut out9).unwrap();
                    for i in 0..n { prop_assert_eq!(&out9[9 * i..9 * i + 9], &qs[i].to_mat3().to_row_major()[..]); }
                    batch::from_matrix(&out9, true, &mut out4).unwrap();
                    for i in 0..n {
                        let m = Mat3::from_row_major(&qs[i].to_mat3().to_row_major());
                        prop_assert_eq!(&out4[4 * i..4 * i + 4], &Quat::from_mat3(&m).to_array()[..]);
                    }
                    batch::to_rotvec(&flat, &mut out3).unwrap();
                    for i in 0..n { prop_assert_eq!(&out3[3 * i..3 * i + 3], &qs[i].to_scaled_axis().to_array()[..]); }
                    batch::from_rotvec(&out3.clone(), &mut out4).unwrap();
                    for i in 0..n {
                        let r = Vec3::new(out3[3 * i], out3[3 * i + 1], out3[3 * i + 2]);
                        // the lane kernels (f64 polynomials) run every row, short batches
                        // included, so that a row's result never depends on the batch split
                        // (tests/chunk_invariance.rs): equal to the scalar code to rounding
                        close(&out4[4 * i..4 * i + 4], &Quat::from_scaled_axis(r).to_array(), eps::<T>(8.0))?;
                    }
                    let seq = EulerSeq::parse("ZXY").unwrap();
                    batch::to_euler(&flat, seq, &mut out3).unwrap();
                    for i in 0..n {
                        let want = qs[i].to_euler(seq).0;
                        for c in 0..3 {
                            // on the circle: an angle at ±π may come out at either end
                            let d = (out3[3 * i + c].to_f64() - want[c].to_f64()).abs();
                            prop_assert!(d.min((d - 2.0 * std::f64::consts::PI).abs()) <= eps::<T>(8.0 * std::f64::consts::PI));
                        }
                    }
                    let t: Vec<T> = (0..n).map(|i| T::from_f64(i as f64 / n as f64)).collect();
                    batch::slerp(&flat, &flat[..4], &t, &mut out4).unwrap();
                    for i in 0..n { close(&out4[4 * i..4 * i + 4], &qs[i].slerp(qs[0], t[i]).to_array(), eps::<T>(8.0))?; }
                    let mut ang = vec![T::ZERO; n];
                    batch::magnitude(&flat, &mut ang).unwrap();
                    for i in 0..n { prop_assert_eq!(ang[i], qs[i].angle()); }
                    batch::angle_between(&flat, &flat[..4], &mut ang).unwrap();
                    for i in 0..n { prop_assert_eq!(ang[i], qs[i].angle_between(qs[0])); }
                    let unary: [(fn(&[T], &mut [T]) -> quatkit::Result<()>, fn(Quat<T>) -> Quat<T>); 6] = [
                        (batch::conjugate, |q| q.conjugate()),
                        (batch::inverse, |q| q.inverse()),
                        (batch::normalize, |q| q.normalize()),
                        (batch::canonical, |q| q.canonical()),
                        (batch::exp, |q| q.exp()),
                        (batch::ln, |q| q.ln()),
                    ];
                    for (kernel, scalar) in unary {
                        kernel(&flat, &mut out4).unwrap();
                        for i in 0..n { prop_assert_eq!(&out4[4 * i..4 * i + 4], &scalar(qs[i]).to_array()[..]); }
                    }
                    batch::compose_normalized(&flat, &flat[..4], &mut out4).unwrap();
                    for i in 0..n { prop_assert_eq!(&out4[4 * i..4 * i + 4], &(qs[i] * qs[0]).renormalize().to_array()[..]); }
                    batch::powf(&flat, &t, &mut out4).unwrap();
                    for i in 0..n { prop_assert_eq!(&out4[4 * i..4 * i + 4], &qs[i].powf(t[i]).to_array()[..]); }
                    batch::to_mrp(&flat, &mut out3).unwrap();
                    for i in 0..n { prop_assert_eq!(&out3[3 * i..3 * i + 3], &qs[i].to_mrp().to_array()[..]); }
                    batch::from_mrp(&out3.clone(), &mut out4).unwrap();
                    for i in 0..n {
                        let p = Vec3::new(out3[3 * i], out3[3 * i + 1], out3[3 * i + 2]);
                        prop_assert_eq!(&out4[4 * i..4 * i + 4], &Quat::from_mrp(p).to_array()[..]);
                    }
                    batch::to_euler(&flat, seq, &mut out3).unwrap();
                    batch::from_euler(&out3.clone(), seq, &mut out4).unwrap();
                    for i in 0..n {
                        let a = [out3[3 * i], out3[3 * i + 1], out3[3 * i + 2]];
                        // lane sines and cosines (batch/euler_lanes.rs), not libm's: within eps
                        let want = Quat::from_euler(seq, a).to_array();
                        for c in 0..4 {
                            prop_assert!((out4[4 * i + c] - want[c]).abs().to_f64() <= 6.0 * T::EPSILON.to_f64(), "from_euler row {} comp {}", i, c);
                        }
                    }
                    for (kernel, scalar) in [
                        (batch::nlerp as fn(&[T], &[T], &[T], &mut [T]) -> quatkit::Result<()>, Quat::nlerp as fn(Quat<T>, Quat<T>, T) -> Quat<T>),
                        (batch::lerp, Quat::lerp),
                        (batch::slerp_long, Quat::slerp_long),
                    ] {
                        kernel(&flat, &flat[..4], &t, &mut out4).unwrap();
                        for i in 0..n { prop_assert_eq!(&out4[4 * i..4 * i + 4], &scalar(qs[i], qs[0], t[i]).to_array()[..]); }
                    }
                    let mut out16 = vec![T::ZERO; 16 * n];
                    batch::to_matrix4(&flat, true, &mut out16).unwrap();
                    for i in 0..n { prop_assert_eq!(&out16[16 * i..16 * i + 16], &qs[i].to_mat4_opengl()[..]); }
                }
            }
        }
    };
}

properties!(f64_properties, f64);
properties!(f32_properties, f32);
