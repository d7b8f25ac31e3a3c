//! `EulerRot` means what glam's enum of the same variant name means: the same rotation for
//! the same three angles, for all 24 sequences (glam 0.33 as the outside reference), and
//! scipy's notation round-trips through `parse`, `name`, `Display` and `FromStr`.

use quatkit::{EulerRot, Quat};

macro_rules! pairs {
    ($($v:ident),*) => { [$((EulerRot::$v, glam::EulerRot::$v, stringify!($v))),*] };
}

const PAIRS: [(EulerRot, glam::EulerRot, &str); 24] = pairs!(
    XYX, XYZ, XZX, XZY, YXY, YXZ, YZX, YZY, ZXY, ZXZ, ZYX, ZYZ, XYXEx, XYZEx, XZXEx, XZYEx, YXYEx, YXZEx, YZXEx, YZYEx,
    ZXYEx, ZXZEx, ZYXEx, ZYZEx
);

#[test]
fn every_sequence_is_the_rotation_glam_gives_for_its_name() {
    let angles = [[0.3f64, -1.1, 2.0], [-2.9, 0.4, 0.05], [1.5, 3.0, -0.7], [0.0, 0.0, 1.0]];
    for (ours, theirs, name) in PAIRS {
        for a in angles {
            let q = Quat::from_euler(ours, a);
            let g = glam::DQuat::from_euler(theirs, a[0], a[1], a[2]);
            let dot = (q.x * g.x + q.y * g.y + q.z * g.z + q.w * g.w).abs();
            assert!((1.0 - dot).abs() < 1e-14, "{name} {a:?}: |q·g| = {dot}");
        }
    }
}

#[test]
fn every_sequence_is_listed_once_and_named_in_scipy_notation() {
    let mut all = EulerRot::ALL.to_vec();
    all.sort();
    all.dedup();
    assert_eq!(all.len(), 24);
    for (seq, _, variant) in PAIRS {
        let scipy = seq.name();
        // glam's intrinsic XYZ is scipy's "XYZ"; its extrinsic XYZEx is scipy's "xyz"
        let expected = if seq.extrinsic() { variant[..3].to_lowercase() } else { variant.to_string() };
        assert_eq!(scipy, expected);
        assert_eq!(seq.to_string(), expected);
        assert_eq!(expected.parse::<EulerRot>().unwrap(), seq);
        assert_eq!(EulerRot::new(seq.axes(), seq.extrinsic()).unwrap(), seq);
        let axes: Vec<usize> = variant[..3].bytes().map(|c| usize::from(c - b'X')).collect();
        assert_eq!(seq.axes().to_vec(), axes);
    }
    for bad in ["", "xy", "xyzx", "xxy", "xYz", "abc", "XyZ", "zzz", "x y"] {
        assert!(EulerRot::parse(bad).is_err(), "{bad:?}");
    }
}
