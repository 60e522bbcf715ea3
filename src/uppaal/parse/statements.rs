//! Statements of function bodies: blocks, `if`, loops, `return`, local declarations.

use super::{PResult, Parser};
use crate::uppaal::ast::*;
use crate::uppaal::lexer::Tok;

impl Parser<'_> {
    /// Statements up to the closing `}` (consumed).
    pub(super) fn block_rest(&mut self) -> PResult<Vec<Stmt>> {
        let mut out = Vec::new();
        while !self.eat(Tok::RBrace) {
            if self.at_end() {
                return Err(self.error("`}`"));
            }
            out.push(self.stmt()?);
        }
        Ok(out)
    }

    fn stmt(&mut self) -> PResult<Stmt> {
        let start = self.here().0;
        if self.eat(Tok::Semi) {
            return Ok(Stmt::Empty);
        }
        if self.eat(Tok::LBrace) {
            return Ok(Stmt::Block(self.block_rest()?));
        }
        match self.word() {
            Some("if") => {
                self.pos += 1;
                self.expect(Tok::LParen)?;
                let c = self.expr()?;
                self.expect(Tok::RParen)?;
                let then = self.stmt()?;
                let els = if self.eat_word("else") { Some(Box::new(self.stmt()?)) } else { None };
                return Ok(Stmt::If(c, Box::new(then), els, (start, self.prev_end())));
            }
            Some("while") => {
                self.pos += 1;
                self.expect(Tok::LParen)?;
                let c = self.expr()?;
                self.expect(Tok::RParen)?;
                let body = self.stmt()?;
                return Ok(Stmt::While(c, Box::new(body), (start, self.prev_end())));
            }
            Some("do") => {
                self.pos += 1;
                let body = self.stmt()?;
                self.expect_word("while")?;
                self.expect(Tok::LParen)?;
                let c = self.expr()?;
                self.expect(Tok::RParen)?;
                self.expect(Tok::Semi)?;
                return Ok(Stmt::DoWhile(Box::new(body), c, (start, self.prev_end())));
            }
            Some("for") => return self.for_stmt(start),
            Some("return") => {
                self.pos += 1;
                let e = if self.peek() == Some(Tok::Semi) { None } else { Some(self.expr()?) };
                self.expect(Tok::Semi)?;
                return Ok(Stmt::Return(e, (start, self.prev_end())));
            }
            Some(w @ ("break" | "continue")) => {
                let brk = w == "break";
                self.pos += 1;
                self.expect(Tok::Semi)?;
                let sp = (start, self.prev_end());
                return Ok(if brk { Stmt::Break(sp) } else { Stmt::Continue(sp) });
            }
            Some("int" | "bool" | "const" | "meta" | "clock" | "chan" | "double" | "struct") => {
                let ty = self.ty()?;
                return Ok(Stmt::Local { ty, vars: self.declarators()? });
            }
            // A typedef'd local: `id_t i;`
            Some(_) if self.peek_at(1) == Some(Tok::Name) => {
                let ty = self.ty()?;
                return Ok(Stmt::Local { ty, vars: self.declarators()? });
            }
            _ => {}
        }
        let e = self.expr()?;
        self.expect(Tok::Semi)?;
        Ok(Stmt::Expr(e))
    }

    fn for_stmt(&mut self, start: usize) -> PResult<Stmt> {
        self.pos += 1;
        self.expect(Tok::LParen)?;
        if self.peek() == Some(Tok::Name) && self.peek_at(1) == Some(Tok::Colon) {
            let (name, _) = self.name()?;
            self.pos += 1;
            let ty = self.ty()?;
            self.expect(Tok::RParen)?;
            let body = self.stmt()?;
            return Ok(Stmt::ForRange(name, ty, Box::new(body), (start, self.prev_end())));
        }
        let opt = |p: &mut Self, end: Tok| -> PResult<Option<Expr>> {
            if p.peek() == Some(end) { Ok(None) } else { Ok(Some(p.expr()?)) }
        };
        let init = opt(self, Tok::Semi)?;
        self.expect(Tok::Semi)?;
        let cond = opt(self, Tok::Semi)?;
        self.expect(Tok::Semi)?;
        let step = opt(self, Tok::RParen)?;
        self.expect(Tok::RParen)?;
        let body = self.stmt()?;
        Ok(Stmt::For(init, cond, step, Box::new(body), (start, self.prev_end())))
    }
}
