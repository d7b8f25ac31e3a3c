//! Batch kernels on many rotations at once: a `Vec<Quat>` of Euler-angle rotations, its
//! vectors rotated in one call, the slerp between two sets, and the chordal mean, each
//! checked against a closed form (`cargo run --example batch`).

use quatkit::{batch, EulerRot, Quat, Vec3};

fn main() -> quatkit::Result<()> {
    let n = 10_000;
    // yaw angles spread symmetrically over (-1.5, 1.5) rad, three angles per row
    let yaws: Vec<f64> = (0..n).map(|i| ((i as f64 + 0.5) / n as f64 - 0.5) * 3.0).collect();
    let angles: Vec<f64> = yaws.iter().flat_map(|&a| [a, 0.0, 0.0]).collect();
    let mut q = vec![0.0; 4 * n];
    batch::from_euler(&angles, EulerRot::ZYX, &mut q)?;

    // every rotation applied to x: (cos a, sin a, 0)
    let x = [1.0, 0.0, 0.0];
    let mut v = vec![0.0; 3 * n];
    batch::rotate(&q, &x, false, &mut v)?;
    for (a, r) in yaws.iter().zip(v.chunks_exact(3)) {
        assert!((r[0] - a.cos()).abs() < 1e-15 && (r[1] - a.sin()).abs() < 1e-15 && r[2] == 0.0);
    }

    // halfway to the identity: half the yaw
    let identity = Quat::<f64>::IDENTITY.to_array();
    let mut mid = vec![0.0; 4 * n];
    batch::slerp(&identity, &q, &[0.5], &mut mid)?;
    for (a, m) in yaws.iter().zip(mid.chunks_exact(4)) {
        let got = Quat::from_xyzw(m[0], m[1], m[2], m[3]);
        assert!(got.angle_between(Quat::from_axis_angle(Vec3::Z, a / 2.0)) < 1e-15);
    }

    // the chordal mean of yaws symmetric about zero is the identity
    let mut mean = [0.0; 4];
    batch::mean(&q, None, 1, &mut mean)?;
    assert!(Quat::from_array(mean).angle_between(Quat::IDENTITY) < 1e-12, "{mean:?}");
    println!(
        "{n} rotations: rotated, slerped and averaged; mean {:.3e} rad from the identity",
        Quat::from_array(mean).angle()
    );
    Ok(())
}
