// Two arms whose welds each REQUIREMENT 7 of a capacity of 10 (docs/resources.md): the
// requirements of two timelines may overlap, so the resource is not grounded away, and
// `tgac plan` orders the welds (precedence-constraint posting on the minimal critical
// set of the two). The left arm's weld is nature's.
DOMAIN TwoArms {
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
