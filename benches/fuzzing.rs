//! What one fuzz input costs natively: every seed of a target's corpus
//! (`fuzz/corpus/<target>/`, made by `fuzz/seed.sh`; `FUZZ_CORPUS` for another
//! folder) run through `tgac::fuzzing::run`, the entry point the cargo-fuzz targets
//! call. The time of one iteration divided by the seeds is the native CPU time per
//! input that docs/fuzzing.md ("Speed") compares with the instrumented fuzzers'.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;
use tgac::fuzzing::{Target, run};

fn corpus_dir() -> PathBuf {
    std::env::var_os("FUZZ_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus"))
}

fn seeds(target: Target) -> Vec<Vec<u8>> {
    let dir = corpus_dir().join(target.name());
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|rd| rd.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect())
        .unwrap_or_default();
    paths.sort();
    paths.iter().filter_map(|p| std::fs::read(p).ok()).collect()
}

fn fuzz_inputs(c: &mut Criterion) {
    let mut group = c.benchmark_group("fuzzing");
    group.sample_size(10).measurement_time(Duration::from_secs(3));
    for target in Target::ALL {
        let inputs = seeds(target);
        if inputs.is_empty() {
            println!(
                "fuzzing/{}: no seeds in {} (run fuzz/seed.sh): skipped",
                target.name(),
                corpus_dir().display()
            );
            continue;
        }
        println!("fuzzing/{}: {} seeds (one iteration runs them all)", target.name(), inputs.len());
        group.bench_with_input(
            BenchmarkId::new(target.name(), inputs.len()),
            &inputs,
            |b, inputs| {
                b.iter(|| {
                    for data in inputs {
                        black_box(run(target, data));
                    }
                })
            },
        );
    }
    group.finish();
}

criterion_group!(benches, fuzz_inputs);
criterion_main!(benches);
