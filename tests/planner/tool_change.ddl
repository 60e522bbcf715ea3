// A tool change between two positions of an arm: the job needs the arm at A, then at B
// with tool T2 mounted; the tool starts as T1, and mounting holds the arm at the changer C
// while the human's swap (5-40 s, nature's) lasts. At nature's longest the arm must hold,
// in this order, Home (1 s), a move (20 s), C through the swap (40 s), a move, B: B ends
// at 82 at the earliest, whatever A's place.
DOMAIN ToolChange {
    TEMPORAL_MODULE temporal_module = [0, 80], 80;
    PAR_TYPE EnumerationParameterType place = {Home, A, B, C};
    PAR_TYPE EnumerationParameterType tool = {T1, T2};
    COMP_TYPE SingletonStateVariable JobType (None(), Job()) {
        VALUE None() [1, +INF] MEETS { Job(); }
        VALUE Job() [1, +INF] MEETS { None(); }
    }
    COMP_TYPE SingletonStateVariable ArmType (At(place), _Move(place, place)) {
        VALUE At(?p) [1, +INF] MEETS { _Move(?from, ?to); ?from = ?p; ?to != ?p; }
        VALUE _Move(?from, ?to) [10, 20] MEETS { At(?p); ?p = ?to; }
    }
    COMP_TYPE SingletonStateVariable ToolType (Mounted(tool), Mounting(tool, tool)) {
        VALUE Mounted(?t) [1, +INF] MEETS { Mounting(?old, ?new); ?old = ?t; ?new != ?t; }
        VALUE Mounting(?old, ?new) [1, 60] MEETS { Mounted(?t); ?t = ?new; }
    }
    COMP_TYPE SingletonStateVariable HumanType (Idle(), _Swap()) {
        VALUE Idle() [1, +INF] MEETS { _Swap(); }
        VALUE _Swap() [5, 40] MEETS { Idle(); }
    }
    COMPONENT Job {FLEXIBLE job(functional)} : JobType;
    COMPONENT Arm {FLEXIBLE arm(functional)} : ArmType;
    COMPONENT Tool {FLEXIBLE tool(functional)} : ToolType;
    COMPONENT Human {FLEXIBLE human(functional)} : HumanType;
    SYNCHRONIZE Job.job {
        VALUE Job() {
            a Arm.arm.At(?pa);
            b Arm.arm.At(?pb);
            c Tool.tool.Mounted(?t);
            CONTAINS [0, +INF] [0, +INF] a;
            CONTAINS [0, +INF] [0, +INF] b;
            a BEFORE [0, +INF] b;
            b DURING [0, +INF] [0, +INF] c;
            ?pa = A;
            ?pb = B;
            ?t = T2;
        }
    }
    SYNCHRONIZE Tool.tool {
        VALUE Mounting(?old, ?new) {
            h Human.human._Swap();
            at Arm.arm.At(?p);
            CONTAINS [0, +INF] [0, +INF] h;
            DURING [0, +INF] [0, +INF] at;
            ?p = C;
        }
    }
}
