//! The thread setting (`quatkit::parallel`): every setting gives the closed-form result on a
//! batch large enough to be split, the same rows in the same place, the same first error;
//! `with_parallelism` is scoped to its call and its thread and is restored after a panic.

use quatkit::parallel::{self, Parallelism, PARALLEL_MIN_ELEMENTS};
use quatkit::spline::{Curve, Keyframes};
use quatkit::{batch, Quat, Vec3};
use std::num::NonZeroUsize;

fn settings() -> [Parallelism; 4] {
    [
        Parallelism::Single,
        Parallelism::Threads(NonZeroUsize::new(2).unwrap()),
        Parallelism::Threads(NonZeroUsize::new(7).unwrap()),
        Parallelism::Auto,
    ]
}

#[test]
fn every_setting_gives_the_closed_form_rows_and_the_first_error() {
    let n = 3 * PARALLEL_MIN_ELEMENTS + 5;
    // quaternion i: angle a_i about z, scaled by 2 (normalize must undo the scale)
    let angle = |i: usize| (i as f64 / n as f64) * 3.0;
    let q: Vec<f64> = (0..n)
        .flat_map(|i| {
            let (s, c) = (angle(i) / 2.0).sin_cos();
            [0.0, 0.0, 2.0 * s, 2.0 * c]
        })
        .collect();
    for p in settings() {
        let mut out = vec![0.0; 4 * n];
        parallel::with_parallelism(p, || batch::normalize(&q, &mut out)).unwrap();
        for (i, r) in out.chunks_exact(4).enumerate().step_by(997) {
            let want = Quat::from_axis_angle(Vec3::Z, angle(i));
            assert!(Quat::from_array([r[0], r[1], r[2], r[3]]).angle_between(want) < 1e-15, "{p:?} row {i}");
        }
        // two bad rows in different thread blocks: the lower one is reported
        let mut bad = q.clone();
        bad[4 * (2 * PARALLEL_MIN_ELEMENTS + 1)] = f64::NAN;
        bad[4 * (PARALLEL_MIN_ELEMENTS + 3) + 3] = f64::INFINITY;
        let err = parallel::with_parallelism(p, || batch::normalize(&bad, &mut out)).unwrap_err();
        assert_eq!(err.index(), Some(PARALLEL_MIN_ELEMENTS + 3), "{p:?}");
    }
}

#[test]
fn curve_evaluation_follows_the_setting_too() {
    let keys = Keyframes::new(&[0.0, 1.0], &[Quat::IDENTITY, Quat::from_axis_angle(Vec3::X, 1.0)]).unwrap();
    let curve = Curve::slerp(&keys).unwrap();
    let n = 2 * PARALLEL_MIN_ELEMENTS;
    let ts: Vec<f64> = (0..n).map(|i| i as f64 / n as f64).collect();
    for p in settings() {
        let mut out = vec![Quat::IDENTITY; n];
        parallel::with_parallelism(p, || curve.eval_many(&ts, &mut out)).unwrap();
        for (t, q) in ts.iter().zip(&out).step_by(1009) {
            assert!(q.angle_between(Quat::from_axis_angle(Vec3::X, *t)) < 1e-15, "{p:?} t = {t}");
        }
    }
}

#[test]
fn the_override_is_scoped_and_survives_a_panic() {
    let before = parallel::parallelism();
    let inner = parallel::with_parallelism(Parallelism::Single, || {
        // another thread does not see this thread's override
        let other = std::thread::spawn(parallel::parallelism).join().unwrap();
        (parallel::parallelism(), other)
    });
    assert_eq!(inner, (Parallelism::Single, before));
    let caught = std::panic::catch_unwind(|| parallel::with_parallelism(Parallelism::Single, || panic!("inside")));
    assert!(caught.is_err());
    assert_eq!(parallel::parallelism(), before);
    assert_eq!(Parallelism::default(), Parallelism::Auto);
    assert_eq!(Parallelism::Threads(NonZeroUsize::new(3).unwrap()).threads_for(PARALLEL_MIN_ELEMENTS - 1), 1);
}
