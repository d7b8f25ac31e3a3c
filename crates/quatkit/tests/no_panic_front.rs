//! No panic from the Rust user's front (`Keyframes`, `Curve`, the method registry, the
//! thread setting, `EulerRot`, the operator traits) on bad data: empty, mismatched,
//! non-finite, zero, subnormal and huge inputs, for f64 and f32. (The rest of the public
//! surface is in `no_panic.rs`.) Every call runs under `catch_unwind`; the test lists the
//! calls that panicked.

use quatkit::parallel::{self, Parallelism};
use quatkit::spline::registry::{self, Args, ParamKind, Value, METHODS};
use quatkit::spline::{Curve, Extrapolate, Frame, Keyframes};
use quatkit::{EulerRot, Quat, Real, Vec3};
use std::num::NonZeroUsize;
use std::panic::{catch_unwind, AssertUnwindSafe};

fn specials<T: Real>() -> Vec<T> {
    [0.0, -0.0, 1.0, -1.0, f64::NAN, f64::INFINITY, -f64::INFINITY, 1e308, 5e-324, 1e-300, 1e300, 3.4e38, 1e-45]
        .iter()
        .map(|&v| T::from_f64(v))
        .collect()
}

/// Time sequences: empty, one, increasing, repeated, decreasing, with specials, huge span.
fn time_sets<T: Real>() -> Vec<Vec<T>> {
    let f = T::from_f64;
    let mut out = vec![vec![], vec![f(0.0)], vec![f(0.0), f(1.0)], vec![f(0.0), f(1.0), f(2.0), f(3.0), f(4.0)]];
    out.push(vec![f(0.0), f(0.0), f(1.0)]);
    out.push(vec![f(3.0), f(2.0), f(1.0), f(0.0)]);
    out.push(vec![f(-1e308), f(1e308)]);
    out.push(vec![f(0.0), f(1e-300), f(2e-300), f(3e-300)]);
    for s in specials::<T>() {
        out.push(vec![f(0.0), s, f(5.0), f(6.0)]);
    }
    out
}

fn key_sets<T: Real>(n: usize) -> Vec<Vec<Quat<T>>> {
    let f = T::from_f64;
    let mut out = vec![vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n + 1]];
    out.push((0..n).map(|i| if i % 2 == 0 { Quat::IDENTITY } else { -Quat::IDENTITY }).collect());
    out.push((0..n).map(|i| Quat::from_axis_angle(Vec3::X, f(3.0 * i as f64))).collect());
    for s in specials::<T>() {
        out.push((0..n).map(|i| if i == n / 2 { Quat::from_xyzw(s, s, s, s) } else { Quat::IDENTITY }).collect());
    }
    out
}

struct Log(Vec<String>, usize);

impl Log {
    fn call(&mut self, name: &str, f: impl FnOnce()) {
        self.1 += 1;
        if catch_unwind(AssertUnwindSafe(f)).is_err() && self.0.len() < 50 {
            self.0.push(name.to_string());
        }
    }
}

fn front<T: Real>(log: &mut Log) {
    let f = T::from_f64;
    let vectors = [vec![], vec![Vec3::new(f(1.0), f(0.0), f(0.0)); 5], vec![Vec3::new(T::NAN, T::NAN, T::NAN); 5]];
    let per_key = [vec![], vec![f(0.5)], vec![f(0.0); 5], vec![T::NAN; 5], vec![f(1e300); 4]];
    let quats = [vec![], vec![Quat::IDENTITY; 5], vec![Quat::from_xyzw(T::NAN, f(0.0), f(0.0), f(1.0)); 5]];
    for times in time_sets::<T>() {
        let n = times.len().max(1);
        for keys in key_sets::<T>(n) {
            log.call("Keyframes::new", || {
                let _ = Keyframes::new(&times, &keys);
                let _ = Keyframes::with_signs_as_given(&times, &keys);
            });
            let Ok(frames) = Keyframes::new(&times, &keys) else { continue };
            for m in METHODS {
                log.call(m.name, || {
                    let _ = Curve::new(m, &frames, &Args::new());
                    for p in m.params {
                        match p.kind {
                            ParamKind::Choice(options) => {
                                for o in options.iter().copied().chain(["", "?"]) {
                                    let _ = Curve::new(m, &frames, &Args::new().with(p.name, Value::Choice(o)));
                                }
                            }
                            ParamKind::Flag => {
                                for b in [false, true] {
                                    let _ = Curve::new(m, &frames, &Args::new().with(p.name, Value::Flag(b)));
                                }
                            }
                            ParamKind::PerKey => {
                                for v in &per_key {
                                    let _ = Curve::new(m, &frames, &Args::new().with(p.name, Value::PerKey(v)));
                                }
                            }
                            ParamKind::Vectors { .. } => {
                                for v in &vectors {
                                    let _ = Curve::new(m, &frames, &Args::new().with(p.name, Value::Vectors(v)));
                                }
                            }
                            ParamKind::Quats => {
                                for q in &quats {
                                    let _ = Curve::new(m, &frames, &Args::new().with(p.name, Value::Quats(q)));
                                }
                            }
                        }
                    }
                    // a value of the wrong kind, and a parameter the method does not have
                    let _ = Curve::new(m, &frames, &Args::new().with("tension", Value::Flag(true)));
                    let _ = Curve::new(m, &frames, &Args::new().with("nonsense", Value::Choice("x")));
                });
            }
            log.call("Curve constructors", || {
                let _ = Curve::slerp(&frames);
                let _ = Curve::catmull_rom(&frames);
                let _ = Curve::squad(&frames);
                let _ = Curve::rotation_spline(&frames);
                let _ = Curve::minimum_acceleration(&frames, None);
                let _ = Curve::minimum_acceleration(&frames, Some(&[None]));
                let _ = Curve::bspline(&frames, false);
                let _ = Curve::bspline(&frames, true);
                for v in &vectors {
                    let _ = Curve::hermite(&frames, v, Frame::World);
                }
                for v in &per_key {
                    let _ = Curve::kochanek_bartels(&frames, v, v, v);
                }
            });
            let Ok(curve) = Curve::catmull_rom(&frames) else { continue };
            for mode in [Extrapolate::Clamp, Extrapolate::Extrapolate, Extrapolate::Error] {
                let c = curve.clone().with_extrapolate(mode);
                log.call("Curve evaluation", || {
                    for t in specials::<T>() {
                        let _ = c.eval(t);
                        let _ = c.angular_velocity(t, Frame::Body);
                        let _ = c.angular_acceleration(t, Frame::World);
                    }
                    let ts = specials::<T>();
                    for len in [0, 1, ts.len(), ts.len() + 1] {
                        let mut out = vec![Quat::IDENTITY; len];
                        let _ = c.eval_many(&ts, &mut out);
                    }
                });
            }
        }
    }
    log.call("EulerRot", || {
        for a in 0..5 {
            for b in 0..5 {
                for c in [0, 1, 2, 3, usize::MAX] {
                    let _ = EulerRot::new([a, b, c], a % 2 == 0);
                }
            }
        }
        for s in ["", "x", "xyz", "XYZ", "xyzz", "\u{e9}\u{e9}\u{e9}", "xYz"] {
            let _ = EulerRot::parse(s);
        }
        for seq in EulerRot::ALL {
            for v in specials::<T>() {
                let q = Quat::from_euler(seq, [v, v, v]);
                let _ = q.to_euler(seq);
            }
        }
    });
    log.call("operators", || {
        for v in specials::<T>() {
            let mut q = Quat::from_xyzw(v, v, v, v);
            let _ = q * Vec3::new(v, v, v);
            q *= q;
            q *= v;
            q /= v;
            q += q;
            q -= q;
            let _ = [q, q].iter().sum::<Quat<T>>();
            let _ = [q, q].iter().product::<Quat<T>>();
            let a: [T; 4] = q.into();
            let _ = Quat::from(a).to_string();
        }
    });
}

#[test]
fn the_front_never_panics() {
    let mut log = Log(vec![], 0);
    front::<f64>(&mut log);
    front::<f32>(&mut log);
    log.call("parallel", || {
        for p in [Parallelism::Single, Parallelism::Auto, Parallelism::Threads(NonZeroUsize::MAX)] {
            for n in [0, 1, usize::MAX] {
                let _ = p.threads_for(n);
            }
            let _ = parallel::with_parallelism(p, parallel::parallelism);
        }
    });
    log.call("registry look-ups", || {
        for name in ["", "squad", "SQUAD", "gltf"] {
            let _ = registry::method(name);
        }
        let _ = registry::extrapolate("");
        let _ = registry::frame("\u{0}");
    });
    assert!(log.1 > 1000, "only {} calls", log.1);
    assert!(log.0.is_empty(), "panicked: {:?}", log.0);
}
