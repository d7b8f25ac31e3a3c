//! The optional interop features (`src/interop.rs`), each section compiled only with its
//! feature (`make test` runs this file once per feature). References are the other crates'
//! own operations: glam's and nalgebra's rotation matrices and vector rotation of the
//! converted quaternion must match quatkit's, entry by entry in the same (row, column).

#[allow(unused_imports)]
use quatkit::{EulerRot, Mat3, Quat, Vec3};

#[allow(dead_code)]
fn sample() -> Quat<f64> {
    Quat::from_axis_angle(Vec3::new(1.0, -2.0, 0.5).try_normalize().unwrap(), 0.9)
}

#[cfg(feature = "serde")]
#[test]
fn serde_writes_arrays_and_sequence_names_and_reads_them_back() {
    let q = Quat::from_xyzw(0.0f64, 0.0, 0.6, 0.8);
    assert_eq!(serde_json::to_string(&q).unwrap(), "[0.0,0.0,0.6,0.8]");
    assert_eq!(serde_json::from_str::<Quat<f64>>("[0.0,0.0,0.6,0.8]").unwrap(), q);
    let v = Vec3::new(1.0f32, 2.0, 3.0);
    assert_eq!(serde_json::from_str::<Vec3<f32>>(&serde_json::to_string(&v).unwrap()).unwrap(), v);
    let m = q.to_mat3();
    assert_eq!(serde_json::from_str::<Mat3<f64>>(&serde_json::to_string(&m).unwrap()).unwrap(), m);
    assert_eq!(serde_json::to_string(&EulerRot::ZYXEx).unwrap(), "\"zyx\"");
    assert_eq!(serde_json::from_str::<EulerRot>("\"XZX\"").unwrap(), EulerRot::XZX);
    assert!(serde_json::from_str::<EulerRot>("\"xxz\"").is_err());
    assert!(serde_json::from_str::<Quat<f64>>("[1.0,2.0]").is_err());
}

#[cfg(feature = "mint")]
#[test]
fn mint_round_trips_and_keeps_matrix_entries() {
    let q = sample();
    let mq: mint::Quaternion<f64> = q.into();
    assert_eq!((mq.v.x, mq.v.y, mq.v.z, mq.s), (q.x, q.y, q.z, q.w));
    assert_eq!(Quat::from(mq), q);
    let v = Vec3::new(1.0f32, 2.0, 3.0);
    assert_eq!(Vec3::from(mint::Vector3::from(v)), v);
    let m = q.to_mat3();
    let rows: mint::RowMatrix3<f64> = m.into();
    let cols: mint::ColumnMatrix3<f64> = m.into();
    // entry (row 0, column 1) in both layouts
    assert_eq!(rows.x.y, m.m[0][1]);
    assert_eq!(cols.y.x, m.m[0][1]);
    assert_eq!(Mat3::from(rows), m);
    assert_eq!(Mat3::from(cols), m);
}

#[cfg(feature = "approx")]
#[test]
fn approx_compares_component_wise() {
    use approx::{assert_abs_diff_eq, assert_relative_eq, assert_ulps_eq};
    let q = sample();
    let r = Quat::from_xyzw(q.x + 1e-17, q.y, q.z, q.w);
    assert_abs_diff_eq!(q, r);
    assert_relative_eq!(q, r);
    assert_ulps_eq!(q, r);
    assert!(approx::abs_diff_ne!(q, -q, epsilon = 1e-3));
    assert_relative_eq!(q.to_mat3(), q.normalize().to_mat3(), epsilon = 1e-15);
    assert_abs_diff_eq!(q * Vec3::X, q.to_mat3() * Vec3::X, epsilon = 1e-15);
}

#[cfg(feature = "bytemuck")]
#[test]
fn bytemuck_casts_slices_to_scalars_and_back() {
    let qs = vec![Quat::from_xyzw(1.0f32, 2.0, 3.0, 4.0), Quat::IDENTITY];
    let flat: &[f32] = bytemuck::cast_slice(&qs);
    assert_eq!(flat, &[1.0, 2.0, 3.0, 4.0, 0.0, 0.0, 0.0, 1.0]);
    let back: &[Quat<f32>] = bytemuck::cast_slice(flat);
    assert_eq!(back, &qs[..]);
    let vs: &[Vec3<f64>] = bytemuck::cast_slice(&[1.0f64, 2.0, 3.0, 4.0, 5.0, 6.0]);
    assert_eq!(vs[1], Vec3::new(4.0, 5.0, 6.0));
    let m: Mat3<f64> = bytemuck::cast([1.0f64, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    assert_eq!(m.m[1][0], 4.0);
    assert_eq!(bytemuck::bytes_of(&Quat::<f64>::IDENTITY).len(), 32);
    assert_eq!(<Quat<f64> as bytemuck::Zeroable>::zeroed().to_array(), [0.0; 4]);
}

#[cfg(feature = "glam")]
#[test]
fn glam_conversions_are_the_same_rotation() {
    let q = sample();
    let g: glam::DQuat = q.into();
    let v = Vec3::new(0.3, -1.2, 2.0);
    let gv = g * glam::DVec3::from(v);
    assert!((Vec3::from(gv) - q * v).length() < 1e-15);
    // glam's matrix of the converted quaternion, converted back, is quatkit's matrix
    let gm: Mat3<f64> = glam::DMat3::from_quat(g).into();
    for r in 0..3 {
        for c in 0..3 {
            assert!((gm.m[r][c] - q.to_mat3().m[r][c]).abs() < 1e-15, "({r}, {c})");
        }
    }
    assert_eq!(glam::DMat3::from(q.to_mat3()), glam::DMat3::from(gm));
    assert_eq!(Quat::from(g), q);
    let f: glam::Quat = Quat::<f32>::IDENTITY.into();
    assert_eq!(f, glam::Quat::IDENTITY);
    for seq in EulerRot::ALL {
        let ge: glam::EulerRot = seq.into();
        assert_eq!(EulerRot::from(ge), seq);
        let a = [0.4, -0.3, 1.1];
        let ours = Quat::from_euler(seq, a);
        let theirs = Quat::from(glam::DQuat::from_euler(ge, a[0], a[1], a[2]));
        assert!(ours.angle_between(theirs) < 1e-14, "{seq}");
    }
}

#[cfg(feature = "nalgebra")]
#[test]
fn nalgebra_conversions_are_the_same_rotation() {
    let q = sample();
    let n: nalgebra::UnitQuaternion<f64> = q.into();
    let v = Vec3::new(0.3, -1.2, 2.0);
    let nv = n.transform_vector(&v.into());
    assert!((Vec3::from(nv) - q * v).length() < 1e-15);
    let nm: Mat3<f64> = n.to_rotation_matrix().into();
    for r in 0..3 {
        for c in 0..3 {
            assert!((nm.m[r][c] - q.to_mat3().m[r][c]).abs() < 1e-15, "({r}, {c})");
        }
    }
    assert_eq!(Mat3::from(nalgebra::Matrix3::from(q.to_mat3())), q.to_mat3());
    let raw: nalgebra::Quaternion<f32> = Quat::from_xyzw(1.0f32, 2.0, 3.0, 4.0).into();
    assert_eq!((raw.w, raw.i, raw.j, raw.k), (4.0, 1.0, 2.0, 3.0));
    assert_eq!(Quat::from(raw), Quat::from_xyzw(1.0, 2.0, 3.0, 4.0));
    assert!(Quat::from(n).angle_between(q) < 1e-15);
}
