// A ferry that crosses by one of two routes: the fixed route takes 10 min, the open
// sea 5 to 20 min. The fixed route is listed first.
DOMAIN Ferry {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE SingletonStateVariable FerryType (Docked(), Channel(), OpenSea(), Moored()) {
        VALUE Docked() [1, +INF] MEETS { Channel(); OpenSea(); }
        VALUE Channel() [10, 10] MEETS { Moored(); }
        VALUE OpenSea() [5, 20] MEETS { Moored(); }
        VALUE Moored() [1, +INF] MEETS { Docked(); }
    }
    COMPONENT Ferry {FLEXIBLE ferry(functional)} : FerryType;
}
