//! One document analysed as `tgac check` analyses the files of a run: the document,
//! with the domains its problems and plans name (the open documents first, then the
//! `.ddl` files beside it on disk), parsed by [`crate::syntax::parse`], checked by
//! [`crate::sema::check_units`], its plans read, grounded and checked by
//! [`crate::plan`], and each plan's temporal network propagated (the tightened
//! bounds that hover shows). PLATINUm plan text, which names no domain, is read
//! with the first domain (open, else beside it) that has a component for each of its
//! timelines, and keeps the reader's lossless tree for the index and the outline.
//! Nothing here is a second parser or checker.

use super::index::Index;
use crate::diagnostic::Diagnostic;
use crate::ir::{self, stn::Tightened};
use crate::plan::platinum_tree::PlanTree;
use crate::sema::{self, DomainHir};
use crate::source::{FileId, SourceMap};
use crate::syntax::{self, ast};
use lsp_types::Url;
use std::path::{Path, PathBuf};

/// A document's text with its address.
#[derive(Clone, Debug)]
pub struct Doc {
    pub uri: Url,
    pub text: String,
}

/// How the server reads what the editor has not opened: the files of a directory.
/// The command line implements it on the file system; tests in memory.
pub trait Disk {
    fn read(&self, path: &Path) -> Option<String>;
    /// The `.ddl` files of a directory.
    fn ddl_files(&self, dir: &Path) -> Vec<PathBuf>;
}

/// A plan of the analysis with its domain and its propagated network.
pub struct PlanInfo {
    pub plan: ir::Plan,
    /// Index into [`Analysis::hirs`].
    pub domain: Option<usize>,
    /// The tokens' bounds in the plan's tightened network (`None`: inconsistent,
    /// or the plan failed its checks).
    pub tightened: Option<Tightened>,
}

/// Everything known about one document: file 0 is the document, the other files
/// are the domains it needed.
pub struct Analysis {
    pub sources: SourceMap,
    pub uris: Vec<Url>,
    /// The syntax tree of each file (`None` for PLATINUm plan text).
    pub trees: Vec<Option<ast::File>>,
    /// Every diagnostic of the run, in every file.
    pub diagnostics: Vec<Diagnostic>,
    pub hirs: Vec<DomainHir>,
    pub domains: Vec<Option<ir::Domain>>,
    pub plans: Vec<PlanInfo>,
    pub index: Index,
    /// The lossless tree of the document when it is PLATINUm plan text.
    pub platinum: Option<PlanTree>,
}

impl Analysis {
    /// The document's own file.
    pub const DOC: FileId = FileId(0);

    /// The diagnostics whose primary span lies in the document (those without a
    /// span too: they are about the run).
    pub fn doc_diagnostics(&self) -> impl Iterator<Item = &Diagnostic> {
        self.diagnostics.iter().filter(|d| d.primary_span().is_none_or(|s| s.file == Self::DOC))
    }

    pub fn text(&self, file: FileId) -> &str {
        &self.sources.get(file).text
    }

    pub fn file_of(&self, uri: &Url) -> Option<FileId> {
        self.uris.iter().position(|u| u == uri).map(|i| FileId(i as u32))
    }
}

/// Analyses `doc` with the domains it names, found among `open` (the documents
/// the editor holds) or beside it on `disk`.
pub fn analyse(doc: &Doc, open: &[Doc], disk: &dyn Disk) -> Analysis {
    let mut sources = SourceMap::new();
    let mut uris = vec![doc.uri.clone()];
    sources.add(doc.uri.path(), doc.text.clone());
    let mut diagnostics = Vec::new();
    let mut trees = vec![parse_file(FileId(0), &doc.text, &mut diagnostics)];
    let needed = match &trees[0] {
        Some(tree) => needed_domains(tree, doc, open, disk),
        None => platinum_domain(doc, open, disk).into_iter().collect(),
    };
    for (uri, text) in needed {
        let id = sources.add(uri.path(), text);
        trees.push(parse_file(id, &sources.get(id).text, &mut diagnostics));
        uris.push(uri);
    }
    let mut a = Analysis {
        sources,
        uris,
        trees,
        diagnostics,
        hirs: Vec::new(),
        domains: Vec::new(),
        plans: Vec::new(),
        index: Index::default(),
        platinum: None,
    };
    check(&mut a);
    a.index = Index::build(&a.trees);
    if let Some(tree) = &a.platinum {
        let domain = a.trees.iter().flatten().flat_map(|t| &t.items).find_map(|i| match i {
            ast::Item::Domain(d) => Some(d),
            _ => None,
        });
        let found = super::platinum::occurrences(tree, a.text(Analysis::DOC), domain);
        a.index.occurrences.extend(found);
    }
    a
}

fn parse_file(id: FileId, text: &str, diags: &mut Vec<Diagnostic>) -> Option<ast::File> {
    if crate::plan::is_platinum(text) {
        return None;
    }
    let (tree, d) = syntax::parse(id, text);
    diags.extend(d);
    Some(tree)
}

/// The domains the units of `tree` name and do not declare, as `(uri, text)`.
fn needed_domains(
    tree: &ast::File,
    doc: &Doc,
    open: &[Doc],
    disk: &dyn Disk,
) -> Vec<(Url, String)> {
    let declared: Vec<&str> = domains_of(tree);
    let mut wanted: Vec<&str> = tree
        .items
        .iter()
        .filter_map(|i| match i {
            ast::Item::Problem(p) => Some(p.domain.text.as_str()),
            ast::Item::Plan(p) => Some(p.domain.text.as_str()),
            _ => None,
        })
        .filter(|n| !declared.contains(n))
        .collect();
    wanted.dedup();
    let mut found = Vec::new();
    for name in wanted {
        if let Some(d) = open.iter().find(|d| d.uri != doc.uri && declares(&d.text, name)) {
            found.push((d.uri.clone(), d.text.clone()));
            continue;
        }
        let Some(dir) = doc.uri.to_file_path().ok().and_then(|p| p.parent().map(Path::to_path_buf))
        else {
            continue;
        };
        let beside = disk.ddl_files(&dir).into_iter().find_map(|p| {
            let text = disk.read(&p)?;
            let uri = Url::from_file_path(&p).ok()?;
            (uri != doc.uri && declares(&text, name)).then_some((uri, text))
        });
        found.extend(beside);
    }
    found
}

/// The domain of a PLATINUm plan, as `(uri, text)`: the first open document, else
/// the first `.ddl` file beside the plan, whose domain has a component (or a
/// timeline) for each timeline the plan names.
fn platinum_domain(doc: &Doc, open: &[Doc], disk: &dyn Disk) -> Option<(Url, String)> {
    let names = super::platinum::timeline_names(&doc.text);
    if names.is_empty() {
        return None;
    }
    let fits = |text: &str| {
        text.contains("DOMAIN")
            && super::platinum::covers(&syntax::parse(FileId(0), text).0, &names)
    };
    if let Some(d) = open.iter().find(|d| d.uri != doc.uri && fits(&d.text)) {
        return Some((d.uri.clone(), d.text.clone()));
    }
    let dir = doc.uri.to_file_path().ok()?.parent()?.to_path_buf();
    disk.ddl_files(&dir).into_iter().find_map(|p| {
        let text = disk.read(&p)?;
        let uri = Url::from_file_path(&p).ok()?;
        (uri != doc.uri && fits(&text)).then_some((uri, text))
    })
}

fn domains_of(tree: &ast::File) -> Vec<&str> {
    tree.items
        .iter()
        .filter_map(
            |i| if let ast::Item::Domain(d) = i { Some(d.name.text.as_str()) } else { None },
        )
        .collect()
}

/// Does `text` declare `DOMAIN name`? (A cheap look first, then the parser's word.)
fn declares(text: &str, name: &str) -> bool {
    text.contains(name) && domains_of(&syntax::parse(FileId(0), text).0).contains(&name)
}

/// The checks of `tgac check` on the parsed files (see `cli::load`).
fn check(a: &mut Analysis) {
    let named: Vec<(&str, &ast::File)> = a
        .trees
        .iter()
        .enumerate()
        .filter_map(|(i, t)| Some((a.sources.get(FileId(i as u32)).name.as_str(), t.as_ref()?)))
        .collect();
    let checked = sema::check_units(&named);
    a.diagnostics.extend(checked.diagnostics);
    a.hirs = checked.domains;
    a.domains = vec![None; a.hirs.len()];
    for mut plan in checked.plans {
        a.diagnostics.extend(crate::plan::read_timelines(&mut plan));
        add_plan(a, plan);
    }
    if a.trees[0].is_none() {
        let lib = match a.hirs.as_slice() {
            [only] => only.library.clone(),
            _ => sema::standard_library().0,
        };
        let text = a.text(Analysis::DOC);
        let (plan, tree, diags) = crate::plan::read_platinum_tree(Analysis::DOC, text, &lib);
        a.diagnostics.extend(diags);
        a.platinum = Some(tree);
        if let Some(plan) = plan {
            add_plan(a, plan);
        }
    }
}

fn add_plan(a: &mut Analysis, mut plan: ir::Plan) {
    let domain = if plan.domain.is_empty() {
        (a.hirs.len() == 1).then_some(0)
    } else {
        a.hirs.iter().position(|h| h.name == plan.domain)
    };
    if let Some(i) = domain
        && a.domains[i].is_none()
    {
        let (dom, diags) = sema::lower_domain(&a.hirs[i]);
        a.diagnostics.extend(diags);
        a.domains[i] = dom;
    }
    let ground = domain.and_then(|i| a.domains[i].as_ref());
    let diags = match ground {
        Some(dom) => {
            let mut diags = crate::plan::derive_resources(&mut plan, dom);
            diags.extend(crate::plan::check(&plan, dom));
            diags
        }
        None => crate::plan::check_alone(&plan),
    };
    let failed = crate::diagnostic::has_errors(&diags);
    a.diagnostics.extend(diags);
    let tightened = (!failed).then(|| tighten(&plan, ground)).flatten();
    a.plans.push(PlanInfo { plan, domain, tightened });
}

/// The plan's temporal network propagated, as `tgac dump --stage ir` shows it.
fn tighten(plan: &ir::Plan, domain: Option<&ir::Domain>) -> Option<Tightened> {
    let resolved = domain.and_then(|d| crate::plan::resolve(plan, d).0);
    ir::stn::Stn::from_plan(plan, resolved.as_ref(), domain).propagate().ok()
}
