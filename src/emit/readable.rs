//! What a person reads, in one place for every printer: numbers (integers
//! as integers, probabilities to 3 significant digits, times rounded),
//! counts with their nouns, lists bounded in length, and labels with their
//! control characters escaped before they reach a terminal.
//!
//! | value | printed | function |
//! |---|---|---|
//! | 25.0, 1.0 | `25`, `1` | [`number`] |
//! | 0.125, 1.828e-10 | `0.125`, `1.83e-10` | [`probability`] |
//! | 22.4226 | `22.4` | [`number`] |
//! | 0.0907 ms, 5.108 ms, 1234 ms | `0.09 ms`, `5.11 ms`, `1.23 s` | [`duration`] |
//! | 0.090735 ms in JSON | `0.091` (a number still) | [`json_ms`] |
//! | 178,147,885 bytes | `170 MiB` | [`mib`] |
//! | a label with a bell | `a\x07b` | [`printable`] |

use std::borrow::Cow;

pub use crate::util::words::{LIST_MAX, OBJECT_SEP, bounded, count, more, noun};

/// Significant digits of a number that is not an integer.
pub const SIGNIFICANT: usize = 3;

/// `x` for a person: an integer as an integer (`25`, not `25.000000`);
/// otherwise [`SIGNIFICANT`] significant digits, trailing zeros dropped,
/// in scientific notation below 0.001 (`1.83e-10`); never fewer digits
/// than the integer part has (`1235`, not `1.24e3`).
pub fn number(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    if x.fract() == 0.0 && x.abs() < 1e15 {
        return format!("{}", x as i64);
    }
    let magnitude = x.abs().log10().floor() as i32;
    if x.abs() < 1e-3 {
        return scientific(x);
    }
    let decimals = (SIGNIFICANT as i32 - 1 - magnitude).max(0) as usize;
    trim(format!("{x:.decimals$}"))
}

/// A probability (or any rate between 0 and 1): as `number`, so `1`,
/// `0.9`, `0.125`, `1.83e-10`.
pub fn probability(p: f64) -> String {
    number(p)
}

fn scientific(x: f64) -> String {
    let s = format!("{x:.prec$e}", prec = SIGNIFICANT - 1);
    match s.split_once('e') {
        Some((mantissa, exp)) => format!("{}e{exp}", trim(mantissa.to_string())),
        None => s,
    }
}

/// Drops trailing zeros after a decimal point, and the point if nothing is
/// left after it.
fn trim(s: String) -> String {
    if !s.contains('.') {
        return s;
    }
    let t = s.trim_end_matches('0').trim_end_matches('.');
    if t == "-0" { "0".into() } else { t.to_string() }
}

/// A time for a person: milliseconds to 3 significant digits and at most 2
/// decimals (`0.09 ms`, `5.11 ms`, `511 ms`), `< 0.01 ms` below that,
/// seconds from 1 s on (`1.23 s`).
pub fn duration(seconds: f64) -> String {
    let ms = seconds * 1e3;
    if ms < 0.005 {
        "< 0.01 ms".into()
    } else if ms < 1e3 {
        let magnitude = ms.log10().floor() as i32;
        let decimals = (SIGNIFICANT as i32 - 1 - magnitude).clamp(0, 2) as usize;
        format!("{} ms", trim(format!("{ms:.decimals$}")))
    } else {
        format!("{} s", number(round_to(seconds, SIGNIFICANT)))
    }
}

/// `x` rounded to `digits` significant digits.
fn round_to(x: f64, digits: usize) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(digits as i32 - 1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

/// A time in milliseconds as JSON gives it: a number, rounded to 3
/// decimals (a microsecond), so `0.091` and not `0.09073500000000001`.
pub fn json_ms(seconds: f64) -> f64 {
    (seconds * 1e6).round() / 1e3
}

/// `s` with its control characters escaped (`\x07`, `\n`, `\t`, `\u{85}`),
/// for a terminal: a label read from a file cannot ring the bell, move the
/// cursor or break a table's line. Borrowed when there is nothing to escape.
pub fn printable(s: &str) -> Cow<'_, str> {
    escaped(s, false)
}

/// `printable` for text of several lines: line ends are kept, every
/// other control character escaped.
pub fn printable_lines(s: &str) -> Cow<'_, str> {
    escaped(s, true)
}

/// [`printable`], or with `lines` [`printable_lines`].
fn escaped(s: &str, lines: bool) -> Cow<'_, str> {
    let kept = |c: char| !c.is_control() || (lines && c == '\n');
    if s.chars().all(kept) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            c if kept(c) => out.push(c),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x80 => out.push_str(&format!("\\x{:02x}", c as u32)),
            c => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_for_people() {
        assert_eq!(number(25.0), "25");
        assert_eq!(number(1.0), "1");
        assert_eq!(number(0.12), "0.12");
        assert_eq!(number(0.125), "0.125");
        assert_eq!(number(22.422585120849988), "22.4");
        assert_eq!(number(1234.56), "1235");
        assert_eq!(number(0.9996), "1");
        assert_eq!(probability(1.8280792200314894e-10), "1.83e-10");
        assert_eq!(probability(0.00012), "1.2e-4");
        assert_eq!(probability(0.001), "0.001");
        assert_eq!(probability(0.0), "0");
    }

    #[test]
    fn times_for_people_and_programs() {
        assert_eq!(duration(0.000_090_735), "0.09 ms");
        assert_eq!(duration(0.005_108), "5.11 ms");
        assert_eq!(duration(0.051_08), "51.1 ms");
        assert_eq!(duration(0.510_8), "511 ms");
        assert_eq!(duration(1.234), "1.23 s");
        assert_eq!(duration(0.000_000_1), "< 0.01 ms");
        assert_eq!(json_ms(0.000_090_735_000_000_01), 0.091);
        assert_eq!(json_ms(0.005_108_011), 5.108);
    }

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(printable("salad"), "salad");
        assert_eq!(printable("a\x07b\tc\nd"), "a\\x07b\\tc\\nd");
        assert_eq!(printable("x\u{85}"), "x\\u{85}");
        assert_eq!(printable_lines("a\x1b[31m\nb"), "a\\x1b[31m\nb");
    }
}
