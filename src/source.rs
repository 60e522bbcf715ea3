//! Source files, byte spans, line index and the origins of derived things.
//!
//! Every stage refers back to the user's text through a [`Span`] (file and byte
//! range). Derived things (IR nodes, automata, edges) carry an [`Origin`], so a
//! strategy rule or a counter-play can be shown on the DDL or plan it came from.

use serde::{Deserialize, Serialize};

/// Index of a file in a [`SourceMap`].
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, Default,
)]
pub struct FileId(pub u32);

/// A byte range `start..end` in one file. Always on UTF-8 character boundaries.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span { file, start: start as u32, end: end as u32 }
    }

    /// The smallest span covering both (same file assumed).
    pub fn to(self, other: Span) -> Span {
        Span { file: self.file, start: self.start.min(other.start), end: self.end.max(other.end) }
    }

    pub fn range(self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }
}

/// The text of a file's bytes: UTF-8 where they are UTF-8, and every other byte read
/// as Latin-1 (the byte's value as the code point: `0xE8` is `è`), as PLATINUm reads
/// its files. The second value is the offset in the text of the character the first
/// non-UTF-8 byte became, `None` when the file is UTF-8 throughout.
pub fn decode(bytes: &[u8]) -> (String, Option<usize>) {
    let mut text = String::with_capacity(bytes.len());
    let mut first_bad = None;
    for chunk in bytes.utf8_chunks() {
        text.push_str(chunk.valid());
        for &b in chunk.invalid() {
            first_bad.get_or_insert(text.len());
            text.push(char::from(b));
        }
    }
    (text, first_bad)
}

/// One loaded file: its name as given by the user, its text and a line index.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
    line_starts: Vec<usize>,
}

impl SourceFile {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> SourceFile {
        let text = text.into();
        let line_starts =
            std::iter::once(0).chain(text.match_indices('\n').map(|(i, _)| i + 1)).collect();
        SourceFile { name: name.into(), text, line_starts }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let line = match self.line_starts.binary_search(&offset) {
            Ok(l) => l,
            Err(l) => l - 1,
        };
        let start = self.line_starts[line];
        let col = self.text[start..offset.min(self.text.len())].chars().count();
        (line + 1, col + 1)
    }

    /// The byte length of the line holding `offset` (without its newline).
    pub fn line_len(&self, offset: usize) -> usize {
        let line = self.line_starts.partition_point(|&s| s <= offset).saturating_sub(1);
        let start = self.line_starts[line];
        let end = self.line_starts.get(line + 1).map_or(self.text.len(), |&next| next - 1);
        end.saturating_sub(start)
    }

    pub fn slice(&self, span: Span) -> &str {
        &self.text[span.range()]
    }
}

/// All files of one run. Only `cli` fills it from disk; tests fill it from strings.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) -> FileId {
        self.files.push(SourceFile::new(name, text));
        FileId(self.files.len() as u32 - 1)
    }

    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    pub fn files(&self) -> impl Iterator<Item = (FileId, &SourceFile)> {
        self.files.iter().enumerate().map(|(i, f)| (FileId(i as u32), f))
    }

    /// `name:line:col` of the start of a span, for one-line messages.
    pub fn locate(&self, span: Span) -> String {
        let file = self.get(span.file);
        let (line, col) = file.line_col(span.start as usize);
        format!("{}:{}:{}", file.name, line, col)
    }
}

/// Where a derived thing came from: a span of the user's text (if any) and a short
/// human description ("token t3 of RobotBase.robot_base", "synchronization C2").
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
pub struct Origin {
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub span: Option<Span>,
    pub what: String,
}

impl Origin {
    pub fn new(span: Span, what: impl Into<String>) -> Origin {
        Origin { span: Some(span), what: what.into() }
    }

    /// A thing made by the compiler with no single source place.
    pub fn generated(what: impl Into<String>) -> Origin {
        Origin { span: None, what: what.into() }
    }
}

#[cfg(test)]
mod decode_tests {
    #[test]
    fn latin1_bytes_become_their_code_points() {
        assert_eq!(super::decode("abc é".as_bytes()), ("abc é".to_string(), None));
        let (text, bad) = super::decode(b"// caf\xe9 ok \xe0\nx");
        assert_eq!(text, "// café ok à\nx");
        assert_eq!(bad, Some(6));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_characters() {
        let f = SourceFile::new("a", "ab\nçd\n");
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(3), (2, 1));
        assert_eq!(f.line_col(5), (2, 2));
        assert_eq!(f.line_col(7), (3, 1));
    }
}
