//! The small program of issue 17, as a Rust user writes it: Euler angles → rotate a vector →
//! slerp → a Catmull-Rom curve through keyframes → a rotation matrix. Every step checks its
//! result against a closed form, so `cargo run --example tour` fails loudly if one breaks.

use quatkit::spline::{Curve, Frame, Keyframes};
use quatkit::{EulerRot, Quat, Vec3};
use std::f64::consts::FRAC_PI_2;

fn main() -> quatkit::Result<()> {
    // A yaw of 90° (intrinsic z-y-x: yaw, pitch, roll), as glam's EulerRot::ZYX.
    let yaw = Quat::from_euler(EulerRot::ZYX, [FRAC_PI_2, 0.0, 0.0]);
    // Rotating x by it gives y.
    let v = yaw * Vec3::X;
    assert!((v - Vec3::Y).length() < 1e-15, "{v:?}");
    println!("yaw 90° turns x into {v:?}");

    // Halfway from the identity to the yaw: 45° about z.
    let half = Quat::IDENTITY.slerp(yaw, 0.5);
    assert!((half.angle() - FRAC_PI_2 / 2.0).abs() < 1e-15);
    println!("slerp halfway: {half:.6}");

    // A Catmull-Rom curve through four keys; the second key is given with the opposite sign
    // and norm 3 (the same rotation): Keyframes normalizes and aligns it.
    let keys = [Quat::IDENTITY, half * -3.0, yaw, yaw * Quat::from_axis_angle(Vec3::X, FRAC_PI_2)];
    let frames = Keyframes::new(&[0.0, 1.0, 2.0, 3.0], &keys)?;
    let curve = Curve::catmull_rom(&frames)?;
    // It passes through every key at its time ...
    for (i, &t) in frames.times().iter().enumerate() {
        assert!(curve.eval(t)?.angle_between(keys[i]) < 1e-15);
    }
    // ... and between the first two it turns about z only, at 45° per unit time there.
    let w = curve.angular_velocity(1.0, Frame::World)?;
    println!("angular velocity at t = 1: {w:?}");
    assert!(w.x.abs() < 1e-12 && w.y.abs() < 1e-12 && w.z > 0.0);

    // The rotation matrix of the curve's end: row-major, columns are the rotated axes.
    let m = curve.eval(3.0)?.to_mat3();
    let x_axis = Vec3::new(m.m[0][0], m.m[1][0], m.m[2][0]);
    assert!((x_axis - Vec3::Y).length() < 1e-15, "{x_axis:?}");
    println!("matrix at the end: {:?}", m.m);
    Ok(())
}
