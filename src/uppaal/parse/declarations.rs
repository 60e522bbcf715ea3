//! Declarations: variables, typedefs, types, functions' parameter lists, instantiations and `system`.

use super::{PResult, Parser};
use crate::uppaal::ast::*;
use crate::uppaal::lexer::Tok;

impl Parser<'_> {
    /// Declarations up to the end of the text.
    pub fn declarations(&mut self) -> PResult<Vec<Decl>> {
        let mut out = Vec::new();
        while !self.at_end() {
            if self.eat(Tok::Semi) {
                continue;
            }
            if self.word() == Some("gantt") && self.peek_at(1) == Some(Tok::LBrace) {
                self.skip_block()?;
                continue;
            }
            out.push(self.declaration()?);
        }
        Ok(out)
    }

    /// Skips a `gantt { ... }` block (the Gantt chart of UPPAAL's concrete simulator:
    /// no part of the semantics), at `gantt`.
    fn skip_block(&mut self) -> PResult<()> {
        self.pos += 2;
        let mut depth = 1;
        while depth > 0 {
            match self.peek() {
                None => return Err(self.error("`}` closing the `gantt` block")),
                Some(Tok::LBrace) => depth += 1,
                Some(Tok::RBrace) => depth -= 1,
                _ => {}
            }
            self.pos += 1;
        }
        Ok(())
    }

    /// True when the next tokens start a declaration (a type, `typedef`, ...).
    pub fn at_declaration(&self, types: &dyn Fn(&str) -> bool) -> bool {
        match self.word() {
            Some(
                "const" | "int" | "bool" | "clock" | "chan" | "urgent" | "broadcast" | "void"
                | "typedef" | "system" | "double" | "hybrid" | "struct" | "scalar" | "meta"
                | "import" | "string",
            ) => true,
            Some(w) => types(w) && self.peek_at(1) == Some(Tok::Name),
            None => false,
        }
    }

    pub fn declaration(&mut self) -> PResult<Decl> {
        let start = self.here().0;
        match self.word() {
            Some("typedef") => {
                self.pos += 1;
                let ty = self.ty()?;
                let (name, sp) = self.declared_name()?;
                if self.peek() == Some(Tok::LBracket) {
                    return Err(self.refuse(self.here(), "E0806", "an array typedef"));
                }
                self.expect(Tok::Semi)?;
                return Ok(Decl::Typedef { ty, name, span: sp });
            }
            Some("system") => {
                self.pos += 1;
                let mut names = Vec::new();
                loop {
                    names.push(self.name()?);
                    if self.peek() == Some(Tok::Lt) {
                        return Err(self.refuse(self.here(), "E0806", "a process priority (`<`)"));
                    }
                    if !self.eat(Tok::Comma) {
                        break;
                    }
                }
                self.expect(Tok::Semi)?;
                return Ok(Decl::System { names, span: (start, self.prev_end()) });
            }
            Some("import") => {
                return Err(self.refuse(self.here(), "E0805", "an external function (`import`)"));
            }
            _ => {}
        }
        // `P1 = T(args);` (an instantiation) or `P1(params) = T(args);`
        if self.peek() == Some(Tok::Name)
            && (self.peek_at(1) == Some(Tok::Assign) || self.peek_at(1) == Some(Tok::ColonAssign))
            && self.word_at(2).is_some()
            && self.peek_at(3) == Some(Tok::LParen)
        {
            let (name, _) = self.name()?;
            self.pos += 1;
            let (template, _) = self.name()?;
            let args = self.args()?;
            self.expect(Tok::Semi)?;
            return Ok(Decl::Instance { name, template, args, span: (start, self.prev_end()) });
        }
        if self.peek() == Some(Tok::Name) && self.peek_at(1) == Some(Tok::LParen) {
            let sp = self.here();
            return Err(self.refuse(sp, "E0806", "a partial instantiation with parameters"));
        }
        let ty = self.ty()?;
        // A function: type name (
        if self.peek() == Some(Tok::Name) && self.peek_at(1) == Some(Tok::LParen) {
            let (name, _) = self.declared_name()?;
            let params = self.params_parens()?;
            self.expect(Tok::LBrace)?;
            let body = self.block_rest()?;
            return Ok(Decl::Func(Func {
                ret: ty,
                name,
                params,
                body,
                span: (start, self.prev_end()),
            }));
        }
        let vars = self.declarators()?;
        Ok(Decl::Var { ty, vars })
    }

    pub(super) fn declarators(&mut self) -> PResult<Vec<Declarator>> {
        let mut vars = Vec::new();
        loop {
            let (name, sp) = self.declared_name()?;
            let dims = self.dims()?;
            let init = if self.eat(Tok::Assign) || self.eat(Tok::ColonAssign) {
                Some(self.init()?)
            } else {
                None
            };
            vars.push(Declarator { name, dims, init, span: (sp.0, self.prev_end()) });
            if !self.eat(Tok::Comma) {
                break;
            }
        }
        self.expect(Tok::Semi)?;
        Ok(vars)
    }

    fn dims(&mut self) -> PResult<Vec<Dim>> {
        let mut dims = Vec::new();
        while self.eat(Tok::LBracket) {
            let is_type = matches!(self.word(), Some("int" | "bool" | "const" | "scalar"));
            let d = if is_type { Dim::Type(self.ty()?) } else { Dim::Size(self.expr()?) };
            self.expect(Tok::RBracket)?;
            dims.push(d);
        }
        Ok(dims)
    }

    fn init(&mut self) -> PResult<Init> {
        let start = self.here().0;
        if self.eat(Tok::LBrace) {
            let mut items = Vec::new();
            if !self.eat(Tok::RBrace) {
                loop {
                    items.push(self.init()?);
                    if !self.eat(Tok::Comma) {
                        break;
                    }
                }
                self.expect(Tok::RBrace)?;
            }
            return Ok(Init::List(items, (start, self.prev_end())));
        }
        Ok(Init::Expr(self.assign_expr()?))
    }

    /// A type: prefixes (`const`, `urgent`, `broadcast`) and a base with its range.
    pub fn ty(&mut self) -> PResult<Type> {
        let start = self.here().0;
        let (mut is_const, mut urgent, mut broadcast, mut hybrid) = (false, false, false, false);
        loop {
            match self.word() {
                Some("const") => is_const = true,
                Some("urgent") => urgent = true,
                Some("broadcast") => broadcast = true,
                // a meta variable is kept in the state like any other (docs/uppaal.md)
                Some("meta") => {}
                Some("hybrid") => hybrid = true,
                _ => break,
            }
            self.pos += 1;
        }
        let sp = self.here();
        let base = match self.word() {
            Some("int") => {
                self.pos += 1;
                if self.eat(Tok::LBracket) {
                    let lo = self.expr()?;
                    self.expect(Tok::Comma)?;
                    let hi = self.expr()?;
                    self.expect(Tok::RBracket)?;
                    Base::Int(Some((lo, hi)))
                } else {
                    Base::Int(None)
                }
            }
            Some("bool") => {
                self.pos += 1;
                Base::Bool
            }
            Some("clock") => {
                self.pos += 1;
                if hybrid { Base::HybridClock } else { Base::Clock }
            }
            Some("chan") => {
                self.pos += 1;
                Base::Chan { urgent, broadcast }
            }
            Some("void") => {
                self.pos += 1;
                Base::Void
            }
            Some("double") => return Err(self.refuse(sp, "E0802", "the type `double`")),
            Some("string") => return Err(self.refuse(sp, "E0806", "the type `string`")),
            Some("struct") => {
                self.pos += 1;
                Base::Struct(self.fields()?)
            }
            Some("scalar") => {
                self.pos += 1;
                self.expect(Tok::LBracket)?;
                let n = self.expr()?;
                self.expect(Tok::RBracket)?;
                Base::Scalar(Box::new(n))
            }
            Some(w) => {
                let w = w.to_string();
                self.pos += 1;
                Base::Named(w)
            }
            None => return Err(self.error("a type")),
        };
        if (urgent || broadcast) && !matches!(base, Base::Chan { .. }) {
            return Err(self.error("`chan` after `urgent` or `broadcast`"));
        }
        Ok(Type { is_const, base, span: (start, self.prev_end()) })
    }

    /// The fields of a `struct`, from its `{` to its `}`: `Type name[dims], ...;` each.
    fn fields(&mut self) -> PResult<Vec<Field>> {
        self.expect(Tok::LBrace)?;
        let mut out = Vec::new();
        while !self.eat(Tok::RBrace) {
            let ty = self.ty()?;
            loop {
                let (name, sp) = self.declared_name()?;
                let dims = self.dims()?;
                out.push(Field { ty: ty.clone(), name, dims, span: (sp.0, self.prev_end()) });
                if !self.eat(Tok::Comma) {
                    break;
                }
            }
            self.expect(Tok::Semi)?;
        }
        if out.is_empty() {
            return Err(self.error("a field"));
        }
        Ok(out)
    }

    /// `(params)` of a function.
    fn params_parens(&mut self) -> PResult<Vec<Param>> {
        self.expect(Tok::LParen)?;
        let ps = if self.peek() == Some(Tok::RParen) { Vec::new() } else { self.param_list()? };
        self.expect(Tok::RParen)?;
        Ok(ps)
    }

    /// A comma-separated parameter list (a template's `<parameter>` label).
    pub fn param_list(&mut self) -> PResult<Vec<Param>> {
        let mut ps = Vec::new();
        loop {
            let start = self.here().0;
            let ty = self.ty()?;
            let by_ref = self.eat(Tok::Amp);
            let (name, _) = self.declared_name()?;
            let dims = self.dims()?;
            ps.push(Param { ty, by_ref, name, dims, span: (start, self.prev_end()) });
            if !self.eat(Tok::Comma) {
                break;
            }
        }
        Ok(ps)
    }
}
