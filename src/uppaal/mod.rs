//! UPPAAL-TIGA models in: the XML format (`<nta>`) and XTA text with its `.q`
//! queries, read into a tgac [`Network`](crate::ta::Network) with the queries as
//! tgac plays them; and verifytga's answer layout out.
//!
//! Stages: [`lexer`] (logos) → [`parse`] (recursive descent over declarations,
//! labels and queries, in place in the file) → [`xml`] / [`xta`] (the two container
//! formats, into one [`model::Model`]) → [`elab`] (templates instantiated, arrays,
//! selects and channel arrays expanded, functions run by a symbolic interpreter at
//! load time, or compiled ([`crate::ta::program`]) to run on the state).
//! Anything outside the subset (docs/uppaal.md) is refused with a coded diagnostic
//! at its place.

pub mod answer;
pub mod ast;
pub mod elab;
pub mod lexer;
pub mod model;
pub mod parse;
pub mod xml;
pub mod xta;

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::source::FileId;
pub use answer::{
    Answer, TimeAnswer, answer, answer_forms, answer_in, answer_in_forms, answer_under,
    game_network,
};
pub use elab::{Elaborated, LoadedQuery, TimeQuery};

/// Reads an UPPAAL XML model (`name` names the network) with the queries of its
/// `<queries>`.
pub fn read_xml(file: FileId, name: &str, text: &str) -> Result<Elaborated, Diagnostic> {
    read(file, name, text, None)
}

/// Reads a model in either form (XML when [`is_xml`], else XTA) and, when given, the
/// queries of a `.q` file. verifytga's `verifytga MODEL QUERIES.q`: with an XML model
/// whose `<queries>` hold formulas too, the file's queries are read instead, with the
/// note W0803 when the two differ.
pub fn read(
    file: FileId,
    name: &str,
    text: &str,
    queries: Option<(FileId, &str)>,
) -> Result<Elaborated, Diagnostic> {
    let mut model = if is_xml(text) {
        xml::read_with(file, text, queries.is_none())?
    } else {
        xta::read(file, text)?
    };
    if let Some((qf, qt)) = queries {
        model.queries = xta::read_queries(qf, qt)?;
    }
    let mut out = elab::elaborate(file, name, text, queries, &model)?;
    // The note only when the file says something else (`tgac build --emit xml,q`
    // writes the same queries in both).
    let same = |texts: &Vec<String>| texts.iter().eq(model.queries.iter().map(|q| &q.text));
    if let Some((sp, _)) = model.replaced_queries.as_ref().filter(|(_, t)| !same(t)) {
        out.warnings.push(
            Diagnostic::warning("W0803", "the query file replaces the model's `<queries>`")
                .at(crate::source::Span::new(file, sp.0, sp.1), "these queries are not read")
                .note(
                    "as `verifytga MODEL.xml QUERIES.q` does, the queries come from the file given",
                ),
        );
    }
    Ok(out)
}

/// Reads an XTA model and, when given, its `.q` file.
pub fn read_xta(
    file: FileId,
    name: &str,
    text: &str,
    queries: Option<(FileId, &str)>,
) -> Result<Elaborated, Diagnostic> {
    let mut model = xta::read(file, text)?;
    if let Some((qf, qt)) = queries {
        model.queries = xta::read_queries(qf, qt)?;
    }
    elab::elaborate(file, name, text, queries, &model)
}

/// True when `text` looks like UPPAAL XML (an `<nta>` document).
pub fn is_xml(text: &str) -> bool {
    let t = text.trim_start();
    t.starts_with("<?xml") && t.contains("<nta") || t.starts_with("<nta")
}

/// verifytga's verdict lines for query `n` at `line` of its file.
pub fn verdict_lines(n: usize, line: usize, satisfied: bool) -> String {
    let what = if satisfied { "satisfied" } else { "not satisfied" };
    format!("Verifying property {n} at line {line}\n -- Property is {what}.\n")
}

/// Codes of the UPPAAL reader.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0801",
        title: "syntax error in an UPPAAL model or query",
        explanation: "A declaration, label (guard, invariant, select, synchronisation, \
assignment, parameter) or query of an UPPAAL XML or XTA file does not follow UPPAAL's syntax; the \
message says what was expected. Labels are read in place, so the location points into the file. UPPAAL's quantifiers `forall`, `exists` and `sum` are keywords (as in UPPAAL's own parser): a function, variable, parameter or type cannot be named so, and `sum(...)` is no call.",
    },
    CodeInfo {
        code: "E0802",
        title: "`double` and real numbers are outside the subset",
        explanation: "tgac's networks have bounded integers and booleans only: a `double` \
variable, a decimal constant or a real-valued function (`sqrt`, `exp`, ...) cannot be read.",
    },
    CodeInfo {
        code: "E0803",
        title: "a hybrid clock or a clock rate read by the symbolic semantics",
        explanation: "A `hybrid clock` and the rates `x' == e` of UPPAAL SMC are for statistical \
model checking; UPPAAL's symbolic engine, and tgac, read models that have them and ignore them: a \
rate conjunct of an invariant is dropped, a hybrid clock's resets are dropped. A hybrid clock read \
anywhere else (a guard, an invariant's bound, a value) or a rate outside an invariant's conjunct \
cannot be: clocks of a timed game all advance at rate 1.",
    },
    CodeInfo {
        code: "E0804",
        title: "`random` is outside the subset",
        explanation: "`random(n)` draws a number in UPPAAL SMC; a timed game has no probabilities. \
(Branchpoints are read as nature's choices, probability weights and exponential rates are ignored, \
and statistical queries are answered \"not supported\" one by one, E0826.)",
    },
    CodeInfo {
        code: "E0826",
        title: "a statistical query is not supported by tgac",
        explanation: "`simulate`, `Pr[...]`, `E[...]` and the strategies of UPPAAL Stratego that \
are learnt for an expected value (`strategy S = minE(...)`, `maxE(...)`) belong to statistical model \
checking. tgac reads the model and its other queries, answers those, and prints this query as not \
answered, with this error; the exit status is 1.",
    },
    CodeInfo {
        code: "E0827",
        title: "a symbolic query reads a hybrid clock",
        explanation: "A hybrid clock is for statistical model checking (its rate may change); \
the symbolic semantics does not track it, so a symbolic query (`control:`, `E<>`, `A[]`, ...) may \
not read it, as in UPPAAL. The query is not answered; the model's other queries are.",
    },
    CodeInfo {
        code: "E0828",
        title: "a query under a strategy that tgac does not answer",
        explanation: "`A<> p under S`, `A[] p under S`, `A[ p U q ] under S` and `A[ p W q ] under S` \
are answered on the runs that tgac's strategy for the latest `strategy S = control: ...` before the \
query allows (played against nature). Not answered, with this error: an `E<>`/`E[]` or `control:` \
query under a strategy, a name that no earlier symbolic `strategy S = control: ...` query gives, or \
a strategy query the controller does not win (there is no strategy then). The model's other queries \
are answered.",
    },
    CodeInfo {
        code: "E0805",
        title: "external functions are outside the subset",
        explanation: "Functions `import`ed from a library run outside the model; tgac runs \
functions at load time and needs their bodies.",
    },
    CodeInfo {
        code: "E0806",
        title: "construct outside the subset",
        explanation: "The construct named in the message (string, a struct with a clock field \
as a local or a value in a function run on the state, process priority, partial instantiation, deadlock, a \
channel parameter of a function run on the state, sup/inf/leads-to query, a local clock, ...) is not part of the UPPAAL subset tgac reads (see \
docs/uppaal.md). It is refused rather than misread.",
    },
    CodeInfo {
        code: "E0808",
        title: "a time-optimal query needs a reachability goal",
        explanation: "`control_t*(u, g): A<> p` and `control_t*(u, g): A[ p U q ]` are solved for \
the least worst-case time to the goal (`solver::optimal`). UPPAAL-TIGA's grammar also admits \
`control_t*: A[] p` and `control_t*: A[ p W q ]`, but a safety objective has no goal whose time \
could be minimised: these forms are refused rather than solved as plain safety. Use `control:`.",
    },
    CodeInfo {
        code: "E0810",
        title: "unknown name",
        explanation: "A name in a declaration, label or query is neither declared globally, in \
the template, as a parameter, a select, nor as a local of the function; or a location named in an \
XTA process does not exist.",
    },
    CodeInfo {
        code: "E0811",
        title: "type or value error in an UPPAAL model",
        explanation: "An expression is used where it does not fit: a non-constant array size, \
range or constant, an initial value outside its range, an assignment to a constant, a channel or \
array used as a value, an index of something that is not an array, a select over an unbounded type; \
as in UPPAAL's type checker: structs (and arrays) compared with `==`/`!=` or assigned must have the \
same type, a struct is not a number, a struct field cannot be a channel, and a scalar of a scalar set \
(`scalar[N]`) is only assigned, compared with `==`/`!=` (with one of its set), used as an index of an \
array indexed by its set and passed to a parameter of its set.",
    },
    CodeInfo {
        code: "E0812",
        title: "clock constraint outside the subset",
        explanation: "Guards and invariants are conjunctions; a clock may appear only in an \
atom `x ~ c`, `c ~ x` or `x - y ~ c` with `c` a constant (after parameters and selects are \
substituted) and `~` one of `<`, `<=`, `==`, `>=`, `>`. A clock in a disjunction, a negation, \
arithmetic or compared with a variable cannot be represented by zones of a timed game.",
    },
    CodeInfo {
        code: "E0813",
        title: "invariant is not a conjunction of non-strict upper bounds",
        explanation: "UPPAAL-TIGA accepts invariants `x <= c` and `x - y <= c` only (no strict \
bounds, no lower bounds, no data conditions). Write `x <= c`, and move other conditions to guards.",
    },
    CodeInfo {
        code: "E0814",
        title: "a function cannot be run at load time",
        explanation: "Functions are run at load time by a symbolic interpreter where they can be \
(their effect becomes expressions over the state before the edge), and otherwise compiled and run \
on the state when the edge is taken (a loop whose condition reads the state, recursion, `break`, \
`continue`, a clock reset under a condition on the state). What must be known when the model is \
read cannot be run on a state: a constant's value, an array size, a range, a select's bounds and a \
query are computed at load time, with loops of at most 100000 steps and calls at most 64 deep, \
without recursion or `break`/`continue`.",
    },
    CodeInfo {
        code: "E0815",
        title: "array index out of bounds",
        explanation: "A constant index (after parameters and selects are substituted) is outside \
its array.",
    },
    CodeInfo {
        code: "E0816",
        title: "wrong arguments",
        explanation: "A template instantiation or a function call has a different number of \
arguments than parameters, or an argument is outside the range of its parameter's type.",
    },
    CodeInfo {
        code: "E0817",
        title: "processes cannot be made from the system declarations",
        explanation: "The `system` line names something that is neither an instance nor a \
template, a template named there has a parameter that is not a bounded value (so it cannot be \
instantiated once per value), or no process is instantiated at all.",
    },
    CodeInfo {
        code: "E0818",
        title: "malformed UPPAAL XML",
        explanation: "The file is not well-formed XML, has no `<nta>` element, a template \
without a name or locations, or a transition whose `source`/`target` names no location.",
    },
    CodeInfo {
        code: "E0819",
        title: "query outside the subset",
        explanation: "A query must be `control: A<> p`, `control: A[] p`, `control: A[ p U q ]`, \
`control: A[ p W q ]` (optionally `strategy S = ...`) or a plain `E<> p`, `E[] p`, `A<> p`, \
`A[] p`; its state formula names processes, their locations and variables, clocks and data.",
    },
    CodeInfo {
        code: "E0820",
        title: "clock reset outside the subset",
        explanation: "Clocks are reset to non-negative integers (a reset to a negative constant is \
refused). A reset whose value or condition depends on the state (inside a function's `if` on the \
state, or computed from variables) is made when the edge is taken, by the function run on the \
state; a negative value there is the run-time error E0601. A clock can only be assigned (`x = e`): \
`x += 1` and `x++` on a clock are refused.",
    },
    CodeInfo {
        code: "E0821",
        title: "an edge's updates exchange values (no longer emitted)",
        explanation: "No longer emitted. Updates are run at load time into one expression per \
variable over the state before the edge, then ordered so that each reads the values before the \
edge; when two updates each read what the other writes (an exchange through a function's local), \
no order works, and this code refused the edge. Such an edge is now run on the state when it is \
taken, as UPPAAL runs it.",
    },
    CodeInfo {
        code: "W0801",
        title: "an array index may be out of bounds",
        explanation: "An index that depends on the state (a variable, an expression) is not known \
to stay within its array: its type's range is wider than the array. In a guard or an assignment \
such an index is checked when the edge is taken (the label runs on the state), and out of range \
the solve stops with E0615, as UPPAAL's verification does. In an invariant, a synchronisation \
(`c[i]!`) or a query, tgac reads the element as a chain `i == 0 ? a[0] : ... : a[N-1]`, so out of \
range it gives the last element (and a channel none), where UPPAAL stops with a run-time error: \
this warning says so. Give the index a type within the array's bounds.",
    },
    CodeInfo {
        code: "E0823",
        title: "the time limit of a time-optimal query is not a non-negative constant",
        explanation: "In `control_t*(u, g):` the limit `u` is the time within which the game must \
be won; UPPAAL-TIGA evaluates it once, at the start, so it must be a constant expression (over \
constants) and not negative. The query is satisfied when the least worst-case time to the goal is \
at most `u`.",
    },
    CodeInfo {
        code: "E0824",
        title: "a verifytga flag that tgac does not map",
        explanation: "`tgac solve MODEL.xml` takes verifytga's `-w0` (print the strategy in TIGA's \
text form, after the verdict, on stdout) and `-t0` (print some trace on stderr: the strategy when \
the property holds, nature's counter-play when it does not). verifytga's other strategy formats \
(`-w1` to `-w3`) and its shortest and fastest traces (`-t1`, `-t2`) have no counterpart; `-w` and \
`-t` are for UPPAAL models only (for networks and plans: `--strategy FILE`, `--explain`).",
    },
    CodeInfo {
        code: "W0803",
        title: "a query file replaces the model's `<queries>`",
        explanation: "`tgac solve MODEL.xml --queries FILE` (or a `MODEL.q` beside the model) reads \
the queries of the file, as `verifytga MODEL.xml QUERIES.q` does. When the XML model holds \
formulas in its `<queries>` element as well, those are not read (neither parsed nor answered); the \
note says so. Remove the file, or the `<queries>`, to silence it.",
    },
    CodeInfo {
        code: "W0802",
        title: "the heuristic of a time-optimal query is not used",
        explanation: "In `control_t*(u, g):` the expression `g` is UPPAAL-TIGA's lower bound on \
the time still needed from a state, used to prune its search. tgac computes the exact least \
worst-case time by solving timed games of decreasing bounds and does not prune, so `g` is read \
but not used: for a `g` that is a true lower bound the answer is the same.",
    },
    CodeInfo {
        code: "E0825",
        title: "an edge's selects range over too many values",
        explanation: "tgac expands `select` into one edge per combination of the selected values (UPPAAL-TIGA enumerates them too). An edge whose selects range over more than 100,000 combinations (`select i : int[0, 1000000]`, or two selects of 1,000 values) is refused when the model is read, before any memory is spent on it: narrow the ranges, or replace the select by a variable the edge sets.",
    },
    CodeInfo {
        code: "E0822",
        title: "no queries for an UPPAAL model",
        explanation: "`tgac solve MODEL` (`.xml` or `.xta`) reads its queries from `--queries \
FILE`, else from `MODEL.q` beside it, else (XML) from its `<queries>` element. None was found.",
    },
];
