//! The FOON reader on arbitrary bytes (both dialects). Besides "no panic":
//! whatever it accepts must write back as FOON text that reads to the same
//! units (the emitter and the reader agree).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = foon::FoonBuilder::default();
    if foon::formats::read_foon(data, "fuzz.txt", &mut b).is_err() {
        return;
    }
    let f = b.finish();
    let ids: Vec<_> = f.unit_ids().collect();
    let mut text = String::new();
    foon::formats::foon_text::write_units(&f, &ids, &mut text);
    let again = foon::formats::read_foon_str(&text, "again.txt").expect("written FOON reads back");
    assert_eq!(again.units().len(), f.units().len());
    assert_eq!(again.objects().len(), f.objects().len());
});
