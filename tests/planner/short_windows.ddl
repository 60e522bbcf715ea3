// A camera whose exposure nature ends after 5 to 20 s, and that must expose while the
// observed light is on.
DOMAIN ShortWindows {
    TEMPORAL_MODULE temporal_module = [0, 100], 100;
    COMP_TYPE SingletonStateVariable LightType (Dark(), Lit()) {
        VALUE Dark() [1, +INF] MEETS { Lit(); }
        VALUE Lit() [1, +INF] MEETS { Dark(); }
    }
    COMP_TYPE SingletonStateVariable CameraType (Idle(), _Exposure()) {
        VALUE Idle() [1, +INF] MEETS { _Exposure(); }
        VALUE _Exposure() [5, 20] MEETS { Idle(); }
    }
    COMPONENT Light {FLEXIBLE light(uncontrollable)} : LightType;
    COMPONENT Camera {FLEXIBLE camera(functional)} : CameraType;
    SYNCHRONIZE Camera.camera {
        VALUE _Exposure() {
            cd0 <?> Light.light.Lit();
            DURING [0, +INF] [0, +INF] cd0;
        }
    }
}
