//! Input checks of batch kernels that once let bad input through to a silent answer: a
//! partial last control quaternion dropped by `bezier`, a NaN quaternion turned into NaN
//! Davenport angles by `to_davenport`.

use quatkit::batch;
use quatkit::Error;

#[test]
fn bezier_refuses_a_partial_last_control() {
    // two whole controls and one stray scalar
    let controls = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5];
    let mut out = [0.0; 4];
    let e = batch::bezier(&controls, &[0.5], &mut out).unwrap_err();
    assert!(matches!(e, Error::Length { .. }), "{e}");
    let e = batch::bezier_nd(&controls[..7], &[0.5], 3, &mut [0.0; 3]).unwrap_err();
    assert!(matches!(e, Error::Length { .. }), "{e}");
    // whole controls still work: the identity throughout
    batch::bezier(&controls[..8], &[0.5], &mut out).unwrap();
    assert_eq!(out, [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn to_davenport_refuses_non_finite_quaternions() {
    let axes = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let q = [0.0, 0.0, 0.0, 1.0, f64::NAN, 0.0, 0.0, 1.0];
    let mut out = [0.0; 6];
    let e = batch::to_davenport(&q, &axes, false, &mut out).unwrap_err();
    assert!(matches!(e, Error::NonFinite { .. }), "{e}");
    assert_eq!(e.index(), Some(1));
    // the identity has zero angles about any axes
    batch::to_davenport(&q[..4], &axes, false, &mut out[..3]).unwrap();
    assert_eq!(&out[..3], &[0.0, 0.0, 0.0]);
}
