// A tool swap inside an assembly (docs/planner.md, "Search": forced content). The job
// needs the arm at A with tool T1 (the human's first task while it is there, the third and
// fourth with T1 still mounted), then at B with tool T2. Between `Mounted(T1)` and
// `Mounted(T2)` every path of transitions takes a `Mounting`, whose synchronization makes a
// new `_Swap` of the human, which holds the arm at the changer C: the arm must go A, C, B,
// which no network knows before the `Mounting` exists. Taken at its time, the tool's gap
// came after the arm's gap from A to B had been closed by a direct move, and the search
// went back through the human's gaps before it reopened it (2,420 partial plans).
DOMAIN ToolSwap {
    TEMPORAL_MODULE temporal_module = [0, 300], 300;
    PAR_TYPE EnumerationParameterType place = {Home, A, B, C};
    PAR_TYPE EnumerationParameterType tool = {T1, T2};
    COMP_TYPE SingletonStateVariable JobType (None(), Job()) {
        VALUE None() [1, +INF] MEETS { Job(); }
        VALUE Job() [1, +INF] MEETS { None(); }
    }
    COMP_TYPE SingletonStateVariable ArmType (At(place), _Move(place, place)) {
        VALUE At(?p) [1, +INF] MEETS { _Move(?from, ?to); ?from = ?p; }
        VALUE _Move(?from, ?to) [5, 10] MEETS { At(?p); ?p = ?to; }
    }
    COMP_TYPE SingletonStateVariable ToolType (Mounted(tool), Mounting(tool, tool)) {
        VALUE Mounted(?t) [1, +INF] MEETS { Mounting(?old, ?new); ?old = ?t; ?new != ?t; }
        VALUE Mounting(?old, ?new) [1, 60] MEETS { Mounted(?t); ?t = ?new; }
    }
    COMP_TYPE SingletonStateVariable HumanType (Idle(), _Swap(), _T1(), _T2(), _T3(), _T4()) {
        VALUE Idle() [1, +INF] MEETS { _Swap(); _T1(); _T2(); _T3(); _T4(); }
        VALUE _Swap() [5, 20] MEETS { Idle(); }
        VALUE _T1() [2, 10] MEETS { Idle(); }
        VALUE _T2() [2, 10] MEETS { Idle(); }
        VALUE _T3() [2, 10] MEETS { Idle(); }
        VALUE _T4() [2, 10] MEETS { Idle(); }
    }
    COMPONENT Job {FLEXIBLE job(functional)} : JobType;
    COMPONENT Arm {FLEXIBLE arm(functional)} : ArmType;
    COMPONENT Tool {FLEXIBLE tool(functional)} : ToolType;
    COMPONENT Human {FLEXIBLE human(functional)} : HumanType;
    SYNCHRONIZE Job.job {
        VALUE Job() {
            a Arm.arm.At(?pa);
            ta Tool.tool.Mounted(?t1);
            b Arm.arm.At(?pb);
            tb Tool.tool.Mounted(?t2);
            h1 Human.human._T1();
            h2 Human.human._T2();
            h3 Human.human._T3();
            h4 Human.human._T4();
            CONTAINS [0, +INF] [0, +INF] a;
            CONTAINS [0, +INF] [0, +INF] b;
            CONTAINS [0, +INF] [0, +INF] h1;
            CONTAINS [0, +INF] [0, +INF] h2;
            CONTAINS [0, +INF] [0, +INF] h3;
            CONTAINS [0, +INF] [0, +INF] h4;
            a BEFORE [0, +INF] b;
            a DURING [0, +INF] [0, +INF] ta;
            b DURING [0, +INF] [0, +INF] tb;
            h1 BEFORE [0, +INF] h2;
            h1 DURING [0, +INF] [0, +INF] a;
            h3 DURING [0, +INF] [0, +INF] ta;
            h4 DURING [0, +INF] [0, +INF] ta;
            h2 BEFORE [0, +INF] h3;
            h3 BEFORE [0, +INF] h4;
            ?pa = A;
            ?pb = B;
            ?t1 = T1;
            ?t2 = T2;
        }
    }
    SYNCHRONIZE Tool.tool {
        VALUE Mounting(?old, ?new) {
            s <!> Human.human._Swap();
            CONTAINS [0, +INF] [0, +INF] s;
        }
    }
    SYNCHRONIZE Human.human {
        VALUE _Swap() {
            c Arm.arm.At(?p);
            DURING [0, +INF] [0, +INF] c;
            ?p = C;
        }
    }
}
