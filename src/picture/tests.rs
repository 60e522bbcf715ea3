//! The Gantt chart's geometry, checked on its layout: no two texts overlap, every
//! window has a width, every arrow a head at its target, the legend names exactly
//! the kinds of things drawn, and a counter-play is drawn on the plan's own windows.

use super::*;
use crate::ir::{Interval, PlanTimeline, Relation, Token};
use crate::source::Origin;

fn token(id: &str, value: &str, end: (i64, Option<i64>), dur: (i64, Option<i64>)) -> Token {
    Token {
        id: id.into(),
        value: value.into(),
        params: vec![],
        end: Interval::new(end.0, end.1),
        duration: Interval::new(dur.0, dur.1),
        controllable: None,
        unallocated: false,
        joined: true,
        origin: Origin::generated("test"),
    }
}

fn timeline(name: &str, external: bool, tokens: Vec<Token>) -> PlanTimeline {
    PlanTimeline { name: name.into(), external, tokens, origin: Origin::generated("test") }
}

fn relation(name: &str, reference: usize, target: usize, bounds: Vec<Interval>) -> Relation {
    Relation {
        name: name.into(),
        reference,
        target: Some(target),
        bounds,
        constraints: vec![],
        origin: Origin::generated("test"),
    }
}

fn plan(timelines: Vec<PlanTimeline>, relations: Vec<Relation>, horizon: i64) -> Plan {
    Plan {
        name: "p".into(),
        domain: String::new(),
        horizon,
        timelines,
        relations,
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: Origin::generated("test"),
    }
}

/// The not-controllable example of examples/stnu: c (nature's, ends in [1, 3]) and
/// b (ends in [0, 1]), with `b END-END [0, 1] c`.
fn not_dc() -> Plan {
    plan(
        vec![
            timeline(
                "Work.work",
                false,
                vec![
                    token("c", "Busy", (1, Some(3)), (1, Some(3))),
                    token("c_done", "Done", (10, Some(10)), (0, None)),
                ],
            ),
            timeline(
                "Exec.exec",
                false,
                vec![
                    token("b", "Wait", (0, Some(1)), (0, Some(1))),
                    token("b_done", "Fired", (10, Some(10)), (0, None)),
                ],
            ),
        ],
        vec![Relation {
            constraints: vec![crate::ir::PointConstraint {
                from: crate::ir::TokenPoint::End(2),
                to: crate::ir::TokenPoint::End(0),
                bounds: Interval::new(0, Some(1)),
            }],
            ..relation("END-END", 2, 0, vec![Interval::new(0, Some(1))])
        }],
        10,
    )
}

/// Crowded windows that overlap on one row, long names, an observed timeline of
/// fixed times, and relations between them.
fn crowded() -> Plan {
    let row: Vec<Token> = (0..8)
        .map(|k| {
            token(&format!("tok{k}_with_a_long_id"), "Value", (k * 2, Some(40 + k)), (0, None))
        })
        .collect();
    let obs = vec![
        token("w0", "NotVisible", (20, Some(20)), (20, Some(20))),
        token("w1", "Visible", (30, Some(30)), (10, Some(10))),
        token("w2", "NotVisible", (30, Some(30)), (0, Some(0))),
    ];
    let rels = (0..7).map(|k| relation("BEFORE", k, k + 1, vec![])).collect();
    plan(
        vec![
            timeline("AComponentWithAVeryLongName.and_its_even_longer_timeline", false, row),
            timeline("Windows.visibility", true, obs),
        ],
        rels,
        100,
    )
}

fn cases() -> Vec<(&'static str, Plan, GanttOptions)> {
    let nature = vec![true, false, false, false];
    let counter = CounterPlay {
        tokens: vec![0, 2],
        relations: vec![0],
        pushes: vec![(0, true)],
        lines: vec!["nature: end of c comes as late as it may, 3 after Z".into()],
    };
    vec![
        ("plain", not_dc(), GanttOptions { nature: nature.clone(), ..GanttOptions::default() }),
        (
            "counter-play",
            not_dc(),
            GanttOptions {
                nature: nature.clone(),
                counter: Some(counter),
                ..GanttOptions::default()
            },
        ),
        (
            "runs",
            not_dc(),
            GanttOptions {
                nature,
                runs: vec![vec![(0, 2.0), (2, 1.0)]; 5],
                ..GanttOptions::default()
            },
        ),
        ("crowded", crowded(), GanttOptions { relations: true, ..GanttOptions::default() }),
        ("empty", plan(vec![], vec![], 10), GanttOptions::default()),
        ("profiles", not_dc(), GanttOptions { profiles: profiles(), ..GanttOptions::default() }),
    ]
}

/// A renewable resource's usage and a consumable one's levels, as `plan::profiles` gives them.
fn profiles() -> Vec<crate::plan::Profile> {
    use crate::ir::ResourceKind;
    use crate::plan::{Profile, Step};
    let step = |from, to, value| Step { from, to, value };
    vec![
        Profile {
            name: "Power.energy".into(),
            kind: Some(ResourceKind::Renewable { capacity: 10 }),
            high: vec![step(0, 2, 7), step(2, 5, 14), step(5, 10, 0)],
            low: Vec::new(),
        },
        Profile {
            name: "Water.tank".into(),
            kind: Some(ResourceKind::Consumable { min: 0, max: 10, initial: 5 }),
            high: vec![step(0, 10, 10)],
            low: vec![step(0, 3, 5), step(3, 10, -3)],
        },
    ]
}

#[test]
fn a_resource_band_holds_its_steps_and_its_limits() {
    let l = layout(&not_dc(), &GanttOptions { profiles: profiles(), ..GanttOptions::default() });
    assert_eq!(l.profiles.len(), 2);
    let inside = |b: &crate::picture::ProfileBand, &(x, y): &(f64, f64)| {
        x >= l.plot.x - 1e-9 && x <= l.plot.right() + 1e-9 && y >= b.rect.y && y <= b.rect.bottom()
    };
    for b in &l.profiles {
        assert!(b.high.iter().chain(&b.low).all(|p| inside(b, p)), "{b:?}");
        assert!(b.limits.iter().all(|&y| y >= b.rect.y && y <= b.rect.bottom()), "{b:?}");
    }
    // the usage of 14 is drawn above the capacity line of 10, 0 below it
    let (usage, cap) = (&l.profiles[0].high, l.profiles[0].limits[0]);
    assert!(usage.iter().any(|p| p.1 < cap) && usage.iter().any(|p| p.1 > cap), "{usage:?}");
    assert_eq!(l.profiles[1].limits.len(), 2, "max and min");
    for s in [Swatch::Profile, Swatch::LowLevel, Swatch::Limit] {
        assert!(drawn(&l).contains(&s), "{s:?} in the legend");
    }
}

#[test]
fn no_two_texts_overlap_and_all_lie_inside_the_picture() {
    for (name, plan, opts) in cases() {
        let l = layout(&plan, &opts);
        let page = Rect::new(0.0, 0.0, l.width, l.height);
        for (i, a) in l.labels.iter().enumerate() {
            assert!(page.contains(&a.rect), "{name}: `{}` is outside the picture", a.text);
            for b in &l.labels[i + 1..] {
                assert!(!a.rect.overlaps(&b.rect), "{name}: `{}` meets `{}`", a.text, b.text);
            }
        }
    }
}

#[test]
fn row_names_are_whole_and_left_of_the_plot() {
    for (name, plan, opts) in cases() {
        let l = layout(&plan, &opts);
        for tl in &plan.timelines {
            let label =
                l.labels.iter().find(|t| t.role == Role::Row && t.text.starts_with(&tl.name));
            let label = label.unwrap_or_else(|| panic!("{name}: no row name {}", tl.name));
            assert!(label.rect.right() < l.plot.x, "{name}: {} runs into the plot", tl.name);
        }
    }
}

#[test]
fn every_window_has_a_width_and_none_hides_another() {
    for (name, plan, opts) in cases() {
        let l = layout(&plan, &opts);
        assert_eq!(l.windows.len(), plan.tokens().count(), "{name}: a window per token");
        for (i, a) in l.windows.iter().enumerate() {
            assert!(a.rect.w >= MIN_WINDOW - 1e-9 && a.rect.h > 0.0, "{name}: {a:?}");
            assert!(l.plot.contains(&a.rect), "{name}: {} outside the plot", a.title);
            for b in &l.windows[i + 1..] {
                assert!(!a.rect.overlaps(&b.rect), "{name}: {} hides {}", a.title, b.title);
            }
        }
    }
}

#[test]
fn every_arrow_has_a_head_at_its_target() {
    for (name, plan, opts) in cases() {
        let l = layout(&plan, &opts);
        let drawn = plan.relations.len() * usize::from(opts.relations)
            + opts.counter.as_ref().map_or(0, |c| c.relations.len());
        assert_eq!(l.arrows.len(), drawn.min(plan.relations.len()), "{name}");
        for a in &l.arrows {
            let [tip, b, c] = a.head;
            assert_eq!(tip, a.to, "{name}");
            let area = ((b.0 - tip.0) * (c.1 - tip.1) - (c.0 - tip.0) * (b.1 - tip.1)).abs() / 2.0;
            assert!(area > 10.0, "{name}: a head of area {area}");
            let target = plan.relations[a.relation].target.unwrap();
            let w = l.windows.iter().find(|w| w.token == target).unwrap();
            let near = Rect::new(w.rect.x - 0.5, w.rect.y - 0.5, w.rect.w + 1.0, w.rect.h + 1.0);
            assert!(
                near.contains(&Rect::new(tip.0, tip.1, 0.0, 0.0)),
                "{name}: tip off its target"
            );
        }
    }
}

#[test]
fn the_legend_names_only_what_is_drawn() {
    for (name, plan, opts) in cases() {
        let l = layout(&plan, &opts);
        let named: Vec<Swatch> = l.legend.iter().map(|i| i.swatch).collect();
        assert_eq!(named, drawn(&l), "{name}");
        for s in &named {
            assert!(l.labels.iter().any(|t| t.role == Role::Legend && t.text == legend_text(*s)));
        }
    }
    let (_, plan, opts) = cases().remove(0);
    let named: Vec<Swatch> = layout(&plan, &opts).legend.iter().map(|i| i.swatch).collect();
    for absent in [Swatch::Relation, Swatch::CounterPlay, Swatch::RunEnd, Swatch::Observed] {
        assert!(!named.contains(&absent), "{absent:?} is not drawn on the plain chart");
    }
}

#[test]
fn a_counter_play_is_marked_on_the_plans_own_windows() {
    let (_, plan, opts) = cases().remove(1);
    let l = layout(&plan, &opts);
    let c = l.windows.iter().find(|w| w.token == 0).unwrap();
    assert!(c.marked && l.windows.iter().filter(|w| w.marked).count() == 2);
    // c's own window is [1, 3]; the network tightens it to [1, 2], drawn inside.
    let x = |t: f64| l.plot.x + t / 4.0 * l.plot.w;
    assert!((c.rect.x - x(1.0)).abs() < 1e-6 && (c.rect.right() - x(3.0)).abs() < 1e-6, "{c:?}");
    let t = c.tightened.expect("the tightened window");
    assert!((t.right() - x(2.0)).abs() < 1e-6 && c.rect.contains(&t), "{t:?}");
    assert_eq!(l.pushes.len(), 1);
    assert!((l.pushes[0][0].0 - c.rect.right()).abs() < 1e-6, "nature pushes c to its latest end");
    assert!(l.arrows.iter().all(|a| a.marked) && l.arrows.len() == 1);
    assert!(l.labels.iter().any(|t| t.role == Role::CounterPlay));
    assert!(l.labels.iter().any(|t| t.role == Role::Relation && t.text == "b END-END [0, 1] c"));
}

#[test]
fn the_svg_draws_the_layout() {
    for (name, plan, opts) in cases() {
        let svg = gantt(&plan, &opts);
        let l = layout(&plan, &opts);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{name}");
        assert_eq!(svg.matches("<text").count(), l.labels.len(), "{name}");
        let polygons = l.arrows.len()
            + l.pushes.len()
            + l.legend
                .iter()
                .filter(|i| {
                    matches!(i.swatch, Swatch::Relation | Swatch::CounterRelation | Swatch::Push)
                })
                .count();
        assert_eq!(svg.matches("<polygon").count(), polygons, "{name}");
    }
}

#[test]
fn windows_that_touch_share_a_lane_and_overlapping_ones_do_not() {
    let l = layout(&crowded(), &GanttOptions::default());
    let lane = |g: usize| l.windows.iter().find(|w| w.token == g).unwrap().rect.y;
    // w0 [0, 20] and w1 [20, 30] touch; the eight windows of the first row overlap.
    assert_eq!(lane(8), lane(9));
    assert_eq!(l.rows[0].lanes, 8);
}

#[test]
fn no_arrow_crosses_a_relations_name() {
    for (name, plan, opts) in cases() {
        let l = layout(&plan, &opts);
        for t in l.labels.iter().filter(|t| t.role == Role::Relation) {
            for a in &l.arrows {
                assert!(!geometry::segment_meets(&t.rect, a.from, a.to), "{name}: `{}`", t.text);
            }
        }
    }
}

#[test]
fn each_wide_step_of_a_band_is_labelled_with_its_level() {
    let l = layout(&not_dc(), &GanttOptions { profiles: profiles(), ..GanttOptions::default() });
    let within = |b: &crate::picture::ProfileBand| -> Vec<&str> {
        let inside = l.labels.iter().filter(|t| b.rect.contains(&t.rect) && t.size < 12.0);
        inside.map(|t| t.text.as_str()).collect()
    };
    // the plan ends at 4: the usage's last step (0 from 5) lies past the axis
    assert_eq!(within(&l.profiles[0]), ["7", "14"], "the usage band's levels");
    assert_eq!(within(&l.profiles[1]), ["10", "5", "-3"], "the tank's highest, then lowest");
    for (b, t) in l.profiles.iter().flat_map(|b| l.labels.iter().map(move |t| (b, t))) {
        if t.rect.overlaps(&b.rect) {
            assert!(b.rect.contains(&t.rect), "`{}` lies across its band's edge", t.text);
        }
    }
}
