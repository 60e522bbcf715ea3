// A lamp that breaks for good: nothing leads out of Broken.
DOMAIN OneWay {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE SingletonStateVariable LampType (Off(), On(), Broken()) {
        VALUE Off() [1, +INF] MEETS { On(); }
        VALUE On() [1, +INF] MEETS { Off(); Broken(); }
    }
    COMPONENT Lamp {FLEXIBLE lamp(functional)} : LampType;
}
