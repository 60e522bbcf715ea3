//! Byte-mutation fuzzing of the pdl reader, end to end (see `tgac::fuzzing`).
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    tgac::fuzzing::run(tgac::fuzzing::Target::Pdl, data);
});
