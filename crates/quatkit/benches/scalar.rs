//! Scalar quaternion operations against glam and nalgebra (f64), criterion.
//!
//! Inputs are generated up front from a fixed seed and cycled, so the compiler cannot fold
//! the work away (STYLE.md, glam's habit). Run: `cargo bench -p quatkit --bench scalar`.
#![allow(missing_docs)] // criterion's macros generate undocumented items

use criterion::{criterion_group, criterion_main, Criterion};
use quatkit::{EulerSeq, Quat, Vec3};
use std::hint::black_box;

const N: usize = 1024;

/// xorshift64*: a tiny deterministic generator (no rand dependency).
fn uniforms(seed: u64, n: usize) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        })
        .collect()
}

fn quats(seed: u64) -> Vec<[f64; 4]> {
    uniforms(seed, 4 * N)
        .chunks_exact(4)
        .map(|c| {
            let n = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]).sqrt().max(1e-3);
            [c[0] / n, c[1] / n, c[2] / n, c[3] / n]
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let a = quats(1);
    let b = quats(2);
    let v: Vec<[f64; 3]> = uniforms(3, 3 * N).chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let qa: Vec<Quat<f64>> = a.iter().map(|q| Quat::from_array(*q)).collect();
    let qb: Vec<Quat<f64>> = b.iter().map(|q| Quat::from_array(*q)).collect();
    let qv: Vec<Vec3<f64>> = v.iter().map(|x| Vec3::from_array(*x)).collect();
    let ga: Vec<glam::DQuat> = a.iter().map(|q| glam::DQuat::from_array(*q)).collect();
    let gb: Vec<glam::DQuat> = b.iter().map(|q| glam::DQuat::from_array(*q)).collect();
    let gv: Vec<glam::DVec3> = v.iter().map(|x| glam::DVec3::from_array(*x)).collect();
    let na: Vec<nalgebra::UnitQuaternion<f64>> = a
        .iter()
        .map(|q| nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q[3], q[0], q[1], q[2])))
        .collect();
    let nb: Vec<nalgebra::UnitQuaternion<f64>> = b
        .iter()
        .map(|q| nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q[3], q[0], q[1], q[2])))
        .collect();
    let nv: Vec<nalgebra::Vector3<f64>> = v.iter().map(|x| nalgebra::Vector3::new(x[0], x[1], x[2])).collect();
    let mats: Vec<_> = qa.iter().map(|q| q.to_mat3()).collect();
    let gmats: Vec<_> = ga.iter().map(|q| glam::DMat3::from_quat(*q)).collect();
    let nmats: Vec<_> = na.iter().map(|q| q.to_rotation_matrix()).collect();
    let seq = EulerSeq::parse("ZYX").unwrap();

    macro_rules! cycle {
        ($group:expr, $name:expr, |$i:ident| $body:expr) => {
            $group.bench_function($name, |bch| {
                let mut $i = 0usize;
                bch.iter(|| {
                    $i = ($i + 1) % N;
                    black_box($body)
                })
            });
        };
    }
    let mut g = c.benchmark_group("mul");
    cycle!(g, "quatkit", |i| qa[i] * qb[i]);
    cycle!(g, "glam", |i| ga[i] * gb[i]);
    cycle!(g, "nalgebra", |i| na[i] * nb[i]);
    g.finish();
    let mut g = c.benchmark_group("mul_vec3");
    cycle!(g, "quatkit", |i| qa[i].mul_vec3(qv[i]));
    cycle!(g, "glam", |i| ga[i].mul_vec3(gv[i]));
    cycle!(g, "nalgebra", |i| na[i] * nv[i]);
    g.finish();
    let mut g = c.benchmark_group("to_mat3");
    cycle!(g, "quatkit", |i| qa[i].to_mat3());
    cycle!(g, "glam", |i| glam::DMat3::from_quat(ga[i]));
    cycle!(g, "nalgebra", |i| na[i].to_rotation_matrix());
    g.finish();
    let mut g = c.benchmark_group("from_mat3");
    cycle!(g, "quatkit", |i| Quat::from_mat3(&mats[i]));
    cycle!(g, "glam", |i| glam::DQuat::from_mat3(&gmats[i]));
    cycle!(g, "nalgebra", |i| nalgebra::UnitQuaternion::from_rotation_matrix(&nmats[i]));
    g.finish();
    let mut g = c.benchmark_group("slerp");
    cycle!(g, "quatkit", |i| qa[i].slerp(qb[i], 0.3));
    cycle!(g, "quatkit approx", |i| qa[i].slerp_approx(qb[i], 0.3));
    cycle!(g, "glam", |i| ga[i].slerp(gb[i], 0.3));
    cycle!(g, "nalgebra", |i| na[i].slerp(&nb[i], 0.3));
    g.finish();
    let mut g = c.benchmark_group("euler ZYX");
    cycle!(g, "quatkit to_euler", |i| qa[i].to_euler(seq));
    cycle!(g, "glam to_euler", |i| ga[i].to_euler(glam::EulerRot::ZYX));
    cycle!(g, "nalgebra euler_angles", |i| na[i].euler_angles());
    cycle!(g, "quatkit from_euler", |i| Quat::from_euler(seq, [v[i][0], v[i][1], v[i][2]]));
    cycle!(g, "glam from_euler", |i| glam::DQuat::from_euler(glam::EulerRot::ZYX, v[i][0], v[i][1], v[i][2]));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
