//! Plane geometry for the pictures, in pixels (y grows downwards): rectangles and
//! their overlaps, the width of a text in the fixed-width model the pictures draw
//! their texts with, the ticks of a time axis, and arrows that end on a box's edge
//! with a head.

/// An axis-aligned rectangle: top-left corner, width and height.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    pub fn new(x: f64, y: f64, w: f64, h: f64) -> Rect {
        Rect { x, y, w, h }
    }

    pub fn right(&self) -> f64 {
        self.x + self.w
    }

    pub fn bottom(&self) -> f64 {
        self.y + self.h
    }

    pub fn center(&self) -> (f64, f64) {
        (self.x + self.w / 2.0, self.y + self.h / 2.0)
    }

    /// Whether the interiors meet (touching edges do not overlap).
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x < o.right() && o.x < self.right() && self.y < o.bottom() && o.y < self.bottom()
    }

    /// Whether `o` lies inside (edges included).
    pub fn contains(&self, o: &Rect) -> bool {
        o.x >= self.x - 1e-9
            && o.y >= self.y - 1e-9
            && o.right() <= self.right() + 1e-9
            && o.bottom() <= self.bottom() + 1e-9
    }
}

/// The texts are drawn in a monospace font, whose glyphs all advance by 0.6 em
/// (DejaVu Sans Mono, Liberation Mono, Courier, Menlo): a text's width is known
/// without the font.
pub const ADVANCE: f64 = 0.6;
/// The height of a line of text, in em.
pub const LINE: f64 = 1.2;

/// The width of `text` at font size `size` (pixels).
pub fn text_width(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * ADVANCE * size
}

/// The box of `text` at font size `size` with its top-left corner at `(x, y)`.
pub fn text_box(text: &str, size: f64, x: f64, y: f64) -> Rect {
    Rect::new(x, y, text_width(text, size), size * LINE)
}

/// Round tick values from 0 to `max`, about `want` of them (steps of 1, 2 or 5
/// times a power of ten).
pub fn ticks(max: f64, want: usize) -> Vec<f64> {
    if max <= 0.0 || want == 0 {
        return vec![0.0];
    }
    let raw = max / want as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(mag);
    let step = step.max(1.0);
    (0..).map(|i| i as f64 * step).take_while(|t| *t <= max + 1e-9).collect()
}

/// A tick value as text: no decimals for whole numbers.
pub fn tick_text(t: f64) -> String {
    if t.fract() == 0.0 { format!("{t:.0}") } else { format!("{t}") }
}

/// The point where the segment from the centre of `r` towards `p` (outside `r`)
/// leaves `r`; `p` itself when it is inside.
pub fn exit_point(r: &Rect, p: (f64, f64)) -> (f64, f64) {
    leave(r, r.center(), p)
}

/// The point where the segment from `a` (inside `r`) towards `p` leaves `r`; `p`
/// itself when it is inside.
pub fn leave(r: &Rect, a: (f64, f64), p: (f64, f64)) -> (f64, f64) {
    let (dx, dy) = (p.0 - a.0, p.1 - a.1);
    let along = |d: f64, lo: f64, hi: f64, from: f64| {
        if d > 1e-9 {
            (hi - from) / d
        } else if d < -1e-9 {
            (lo - from) / d
        } else {
            f64::INFINITY
        }
    };
    let s = along(dx, r.x, r.right(), a.0).min(along(dy, r.y, r.bottom(), a.1)).max(0.0);
    if s >= 1.0 { p } else { (a.0 + dx * s, a.1 + dy * s) }
}

/// The head of an arrow whose tip is `tip`, coming from `from`: the tip and the two
/// back corners of a triangle `len` long and `len` wide.
pub fn arrow_head(from: (f64, f64), tip: (f64, f64), len: f64) -> [(f64, f64); 3] {
    let (dx, dy) = (tip.0 - from.0, tip.1 - from.1);
    let d = (dx * dx + dy * dy).sqrt().max(1e-9);
    let (ux, uy) = (dx / d, dy / d);
    let (bx, by) = (tip.0 - ux * len, tip.1 - uy * len);
    let (px, py) = (-uy * len / 2.0, ux * len / 2.0);
    [tip, (bx + px, by + py), (bx - px, by - py)]
}

/// Whether the segment from `a` to `b` passes through the interior of `r`
/// (Liang-Barsky clipping).
pub fn segment_meets(r: &Rect, a: (f64, f64), b: (f64, f64)) -> bool {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0f64, 1f64);
    let sides = [(-dx, a.0 - r.x), (dx, r.right() - a.0), (-dy, a.1 - r.y), (dy, r.bottom() - a.1)];
    for (p, q) in sides {
        if p.abs() < 1e-12 {
            if q <= 0.0 {
                return false;
            }
            continue;
        }
        let t = q / p;
        if p < 0.0 {
            t0 = t0.max(t);
        } else {
            t1 = t1.min(t);
        }
        if t0 >= t1 {
            return false;
        }
    }
    true
}

/// `text` cut to at most `width` pixels at `size`, ending in `…` when cut; `None`
/// when not even one character and the ellipsis fit.
pub fn fit(text: &str, size: f64, width: f64) -> Option<String> {
    if text_width(text, size) <= width {
        return Some(text.to_string());
    }
    let n = (width / (ADVANCE * size)).floor() as usize;
    if n < 2 {
        return None;
    }
    Some(text.chars().take(n - 1).collect::<String>() + "…")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangles_overlap_only_in_their_interiors() {
        let a = Rect::new(0.0, 0.0, 10.0, 10.0);
        let cases = [
            (Rect::new(5.0, 5.0, 10.0, 10.0), true),
            (Rect::new(10.0, 0.0, 5.0, 5.0), false),
            (Rect::new(0.0, 10.0, 5.0, 5.0), false),
            (Rect::new(2.0, 2.0, 1.0, 1.0), true),
            (Rect::new(-5.0, 3.0, 4.0, 1.0), false),
        ];
        for (b, want) in cases {
            assert_eq!(a.overlaps(&b), want, "{b:?}");
            assert_eq!(b.overlaps(&a), want, "{b:?}");
        }
    }

    #[test]
    fn ticks_are_round_and_cover_the_axis() {
        let cases: [(f64, usize, &[f64]); 3] = [
            (10.0, 5, &[0.0, 2.0, 4.0, 6.0, 8.0, 10.0]),
            (230.0, 5, &[0.0, 50.0, 100.0, 150.0, 200.0]),
            (3.3, 8, &[0.0, 1.0, 2.0, 3.0]),
        ];
        for (max, want, ticks_) in cases {
            assert_eq!(ticks(max, want), ticks_, "{max}");
        }
    }

    #[test]
    fn arrows_end_on_the_edge_with_a_head() {
        let r = Rect::new(10.0, 10.0, 20.0, 10.0);
        assert_eq!(exit_point(&r, (100.0, 15.0)), (30.0, 15.0));
        assert_eq!(exit_point(&r, (20.0, 0.0)), (20.0, 10.0));
        let [tip, a, b] = arrow_head((0.0, 0.0), (10.0, 0.0), 4.0);
        assert_eq!((tip, a, b), ((10.0, 0.0), (6.0, 2.0), (6.0, -2.0)));
    }

    #[test]
    fn segments_meet_rectangles_they_cross() {
        let r = Rect::new(0.0, 0.0, 10.0, 10.0);
        let cases = [
            ((-5.0, 5.0), (15.0, 5.0), true),
            ((-5.0, -5.0), (15.0, 15.0), true),
            ((-5.0, 12.0), (15.0, 12.0), false),
            ((11.0, -5.0), (11.0, 15.0), false),
            ((-5.0, 0.0), (15.0, 0.0), false),
            ((2.0, 2.0), (3.0, 3.0), true),
        ];
        for (a, b, want) in cases {
            assert_eq!(segment_meets(&r, a, b), want, "{a:?} {b:?}");
        }
    }

    #[test]
    fn texts_are_measured_and_cut() {
        assert_eq!(text_width("abcd", 10.0), 24.0);
        assert_eq!(fit("abcdef", 10.0, 100.0).as_deref(), Some("abcdef"));
        assert_eq!(fit("abcdef", 10.0, 24.0).as_deref(), Some("abc…"));
        assert_eq!(fit("abcdef", 10.0, 6.0), None);
    }
}
