//! Name resolution, types and checks of domains, problems and plans: AST → resolved
//! model ([`hir::DomainHir`]), the resolved domain grounded into [`crate::ir::Domain`]
//! ([`lower_domain`]), PLAN units into [`crate::ir::Plan`] ([`lower_plan`]), and the
//! relation library written in the language itself ([`standard_library`]).
//!
//! [`check_units`] is the driver of `tgac check`: it takes every parsed file of a
//! run, finds each problem's and plan's domain by name, and checks them all.

mod bounds;
mod codes;
mod ground;
pub mod hir;
mod lint;
mod params;
mod plan;
mod plan_resources;
mod problem;
mod relations;
mod resolve;
mod resources;
mod sync;
mod unbound_resources;

use crate::diagnostic::Diagnostic;
use crate::ir::{self, RelationLibrary};
use crate::syntax::ast;
pub use codes::CODES;
pub use ground::lower_domain;
pub use hir::DomainHir;
pub use plan::lower_plan;
pub use problem::check_problem;
pub use relations::{STDLIB_FILE, bundled, standard_library};

/// Resolves and checks a domain. `library` holds the relations visible from
/// outside (the standard library, top-level `RELATION`s); the domain's own
/// `RELATION`s are added to the returned [`DomainHir::library`].
pub fn check_domain(
    domain: &ast::Domain,
    library: &RelationLibrary,
) -> (DomainHir, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let mut lib = library.clone();
    let defs = domain.elements.iter().filter_map(|e| match e {
        ast::DomainElement::Relation(r) => Some(r),
        _ => None,
    });
    relations::define_all(&mut lib, defs, &mut diags);
    let mut hir = resolve::declarations(domain, lib, &mut diags);
    sync::synchronizations(domain, &mut hir, &mut diags);
    lint::warnings(&hir, &mut diags);
    (hir, diags)
}

/// The result of checking all files of a run.
#[derive(Default)]
pub struct Checked {
    pub domains: Vec<DomainHir>,
    pub plans: Vec<ir::Plan>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Parses every file of `sources` and checks them all together: the whole front
/// end of `tgac check`, syntax diagnostics included. Files that are not in the
/// tgac language (e.g. PLATINUm plan text) must not be in `sources`.
pub fn check_sources(sources: &crate::source::SourceMap) -> Checked {
    let mut syntax_diags = Vec::new();
    let parsed: Vec<(&str, ast::File)> = sources
        .files()
        .map(|(id, f)| {
            let (tree, d) = crate::syntax::parse(id, &f.text);
            syntax_diags.extend(d);
            (f.name.as_str(), tree)
        })
        .collect();
    let named: Vec<(&str, &ast::File)> = parsed.iter().map(|(n, f)| (*n, f)).collect();
    let mut checked = check_units(&named);
    syntax_diags.append(&mut checked.diagnostics);
    checked.diagnostics = syntax_diags;
    checked
}

/// Checks every unit of the given files together: `(file name, parsed file)`.
/// Problems and plans find their domain among the domains given (E0216 if absent);
/// `IMPORT`s name a bundled module or one of the given files (E0225).
pub fn check_units(files: &[(&str, &ast::File)]) -> Checked {
    let mut out = Checked::default();
    let (mut lib, d) = standard_library();
    out.diagnostics.extend(d);
    check_imports(files, &mut out.diagnostics);
    let defs = files.iter().flat_map(|(_, f)| &f.items).filter_map(|i| match i {
        ast::Item::Relation(r) => Some(r),
        _ => None,
    });
    relations::define_all(&mut lib, defs, &mut out.diagnostics);
    domains(files, &lib, &mut out);
    for item in files.iter().flat_map(|(_, f)| &f.items) {
        match item {
            ast::Item::Problem(p) => {
                if let Some(hir) =
                    find_domain(&out.domains, &p.domain, "problem", &mut out.diagnostics)
                {
                    let d = check_problem(p, hir);
                    out.diagnostics.extend(d);
                }
            }
            ast::Item::Plan(p) => {
                let hir = find_domain(&out.domains, &p.domain, "plan", &mut out.diagnostics);
                let (plan, d) = lower_plan(p, hir, hir.map_or(&lib, |h| &h.library));
                out.diagnostics.extend(d);
                out.plans.extend(plan);
            }
            _ => {}
        }
    }
    out
}

fn domains(files: &[(&str, &ast::File)], lib: &RelationLibrary, out: &mut Checked) {
    let mut names = resolve::Names::new("domain");
    for item in files.iter().flat_map(|(_, f)| &f.items) {
        if let ast::Item::Domain(d) = item
            && names.add(&d.name, &mut out.diagnostics)
        {
            let (hir, diags) = check_domain(d, lib);
            out.diagnostics.extend(diags);
            out.domains.push(hir);
        }
    }
}

fn find_domain<'a>(
    domains: &'a [DomainHir],
    name: &ast::Ident,
    what: &str,
    diags: &mut Vec<Diagnostic>,
) -> Option<&'a DomainHir> {
    let found = domains.iter().find(|d| d.name == name.text);
    if found.is_none() {
        let given: Vec<&str> = domains.iter().map(|d| d.name.as_str()).collect();
        let help = if given.is_empty() {
            "give the domain's .ddl file on the same command line".to_string()
        } else {
            format!("domains given: {}", given.join(", "))
        };
        diags.push(
            Diagnostic::error(
                "E0216",
                format!("the {what} names domain `{}`, which is not given", name.text),
            )
            .at(name.span, "unknown domain")
            .help(help),
        );
    }
    found
}

fn check_imports(files: &[(&str, &ast::File)], diags: &mut Vec<Diagnostic>) {
    let imports = files.iter().flat_map(|(_, f)| &f.items).flat_map(|i| match i {
        ast::Item::Import(im) => vec![im],
        ast::Item::Domain(d) => d
            .elements
            .iter()
            .filter_map(|e| if let ast::DomainElement::Import(im) = e { Some(im) } else { None })
            .collect(),
        _ => vec![],
    });
    for im in imports {
        let given = files.iter().any(|(name, _)| {
            let stem = name.rsplit('/').next().unwrap_or(name);
            *name == im.target
                || stem == im.target
                || stem.strip_suffix(".ddl") == Some(im.target.as_str())
        });
        if bundled(&im.target).is_none() && !given {
            diags.push(
                Diagnostic::error("E0225", format!("cannot find module `{}`", im.target))
                    .at(im.span, "not a bundled module nor a file of this run")
                    .help("bundled modules: relations; other modules must be given on the command line"),
            );
        }
    }
}

#[cfg(test)]
mod tests;
