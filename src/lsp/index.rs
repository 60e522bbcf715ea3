//! Every name of the analysed files, declared or used, with what it names: the
//! table behind go to definition, find references, rename and hover. Built from the
//! parser's syntax trees; a use is tied to its declaration by the same scoping the
//! checker applies (a value in the type of its component, a token variable in its
//! synchronization body, problem or plan, relation names without case).

use crate::ir::RelationLibrary;
use crate::source::{FileId, Span};
use crate::syntax::ast;
use std::collections::HashMap;

/// What a name names.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Key {
    Domain(String),
    ParType {
        domain: String,
        name: String,
    },
    CompType {
        domain: String,
        name: String,
    },
    Value {
        domain: String,
        comp_type: String,
        name: String,
    },
    Component {
        domain: String,
        name: String,
    },
    Timeline {
        domain: String,
        component: String,
        name: String,
    },
    /// A token variable or a plan's token: `scope` is the start of its body,
    /// problem or plan.
    Token {
        file: FileId,
        scope: u32,
        name: String,
    },
    /// A relation, by its normalised name.
    Relation(String),
}

/// One place a name is written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Occurrence {
    pub key: Key,
    pub span: Span,
    /// The declaration (else a use).
    pub decl: bool,
}

#[derive(Default)]
pub struct Index {
    pub occurrences: Vec<Occurrence>,
}

impl Index {
    /// The index of the syntax trees of one analysis.
    pub fn build(trees: &[Option<ast::File>]) -> Index {
        let mut b = Builder { types: HashMap::new(), out: Vec::new() };
        for tree in trees.iter().flatten() {
            b.learn_types(tree);
        }
        for tree in trees.iter().flatten() {
            b.file(tree);
        }
        Index { occurrences: b.out }
    }

    /// The name written at `offset` of `file` (its end included, where a cursor
    /// stands after typing it).
    pub fn at(&self, file: FileId, offset: usize) -> Option<&Occurrence> {
        let offset = offset as u32;
        self.occurrences
            .iter()
            .filter(|o| o.span.file == file && o.span.start <= offset && offset <= o.span.end)
            .min_by_key(|o| o.span.len())
    }

    pub fn declarations<'a>(&'a self, key: &'a Key) -> impl Iterator<Item = &'a Occurrence> {
        self.occurrences.iter().filter(move |o| o.decl && &o.key == key)
    }

    /// Every occurrence of `key`, declarations first.
    pub fn all<'a>(&'a self, key: &'a Key) -> Vec<&'a Occurrence> {
        let mut v: Vec<&Occurrence> = self.occurrences.iter().filter(|o| &o.key == key).collect();
        v.sort_by_key(|o| (!o.decl, o.span.file, o.span.start));
        v
    }
}

struct Builder {
    /// (domain, component) → the component's type.
    types: HashMap<(String, String), String>,
    out: Vec<Occurrence>,
}

impl Builder {
    fn learn_types(&mut self, tree: &ast::File) {
        for item in &tree.items {
            let ast::Item::Domain(d) = item else { continue };
            for e in &d.elements {
                if let ast::DomainElement::Component(c) = e {
                    let key = (d.name.text.clone(), c.name.text.clone());
                    self.types.insert(key, c.type_name.text.clone());
                }
            }
        }
    }

    fn push(&mut self, key: Key, id: &ast::Ident, decl: bool) {
        self.out.push(Occurrence { key, span: id.span, decl });
    }

    fn type_of(&self, domain: &str, component: &str) -> String {
        self.types.get(&(domain.to_string(), component.to_string())).cloned().unwrap_or_default()
    }

    fn file(&mut self, tree: &ast::File) {
        for item in &tree.items {
            match item {
                ast::Item::Domain(d) => self.domain(d),
                ast::Item::Problem(p) => {
                    self.push(Key::Domain(p.domain.text.clone()), &p.domain, false);
                    for s in &p.statements {
                        self.statement(&p.domain.text, p.span.start, s);
                    }
                }
                ast::Item::Plan(p) => self.plan(p),
                ast::Item::Relation(r) => self.relation_def(r),
                ast::Item::Import(_) => {}
            }
        }
    }

    fn relation_def(&mut self, r: &ast::RelationDef) {
        self.push(Key::Relation(RelationLibrary::normalise(&r.name.text)), &r.name, true);
    }

    fn domain(&mut self, d: &ast::Domain) {
        let dom = d.name.text.as_str();
        self.push(Key::Domain(dom.into()), &d.name, true);
        for e in &d.elements {
            match e {
                ast::DomainElement::ParType(p) => {
                    let key = Key::ParType { domain: dom.into(), name: p.name.text.clone() };
                    self.push(key, &p.name, true);
                }
                ast::DomainElement::CompType(ct) => self.comp_type(dom, ct),
                ast::DomainElement::Component(c) => {
                    let name = c.name.text.clone();
                    self.push(
                        Key::Component { domain: dom.into(), name: name.clone() },
                        &c.name,
                        true,
                    );
                    for t in &c.timelines {
                        let key = Key::Timeline {
                            domain: dom.into(),
                            component: name.clone(),
                            name: t.name.text.clone(),
                        };
                        self.push(key, &t.name, true);
                    }
                    let key = Key::CompType { domain: dom.into(), name: c.type_name.text.clone() };
                    self.push(key, &c.type_name, false);
                }
                ast::DomainElement::Synchronize(s) => self.synchronize(dom, s),
                ast::DomainElement::Relation(r) => self.relation_def(r),
                ast::DomainElement::TemporalModule(_) | ast::DomainElement::Import(_) => {}
            }
        }
    }

    fn comp_type(&mut self, dom: &str, ct: &ast::CompType) {
        let ty = ct.name.text.as_str();
        self.push(Key::CompType { domain: dom.into(), name: ty.into() }, &ct.name, true);
        let value = |name: &ast::Ident| Key::Value {
            domain: dom.into(),
            comp_type: ty.into(),
            name: name.text.clone(),
        };
        for arg in &ct.args {
            if let ast::CompArg::Value(v) = arg {
                self.push(value(&v.name), &v.name, true);
                for p in &v.params {
                    self.push(Key::ParType { domain: dom.into(), name: p.text.clone() }, p, false);
                }
            }
        }
        for t in ct.transitions.iter().flatten() {
            self.push(value(&t.value.name), &t.value.name, false);
            for e in t.meets.iter().flatten() {
                if let ast::TransElem::Successor(s) = e {
                    self.push(value(&s.name), &s.name, false);
                }
            }
        }
    }

    /// `Comp.timeline.Value` (or `Comp.timeline` without a value) as uses.
    fn timeline_use(
        &mut self,
        dom: &str,
        component: &ast::Ident,
        timeline: Option<&ast::Ident>,
        value: Option<&ast::Ident>,
    ) {
        let comp = component.text.clone();
        self.push(Key::Component { domain: dom.into(), name: comp.clone() }, component, false);
        if let Some(t) = timeline {
            let key =
                Key::Timeline { domain: dom.into(), component: comp.clone(), name: t.text.clone() };
            self.push(key, t, false);
        }
        if let Some(v) = value {
            let comp_type = self.type_of(dom, &comp);
            self.push(Key::Value { domain: dom.into(), comp_type, name: v.text.clone() }, v, false);
        }
    }

    fn synchronize(&mut self, dom: &str, s: &ast::Synchronize) {
        for rule in &s.rules {
            self.timeline_use(dom, &s.component, Some(&s.timeline), Some(&rule.trigger.name));
            for st in &rule.body {
                self.statement(dom, rule.span.start, st);
            }
        }
        if s.rules.is_empty() {
            self.timeline_use(dom, &s.component, Some(&s.timeline), None);
        }
    }

    fn statement(&mut self, dom: &str, scope: u32, s: &ast::Statement) {
        match s {
            ast::Statement::Token(t) => {
                let key = Key::Token { file: t.id.span.file, scope, name: t.id.text.clone() };
                self.push(key, &t.id, true);
                self.timeline_use(dom, &t.component, Some(&t.timeline), Some(&t.value.name));
            }
            ast::Statement::Relation(r) => self.relation_use(scope, r),
            ast::Statement::Constraint(_) => {}
        }
    }

    fn relation_use(&mut self, scope: u32, r: &ast::RelationUse) {
        self.push(Key::Relation(RelationLibrary::normalise(&r.name.text)), &r.name, false);
        for tok in r.from.iter().chain(&r.to) {
            let key = Key::Token { file: tok.span.file, scope, name: tok.text.clone() };
            self.push(key, tok, false);
        }
    }

    fn plan(&mut self, p: &ast::Plan) {
        let dom = p.domain.text.as_str();
        self.push(Key::Domain(dom.into()), &p.domain, false);
        let scope = p.span.start;
        for item in &p.items {
            match item {
                ast::PlanItem::Timeline(tl) => {
                    for t in &tl.tokens {
                        let key =
                            Key::Token { file: t.id.span.file, scope, name: t.id.text.clone() };
                        self.push(key, &t.id, true);
                    }
                    let values = tl.tokens.iter().filter_map(|t| t.value.as_ref());
                    let mut first = true;
                    for v in values {
                        let timeline = if first { tl.timeline.as_ref() } else { None };
                        if first {
                            self.timeline_use(dom, &tl.component, timeline, Some(&v.name));
                        } else {
                            let comp_type = self.type_of(dom, &tl.component.text);
                            let key = Key::Value {
                                domain: dom.into(),
                                comp_type,
                                name: v.name.text.clone(),
                            };
                            self.push(key, &v.name, false);
                        }
                        first = false;
                    }
                    if first {
                        self.timeline_use(dom, &tl.component, tl.timeline.as_ref(), None);
                    }
                }
                ast::PlanItem::Relation(r) => self.relation_use(scope, r),
                ast::PlanItem::Horizon(..) => {}
            }
        }
    }
}
