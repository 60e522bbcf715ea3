//! Forced content: tokens the plan must hold whatever the search chooses next, made
//! before the gaps of the timelines they need are closed.
//!
//! A value whose every synchronization body makes a new token (a `<!>` target) forces
//! that token into the plan wherever it appears: fbt's `Mounting` of a tool brings the
//! human's `_H1`, which needs the arm `At(P4, red)`. A gap between two tokens that no
//! path of transitions crosses without such a value (`Mounted(T1)` to `Mounted(T3)`:
//! every path takes a `Mounting`) forces it, and its content needs places on other
//! timelines. Taken at its time, earliest first, such a gap came after the gaps of those
//! timelines had been closed (the arm's motions between R7's and R1's positions, earlier
//! in the network that did not yet know the tool change), and the depth-first search went
//! back through every earlier choice of the human's tasks before it reopened them. So a
//! forcing gap is taken before the other gaps and synchronizations, and the
//! synchronization of a token it makes (and of the new tokens that synchronization makes,
//! in turn) before any other flaw: the forced tokens get their places while those
//! timelines still have them.

use crate::ir::{SvId, ValueId};
use crate::planner::model::Model;

/// The domain's forcing values and gaps.
#[derive(Debug, Default)]
pub struct Forced {
    /// `[sv][value]`: every body of the value's synchronization makes a new token.
    pub makes_new: Vec<Vec<bool>>,
    /// `[sv][from][to]`: no direct transition, and every path of transitions from `from`
    /// to `to` takes a value of `makes_new`.
    pub gap: Vec<Vec<Vec<bool>>>,
}

impl Forced {
    pub fn new(m: &Model) -> Forced {
        let makes_new: Vec<Vec<bool>> = m
            .syncs
            .iter()
            .map(|values| {
                values
                    .iter()
                    .map(|bodies| {
                        !bodies.is_empty()
                            && bodies
                                .iter()
                                .all(|b| b.body.targets.iter().any(|t| t.flag == Some('!')))
                    })
                    .collect()
            })
            .collect();
        let gap = (0..makes_new.len())
            .map(|sv| {
                let n = makes_new[sv].len();
                if !makes_new[sv].iter().any(|&f| f) {
                    return vec![vec![false; n]; n];
                }
                (0..n)
                    .map(|a| (0..n).map(|b| forcing(m, &makes_new[sv], sv, a, b)).collect())
                    .collect()
            })
            .collect();
        Forced { makes_new, gap }
    }
}

/// No transition `a → b`, and every path of transitions from `a` to `b` (there is one)
/// takes a value of `makes_new`.
fn forcing(m: &Model, makes_new: &[bool], sv: SvId, a: ValueId, b: ValueId) -> bool {
    let out = &m.transitions[sv];
    if out[a].iter().any(|t| t.to == b) {
        return false;
    }
    let reaches = |through: &dyn Fn(ValueId) -> bool| {
        let mut seen = vec![false; makes_new.len()];
        let mut stack = vec![a];
        while let Some(v) = stack.pop() {
            for t in &out[v] {
                if t.to == b {
                    return true;
                }
                if through(t.to) && !seen[t.to] {
                    seen[t.to] = true;
                    stack.push(t.to);
                }
            }
        }
        false
    };
    reaches(&|_| true) && !reaches(&|v| !makes_new[v])
}
