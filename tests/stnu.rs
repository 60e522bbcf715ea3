//! The STNU path (`src/stnu`): recognition of plans, the verdict against the zone
//! solver on random plans that are STNUs (chained contingent links included), the
//! examples, GraphML read and written, and the CLI (`solve --algorithm`, `export`).
//!
//! - every `tests/stnu/*.stnu` (GraphML) is solved; `<!-- expect: VERDICT -->` or
//!   `<!-- expect: CODE -->` inside it says what must come out;
//! - every `examples/stnu/*.plan` says `// expect: VERDICT`; both paths must give it.

mod builders;
use builders::*;
use rand::{RngExt, SeedableRng};
use std::path::{Path, PathBuf};
use std::process::Command;
use tgac::ir::{Domain, Interval, Plan, TokenPoint};
use tgac::solver::{self, Decision, Verdict};
use tgac::stnu::{self, Check};
use tgac::ta::lower::{self, Options};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn tgac(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap()
}

fn json_of(out: &std::process::Output) -> serde_json::Value {
    let text = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(text.trim()).unwrap_or_else(|e| {
        panic!("not JSON ({e}): {text}\nstderr: {}", String::from_utf8_lossy(&out.stderr))
    })
}

fn expectation(text: &str) -> String {
    let at = text.find("expect: ").expect("an expectation");
    text[at + 8..].split(['\n', '-']).next().unwrap().trim().to_string()
}

// ---------------------------------------------------------------- random plans

/// Three state variables, each with two values whose end nature decides (bounds
/// random) and two of the controller's; any value may follow any other.
fn random_domain(rng: &mut rand::rngs::StdRng) -> Domain {
    let mut d = stnu_domain();
    d.name = "R".into();
    d.state_vars = (0..3)
        .map(|i| {
            let b = |rng: &mut rand::rngs::StdRng| {
                let l = rng.random_range(0..=3i64);
                iv(l, Some(l + rng.random_range(0..=3i64)))
            };
            let (n1, n2) = (b(rng), b(rng));
            let all: &'static [&'static str] = &["N1", "N2", "C1", "C2"];
            let mut s = sv(
                &format!("T{i}"),
                &format!("t{i}"),
                false,
                &[V("N1", n1, false, all), V("N2", n2, false, all), V("C1", iv(0, None), true, all), V(
                    "C2",
                    iv(0, None),
                    true,
                    all,
                )],
            );
            s.type_name = format!("T{i}Type");
            s
        })
        .collect();
    d
}

const H: i64 = 12;

fn random_plan(rng: &mut rand::rngs::StdRng, d: &Domain) -> Plan {
    let mut p = stnu_plan("random", 2);
    p.domain = d.name.clone();
    p.horizon = H;
    p.relations.clear();
    p.timelines = (0..rng.random_range(1..=3usize))
        .map(|i| {
            let n = rng.random_range(1..=3usize);
            let mut prev = usize::MAX;
            let tokens = (0..n)
                .map(|k| {
                    let mut v = rng.random_range(0..4usize);
                    if v == prev {
                        v = (v + 1) % 4;
                    }
                    prev = v;
                    let value = d.state_vars[i].values[v].name.clone();
                    let dom = d.state_vars[i].values[v].duration;
                    let nature = !d.state_vars[i].values[v].controllable;
                    let dur = if nature || rng.random_bool(0.5) {
                        dom
                    } else {
                        let l = rng.random_range(0..=3i64);
                        iv(l, Some(l + rng.random_range(0..=4i64)))
                    };
                    tok(&format!("x{i}_{k}"), &value, iv(0, Some(H)), dur, None)
                })
                .collect::<Vec<_>>();
            // A last token of the controller's, ending at the horizon (as in the
            // examples): in the paper encoding a violation by nature's move out of
            // a timeline's last token lands in `goal` and counts as a win.
            let last = if prev == 2 { "C2" } else { "C1" };
            let mut tokens = tokens;
            tokens.push(tok(&format!("x{i}_end"), last, iv(H, Some(H)), iv(0, None), None));
            timeline(&format!("T{i}.t{i}"), false, tokens)
        })
        .collect();
    let inner: Vec<usize> =
        p.tokens().enumerate().filter(|(_, (_, t))| !t.id.ends_with("_end")).map(|(g, _)| g).collect();
    for _ in 0..rng.random_range(1..=3usize) {
        let point = |rng: &mut rand::rngs::StdRng| {
            let t = inner[rng.random_range(0..inner.len())];
            if rng.random_bool(0.5) { TokenPoint::Start(t) } else { TokenPoint::End(t) }
        };
        let (a, b) = (point(rng), point(rng));
        let lo = rng.random_range(-3..=3i64);
        let bounds = iv(lo, Some(lo + rng.random_range(0..=4i64)));
        let reference = match a {
            TokenPoint::Start(t) | TokenPoint::End(t) => t,
            TokenPoint::Zero => 0,
        };
        p.relations.push(rel("PRIMITIVE", reference, None, vec![pc(a, b, bounds)]));
    }
    p
}

fn zone_verdict(d: &Domain, p: &Plan) -> Option<bool> {
    let (net, diags) = lower::lower(Some(d), p, &Options::default());
    let net = net.filter(|_| !tgac::diagnostic::has_errors(&diags))?;
    let mut opts = solver::Options { max_states: Some(200_000), ..Default::default() };
    match solver::decide(&net, &net.queries[0], &mut opts, false).expect("solves") {
        Decision::Decided { verdict, .. } => Some(verdict == Verdict::Controllable),
        Decision::Unknown { .. } => None,
    }
}

#[test]
fn stnu_path_agrees_with_the_zone_solver_on_random_plans() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(2026_12_16);
    let (mut compared, mut dc, mut not, mut chained) = (0, 0, 0, 0);
    for i in 0..1500 {
        if compared == 250 {
            break;
        }
        let d = random_domain(&mut rng);
        let p = random_plan(&mut rng, &d);
        if tgac::diagnostic::has_errors(&tgac::plan::check(&p, &d)) {
            continue;
        }
        let rec = stnu::recognise(&d, &p, &Options::default()).expect("a plan of this family is an STNU");
        let net = rec.network;
        let got = matches!(stnu::check(&net), Check::Controllable(_));
        let Some(zones) = zone_verdict(&d, &p) else { continue };
        assert_eq!(got, zones, "plan {i}: STNU path {got}, zones {zones}: {p:#?}\n{net:#?}");
        compared += 1;
        if got { dc += 1 } else { not += 1 }
        chained += net.links.iter().any(|l| net.links.iter().any(|m| m.contingent == l.activation))
            as usize;
    }
    println!("{compared} plans: {dc} controllable, {not} not, {chained} with chained links");
    assert!(compared >= 200 && dc >= 30 && not >= 30 && chained >= 30, "{compared} {dc} {not} {chained}");
}

