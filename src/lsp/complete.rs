//! Completion in context, from the checker's resolved domains: after `Comp.` the
//! component's timelines, after `Comp.timeline.` the values of its type; in a
//! type's transitions, after `VALUE` in a synchronization and in a plan's timeline
//! the values that fit there; in bodies, problems and plans the components, token
//! variables and relation names; and the keywords of the construct the cursor is in.

use super::analysis::Analysis;
use super::index::Key;
use crate::sema::DomainHir;
use crate::syntax::ast;
use lsp_types::{CompletionItem, CompletionItemKind};

const FILE_KEYWORDS: &[&str] = &["DOMAIN", "PROBLEM", "PLAN", "RELATION", "IMPORT"];
const DOMAIN_KEYWORDS: &[&str] = &[
    "TEMPORAL_MODULE",
    "PAR_TYPE",
    "NumericParameterType",
    "EnumerationParameterType",
    "COMP_TYPE",
    "SingletonStateVariable",
    "SimpleGroundStateVariable",
    "RenewableResource",
    "ConsumableResource",
    "COMPONENT",
    "FLEXIBLE",
    "SYNCHRONIZE",
    "RELATION",
    "IMPORT",
];
const TYPE_KEYWORDS: &[&str] = &["VALUE", "MEETS"];
const SYNC_KEYWORDS: &[&str] = &["VALUE"];
const PLAN_KEYWORDS: &[&str] =
    &["HORIZON", "TIMELINE", "OBSERVATION", "TOKEN", "END", "DURATION", "UNALLOCATED"];
const PROBLEM_KEYWORDS: &[&str] = &["AT"];

/// Where the cursor stands, as far as completion cares.
enum Place<'a> {
    /// In `COMP_TYPE ... { ... }` of a domain.
    Transitions(&'a ast::Domain, &'a ast::CompType),
    /// In `SYNCHRONIZE C.t { ... }`: `scope` is the rule it is in, if any.
    Sync(&'a ast::Domain, &'a ast::Synchronize, Option<u32>),
    Domain(&'a ast::Domain),
    Problem(&'a ast::Problem),
    PlanTimeline(&'a ast::Plan, &'a ast::PlanTimeline),
    Plan(&'a ast::Plan),
    Top,
}

/// The completions at `offset` of the document.
pub fn complete(a: &Analysis, offset: usize) -> Vec<CompletionItem> {
    let text = a.text(Analysis::DOC);
    let offset = offset.min(text.len());
    let start = text[..offset]
        .rfind(|c: char| !(c.is_alphanumeric() || matches!(c, '_' | '-' | '@')))
        .map_or(0, |i| i + 1);
    let before = &text[..start];
    if let Some(path) = before.strip_suffix('.') {
        return qualified(a, path);
    }
    let prev =
        before.trim_end().rsplit(|c: char| c.is_whitespace() || c == '>').next().unwrap_or("");
    let place = a.trees[0].as_ref().map_or(Place::Top, |t| place(t, offset as u32));
    contextual(a, &place, prev, offset as u32)
}

fn item(label: &str, kind: CompletionItemKind, detail: String) -> CompletionItem {
    CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail: (!detail.is_empty()).then_some(detail),
        ..Default::default()
    }
}

fn keywords(words: &[&str]) -> Vec<CompletionItem> {
    words.iter().map(|w| item(w, CompletionItemKind::KEYWORD, String::new())).collect()
}

/// After `A.` (timelines of component A) or `A.b.` (values of A's type).
fn qualified(a: &Analysis, path: &str) -> Vec<CompletionItem> {
    let tail = path
        .rsplit(|c: char| c.is_whitespace() || matches!(c, '(' | '{' | ';'))
        .next()
        .unwrap_or("");
    let parts: Vec<&str> = tail.split('.').collect();
    let mut out = Vec::new();
    for hir in &a.hirs {
        let Some(c) = hir.find_component(parts[0]) else { continue };
        match parts.len() {
            1 => {
                for t in &hir.components[c].timelines {
                    out.push(item(
                        &t.name,
                        CompletionItemKind::FIELD,
                        format!("{} timeline", t.kind),
                    ));
                }
            }
            2 => out.extend(values_of(hir, &hir.comp_types[hir.components[c].type_id].name)),
            _ => {}
        }
    }
    out
}

fn values_of(hir: &DomainHir, comp_type: &str) -> Vec<CompletionItem> {
    let Some(ct) = hir.comp_types.iter().find(|c| c.name == comp_type) else { return Vec::new() };
    ct.values
        .iter()
        .map(|v| {
            let params: Vec<&str> =
                v.params.iter().map(|&p| hir.par_types[p].name.as_str()).collect();
            let detail = format!("{}({}) {}", ct.name, params.join(", "), v.duration);
            item(&v.name, CompletionItemKind::ENUM_MEMBER, detail)
        })
        .collect()
}

fn hir_named<'a>(a: &'a Analysis, name: &str) -> Option<&'a DomainHir> {
    a.hirs.iter().find(|h| h.name == name)
}

fn type_of<'a>(hir: &'a DomainHir, component: &str) -> Option<&'a str> {
    hir.find_component(component).map(|c| hir.comp_types[hir.components[c].type_id].name.as_str())
}

fn components(hir: &DomainHir) -> Vec<CompletionItem> {
    hir.components
        .iter()
        .map(|c| {
            let ty = &hir.comp_types[c.type_id].name;
            item(&c.name, CompletionItemKind::MODULE, format!("COMPONENT : {ty}"))
        })
        .collect()
}

fn relations(a: &Analysis) -> Vec<CompletionItem> {
    let lib =
        a.hirs.first().map_or_else(|| crate::sema::standard_library().0, |h| h.library.clone());
    lib.iter().map(|r| item(&r.name, CompletionItemKind::OPERATOR, "relation".into())).collect()
}

/// The token variables declared in `scope`.
fn tokens(a: &Analysis, scope: u32) -> Vec<CompletionItem> {
    let mut out: Vec<CompletionItem> = Vec::new();
    for o in &a.index.occurrences {
        if let Key::Token { file, scope: s, name } = &o.key
            && o.decl
            && *s == scope
            && *file == Analysis::DOC
            && out.iter().all(|i| &i.label != name)
        {
            out.push(item(name, CompletionItemKind::VARIABLE, "token".into()));
        }
    }
    out
}

fn contextual(a: &Analysis, place: &Place, prev: &str, _offset: u32) -> Vec<CompletionItem> {
    let mut out = Vec::new();
    match place {
        Place::Transitions(d, ct) => {
            if let Some(hir) = hir_named(a, &d.name.text) {
                out.extend(values_of(hir, &ct.name.text));
            }
            out.extend(keywords(TYPE_KEYWORDS));
        }
        Place::Sync(d, s, scope) => {
            let hir = hir_named(a, &d.name.text);
            if prev == "VALUE" || scope.is_none() {
                if let Some((hir, ty)) = hir.and_then(|h| Some((h, type_of(h, &s.component.text)?)))
                {
                    out.extend(values_of(hir, ty));
                }
                out.extend(keywords(SYNC_KEYWORDS));
            } else {
                out.extend(hir.map(components).unwrap_or_default());
                out.extend(tokens(a, scope.unwrap_or_default()));
                out.extend(relations(a));
            }
        }
        Place::Domain(d) => {
            out.extend(keywords(DOMAIN_KEYWORDS));
            if let Some(hir) = hir_named(a, &d.name.text) {
                out.extend(components(hir));
                let types = hir
                    .comp_types
                    .iter()
                    .map(|c| item(&c.name, CompletionItemKind::CLASS, "COMP_TYPE".into()));
                out.extend(types);
            }
        }
        Place::Problem(p) => {
            out.extend(hir_named(a, &p.domain.text).map(components).unwrap_or_default());
            out.extend(tokens(a, p.span.start));
            out.extend(relations(a));
            out.extend(keywords(PROBLEM_KEYWORDS));
        }
        Place::PlanTimeline(p, tl) => {
            let hir = hir_named(a, &p.domain.text);
            if let Some((hir, ty)) = hir.and_then(|h| Some((h, type_of(h, &tl.component.text)?))) {
                out.extend(values_of(hir, ty));
            }
            out.extend(keywords(PLAN_KEYWORDS));
        }
        Place::Plan(p) => {
            out.extend(tokens(a, p.span.start));
            out.extend(relations(a));
            out.extend(hir_named(a, &p.domain.text).map(components).unwrap_or_default());
            out.extend(keywords(PLAN_KEYWORDS));
        }
        Place::Top => out.extend(keywords(FILE_KEYWORDS)),
    }
    out
}

fn inside(span: crate::source::Span, at: u32) -> bool {
    span.start < at && at <= span.end
}

fn place(tree: &ast::File, at: u32) -> Place<'_> {
    for item in &tree.items {
        match item {
            ast::Item::Domain(d) if inside(d.span, at) => return domain_place(d, at),
            ast::Item::Problem(p) if inside(p.span, at) => return Place::Problem(p),
            ast::Item::Plan(p) if inside(p.span, at) => {
                for i in &p.items {
                    if let ast::PlanItem::Timeline(tl) = i
                        && inside(tl.span, at)
                    {
                        return Place::PlanTimeline(p, tl);
                    }
                }
                return Place::Plan(p);
            }
            _ => {}
        }
    }
    Place::Top
}

fn domain_place(d: &ast::Domain, at: u32) -> Place<'_> {
    for e in &d.elements {
        match e {
            ast::DomainElement::CompType(ct) if inside(ct.span, at) => {
                return Place::Transitions(d, ct);
            }
            ast::DomainElement::Synchronize(s) if inside(s.span, at) => {
                let rule = s.rules.iter().find(|r| inside(r.span, at) && at > r.trigger.span.end);
                return Place::Sync(d, s, rule.map(|r| r.span.start));
            }
            _ => {}
        }
    }
    Place::Domain(d)
}
