//! Which of the controller's bounds the other enforced bounds already imply.
//!
//! The constraints are `to - from <= w` over the plan's events (a simple temporal
//! network). A candidate is redundant when the fixed constraints and the candidates
//! still kept imply it: the shortest path from `from` to `to` without it is at most
//! `w`. Candidates are dropped one at a time, each against the set left after the
//! earlier drops, so the constraints kept always imply every dropped one.

/// `(from, to, w)`: `to - from <= w`.
pub(super) type Diff = (usize, usize, i64);

/// Above this many events the check is skipped (every candidate is kept).
const MAX_EVENTS: usize = 200;

/// For each candidate, whether it is redundant. Nothing is redundant when the
/// constraints are inconsistent (a negative cycle).
pub(super) fn redundant(n: usize, fixed: &[Diff], candidates: &[Diff]) -> Vec<bool> {
    let mut dropped = vec![false; candidates.len()];
    if n > MAX_EVENTS || n * n * n * candidates.len() > 400_000_000 {
        return dropped;
    }
    let all: Vec<Diff> = fixed.iter().chain(candidates).copied().collect();
    let Some(_) = shortest(n, &all) else { return dropped };
    for i in 0..candidates.len() {
        let rest: Vec<Diff> = fixed
            .iter()
            .copied()
            .chain(
                candidates
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i && !dropped[j])
                    .map(|(_, &c)| c),
            )
            .collect();
        let (from, to, w) = candidates[i];
        if let Some(d) = shortest(n, &rest)
            && d[from * n + to] <= w
        {
            dropped[i] = true;
        }
    }
    dropped
}

/// All-pairs shortest paths (Floyd–Warshall) over `n` points and difference edges
/// `(a, b, w)` (`b − a ≤ w`): the `n × n` distance matrix, `None` on a negative cycle.
pub(super) fn shortest(n: usize, diffs: &[Diff]) -> Option<Vec<i64>> {
    const INF: i64 = i64::MAX / 4;
    let mut d = vec![INF; n * n];
    for i in 0..n {
        d[i * n + i] = 0;
    }
    for &(a, b, w) in diffs {
        d[a * n + b] = d[a * n + b].min(w);
    }
    for k in 0..n {
        for i in 0..n {
            let dik = d[i * n + k];
            if dik >= INF {
                continue;
            }
            for j in 0..n {
                // Saturating: bounds near 2^63 (an END of 9.1e18 in a plan of
                // horizon 29486) overflowed. A saturated path only looks longer than
                // it is, so fewer bounds are found implied, never a wrong one.
                let v = dik.saturating_add(d[k * n + j]);
                if v < d[i * n + j] {
                    d[i * n + j] = v;
                }
            }
        }
    }
    (0..n).all(|i| d[i * n + i] >= 0).then_some(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn implied_bounds_are_found_and_cycles_of_drops_avoided() {
        // events 0, 1, 2: 1 - 0 <= 5, 2 - 1 <= 5; candidate 2 - 0 <= 10 is implied,
        // 2 - 0 <= 9 is not.
        let fixed = [(0, 1, 5), (1, 2, 5)];
        assert_eq!(redundant(3, &fixed, &[(0, 2, 10), (0, 2, 9)]), vec![true, false]);
        // two copies of one bound: one is dropped, the other kept
        assert_eq!(redundant(2, &[], &[(0, 1, 3), (0, 1, 3)]), vec![true, false]);
        // inconsistent: nothing dropped
        assert_eq!(redundant(2, &[(0, 1, -1), (1, 0, 0)], &[(0, 1, 3)]), vec![false]);
    }
}
