// A consumable resource (docs/resources.md): a tank of [0, 10] that starts at 5, filled by
// a pump (PRODUCTION of 5) and emptied by a sprayer (CONSUMPTION of 8).
DOMAIN Tank {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE ConsumableResource Water (0, 10, 5)
    COMP_TYPE SingletonStateVariable PumpType (Off(), Pumping()) {
        VALUE Off() [1, +INF] MEETS { Pumping(); }
        VALUE Pumping() [5, 10] MEETS { Off(); }
    }
    COMP_TYPE SingletonStateVariable SprayerType (Off(), Spraying()) {
        VALUE Off() [1, +INF] MEETS { Spraying(); }
        VALUE Spraying() [5, 10] MEETS { Off(); }
    }
    COMPONENT Pump {FLEXIBLE pump(functional)} : PumpType;
    COMPONENT Sprayer {FLEXIBLE sprayer(functional)} : SprayerType;
    COMPONENT Water {ESTA_LIGHT_MAX_CONSUMPTION tank()} : Water;
    SYNCHRONIZE Pump.pump {
        VALUE Pumping() {
            p <!> Water.tank.PRODUCTION(?a = 5);
            EQUALS p;
        }
    }
    SYNCHRONIZE Sprayer.sprayer {
        VALUE Spraying() {
            c <!> Water.tank.CONSUMPTION(?a = 8);
            EQUALS c;
        }
    }
}
