//! Loading the inputs of a run, shared by `check`, `convert`, `build` and `solve`.
//!
//! Files are recognised by their content, whatever their name: PLATINUm plan text
//! (first word `horizon`), a JSON network (first character `{`), or the tgac
//! language (`DOMAIN`, `PROBLEM`, `PLAN`, `RELATION`, `IMPORT` units). Language files
//! are parsed and checked together; each plan finds its domain (by the name it
//! gives, or the only domain given) and is checked against it; a PLAN unit whose
//! domain is not given reads it from the `.ddl` beside it ([`super::beside`]).

use super::session::Session;
use crate::diagnostic::Diagnostic;
use crate::ir::{self, RelationLibrary};
use crate::plan;
use crate::sema::{self, DomainHir};
use crate::source::FileId;
use crate::syntax::{self, ast};
use std::path::PathBuf;

/// What a file holds, told from its first word.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    Language,
    Platinum,
    Network,
    /// The CSTNU Tool's GraphML STNU.
    Stnu,
}

pub fn kind_of(text: &str) -> FileKind {
    if plan::is_platinum(text) {
        FileKind::Platinum
    } else if crate::stnu::graphml::is_graphml(text) {
        FileKind::Stnu
    } else if text.trim_start().starts_with('{') {
        FileKind::Network
    } else {
        FileKind::Language
    }
}

/// A plan of the run with what was found of its domain.
pub struct LoadedPlan {
    pub plan: ir::Plan,
    /// Index into [`Loaded::domains`].
    pub domain: Option<usize>,
}

/// Everything a run loaded and checked.
#[derive(Default)]
pub struct Loaded {
    pub hirs: Vec<DomainHir>,
    /// Grounded domains, one per entry of `hirs`; `None` until a plan needs it, or
    /// when grounding failed.
    pub domains: Vec<Option<ir::Domain>>,
    pub plans: Vec<LoadedPlan>,
    /// Files given that hold networks (only `solve` reads them).
    pub networks: Vec<FileId>,
    /// Files given that hold GraphML STNUs (only `solve` reads them).
    pub stnus: Vec<FileId>,
}

/// Reads, parses and checks every file; reports all diagnostics into `session`.
/// A PLAN unit whose domain is not given finds it beside the plan ([`super::beside`]).
pub fn load(paths: &[PathBuf], session: &mut Session) -> Loaded {
    let files = read_all(paths, session);
    let (mut parsed, rest) = parse_language(&files, session);
    let missing = super::beside::add_domains_beside(&mut parsed, session);
    let loaded = load_parsed(parsed, &rest, session);
    super::beside::explain_missing(&mut session.diagnostics, &missing);
    loaded
}

/// Parses the files of the language (`(file, tree)`, diagnostics reported) and
/// returns them apart from the other files.
fn parse_language(
    files: &[FileId],
    session: &mut Session,
) -> (Vec<(FileId, ast::File)>, Vec<FileId>) {
    let (mut parsed, mut rest) = (Vec::new(), Vec::new());
    for &id in files {
        let text = &session.sources.get(id).text;
        if empty_file(id, text).is_none() && kind_of(text) == FileKind::Language {
            let (tree, diags) = syntax::parse(id, text);
            session.report(diags);
            parsed.push((id, tree));
        } else {
            rest.push(id);
        }
    }
    (parsed, rest)
}

/// Parses and checks files already in `session.sources` (what [`load`] does after
/// reading; the fuzzing entry points call it on generated text).
pub fn load_sources(files: &[FileId], session: &mut Session) -> Loaded {
    load_parsed(Vec::new(), files, session)
}

/// [`load_sources`] with language files parsed before, `(file, tree)`, checked
/// first together with `files` (their parse diagnostics are the caller's): the
/// fuzzers parse their companion domain once a process, not once an input.
pub fn load_parsed(
    mut parsed: Vec<(FileId, ast::File)>,
    files: &[FileId],
    session: &mut Session,
) -> Loaded {
    let mut loaded = Loaded::default();
    let mut platinum = Vec::new();
    for &id in files {
        let text = &session.sources.get(id).text;
        if let Some(d) = empty_file(id, text) {
            session.report([d]);
            continue;
        }
        match kind_of(text) {
            FileKind::Platinum => platinum.push(id),
            FileKind::Network => loaded.networks.push(id),
            FileKind::Stnu => loaded.stnus.push(id),
            FileKind::Language => {
                let (tree, diags) = syntax::parse(id, text);
                session.report(diags);
                parsed.push((id, tree));
            }
        }
    }
    let unit_plans = check_language(&parsed, session, &mut loaded);
    loaded.domains = vec![None; loaded.hirs.len()];
    for mut plan in unit_plans {
        session.report(plan::read_timelines(&mut plan));
        add_plan(plan, session, &mut loaded);
    }
    for id in platinum {
        let lib = platinum_library(&loaded);
        let (plan, diags) = plan::read_platinum(id, &session.sources.get(id).text, &lib);
        session.report(diags);
        if let Some(plan) = plan {
            add_plan(plan, session, &mut loaded);
        }
    }
    loaded
}

/// E0007 when `text` holds nothing but white space and comments (`//`, `/* */`).
pub fn empty_file(id: FileId, text: &str) -> Option<Diagnostic> {
    if crate::plan::platinum_lexer::first(text).is_some() {
        return None;
    }
    let what = if text.trim().is_empty() { "is empty" } else { "holds only comments" };
    Some(
        Diagnostic::error("E0007", format!("the file {what}: it holds no domain, problem or plan"))
            .at(crate::source::Span::new(id, 0, 0), "nothing here")
            .help("give a DDL domain, a PDL problem, a tgac PLAN unit, PLATINUm plan text or a JSON network"),
    )
}

fn read_all(paths: &[PathBuf], session: &mut Session) -> Vec<FileId> {
    let mut ids = Vec::new();
    for path in paths {
        ids.extend(super::io::read_source(session, path));
    }
    ids
}

/// Checks the language files together; returns the PLAN units' plans.
fn check_language(
    parsed: &[(FileId, ast::File)],
    session: &mut Session,
    loaded: &mut Loaded,
) -> Vec<ir::Plan> {
    let named: Vec<(&str, &ast::File)> =
        parsed.iter().map(|(id, f)| (session.sources.get(*id).name.as_str(), f)).collect();
    let checked = sema::check_units(&named);
    session.report(checked.diagnostics);
    loaded.hirs = checked.domains;
    checked.plans
}

/// The relations a PLATINUm plan is read with: the only domain's (with its own
/// RELATIONs), else the standard library.
fn platinum_library(loaded: &Loaded) -> RelationLibrary {
    match loaded.hirs.as_slice() {
        [only] => only.library.clone(),
        _ => sema::standard_library().0,
    }
}

fn add_plan(mut plan: ir::Plan, session: &mut Session, loaded: &mut Loaded) {
    let domain = find_domain(&plan, loaded);
    let ground = domain.and_then(|i| ground_domain(i, session, loaded));
    match ground {
        Some(dom) => {
            session.report(plan::derive_resources(&mut plan, dom));
            let mut diags = plan::check(&plan, dom);
            if session.profile_by_game {
                diags.retain(|d| d.code != "E0332" && d.code != "E0333");
            }
            session.report(diags);
        }
        None => session.report(plan::check_alone(&plan)),
    }
    loaded.plans.push(LoadedPlan { plan, domain });
}

/// The plan's domain: the one it names, or the only one given.
fn find_domain(plan: &ir::Plan, loaded: &Loaded) -> Option<usize> {
    if !plan.domain.is_empty() {
        return loaded.hirs.iter().position(|h| h.name == plan.domain);
    }
    (loaded.hirs.len() == 1).then_some(0)
}

/// Grounds domain `i` on first use; its diagnostics are reported once.
fn ground_domain<'a>(
    i: usize,
    session: &mut Session,
    loaded: &'a mut Loaded,
) -> Option<&'a ir::Domain> {
    if loaded.domains[i].is_none() {
        let (dom, diags) = sema::lower_domain(&loaded.hirs[i]);
        session.report(diags);
        loaded.domains[i] = dom;
    }
    loaded.domains[i].as_ref()
}

/// The one plan of a run, with its grounded domain, as `build`, `solve` and `dump`
/// need it. Without `needs_domain` (both encodings lower a plan alone) a plan given with no
/// domain at all has none; a domain that was given must serve the plan. Reports a
/// usage-style diagnostic when there is no plan, several, or no usable domain.
pub fn single_plan(
    loaded: &Loaded,
    needs_domain: bool,
) -> Result<(Option<&ir::Domain>, &LoadedPlan), Diagnostic> {
    let [p] = loaded.plans.as_slice() else {
        return Err(Diagnostic::error(
            "E0005",
            format!("expected exactly one plan among the inputs, found {}", loaded.plans.len()),
        )
        .help(
            "give one domain (.ddl) and one plan (tgac PLAN unit or PLATINUm plan text), or a \
             plan alone",
        ));
    };
    let domain = p.domain.and_then(|i| loaded.domains[i].as_ref());
    if domain.is_none() && (needs_domain || !loaded.hirs.is_empty()) {
        let name =
            if p.plan.name.is_empty() { String::new() } else { format!(" `{}`", p.plan.name) };
        return Err(Diagnostic::error("E0006", format!("the plan{name} has no usable domain"))
            .at(p.plan.origin.span.unwrap_or_default(), "this plan")
            .help(
                "give the domain's .ddl file too (a PLATINUm plan uses the only domain given), \
                 or give the plan alone (its domain is then read from the plan)",
            ));
    }
    Ok((domain, p))
}

/// Reads and parses every file; reports read and syntax errors.
pub fn load_and_parse(files: &[PathBuf], session: &mut Session) -> Vec<(FileId, ast::File)> {
    let mut parsed = Vec::new();
    for path in files {
        if let Some(id) = super::io::read_source(session, path) {
            let (file, diags) = syntax::parse(id, &session.sources.get(id).text);
            session.report(diags);
            parsed.push((id, file));
        }
    }
    parsed
}
