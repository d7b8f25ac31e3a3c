//! An element's result is independent of its position in the batch and of the batch's
//! length: every kernel run on a batch split into chunks of any size (the lane blocks, the
//! padded short block, the threads' ranges all land elsewhere) gives bit-identical results
//! to the whole-batch call. This is what makes `quatkit.dask` chunked results equal the
//! in-memory ones and reruns with other chunkings reproduce.

use quatkit::{batch, EulerSeq};

fn lcg(state: &mut u64) -> f64 {
    *state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
    ((*state >> 11) as f64) / ((1u64 << 53) as f64)
}

fn units(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    let mut out = Vec::with_capacity(4 * n);
    for i in 0..n {
        let mut q = [0.0; 4].map(|_| 2.0 * lcg(&mut s) - 1.0);
        if i % 17 == 3 {
            q = [0.0, 0.0, 0.0, 1.0]; // identity: a gimbal lock of the symmetric sequences
        }
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        out.extend(q.map(|x| x / n));
    }
    out
}

/// Splits of `n` rows: every chunk size in the list, the last chunk shorter.
const SPLITS: [usize; 9] = [1, 2, 7, 63, 64, 65, 100, 129, 333];

/// Runs `f(input_rows, out_rows)` on the whole batch and on every split, and compares bits.
fn check<F: Fn(&[f64], &mut [f64])>(what: &str, input: &[f64], wi: usize, wo: usize, f: F) {
    let n = input.len() / wi;
    let mut whole = vec![0.0; wo * n];
    f(input, &mut whole);
    for size in SPLITS {
        let mut parts = vec![0.0; wo * n];
        for first in (0..n).step_by(size) {
            let last = (first + size).min(n);
            f(&input[wi * first..wi * last], &mut parts[wo * first..wo * last]);
        }
        for (i, (a, b)) in whole.iter().zip(&parts).enumerate() {
            assert_eq!(a.to_bits(), b.to_bits(), "{what}: chunks of {size}, row {} differs: {a:e} vs {b:e}", i / wo);
        }
    }
}

#[test]
fn euler_angles_do_not_depend_on_the_batch_split() {
    let q = units(1000, 5);
    for seq in EulerSeq::all() {
        check(&format!("to_euler {seq:?}"), &q, 4, 3, |x, o| {
            batch::to_euler(x, seq, o).unwrap();
        });
    }
}

#[test]
fn gimbal_lock_index_is_the_same_in_every_chunk_layout() {
    let q = units(200, 9);
    let seq = EulerSeq::parse("zxz").unwrap();
    let mut out = vec![0.0; 600];
    // row 3 is the identity (see `units`), locked for a symmetric sequence
    assert_eq!(batch::to_euler(&q, seq, &mut out).unwrap(), Some(3));
    // a chunk that starts after it reports its own first lock relative to its start
    assert_eq!(batch::to_euler(&q[4 * 10..4 * 30], seq, &mut out[..60]).unwrap(), Some(10));
    // a short block that only pads with identity rows reports no lock of its own
    let mut five = vec![0.0; 15];
    assert_eq!(batch::to_euler(&q[4 * 4..4 * 9], seq, &mut five).unwrap(), None);
}

#[test]
fn rotation_vectors_do_not_depend_on_the_batch_split() {
    let mut s = 3u64;
    let mut r: Vec<f64> = (0..3 * 1000).map(|_| (2.0 * lcg(&mut s) - 1.0) * 4.0).collect();
    r[3 * 77] = 3e5; // beyond the lane reduction's range: scalar for that row only
    check("from_rotvec", &r, 3, 4, |x, o| batch::from_rotvec(x, o).unwrap());
}

#[test]
fn slerp_does_not_depend_on_the_batch_split() {
    let (q0, q1) = (units(1000, 1), units(1000, 2));
    let mut s = 4u64;
    let mut t: Vec<f64> = (0..1000).map(|_| 3.0 * lcg(&mut s) - 1.0).collect();
    t[500] = 2e5; // far extrapolation in the middle of a block
    t[501] = 40.0; // the far form of the post-pass
                   // rows of q0 | q1 | t packed side by side so `check` can slice them together
    let packed: Vec<f64> = (0..1000)
        .flat_map(|i| q0[4 * i..4 * i + 4].iter().chain(&q1[4 * i..4 * i + 4]).copied().chain([t[i]]))
        .collect();
    check("slerp", &packed, 9, 4, |x, o| {
        let rows = x.len() / 9;
        let a: Vec<f64> = (0..rows).flat_map(|i| x[9 * i..9 * i + 4].to_vec()).collect();
        let b: Vec<f64> = (0..rows).flat_map(|i| x[9 * i + 4..9 * i + 8].to_vec()).collect();
        let tt: Vec<f64> = (0..rows).map(|i| x[9 * i + 8]).collect();
        batch::slerp(&a, &b, &tt, o).unwrap();
    });
}

#[test]
fn threaded_batches_equal_their_chunks() {
    // above the threading threshold the whole call splits the rows between threads at
    // places no lane block is aligned to; chunks of 65 537 rows start elsewhere again
    let n = 300_001;
    let q = units(n, 21);
    let seq = EulerSeq::parse("XYZ").unwrap();
    let mut whole = vec![0.0; 3 * n];
    batch::to_euler(&q, seq, &mut whole).unwrap();
    let mut parts = vec![0.0; 3 * n];
    for first in (0..n).step_by(65_537) {
        let last = (first + 65_537).min(n);
        batch::to_euler(&q[4 * first..4 * last], seq, &mut parts[3 * first..3 * last]).unwrap();
    }
    assert!(whole.iter().zip(&parts).all(|(a, b)| a.to_bits() == b.to_bits()));
}
