//! The evidence of the STNU path as text and JSON: the controller (the dispatchable
//! network a [`Dispatcher`](super::Dispatcher) runs) and nature's strategy (the
//! semi-reducible negative cycle, edge by edge, with the origins of its constraints).

use super::dc::{CycleEdge, Dispatchable, NotDc};
use super::network::Network;
use serde_json::{Value, json};

/// The controller in words: for each controllable point, what it follows, its
/// bounds from other points, and its waits.
pub fn controller_text(net: &Network, d: &Dispatchable) -> String {
    let name = |p: usize| net.points[p].as_str();
    let link_of = net.link_of();
    let mut out = format!(
        "STNU controller (early execution) of {}: {} points, {} contingent links\n\
         Execute each point of the controller as soon as the points it follows have happened and \
         its lower bounds and waits are met.\n",
        title(net),
        net.points.len(),
        net.links.len()
    );
    // Each point's lines, in the order of the edges and of the waits: one pass over each.
    let mut lines: Vec<Vec<String>> = vec![Vec::new(); d.points.max(net.points.len())];
    let shown = |p: usize| p != Network::ZERO && p < d.points && link_of[p].is_none();
    for &(f, t, w) in &d.edges {
        if f != t && shown(f) {
            lines[f].push(format!("  not before {}{}\n", name(t), offset(-w)));
        }
        if f != t && shown(t) {
            lines[t].push(format!("  not after {}{}\n", name(f), offset(w)));
        }
    }
    for wt in d.waits.iter().filter(|w| shown(w.point)) {
        let (a, c, ..) = d.links[wt.link];
        let line = format!("  wait for {} or until {}{}\n", name(c), name(a), offset(wt.delay));
        lines[wt.point].push(line);
    }
    for (p, link) in link_of.iter().enumerate().take(d.points) {
        if let Some(k) = *link {
            let l = &net.links[k];
            out += &format!(
                "{}: nature's, {} to {} after {} ({})\n",
                name(p),
                l.lower,
                l.upper,
                name(l.activation),
                l.origin.what
            );
            continue;
        }
        if p == Network::ZERO {
            out += "Z: time 0\n";
            continue;
        }
        out += &format!("{}: the controller's\n", name(p));
        lines[p].iter().for_each(|l| out += l);
    }
    out
}

/// ` + 3`, ` − 2`, or nothing for 0.
fn offset(w: i64) -> String {
    match w {
        0 => String::new(),
        w if w > 0 => format!(" + {w}"),
        w => format!(" − {}", -w),
    }
}

fn title(net: &Network) -> &str {
    if net.name.is_empty() { "the plan" } else { &net.name }
}

/// The controller as JSON: the point names, the links with their origins, and the
/// [`Dispatchable`] network (`points`, `links`, `edges` as `[from, to, w]` meaning
/// `to − from ≤ w`, `waits`), which `serde_json::from_value` rebuilds.
pub fn controller_json(net: &Network, d: &Dispatchable) -> Value {
    json!({
        "kind": "stnu-dispatcher",
        "points": net.points,
        "links": net.links.iter().map(|l| json!({
            "activation": l.activation, "contingent": l.contingent,
            "lower": l.lower, "upper": l.upper, "origin": l.origin.what,
        })).collect::<Vec<_>>(),
        "dispatchable": d,
    })
}

/// One line per edge of the cycle: nature's choices and the requirements they break.
pub fn nature_lines(net: &Network, cycle: &NotDc) -> Vec<String> {
    let mut lines = Vec::new();
    for e in &cycle.edges {
        let line = match e {
            CycleEdge::Requirement { index, from, to, weight } => {
                let r = &net.requirements[*index];
                format!(
                    "requirement {} − {} ≤ {weight} ({})",
                    net.points[*to], net.points[*from], r.origin.what
                )
            }
            CycleEdge::Link { link, late, .. } => {
                let l = &net.links[*link];
                let (how, d) = if *late { ("late", l.upper) } else { ("early", l.lower) };
                format!(
                    "nature: {} comes as {how} as it may, {d} after {} ({})",
                    net.points[l.contingent], net.points[l.activation], l.origin.what
                )
            }
        };
        if lines.last() != Some(&line) {
            lines.push(line);
        }
    }
    lines
}

/// Nature's strategy in words.
pub fn nature_text(net: &Network, cycle: &NotDc) -> String {
    let mut out = format!(
        "nature wins {}: a semi-reducible negative cycle of weight {} (Morris 2014); along it:\n",
        title(net),
        cycle.weight
    );
    for l in nature_lines(net, cycle) {
        out += &format!("  {l}\n");
    }
    out
}

pub fn nature_json(net: &Network, cycle: &NotDc) -> Value {
    json!({
        "kind": "stnu-negative-cycle",
        "weight": cycle.weight,
        "edges": cycle.edges.iter().map(|e| match e {
            CycleEdge::Requirement { index, from, to, weight } => json!({
                "requirement": index, "from": net.points[*from], "to": net.points[*to],
                "weight": weight, "origin": net.requirements[*index].origin.what,
            }),
            CycleEdge::Link { link, late, labelled } => json!({
                "link": link, "contingent": net.points[net.links[*link].contingent],
                "nature": if *late { "late" } else { "early" }, "labelled": labelled,
                "origin": net.links[*link].origin.what,
            }),
        }).collect::<Vec<_>>(),
        "explained": nature_lines(net, cycle),
    })
}
