//! The one diagnostic type of tgac and its renderers: a leaf that knows no stage.
//!
//! A [`Diagnostic`] is plain data (stable code, severity, message, labelled spans,
//! help, notes). Stages return them; only `cli` renders them, either for a terminal
//! through miette ([`render_terminal`]) or as JSON ([`render_json`]).
//!
//! Codes are never renumbered. Each stage owns a range and lists its codes with an
//! explanation in its own `CODES` table of [`CodeInfo`]s, beside the code that raises
//! them; `cli::codes::registry` joins the tables at the top of the pipeline, so
//! `tgac explain CODE` and the tests see every code.
//!
//! | range | stage |
//! |---|---|
//! | E00xx | cli, files, usage |
//! | E01xx / W01xx | syntax |
//! | E02xx / W02xx | sema (domains, problems) |
//! | E03xx / W03xx | plans (both syntaxes, checks against the domain) |
//! | E04xx | ir (temporal network consistency) |
//! | E05xx | lowering to timed game automata, network files |
//! | E06xx | solver (limits, internal checks) |
//! | E08xx / W08xx | uppaal (UPPAAL-TIGA XML and XTA models) |

use crate::source::{SourceMap, Span};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;

#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
    Note,
}

/// A span with a message. The primary label says where the problem is.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Label {
    pub span: Span,
    pub message: String,
    pub primary: bool,
}

/// An entry of the code registry: the code, a one-line title and a longer
/// explanation printed by `tgac explain`.
#[derive(Clone, Copy, Debug)]
pub struct CodeInfo {
    pub code: &'static str,
    pub title: &'static str,
    pub explanation: &'static str,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Diagnostic {
    pub code: String,
    pub severity: Severity,
    pub message: String,
    pub labels: Vec<Label>,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub help: Option<String>,
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub notes: Vec<String>,
    /// Machine-applicable fixes (an editor replaces `span` by `replacement`).
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub suggestions: Vec<Suggestion>,
}

/// A fix that a tool can apply: replace the text of `span` by `replacement`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Suggestion {
    pub span: Span,
    pub replacement: String,
    /// What the fix does, as the help shows it (`did you mean `MovingTo`?`).
    pub message: String,
}

/// The candidate closest to `name`, when one is close enough to be a likely typo:
/// a Damerau-Levenshtein distance (ignoring case) of at most a third of the name's
/// length (so names of one or two letters only match in another case). Ties go to
/// the first candidate; `name` itself is never suggested.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let lower = name.to_lowercase();
    let limit = name.chars().count() / 3;
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        if c == name {
            continue;
        }
        let d = strsim::damerau_levenshtein(&lower, &c.to_lowercase());
        if d <= limit && best.is_none_or(|(b, _)| d < b) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

impl Diagnostic {
    pub fn error(code: &str, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(code, Severity::Error, message)
    }

    pub fn warning(code: &str, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(code, Severity::Warning, message)
    }

    fn new(code: &str, severity: Severity, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            code: code.to_string(),
            severity,
            message: message.into(),
            labels: Vec::new(),
            help: None,
            notes: Vec::new(),
            suggestions: Vec::new(),
        }
    }

    /// "did you mean `X`?" for the name at `span`, when a candidate is close to it
    /// (see [`closest`]): in the help (after any help already given) and as a
    /// machine-applicable [`Suggestion`]. Unchanged when nothing is close.
    pub fn did_you_mean<'a>(
        mut self,
        span: Span,
        name: &str,
        candidates: impl IntoIterator<Item = &'a str>,
    ) -> Diagnostic {
        let Some(best) = closest(name, candidates) else { return self };
        let message = format!("did you mean `{best}`?");
        self.help = Some(match self.help.take() {
            Some(h) => format!("{h}; {message}"),
            None => message.clone(),
        });
        self.suggestions.push(Suggestion { span, replacement: best.to_string(), message });
        self
    }

    /// Adds the primary label.
    pub fn at(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label { span, message: message.into(), primary: true });
        self
    }

    /// Adds a secondary label.
    pub fn also(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label { span, message: message.into(), primary: false });
        self
    }

    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// The help, unless one was given already (e.g. by [`Diagnostic::did_you_mean`]).
    pub fn help_unless_given(mut self, help: impl Into<String>) -> Diagnostic {
        self.help.get_or_insert_with(|| help.into());
        self
    }

    pub fn note(mut self, note: impl Into<String>) -> Diagnostic {
        self.notes.push(note.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    pub fn primary_span(&self) -> Option<Span> {
        self.labels.iter().find(|l| l.primary).or(self.labels.first()).map(|l| l.span)
    }
}

/// True when any diagnostic is an error.
pub fn has_errors(diags: &[Diagnostic]) -> bool {
    diags.iter().any(Diagnostic::is_error)
}

/// One line of the JSON rendering (`--error-format json`, what `tgac check` and every
/// command print for their diagnostics): the diagnostic, each label with its file's
/// name and 1-based line and column. `tgac schema check` prints its schema.
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JsonLine {
    pub code: String,
    pub severity: Severity,
    pub message: String,
    pub labels: Vec<JsonLabel>,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub help: Option<String>,
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub notes: Vec<String>,
    /// Machine-applicable fixes: replace the bytes of `span` by `replacement`.
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub suggestions: Vec<Suggestion>,
}

/// A label of a [`JsonLine`].
#[derive(Serialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JsonLabel {
    /// Byte range in the file (`file` is its index in the run's files).
    pub span: Span,
    pub message: String,
    pub primary: bool,
    /// The file's name as given.
    #[serde(rename = "file")]
    pub file_name: String,
    pub line: usize,
    pub column: usize,
}

impl JsonLine {
    pub fn of(d: &Diagnostic, sources: &SourceMap) -> JsonLine {
        let labels = d
            .labels
            .iter()
            .map(|l| {
                let file = sources.get(l.span.file);
                let (line, column) = file.line_col(l.span.start as usize);
                JsonLabel {
                    span: l.span,
                    message: l.message.clone(),
                    primary: l.primary,
                    file_name: file.name.clone(),
                    line,
                    column,
                }
            })
            .collect();
        JsonLine {
            code: d.code.clone(),
            severity: d.severity,
            message: d.message.clone(),
            labels,
            help: d.help.clone(),
            notes: d.notes.clone(),
            suggestions: d.suggestions.clone(),
        }
    }
}

/// Renders diagnostics as JSON lines (one [`JsonLine`] per diagnostic, keys in
/// alphabetical order).
pub fn render_json(diags: &[Diagnostic], sources: &SourceMap) -> String {
    let mut out = String::new();
    for d in diags {
        let v = serde_json::to_value(JsonLine::of(d, sources)).expect("diagnostics serialise");
        out.push_str(&v.to_string());
        out.push('\n');
    }
    out
}

/// Renders diagnostics for a terminal through miette (no colours when `plain`).
/// A diagnostic that miette cannot show (a label on a line longer than
/// [`MAX_GRAPHICAL_LINE`] bytes, where it would print the whole line and, beyond
/// 65,535 columns, panic) or that it fails to render is printed by [`render_plain`].
pub fn render_terminal(diags: &[Diagnostic], sources: &SourceMap, plain: bool) -> String {
    use miette::{GraphicalReportHandler, GraphicalTheme};
    let theme = if plain { GraphicalTheme::unicode_nocolor() } else { GraphicalTheme::unicode() };
    let handler = GraphicalReportHandler::new_themed(theme).with_width(100);
    let indexes: Vec<OnceCell<LineIndex>> = sources.files().map(|_| OnceCell::new()).collect();
    let mut out = String::new();
    for d in diags {
        if !fits_graphical(d, sources) {
            out.push_str(&render_plain(std::slice::from_ref(d), sources));
            continue;
        }
        let mut one = String::new();
        match handler.render_report(&mut one, &MietteView::new(d, sources, &indexes)) {
            Ok(()) => out.push_str(&one),
            Err(_) => out.push_str(&render_plain(std::slice::from_ref(d), sources)),
        }
    }
    out
}

/// The longest source line (in bytes) that [`render_terminal`] shows with miette.
pub const MAX_GRAPHICAL_LINE: usize = 4096;

/// True when every label lies on lines short enough to be shown with miette.
fn fits_graphical(d: &Diagnostic, sources: &SourceMap) -> bool {
    d.labels.iter().all(|l| {
        let file = sources.get(l.span.file);
        file.line_len(l.span.start as usize) <= MAX_GRAPHICAL_LINE
            && file.line_len(l.span.end as usize) <= MAX_GRAPHICAL_LINE
    })
}

/// Renders diagnostics in a plain form that cannot fail: `error[CODE]: message`,
/// then `  --> file:line:col: label` for each label, help and notes.
pub fn render_plain(diags: &[Diagnostic], sources: &SourceMap) -> String {
    let mut out = String::new();
    for d in diags {
        let severity = match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Note => "note",
        };
        out.push_str(&format!("{severity}[{}]: {}\n", d.code, d.message));
        for l in &d.labels {
            let tail =
                if l.message.is_empty() { String::new() } else { format!(": {}", l.message) };
            out.push_str(&format!("  --> {}{tail}\n", sources.locate(l.span)));
        }
        if let Some(h) = &d.help {
            out.push_str(&format!("  help: {h}\n"));
        }
        for n in &d.notes {
            out.push_str(&format!("  note: {n}\n"));
        }
    }
    out
}

/// A diagnostic seen through miette: labels are limited to the file of the primary
/// label (miette shows one source per report); others become notes.
struct MietteView<'a> {
    diag: &'a Diagnostic,
    source: Option<IndexedSource<'a>>,
    labels: Vec<miette::LabeledSpan>,
    footer: Option<String>,
}

impl<'a> MietteView<'a> {
    fn new(
        diag: &'a Diagnostic,
        sources: &'a SourceMap,
        indexes: &'a [OnceCell<LineIndex>],
    ) -> MietteView<'a> {
        let Some(primary) = diag.primary_span() else {
            return MietteView {
                diag,
                source: None,
                labels: Vec::new(),
                footer: footer(diag, &[]),
            };
        };
        let file = sources.get(primary.file);
        let mut labels = Vec::new();
        let mut elsewhere = Vec::new();
        for l in &diag.labels {
            if l.span.file == primary.file {
                let text = (!l.message.is_empty()).then(|| l.message.clone());
                let span = (l.span.start as usize, l.span.len());
                labels.push(if l.primary {
                    miette::LabeledSpan::new_primary_with_span(text, span)
                } else {
                    miette::LabeledSpan::new_with_span(text, span)
                });
            } else {
                elsewhere.push(format!("{}: {}", sources.locate(l.span), l.message));
            }
        }
        let index = indexes[primary.file.0 as usize].get_or_init(|| LineIndex::new(&file.text));
        let source = IndexedSource { name: &file.name, text: &file.text, index };
        MietteView { diag, source: Some(source), labels, footer: footer(diag, &elsewhere) }
    }
}

/// The starts of the lines of a text as miette counts them (a line ends at `\n`,
/// `\r\n` or a lone `\r`), found once per source and rendering.
struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    fn new(text: &str) -> LineIndex {
        let bytes = text.as_bytes();
        let mut starts = vec![0];
        for (i, &b) in bytes.iter().enumerate() {
            let ends_line = b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n'));
            if ends_line {
                starts.push(i + 1);
            }
        }
        LineIndex { starts }
    }

    /// The start of the line `back` lines before the one holding `offset` (0 when
    /// there are fewer), and the number of lines before it.
    fn start_before(&self, offset: usize, back: usize) -> (usize, usize) {
        let line = self.starts.partition_point(|&s| s <= offset).saturating_sub(1);
        let first = line.saturating_sub(back);
        (self.starts[first], first)
    }
}

/// A source file for miette with a [`LineIndex`]: miette's own `SourceCode` for
/// text walks the text from its first byte for every label (O(file) a label, most
/// of the time of a fuzzer's input); this one starts a few lines before the label,
/// so a label costs O(label and its context lines). The contents it returns are
/// those of miette's reading of the whole text (same bytes, span, line, column and
/// line count), so the rendering is the same byte for byte.
struct IndexedSource<'a> {
    name: &'a str,
    text: &'a str,
    index: &'a LineIndex,
}

impl miette::SourceCode for IndexedSource<'_> {
    fn read_span<'b>(
        &'b self,
        span: &miette::SourceSpan,
        before: usize,
        after: usize,
    ) -> Result<Box<dyn miette::SpanContents<'b> + 'b>, miette::MietteError> {
        // One line more than the context: miette's reading of the rest of the text
        // from a line start that far back finds the same context lines.
        let (start, lines) = self.index.start_before(span.offset(), before + 1);
        let rest = &self.text.as_bytes()[start.min(self.text.len())..];
        let shifted = miette::SourceSpan::new((span.offset() - start).into(), span.len());
        let inner = miette::SourceCode::read_span(rest, &shifted, before, after)?;
        let found =
            miette::SourceSpan::new((inner.span().offset() + start).into(), inner.span().len());
        Ok(Box::new(miette::MietteSpanContents::new_named(
            self.name.to_string(),
            inner.data(),
            found,
            inner.line() + lines,
            inner.column(),
            inner.line_count() + lines,
        )))
    }
}

fn footer(diag: &Diagnostic, elsewhere: &[String]) -> Option<String> {
    let lines: Vec<String> =
        elsewhere.iter().cloned().chain(diag.notes.iter().map(|n| format!("note: {n}"))).collect();
    (!lines.is_empty()).then(|| lines.join("\n"))
}

impl std::fmt::Debug for MietteView<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.diag.fmt(f)
    }
}

impl std::fmt::Display for MietteView<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.diag.message)?;
        if let Some(footer) = &self.footer {
            write!(f, "\n{footer}")?;
        }
        Ok(())
    }
}

impl std::error::Error for MietteView<'_> {}

impl miette::Diagnostic for MietteView<'_> {
    fn code<'b>(&'b self) -> Option<Box<dyn std::fmt::Display + 'b>> {
        Some(Box::new(&self.diag.code))
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.diag.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning => miette::Severity::Warning,
            Severity::Note => miette::Severity::Advice,
        })
    }

    fn help<'b>(&'b self) -> Option<Box<dyn std::fmt::Display + 'b>> {
        self.diag.help.as_ref().map(|h| Box::new(h) as Box<dyn std::fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.source.as_ref().map(|s| s as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        if self.labels.is_empty() { None } else { Some(Box::new(self.labels.iter().cloned())) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_names_are_suggested_and_far_ones_not() {
        let names = ["MovingTo", "PointingAt", "At", "GoingTo"];
        let cases = [
            ("MoovingTo", Some("MovingTo")),
            ("movingto", Some("MovingTo")),
            ("PointngAt", Some("PointingAt")),
            ("Ax", None),
            ("at", Some("At")),
            ("Sleeping", None),
            ("MovingTo", Some("GoingTo")), // never itself
            ("GoingTo2", Some("GoingTo")),
        ];
        for (name, want) in cases {
            assert_eq!(closest(name, names), want, "{name}");
        }
        let span = Span::new(crate::source::FileId(0), 3, 5);
        let d = Diagnostic::error("E0205", "x").help("h").did_you_mean(span, "at", names);
        assert_eq!(d.help.as_deref(), Some("h; did you mean `At`?"));
        assert_eq!(d.suggestions[0].replacement, "At");
        let json = serde_json::to_string(&Diagnostic::error("E0205", "x")).unwrap();
        assert!(!json.contains("suggestions"), "{json}");
    }

    /// The indexed source reads every span as miette's own reading of the whole
    /// text does: same bytes, span, line, column, line count and name (or the same
    /// error), for every span of texts with `\n`, `\r\n`, lone `\r`, empty lines
    /// and multi-byte characters, with 0 to 3 context lines (spans within the text,
    /// as ours are: miette panics on a span past the end).
    #[test]
    fn indexed_source_reads_as_miette_does() {
        use miette::{NamedSource, SourceCode, SourceSpan};
        let texts = [
            "",
            "one line",
            "a\nb\n\nccc\ndd\n",
            "x\r\ny\r\n\r\nzz\r\n",
            "p\rq\r\rr\n\ns\r",
            "é\nàb\n\n\nlast",
            "\n\n\n\n\n\n\n",
        ];
        for text in texts {
            let index = LineIndex::new(text);
            let ours = IndexedSource { name: "t", text, index: &index };
            let theirs = NamedSource::new("t", text.to_string());
            for offset in 0..=text.len() {
                for len in 0..=(text.len() - offset) {
                    for ctx in 0..4 {
                        let span = SourceSpan::from((offset, len));
                        let a = ours.read_span(&span, ctx, ctx);
                        let b = theirs.read_span(&span, ctx, ctx);
                        let view = |r: Result<Box<dyn miette::SpanContents<'_> + '_>, _>| {
                            r.map(|c| {
                                let name = c.name().map(str::to_string);
                                (
                                    c.data().to_vec(),
                                    *c.span(),
                                    c.line(),
                                    c.column(),
                                    c.line_count(),
                                    name,
                                )
                            })
                            .map_err(|e: miette::MietteError| e.to_string())
                        };
                        assert_eq!(view(a), view(b), "{text:?} at {offset}+{len}, context {ctx}");
                    }
                }
            }
        }
    }

    #[test]
    fn renders_both_ways() {
        let mut sm = SourceMap::new();
        let f = sm.add("x.ddl", "DOMAIN d {\n  oops\n}\n");
        let d =
            Diagnostic::error("E0001", "bad thing").at(Span::new(f, 13, 17), "here").help("fix it");
        let t = render_terminal(std::slice::from_ref(&d), &sm, true);
        assert!(t.contains("E0001") && t.contains("bad thing") && t.contains("here"), "{t}");
        let j = render_json(&[d], &sm);
        assert!(j.contains("\"line\":2") && j.contains("\"column\":3"), "{j}");
    }
}
