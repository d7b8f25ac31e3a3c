//! Every batch kernel on arbitrary f32/f64 bit patterns and lengths: no panic, and either an
//! error or finite outputs (non-finite input must be an error).
#![no_main]

use libfuzzer_sys::fuzz_target;
use quatkit::{batch, EulerSeq, Real};

#[path = "common.rs"]
mod common;
use common::{check, finite, Input};

const SEQS: [&str; 8] = ["xyz", "ZYX", "zxz", "XYX", "yzx", "ZXY", "xzy", "YXY"];

fn run<T: Real>(op: u8, n: usize, seq: usize, data: &[T]) {
    let take = |k: usize| -> Vec<T> { data.iter().copied().cycle().take(k).collect() };
    // Lengths: `n` elements, sometimes one short to exercise the length checks.
    let q = take(4 * n);
    let q2 = take(4 * n + 1)[1..].to_vec();
    let v = take(3 * n);
    let t = take(n);
    let m = take(9 * n);
    let fq = finite(&q);
    match op % 24 {
        0 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            let r = batch::compose(&q, &q2, &mut out);
            check("compose", fq && finite(&q2), r, &[&out]);
        }
        1 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("inverse", fq, batch::inverse(&q, &mut out), &[&out]);
        }
        2 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("normalize", fq, batch::normalize(&q, &mut out), &[&out]);
        }
        3 => {
            let mut out = vec![T::from_f64(0.0); n];
            check("magnitude", fq, batch::magnitude(&q, &mut out), &[&out]);
        }
        4 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("exp", fq, batch::exp(&q, &mut out), &[&out]);
        }
        5 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("ln", fq, batch::ln(&q, &mut out), &[&out]);
        }
        6 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("powf", fq && finite(&t), batch::powf(&q, &t, &mut out), &[&out]);
        }
        7 => {
            let mut out = vec![T::from_f64(0.0); 3 * n];
            check("rotate", fq && finite(&v), batch::rotate(&q, &v, seq % 2 == 0, &mut out), &[&out]);
        }
        8 => {
            let mut out = vec![T::from_f64(0.0); 9 * n];
            check("to_matrix", fq, batch::to_matrix(&q, &mut out), &[&out]);
        }
        9 | 10 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("from_matrix", finite(&m), batch::from_matrix(&m, op % 24 == 10, &mut out), &[&out]);
        }
        11 => {
            let mut out = vec![T::from_f64(0.0); 3 * n];
            check("to_rotvec", fq, batch::to_rotvec(&q, &mut out), &[&out]);
        }
        12 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("from_rotvec", finite(&v), batch::from_rotvec(&v, &mut out), &[&out]);
        }
        13 => {
            let mut out = vec![T::from_f64(0.0); 3 * n];
            check("to_mrp", fq, batch::to_mrp(&q, &mut out), &[&out]);
        }
        14 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("from_mrp", finite(&v), batch::from_mrp(&v, &mut out), &[&out]);
        }
        15 => {
            let s = EulerSeq::parse(SEQS[seq % 8]).unwrap();
            let mut out = vec![T::from_f64(0.0); 4 * n];
            check("from_euler", finite(&v), batch::from_euler(&v, s, &mut out), &[&out]);
        }
        16 => {
            let s = EulerSeq::parse(SEQS[seq % 8]).unwrap();
            let mut out = vec![T::from_f64(0.0); 3 * n];
            let r = batch::to_euler(&q, s, &mut out).map(|_| ());
            check("to_euler", fq, r, &[&out]);
        }
        17..=20 => {
            let mut out = vec![T::from_f64(0.0); 4 * n];
            let f = [batch::slerp::<T>, batch::slerp_long::<T>, batch::slerp_approx::<T>, batch::nlerp::<T>];
            let r = f[(op % 24 - 17) as usize](&q, &q2, &t, &mut out);
            check("slerp family", fq && finite(&q2) && finite(&t), r, &[&out]);
        }
        21 => {
            let groups = 1 + seq % 3;
            let mut out = vec![T::from_f64(0.0); 4 * groups];
            let w = take(n);
            let weights = if seq % 2 == 0 { Some(&w[..]) } else { None };
            let r = batch::mean(&q, weights, groups, &mut out);
            check("mean", fq && (weights.is_none() || finite(&w)), r, &[&out]);
        }
        22 => {
            let mut qo = vec![T::from_f64(0.0); 9 * n];
            let mut so = vec![T::from_f64(0.0); 9 * n];
            let mut it = vec![0usize; n];
            let r = batch::polar(&m, seq % 2 == 0, seq % 4 >= 2, &mut qo, &mut so, &mut it);
            check("polar", finite(&m), r, &[&qo, &so]);
        }
        _ => {
            let mut out = vec![T::from_f64(0.0); 9 * n];
            check("nearest_rotation", finite(&m), batch::nearest_rotation(&m, &mut out), &[&out]);
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut input = Input { data };
    let op = input.byte();
    let n = (input.byte() % 9) as usize;
    let seq = input.byte() as usize;
    let wide = input.byte() % 2 == 0;
    let count = input.data.len() / if wide { 8 } else { 4 };
    if count == 0 {
        return;
    }
    if wide {
        run::<f64>(op, n, seq, &input.floats64(count.min(128)));
    } else {
        run::<f32>(op, n, seq, &input.floats32(count.min(128)));
    }
});
