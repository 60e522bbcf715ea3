//! Solve benchmarks: the STNU chain family scaled up (zone-heavy: a clock per
//! time point, clock-difference requirements) and the rover plans of the paper's
//! case study through the paper's encoding. Each is solved to its verdict, and the
//! rover cells also with the strategy extracted and checked.

#[path = "../tests/builders/mod.rs"]
mod builders;
#[path = "../tests/games/hub.rs"]
mod hub;
#[path = "../tests/games/random_stnu.rs"]
mod random_stnu;
#[path = "../tests/games/stnu.rs"]
mod stnu;

use criterion::{Criterion, criterion_group};
use tgac::solver::{self, Decision, Options};
use tgac::ta::Network;

fn decide(net: &Network, evidence: bool) -> Decision {
    solver::decide(net, &net.queries[0], &mut Options::default(), evidence).expect("solves")
}

/// The evidence as `tgac solve MODEL.xml -w0` (or `--strategy FILE`) makes it: the
/// text form only.
fn decide_text(net: &Network) -> Decision {
    let text = solver::Forms { text: true, ..Default::default() };
    solver::decide_forms(net, &net.queries[0], &mut Options::default(), Some(text)).expect("solves")
}

fn rover(n: usize, w: usize) -> Network {
    let (net, diags) = tgac::ta::lower::lower(
        Some(&builders::rover::rover_domain()),
        &builders::rover::rover_plan(n, w),
        &Default::default(),
    );
    assert!(!tgac::diagnostic::has_errors(&diags));
    net.expect("network")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("stnu-chain");
    g.sample_size(10);
    for k in [1, 2, 3] {
        let net = stnu::to_game_h(&stnu::chain(k), 6 * k as i64);
        g.bench_function(format!("k{k}"), |b| b.iter(|| decide(&net, false)));
    }
    g.finish();
    let mut g = c.benchmark_group("rover");
    g.sample_size(10);
    for (n, w) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
        let net = rover(n, w);
        g.bench_function(format!("{n}p{w}w-verdict"), |b| b.iter(|| decide(&net, false)));
        g.bench_function(format!("{n}p{w}w-strategy"), |b| b.iter(|| decide(&net, true)));
    }
    g.finish();
}

/// The timed games of Cimatti et al. 2016 (`tgac::stnu::tga`) of random STNUs (a
/// third of the points contingent), per size: the first DC and the first not-DC
/// network of a seeded sequence, each decided (`auto`: the backward algorithm), and the
/// not-DC one also with its counter-play (the cost of evidence, docs/solver.md).
fn stnu_tga(c: &mut Criterion) {
    use rand::SeedableRng;
    let mut g = c.benchmark_group("stnu-tga");
    g.sample_size(10);
    for nodes in [4, 6, 8, 10, 12] {
        let mut rng = rand::rngs::StdRng::seed_from_u64(nodes as u64);
        let (mut dc, mut not) = (None, None);
        while dc.is_none() || not.is_none() {
            let net = random_stnu::random_stnu(&mut rng, nodes, (nodes / 3).max(1));
            let slot = match tgac::stnu::check(&net) {
                tgac::stnu::Check::Controllable(_) => &mut dc,
                tgac::stnu::Check::NotControllable(_) => &mut not,
            };
            slot.get_or_insert(tgac::stnu::tga::to_game(&net));
        }
        let (dc, not) = (dc.expect("found"), not.expect("found"));
        g.bench_function(format!("n{nodes}-dc"), |b| b.iter(|| decide(&dc, false)));
        g.bench_function(format!("n{nodes}-not-dc"), |b| b.iter(|| decide(&not, false)));
        g.bench_function(format!("n{nodes}-not-dc-evidence"), |b| b.iter(|| decide(&not, true)));
    }
    g.finish();
}

/// The shape of the CSTNU Tool's `4AlternativeWFpaths.cstn.tga.xml` (issue 22): one
/// template around an urgent hub, a clock per point, a large counter-play
/// (`games/hub.rs`). The first not-DC game of [`HUB_SIZES`] points (`nN-not-dc`), and
/// of 20 points (20 clocks, [`hub_20`]), each decided without and with its
/// counter-play in every form (`-evidence`), and with its text form only as
/// `tgac solve MODEL.xml -w0` renders it (`-text`).
fn hub_game(c: &mut Criterion) {
    let mut g = c.benchmark_group("hub");
    g.sample_size(10);
    for nodes in HUB_SIZES {
        let net = first_not_dc_hub(nodes);
        g.bench_function(format!("n{nodes}-not-dc"), |b| b.iter(|| decide(&net, false)));
        g.bench_function(format!("n{nodes}-not-dc-evidence"), |b| b.iter(|| decide(&net, true)));
        g.bench_function(format!("n{nodes}-not-dc-text"), |b| b.iter(|| decide_text(&net)));
    }
    // The 20-point game is searched for only when its cells are run (criterion calls
    // a cell's closure only when the filter matches it).
    let game = std::cell::OnceCell::new();
    g.bench_function("n20-not-dc", |b| {
        let game = game.get_or_init(hub_20);
        b.iter(|| decide(game, false))
    });
    g.bench_function("n20-not-dc-evidence", |b| {
        let game = game.get_or_init(hub_20);
        b.iter(|| decide(game, true))
    });
    g.finish();
}

/// The first not-DC hub game of 20 points (6 contingent) of the sequence seeded with
/// `TGAC_HUB_SEED` (20) whose solve explores 1,000 to 20,000 states.
fn hub_20() -> Network {
    use rand::SeedableRng;
    let seed = std::env::var("TGAC_HUB_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20);
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    loop {
        let net = random_stnu::random_stnu(&mut rng, 20, 6);
        if matches!(tgac::stnu::check(&net), tgac::stnu::Check::NotControllable(_)) {
            let game = hub::to_hub_game(&net);
            // (the first of seed 20 has 94,720 states and takes 2 minutes: games
            // beyond 20,000 states are skipped)
            let mut opts = Options { max_states: Some(20_000), ..Options::default() };
            let d = solver::decide(&game, &game.queries[0], &mut opts, false).expect("solves");
            if let Decision::Decided { stats, .. } = d {
                eprintln!("hub: a not-DC game of {} states, {} zones", stats.states, stats.zones);
                if stats.states >= 1000 {
                    return game;
                }
            }
        }
    }
}

criterion_group!(benches, bench, stnu_tga, hub_game);

/// `TGAC_SOLVE_GRID=1 cargo bench --bench solve`: one solve per rover cell (pictures
/// × windows), verdict and strategy times, next to the paper's Tables 3 and 4
/// (UPPAAL-TIGA, flexibility 0) read from `$TGAC_PAPER_TABLES` if set.
fn grid() {
    let paper =
        std::env::var("TGAC_PAPER_TABLES").ok().and_then(|p| std::fs::read_to_string(p).ok());
    let cell = |table: &str, variant: &str, w: usize, p: usize| -> String {
        let Some(text) = &paper else { return "-".into() };
        let key = format!("{table},{variant},{w},{p},0,");
        text.lines()
            .find_map(|l| l.strip_prefix(&key).map(|v| v.trim_matches('"').to_string()))
            .unwrap_or_else(|| "-".into())
    };
    println!(
        "pictures windows verdict states verdict_s strategy_s rules | paper_T3_s paper_T4_block1_s"
    );
    let max_p: usize =
        std::env::var("TGAC_GRID_PICTURES").ok().and_then(|v| v.parse().ok()).unwrap_or(3);
    for p in 1..=max_p {
        for w in 1..=4 {
            let net = rover(p, w);
            let t = std::time::Instant::now();
            let d = decide(&net, false);
            let verdict_s = t.elapsed().as_secs_f64();
            let t = std::time::Instant::now();
            let e = decide(&net, true);
            let strategy_s = t.elapsed().as_secs_f64();
            let (verdict, states) = match &d {
                Decision::Decided { verdict, stats, .. } => {
                    (verdict.text().replace(' ', "-"), stats.states)
                }
                Decision::Unknown { .. } => ("unknown".into(), 0),
            };
            let rules = match &e {
                Decision::Decided { evidence: Some(ev), .. } => ev.rules,
                _ => 0,
            };
            println!(
                "{p} {w} {verdict} {states} {verdict_s:.3} {strategy_s:.3} {rules} | {} {}",
                cell("T3_dc_check_s", "-", w, p),
                cell("T4_strategy_generation_s", "block1", w, p)
            );
        }
    }
}

/// `TGAC_CORPUS=../shared/corpus cargo bench --bench solve -- goac`: the consistent
/// GOAC corpus plan, lowered against `controll2_20flex` (as planned, and with the
/// paper's uncontrollable activities), decided by the backward algorithm.
fn goac(c: &mut Criterion) {
    let Some(dir) = std::env::var_os("TGAC_CORPUS") else { return };
    let dir = std::path::PathBuf::from(dir).join("platinum");
    let (domain, plan) = builders::load(
        &dir.join("goac/dom/GOAC-Domain-PM3-controll2_20flex.ddl"),
        &dir.join("plans/goac/20160524_180149_goac-2g-1wind_p.plan"),
    )
    .expect("the GOAC plan checks");
    let mut g = c.benchmark_group("goac");
    g.sample_size(10);
    for (name, unc) in [("as-planned", ""), ("paper-uncontrollable", PAPER_UNCONTROLLABLE)] {
        let opts = tgac::ta::lower::Options {
            uncontrollable: unc.split(',').filter(|u| !u.is_empty()).map(String::from).collect(),
            ..Default::default()
        };
        let (net, _) = tgac::ta::lower::lower(Some(&domain), &plan, &opts);
        let net = net.expect("the GOAC plan lowers");
        g.bench_function(name, |b| b.iter(|| decide(&net, false)));
    }
    g.finish();
}

/// The paper's uncontrollable activities of the GOAC domain.
const PAPER_UNCONTROLLABLE: &str = "GoingTo,MovingTo,Camera.TakingPicture,Communicating";

/// The first not-DC hub game (`games/hub.rs`) of `nodes` points (a third of them
/// contingent) of the random sequence seeded with `nodes`, as `stnu-tga` picks its
/// networks, that is not lost at once (its solve explores 20 states or more).
fn first_not_dc_hub(nodes: usize) -> Network {
    use rand::SeedableRng;
    let mut rng = rand::rngs::StdRng::seed_from_u64(nodes as u64);
    loop {
        let net = random_stnu::random_stnu(&mut rng, nodes, (nodes / 3).max(1));
        if matches!(tgac::stnu::check(&net), tgac::stnu::Check::NotControllable(_)) {
            let game = hub::to_hub_game(&net);
            if let Decision::Decided { stats, .. } = decide(&game, false)
                && stats.states >= 20
            {
                return game;
            }
        }
    }
}

/// The hub sizes of `hub/nN-...` and of `TGAC_HUB_DIR`.
const HUB_SIZES: [usize; 4] = [6, 8, 10, 12];

/// `TGAC_HUB_DIR=DIR cargo bench --bench solve`: writes the hub games of
/// [`HUB_SIZES`] and the 20-point one ([`hub_20`]) as UPPAAL XML (`DIR/hub-nN.xml`),
/// for timing the whole `tgac solve` command on them (docs/solver.md, "The cost of
/// evidence").
fn write_hubs(dir: &std::path::Path) {
    let games = HUB_SIZES.into_iter().map(|n| (n, first_not_dc_hub(n)));
    for (nodes, game) in games.chain(std::iter::once((20, hub_20()))) {
        let path = dir.join(format!("hub-n{nodes}.xml"));
        std::fs::write(&path, tgac::export::xml::write(&game)).expect("writes");
        println!("{}", path.display());
    }
}

fn main() {
    if std::env::var_os("TGAC_SOLVE_GRID").is_some() {
        grid();
        return;
    }
    if let Some(dir) = std::env::var_os("TGAC_HUB_DIR") {
        write_hubs(std::path::Path::new(&dir));
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    goac(&mut c);
    benches();
    Criterion::default().configure_from_args().final_summary();
}
