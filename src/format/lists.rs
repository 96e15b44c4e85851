//! The line lists: `motion.txt` (`motion<TAB>success rate`), cost lists
//! (`motion<TAB>cost`) and `utensils.txt` (one utensil label per line). `#`
//! comments and blank lines are allowed in all. A motion list or a cost list
//! may also be a JSON object of motion → number, as the lab's
//! `motion_cost.json` is: one reader takes both forms, told apart by the
//! first character, so every command that takes `--motions` or `--costs`
//! reads either.

use crate::error::{Error, Result};
use crate::util::intern::normalize;
use rustc_hash::FxHashMap;

pub use crate::model::lists::{MotionCosts, MotionDurations, SuccessRates, Utensils};

fn content_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    // A byte-order mark is an editor's, not the list's.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l)))
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'))
}

/// `motion<TAB>number` lines, each number checked by `check` (which says
/// what is wrong with it); `what` names the number in messages. With
/// `once` (the number's noun), a motion on two lines is an error at the
/// second (else the last line wins, as the lab's lists have always been
/// read).
fn read_motion_numbers(
    text: &str,
    name: &str,
    what: &str,
    once: Option<&str>,
    check: impl Fn(&str) -> Result<f64, String>,
) -> Result<FxHashMap<String, f64>> {
    let mut numbers = FxHashMap::default();
    let mut lines: FxHashMap<String, usize> = FxHashMap::default();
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
        if let Some(noun) = once
            && let Some(first) = lines.insert(motion.to_string(), no)
        {
            return Err(Error::parse(
                name,
                no,
                format!(
                    "`{}` has a {noun} already, on line {first}: expected one line for each motion",
                    crate::error::excerpt(&motion)
                ),
            ));
        }
        numbers.insert(motion.into_owned(), n);
    }
    Ok(numbers)
}

/// Whether a list is the JSON form (an object), by its first character.
fn is_json_object(text: &str) -> bool {
    text.strip_prefix('\u{feff}')
        .unwrap_or(text)
        .trim_start()
        .starts_with('{')
}

/// The line of the first `"key"` in `text` (1 when not found as written:
/// the key was spelled with escapes).
fn key_line(text: &str, key: &str) -> usize {
    let quoted = format!("\"{key}\"");
    text.find(&quoted)
        .map_or(1, |at| 1 + text[..at].matches('\n').count())
}

/// A JSON object of motion → number, each number checked by `check`;
/// `what` names the number in messages.
fn read_motion_json(
    text: &str,
    name: &str,
    what: &str,
    check: impl Fn(f64) -> bool,
) -> Result<FxHashMap<String, f64>> {
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    let map: std::collections::BTreeMap<String, f64> = serde_json::from_str(body).map_err(|e| {
        Error::parse(
            name,
            e.line().max(1),
            format!(
                "{e}; expected a JSON object {{\"motion\": {what}, ...}} or motion<TAB>{what} lines"
            ),
        )
    })?;
    let mut numbers = FxHashMap::default();
    for (motion, n) in map {
        let line = key_line(body, &motion);
        if !check(n) {
            return Err(Error::parse(
                name,
                line,
                format!(
                    "the {what} of `{}` is {n}, not {}",
                    crate::error::excerpt(&motion),
                    if what == "cost" {
                        format!("a number from 0 to {MAX_COST:e}")
                    } else {
                        "in [0, 1]".to_string()
                    }
                ),
            ));
        }
        let m = normalize(&motion);
        if m.is_empty() {
            return Err(Error::parse(name, line, "a motion with an empty name"));
        }
        numbers.insert(m.into_owned(), n);
    }
    Ok(numbers)
}

/// Parses a motion list: `motion<TAB>success rate` lines (the form of
/// `motion.txt`) or a JSON object of motion → rate; each rate in [0, 1].
/// `name` is used in errors.
pub fn read_motions_str(text: &str, name: &str) -> Result<SuccessRates> {
    if is_json_object(text) {
        let rates = read_motion_json(text, name, "success rate", |r| (0.0..=1.0).contains(&r))?;
        return Ok(SuccessRates { rates });
    }
    let rates = read_motion_numbers(text, name, "success rate", None, |s| {
        let r: f64 = s.parse().map_err(|_| {
            format!(
                "success rate `{}` is not a number in [0, 1]",
                crate::error::excerpt(s)
            )
        })?;
        if (0.0..=1.0).contains(&r) {
            Ok(r)
        } else {
            // The text as written, cut short: a rate of 400 nines is
            // `inf` as a number, and a finite huge one prints all its digits.
            Err(format!(
                "success rate {} is not in [0, 1]",
                crate::error::excerpt(s)
            ))
        }
    })?;
    Ok(SuccessRates { rates })
}

/// The largest cost a unit may have: sums over a million units stay exact
/// enough to compare.
pub const MAX_COST: f64 = 1e9;

/// Per-motion costs for `min-cost`: `motion<TAB>cost` per line, or the
/// lab's JSON object of motion → cost (`motion_cost.json`); a cost a number
/// from 0 to `MAX_COST`. Unlisted motions cost 1.
pub fn read_costs_str(text: &str, name: &str) -> Result<MotionCosts> {
    if is_json_object(text) {
        return Ok(MotionCosts {
            per_motion: read_motion_json(text, name, "cost", |c| (0.0..=MAX_COST).contains(&c))?,
            default: 1.0,
        });
    }
    let per_motion = read_motion_numbers(text, name, "cost", None, |s| {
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
/// seconds a number above 0 and at most `MAX_SECONDS`, kept to the
/// millisecond (at least one).
pub fn read_durations_str(text: &str, name: &str) -> Result<MotionDurations> {
    let seconds = read_motion_numbers(text, name, "seconds", Some("duration"), |s| {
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
    fn both_forms_are_one_reader() {
        let json = "\u{feff}{\n  \"Chop\": 0.9,\n  \"scoop and pour\": 0.4\n}\n";
        let text = "chop\t0.9\nscoop and pour\t0.4\n";
        let (a, b) = (
            read_costs_str(json, "c.json").unwrap(),
            read_costs_str(text, "c.txt").unwrap(),
        );
        assert_eq!(a.per_motion, b.per_motion);
        let (a, b) = (
            read_motions_str(json, "m.json").unwrap(),
            read_motions_str(text, "m.txt").unwrap(),
        );
        assert_eq!(a.rates, b.rates);
        // A bad number is named at its key's line.
        assert_eq!(
            read_motions_str("{\n\"chop\": 0.5,\n\"mix\": 2\n}", "m.json")
                .unwrap_err()
                .to_string(),
            "m.json:3: the success rate of `mix` is 2, not in [0, 1]"
        );
        assert_eq!(
            read_costs_str("{\"chop\": -1}", "c.json")
                .unwrap_err()
                .to_string(),
            "c.json:1: the cost of `chop` is -1, not a number from 0 to 1e9"
        );
        let e = read_costs_str("{\"chop\": \"fast\"}", "c.json").unwrap_err();
        assert!(e.to_string().starts_with("c.json:1: "), "{e}");
        assert!(e.to_string().contains("expected a JSON object"), "{e}");
    }

    #[test]
    fn utensils_are_normalized() {
        let u = read_utensils_str("Bowl \r\n\n# x\nmixing bowl\n", "u.txt").unwrap();
        assert!(u.labels.contains("bowl") && u.labels.contains("mixing bowl"));
        assert_eq!(u.labels.len(), 2);
    }
}
