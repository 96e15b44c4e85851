//! Turning what a user typed into a goal object, with a helpful message when
//! the FOON has no such object.

use crate::error::{Error, GoalError, Result};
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
        add_close_goals(&mut e.message, goals, &q);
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
        _ => Err(Error::Goal(GoalError {
            wants_full_object: !with_label.is_empty(),
            message: if with_label.is_empty() {
                let mut m = format!("`{q}` is in the FOON but no unit makes it");
                add_close_goals(&mut m, goals, &q);
                m
            } else {
                format!(
                    "`{q}` names {} objects that units make, and it is not in the goal list; pick one as `{q}#N` or give the goal in full. Some of them:\n  {}",
                    with_label.len(),
                    words::bounded(
                        with_label.iter().enumerate().map(|(i, &o)| format!(
                            "{q}#{}: {}",
                            i + 1,
                            f.describe(o)
                        )),
                        8,
                        "\n  "
                    )
                )
            },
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
        None => Err(Error::Goal(GoalError {
            wants_full_object: false,
            message: match made.len() {
                0 => format!("`{label}#{n}`: no unit makes an object labelled `{label}`"),
                k => format!(
                    "`{label}#{n}`: `{label}` names {} that units make; N counts them from 1 to {k}",
                    crate::util::words::count(k, "object")
                ),
            },
        })),
    }
}

/// Adds to a message the goal-list labels nearest to `query` that it does
/// not name already (`closest goals in the goal list: raman`).
fn add_close_goals(message: &mut String, goals: &[ObjectSpec], query: &str) {
    let mut labels: Vec<String> = goals
        .iter()
        .map(|g| crate::util::intern::normalize(&g.label).into_owned())
        .collect();
    labels.sort_unstable();
    labels.dedup();
    let named = |l: &str| {
        message
            .lines()
            .filter_map(|line| line.strip_prefix("closest labels: "))
            .any(|list| list.split(", ").any(|x| x == l))
    };
    let close: Vec<&str> = closest(labels.iter().map(String::as_str), query, 5)
        .into_iter()
        .filter(|l| !named(l))
        .collect();
    if !close.is_empty() {
        message.push_str(&format!(
            "\nclosest goals in the goal list: {}",
            close.join(", ")
        ));
    }
}

fn not_found(p: &Problem, spec: &ObjectSpec) -> GoalError {
    let f = &p.foon;
    if f.units().is_empty() {
        return GoalError {
            message: format!(
                "the goal `{}` is not in the FOON: the FOON has 0 units ({})",
                crate::util::intern::normalize(&spec.label),
                if f.sources().is_empty() {
                    "nothing was read".to_string()
                } else {
                    format!(
                        "read from {}",
                        words::bounded(f.sources(), words::LIST_MAX, ", ")
                    )
                }
            ),
            wants_full_object: false,
        };
    }
    let label = crate::util::intern::normalize(&spec.label);
    let mut msg = match f.names.get(&label) {
        Some(sym) if f.objects().iter().any(|o| o.label() == sym) => {
            let same: Vec<String> = f
                .objects()
                .iter()
                .filter(|o| o.label() == sym)
                .map(|o| o.describe(&f.names))
                .collect();
            format!(
                "the goal `{label}` is not in the FOON in that state; objects with that label:\n  {}",
                words::bounded(&same, 5, "\n  ")
            )
        }
        _ => format!("the goal `{label}` is not in the FOON"),
    };
    let close = closest_labels(p, &label, 5);
    if !close.is_empty() {
        msg.push_str(&format!("\nclosest labels: {}", close.join(", ")));
    }
    GoalError {
        message: msg,
        wants_full_object: false,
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

/// The `n` of `labels` (sorted, distinct) nearest to `word`: within an
/// edit distance of half its length (at least 2), or containing it or
/// contained in it; ties alphabetical.
fn closest<'a>(labels: impl IntoIterator<Item = &'a str>, word: &str, n: usize) -> Vec<&'a str> {
    let mut scored: Vec<(usize, &str)> = labels
        .into_iter()
        .filter(|l| *l != word)
        .map(|l| (edit_distance(word, l), l))
        .collect();
    scored.sort();
    let limit = (word.chars().count() / 2).max(2);
    scored
        .into_iter()
        .filter(|(d, l)| *d <= limit || l.contains(word) || word.contains(l))
        .take(n)
        .map(|(_, l)| l)
        .collect()
}

fn edit_distance(a: &str, b: &str) -> usize {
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

#[cfg(test)]
mod tests {
    #[test]
    fn edit_distance_counts_edits() {
        assert_eq!(super::edit_distance("salad", "salads"), 1);
        assert_eq!(super::edit_distance("kitten", "sitting"), 3);
        assert_eq!(super::edit_distance("", "abc"), 3);
    }
}
