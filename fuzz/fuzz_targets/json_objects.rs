//! `kitchen.json` / goal lists on arbitrary text: Ok or a located error.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Err(foon::Error::Parse(e)) = foon::formats::read_objects_str(text, "fuzz.json") {
        assert!(e.line >= 1);
    }
});
