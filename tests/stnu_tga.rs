//! The zone solver against the STNU path on the timed games of Cimatti et al. 2016
//! (`tgac::stnu::tga`): 1,000 random STNUs of 4 to 12 points, each decided by Morris
//! 2014 (`stnu::check`) and by the zone solver on its translation
//! (`control: A[] not goal`); both verdicts must be well represented at every size.

#[path = "games/hub.rs"]
mod hub;
#[path = "games/random_stnu.rs"]
mod random_stnu;

use rand::SeedableRng;
use random_stnu::random_stnu;
use tgac::solver::game::Algorithm;
use tgac::solver::{self, Decision, Options, Verdict};
use tgac::stnu;

fn zones_dc(net: &stnu::Network, algorithm: Algorithm, evidence: bool) -> bool {
    let game = stnu::tga::to_game(net);
    let mut opts = Options { algorithm, ..Options::default() };
    match solver::decide(&game, &game.queries[0], &mut opts, evidence).expect("solves") {
        Decision::Decided { verdict, .. } => verdict == Verdict::Controllable,
        Decision::Unknown { limit, .. } => panic!("no verdict: {limit}"),
    }
}

fn stnu_dc(net: &stnu::Network) -> bool {
    net.validate().expect("a well-formed STNU");
    matches!(stnu::check(net), stnu::Check::Controllable(_))
}

/// (points, STNUs of that size): 1,000 in all, most of them small (a 12-point game
/// takes about 5 s in a debug build, 0.3 s in release: `benches/solve.rs`).
const SIZES: &[(usize, usize)] =
    &[(4, 525), (5, 260), (6, 130), (7, 50), (8, 20), (9, 8), (10, 4), (11, 2), (12, 1)];

#[test]
fn zones_agree_with_the_stnu_path_on_random_stnus() {
    assert_eq!(SIZES.iter().map(|s| s.1).sum::<usize>(), 1000);
    let (mut large_dc, mut large_not) = (0, 0);
    for &(nodes, count) in SIZES {
        let mut rng = rand::rngs::StdRng::seed_from_u64(20261224 + nodes as u64);
        let (mut dc, mut not) = (0, 0);
        for i in 0..count {
            let net = random_stnu(&mut rng, nodes, (nodes / 3).max(1));
            let expected = stnu_dc(&net);
            let got = zones_dc(&net, Algorithm::Auto, false);
            assert_eq!(
                got, expected,
                "{nodes} points, case {i}: zones {got}, STNU {expected}: {net:?}"
            );
            if expected { dc += 1 } else { not += 1 }
        }
        // (the largest sizes have too few cases each: their verdicts are counted together)
        if count < 8 {
            (large_dc, large_not) = (large_dc + dc, large_not + not);
            continue;
        }
        // Both verdicts at every size, or the test proves little.
        assert!(dc * 5 >= count && not * 5 >= count, "{nodes} points: {dc} DC, {not} not");
    }
    assert!(large_dc >= 1 && large_not >= 1, "10-12 points: {large_dc} DC, {large_not} not");
}

/// The on-the-fly algorithm, with the evidence (the controller's strategy checked in
/// closed loop, or nature's counter-play), on the small sizes it decides quickly.
#[test]
fn on_the_fly_with_evidence_agrees_on_small_stnus() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let (mut dc, mut not) = (0, 0);
    for i in 0..60 {
        let nodes = 4 + i % 3;
        let net = random_stnu(&mut rng, nodes, (nodes / 3).max(1));
        let expected = stnu_dc(&net);
        assert_eq!(zones_dc(&net, Algorithm::OnTheFly, true), expected, "case {i}: {net:?}");
        assert_eq!(zones_dc(&net, Algorithm::Backward, true), expected, "case {i}: {net:?}");
        if expected { dc += 1 } else { not += 1 }
    }
    assert!(dc >= 10 && not >= 10, "{dc} DC, {not} not");
}

/// The one-template translation around an urgent hub (`games/hub.rs`, the shape of the
/// CSTNU Tool's models, benchmarked in `benches/solve.rs` `hub`) gives the STNU's
/// verdict too, with the evidence (the strategy checked in closed loop, or nature's
/// counter-play).
#[test]
fn the_hub_translation_agrees_on_random_stnus() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(41);
    let (mut dc, mut not) = (0, 0);
    for i in 0..60 {
        let nodes = 4 + i % 4;
        let net = random_stnu(&mut rng, nodes, (nodes / 3).max(1));
        let expected = stnu_dc(&net);
        let game = hub::to_hub_game(&net);
        assert_eq!(game.automata.len(), 1);
        assert_eq!(game.clocks.len(), nodes);
        for (algorithm, evidence) in [(Algorithm::Auto, false), (Algorithm::OnTheFly, true)] {
            let mut opts = Options { algorithm, ..Options::default() };
            let got = match solver::decide(&game, &game.queries[0], &mut opts, evidence) {
                Ok(Decision::Decided { verdict, .. }) => verdict == Verdict::Controllable,
                other => panic!("case {i}: {other:?}"),
            };
            assert_eq!(got, expected, "case {i} ({algorithm:?}): {net:?}");
        }
        if expected { dc += 1 } else { not += 1 }
    }
    assert!(dc >= 10 && not >= 10, "{dc} DC, {not} not");
}

/// The evidence rendered in some forms only (`solver::decide_forms`, what `tgac solve`
/// asks for): each form asked for is the one `decide` renders with all of them, the
/// others are empty, and the strategy is the same; on hub games of both verdicts.
#[test]
fn evidence_in_some_forms_is_the_same_evidence() {
    use solver::Forms;
    let mut rng = rand::rngs::StdRng::seed_from_u64(5);
    let mut verdicts = Vec::new();
    for i in 0..12 {
        let net = random_stnu(&mut rng, 5 + i % 3, 2);
        let game = hub::to_hub_game(&net);
        let decide = |forms| {
            let mut opts = Options::default();
            match solver::decide_forms(&game, &game.queries[0], &mut opts, forms) {
                Ok(Decision::Decided { verdict, evidence, .. }) => (verdict, evidence),
                other => panic!("case {i}: {other:?}"),
            }
        };
        let (verdict, all) = decide(Some(Forms::ALL));
        let all = all.expect("evidence asked for");
        if !verdicts.contains(&verdict) {
            verdicts.push(verdict);
        }
        assert!(decide(None).1.is_none(), "case {i}: no forms, no evidence");
        for (text, json, explained) in [
            (true, false, false),
            (false, true, false),
            (false, false, true),
            (false, false, false),
        ] {
            let (v, some) = decide(Some(Forms { text, json, explained }));
            let some = some.expect("evidence asked for");
            assert_eq!(v, verdict);
            assert_eq!(some.rules, all.rules, "case {i}");
            assert_eq!(some.strategy.states.len(), all.strategy.states.len(), "case {i}");
            assert_eq!(some.text, if text { all.text.clone() } else { String::new() });
            assert_eq!(some.json, if json { all.json.clone() } else { serde_json::Value::Null });
            assert_eq!(
                some.explained,
                if explained { all.explained.clone() } else { String::new() }
            );
        }
    }
    assert_eq!(verdicts.len(), 2, "both verdicts: {verdicts:?}");
}

/// The translation's shape: a clock per point, nature's bound as her invariant, the
/// safety query.
#[test]
fn the_translation_has_a_clock_per_point_and_a_safety_query() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(1);
    let net = random_stnu(&mut rng, 6, 2);
    let game = stnu::tga::to_game(&net);
    assert_eq!(game.clocks.len(), 6);
    assert!(matches!(game.queries[..], [tgac::ta::Query::Safety { .. }]));
    let xml = tgac::export::xml::write(&game);
    assert!(xml.contains("control: A[] !(Monitor.goal)") || xml.contains("control: A[]"), "{xml}");
    assert!(xml.contains("controllable=\"false\""));
}

fn tgac(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap()
}

/// `tgac export NET.stnu --to tga-cimatti` writes a model that `tgac solve` decides as
/// the STNU path does (DESIGN.md's pair), with `--no-evidence` and with a counter-play.
#[test]
fn export_to_tga_cimatti_and_solve() {
    let dir = std::env::temp_dir().join(format!("tgac-tga-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, holds) in [("design_dc", true), ("design_not_dc", false)] {
        let out = dir.join(format!("{name}.xml"));
        let input = format!("tests/stnu/{name}.stnu");
        let run = tgac(&["export", &input, "--to", "tga-cimatti", "-o", out.to_str().unwrap()]);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        let solved = tgac(&["solve", out.to_str().unwrap(), "--no-evidence", "--format", "json"]);
        let text = String::from_utf8_lossy(&solved.stdout);
        assert!(solved.status.success(), "{text}{}", String::from_utf8_lossy(&solved.stderr));
        let verdict = if holds { "\"controllable\"" } else { "\"not-controllable\"" };
        assert!(text.contains(verdict) && !text.contains("evidence"), "{name}: {text}");
        let strat = dir.join(format!("{name}.strategy"));
        let with = tgac(&["solve", out.to_str().unwrap(), "--strategy", strat.to_str().unwrap()]);
        assert!(with.status.success() && strat.exists(), "{name}");
    }
    // Only with the evidence flags' absence.
    let out = dir.join("design_dc.xml");
    let both = tgac(&["solve", out.to_str().unwrap(), "--no-evidence", "--strategy", "s.txt"]);
    assert_eq!(both.status.code(), Some(2));
    // A GraphML STNU is exported alone, as a game.
    let back = tgac(&["export", "tests/stnu/design_dc.stnu", "--to", "stnu", "-o", "x.stnu"]);
    assert!(String::from_utf8_lossy(&back.stderr).contains("E0705"));
    std::fs::remove_dir_all(&dir).unwrap();
}
