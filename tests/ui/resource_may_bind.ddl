// Requirements of two timelines may overlap (7 + 7 > 10): the resource is not grounded
// away (no W0205); it is grounded as a resource timeline, which the planner schedules.
DOMAIN MayBind {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE RenewableResource Energy (10)
    COMP_TYPE SingletonStateVariable ArmType (Idle(), Weld()) {
        VALUE Idle() [1, +INF] MEETS { Weld(); }
        VALUE Weld() [5, 10] MEETS { Idle(); }
    }
    COMPONENT Left {FLEXIBLE arm(functional)} : ArmType;
    COMPONENT Right {FLEXIBLE arm(functional)} : ArmType;
    COMPONENT Power {ESTA_LIGHT energy()} : Energy;
    SYNCHRONIZE Left.arm {
        VALUE Weld() {
            r <!> Power.energy.REQUIREMENT(?a = 7);
            EQUALS r;
        }
    }
    SYNCHRONIZE Right.arm {
        VALUE Weld() {
            r <!> Power.energy.REQUIREMENT(?a = 7);
            EQUALS r;
        }
    }
}
