//! Random STNUs in the shape the CSTNU Tool's generator writes them
//! (`STNURandomGenerator --laneNetwork`): `N` ordinary nodes `N1…`, contingent links
//! `A k → C k` interleaved with them, `Z`; the nodes cut into 5 swimming lanes, each a
//! chain of precedence edge pairs (`a → b: w ≥ 0`, `b → a: −w' ` with `w − w' ≥ 0`),
//! and between lanes a forward or a backward edge with probability 0.2 (weights in
//! `±[0, 150)`, negative ones divided by 1.5). As the Tool does, the cross-lane weights
//! are raised (negative ones by half as much) until the network is dynamically
//! controllable; the Tool raises them by 6 at each of at most 50 checks, this
//! generator by 6, then 12, 24, … at each of at most 12 (a lane alone is DC, so the
//! last rounds leave the cross-lane edges no bite), since a check that finds a
//! 2,500-node network not DC takes seconds.
//!
//! The text is the Tool's GraphML as its `TNGraphMLWriter` prints it: keys with a
//! `<desc>` and a `<default>` and no `attr.name`, graph data (`nContingent`,
//! `NetworkType`, `nEdges`, `nVertices`), nodes with `x`, `y` data (`150.0`), edges
//! with `Type` and `Value` data, one element a line. `tgac bench --graphml` times
//! reading it (docs/stnu.md, "Reading GraphML fast").

use crate::stnu::{self, Check, Link, Network};
use rand::{RngExt, SeedableRng};
use std::fmt::Write;

const LANES: usize = 5;
const MAX_WEIGHT: i64 = 150;
const MAX_CONTINGENT: i64 = 20;
const CONTINGENT_RANGE: i64 = 10;
const ADJUST: i64 = 6;
const MAX_CHECKS: usize = 12;

/// A generated instance: the GraphML text and what it holds.
pub struct Instance {
    pub name: String,
    pub text: String,
    pub nodes: usize,
    pub contingent: usize,
    pub edges: usize,
    /// Is the network written dynamically controllable (Morris 2014)?
    pub controllable: bool,
}

struct Edge {
    from: usize,
    to: usize,
    value: i64,
    contingent: bool,
}

struct Graph {
    names: Vec<String>,
    pos: Vec<(f64, f64)>,
    edges: Vec<Edge>,
    /// Indices into `edges` of the cross-lane edges (the ones adjusted).
    cross: Vec<usize>,
    /// The ordered pairs that have an edge.
    joined: std::collections::HashSet<(usize, usize)>,
}

/// The instance of `nodes` nodes (Z not counted) and `contingent` links, from `seed`.
pub fn generate(nodes: usize, contingent: usize, seed: u64) -> Result<Instance, String> {
    if nodes < 4 || nodes < 2 * contingent + LANES {
        return Err(format!(
            "{nodes} nodes cannot hold {contingent} contingent links in {LANES} lanes: give at least {} nodes",
            (2 * contingent + LANES).max(4)
        ));
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut g = nodes_and_links(nodes, contingent, &mut rng);
    lanes(&mut g, &mut rng);
    let mut controllable = false;
    let mut step = ADJUST;
    for _ in 0..MAX_CHECKS {
        if matches!(stnu::check(&network(&g)), Check::Controllable(_)) {
            controllable = true;
            break;
        }
        for &k in &g.cross {
            let e = &mut g.edges[k];
            e.value += if e.value < 0 { step / 2 } else { step };
        }
        step *= 2;
    }
    let name = format!("stnu_{nodes}n_{contingent}c_{seed}");
    Ok(Instance {
        text: graphml(&g, contingent),
        name,
        nodes: g.names.len(),
        contingent,
        edges: g.edges.len(),
        controllable,
    })
}

/// Z first, then slots of ordinary nodes each followed by a contingent link.
fn nodes_and_links(nodes: usize, contingent: usize, rng: &mut impl rand::Rng) -> Graph {
    let mut g = Graph {
        names: vec!["Z".into()],
        pos: vec![(0.0, 0.0)],
        edges: Vec::new(),
        cross: Vec::new(),
        joined: Default::default(),
    };
    let slots = contingent + 1;
    let per_slot = (nodes - 2 * contingent) as f64 / slots as f64;
    let mut ordinary = 0;
    for slot in 1..=slots {
        while ((ordinary + 1) as f64) <= per_slot * slot as f64 {
            ordinary += 1;
            g.names.push(format!("N{ordinary}"));
        }
        if slot == slots {
            break;
        }
        let a = g.names.len();
        g.names.push(format!("A{slot}"));
        g.names.push(format!("C{slot}"));
        let upper = (2 + rng.random_range(0..MAX_CONTINGENT)).min(MAX_CONTINGENT);
        let lower = (upper - rng.random_range(1..CONTINGENT_RANGE)).max(1);
        g.edges.push(Edge { from: a, to: a + 1, value: upper, contingent: true });
        g.edges.push(Edge { from: a + 1, to: a, value: -lower, contingent: true });
    }
    // The ordinary nodes fill up to `nodes` (the slots' rounding).
    while g.names.len() < nodes + 1 {
        ordinary += 1;
        g.names.push(format!("N{ordinary}"));
    }
    g.pos = vec![(0.0, 0.0); g.names.len()];
    g
}

/// The lanes: consecutive nodes of a lane joined by precedence pairs (an `A` to its
/// `C` by its link), and edges from each node to nodes near its rank in later lanes.
fn lanes(g: &mut Graph, rng: &mut impl rand::Rng) {
    let n = g.names.len() - 1;
    let per_lane = n as f64 / LANES as f64;
    let mut bound = [0usize; LANES + 1];
    bound[LANES] = n;
    let mut k = per_lane;
    for b in bound.iter_mut().take(LANES).skip(1) {
        let mut at = k.round() as usize;
        if g.names[at].starts_with('A') {
            at += 1;
            k = at as f64;
        }
        *b = at;
        k += per_lane;
    }
    for l in 1..=LANES {
        let (first, last) = (bound[l - 1] + 1, bound[l]);
        for (rank, node) in (first..=last).enumerate() {
            g.pos[node] = (150.0 * l as f64, 150.0 * rank as f64);
            if node == last || g.names[node].starts_with('A') {
                continue;
            }
            precedence(g, node, node + 1, rng);
            for other in l + 1..=LANES {
                let (lo, hi) = (bound[other - 1] + 1, bound[other]);
                let shift = rng.random_range(0..3i64) * if rng.random_bool(0.5) { -1 } else { 1 };
                let at = (lo as i64 + rank as i64 + shift).clamp(lo as i64, hi as i64) as usize;
                forward_or_backward(g, node, at, rng);
            }
        }
    }
}

fn precedence(g: &mut Graph, a: usize, b: usize, rng: &mut impl rand::Rng) {
    let (pos, neg) = loop {
        let (p, q) = (rng.random_range(0..MAX_WEIGHT), -rng.random_range(0..MAX_WEIGHT));
        if p + q >= 0 {
            break (p, q);
        }
    };
    g.joined.extend([(a, b), (b, a)]);
    g.edges.push(Edge { from: a, to: b, value: pos, contingent: false });
    g.edges.push(Edge { from: b, to: a, value: neg, contingent: false });
}

fn forward_or_backward(g: &mut Graph, a: usize, b: usize, rng: &mut impl rand::Rng) {
    for (f, t) in [(a, b), (b, a)] {
        if rng.random_bool(0.2) && g.joined.insert((f, t)) {
            let mut w = rng.random_range(0..MAX_WEIGHT) * if rng.random_bool(0.5) { -1 } else { 1 };
            if w < 0 {
                w = (w as f64 / 1.5) as i64;
            }
            g.cross.push(g.edges.len());
            g.edges.push(Edge { from: f, to: t, value: w, contingent: false });
            return;
        }
    }
}

fn network(g: &Graph) -> Network {
    let mut net = Network::new("generated");
    for name in &g.names[1..] {
        net.add_point(name.clone());
    }
    let origin = || crate::source::Origin { span: None, what: String::new() };
    for e in g.edges.iter().filter(|e| !e.contingent) {
        net.requirements.push(stnu::Requirement {
            from: e.from,
            to: e.to,
            weight: e.value,
            origin: origin(),
        });
    }
    for pair in g.edges.chunks(2).filter(|p| p[0].contingent) {
        net.links.push(Link {
            activation: pair[0].from,
            contingent: pair[0].to,
            lower: -pair[1].value,
            upper: pair[0].value,
            origin: origin(),
        });
    }
    net
}

const KEYS: &[(&str, &str, &str, &str)] = &[
    ("nContingent", "graph", "Number of contingents in the graph", "0"),
    ("nObservedProposition", "graph", "Number of observed propositions in the graph", "0"),
    ("NetworkType", "graph", "Network Type", "CSTNU"),
    ("nEdges", "graph", "Number of edges in the graph", "0"),
    ("nVertices", "graph", "Number of vertices in the graph", "0"),
    ("Name", "graph", "Graph Name", ""),
    ("Obs", "node", "Proposition Observed. Value specification: [a-zA-F]", ""),
    ("x", "node", "The x coordinate for the visualitation. A positive value.", "0"),
    ("Label", "node", "Label. Format: [¬[a-zA-F]|[a-zA-F]]+|⊡", "⊡"),
    ("y", "node", "The y coordinate for the visualitation. A positive value.", "0"),
    (
        "Potential",
        "node",
        "Labeled Potential Values. Format: {[('node name (no case modification)', 'integer', 'label') ]+}|{}",
        "",
    ),
    (
        "Type",
        "edge",
        "Type: Possible values: contingent|requirement|derived|internal.",
        "requirement",
    ),
    ("Value", "edge", "Value for STN edge. Format: 'integer'", ""),
    (
        "LabeledValue",
        "edge",
        "Case Value. Format: 'LC(NodeName):integer' or 'UC(NodeName):integer'",
        "",
    ),
];

fn graphml(g: &Graph, contingent: usize) -> String {
    let mut out = String::with_capacity(120 * (g.names.len() + g.edges.len()));
    out.push_str(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <graphml xmlns=\"http://graphml.graphdrawing.org/xmlns/graphml\"\n\
         xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"  \n\
         xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns/graphml\">\n",
    );
    for (id, of, desc, default) in KEYS {
        let _ = write!(
            out,
            "<key id=\"{id}\" for=\"{of}\">\n<desc>{desc}</desc>\n<default>{default}</default>\n</key>\n"
        );
    }
    let _ = write!(
        out,
        "<graph edgedefault=\"directed\">\n<data key=\"nContingent\">{contingent}</data>\n\
         <data key=\"NetworkType\">STNU</data>\n<data key=\"nEdges\">{}</data>\n\
         <data key=\"nVertices\">{}</data>\n",
        g.edges.len(),
        g.names.len()
    );
    for (name, (x, y)) in g.names.iter().zip(&g.pos) {
        let _ = write!(
            out,
            "<node id=\"{name}\">\n<data key=\"x\">{x:.1}</data>\n<data key=\"y\">{y:.1}</data>\n</node>\n"
        );
    }
    for e in &g.edges {
        let (f, t) = (&g.names[e.from], &g.names[e.to]);
        let (prefix, ty) = if e.contingent { ("E", "contingent") } else { ("", "requirement") };
        let _ = write!(
            out,
            "<edge id=\"{prefix}{f}-{t}\" source=\"{f}\" target=\"{t}\">\n<data key=\"Type\">{ty}</data>\n\
             <data key=\"Value\">{}</data>\n</edge>\n",
            e.value
        );
    }
    out.push_str("</graph>\n</graphml>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instances_read_back_as_what_was_generated() {
        for (nodes, ctg, seed) in [(20, 2, 1), (100, 10, 2), (300, 30, 3)] {
            let inst = generate(nodes, ctg, seed).unwrap();
            let net = crate::stnu::graphml::read(crate::source::FileId(0), &inst.text).unwrap();
            assert_eq!(net.points.len(), nodes + 1, "{}", inst.name);
            assert_eq!(net.links.len(), ctg);
            assert_eq!(net.requirements.len() + 2 * ctg, inst.edges);
            let dc = matches!(crate::stnu::check(&net), Check::Controllable(_));
            assert_eq!(dc, inst.controllable, "{}", inst.name);
        }
    }

    #[test]
    fn too_few_nodes_are_refused() {
        assert!(generate(10, 5, 0).is_err());
    }
}
