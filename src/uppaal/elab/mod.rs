//! Elaboration of a parsed UPPAAL model into a tgac [`Network`]: templates are
//! instantiated (explicitly or over their bounded parameter types), arrays are
//! expanded into one variable, clock or channel per element, selects into one edge
//! per value, and functions are run at load time by a symbolic interpreter whose
//! results are expressions over the state before the edge (so a function becomes a
//! list of updates; a condition that depends on the state becomes `c ? a : b`).

mod compile;
mod declarations;
mod evaluate;
mod fold;
mod interpreter;
mod layout;
mod queries;
mod scalars;
mod statements;
mod templates;
mod types;

use crate::diagnostic::Diagnostic;
use crate::source::FileId;
use crate::ta::Network;
use crate::uppaal::model::Model;
use std::collections::HashMap;
use types::{R, Scope};

pub use declarations::{INT_MAX, INT_MIN};
pub use fold::fold;
pub use queries::{LoadedQuery, TimeQuery};
pub use types::{Elab, Place};

/// The result of elaboration: the network (its queries are the model's control
/// objectives) and, per query, how to play it.
pub struct Elaborated {
    pub net: Network,
    pub queries: Vec<LoadedQuery>,
    pub warnings: Vec<Diagnostic>,
}

/// Elaborates the model `m` read from `text` (file `file`), whose queries come from
/// the model or from the query file `query_file` (its id and text).
pub fn elaborate(
    file: FileId,
    name: &str,
    text: &str,
    query_file: Option<(FileId, &str)>,
    m: &Model,
) -> R<Elaborated> {
    scalars::check(file, m)?;
    let mut el = Elab {
        file,
        net: Network { name: name.to_string(), ..Network::default() },
        warnings: Default::default(),
        qualified: HashMap::new(),
        text: text.to_string(),
        functions: Default::default(),
        compiled: Default::default(),
    };
    let mut globals = Scope { map: HashMap::new(), parent: None };
    for d in &m.globals {
        el.declare(d, &mut globals, "")?;
    }
    let global = globals.freeze();
    for inst in el.instances(m, &global)? {
        el.instantiate(&inst, &global)?;
    }
    if el.net.automata.is_empty() {
        return Err(Diagnostic::error("E0817", "the model instantiates no process")
            .at(el.span((0, 0)), "no `system` line names a template")
            .help("end the system declarations with `system P, Q;`"));
    }
    el.net.functions = el.functions.take();
    let mut queries = Vec::new();
    for q in &m.queries {
        // Diagnostics of a query point into its own file, and quote it.
        if el.file != q.file {
            let own = query_file.filter(|(f, _)| *f == q.file).map_or(text, |(_, t)| t);
            (el.file, el.text) = (q.file, own.to_string());
        }
        let mut lq = el.query(q, &global)?;
        if let (None, Some((s, sp))) = (&lq.refused, &q.query.under) {
            lq = el.under(lq, s, *sp, &queries);
        }
        // (a query tgac does not answer is no objective of the network)
        if lq.refused.is_none() {
            el.net.queries.push(lq.query.clone());
        }
        queries.push(lq);
    }
    // (a label read twice, e.g. a query's formula, warns once)
    let mut warnings = el.warnings.into_inner();
    let mut seen = std::collections::HashSet::new();
    warnings.retain(|w| seen.insert((w.code.clone(), w.primary_span(), w.message.clone())));
    Ok(Elaborated { net: el.net, queries, warnings })
}
