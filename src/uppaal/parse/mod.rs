//! A recursive-descent parser of UPPAAL's C-like language: declarations (variables,
//! typedefs, functions, instantiations, `system`), labels (guards, invariants,
//! assignments, synchronisations, selects, parameters) and queries.
//!
//! Every label is parsed in place (its tokens carry file offsets). Constructs outside
//! tgac's subset that are recognisable here (`double`, hybrid clocks and rates,
//! probabilities, `import`ed functions, ...) are refused with a coded
//! diagnostic naming them.

mod declarations;
mod expressions;
mod labels;
mod statements;

use super::ast::*;
use super::lexer::{Tok, Token, lex};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};

pub struct Parser<'t> {
    text: &'t str,
    file: FileId,
    toks: Vec<Token>,
    pos: usize,
    /// End of the parsed text (for "found the end" messages).
    end: usize,
}

pub type PResult<T> = Result<T, Diagnostic>;

/// Refusal of a construct outside the subset.
pub fn refuse(file: FileId, sp: Sp, code: &str, what: &str) -> Diagnostic {
    Diagnostic::error(code, format!("{what} is outside the UPPAAL subset tgac reads"))
        .at(Span::new(file, sp.0, sp.1), what.to_string())
        .help("see `tgac explain ".to_string() + code + "` and docs/uppaal.md for the subset")
}

impl<'t> Parser<'t> {
    /// A parser of `text[range]` (`text` is the whole file).
    pub fn new(file: FileId, text: &'t str, start: usize, end: usize) -> PResult<Parser<'t>> {
        let (toks, errs) = lex(&text[start..end], start);
        if let Some(&(s, e)) = errs.first() {
            return Err(Diagnostic::error(
                "E0801",
                format!("unexpected character `{}`", &text[s..e]),
            )
            .at(Span::new(file, s, e), "not part of UPPAAL's syntax"));
        }
        if let Some(t) = toks.iter().find(|t| t.tok == Tok::OpenComment) {
            return Err(Diagnostic::error("E0801", "unterminated comment")
                .at(Span::new(file, t.start, t.end), "this comment never ends"));
        }
        Ok(Parser { text, file, toks, pos: 0, end })
    }

    pub fn file(&self) -> FileId {
        self.file
    }

    // ---- token helpers ----

    fn peek(&self) -> Option<Tok> {
        self.toks.get(self.pos).map(|t| t.tok)
    }

    fn peek_at(&self, k: usize) -> Option<Tok> {
        self.toks.get(self.pos + k).map(|t| t.tok)
    }

    fn word_at(&self, k: usize) -> Option<&'t str> {
        self.toks
            .get(self.pos + k)
            .filter(|t| t.tok == Tok::Name)
            .map(|t| &self.text[t.start..t.end])
    }

    pub fn word(&self) -> Option<&'t str> {
        self.word_at(0)
    }

    pub fn at_end(&self) -> bool {
        self.pos >= self.toks.len()
    }

    fn here(&self) -> Sp {
        match self.toks.get(self.pos) {
            Some(t) => (t.start, t.end),
            None => (self.end, self.end),
        }
    }

    fn prev_end(&self) -> usize {
        self.pos.checked_sub(1).map_or(self.end, |p| self.toks[p].end)
    }

    fn bump(&mut self) -> Token {
        let t = self.toks[self.pos];
        self.pos += 1;
        t
    }

    pub fn eat(&mut self, tok: Tok) -> bool {
        if self.peek() == Some(tok) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    pub fn eat_word(&mut self, w: &str) -> bool {
        if self.word() == Some(w) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    pub fn error(&self, expected: &str) -> Diagnostic {
        let found = match self.toks.get(self.pos) {
            Some(t) if t.tok == Tok::Name => format!("`{}`", &self.text[t.start..t.end]),
            Some(t) => t.tok.describe().to_string(),
            None => "the end of the text".to_string(),
        };
        let sp = self.here();
        Diagnostic::error("E0801", format!("expected {expected}, found {found}"))
            .at(Span::new(self.file, sp.0, sp.1), format!("expected {expected}"))
    }

    pub fn expect(&mut self, tok: Tok) -> PResult<Token> {
        if self.peek() == Some(tok) { Ok(self.bump()) } else { Err(self.error(tok.describe())) }
    }

    pub fn expect_word(&mut self, w: &str) -> PResult<()> {
        if self.eat_word(w) { Ok(()) } else { Err(self.error(&format!("`{w}`"))) }
    }

    pub fn name(&mut self) -> PResult<(String, Sp)> {
        if self.peek() == Some(Tok::Name) {
            let t = self.bump();
            Ok((self.text[t.start..t.end].to_string(), (t.start, t.end)))
        } else {
            Err(self.error("a name"))
        }
    }

    /// A name being declared (a variable, a function, a parameter, a type):
    /// UPPAAL's quantifiers are keywords and cannot be declared.
    pub fn declared_name(&mut self) -> PResult<(String, Sp)> {
        if matches!(self.word(), Some("forall" | "exists" | "sum")) {
            return Err(self.keyword_misused(self.here()));
        }
        self.name()
    }

    /// `forall`, `exists` or `sum` used as a name (declared, or called as a function).
    fn keyword_misused(&self, sp: Sp) -> Diagnostic {
        let w = &self.text[sp.0..sp.1];
        Diagnostic::error(
            "E0801",
            format!("`{w}` is a keyword of UPPAAL's language (the quantifier `{w} (i : T) e`), not a name"),
        )
        .at(Span::new(self.file, sp.0, sp.1), "a keyword")
        .help(format!(
            "UPPAAL reserves `{w}`: rename the function or variable (e.g. `{w}_of`), and write the quantifier as `{w} (i : T) e`"
        ))
    }

    pub fn expect_end(&self) -> PResult<()> {
        if self.at_end() { Ok(()) } else { Err(self.error("the end of the label")) }
    }

    fn refuse(&self, sp: Sp, code: &str, what: &str) -> Diagnostic {
        refuse(self.file, sp, code, what)
    }
}
