// two_arms.ddl with a choice the plan cannot see (docs/resources.md, *Resources in
// PLATINUm's plans*): the right weld requires 7 or, in an alternative body, 3. A plan
// without the resource timeline does not say which body holds, so its resource tokens are
// not derived (W0334) and its profile is not checked (W0332).
DOMAIN TwoArmsChoice {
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
        VALUE Weld() {
            r <!> Power.energy.REQUIREMENT(?a = 3);
            EQUALS r;
        }
    }
}
