//! `Keyframes` and `Curve`, the Rust user's front of the splines (issue 17 §1): the keys'
//! policy (normalized, hemisphere-aligned, checked with the index) lives in the crate, not
//! in the bindings. References are closed forms: keys on one great circle at a constant rate
//! make every interpolating method a constant-speed turn, so the midpoint's angle from the
//! start is exactly half the first step.

use quatkit::spline::{registry, Curve, Extrapolate, Frame, Keyframes};
use quatkit::{Error, Quat, Vec3};

/// Three keys 0.2 rad apart about z, at times 0, 1, 2, the middle one sign-flipped.
fn flipped() -> (Vec<f64>, Vec<Quat<f64>>) {
    let keys = vec![Quat::IDENTITY, -Quat::from_axis_angle(Vec3::Z, 0.2), Quat::from_axis_angle(Vec3::Z, 0.4)];
    (vec![0.0, 1.0, 2.0], keys)
}

#[test]
fn a_sign_flipped_key_does_not_send_the_curve_the_long_way() {
    let (times, keys) = flipped();
    let frames = Keyframes::new(&times, &keys).unwrap();
    for c in [
        Curve::catmull_rom(&frames).unwrap(),
        Curve::slerp(&frames).unwrap(),
        Curve::squad(&frames).unwrap(),
        Curve::minimum_acceleration(&frames, None).unwrap(),
    ] {
        let mid = c.eval(0.5).unwrap();
        let from_start = mid.angle_between(Quat::IDENTITY);
        assert!((from_start - 0.1).abs() < 1e-14, "{:?}: {from_start} rad from the start", c.piecewise().kind());
        // the constant turn: 0.2 rad per unit time about z
        let w = c.angular_velocity(0.5, Frame::World).unwrap();
        assert!((w - Vec3::new(0.0, 0.0, 0.2)).length() < 1e-13, "{w:?}");
    }
    // keeping the signs as given is still possible, and then the curve does take the long way
    let as_given = Keyframes::with_signs_as_given(&times, &keys).unwrap();
    let long = Curve::slerp(&as_given).unwrap().eval(0.5).unwrap().angle_between(Quat::IDENTITY);
    assert!((long - (std::f64::consts::PI - 0.1)).abs() < 1e-14, "{long}");
}

#[test]
fn keys_of_norm_3_are_normalized() {
    let (times, keys) = flipped();
    let scaled: Vec<Quat<f64>> = keys.iter().map(|&k| k * 3.0).collect();
    let frames = Keyframes::new(&times, &scaled).unwrap();
    for k in frames.keys() {
        assert!((k.length() - 1.0).abs() < 1e-15);
    }
    let c = Curve::catmull_rom(&frames).unwrap();
    for (i, &t) in times.iter().enumerate() {
        let q = c.eval(t).unwrap();
        assert!((q.length() - 1.0).abs() < 1e-15 && q.angle_between(keys[i]) < 1e-15);
    }
}

#[test]
fn bad_keyframes_are_rejected_with_their_index() {
    let q = [Quat::<f64>::IDENTITY; 4];
    type Case = (Vec<f64>, Vec<Quat<f64>>, Option<usize>);
    let cases: Vec<Case> = vec![
        (vec![0.0, 1.0, 1.0, 2.0], q.to_vec(), Some(2)),
        (vec![0.0, 1.0, 0.5, 2.0], q.to_vec(), Some(2)),
        (vec![0.0, f64::INFINITY, 3.0, 4.0], q.to_vec(), Some(1)),
        (vec![0.0, 1.0, 2.0, f64::NAN], q.to_vec(), Some(3)),
        (vec![0.0, 1.0, 2.0, 3.0], vec![q[0], q[0], Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), q[0]], Some(2)),
        (vec![0.0, 1.0, 2.0, 3.0], vec![q[0], Quat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0), q[0], q[0]], Some(1)),
    ];
    for (times, keys, index) in cases {
        let err = Keyframes::new(&times, &keys).unwrap_err();
        assert_eq!(err.index(), index, "{times:?} {keys:?}: {err}");
    }
    assert!(matches!(
        Keyframes::new(&[0.0, 1.0], &[q[0]; 3]).unwrap_err(),
        Error::Length { what: "keys", expected: 2, got: 3 }
    ));
    assert!(Keyframes::new(&[0.0], &[q[0]]).is_err());
    // a zero key names the keys argument
    let err = Keyframes::new(&[0.0, 1.0], &[q[0], Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)]).unwrap_err();
    assert!(matches!(err, Error::ZeroNorm { what: "keys", index: Some(1) }), "{err:?}");
}

#[test]
fn evaluation_at_one_time_reports_no_index() {
    let (times, keys) = flipped();
    let c = Curve::slerp(&Keyframes::new(&times, &keys).unwrap()).unwrap().with_extrapolate(Extrapolate::Error);
    assert_eq!(c.eval(f64::NAN).unwrap_err().index(), None);
    assert_eq!(c.eval(3.0).unwrap_err().index(), None);
    assert_eq!(c.angular_velocity(-1.0, Frame::Body).unwrap_err().index(), None);
    // many times: the index of the first bad one
    let mut out = [Quat::IDENTITY; 3];
    assert_eq!(c.eval_many(&[0.0, 0.5, 9.0], &mut out).unwrap_err().index(), Some(2));
    assert!(c.eval_many(&[0.0], &mut out).is_err());
}

#[test]
fn eval_many_and_the_registry_front_agree_with_one_time_evaluation() {
    let (times, keys) = flipped();
    let frames = Keyframes::new(&times, &keys).unwrap();
    let m = registry::method("catmull-rom").unwrap();
    let c = Curve::new(m, &frames, &registry::Args::new()).unwrap();
    let ts: Vec<f64> = (0..=40).map(|i| -0.5 + f64::from(i) * 0.075).collect();
    let mut out = vec![Quat::IDENTITY; ts.len()];
    c.eval_many(&ts, &mut out).unwrap();
    for (&t, q) in ts.iter().zip(&out) {
        // closed form: clamped constant turn of 0.2 rad per unit time about z
        let angle = 0.2 * t.clamp(0.0, 2.0);
        assert!(q.angle_between(Quat::from_axis_angle(Vec3::Z, angle)) < 1e-14, "t = {t}");
        assert!(c.eval(t).unwrap().angle_between(*q) < 1e-15);
    }
    // clamped: no motion outside the keys
    assert_eq!(c.angular_acceleration(5.0, Frame::Body).unwrap(), Vec3::ZERO);
}
