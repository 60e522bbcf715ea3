//! A small streaming XML scanner for the GraphML reader, straight over a file's text:
//! start, empty and end tags (their attributes, read in the same pass, kept until the
//! next tag: [`Scanner::attributes`]) and character data, each a slice of the text
//! with its byte range; nothing is allocated per token, nothing is copied. Comments, processing instructions and the document
//! type are skipped; a CDATA section is character data taken as written. It checks
//! what a reader relies on: tags closed in order, attributes written `name="value"`,
//! entity references known ([`unescape`]); the first error is told with its place.

use std::borrow::Cow;

/// One piece of the document.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Token<'a> {
    /// `<name …>`; `attrs` is the text after the name ([`Scanner::attributes`] has
    /// them read).
    Start {
        name: &'a str,
        attrs: &'a str,
    },
    /// `<name …/>`.
    Empty {
        name: &'a str,
        attrs: &'a str,
    },
    End {
        name: &'a str,
    },
    /// Character data as written: entity references not replaced ([`text_value`]).
    Text(&'a str),
    /// A CDATA section's content, taken as is.
    CData(&'a str),
}

/// What is wrong, and where (byte offsets of the text).
#[derive(Debug, PartialEq, Eq)]
pub struct XmlError {
    pub start: usize,
    pub end: usize,
    pub message: String,
    /// An attribute of the tag at `start..end` is malformed.
    pub in_attribute: bool,
}

fn error<T>(start: usize, end: usize, message: impl Into<String>) -> Result<T, XmlError> {
    Err(XmlError { start, end, message: message.into(), in_attribute: false })
}

fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | b'\r')
}

/// How many bytes a search looks at one by one before it calls `memchr` (whose call
/// costs more than a short value's or a line end's bytes).
const SHORT: usize = 32;

/// The offset of the first `byte` in `bytes` from `from`: the first [`SHORT`] bytes
/// one by one, the rest by `memchr` (a vector of bytes at a time).
fn find_byte(bytes: &[u8], from: usize, byte: u8) -> Option<usize> {
    let rest = &bytes[from..];
    let head = &rest[..rest.len().min(SHORT)];
    match head.iter().position(|&b| b == byte) {
        Some(i) => Some(from + i),
        None => memchr::memchr(byte, &rest[head.len()..]).map(|i| from + head.len() + i),
    }
}

/// Bytes an attribute's value is rewritten for: `&`, tab, line feed, carriage return.
const fn value_specials() -> [bool; 256] {
    let mut t = [false; 256];
    t[b'&' as usize] = true;
    t[b'\t' as usize] = true;
    t[b'\n' as usize] = true;
    t[b'\r' as usize] = true;
    t
}
const VALUE_SPECIAL: [bool; 256] = value_specials();

/// Bytes that end a tag's or an attribute's name: white space, `/`, `>`, `<`, `=`.
const fn name_ends() -> [bool; 256] {
    let mut t = [false; 256];
    let ends = *b" \t\n\r/><=";
    let mut i = 0;
    while i < ends.len() {
        t[ends[i] as usize] = true;
        i += 1;
    }
    t
}
const NAME_END: [bool; 256] = name_ends();

/// The offset of the first byte from `from` that ends a name ([`NAME_END`]).
fn name_end(bytes: &[u8], from: usize) -> usize {
    bytes[from..].iter().position(|&b| NAME_END[b as usize]).map_or(bytes.len(), |i| from + i)
}

/// The offset of the first byte from `from` that is not white space.
fn skip_space(bytes: &[u8], from: usize) -> usize {
    bytes[from..].iter().position(|&b| !is_space(b)).map_or(bytes.len(), |i| from + i)
}

/// The scanner: [`Scanner::next_token`] until `None`.
pub struct Scanner<'a> {
    text: &'a str,
    pos: usize,
    /// The open elements' names and where their tags start.
    open: Vec<(&'a str, usize)>,
    /// The last start or empty tag's attributes, `(name, value as written)`.
    attrs: Vec<(&'a str, &'a str)>,
    /// Whether runs of white space between tags are passed over, not returned (set
    /// by a reader while it looks at no character data: most of a GraphML file's).
    pub skip_blank: bool,
}

impl<'a> Scanner<'a> {
    pub fn new(text: &'a str) -> Scanner<'a> {
        let (open, attrs) = (Vec::with_capacity(8), Vec::with_capacity(8));
        Scanner { text, pos: 0, open, attrs, skip_blank: false }
    }

    /// The attributes of the last start or empty tag: `(name, value as written)`
    /// ([`attribute_value`] reads a value).
    pub fn attributes(&self) -> &[(&'a str, &'a str)] {
        &self.attrs
    }

    /// The next token and its byte range; `None` at the end of a well-formed text.
    pub fn next_token(&mut self) -> Result<Option<(Token<'a>, usize, usize)>, XmlError> {
        loop {
            let start = self.pos;
            let bytes = self.text.as_bytes();
            match bytes.get(start) {
                None => {
                    return match self.open.last() {
                        Some(&(name, at)) => {
                            error(at, at + 1 + name.len(), format!("`<{name}>` is never closed"))
                        }
                        None => Ok(None),
                    };
                }
                Some(b'<') => {}
                Some(_) => {
                    // A run of character data, up to the next tag.
                    let end = find_byte(bytes, start, b'<').unwrap_or(bytes.len());
                    self.pos = end;
                    if self.skip_blank && bytes[start..end].iter().all(|&b| is_space(b)) {
                        continue;
                    }
                    return Ok(Some((Token::Text(&self.text[start..end]), start, end)));
                }
            }
            let rest = &self.text[start..];
            let token = match bytes.get(start + 1) {
                Some(b'!') if rest.starts_with("<!--") => {
                    self.pos = self.past(start, 4, "-->", "a comment")?;
                    continue;
                }
                Some(b'!') if rest.starts_with("<![CDATA[") => {
                    let end = self.past(start, 9, "]]>", "a CDATA section")?;
                    self.pos = end;
                    Token::CData(&self.text[start + 9..end - 3])
                }
                Some(b'!') => {
                    self.pos = self.doctype_end(start)?;
                    continue;
                }
                Some(b'?') => {
                    self.pos = self.past(start, 2, "?>", "a processing instruction")?;
                    continue;
                }
                Some(b'/') => self.end_tag(start)?,
                _ => self.start_tag(start)?,
            };
            return Ok(Some((token, start, self.pos)));
        }
    }

    /// The offset just past the first `close` after `start + skip`.
    fn past(&self, start: usize, skip: usize, close: &str, what: &str) -> Result<usize, XmlError> {
        let from = (start + skip).min(self.text.len());
        match memchr::memmem::find(&self.text.as_bytes()[from..], close.as_bytes()) {
            Some(i) => Ok(start + skip + i + close.len()),
            None => error(
                start,
                start + skip.min(self.text.len() - start),
                format!("{what} is never closed"),
            ),
        }
    }

    /// `<!DOCTYPE …>`, its internal subset in brackets included.
    fn doctype_end(&self, start: usize) -> Result<usize, XmlError> {
        let mut depth = 0usize;
        let mut quote = None;
        for (i, &b) in self.text.as_bytes()[start + 2..].iter().enumerate() {
            match (quote, b) {
                (Some(q), _) if b == q => quote = None,
                (Some(_), _) => {}
                (None, b'"' | b'\'') => quote = Some(b),
                (None, b'[') => depth += 1,
                (None, b']') => depth = depth.saturating_sub(1),
                (None, b'>') if depth == 0 => return Ok(start + 2 + i + 1),
                _ => {}
            }
        }
        error(start, start + 2, "a `<!` declaration is never closed")
    }

    /// `</name>`, which must close the innermost open element.
    fn end_tag(&mut self, start: usize) -> Result<Token<'a>, XmlError> {
        let Some(i) = find_byte(self.text.as_bytes(), start, b'>') else {
            return error(start, self.text.len(), "an end tag is never closed");
        };
        let end = i + 1;
        let name = &self.text[start + 2..end - 1];
        // White space before `>` is rare: trimmed only when the name ends in some.
        let name = match name.as_bytes().last() {
            Some(b) if b.is_ascii_alphanumeric() => name,
            _ => name.trim_end(),
        };
        match self.open.pop() {
            Some((open, _)) if open == name => {}
            Some((open, _)) => {
                return error(start, end, format!("`</{name}>` closes `<{open}>`"));
            }
            None => return error(start, end, format!("`</{name}>` closes no element")),
        }
        self.pos = end;
        Ok(Token::End { name })
    }

    /// `<name attrs>` or `<name attrs/>`, its attributes read on the way to its end.
    fn start_tag(&mut self, start: usize) -> Result<Token<'a>, XmlError> {
        let (text, bytes) = (self.text, self.text.as_bytes());
        // A name ends where an attribute's would, but for `=`, which a tag's name
        // holds (and which then makes it no name).
        let mut i = name_end(bytes, start + 1);
        while bytes.get(i) == Some(&b'=') {
            i = name_end(bytes, i + 1);
        }
        let name = &text[start + 1..i];
        let first = name.as_bytes().first().copied().unwrap_or(b' ');
        let named = if first.is_ascii() {
            first.is_ascii_alphabetic() || first == b'_' || first == b':'
        } else {
            name.starts_with(char::is_alphabetic)
        };
        if !named {
            let end = self.tag_end(start);
            return error(start, end, "`<` not followed by an element's name");
        }
        self.attrs.clear();
        let (end, empty) = loop {
            let j = skip_space(bytes, i);
            match bytes.get(j) {
                None => return error(start, text.len(), "a tag is never closed"),
                Some(b'>') => break (j + 1, false),
                Some(b'/') if bytes.get(j + 1) == Some(&b'>') => break (j + 2, true),
                Some(b'<') => return error(start, j, "`<` inside a tag"),
                _ if j == i => {
                    return self
                        .bad_attribute(start, format!("no space before `{}`", head(&text[j..])));
                }
                _ => {}
            }
            let (attribute, next) = attribute(text, j).or_else(|m| self.bad_attribute(start, m))?;
            self.attrs.push(attribute);
            i = next;
        };
        let attrs = &text[start + 1 + name.len()..end - 1 - usize::from(empty)];
        self.pos = end;
        if empty {
            Ok(Token::Empty { name, attrs })
        } else {
            self.open.push((name, start));
            Ok(Token::Start { name, attrs })
        }
    }

    /// An error in an attribute of the tag at `start`, told over the whole tag.
    fn bad_attribute<T>(&self, start: usize, message: String) -> Result<T, XmlError> {
        let end = self.tag_end(start);
        Err(XmlError { start, end, message, in_attribute: true })
    }

    /// Where the tag at `start` ends: past its first `>` outside quotes (or at a `<`,
    /// or at the end of the text), for an error's range.
    fn tag_end(&self, start: usize) -> usize {
        let mut quote = None;
        for (i, &b) in self.text.as_bytes()[start + 1..].iter().enumerate() {
            match (quote, b) {
                (Some(q), _) if b == q => quote = None,
                (Some(_), _) => {}
                (None, b'"' | b'\'') => quote = Some(b),
                (None, b'>') => return start + 1 + i + 1,
                (None, b'<') => return start + 1 + i,
                _ => {}
            }
        }
        self.text.len()
    }
}

/// The attribute of `text` at `at` (its name's first byte): `(name, value as written)`
/// and the offset after it, or why it cannot be read.
fn attribute(text: &str, at: usize) -> Result<((&str, &str), usize), String> {
    let bytes = text.as_bytes();
    // An attribute's name ends as a tag's does, and at `=`; a `<` is in it (the tag
    // scan tells `<` inside a tag from where the name ends).
    let mut i = name_end(bytes, at);
    while bytes.get(i) == Some(&b'<') {
        i = name_end(bytes, i + 1);
    }
    let name = &text[at..i];
    if name.is_empty() || name.bytes().any(|b| b == b'"' || b == b'\'') {
        return Err(format!("`{}` is not an attribute's name", head(&text[at..])));
    }
    i = skip_space(bytes, i);
    if bytes.get(i) != Some(&b'=') {
        return Err(format!("attribute `{name}` has no `=` and value"));
    }
    i = skip_space(bytes, i + 1);
    let quote = match bytes.get(i) {
        Some(&q @ (b'"' | b'\'')) => q,
        _ => return Err(format!("the value of attribute `{name}` is not quoted")),
    };
    let Some(close) = find_byte(bytes, i + 1, quote) else {
        return Err(format!("the value of attribute `{name}` is never closed"));
    };
    Ok(((name, &text[i + 1..close]), close + 1))
}

/// At most 20 characters of `s`, to name a place in a message.
fn head(s: &str) -> &str {
    s.char_indices().nth(20).map_or(s, |(i, _)| &s[..i])
}

/// An attribute's value as XML reads it: entity references replaced, each tab, line
/// end or carriage return a space. Borrowed when there is nothing to replace.
pub fn attribute_value(raw: &str) -> Result<Cow<'_, str>, String> {
    // Values are short: a byte loop, no search set up.
    if !raw.bytes().any(|b| VALUE_SPECIAL[b as usize]) {
        return Ok(Cow::Borrowed(raw));
    }
    let spaced = raw.replace("\r\n", " ").replace(['\t', '\n', '\r'], " ");
    Ok(Cow::Owned(unescape(&spaced)?.into_owned()))
}

/// Character data as XML reads it: entity references replaced, line ends `\n`.
/// Borrowed when there is nothing to replace.
pub fn text_value(raw: &str) -> Result<Cow<'_, str>, String> {
    let plain = match raw.len() {
        0..SHORT => !raw.bytes().any(|b| b == b'&' || b == b'\r'),
        _ => memchr::memchr2(b'&', b'\r', raw.as_bytes()).is_none(),
    };
    if plain {
        return Ok(Cow::Borrowed(raw));
    }
    let lines = raw.replace("\r\n", "\n").replace('\r', "\n");
    Ok(Cow::Owned(unescape(&lines)?.into_owned()))
}

/// `s` with its entity references (`&lt;` `&gt;` `&amp;` `&apos;` `&quot;`, `&#N;`,
/// `&#xH;`) replaced.
pub fn unescape(s: &str) -> Result<Cow<'_, str>, String> {
    if !s.contains('&') {
        return Ok(Cow::Borrowed(s));
    }
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(i) = rest.find('&') {
        out.push_str(&rest[..i]);
        let Some(semi) = rest[i..].find(';') else {
            return Err(format!("`{}` is an entity reference without its `;`", head(&rest[i..])));
        };
        let name = &rest[i + 1..i + semi];
        out.push(entity(name).ok_or_else(|| format!("`&{name};` is no known entity"))?);
        rest = &rest[i + semi + 1..];
    }
    out.push_str(rest);
    Ok(Cow::Owned(out))
}

fn entity(name: &str) -> Option<char> {
    let code = match name {
        "lt" => return Some('<'),
        "gt" => return Some('>'),
        "amp" => return Some('&'),
        "apos" => return Some('\''),
        "quot" => return Some('"'),
        _ => match name.strip_prefix("#x") {
            Some(hex) => u32::from_str_radix(hex, 16).ok()?,
            None => name.strip_prefix('#')?.parse().ok()?,
        },
    };
    char::from_u32(code)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tokens(text: &str) -> Result<Vec<Token<'_>>, XmlError> {
        let mut s = Scanner::new(text);
        let mut out = Vec::new();
        while let Some((t, start, end)) = s.next_token()? {
            assert!(start < end && end <= text.len(), "{t:?} at {start}..{end}");
            out.push(t);
        }
        Ok(out)
    }

    #[test]
    fn documents_scan_into_tokens() {
        use Token::*;
        let text = "<?xml version=\"1.0\"?>\n<!DOCTYPE g [<!ENTITY e \"x>\">]><!-- c -->\
                    <g a=\"1\" b='>2'><n id=\"x\"/>t<![CDATA[<y>]]></g >";
        let want = [
            Text("\n"),
            Start { name: "g", attrs: " a=\"1\" b='>2'" },
            Empty { name: "n", attrs: " id=\"x\"" },
            Text("t"),
            CData("<y>"),
            End { name: "g" },
        ];
        assert_eq!(tokens(text).unwrap(), want);
        let mut s = Scanner::new(text);
        s.skip_blank = true;
        let mut blank_skipped = Vec::new();
        while let Some((t, _, _)) = s.next_token().unwrap() {
            blank_skipped.push(t);
        }
        assert_eq!(blank_skipped, want[1..]);
    }

    /// Each malformed text: the message and the text the error's range covers.
    #[test]
    fn malformed_texts_are_told_with_their_place() {
        let cases = [
            ("<g><n></g>", "`</g>` closes `<n>`", "</g>"),
            ("<g></g></h>", "`</h>` closes no element", "</h>"),
            ("<g><n>", "`<n>` is never closed", "<n"),
            ("<g><!-- x", "a comment is never closed", "<!--"),
            ("<g a=\"1\"", "a tag is never closed", "<g a=\"1\""),
            ("<g a=\"<\"><x <y/></g>", "`<` inside a tag", "<x "),
            ("< g/>", "`<` not followed by an element's name", "< g/>"),
            ("<g><![CDATA[x", "a CDATA section is never closed", "<![CDATA["),
            ("<!DOCTYPE g [", "a `<!` declaration is never closed", "<!"),
        ];
        for (text, message, at) in cases {
            let e = tokens(text).expect_err(text);
            assert_eq!((e.message.as_str(), &text[e.start..e.end]), (message, at), "{text}");
        }
    }

    /// Each tag's attributes, or the error and the text its range covers.
    #[test]
    fn attributes_read_or_refuse() {
        let read = |tag: &'static str| {
            let mut s = Scanner::new(tag);
            s.next_token().map(|_| s.attributes().to_vec())
        };
        let ok = read("<g a=\"1\"  b = 'x>y' c=\"\"/>");
        assert_eq!(ok, Ok(vec![("a", "1"), ("b", "x>y"), ("c", "")]));
        let bad = [
            ("<g bad>", "attribute `bad` has no `=` and value"),
            ("<g a=1>", "the value of attribute `a` is not quoted"),
            ("<g a=\"1>", "the value of attribute `a` is never closed"),
            ("<g a=\"1\"b=\"2\">", "no space before `b=\"2\">`"),
            ("<g =\"1\">", "`=\"1\">` is not an attribute's name"),
        ];
        for (tag, message) in bad {
            let e = read(tag).expect_err(tag);
            assert_eq!((e.message.as_str(), e.in_attribute), (message, true), "{tag}");
            assert_eq!(&tag[e.start..e.end], tag, "{tag}");
        }
    }

    #[test]
    fn values_are_unescaped_only_when_needed() {
        let cases: [(&str, Result<&str, &str>); 6] = [
            ("plain", Ok("plain")),
            ("a&amp;b&lt;&#65;&#x42;", Ok("a&b<AB")),
            ("a\tb\r\nc", Ok("a b c")),
            ("&bogus;", Err("`&bogus;` is no known entity")),
            ("&amp", Err("`&amp` is an entity reference without its `;`")),
            ("&#xD800;", Err("`&#xD800;` is no known entity")),
        ];
        for (raw, want) in cases {
            let got = attribute_value(raw);
            assert_eq!(got.as_deref().map_err(String::as_str), want, "{raw}");
        }
        assert!(matches!(attribute_value("x"), Ok(Cow::Borrowed(_))));
        assert_eq!(text_value("1\r\n2&gt;").unwrap(), "1\n2>");
    }
}
