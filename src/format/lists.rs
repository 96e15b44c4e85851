//! The two line lists: `motion.txt` (`motion<TAB>success rate`) and
//! `utensils.txt` (one utensil label per line). `#` comments and blank lines
//! are allowed in both.

use crate::error::{Error, Result};
use crate::util::intern::normalize;
use rustc_hash::FxHashMap;

pub use crate::model::lists::{MotionCosts, MotionDurations, Motions, Utensils};

fn content_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    // A byte-order mark is an editor's, not the list's.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l)))
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'))
}

/// `motion<TAB>number` lines, each number checked by `check` (which says
/// what is wrong with it); `what` names the number in messages.
fn read_motion_numbers(
    text: &str,
    name: &str,
    what: &str,
    check: impl Fn(&str) -> Result<f64, String>,
) -> Result<FxHashMap<String, f64>> {
    let mut numbers = FxHashMap::default();
    for (no, line) in content_lines(text) {
        let Some((motion, number)) = line.rsplit_once('\t') else {
            return Err(Error::parse(
                name,
                no,
                format!("expected motion<TAB>{what}"),
            ));
        };
        if motion.contains('\t') {
            return Err(Error::parse(
                name,
                no,
                format!(
                    "expected motion<TAB>{what}, found {} fields (a motion's name holds no tab)",
                    line.split('\t').count()
                ),
            ));
        }
        let motion = normalize(motion);
        if motion.is_empty() {
            return Err(Error::parse(
                name,
                no,
                "expected a motion name before the tab",
            ));
        }
        let n = check(number.trim()).map_err(|m| Error::parse(name, no, m))?;
        numbers.insert(motion.into_owned(), n);
    }
    Ok(numbers)
}

/// Parses the text of `motion.txt` (`motion<TAB>success rate` lines, each rate
/// in [0, 1]); `name` is used in errors.
pub fn read_motions_str(text: &str, name: &str) -> Result<Motions> {
    let rates = read_motion_numbers(text, name, "success rate", |s| {
        let r: f64 = s.parse().map_err(|_| {
            format!(
                "success rate `{}` is not a number in [0, 1]",
                crate::error::excerpt(s)
            )
        })?;
        if (0.0..=1.0).contains(&r) {
            Ok(r)
        } else {
            Err(format!("success rate {r} is not in [0, 1]"))
        }
    })?;
    Ok(Motions { rates })
}

/// The largest cost a unit may have: sums over a million units stay exact
/// enough to compare.
pub const MAX_COST: f64 = 1e9;

/// Per-motion costs for `min-cost`: `motion<TAB>cost` per line, a cost a
/// number from 0 to [`MAX_COST`]. Unlisted motions cost 1.
pub fn read_costs_str(text: &str, name: &str) -> Result<MotionCosts> {
    let per_motion = read_motion_numbers(text, name, "cost", |s| {
        s.parse()
            .ok()
            .filter(|c: &f64| (0.0..=MAX_COST).contains(c))
            .ok_or_else(|| {
                format!(
                    "cost `{}` is not a number from 0 to {MAX_COST:e}",
                    crate::error::excerpt(s)
                )
            })
    })?;
    Ok(MotionCosts {
        per_motion,
        default: 1.0,
    })
}

/// The longest duration a motion may be given: about eleven and a half
/// days, past any recipe's step, and far inside a `u64` of milliseconds
/// summed over a million units.
pub const MAX_SECONDS: f64 = 1e6;

/// Per-motion durations for schedules: `motion<TAB>seconds` per line, the
/// seconds a number above 0 and at most [`MAX_SECONDS`], kept to the
/// millisecond (at least one).
pub fn read_durations_str(text: &str, name: &str) -> Result<MotionDurations> {
    let seconds = read_motion_numbers(text, name, "seconds", |s| {
        s.parse()
            .ok()
            .filter(|c: &f64| *c > 0.0 && *c <= MAX_SECONDS)
            .ok_or_else(|| {
                format!(
                    "duration `{}` is not a number of seconds above 0 and at most {MAX_SECONDS:e}",
                    crate::error::excerpt(s)
                )
            })
    })?;
    let per_motion = seconds
        .into_iter()
        .map(|(m, s)| (m, ((s * 1000.0).round() as u64).max(1)))
        .collect();
    Ok(MotionDurations { per_motion })
}

/// Parses the text of `utensils.txt`, one utensil label per line. Every line is
/// a label, so this never fails (`name` goes unused).
pub fn read_utensils_str(text: &str, _name: &str) -> Result<Utensils> {
    let labels = content_lines(text)
        .map(|(_, l)| normalize(l).into_owned())
        .collect();
    Ok(Utensils { labels })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motions_parse_and_bad_rates_are_located() {
        let m = read_motions_str("chop\t0.10\r\n# c\n\nTurn On\t1\n", "m.txt").unwrap();
        assert_eq!(m.rates["chop"], 0.1);
        assert_eq!(m.rates["turn on"], 1.0);
        let e = |t: &str| read_motions_str(t, "m.txt").unwrap_err().to_string();
        assert_eq!(
            e("chop\t0.1\nmix\tfast\n"),
            "m.txt:2: success rate `fast` is not a number in [0, 1]"
        );
        assert_eq!(
            e("mix\t1.5\n"),
            "m.txt:1: success rate 1.5 is not in [0, 1]"
        );
        assert_eq!(
            e("mix\t-0\nchop 0.1\n"),
            "m.txt:2: expected motion<TAB>success rate"
        );
        assert_eq!(
            e("\t0.5\n"),
            "m.txt:1: expected a motion name before the tab"
        );
        assert!(e("mix\tNaN\n").starts_with("m.txt:1: success rate NaN is not in"));
        // A third field was read as part of the name ("chop\t0.5" with
        // rate 9) and reported as a bad rate.
        assert_eq!(
            e("chop\t0.5\t9\n"),
            "m.txt:1: expected motion<TAB>success rate, found 3 fields (a motion's name holds no tab)"
        );
    }

    #[test]
    fn costs_parse_and_bad_costs_are_located() {
        let c = read_costs_str("Chop\t2.5\n# robot costs\npour\t0\n", "c.txt").unwrap();
        assert_eq!(
            (c.per_motion["chop"], c.per_motion["pour"], c.default),
            (2.5, 0.0, 1.0)
        );
        let e = |t: &str| read_costs_str(t, "c.txt").unwrap_err().to_string();
        assert_eq!(
            e("chop\t-1\n"),
            "c.txt:1: cost `-1` is not a number from 0 to 1e9"
        );
        assert!(e("chop\t1e308\n").starts_with("c.txt:1: cost `1e308` is not"));
        assert_eq!(
            e("chop\t1\nmix\tinf\n"),
            "c.txt:2: cost `inf` is not a number from 0 to 1e9"
        );
        assert_eq!(e("chop 1\n"), "c.txt:1: expected motion<TAB>cost");
    }

    #[test]
    fn utensils_are_normalized() {
        let u = read_utensils_str("Bowl \r\n\n# x\nmixing bowl\n", "u.txt").unwrap();
        assert!(u.labels.contains("bowl") && u.labels.contains("mixing bowl"));
        assert_eq!(u.labels.len(), 2);
    }
}
