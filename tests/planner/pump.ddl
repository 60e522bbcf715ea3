// A pump with a fixed cycle (fill 10 s, run 20 s, drain 5 s) on a horizon of 71 s, which
// no sequence of its phases from time 0 ends at exactly: its timeline ends with its last
// token, before the horizon, as PLATINUm's plans end.
DOMAIN Pump {
    TEMPORAL_MODULE temporal_module = [0, 71], 71;
    COMP_TYPE SingletonStateVariable PumpType (Fill(), Run(), Drain()) {
        VALUE Fill() [10, 10] MEETS { Run(); }
        VALUE Run() [20, 20] MEETS { Drain(); }
        VALUE Drain() [5, 5] MEETS { Fill(); }
    }
    COMPONENT Pump {FLEXIBLE pump(functional)} : PumpType;
}
