//! UPPAAL reader benchmark: reading the largest XTA file of the corpus (written by
//! the plan2tiga translator, with its `.q`) and the hand-written model with functions
//! (`tests/uppaal/functions.xml`: templates, loops and conditionals run at load time).
//! The corpus is read from `TGAC_CORPUS`, or from `../shared/corpus` next to the package.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use tgac::source::FileId;

fn corpus() -> PathBuf {
    std::env::var("TGAC_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|_| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus"))
}

/// The largest `.xta` of the corpus examples, with its `.q`.
fn largest_xta() -> (PathBuf, String, String) {
    let dir = corpus().join("platinum/plans/examples");
    let mut best: Option<(u64, PathBuf)> = None;
    for e in std::fs::read_dir(&dir).expect("the corpus is readable").flatten() {
        let p = e.path();
        let len = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
        if p.extension().is_some_and(|x| x == "xta") && best.as_ref().is_none_or(|(l, _)| len > *l)
        {
            best = Some((len, p));
        }
    }
    let p = best.expect("an .xta in the corpus").1;
    let xta = std::fs::read_to_string(&p).unwrap();
    let q = std::fs::read_to_string(p.with_extension("q")).unwrap_or_default();
    (p, xta, q)
}

fn bench(c: &mut Criterion) {
    let (path, xta, q) = largest_xta();
    eprintln!("benchmark input: {} ({} bytes)", path.display(), xta.len());
    c.bench_function("read corpus xta + q into a network", |b| {
        b.iter(|| {
            let m = tgac::uppaal::read_xta(FileId(0), "m", black_box(&xta), Some((FileId(1), &q)));
            black_box(m.map(|m| m.net.stats()).ok())
        })
    });
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let xml = std::fs::read_to_string(root.join("tests/uppaal/functions.xml")).unwrap();
    c.bench_function("read functions.xml (functions run at load time)", |b| {
        b.iter(|| black_box(tgac::uppaal::read_xml(FileId(0), "m", black_box(&xml)).is_ok()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
