// Resources are checked and grounded as resource timelines; a synchronization triggered
// on a resource's own token is not supported (E0228).
DOMAIN Res {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    PAR_TYPE NumericParameterType n = [0, 10];
    COMP_TYPE RenewableResource Battery (10)
    COMP_TYPE ConsumableResource Fuel (0, 100, 50);
    COMP_TYPE ConsumableResource Water (0, 100);
    COMP_TYPE SingletonStateVariable T (Work(n), Rest()) {
        VALUE Work(?x) [1, 10] MEETS { Rest(); }
        VALUE Rest() [1, +INF] MEETS { Work(?y); }
    }
    COMPONENT c {FLEXIBLE t()} : T;
    COMPONENT bat {ESTA_LIGHT level()} : Battery;
    COMPONENT fuel {ESTA_LIGHT_MAX_CONSUMPTION tank()} : Fuel;
    COMPONENT water {ESTA_LIGHT_MAX_CONSUMPTION tank()} : Water;
    SYNCHRONIZE c.t {
        VALUE Work(?x) {
            r <!> bat.level.REQUIREMENT(?a);
            f <!> fuel.tank.CONSUMPTION(?b);
            p <!> fuel.tank.PRODUCTION(?c);
            EQUALS r;
            DURING [0, +INF] [0, +INF] f;
            ?a = 2 * ?x;
            ?b <= 10;
            ?c <= 10;
        }
    }
    SYNCHRONIZE fuel.tank {
        VALUE PRODUCTION(?amount) { // error: E0228
            w <!> c.t.Rest();
            EQUALS w;
            ?amount = 10;
        }
    }
}
