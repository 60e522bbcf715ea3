//! `--gantt` end to end: on a plan that is not controllable, `solve` marks nature's
//! counter-play on the plan's own windows, on the STNU path and on zones; a
//! controllable plan's chart has no counter-play; a plan with resources gets their
//! worst-case profiles. (The geometry is checked on the
//! layout, in `src/picture/tests.rs`.)

fn tgac(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .expect("runs tgac")
}

#[test]
fn the_counter_play_is_marked_on_a_plan_that_is_not_controllable() {
    let tmp = std::env::temp_dir().join(format!("tgac-gantt-counter-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let ddl = "examples/stnu/stnu.ddl";
    // (plan, algorithm, counter-play shown, words it must show)
    let cases: [(&str, &str, bool, &[&str]); 3] = [
        (
            "not_dc",
            "stnu",
            true,
            &["nature: end of c comes as late as it may", "b END-END [0, 1] c"],
        ),
        ("not_dc", "zones", true, &["nature wins; its moves:", "token c + Busy"]),
        ("dc", "stnu", false, &[]),
    ];
    for (plan, algorithm, shown, words) in cases {
        let svg = tmp.join(format!("{plan}-{algorithm}.svg"));
        let path = format!("examples/stnu/{plan}.plan");
        let out = tgac(&[
            "solve",
            ddl,
            &path,
            "--algorithm",
            algorithm,
            "--gantt",
            svg.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{plan}: {}", String::from_utf8_lossy(&out.stderr));
        let text = std::fs::read_to_string(&svg).unwrap();
        let marked = text.contains("nature's counter-play in red");
        assert_eq!(marked, shown, "{plan} on {algorithm}");
        for w in words {
            assert!(text.contains(w), "{plan} on {algorithm}: no `{w}`");
        }
        // The plan's own window of c, [1, 3], not the tightened [1, 2].
        assert!(text.contains("c Busy ends in [1, 3]"), "{plan} on {algorithm}");
    }
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// docs/pictures/not_dc.svg is the chart `solve` draws now (regenerate it with
/// `tgac solve examples/stnu/stnu.ddl examples/stnu/not_dc.plan --gantt
/// docs/pictures/not_dc.svg` when the pictures change).
#[test]
fn the_documented_charts_are_the_ones_drawn() {
    let svg = std::env::temp_dir().join(format!("tgac-gantt-doc-{}.svg", std::process::id()));
    // (domain, plan, the picture in docs/pictures/)
    let cases = [
        ("examples/stnu/stnu.ddl", "examples/stnu/not_dc.plan", "not_dc.svg"),
        (
            "tests/planner/two_arms.ddl",
            "tests/planner/two_arms_forced.tplan",
            "two_arms_forced.svg",
        ),
    ];
    for (ddl, plan, picture) in cases {
        let out = tgac(&["solve", ddl, plan, "--gantt", svg.to_str().unwrap()]);
        assert!(out.status.success());
        let drawn = std::fs::read_to_string(&svg).unwrap();
        let documented = std::fs::read_to_string(format!("docs/pictures/{picture}")).unwrap();
        assert!(drawn == documented, "docs/pictures/{picture} is stale: regenerate it");
        std::fs::remove_file(&svg).unwrap();
    }
}

/// A plan with resources: each resource timeline's worst-case profile is drawn under
/// the timelines, with its limits: `(domain, plan, words the chart must show)`.
#[test]
fn resource_profiles_are_drawn_under_the_timelines() {
    let tmp = std::env::temp_dir().join(format!("tgac-gantt-profile-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let cases: [(&str, &str, &[&str]); 2] = [
        ("two_arms", "two_arms_forced", &["Power.energy", "capacity 10", "worst case"]),
        ("tank", "tank_race", &["Water.tank", "max 10", "min 0", "lowest level"]),
    ];
    for (ddl, plan, words) in cases {
        let svg = tmp.join(format!("{plan}.svg"));
        let (ddl, plan) =
            (format!("tests/planner/{ddl}.ddl"), format!("tests/planner/{plan}.tplan"));
        let out = tgac(&["solve", &ddl, &plan, "--gantt", svg.to_str().unwrap()]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("<polyline"), "{plan}: a step line");
        for w in words {
            assert!(text.contains(w), "{plan}: `{w}` in the chart");
        }
    }
    std::fs::remove_dir_all(&tmp).ok();
}

/// `simulate --gantt` on plans whose zones' model has tokens the plan has not (an
/// unallocated interval made explicit before an unjoined token, a resource token on a
/// timeline of its own): every run's end is drawn on its own token's window, inside
/// its end window, and nature's tokens are drawn as nature's:
/// `(domain, plan, nature's tokens)`.
#[test]
fn run_ends_are_drawn_on_their_own_tokens() {
    let tmp = std::env::temp_dir().join(format!("tgac-gantt-runs-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let cases: [(&str, &str, &[&str]); 2] =
        [("tank", "tank_gap.plan", &[]), ("arms_during", "arms_during_ordered.tplan", &["lw"])];
    for (ddl, plan, nature) in cases {
        let svg = tmp.join(format!("{plan}.svg"));
        let (ddl, path) = (format!("tests/planner/{ddl}.ddl"), format!("tests/planner/{plan}"));
        let out = tgac(&["simulate", &ddl, &path, "--runs", "4", "--gantt", svg.to_str().unwrap()]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = std::fs::read_to_string(&svg).unwrap();
        let (windows, ticks) = (windows(&text), ticks(&text));
        assert!(ticks.len() >= 4 * 6, "{plan}: {} ticks", ticks.len());
        for &(x, y) in &ticks {
            let on = windows
                .iter()
                .find(|w| (w.y - 2.0 - y).abs() < 0.01 && w.x <= x && x <= w.x + w.w + 0.01);
            assert!(on.is_some(), "{plan}: the tick at ({x}, {y}) is on no window of its row");
        }
        for w in &windows {
            let id = w.title.split(' ').next().unwrap();
            let orange = w.fill == "#fde0be";
            assert_eq!(orange, nature.contains(&id), "{plan}: {} drawn as nature's", w.title);
        }
    }
    std::fs::remove_dir_all(&tmp).ok();
}

struct Window {
    title: String,
    x: f64,
    y: f64,
    w: f64,
    fill: String,
}

/// The value of the attribute `name` in `tag`.
fn attr<'t>(tag: &'t str, name: &str) -> &'t str {
    let at = tag.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
    &tag[at..at + tag[at..].find('"').unwrap()]
}

/// The token windows of a chart: `<g><title>…</title><rect …>`.
fn windows(svg: &str) -> Vec<Window> {
    let num = |tag: &str, name: &str| attr(tag, name).parse::<f64>().unwrap();
    svg.split("<g><title>")
        .skip(1)
        .filter_map(|g| {
            let (title, rest) = g.split_once("</title><rect")?;
            let tag = &rest[..rest.find('>')?];
            let fill = attr(tag, "fill").to_string();
            let (x, y, w) = (num(tag, "x"), num(tag, "y"), num(tag, "width"));
            Some(Window { title: title.to_string(), x, y, w, fill })
        })
        .collect()
}

/// The runs' ends: black vertical lines, `(x, top)`, drawn translucent (the legend's
/// swatch is not).
fn ticks(svg: &str) -> Vec<(f64, f64)> {
    let num = |tag: &str, name: &str| attr(tag, name).parse::<f64>().unwrap();
    svg.split("<line")
        .skip(1)
        .map(|l| &l[..l.find('>').unwrap()])
        .filter(|tag| attr(tag, "stroke") == "black" && tag.contains(" opacity="))
        .map(|tag| (num(tag, "x1"), num(tag, "y1")))
        .collect()
}
