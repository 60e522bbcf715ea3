//! Structure-aware inputs for the `shapes` fuzz target: a small model of a domain
//! and of a flexible plan on it, derived with `arbitrary` from the fuzzer's bytes
//! and printed back as DDL.3, as a tgac PLAN unit and as PLATINUm plan text. The
//! printed files are well formed most of the time, so the fuzzer spends its
//! inputs in the checks, the grounding and the lowering rather than the parser;
//! numbers range over the extremes (0, huge, negative, +INF).

use arbitrary::Arbitrary;
use std::fmt::Write;

/// A domain with state variables and synchronizations, and a plan on it.
#[derive(Arbitrary, Debug)]
pub struct Shape {
    horizon: Num,
    param: Option<(Num, Num)>,
    vars: Vec<Var>,
    syncs: Vec<Sync>,
    timelines: Vec<Timeline>,
    relations: Vec<Relation>,
    observations: Vec<Timeline>,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Num {
    Small(u8),
    Medium(u16),
    Huge(u64),
    Negative(i32),
    Inf,
}

#[derive(Arbitrary, Debug)]
struct Var {
    label: Label,
    values: Vec<Value>,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Label {
    Functional,
    Internal,
    External,
    Uncontrollable,
}

#[derive(Arbitrary, Debug)]
struct Value {
    nature: bool,
    has_param: bool,
    duration: (Num, Num),
    meets: Vec<u8>,
}

#[derive(Arbitrary, Debug)]
struct Sync {
    var: u8,
    value: u8,
    targets: Vec<(u8, u8, Rel)>,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Rel {
    Meets,
    Before(Num, Num),
    During(Num, Num, Num, Num),
    Contains(Num, Num, Num, Num),
    Equals,
    StartStart(Num, Num),
    EndEnd(Num, Num),
}

#[derive(Arbitrary, Debug)]
struct Timeline {
    var: u8,
    tokens: Vec<Token>,
}

#[derive(Arbitrary, Debug)]
struct Token {
    value: u8,
    nature: bool,
    arg: Num,
    end: (Num, Num),
    duration: (Num, Num),
}

#[derive(Arbitrary, Debug)]
struct Relation {
    from: (u8, u8),
    rel: Rel,
    to: (u8, u8),
}

impl Num {
    fn ddl(self) -> String {
        match self {
            Num::Small(n) => n.to_string(),
            Num::Medium(n) => n.to_string(),
            Num::Huge(n) => n.to_string(),
            Num::Negative(n) => n.to_string(),
            Num::Inf => "+INF".into(),
        }
    }

    fn platinum(self) -> String {
        match self {
            Num::Inf => "infty".into(),
            n => n.ddl(),
        }
    }
}

fn bound(a: Num, b: Num) -> String {
    format!("[{}, {}]", a.ddl(), b.ddl())
}

impl Rel {
    fn ddl(self) -> String {
        match self {
            Rel::Meets => "MEETS".into(),
            Rel::Equals => "EQUALS".into(),
            Rel::Before(a, b) => format!("BEFORE {}", bound(a, b)),
            Rel::StartStart(a, b) => format!("START-START {}", bound(a, b)),
            Rel::EndEnd(a, b) => format!("END-END {}", bound(a, b)),
            Rel::During(a, b, c, d) => format!("DURING {} {}", bound(a, b), bound(c, d)),
            Rel::Contains(a, b, c, d) => format!("CONTAINS {} {}", bound(a, b), bound(c, d)),
        }
    }

    fn platinum(self) -> String {
        let b = |a: Num, b: Num| format!("[{}, {}]", a.platinum(), b.platinum());
        match self {
            Rel::Meets => "MEETS".into(),
            Rel::Equals => "EQUALS".into(),
            Rel::Before(x, y) => format!("BEFORE {}", b(x, y)),
            Rel::StartStart(x, y) => format!("START-START {}", b(x, y)),
            Rel::EndEnd(x, y) => format!("END-END {}", b(x, y)),
            Rel::During(w, x, y, z) => format!("DURING {} {}", b(w, x), b(y, z)),
            Rel::Contains(w, x, y, z) => format!("CONTAINS {} {}", b(w, x), b(y, z)),
        }
    }
}

impl Shape {
    /// The domain (DDL.3), the plan as a tgac PLAN unit, the plan as PLATINUm text.
    pub fn print(&self) -> (String, String, String) {
        (self.ddl(), self.unit(), self.platinum())
    }

    fn value_count(&self, var: usize) -> usize {
        self.vars.get(var).map_or(1, |v| v.values.len().max(1))
    }

    /// `(var index, value index)` of raw picks, wrapped into the model.
    fn pick(&self, var: u8, value: u8) -> (usize, usize) {
        let v = var as usize % self.vars.len().max(1);
        (v, value as usize % self.value_count(v))
    }

    fn has_param(&self, var: usize, value: usize) -> bool {
        self.param.is_some()
            && self.vars.get(var).and_then(|v| v.values.get(value)).is_some_and(|v| v.has_param)
    }

    fn value_decl(&self, var: usize, value: usize, arg: &str) -> String {
        if self.has_param(var, value) { format!("V{value}({arg})") } else { format!("V{value}()") }
    }

    fn ddl(&self) -> String {
        let mut s = String::from("DOMAIN Shape {\n");
        let _ =
            writeln!(s, "    TEMPORAL_MODULE temporal_module = [0, {0}], {0};", self.horizon.ddl());
        if let Some((lo, hi)) = self.param {
            let _ = writeln!(s, "    PAR_TYPE NumericParameterType p = {};", bound(lo, hi));
        }
        for (i, var) in self.vars.iter().enumerate() {
            let decls: Vec<String> = (0..var.values.len().max(1))
                .map(|j| {
                    let nature = var.values.get(j).is_some_and(|v| v.nature);
                    format!("{}{}", if nature { "<u> " } else { "" }, self.value_decl(i, j, "p"))
                })
                .collect();
            let _ =
                writeln!(s, "    COMP_TYPE SingletonStateVariable T{i} ({}) {{", decls.join(", "));
            for (j, value) in var.values.iter().enumerate() {
                let (lo, hi) = value.duration;
                let _ = writeln!(
                    s,
                    "        VALUE {} {} MEETS {{",
                    self.value_decl(i, j, "?x"),
                    bound(lo, hi)
                );
                for &m in &value.meets {
                    let k = m as usize % var.values.len();
                    let _ = writeln!(s, "            {};", self.value_decl(i, k, "?y"));
                }
                s.push_str("        }\n");
            }
            s.push_str("    }\n");
            let label = match var.label {
                Label::Functional => "functional",
                Label::Internal => "trex_internal",
                Label::External => "external",
                Label::Uncontrollable => "uncontrollable",
            };
            let _ = writeln!(s, "    COMPONENT C{i} {{FLEXIBLE c{i}({label})}} : T{i};");
        }
        for sync in &self.syncs {
            let (v, j) = self.pick(sync.var, sync.value);
            let _ = writeln!(
                s,
                "    SYNCHRONIZE C{v}.c{v} {{\n        VALUE {} {{",
                self.value_decl(v, j, "?x")
            );
            for (n, &(tv, tj, rel)) in sync.targets.iter().enumerate() {
                let (tv, tj) = self.pick(tv, tj);
                let _ =
                    writeln!(s, "            cd{n} C{tv}.c{tv}.{};", self.value_decl(tv, tj, "?z"));
                let _ = writeln!(s, "            {} cd{n};", rel.ddl());
            }
            s.push_str("        }\n    }\n");
        }
        s.push_str("}\n");
        s
    }

    fn token_name(t: usize, k: usize) -> String {
        format!("t{t}_{k}")
    }

    fn unit(&self) -> String {
        let mut s = format!("PLAN shape (DOMAIN Shape) {{\n    HORIZON {};\n", self.horizon.ddl());
        for (t, tl) in self.timelines.iter().enumerate() {
            let (v, _) = self.pick(tl.var, 0);
            let _ = writeln!(s, "    TIMELINE C{v}.c{v} {{");
            for (k, tok) in tl.tokens.iter().enumerate() {
                let (_, j) = self.pick(tl.var, tok.value);
                let _ = writeln!(
                    s,
                    "        TOKEN {} {}{} END {} DURATION {};",
                    Self::token_name(t, k),
                    if tok.nature { "<u> " } else { "" },
                    self.value_decl(v, j, &tok.arg.ddl()),
                    bound(tok.end.0, tok.end.1),
                    bound(tok.duration.0, tok.duration.1)
                );
            }
            s.push_str("    }\n");
        }
        for r in &self.relations {
            if let (Some(a), Some(b)) = (self.token_of(r.from), self.token_of(r.to)) {
                let _ = writeln!(
                    s,
                    "    {} {} {};",
                    Self::token_name(a.0, a.1),
                    r.rel.ddl(),
                    Self::token_name(b.0, b.1)
                );
            }
        }
        s.push_str("}\n");
        s
    }

    fn token_of(&self, (t, k): (u8, u8)) -> Option<(usize, usize)> {
        let t = t as usize % self.timelines.len().max(1);
        let n = self.timelines.get(t)?.tokens.len();
        (n > 0).then(|| (t, k as usize % n))
    }

    fn platinum_timelines(&self, s: &mut String, timelines: &[Timeline], base: usize) {
        s.push_str("    timelines {\n");
        for (t, tl) in timelines.iter().enumerate() {
            let (v, _) = self.pick(tl.var, 0);
            let _ = writeln!(s, "        C{v} {{");
            for (k, tok) in tl.tokens.iter().enumerate() {
                let (_, j) = self.pick(tl.var, tok.value);
                let arg = if self.has_param(v, j) {
                    format!("-{}", tok.arg.platinum())
                } else {
                    String::new()
                };
                let _ = writeln!(
                    s,
                    "            token {} {}{{ V{j}{arg} [{}, {}] [{}, {}] }}",
                    base + t * 1000 + k,
                    if tok.nature { "uncontrollable " } else { "" },
                    tok.end.0.platinum(),
                    tok.end.1.platinum(),
                    tok.duration.0.platinum(),
                    tok.duration.1.platinum()
                );
            }
            s.push_str("        }\n");
        }
        s.push_str("    }\n");
    }

    fn platinum(&self) -> String {
        let mut s = format!("horizon = {}\nplan {{\n", self.horizon.platinum());
        self.platinum_timelines(&mut s, &self.timelines, 0);
        s.push_str("    relations {\n");
        for r in &self.relations {
            if let (Some(a), Some(b)) = (self.token_of(r.from), self.token_of(r.to)) {
                let va = self.pick(self.timelines[a.0].var, 0).0;
                let vb = self.pick(self.timelines[b.0].var, 0).0;
                let _ = writeln!(
                    s,
                    "        C{va} {} {} C{vb} {}",
                    a.0 * 1000 + a.1,
                    r.rel.platinum(),
                    b.0 * 1000 + b.1
                );
            }
        }
        s.push_str("    }\n}\n");
        if !self.observations.is_empty() {
            s.push_str("observation {\n");
            self.platinum_timelines(&mut s, &self.observations, 500_000);
            s.push_str("}\n");
        }
        s
    }
}
