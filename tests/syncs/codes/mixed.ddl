// Act's numeric parameter is On's enumeration literal (one variable `?a`), and not 1.
DOMAIN Codes {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    PAR_TYPE NumericParameterType low = [0, 2];
    PAR_TYPE EnumerationParameterType high = {A, B};
    COMP_TYPE SingletonStateVariable RType (Idle(), Act(low), Rest()) {
        VALUE Idle() [1, 30] MEETS { Act(?a); }
        VALUE Act(?a) [1, 30] MEETS { Rest(); }
        VALUE Rest() [0, +INF] MEETS { Idle(); }
    }
    COMP_TYPE SingletonStateVariable TType (Off(), On(high), Rest()) {
        VALUE Off() [1, 30] MEETS { On(?b); }
        VALUE On(?b) [1, +INF] MEETS { Off(); Rest(); }
        VALUE Rest() [0, +INF] MEETS { Off(); }
    }
    COMPONENT R {FLEXIBLE r(functional)} : RType;
    COMPONENT T {FLEXIBLE t(functional)} : TType;
    SYNCHRONIZE R.r {
        VALUE Act(?a) {
            cd T.t.On(?a);
            DURING [0, +INF] [0, +INF] cd;
            ?a != 1;
        }
    }
}
