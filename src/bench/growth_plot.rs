//! The growth of the generated missions' stages (SVG, drawn with plotters): on the left
//! each stage's time against the number of pictures, on the right the sizes (the plan's
//! tokens, the planner's partial plans, the zone solver's symbolic states) and the peak
//! memory in MiB, both on log-log scales; times are the stages' CPU times. A stage that
//! did not finish has no mark.

use super::growth::Row;
use super::run::Status;
use crate::diagnostic::Diagnostic;
use plotters::prelude::*;

type Series = (&'static str, RGBColor, Vec<(f64, f64)>);
type Failure = Box<dyn std::error::Error>;

/// The SVG document of the rows.
pub fn growth_svg(rows: &[Row]) -> Result<String, Diagnostic> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1100, 460)).into_drawing_area();
        let fail = |e: Failure| {
            Diagnostic::error("E1104", format!("the growth plot could not be drawn: {e}"))
        };
        root.fill(&WHITE).map_err(|e| fail(e.into()))?;
        let (left, right) = root.split_horizontally(550);
        let (times, sizes) = series(rows);
        panel(&left, "time per stage", "seconds (log)", &times).map_err(fail)?;
        panel(&right, "sizes and memory", "count, MiB (log)", &sizes).map_err(fail)?;
        root.present().map_err(|e| fail(e.into()))?;
    }
    Ok(svg)
}

fn series(rows: &[Row]) -> (Vec<Series>, Vec<Series>) {
    let done = |ok: bool, v: f64| (ok && v > 0.0).then_some(v);
    let col = |f: &dyn Fn(&Row) -> Option<f64>| -> Vec<(f64, f64)> {
        rows.iter().filter_map(|r| Some((r.mission.pictures as f64, f(r)?))).collect()
    };
    let ok = |s: &super::growth::Stage| s.status == Status::Done;
    let times = vec![
        (
            "plan (both searches)",
            RGBColor(60, 120, 200),
            col(&|r| done(ok(&r.plan), r.plan.cpu_seconds)),
        ),
        (
            "of it: slack search",
            RGBColor(120, 170, 230),
            col(&|r| {
                let share = r.planner.slack_seconds / r.planner.seconds.max(1e-9);
                done(ok(&r.plan), r.plan.cpu_seconds * share)
            }),
        ),
        ("STNU check", RGBColor(40, 160, 80), col(&|r| done(ok(&r.stnu), r.stnu.cpu_seconds))),
        ("zones", RGBColor(220, 120, 30), col(&|r| done(ok(&r.zones), r.zones.cpu_seconds))),
    ];
    let sizes = vec![
        ("plan tokens", RGBColor(60, 120, 200), col(&|r| done(ok(&r.plan), r.plan.size as f64))),
        ("partial plans", RGBColor(120, 170, 230), col(&|r| done(ok(&r.plan), r.nodes as f64))),
        ("zone states", RGBColor(220, 120, 30), col(&|r| done(ok(&r.zones), r.zones.size as f64))),
        (
            "peak MiB",
            RGBColor(120, 120, 120),
            col(&|r| done(ok(&r.plan), r.plan.peak_kib as f64 / 1024.0)),
        ),
    ];
    (times, sizes)
}

fn panel(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    caption: &str,
    y: &str,
    series: &[Series],
) -> Result<(), Failure> {
    let all = || series.iter().flat_map(|s| s.2.iter());
    let (x_hi, y_lo, y_hi) = all()
        .fold((2.0f64, f64::MAX, 1e-3f64), |(x, lo, hi), p| (x.max(p.0), lo.min(p.1), hi.max(p.1)));
    let y_lo = if y_lo == f64::MAX { 1e-4 } else { (y_lo / 2.0).max(1e-4) };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((1f64..x_hi * 1.5).log_scale(), (y_lo..y_hi * 2.0).log_scale())?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .x_labels(6)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .x_desc("pictures (log)")
        .y_desc(y)
        .draw()?;
    for (name, color, points) in series {
        chart.draw_series(LineSeries::new(points.clone(), color.mix(0.6)))?;
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))?
            .label(*name)
            .legend(move |(x, y)| Circle::new((x, y), 3, color.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    Ok(())
}
