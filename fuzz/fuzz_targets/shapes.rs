//! Structure-aware fuzzing: an arbitrary domain and plan (`tgac_fuzz::Shape`)
//! printed back as DDL, a tgac PLAN unit and PLATINUm plan text, run end to end.
#![no_main]
use tgac::fuzzing::{Target, run_files};
libfuzzer_sys::fuzz_target!(|shape: tgac_fuzz::Shape| {
    let (ddl, unit, platinum) = shape.print();
    run_files(Target::Ddl, &[("shape.ddl", ddl.as_bytes())]);
    run_files(Target::Plan, &[("shape.ddl", ddl.as_bytes()), ("shape.tplan", unit.as_bytes())]);
    run_files(Target::Platinum, &[("shape.plan", platinum.as_bytes())]);
});
