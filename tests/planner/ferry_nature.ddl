// The ferry of ferry.ddl, where the weather decides how long the open sea takes (<u>).
// The open sea is listed first here.
DOMAIN Ferry {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE SingletonStateVariable FerryType (Docked(), Channel(), OpenSea(), Moored()) {
        VALUE Docked() [1, +INF] MEETS { OpenSea(); Channel(); }
        VALUE Channel() [10, 10] MEETS { Moored(); }
        VALUE <u> OpenSea() [5, 20] MEETS { Moored(); }
        VALUE Moored() [1, +INF] MEETS { Docked(); }
    }
    COMPONENT Ferry {FLEXIBLE ferry(functional)} : FerryType;
}
