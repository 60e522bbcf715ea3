//! The rover of the GOAC case study: an IR mirror of `examples/rover/rover.ddl` and
//! a generator of the flexible plans of `examples/rover/*.plan` (N pictures, W
//! visibility windows; the example files follow the same schedule).

use super::*;

pub fn rover_domain() -> Domain {
    let u = false;
    let c = true;
    let (xy, pt): (&[&str], &[&str]) = (&["coordinate", "coordinate"], &["angle", "angle"]);
    let picture: &[&str] = &["file_id", "coordinate", "coordinate", "angle", "angle"];
    let state_vars = vec![
        sv(
            "RobotBase",
            "robot_base",
            false,
            &[V("At", iv(1, None), c, &["GoingTo"]), V("GoingTo", iv(10, Some(30)), u, &["At"])],
        ),
        sv(
            "Platine",
            "platine",
            false,
            &[
                V("PointingAt", iv(1, None), c, &["MovingTo"]),
                V("MovingTo", iv(5, Some(15)), u, &["PointingAt"]),
            ],
        ),
        sv(
            "Camera",
            "camera",
            false,
            &[
                V("CamIdle", iv(1, None), c, &["TakingPicture"]),
                V("TakingPicture", iv(5, Some(10)), u, &["CamIdle"]),
            ],
        ),
        sv(
            "Communication",
            "communication",
            false,
            &[
                V("CommIdle", iv(1, None), c, &["Communicating"]),
                V("Communicating", iv(10, Some(20)), u, &["CommIdle"]),
            ],
        ),
        sv(
            "CommunicationVW",
            "communication_windows",
            true,
            &[
                V("NotVisible", iv(1, None), u, &["Visible"]),
                V("Visible", iv(1, None), u, &["NotVisible"]),
            ],
        ),
    ];
    // The parameters of rover.ddl's values.
    let params: [&[(&str, &[&str])]; 5] = [
        &[("At", xy), ("GoingTo", xy)],
        &[("PointingAt", pt), ("MovingTo", pt)],
        &[("TakingPicture", picture)],
        &[("Communicating", &["file_id"])],
        &[],
    ];
    let state_vars: Vec<StateVar> =
        state_vars.into_iter().zip(params).map(|(s, p)| with_params(s, p)).collect();
    let during = |tgt_sv: usize, tgt_value: usize| SyncBody {
        trigger_args: Vec::new(),
        constraints: Vec::new(),
        targets: vec![SyncTarget {
            var: "cd".into(),
            sv: tgt_sv,
            value: tgt_value,
            flag: None,
            args: Vec::new(),
            origin: o("cd"),
        }],
        relations: vec![rel(
            "DURING",
            0,
            Some(1),
            vec![pc(Start(1), Start(0), iv(0, None)), pc(End(0), End(1), iv(0, None))],
        )],
        uses: Vec::new(),
        use_relations: Vec::new(),
        origin: o("body"),
    };
    let both = |a: (usize, usize), b: (usize, usize)| SyncBody {
        trigger_args: Vec::new(),
        constraints: Vec::new(),
        targets: vec![
            SyncTarget {
                var: "cd1".into(),
                sv: a.0,
                value: a.1,
                flag: None,
                args: Vec::new(),
                origin: o("cd1"),
            },
            SyncTarget {
                var: "cd2".into(),
                sv: b.0,
                value: b.1,
                flag: None,
                args: Vec::new(),
                origin: o("cd2"),
            },
        ],
        relations: vec![
            rel(
                "DURING",
                0,
                Some(1),
                vec![pc(Start(1), Start(0), iv(0, None)), pc(End(0), End(1), iv(0, None))],
            ),
            rel(
                "DURING",
                0,
                Some(2),
                vec![pc(Start(2), Start(0), iv(0, None)), pc(End(0), End(2), iv(0, None))],
            ),
        ],
        uses: Vec::new(),
        use_relations: Vec::new(),
        origin: o("body"),
    };
    let mut comm = both((0, 0), (4, 1));
    comm.targets.push(SyncTarget {
        var: "cd3".into(),
        sv: 2,
        value: 1,
        flag: None,
        args: Vec::new(),
        origin: o("cd3"),
    });
    comm.relations.push(rel("AFTER", 0, Some(3), vec![pc(End(3), Start(0), iv(0, None))]));
    let syncs = vec![
        Synchronization { sv: 0, value: 1, bodies: vec![during(1, 0)], origin: o("C1") },
        Synchronization { sv: 2, value: 1, bodies: vec![both((0, 0), (1, 0))], origin: o("C2") },
        Synchronization { sv: 3, value: 1, bodies: vec![comm], origin: o("C3-C5") },
    ];
    Domain {
        name: "Rover".into(),
        origin_time: 0,
        horizon: 1000,
        state_vars,
        syncs,
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: o("Rover"),
    }
}

/// A token with its controllability as the plan states it.
fn tk(
    id: &str,
    value: &str,
    params: &[i64],
    end: (i64, i64),
    dur: (i64, Option<i64>),
    u: bool,
) -> Token {
    let mut t = tok(id, value, iv(end.0, Some(end.1)), iv(dur.0, dur.1), u.then_some(false));
    t.params = params.iter().map(i64::to_string).collect();
    t
}

/// The rover plan with `n` pictures and `w` visibility windows (communications in the last).
pub fn rover_plan(n: usize, w: usize) -> Plan {
    let n = n as i64;
    let inf = None;
    let b_last = 40 + 40 * (n - 1);
    let p = b_last + 50;
    let h = p + 50 + 25 * n;
    let base = |i: i64| 40 + 40 * i;
    let mut robot = vec![
        tk("at0", "At", &[0, 0], (1, 10), (1, Some(10)), false),
        tk("go1", "GoingTo", &[3, 5], (11, 40), (10, Some(30)), true),
    ];
    robot.push(tk("at1", "At", &[3, 5], (p + 6 + 25 * n, p + 10 + 25 * n), (1, inf), false));
    robot.push(tk(
        "go2",
        "GoingTo",
        &[0, 0],
        (p + 16 + 25 * n, p + 40 + 25 * n),
        (10, Some(30)),
        true,
    ));
    robot.push(tk("at2", "At", &[0, 0], (h, h), (1, inf), false));
    let mut ptu = vec![tk("pt0", "PointingAt", &[0, 0], (40, 60), (1, inf), false)];
    let mut cam = Vec::new();
    for i in 0..n {
        let b = base(i);
        let pan = if i % 2 == 0 { 30 } else { -30 };
        ptu.push(tk(
            &format!("mv{}", i + 1),
            "MovingTo",
            &[pan, 10],
            (b + 5, b + 35),
            (5, Some(15)),
            true,
        ));
        ptu.push(tk(
            &format!("pt{}", i + 1),
            "PointingAt",
            &[pan, 10],
            (b + 40, b + 55),
            (1, inf),
            false,
        ));
        cam.push(tk(&format!("ci{i}"), "CamIdle", &[], (b + 26, b + 40), (1, inf), false));
        cam.push(tk(
            &format!("tp{}", i + 1),
            "TakingPicture",
            &[i + 1, 3, 5, pan, 10],
            (b + 31, b + 50),
            (5, Some(10)),
            true,
        ));
    }
    ptu.push(tk("mvb", "MovingTo", &[0, 0], (b_last + 45, b_last + 70), (5, Some(15)), true));
    ptu.push(tk("ptb", "PointingAt", &[0, 0], (h, h), (1, inf), false));
    cam.push(tk(&format!("ci{n}"), "CamIdle", &[], (h, h), (1, inf), false));
    let mut comm = Vec::new();
    for j in 0..n {
        comm.push(tk(
            &format!("cm{j}"),
            "CommIdle",
            &[],
            (p + 6 + 25 * j, p + 10 + 25 * j),
            (1, inf),
            false,
        ));
        comm.push(tk(
            &format!("tx{}", j + 1),
            "Communicating",
            &[j + 1],
            (p + 16 + 25 * j, p + 30 + 25 * j),
            (10, Some(20)),
            true,
        ));
    }
    comm.push(tk(&format!("cm{n}"), "CommIdle", &[], (h, h), (1, inf), false));
    let mut vis = Vec::new();
    let mut last = 0;
    let mut edge = |id: String, value: &str, end: i64, vis: &mut Vec<Token>| {
        vis.push(tk(&id, value, &[], (end, end), (end - last, Some(end - last)), false));
        last = end;
    };
    for m in 0..(w as i64 - 1) {
        edge(format!("w{}", 2 * m), "NotVisible", 20 + 30 * m, &mut vis);
        edge(format!("w{}", 2 * m + 1), "Visible", 30 + 30 * m, &mut vis);
    }
    let k = 2 * (w as i64 - 1);
    edge(format!("w{k}"), "NotVisible", p + 5, &mut vis);
    edge(format!("w{}", k + 1), "Visible", p + 10 + 25 * n, &mut vis);
    edge(format!("w{}", k + 2), "NotVisible", h, &mut vis);
    let window = format!("w{}", k + 1);
    let mut plan = Plan {
        name: format!("rover_{n}p{w}w"),
        domain: "Rover".into(),
        horizon: h,
        timelines: vec![
            timeline("RobotBase.robot_base", false, robot),
            timeline("Platine.platine", false, ptu),
            timeline("Camera.camera", false, cam),
            timeline("Communication.communication", false, comm),
            timeline("CommunicationVW.communication_windows", true, vis),
        ],
        relations: Vec::new(),
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: o("rover"),
    };
    let mut rels = vec![during(&plan, "go1", "pt0"), during(&plan, "go2", "ptb")];
    for i in 1..=n {
        let (tp, pt, tx) = (format!("tp{i}"), format!("pt{i}"), format!("tx{i}"));
        rels.push(during(&plan, &tp, "at1"));
        rels.push(during(&plan, &tp, &pt));
        let (a, b) = (idx(&plan, &tx), idx(&plan, &tp));
        rels.push(rel("AFTER", a, Some(b), vec![pc(End(b), Start(a), iv(0, None))]));
        rels.push(during(&plan, &tx, "at1"));
        rels.push(during(&plan, &tx, &window));
    }
    plan.relations = rels;
    plan
}
