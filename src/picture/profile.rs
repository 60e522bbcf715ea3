//! A resource's worst-case profile under the timelines of a Gantt chart
//! (`plan::profiles`): a band per resource timeline with the step function of its
//! highest usage or level (and, for a consumable resource, its lowest level) over
//! nature's durations, and its limits (the capacity, or `min` and `max`) as dashed lines.
//! Each step is labelled with its level where the step is wide enough for the number.

use super::geometry::{self, Rect, text_box};
use crate::ir::ResourceKind;
use crate::plan::{Profile, Step};

const BAND_H: f64 = 56.0;
const PAD: f64 = 6.0;
/// As the rows' names.
const FONT: f64 = 12.0;
const NOTE_FONT: f64 = 9.0;

/// One resource's band, in pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileBand {
    pub rect: Rect,
    /// The highest usage or level, a step line left to right.
    pub high: Vec<(f64, f64)>,
    /// The lowest level of a consumable resource.
    pub low: Vec<(f64, f64)>,
    /// The y of each limit line.
    pub limits: Vec<f64>,
}

/// A text of a band: its name (as a row's) or a limit's (as the axis').
pub struct Text {
    pub text: String,
    pub rect: Rect,
    pub size: f64,
    pub name: bool,
}

/// Maps plan time to the plot's x; `left` is the picture's margin.
pub struct Axis {
    pub left: f64,
    pub x0: f64,
    pub w: f64,
    pub extent: f64,
}

impl Axis {
    fn x(&self, t: f64) -> f64 {
        self.x0 + t.clamp(0.0, self.extent) / self.extent * self.w
    }
}

fn limits(kind: Option<ResourceKind>) -> Vec<(i64, String)> {
    match kind {
        Some(ResourceKind::Renewable { capacity }) => {
            vec![(capacity, format!("capacity {capacity}"))]
        }
        Some(ResourceKind::Consumable { min, max, .. }) => {
            vec![(max, format!("max {max}")), (min, format!("min {min}"))]
        }
        None => Vec::new(),
    }
}

/// The band of `p` from `y`, with its texts (a limit's only where `room` has room).
pub fn band(
    p: &Profile,
    axis: &Axis,
    y: f64,
    room: &dyn Fn(&Rect) -> bool,
) -> (ProfileBand, Vec<Text>) {
    let lims = limits(p.kind);
    let values = p.high.iter().chain(&p.low).map(|s| s.value).chain(lims.iter().map(|x| x.0));
    let (lo, hi) = values.fold((0, 1), |(a, b), v| (a.min(v), b.max(v)));
    let rect = Rect::new(axis.left, y, axis.x0 + axis.w - axis.left, BAND_H + 2.0 * PAD);
    let vy = |v: i64| rect.bottom() - PAD - (v - lo) as f64 / (hi - lo) as f64 * BAND_H;
    let name = p.name.clone();
    let r = text_box(&name, FONT, axis.left, rect.center().1 - FONT * geometry::LINE / 2.0);
    let mut texts = vec![Text { text: name, rect: r, size: FONT, name: true }];
    let line = |steps: &[Step]| {
        let mut pts = Vec::new();
        for s in steps {
            let (a, b) = (axis.x(s.from as f64), axis.x(s.to as f64));
            pts.push((a, vy(s.value)));
            pts.push((b, vy(s.value)));
        }
        pts
    };
    let mut limits = Vec::new();
    for (v, text) in lims {
        let ly = vy(v);
        limits.push(ly);
        let r = text_box(&text, NOTE_FONT, axis.x0 + axis.w + 4.0, ly - NOTE_FONT * 0.6);
        if room(&r) && !texts.iter().any(|t| t.rect.overlaps(&r)) {
            texts.push(Text { text, rect: r, size: NOTE_FONT, name: false });
        }
    }
    for (steps, above) in [(&p.high, true), (&p.low, false)] {
        for t in level_texts(steps, axis, &vy, above, &rect) {
            if room(&t.rect) && !texts.iter().any(|u| u.rect.overlaps(&t.rect)) {
                texts.push(t);
            }
        }
    }
    (ProfileBand { rect, high: line(&p.high), low: line(&p.low), limits }, texts)
}

/// The level of each step that changes it, centred over (for the lowest level, under) its
/// segment where the segment is wider than the number, on the other side where the band
/// has no room.
fn level_texts(
    steps: &[Step],
    axis: &Axis,
    vy: &dyn Fn(i64) -> f64,
    above: bool,
    band: &Rect,
) -> Vec<Text> {
    let mut out = Vec::new();
    let mut before = None;
    for s in steps {
        if before == Some(s.value) {
            continue;
        }
        before = Some(s.value);
        let (a, b) = (axis.x(s.from as f64), axis.x(s.to as f64));
        let text = s.value.to_string();
        let probe = text_box(&text, NOTE_FONT, 0.0, 0.0);
        if probe.w + 4.0 > b - a {
            continue;
        }
        let h = NOTE_FONT * geometry::LINE;
        let (over, under) = (vy(s.value) - h - 1.0, vy(s.value) + 1.0);
        let fits_over = over >= band.y;
        let fits_under = under + h <= band.bottom();
        let y = if (above && fits_over) || !fits_under { over } else { under };
        let rect = text_box(&text, NOTE_FONT, (a + b - probe.w) / 2.0, y);
        out.push(Text { text, rect, size: NOTE_FONT, name: false });
    }
    out
}
