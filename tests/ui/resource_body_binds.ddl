// One body with two requirements that hold together (6 + 6 > 10): not grounded away (no W0205).
DOMAIN MayBindTogether {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE RenewableResource Energy (10)
    COMP_TYPE SingletonStateVariable ArmType (Idle(), Weld()) {
        VALUE Idle() [1, +INF] MEETS { Weld(); }
        VALUE Weld() [5, 10] MEETS { Idle(); }
    }
    COMPONENT Arm {FLEXIBLE arm(functional)} : ArmType;
    COMPONENT Power {ESTA_LIGHT energy()} : Energy;
    SYNCHRONIZE Arm.arm {
        VALUE Weld() {
            r <!> Power.energy.REQUIREMENT(?a = 6);
            s <!> Power.energy.REQUIREMENT(?b = 6);
            EQUALS r;
            EQUALS s;
        }
    }
}
