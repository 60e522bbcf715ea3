//! Codes of the planner (E0901-E0949, W0901-W0919).

use crate::diagnostic::CodeInfo;

pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E0901",
        title: "a goal cannot be met within the horizon",
        explanation: "The goal's `AT [start] [end] [duration]` bounds, its value's duration in the \
                      domain and the horizon of the temporal module cannot hold together: no token \
                      of that value fits in `[0, horizon]` where the goal asks for it. Widen the \
                      goal's bounds or the horizon.",
    },
    CodeInfo {
        code: "E0902",
        title: "no path of transitions leads to a goal",
        explanation: "On the goal's timeline, no sequence of value transitions (the MEETS lists of \
                      the domain) leads from the values of the timeline's facts to the goal's value \
                      (nor from the goal's value to the facts when the goal could come first). The \
                      planner can only reach values by transitions.",
    },
    CodeInfo {
        code: "E0903",
        title: "no plan exists",
        explanation: "The search explored every resolver of every flaw and found no consistent \
                      plan. The message names the goal whose refinement failed deepest in the \
                      search, and the flaw that had no consistent resolver (a synchronization \
                      that cannot be satisfied, a token with no place on its timeline, a gap that \
                      no path of transitions can fill in the time left). Before the search: a \
                      problem element whose bounds cannot hold (with a fact on a value whose end \
                      nature decides, nature ends it within the fact's bounds and the value's \
                      duration together), or facts of a timeline that no order their bounds \
                      allow can place one after the other. With values whose end nature \
                      decides, the search keeps every partial plan consistent at nature's longest \
                      and shortest durations; E0903 then says that a search without nature found \
                      no consistent plan either (or that it stopped at its limit), and E0905 \
                      that it found one.",
    },
    CodeInfo {
        code: "E0904",
        title: "planning stopped by a limit",
        explanation: "No longer emitted: a limit that ends the search before it found a plan \
                      or proved that none exists is reported with the codes of the solver's limits, \
                      E0612 (`--max-states`, `--max-nodes`: partial plans), E0613 (`--timeout`) and \
                      E0614 (`--max-memory`), with the partial statistics; nothing is written and \
                      the exit status is 3.",
    },
    CodeInfo {
        code: "E0905",
        title: "no dynamically controllable plan found",
        explanation: "The planner found consistent plans, but none that is dynamically \
                      controllable with the values that nature decides (`--uncontrollable` and the \
                      domain's `<u>` values), within the limits. The message says how many \
                      consistent plans were rejected and why, or, when no complete plan held at \
                      nature's longest and shortest durations (the search was exhausted), that a \
                      search without nature found a consistent plan: nature's durations are what \
                      rules out every plan (PLATINUm, which checks only pseudo-controllability, \
                      would take that one). `--accept-uncontrollable` takes the \
                      first consistent plan instead, as PLATINUm does.",
    },
    CodeInfo {
        code: "E0906",
        title: "an observed timeline cannot be completed",
        explanation: "Observed (external) timelines are given by the problem's facts, never \
                      planned. Where the facts leave a gap (before the first fact, between two \
                      facts, after the last one), the planner fills it with the values that the \
                      MEETS lists force. This gap has no completion by at most three values: the \
                      problem must give the timeline's values there.",
    },
    CodeInfo {
        code: "E0907",
        title: "an observed timeline has several completions",
        explanation: "A gap between the facts of an observed timeline could be filled by more than \
                      one shortest sequence of values; the planner does not choose what nature \
                      does. Give the missing facts in the problem.",
    },
    CodeInfo {
        code: "E0908",
        title: "the planner needs a domain and a problem",
        explanation: "`tgac plan` and `tgac solve DOMAIN PROBLEM.pdl` take one domain (.ddl) and \
                      one problem (.pdl) of that domain.",
    },
    CodeInfo {
        code: "E0909",
        title: "the controllability check failed",
        explanation: "Lowering or solving a candidate plan failed (for example an \
                      `--uncontrollable` entry names no value of the domain). The diagnostics of \
                      the lowering follow.",
    },
    CodeInfo {
        code: "E0910",
        title: "a goal cannot be met in time (a lower bound from the domain)",
        explanation: "Before searching, the planner bounds from below when each goal can end in \
                      the run where nature takes its longest durations, which every dynamically \
                      controllable plan must survive (without `--uncontrollable` and `<u>` \
                      values, every value at its shortest). The bound follows the goal's \
                      synchronizations to a token inside it during which the most timelines \
                      are known (the GOAC picture's `Camera.TakingPicture`, the robot `At` its \
                      place, the platine `PointingAt` its angles), the transitions each timeline \
                      needs to get there from its fact at time 0 or from the goal before (a \
                      `GoingTo` between two places, held at `PointingAt(0, 0)` by its \
                      synchronization, so the platine turns back and forth around it), and the \
                      goals of one timeline one after the other. When the bound passes the \
                      latest end the goal's window allows (the horizon, its `AT` bounds, the \
                      observed windows its synchronizations must lie within), no plan exists: \
                      the message names the goal, the bound and the window. The same bound \
                      prunes partial plans during the search (docs/planner.md, \"Proofs that no \
                      plan exists\").",
    },
    CodeInfo {
        code: "E0911",
        title: "a timeline cannot hold a goal's tokens in time (a lower bound from the domain)",
        explanation: "Before searching, the planner puts on each planned timeline the tokens a \
                      goal's synchronizations force and the facts, at nature's longest \
                      durations. Two tokens of one timeline with different values cannot \
                      overlap: where the bounds allow only one order, the second starts at \
                      least the cheapest path of transitions after the first, and a value every \
                      such path takes (the `Mounting` between `Mounted(T1)` and `Mounted(T3)`) \
                      adds its token and its synchronization's between them. When the tokens \
                      cannot be sequenced before the horizon (or their windows), no plan \
                      exists: the message names the timeline, its tokens in their order, the \
                      bound and the horizon (docs/planner.md, \"Proofs that no plan exists\").",
    },
    CodeInfo {
        code: "W0901",
        title: "a parameter constraint is ignored by the planner",
        explanation: "The planner's parameter store keeps equalities, disequalities and orderings \
                      between single variables and constants. A linear constraint with several \
                      terms is not represented, so the plan may violate it.",
    },
    CodeInfo {
        code: "W0902",
        title: "gaps of an observed timeline were completed",
        explanation: "The problem leaves gaps between the facts of an observed timeline (the GOAC \
                      problems with 2-4 windows list `Visible` windows and nothing between them). \
                      The planner filled each gap with the only values its MEETS lists allow (here \
                      `None`) and says so. PLATINUm refuses such problems.",
    },
    CodeInfo {
        code: "W0903",
        title: "a fact narrows nature on a planned timeline",
        explanation: "A fact on a value whose end nature decides gives end bounds narrower than \
                      the value's duration (`_Visible() [20, 80]`, a fact `AT [0, +INF] [25, 30] \
                      [1, +INF]`): nature's word that the window ends within [25, 30]. The planner \
                      reads it so (docs/planner.md, \"Facts\"), but a plan can carry it only on an \
                      observed timeline: on a planned one a `<u>` token's own bounds are \
                      requirements on nature, which nature may break, so the plans found may be \
                      rejected as not controllable (E0905). Give the timeline the `uncontrollable` \
                      label.",
    },
];
