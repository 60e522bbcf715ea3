//! The registry of diagnostic codes, gathered at the top of the pipeline: each
//! stage keeps its `CODES` table beside the code that raises them (the type,
//! [`CodeInfo`], lives in the leaf `diagnostic`); this module joins them for
//! `tgac explain` and for the tests that every code raised is explained. The codes
//! of the command line itself (E00xx) are listed here.

use crate::diagnostic::CodeInfo;

/// Codes of the command line itself.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0001",
        title: "cannot read input file",
        explanation: "A file named on the command line could not be read (missing, or not \
                      readable). Check the path. (A file that is not UTF-8 is read all the same, \
                      with W0001.)",
    },
    CodeInfo {
        code: "W0001",
        title: "input file is not UTF-8",
        explanation: "tgac reads its inputs as UTF-8. The bytes that are not part of valid \
                      UTF-8 (a file saved in Latin-1, Windows-1252 or Mac Roman, as some \
                      PLATINUm domains are) are read in one of two single-byte encodings, and \
                      the warning says which: Mac Roman when one of them is in 0x80-0x9F \
                      (control characters in Latin-1, letters in Mac Roman) or is 0xCA between \
                      tokens (Mac Roman's no-break space, which the lexers skip as white \
                      space); otherwise Latin-1, each byte the character of its value (0xE8 is \
                      `è`), as PLATINUm reads its files. The warning points at the first such \
                      byte and counts them; save the file as UTF-8 to silence it.",
    },
    CodeInfo {
        code: "E0002",
        title: "cannot write output file",
        explanation: "An output could not be written. tgac writes every output to a temporary file \
                      beside the target and renames it, so an existing file is never left half \
                      written. Check that the directory exists and is writable.",
    },
    CodeInfo {
        code: "E0003",
        title: "refusing to overwrite an input",
        explanation: "An output path names one of the input files. tgac never overwrites its inputs; \
                      choose another output path.",
    },
    CodeInfo {
        code: "E0004",
        title: "file kind not recognised",
        explanation: "tgac recognises files by their content: a DDL domain starts with DOMAIN, a \
                      PDL problem with PROBLEM, a tgac plan with PLAN, a PLATINUm plan with \
                      `horizon =`, a network with a JSON object. This file is none of these.",
    },
    CodeInfo {
        code: "E0005",
        title: "expected exactly one plan",
        explanation: "`tgac build`, `tgac solve` and `tgac dump --stage ta` work on one plan: \
                      give one domain (.ddl) and one plan, either a tgac PLAN unit or PLATINUm plan \
                      text, or a plan alone (either encoding: the paper's reads the domain it \
                      needs from the plan, `--encoding plan2tiga` needs none).",
    },
    CodeInfo {
        code: "E0006",
        title: "a plan without a usable domain",
        explanation: "A domain was given but it does not serve the plan: a PLAN unit names its \
                      domain and that one was not given (or did not ground into state \
                      variables), or several domains were given for a PLATINUm plan, which \
                      names none and uses the only domain given. Give the right domain's .ddl \
                      file and fix the errors reported on it, or give the plan alone: both \
                      encodings lower a plan given with no domain at all (the paper's over the \
                      domain the plan implies, see docs/encoding.md).",
    },
    CodeInfo {
        code: "E0007",
        title: "a file that holds nothing",
        explanation: "A file given on the command line is empty or holds only white space and \
                      comments, so it holds no domain, problem or plan. Most often the wrong \
                      file was named, or it was truncated; give the file that holds the unit.",
    },
    CodeInfo {
        code: "N0008",
        title: "the plan's domain was read from the file beside it",
        explanation: "A PLAN unit names its domain (`PLAN x (DOMAIN Rover)`). When no file of \
                      the command line defines that domain, tgac reads the `.ddl` file of the \
                      plan's own directory whose DOMAIN has that name, and says which with this \
                      note. Domains given on the command line come first; give the domain's file \
                      to use another one.",
    },
    CodeInfo {
        code: "E0008",
        title: "several files beside the plan define its domain",
        explanation: "A PLAN unit names a domain that no file of the command line defines, and \
                      more than one `.ddl` file of the plan's directory defines a DOMAIN of that \
                      name, so tgac cannot tell which one the plan means. The message lists them; \
                      give the right one on the command line. (When none defines it, the plan \
                      gets E0216, with a note listing the files looked at.)",
    },
];

/// Every code of every stage.
pub fn registry() -> impl Iterator<Item = &'static CodeInfo> {
    [
        CODES,
        crate::syntax::CODES,
        crate::sema::CODES,
        crate::plan::CODES,
        crate::ir::stn::CODES,
        crate::ta::CODES,
        crate::solver::CODES,
        crate::exec::CODES,
        crate::exec::strategy_file::CODES,
        crate::exec::live::CODES,
        crate::picture::CODES,
        crate::stnu::CODES,
        crate::uppaal::CODES,
        crate::planner::CODES,
        crate::bench::CODES,
    ]
    .into_iter()
    .flatten()
}

pub fn lookup(code: &str) -> Option<&'static CodeInfo> {
    registry().find(|c| c.code.eq_ignore_ascii_case(code))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_unique_and_explained() {
        let mut seen = std::collections::HashSet::new();
        for c in registry() {
            assert!(seen.insert(c.code), "duplicate code {}", c.code);
            assert!(!c.explanation.is_empty(), "{} has no explanation", c.code);
        }
    }
}
