//! Pictures (SVG, drawn with plotters): the Gantt chart of a plan, with the runs of
//! a simulation over it.
//!
//! One row per timeline, first on top. A token is a bar from its earliest to its
//! latest end (bounds tightened by the plan's temporal network), on a thin line from
//! its earliest start; nature's tokens are orange and marked `(u)`, the
//! controller's blue, observed timelines grey. On request, every relation is an
//! arrow from its reference token's end window to its target's. The ends of the
//! tokens in executed runs are black ticks over the rows.

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::ir::stn::{Stn, Tightened};
use crate::ir::{Interval, Plan};
use plotters::coord::Shift;
use plotters::prelude::*;

/// What to draw over the plan.
#[derive(Clone, Debug, Default)]
pub struct GanttOptions {
    /// Whether each token's end is nature's (global token order); empty: all the
    /// controller's.
    pub nature: Vec<bool>,
    /// Runs: `(token, end time)` in plan units.
    pub runs: Vec<Vec<(usize, f64)>>,
    pub relations: bool,
}

const ROW: u32 = 46;
const NAMES: u32 = 240;

/// The Gantt chart of `plan` as an SVG document.
pub fn gantt(plan: &Plan, opts: &GanttOptions) -> Result<String, Diagnostic> {
    let bounds = token_bounds(plan);
    let rows = plan.timelines.len().max(1);
    let height = 90 + ROW * rows as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (960, height)).into_drawing_area();
        draw(&root, plan, &bounds, opts, rows).map_err(|e| {
            Diagnostic::error("E1010", format!("the Gantt chart could not be drawn: {e}"))
        })?;
        root.present().map_err(|e| Diagnostic::error("E1010", format!("{e}")))?;
    }
    Ok(svg)
}

/// (earliest start, latest end, end window) of every token, tightened when the
/// temporal network is consistent.
fn token_bounds(plan: &Plan) -> Vec<(f64, f64, Interval)> {
    let h = plan.horizon as f64;
    let tightened: Option<Tightened> = Stn::from_plan(plan, None, None).propagate().ok();
    let mut out = Vec::new();
    for (i, tl) in plan.timelines.iter().enumerate() {
        let mut prev_end = Interval::exactly(0);
        for (k, t) in tl.tokens.iter().enumerate() {
            let g = plan.token_index(i, k);
            let (start, end) = match &tightened {
                Some(tt) => (tt.start[g], tt.end[g]),
                None => (prev_end, t.end),
            };
            let ub = |iv: Interval| iv.ub.map_or(h, |u| (u as f64).min(h));
            out.push((start.lb as f64, ub(end), end));
            prev_end = end;
        }
    }
    out
}

/// The time axis's extent: the latest bounded end of a token or of a run, or the
/// horizon when nothing ends before it. A plan planned against a long horizon then
/// is not squashed into its first tenth; an end window open up to the horizon is
/// drawn to the edge of the chart.
fn x_extent(plan: &Plan, bounds: &[(f64, f64, Interval)], opts: &GanttOptions) -> f64 {
    let h = plan.horizon.max(1) as f64;
    let ends = bounds.iter().flat_map(|&(s, e, end)| [s, end.lb as f64, e]);
    let runs = opts.runs.iter().flatten().map(|&(_, t)| t);
    let last = ends.chain(runs).filter(|&t| t < h).fold(0f64, f64::max);
    if last > 0.0 { (last + last / 10.0).ceil().min(h) } else { h }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Failure = Box<dyn std::error::Error>;

fn draw(
    root: &Area,
    plan: &Plan,
    bounds: &[(f64, f64, Interval)],
    opts: &GanttOptions,
    rows: usize,
) -> Result<(), Failure> {
    root.fill(&WHITE)?;
    let h = x_extent(plan, bounds, opts);
    let title = if opts.runs.is_empty() {
        format!("plan {}", plan.name)
    } else {
        format!("plan {} with {} runs", plan.name, opts.runs.len())
    };
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(34)
        .y_label_area_size(NAMES)
        .build_cartesian_2d(0f64..h * 1.04, 0f64..rows as f64)?;
    chart.configure_mesh().disable_y_mesh().y_labels(0).x_desc("time").draw()?;
    let row_y = |tl: usize| (rows - 1 - tl) as f64;
    let nature = |g: usize| opts.nature.get(g).copied().unwrap_or(false);
    for (i, tl) in plan.timelines.iter().enumerate() {
        let y = row_y(i);
        let (px, py) = chart.backend_coord(&(0.0, y + 0.5));
        let label = if tl.external { format!("{} (obs.)", tl.name) } else { tl.name.clone() };
        root.draw(&Text::new(label, (8, py - 7), ("sans-serif", 12)))?;
        let _ = px;
        for k in 0..tl.tokens.len() {
            let g = plan.token_index(i, k);
            let (s, e, end) = bounds[g];
            let (s, e) = (s.min(h), e.min(h));
            let (light, dark) = match (tl.external, nature(g)) {
                (true, _) => (RGBColor(225, 225, 225), RGBColor(150, 150, 150)),
                (false, true) => (RGBColor(253, 224, 190), RGBColor(240, 140, 40)),
                (false, false) => (RGBColor(205, 225, 250), RGBColor(60, 120, 200)),
            };
            let lo = end.lb as f64;
            chart.draw_series([
                Rectangle::new([(s, y + 0.44), (e, y + 0.56)], light.filled()),
                Rectangle::new([(lo, y + 0.22), (e.max(lo), y + 0.78)], light.mix(0.9).filled()),
                Rectangle::new([(lo, y + 0.22), (e.max(lo), y + 0.78)], dark.stroke_width(2)),
            ])?;
            let t = &tl.tokens[k];
            let name =
                if nature(g) && !tl.external { format!("{} (u)", t.id) } else { t.id.clone() };
            let (bx, by) = chart.backend_coord(&(lo, y + 0.78));
            root.draw(&Text::new(name, (bx + 2, by - 15), ("sans-serif", 10)))?;
        }
    }
    if opts.relations {
        for r in &plan.relations {
            let Some(to) = r.target else { continue };
            let at = |g: usize| {
                let (_, e, end) = bounds[g];
                let tl = plan.tokens().nth(g).map_or(0, |(i, _)| i);
                ((end.lb as f64 + e) / 2.0, row_y(tl) + 0.5)
            };
            let (a, b) = (at(r.reference), at(to));
            let (pa, pb) = (chart.backend_coord(&a), chart.backend_coord(&b));
            root.draw(&PathElement::new(vec![pa, pb], BLACK.mix(0.6).stroke_width(1)))?;
            root.draw(&Circle::new(pb, 3, BLACK.mix(0.6).filled()))?;
        }
    }
    let alpha = (1.0 / (opts.runs.len().max(1) as f64).sqrt()).max(0.15);
    for run in &opts.runs {
        for &(g, t) in run {
            let tl = plan.tokens().nth(g).map_or(0, |(i, _)| i);
            let y = row_y(tl);
            chart.draw_series([PathElement::new(
                vec![(t, y + 0.12), (t, y + 0.88)],
                BLACK.mix(alpha).stroke_width(2),
            )])?;
        }
    }
    let legend = "bar: earliest to latest end; thin line: from the earliest start; blue: the \
                  controller's; orange (u): nature's; grey: observed; black ticks: ends in the runs";
    let (_, bottom) = chart.backend_coord(&(0.0, 0.0));
    root.draw(&Text::new(legend, (12, bottom + 38), ("sans-serif", 11)))?;
    Ok(())
}

/// Codes of the pictures.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E1010",
        title: "a picture could not be drawn",
        explanation: "Drawing the Gantt chart (or another SVG picture) failed inside the drawing \
library, before anything was written. The message says why; the picture is not written.",
    },
    CodeInfo {
        code: "E1011",
        title: "Graphviz is needed for --emit svg",
        explanation: "`tgac build --emit svg` draws the automata by running Graphviz's `dot -Tsvg` \
on the DOT text that `--emit dot` writes. `dot` is not installed here (or it failed, with the \
message shown). Install Graphviz, or write `--emit dot` and draw the file elsewhere; the other \
formats asked for are written anyway.",
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    fn empty(horizon: i64) -> Plan {
        Plan {
            name: "p".into(),
            domain: String::new(),
            horizon,
            timelines: vec![],
            relations: vec![],
            resources: Vec::new(),
            resource_relations: Vec::new(),
            origin: crate::source::Origin::generated("test"),
        }
    }

    #[test]
    fn the_time_axis_stops_after_the_last_bounded_end() {
        let plan = empty(1000);
        let bounds =
            [(0.0, 20.0, Interval::new(10, Some(20))), (20.0, 1000.0, Interval::new(30, None))];
        assert_eq!(x_extent(&plan, &bounds, &GanttOptions::default()), 33.0);
        let runs = GanttOptions { runs: vec![vec![(1, 50.0)]], ..GanttOptions::default() };
        assert_eq!(x_extent(&plan, &bounds, &runs), 55.0);
        assert_eq!(x_extent(&plan, &[], &GanttOptions::default()), 1000.0);
    }

    #[test]
    fn an_empty_plan_draws() {
        let plan = Plan {
            name: "p".into(),
            domain: String::new(),
            horizon: 10,
            timelines: vec![],
            relations: vec![],
            resources: Vec::new(),
            resource_relations: Vec::new(),
            origin: crate::source::Origin::generated("test"),
        };
        let svg = gantt(&plan, &GanttOptions::default()).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("plan p"), "{svg}");
    }
}
