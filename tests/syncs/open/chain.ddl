// Act lies during an On of the same parameter (`?a = ?b`: one variable for both),
// and each On of T lies during an On of U of another parameter (`?b != ?c`).
DOMAIN Open {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    PAR_TYPE NumericParameterType bit = [0, 1];
    COMP_TYPE SingletonStateVariable RType (Idle(), Act(bit), Rest()) {
        VALUE Idle() [1, 30] MEETS { Act(?a); }
        VALUE Act(?a) [1, 30] MEETS { Rest(); }
        VALUE Rest() [0, +INF] MEETS { Idle(); }
    }
    COMP_TYPE SingletonStateVariable TType (Off(), On(bit), Rest()) {
        VALUE Off() [1, 30] MEETS { On(?b); }
        VALUE On(?b) [1, +INF] MEETS { Off(); Rest(); }
        VALUE Rest() [0, +INF] MEETS { Off(); }
    }
    COMPONENT R {FLEXIBLE r(functional)} : RType;
    COMPONENT T {FLEXIBLE t(functional)} : TType;
    COMPONENT U {FLEXIBLE u(functional)} : TType;
    SYNCHRONIZE R.r {
        VALUE Act(?a) {
            cd T.t.On(?b);
            DURING [0, +INF] [0, +INF] cd;
            ?a = ?b;
        }
    }
    SYNCHRONIZE T.t {
        VALUE On(?b) {
            cu U.u.On(?c);
            DURING [0, +INF] [0, +INF] cu;
            ?b != ?c;
        }
    }
}
