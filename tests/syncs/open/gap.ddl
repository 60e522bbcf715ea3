// Act lies during an On whose parameter is at least 2 larger: `?a + 2 <= ?b`, both
// in [0, 2] (only a = 0, b = 2 meets it).
DOMAIN Open {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    PAR_TYPE NumericParameterType small = [0, 2];
    COMP_TYPE SingletonStateVariable RType (Idle(), Act(small), Rest()) {
        VALUE Idle() [1, 30] MEETS { Act(?a); }
        VALUE Act(?a) [1, 30] MEETS { Rest(); }
        VALUE Rest() [0, +INF] MEETS { Idle(); }
    }
    COMP_TYPE SingletonStateVariable TType (Off(), On(small), Rest()) {
        VALUE Off() [1, 30] MEETS { On(?b); }
        VALUE On(?b) [1, +INF] MEETS { Off(); Rest(); }
        VALUE Rest() [0, +INF] MEETS { Off(); }
    }
    COMPONENT R {FLEXIBLE r(functional)} : RType;
    COMPONENT T {FLEXIBLE t(functional)} : TType;
    SYNCHRONIZE R.r {
        VALUE Act(?a) {
            cd T.t.On(?b);
            DURING [0, +INF] [0, +INF] cd;
            ?a + 2 <= ?b;
        }
    }
}
