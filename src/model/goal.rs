//! Turning what a user typed into a goal object, with a helpful message when
//! the FOON has no such object.

use crate::error::{Error, GoalError, Result, Sample};
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::util::words;

/// Finds the FOON object for a goal given in full.
pub fn find(p: &Problem, spec: &ObjectSpec) -> Result<ObjId, GoalError> {
    p.foon.find_spec(spec).ok_or_else(|| not_found(p, spec))
}

/// Finds a goal given by label: first an entry of the goal list with that
/// label, then the one FOON object of that label that no unit consumes (a
/// finished dish). Anything else is an error that lists the choices, each
/// with the `label#N` that picks it ([`numbered`]).
pub fn resolve(p: &Problem, goals: &[ObjectSpec], query: &str) -> Result<(ObjId, ObjectSpec)> {
    let q = crate::util::intern::normalize(query);
    if let Some((label, n)) = numbered(&q)
        && p.foon.names.get(&q).is_none()
    {
        return pick(p, label, n);
    }
    if let Some(spec) = goals
        .iter()
        .find(|g| crate::util::intern::normalize(&g.label) == q)
    {
        return Ok((find(p, spec).map_err(Error::Goal)?, spec.clone()));
    }
    let f = &p.foon;
    let Some(label) = f.names.get(&q) else {
        let mut e = not_found(
            p,
            &ObjectSpec {
                label: q.clone().into_owned(),
                ..Default::default()
            },
        );
        add_close_goals(&mut e, goals, &q);
        return Err(Error::Goal(e));
    };
    let with_label: Vec<ObjId> = (0..f.objects().len() as u32)
        .map(ObjId)
        .filter(|&o| f.object(o).label() == label && !f.producers(o).is_empty())
        .collect();
    let finished: Vec<ObjId> = with_label
        .iter()
        .copied()
        .filter(|&o| p.consumers(o).is_empty())
        .collect();
    match (finished.as_slice(), with_label.as_slice()) {
        ([one], _) | ([], [one]) => Ok((*one, f.object(*one).to_spec(&f.names))),
        _ if with_label.is_empty() => {
            let mut e = GoalError::NotMade {
                label: q.to_string(),
                close_goals: Vec::new(),
            };
            add_close_goals(&mut e, goals, &q);
            Err(Error::Goal(e))
        }
        _ => Err(Error::Goal(GoalError::Ambiguous {
            candidates: Sample::of(with_label.iter().map(|&o| f.describe(o)), 8),
            label: q.into_owned(),
        })),
    }
}

/// `label#N`: the label and N, counted from 1 as the ambiguity message
/// prints them (a label that itself holds `#N` is taken as the label).
pub fn numbered(query: &str) -> Option<(&str, usize)> {
    let (label, n) = query.rsplit_once('#')?;
    if n.is_empty() || !n.bytes().all(|b| b.is_ascii_digit()) || label.trim().is_empty() {
        return None;
    }
    Some((label.trim_end(), n.parse().unwrap_or(usize::MAX)))
}

/// The Nth object (from 1) of `label` that units make, in the FOON's
/// order: the numbering of the ambiguity message.
fn pick(p: &Problem, label: &str, n: usize) -> Result<(ObjId, ObjectSpec)> {
    let f = &p.foon;
    let made: Vec<ObjId> = match f.names.get(label) {
        Some(sym) => (0..f.objects().len() as u32)
            .map(ObjId)
            .filter(|&o| f.object(o).label() == sym && !f.producers(o).is_empty())
            .collect(),
        None => Vec::new(),
    };
    match n.checked_sub(1).and_then(|i| made.get(i)) {
        Some(&o) => Ok((o, f.object(o).to_spec(&f.names))),
        None => Err(Error::Goal(GoalError::NoSuchNumber {
            label: label.to_string(),
            n,
            made: made.len(),
        })),
    }
}

/// Adds to a goal error the goal-list labels nearest to `query` that it
/// does not name already among its closest labels.
fn add_close_goals(e: &mut GoalError, goals: &[ObjectSpec], query: &str) {
    let mut labels: Vec<String> = goals
        .iter()
        .map(|g| crate::util::intern::normalize(&g.label).into_owned())
        .collect();
    labels.sort_unstable();
    labels.dedup();
    let (named, close_goals): (&[String], &mut Vec<String>) = match e {
        GoalError::NotFound {
            close_labels,
            close_goals,
            ..
        } => (close_labels, close_goals),
        GoalError::EmptyFoon { close_goals, .. } | GoalError::NotMade { close_goals, .. } => {
            (&[], close_goals)
        }
        GoalError::Ambiguous { .. } | GoalError::NoSuchNumber { .. } => return,
    };
    *close_goals = closest(labels.iter().map(String::as_str), query, 5)
        .into_iter()
        .filter(|l| !named.iter().any(|n| n == l))
        .map(str::to_string)
        .collect();
}

fn not_found(p: &Problem, spec: &ObjectSpec) -> GoalError {
    let f = &p.foon;
    let label = crate::util::intern::normalize(&spec.label).into_owned();
    if f.units().is_empty() {
        return GoalError::EmptyFoon {
            label,
            sources: Sample::of(f.sources().iter().cloned(), words::LIST_MAX),
            close_goals: Vec::new(),
        };
    }
    let same_label = match f.names.get(&label) {
        Some(sym) => {
            let same: Vec<String> = f
                .objects()
                .iter()
                .filter(|o| o.label() == sym)
                .map(|o| o.describe(&f.names))
                .collect();
            Sample::of(same, 5)
        }
        None => Sample::default(),
    };
    GoalError::NotFound {
        close_labels: closest_labels(p, &label, 5),
        label,
        same_label,
        close_goals: Vec::new(),
    }
}

/// Object labels nearest to `word` by edit distance (ties alphabetical).
pub fn closest_labels(p: &Problem, word: &str, n: usize) -> Vec<String> {
    closest_labels_in(&p.foon, word, n)
}

/// [`closest_labels`] of a FOON alone.
pub fn closest_labels_in(f: &crate::model::graph::Foon, word: &str, n: usize) -> Vec<String> {
    let mut labels: Vec<&str> = f
        .objects()
        .iter()
        .map(|o| f.names.resolve(o.label()))
        .collect();
    labels.sort_unstable();
    labels.dedup();
    closest(labels, word, n)
        .into_iter()
        .map(str::to_string)
        .collect()
}

/// The most characters of a word the suggestions compare: a label typed
/// longer than this is cut (no FOON label is near that long, and the
/// comparison of each label costs this many characters times the distance
/// allowed).
pub const SUGGEST_CHARS: usize = 48;

/// The `n` of `labels` (sorted, distinct) nearest to `word` (its first
/// [`SUGGEST_CHARS`] characters): within an edit distance of half its
/// length (at least 2), or containing it or contained in it; ties
/// alphabetical. Each label costs at most the word's length times twice
/// the distance allowed; the loop stops at Ctrl-C or the thread's deadline
/// ([`crate::util::interrupt`]) with what it has found so far.
fn closest<'a>(labels: impl IntoIterator<Item = &'a str>, word: &str, n: usize) -> Vec<&'a str> {
    let cut: Vec<char> = word.chars().take(SUGGEST_CHARS).collect();
    let word: String = cut.iter().collect();
    let limit = (cut.len() / 2).max(2);
    let mut poll = crate::util::interrupt::Poll::new();
    let mut scored: Vec<(usize, &str)> = Vec::new();
    for l in labels {
        if poll.stop() {
            break;
        }
        if l == word {
            continue;
        }
        let d = bounded_distance(&cut, l, limit);
        if let Some(d) = d {
            scored.push((d, l));
        } else if l.contains(word.as_str()) || word.contains(l) {
            // Past the distance but related: ranked by it too, a long
            // label's distance counted on its start.
            let d = bounded_distance(&cut, l, cut.len() + SUGGEST_CHARS);
            scored.push((d.unwrap_or(usize::MAX), l));
        }
    }
    scored.sort();
    scored.into_iter().take(n).map(|(_, l)| l).collect()
}

/// The edit distance of `a` and `b` when it is at most `limit`, else
/// `None`: only the band of width `2 limit + 1` around the diagonal is
/// computed, and the comparison ends once a whole row is past the limit.
pub(crate) fn bounded_distance(a: &[char], b: &str, limit: usize) -> Option<usize> {
    let b: Vec<char> = b.chars().take(a.len() + limit + 1).collect();
    if b.len().abs_diff(a.len()) > limit {
        return None;
    }
    let far = limit + 1;
    let mut prev: Vec<usize> = (0..=b.len()).map(|j| j.min(far)).collect();
    let mut cur = vec![far; b.len() + 1];
    for i in 1..=a.len() {
        let (lo, hi) = (i.saturating_sub(limit), (i + limit).min(b.len()));
        let mut best = far;
        if lo == 0 {
            cur[0] = i.min(far);
            best = cur[0];
        } else {
            cur[lo - 1] = far;
        }
        for j in lo.max(1)..=hi {
            let v = (prev[j - 1] + usize::from(a[i - 1] != b[j - 1]))
                .min(prev[j] + 1)
                .min(cur[j - 1] + 1)
                .min(far);
            cur[j] = v;
            best = best.min(v);
        }
        // The next row reads one cell past this band: beyond the limit.
        if hi < b.len() {
            cur[hi + 1] = far;
        }
        if best > limit {
            return None;
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    Some(prev[b.len()]).filter(|&d| d <= limit)
}

#[cfg(test)]
mod tests {
    #[test]
    fn edit_distance_counts_edits() {
        let d = |a: &str, b: &str, limit| {
            super::bounded_distance(&a.chars().collect::<Vec<_>>(), b, limit)
        };
        assert_eq!(d("salad", "salads", 2), Some(1));
        assert_eq!(d("kitten", "sitting", 3), Some(3));
        assert_eq!(d("kitten", "sitting", 2), None);
        assert_eq!(d("", "abc", 3), Some(3));
        assert_eq!(d("abc", "", 2), None);
        assert_eq!(d("flour", "flower", 2), Some(2));
        assert_eq!(d("tomato", "potato", 3), Some(2));
        assert_eq!(d("ab", "ba", 2), Some(2));
    }

    /// The plain edit distance, for reference.
    fn full(a: &str, b: &str) -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, &cb) in b.iter().enumerate() {
                let cur = row[j + 1];
                row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
                prev = cur;
            }
        }
        row[b.len()]
    }

    #[test]
    fn the_banded_distance_is_the_distance_within_its_limit() {
        // Every pair of words of up to 5 letters over a 3-letter alphabet.
        let mut words = vec![String::new()];
        for _ in 0..5 {
            let longer: Vec<String> = words
                .iter()
                .filter(|w| w.len() == words.last().unwrap().len())
                .flat_map(|w| ["a", "b", "c"].map(|c| format!("{w}{c}")))
                .collect();
            words.extend(longer);
        }
        let sample: Vec<&String> = words.iter().step_by(7).collect();
        for a in &sample {
            let chars: Vec<char> = a.chars().collect();
            for b in &sample {
                for limit in 0..4 {
                    let d = full(a, b);
                    let want = (d <= limit).then_some(d);
                    assert_eq!(
                        super::bounded_distance(&chars, b, limit),
                        want,
                        "{a} {b} {limit}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_label_of_millions_of_characters_is_suggested_for_at_once() {
        let labels = ["salad", "salt", "sugar"];
        let word = "salx".repeat(1_000_000);
        let started = std::time::Instant::now();
        let close = super::closest(labels, &word, 5);
        assert!(
            started.elapsed().as_secs_f64() < 0.5,
            "{:?}",
            started.elapsed()
        );
        assert!(close.len() <= 5);
        assert_eq!(super::closest(labels, "salat", 2), ["salad", "salt"]);
    }
}
