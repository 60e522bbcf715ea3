//! Byte-mutation fuzzing of the network reader, end to end (see `tgac::fuzzing`).
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    tgac::fuzzing::run(tgac::fuzzing::Target::Network, data);
});
