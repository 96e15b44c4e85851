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
        let bad = |message: String| Err(Error::parse(name, no, message));
        let Some((motion, number)) = line.rsplit_once('\t') else {
            return bad(format!("expected motion<TAB>{what}"));
        };
        if motion.contains('\t') {
            return bad(format!(
                "expected motion<TAB>{what}, found {} fields (a motion's name holds no tab)",
                line.split('\t').count()
            ));
        }
        let motion = normalize(motion);
        if motion.is_empty() {
            return bad("expected a motion name before the tab".into());
        }
        let n = check(number.trim()).map_err(|m| Error::parse(name, no, m))?;
        if let Some(noun) = once
            && let Some(first) = lines.insert(motion.to_string(), no)
        {
            return bad(format!(
                "`{}` has a {noun} already, on line {first}: expected one line for each motion",
                crate::error::excerpt(&motion)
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
