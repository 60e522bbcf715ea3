//! The lossless formatter of PLATINUm plan text (`tgac fmt` on a plan that starts
//! with `horizon`): it prints the [`PlanTree`] in one layout, a tab per level of
//! indentation as PLATINUm's exporter writes it (and tgac's, `plan::write_platinum`, so
//! that what tgac writes is already canonical), with every comment where the tree
//! holds it (the tabs shown as four spaces below).
//!
//! ```text
//! horizon = 100
//!
//! plan {
//!     timelines {
//!         pm {
//!             token 1 uncontrollable { earth(3.0, pippo) [10, 20] [10, 20] } # trailing
//!         }
//!     }
//!     relations {
//!         gv 2 start_before_start [0, infty] pm 2
//!     }
//! }
//! ```
//!
//! The horizon, each token and each relation is one line; a section, block or
//! timeline opens with its head line (`plan {`) and ends with its `}`. A blank line
//! separates the horizon and the sections; a blank line that separated two tokens,
//! relations, timelines or blocks is kept (one at most). A trailing comment stays at
//! the end of its line (a line comment inside a token or relation ends the line: the
//! rest follows on the next, one level deeper); a leading comment is printed on its
//! own line before its leaf, at the leaf's indentation (inside a construct, one level
//! deeper). The words and numbers are printed as written (`infty`, `+INF`, `INF`
//! alike): only the space between them changes.

use super::tree::{BlockItems, Comment, Leaf, PlanTree};
use crate::plan::platinum_lexer::Tok;

/// The plan text of `tree` (parsed from `text` without syntax errors) in canonical layout.
pub fn format(tree: &PlanTree, text: &str) -> String {
    let state = State::default();
    let mut p = Printer { tree, text, out: String::new(), indent: 0, line_open: false, state };
    if let Some((first, last)) = tree.horizon {
        p.line(first, last);
    }
    for s in &tree.sections {
        p.force_blank();
        p.head(s.head);
        p.indent += 1;
        for (k, b) in s.blocks.iter().enumerate() {
            p.item_gap(b.head.0, k == 0);
            p.head(b.head);
            p.indent += 1;
            match &b.items {
                BlockItems::Timelines(tls) => {
                    for (j, tl) in tls.iter().enumerate() {
                        p.item_gap(tl.name, j == 0);
                        p.head((tl.name, tl.open));
                        p.indent += 1;
                        for (i, t) in tl.tokens.iter().enumerate() {
                            p.item_gap(t.first, i == 0);
                            p.line(t.first, t.last);
                        }
                        p.close(tl.close);
                    }
                }
                BlockItems::Relations(rs) => {
                    for (i, r) in rs.iter().enumerate() {
                        p.item_gap(r.first, i == 0);
                        p.line(r.first, r.last);
                    }
                }
            }
            p.close(b.close);
        }
        p.close(s.close);
    }
    p.tail();
    p.out
}

#[derive(Default)]
struct State {
    /// The line ends with a line comment: the next leaf goes on a new line.
    must_break: bool,
    /// Leaves of the current construct printed (its later lines are one level deeper).
    started: bool,
    /// The last line printed opened a block (no blank line may follow it).
    at_open: bool,
}

struct Printer<'t> {
    tree: &'t PlanTree,
    text: &'t str,
    out: String,
    indent: usize,
    /// Something is printed on the current line.
    line_open: bool,
    state: State,
}

impl Printer<'_> {
    fn newline(&mut self) {
        if self.line_open {
            self.out.push('\n');
            self.line_open = false;
        }
        self.state.must_break = false;
    }

    fn pad(&mut self, level: usize) {
        for _ in 0..level {
            self.out.push('\t');
        }
        self.line_open = true;
    }

    /// One empty line, unless there is one already, nothing is printed yet or a
    /// block has just opened.
    fn blank(&mut self) {
        self.newline();
        if !self.out.is_empty() && !self.state.at_open && !self.out.ends_with("\n\n") {
            self.out.push('\n');
        }
    }

    /// The blank line between the horizon and a section, or two sections.
    fn force_blank(&mut self) {
        self.state.at_open = false;
        self.blank();
    }

    /// Before an item: the blank line that preceded it in the text (not before the
    /// first item of a block).
    fn item_gap(&mut self, first: usize, is_first: bool) {
        let tree = self.tree;
        let leaf = &tree.leaves[first];
        let blank = leaf.leading.first().map_or(leaf.blank_before, |c| c.blank_before);
        if blank && !is_first {
            self.blank();
        }
    }

    fn comment_text(&self, c: &Comment) -> &str {
        self.text[c.start..c.end].trim_end()
    }

    fn is_line_comment(&self, c: &Comment) -> bool {
        !self.text[c.start..].starts_with("/*")
    }

    /// The comments before a leaf, each on its own line at `level` (a comment that
    /// followed another on its line stays beside it); blank lines between them kept
    /// when `keep_blanks` (at the start of an item).
    fn leading(&mut self, leaf: &Leaf, level: usize, keep_blanks: bool) {
        for (k, c) in leaf.leading.iter().enumerate() {
            if c.same_line && k > 0 {
                self.out.push(' ');
            } else {
                if keep_blanks && k > 0 && c.blank_before {
                    self.blank();
                }
                self.newline();
                self.pad(level);
            }
            let t = self.comment_text(c).to_string();
            self.out.push_str(&t);
            self.state.at_open = false;
        }
        if !leaf.leading.is_empty() {
            self.newline();
            if keep_blanks && leaf.blank_before {
                self.blank();
            }
        }
    }

    fn trailing(&mut self, leaf: &Leaf) {
        for c in &leaf.trailing {
            let t = self.comment_text(c).to_string();
            self.out.push(' ');
            self.out.push_str(&t);
            if self.is_line_comment(c) {
                self.state.must_break = true;
            }
        }
    }

    /// Leaf `i`, after the previous one of its construct (`space`: a space between them).
    fn leaf(&mut self, i: usize, space: bool) {
        let tree = self.tree;
        let leaf = &tree.leaves[i];
        let level = if self.state.started { self.indent + 1 } else { self.indent };
        self.leading(leaf, level, !self.state.started);
        if self.state.must_break {
            self.newline();
        }
        if !self.line_open {
            self.pad(level);
        } else if space {
            self.out.push(' ');
        }
        self.out.push_str(tree.text(self.text, i));
        self.trailing(leaf);
        self.state.started = true;
        self.state.at_open = false;
    }

    /// Leaves `first..=last` as one construct, spaced canonically, then the line's end.
    fn line(&mut self, first: usize, last: usize) {
        self.state.started = false;
        for i in first..=last {
            let space = i > first && self.spaced(i - 1, i);
            self.leaf(i, space);
        }
        self.newline();
        self.state.started = false;
    }

    /// A head line `NAME {`: the block it opens starts after it.
    fn head(&mut self, (name, open): (usize, usize)) {
        self.line(name, open);
        self.state.at_open = true;
    }

    /// The `}` of a block: comments before it inside the block, then the brace one
    /// level out.
    fn close(&mut self, i: usize) {
        let tree = self.tree;
        let leaf = &tree.leaves[i];
        if leaf.leading.first().is_some_and(|c| c.blank_before) {
            self.blank();
        }
        self.leading(leaf, self.indent, true);
        self.indent -= 1;
        self.state.started = false;
        self.newline();
        self.pad(self.indent);
        self.out.push_str(tree.text(self.text, i));
        self.trailing(leaf);
        self.newline();
        self.state.at_open = false;
    }

    /// The comments after the last leaf.
    fn tail(&mut self) {
        self.newline();
        for (k, c) in self.tree.tail.iter().enumerate() {
            if c.same_line && k > 0 {
                self.out.push(' ');
            } else {
                if c.blank_before {
                    self.blank();
                }
                self.newline();
                self.pad(0);
            }
            let t = self.comment_text(c).to_string();
            self.out.push_str(&t);
        }
        self.newline();
    }

    /// Is there a space between leaves `a` and `b` of one line?
    fn spaced(&self, a: usize, b: usize) -> bool {
        let kind = |i: usize| self.tree.leaves[i].kind;
        let tight_after = matches!(kind(a), Some(Tok::LParen | Tok::LBracket | Tok::Plus));
        let tight_before =
            matches!(kind(b), Some(Tok::RParen | Tok::RBracket | Tok::Comma | Tok::LParen));
        !(tight_after || tight_before)
    }
}

/// Do `a` and `b` hold the same lexemes and comments, in the same order (white
/// space aside)? What `tgac fmt` checks of its output before it prints it.
pub fn same_lexemes(a: &str, b: &str) -> bool {
    use crate::plan::platinum_lexer::lex_all;
    let texts = |t: &str| -> Vec<String> {
        lex_all(t).iter().map(|l| t[l.start..l.end].trim_end().to_string()).collect()
    };
    texts(a) == texts(b)
}
