//! The STNU path: Morris 2014 and `stnu::decide` on random STNUs of 100, 1,000 and 2,500 points
//! (chains of contingent links among them), the grid plans of the corpus (from
//! `TGAC_GRID`, a directory of grid plans, else `$TGAC_CORPUS/platinum/plans/grid`),
//! the dispatcher: one decision per event over whole executions, and reading the
//! CSTNU Tool's GraphML (networks of its generator's shape, 250 and 2,500 nodes).

#[path = "../tests/builders/mod.rs"]
mod builders;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rand::{RngExt, SeedableRng};
use std::hint::black_box;
use std::path::PathBuf;
use tgac::source::Origin;
use tgac::stnu::{self, Check, Dispatchable, Dispatcher, Event, Link, Network};

/// About `n` points: parallel chains of 10 (controllable X, contingent C in [1, 1+r],
/// the next X at least 1 after C, or — one time in five — the next link started by C
/// itself), requirements between chains (a controllable point of a later chain follows
/// a contingent point of an earlier one by at least 1) and a deadline for everything.
fn random(n: usize, seed: u64) -> Network {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut net = Network::new(format!("random{n}"));
    let o = |w: &str| Origin { span: None, what: w.into() };
    let chains = n.div_ceil(10);
    let mut contingent = Vec::new();
    let mut all = Vec::new();
    for c in 0..chains {
        let mut prev = Network::ZERO;
        let mut k = 0;
        while k < 10 && net.points.len() < n {
            let act = if prev != Network::ZERO && rng.random_bool(0.2) {
                prev
            } else {
                let x = net.add_point(format!("X{c}_{k}"));
                net.require(prev, x, 1, None, o("next"));
                k += 1;
                x
            };
            let p = net.add_point(format!("C{c}_{k}"));
            let l = rng.random_range(1..=5i64);
            net.links.push(Link {
                activation: act,
                contingent: p,
                lower: l,
                upper: l + rng.random_range(0..=10),
                origin: o("link"),
            });
            contingent.push((c, p));
            all.extend([(c, act)]);
            prev = p;
            k += 1;
        }
    }
    // A controllable point of a later chain waits for a contingent point of an
    // earlier one: the chains' dependencies are acyclic and nothing bounds a wait
    // from above (but the deadline), so every network of the family is DC.
    for _ in 0..n / 4 {
        let (cc, c) = contingent[rng.random_range(0..contingent.len())];
        let (cx, x) = all[rng.random_range(0..all.len())];
        if cx > cc && x != Network::ZERO && net.links.iter().all(|l| l.contingent != x) {
            net.require(c, x, 1, None, o("cross"));
        }
    }
    for p in 1..net.points.len() {
        net.require(Network::ZERO, p, 0, Some(100_000), o("deadline"));
    }
    net
}

fn dispatchable(net: &Network) -> Dispatchable {
    match stnu::check(net) {
        Check::Controllable(d) => d,
        Check::NotControllable(c) => panic!("{} is not DC: {} edges", net.name, c.edges.len()),
    }
}

/// One execution of `disp` (a fresh dispatcher of `d`) with nature at the middle of
/// its bounds; returns the events fed.
fn execute(d: &Dispatchable, mut disp: Dispatcher) -> usize {
    let mut pending: Vec<(i64, usize)> = Vec::new();
    let mut event = Event::Tick { time: 0 };
    let mut events = 0;
    loop {
        events += 1;
        let now = match event {
            Event::Tick { time } | Event::Observe { time, .. } => time,
        };
        let mut started: Vec<usize> = disp.step(event).expect("no violation").to_vec();
        if let Event::Observe { point, .. } = event {
            started.push(point);
        }
        for p in started {
            for &(a, c, l, u) in &d.links {
                if a == p {
                    pending.push((now + (l + u) / 2, c));
                }
            }
        }
        if disp.finished() {
            return events;
        }
        let (i, &(t, c)) =
            pending.iter().enumerate().min_by_key(|(_, x)| **x).map_or((0, &(i64::MAX, 0)), |x| x);
        event = match disp.next_time() {
            Some(n) if n < t => Event::Tick { time: n },
            _ => {
                pending.swap_remove(i);
                Event::Observe { point: c, time: t }
            }
        };
    }
}

fn grid() -> Vec<(String, Network)> {
    let dir = std::env::var_os("TGAC_GRID").map(PathBuf::from).or_else(|| {
        std::env::var_os("TGAC_CORPUS").map(|c| PathBuf::from(c).join("platinum/plans/grid"))
    });
    let Some(dir) = dir else { return Vec::new() };
    let dom = |cell: &str| {
        let n = &cell[5..6];
        let f = cell.rsplit('_').next().unwrap().trim_end_matches('f');
        std::env::var_os("TGAC_CORPUS").map(|c| {
            PathBuf::from(c)
                .join(format!("platinum/goac/dom/GOAC-Domain-PM3-controll{n}_{f}flex.ddl"))
        })
    };
    let opts = tgac::ta::lower::Options {
        uncontrollable: "GoingTo,MovingTo,Camera.TakingPicture,Communicating"
            .split(',')
            .map(String::from)
            .collect(),
        ..Default::default()
    };
    let mut out = Vec::new();
    for p in 1..=5 {
        for f in [0, 10, 20] {
            let cell = format!("goac_{p}p_1w_{f}f");
            let Some(ddl) = dom(&cell) else { continue };
            let Ok((d, plan)) = builders::load(&ddl, &dir.join(format!("{cell}.plan"))) else {
                eprintln!("{cell}: not read");
                continue;
            };
            if let Ok(r) = stnu::recognise(&d, &plan, &opts) {
                out.push((cell, r.network));
            }
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("stnu check");
    g.sample_size(10);
    for n in [100, 1000, 2500] {
        let net = random(n, n as u64);
        let d = dispatchable(&net);
        eprintln!(
            "random {n}: {} points, {} links, {} requirements -> {} edges, {} waits",
            net.points.len(),
            net.links.len(),
            net.requirements.len(),
            d.edges.len(),
            d.waits.len()
        );
        g.bench_with_input(BenchmarkId::from_parameter(n), &net, |b, net| {
            b.iter(|| stnu::check(black_box(net)))
        });
        g.bench_with_input(BenchmarkId::new("decide", n), &net, |b, net| {
            b.iter(|| stnu::decide(black_box(net)))
        });
    }
    for (cell, net) in grid() {
        g.bench_function(format!("grid {cell}"), |b| b.iter(|| stnu::check(black_box(&net))));
        g.bench_function(format!("decide grid {cell}"), |b| {
            b.iter(|| stnu::decide(black_box(&net)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("stnu dispatch");
    let mut nets = vec![("random 100".to_string(), random(100, 100))];
    nets.extend(grid().into_iter().filter(|(c, _)| c == "goac_3p_1w_10f" || c == "goac_5p_1w_10f"));
    for (name, net) in nets {
        let d = dispatchable(&net);
        let idle = Dispatcher::new(&d);
        let events = execute(&d, idle.clone());
        eprintln!("{name}: {events} events per execution");
        // The dispatcher is built (once per plan, before execution) outside the timing.
        g.bench_function(format!("execution of {name} ({events} events)"), |b| {
            b.iter_batched(
                || idle.clone(),
                |x| execute(black_box(&d), x),
                criterion::BatchSize::SmallInput,
            )
        });
        g.bench_function(format!("building the dispatcher of {name}"), |b| {
            b.iter(|| Dispatcher::new(black_box(&d)))
        });
        g.bench_function(format!("idle tick {name}"), |b| {
            b.iter_batched_ref(
                || {
                    let mut x = idle.clone();
                    x.step(Event::Tick { time: 0 }).expect("starts");
                    x
                },
                |x| {
                    let _ = black_box(x.step(Event::Tick { time: 0 }));
                },
                criterion::BatchSize::SmallInput,
            )
        });
    }
    g.finish();
    graphml(c);
}

/// Reading the CSTNU Tool's GraphML (networks of its generator, `tgac bench
/// --graphml`), the text to the network, at 250 nodes and on the generator's four
/// 2,500-node instances (DC and not, default shape and lanes); `stnu::decide` on the
/// four; and the whole command, `tgac solve NET.stnu` (the release binary as a child
/// process: start, reading the file, the verdict, the exit), on the four.
fn graphml(c: &mut Criterion) {
    use tgac::bench::cstnu::{Shape, generate_shaped};
    let small = tgac::bench::cstnu::generate(250, 25, 0).expect("generated");
    let mut big = Vec::new();
    for shape in [Shape::Random, Shape::Lanes] {
        let pair = generate_shaped(shape, 2500, 250, 0).expect("generated");
        big.extend([pair.dc, pair.not_dc]);
    }
    let mut g = c.benchmark_group("stnu graphml read");
    g.sample_size(20);
    for inst in std::iter::once(&small).chain(&big) {
        eprintln!("{}: {} edges, {} KiB", inst.name, inst.edges, inst.text.len() / 1024);
        g.bench_with_input(BenchmarkId::from_parameter(&inst.name), &inst.text, |b, text| {
            b.iter(|| stnu::graphml::read(tgac::source::FileId(0), black_box(text)).expect("read"))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("stnu decide generated");
    g.sample_size(10);
    for inst in &big {
        let net = stnu::graphml::read(tgac::source::FileId(0), &inst.text).expect("read");
        g.bench_function(inst.name.clone(), |b| b.iter(|| stnu::decide(black_box(&net))));
    }
    g.finish();
    solve_command(c, &big);
}

/// `tgac solve NET.stnu`, the whole command, on networks written to a scratch
/// directory (the lane DC network is left out: its verdict takes seconds).
fn solve_command(c: &mut Criterion, nets: &[tgac::bench::cstnu::Instance]) {
    let dir = std::env::temp_dir().join(format!("tgac-bench-stnu-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch directory");
    let mut g = c.benchmark_group("stnu solve command");
    g.sample_size(20);
    for inst in nets.iter().filter(|i| i.name != "stnu_lanes_2500n_250c_0") {
        let path = dir.join(format!("{}.stnu", inst.name));
        std::fs::write(&path, &inst.text).expect("network written");
        g.bench_function(inst.name.clone(), |b| {
            b.iter(|| {
                let out = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
                    .arg("solve")
                    .arg(&path)
                    .output()
                    .expect("tgac runs");
                assert!(matches!(out.status.code(), Some(0 | 1)), "{out:?}");
            })
        });
    }
    g.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench);
criterion_main!(benches);
