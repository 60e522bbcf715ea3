//! Token ids across the two plan syntaxes: PLATINUm numbers tokens per timeline,
//! tgac's plan unit names them with identifiers unique in the plan.

use crate::ir::Plan;
use std::collections::HashSet;

/// An identifier made from `name`: characters other than letters, digits, `_`,
/// `-` and `@` become `_`, and a leading digit or `-` gets a `p_` prefix.
pub fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '@') { c } else { '_' })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
        s.insert_str(0, "p_");
    }
    s
}

/// The unit id of every token (global order, resource tokens last): a numeric id `N`
/// on timeline `tl` becomes `tl_N`; an identifier is kept. Clashes get a `_2`, `_3`...
/// suffix.
pub fn unit_ids(plan: &Plan) -> Vec<String> {
    let mut used = HashSet::new();
    let mut out = Vec::new();
    let all = plan
        .tokens()
        .map(|(tl, t)| (&plan.timelines[tl].name, t))
        .chain(plan.resource_tokens().map(|(r, t)| (&plan.resources[r].name, t)));
    for (tl_name, t) in all {
        let base = if t.id.chars().all(|c| c.is_ascii_digit()) && !t.id.is_empty() {
            format!("{}_{}", identifier(tl_name), t.id)
        } else {
            identifier(&t.id)
        };
        let mut id = base.clone();
        let mut n = 2;
        while !used.insert(id.clone()) {
            id = format!("{base}_{n}");
            n += 1;
        }
        out.push(id);
    }
    out
}

/// The number a token id stands for: `N`, `tN` or `<timeline>_N`.
fn number_of(id: &str, timeline: &str) -> Option<u64> {
    let digits = id
        .strip_prefix(&format!("{}_", identifier(timeline)))
        .or_else(|| id.strip_prefix('t'))
        .unwrap_or(id);
    if digits.is_empty() || !digits.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

/// The PLATINUm id of every token (global order): recovered numbers where they
/// are unique on their timeline, fresh numbers (after the largest used) otherwise.
pub fn platinum_ids(plan: &Plan) -> Vec<String> {
    let mut out = Vec::new();
    for tl in &plan.timelines {
        let mut used = HashSet::new();
        let numbers: Vec<Option<u64>> = tl
            .tokens
            .iter()
            .map(|t| number_of(&t.id, &tl.name).filter(|n| used.insert(*n)))
            .collect();
        let mut next = numbers.iter().flatten().max().map_or(1, |m| m + 1);
        for n in numbers {
            let n = n.unwrap_or_else(|| {
                next += 1;
                next - 1
            });
            out.push(n.to_string());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_are_valid() {
        assert_eq!(identifier("RobotBase.robot_base"), "RobotBase_robot_base");
        assert_eq!(identifier("20160524_goac-2g"), "p_20160524_goac-2g");
        assert_eq!(identifier("pm"), "pm");
    }

    #[test]
    fn numbers_come_back() {
        assert_eq!(number_of("pm_5", "pm"), Some(5));
        assert_eq!(number_of("t12", "pm"), Some(12));
        assert_eq!(number_of("7", "pm"), Some(7));
        assert_eq!(number_of("go1", "pm"), None);
    }
}
