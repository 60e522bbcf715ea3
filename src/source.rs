//! Source files, byte spans, line index and the origins of derived things.
//!
//! Every stage refers back to the user's text through a [`Span`] (file and byte
//! range). Derived things (IR nodes, automata, edges) carry an [`Origin`], so a
//! strategy rule or a counter-play can be shown on the DDL or plan it came from.

use serde::{Deserialize, Serialize};

/// Index of a file in a [`SourceMap`].
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    Serialize,
    Deserialize,
    Default,
    schemars::JsonSchema,
)]
pub struct FileId(pub u32);

/// A byte range `start..end` in one file. Always on UTF-8 character boundaries.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default, schemars::JsonSchema,
)]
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

/// The single-byte encoding a file that is not UTF-8 is read in: Latin-1 (ISO 8859-1,
/// as PLATINUm reads its files) or Mac Roman (the classic Mac OS encoding, whose `0xCA`
/// is a no-break space; some PLATINUm domains were saved in it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    Latin1,
    MacRoman,
}

impl Encoding {
    pub fn name(self) -> &'static str {
        match self {
            Encoding::Latin1 => "Latin-1",
            Encoding::MacRoman => "Mac Roman",
        }
    }

    /// The character of a byte that is not part of valid UTF-8.
    pub fn char(self, b: u8) -> char {
        match self {
            Encoding::Latin1 => char::from(b),
            Encoding::MacRoman if b >= 0x80 => MAC_ROMAN[usize::from(b - 0x80)],
            Encoding::MacRoman => char::from(b),
        }
    }

    /// Tells the encoding of a file's bytes that are not UTF-8 (`bad`: their offsets).
    /// Mac Roman when one of them is in 0x80-0x9F (control characters in Latin-1,
    /// letters in Mac Roman) or is a `0xCA` between tokens (neither neighbour a letter
    /// or digit: Mac Roman's no-break space, where Latin-1's `Ê` would sit inside a
    /// word); Latin-1 otherwise.
    pub fn guess(bytes: &[u8], bad: &[usize]) -> Encoding {
        let letter = |i: Option<usize>| {
            i.and_then(|i| bytes.get(i)).is_some_and(|b| b.is_ascii_alphanumeric() || *b >= 0x80)
        };
        let mac = bad.iter().any(|&i| {
            (0x80..=0x9F).contains(&bytes[i])
                || bytes[i] == 0xCA && !letter(i.checked_sub(1)) && !letter(Some(i + 1))
        });
        if mac { Encoding::MacRoman } else { Encoding::Latin1 }
    }
}

/// Mac Roman's characters for the bytes 0x80-0xFF.
const MAC_ROMAN: [char; 128] = [
    '\u{00C4}', '\u{00C5}', '\u{00C7}', '\u{00C9}', '\u{00D1}', '\u{00D6}', '\u{00DC}', '\u{00E1}',
    '\u{00E0}', '\u{00E2}', '\u{00E4}', '\u{00E3}', '\u{00E5}', '\u{00E7}', '\u{00E9}', '\u{00E8}',
    '\u{00EA}', '\u{00EB}', '\u{00ED}', '\u{00EC}', '\u{00EE}', '\u{00EF}', '\u{00F1}', '\u{00F3}',
    '\u{00F2}', '\u{00F4}', '\u{00F6}', '\u{00F5}', '\u{00FA}', '\u{00F9}', '\u{00FB}', '\u{00FC}',
    '\u{2020}', '\u{00B0}', '\u{00A2}', '\u{00A3}', '\u{00A7}', '\u{2022}', '\u{00B6}', '\u{00DF}',
    '\u{00AE}', '\u{00A9}', '\u{2122}', '\u{00B4}', '\u{00A8}', '\u{2260}', '\u{00C6}', '\u{00D8}',
    '\u{221E}', '\u{00B1}', '\u{2264}', '\u{2265}', '\u{00A5}', '\u{00B5}', '\u{2202}', '\u{2211}',
    '\u{220F}', '\u{03C0}', '\u{222B}', '\u{00AA}', '\u{00BA}', '\u{03A9}', '\u{00E6}', '\u{00F8}',
    '\u{00BF}', '\u{00A1}', '\u{00AC}', '\u{221A}', '\u{0192}', '\u{2248}', '\u{2206}', '\u{00AB}',
    '\u{00BB}', '\u{2026}', '\u{00A0}', '\u{00C0}', '\u{00C3}', '\u{00D5}', '\u{0152}', '\u{0153}',
    '\u{2013}', '\u{2014}', '\u{201C}', '\u{201D}', '\u{2018}', '\u{2019}', '\u{00F7}', '\u{25CA}',
    '\u{00FF}', '\u{0178}', '\u{2044}', '\u{20AC}', '\u{2039}', '\u{203A}', '\u{FB01}', '\u{FB02}',
    '\u{2021}', '\u{00B7}', '\u{201A}', '\u{201E}', '\u{2030}', '\u{00C2}', '\u{00CA}', '\u{00C1}',
    '\u{00CB}', '\u{00C8}', '\u{00CD}', '\u{00CE}', '\u{00CF}', '\u{00CC}', '\u{00D3}', '\u{00D4}',
    '\u{F8FF}', '\u{00D2}', '\u{00DA}', '\u{00DB}', '\u{00D9}', '\u{0131}', '\u{02C6}', '\u{02DC}',
    '\u{00AF}', '\u{02D8}', '\u{02D9}', '\u{02DA}', '\u{00B8}', '\u{02DD}', '\u{02DB}', '\u{02C7}',
];

/// A file's bytes decoded: UTF-8 where they are UTF-8, every other byte in the
/// [`Encoding`] guessed from them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decoded {
    pub text: String,
    /// The offset in the text of the character the first non-UTF-8 byte became,
    /// `None` when the file is UTF-8 throughout.
    pub first_bad: Option<usize>,
    /// How many bytes were not UTF-8.
    pub bad: usize,
    pub encoding: Encoding,
}

/// The text of a file's bytes: UTF-8 where they are UTF-8, and every other byte read
/// in the [`Encoding`] [`Encoding::guess`] tells (Latin-1: the byte's value as the code
/// point, `0xE8` is `è`, as PLATINUm reads its files; Mac Roman: `0xCA` is a no-break
/// space, which the lexers skip as white space).
pub fn decode(bytes: &[u8]) -> Decoded {
    if let Ok(text) = std::str::from_utf8(bytes) {
        // The common case: one validating pass and one copy.
        return Decoded {
            text: text.to_owned(),
            first_bad: None,
            bad: 0,
            encoding: Encoding::Latin1,
        };
    }
    let mut bad = Vec::new();
    let mut at = 0;
    for chunk in bytes.utf8_chunks() {
        at += chunk.valid().len();
        bad.extend(at..at + chunk.invalid().len());
        at += chunk.invalid().len();
    }
    let encoding = Encoding::guess(bytes, &bad);
    let mut text = String::with_capacity(bytes.len() + bad.len());
    let mut first_bad = None;
    for chunk in bytes.utf8_chunks() {
        text.push_str(chunk.valid());
        for &b in chunk.invalid() {
            first_bad.get_or_insert(text.len());
            text.push(encoding.char(b));
        }
    }
    Decoded { text, first_bad, bad: bad.len(), encoding }
}

/// One loaded file: its name as given by the user, its text and a line index.
#[derive(Clone, Debug)]
pub struct SourceFile {
    pub name: String,
    pub text: String,
    /// The offset of each line's start, made when a place is first asked for (most
    /// runs tell none: a large input read without a diagnostic never needs it).
    line_starts: std::sync::OnceLock<Vec<usize>>,
}

impl SourceFile {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> SourceFile {
        SourceFile { name: name.into(), text: text.into(), line_starts: Default::default() }
    }

    fn line_starts(&self) -> &[usize] {
        self.line_starts.get_or_init(|| {
            std::iter::once(0).chain(self.text.match_indices('\n').map(|(i, _)| i + 1)).collect()
        })
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let starts = self.line_starts();
        let line = match starts.binary_search(&offset) {
            Ok(l) => l,
            Err(l) => l - 1,
        };
        let start = starts[line];
        let col = self.text[start..offset.min(self.text.len())].chars().count();
        (line + 1, col + 1)
    }

    /// The byte length of the line holding `offset` (without its newline).
    pub fn line_len(&self, offset: usize) -> usize {
        let starts = self.line_starts();
        let line = starts.partition_point(|&s| s <= offset).saturating_sub(1);
        let start = starts[line];
        let end = starts.get(line + 1).map_or(self.text.len(), |&next| next - 1);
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
    use super::{Encoding, decode};

    /// (bytes, text, offset of the first non-UTF-8 character, encoding guessed)
    const CASES: &[(&[u8], &str, Option<usize>, Encoding)] = &[
        ("abc é".as_bytes(), "abc é", None, Encoding::Latin1),
        (b"// caf\xe9 ok \xe0\nx", "// café ok à\nx", Some(6), Encoding::Latin1),
        // Latin-1's Ê inside a word
        (b"CR\xcaPE", "CRÊPE", Some(2), Encoding::Latin1),
        // Mac Roman's no-break space between tokens (GECKO.ddl)
        (
            b"DURING [0, +INF]\xca[0, +INF] cd14;",
            "DURING [0, +INF]\u{A0}[0, +INF] cd14;",
            Some(16),
            Encoding::MacRoman,
        ),
        (
            b"Served(?guest)\xca[1, +INF]",
            "Served(?guest)\u{A0}[1, +INF]",
            Some(14),
            Encoding::MacRoman,
        ),
        // 0x80-0x9F: control characters in Latin-1, letters in Mac Roman
        (b"// caf\x8e", "// café", Some(6), Encoding::MacRoman),
        (b"\xca", "\u{A0}", Some(0), Encoding::MacRoman),
    ];

    #[test]
    fn bytes_are_read_in_the_encoding_they_tell() {
        for &(bytes, text, first, encoding) in CASES {
            let d = decode(bytes);
            assert_eq!(
                (d.text.as_str(), d.first_bad, d.encoding),
                (text, first, encoding),
                "{bytes:?}"
            );
        }
        assert_eq!(decode(b"\xca\xe9 \xe0").bad, 3);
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
