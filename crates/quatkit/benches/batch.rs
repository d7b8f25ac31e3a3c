//! Batch kernels at N = 1e3 and 1e6 (f64 and f32), criterion: per-element throughput of
//! every kernel the Python layer calls. Run: `cargo bench -p quatkit --bench batch`.
#![allow(missing_docs)] // criterion's macros generate undocumented items

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use quatkit::{batch, EulerSeq, Real};

fn unit_quats<T: Real>(n: usize) -> Vec<T> {
    let mut out = Vec::with_capacity(4 * n);
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    for _ in 0..n {
        let mut q = [0.0f64; 4];
        for c in q.iter_mut() {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            *c = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        }
        let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-6);
        out.extend(q.iter().map(|v| T::from_f64(v / norm)));
    }
    out
}

fn group<T: Real>(c: &mut Criterion, name: &str) {
    let seq = EulerSeq::parse("ZYX").unwrap();
    let mut g = c.benchmark_group(format!("batch {name}"));
    for n in [1_000usize, 1_000_000] {
        let a = unit_quats::<T>(n);
        let b: Vec<T> = a.iter().rev().copied().collect();
        let t: Vec<T> = (0..n).map(|i| T::from_f64(i as f64 / n as f64)).collect();
        let v: Vec<T> = a.chunks_exact(4).flat_map(|q| [q[0], q[1], q[2]]).collect();
        let (mut o3, mut o4, mut o9) = (vec![T::ZERO; 3 * n], vec![T::ZERO; 4 * n], vec![T::ZERO; 9 * n]);
        batch::to_matrix(&a, &mut o9).unwrap();
        let m = o9.clone();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::new("compose", n), &n, |x, _| x.iter(|| batch::compose(&a, &b, &mut o4)));
        g.bench_with_input(BenchmarkId::new("compose_normalized", n), &n, |x, _| {
            x.iter(|| batch::compose_normalized(&a, &b, &mut o4))
        });
        g.bench_with_input(BenchmarkId::new("rotate", n), &n, |x, _| x.iter(|| batch::rotate(&a, &v, false, &mut o3)));
        g.bench_with_input(BenchmarkId::new("to_matrix", n), &n, |x, _| x.iter(|| batch::to_matrix(&a, &mut o9)));
        g.bench_with_input(BenchmarkId::new("from_matrix", n), &n, |x, _| {
            x.iter(|| batch::from_matrix(&m, false, &mut o4))
        });
        g.bench_with_input(BenchmarkId::new("to_rotvec", n), &n, |x, _| x.iter(|| batch::to_rotvec(&a, &mut o3)));
        g.bench_with_input(BenchmarkId::new("to_euler", n), &n, |x, _| x.iter(|| batch::to_euler(&a, seq, &mut o3)));
        g.bench_with_input(BenchmarkId::new("slerp", n), &n, |x, _| x.iter(|| batch::slerp(&a, &b, &t, &mut o4)));
        g.bench_with_input(BenchmarkId::new("normalize", n), &n, |x, _| x.iter(|| batch::normalize(&a, &mut o4)));
    }
    g.finish();
}

fn bench(c: &mut Criterion) {
    group::<f64>(c, "f64");
    group::<f32>(c, "f32");
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
