//! `motion.txt` and `utensils.txt` on arbitrary text.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(m) = foon::formats::read_motions_str(text, "motion.txt") {
        assert!(m.rates.values().all(|r| (0.0..=1.0).contains(r)));
    }
    let _ = foon::formats::read_utensils_str(text, "utensils.txt");
});
