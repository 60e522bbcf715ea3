// Two arms whose welds each REQUIREMENT 7 of a capacity of 10 while they last, as in
// two_arms.ddl, but the requirement does not equal the weld: the left (nature's) weld
// holds its requirement DURING it, the right weld's starts with it (START-START [0, 0])
// and ends within it. The requirements have starts and ends of their own, so the
// automata give each a token automaton of its own (docs/resources.md, *The resource
// observer*).
DOMAIN ArmsDuring {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE RenewableResource Energy (10)
    COMP_TYPE SingletonStateVariable ArmType (Idle(), Weld()) {
        VALUE Idle() [1, +INF] MEETS { Weld(); }
        VALUE Weld() [5, 10] MEETS { Idle(); }
    }
    COMP_TYPE SingletonStateVariable NatureArmType (Idle(), _Weld()) {
        VALUE Idle() [1, +INF] MEETS { _Weld(); }
        VALUE _Weld() [5, 10] MEETS { Idle(); }
    }
    COMPONENT Left {FLEXIBLE arm(functional)} : NatureArmType;
    COMPONENT Right {FLEXIBLE arm(functional)} : ArmType;
    COMPONENT Power {ESTA_LIGHT energy()} : Energy;
    SYNCHRONIZE Left.arm {
        VALUE _Weld() {
            r <!> Power.energy.REQUIREMENT(?a = 7);
            CONTAINS [0, +INF] [0, +INF] r;
        }
    }
    SYNCHRONIZE Right.arm {
        VALUE Weld() {
            r <!> Power.energy.REQUIREMENT(?a = 7);
            START-START [0, 0] r;
            CONTAINS [0, +INF] [0, +INF] r;
        }
    }
}
