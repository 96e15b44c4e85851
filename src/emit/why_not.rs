//! Why there is no plan, in words: a tree that cannot run (one sentence), a
//! goal that cannot be made (a numbered derivation, causes first, in the
//! manner of pubgrub's reports), and the one line a table shows.

use crate::answer::{Outcome, Row};
use crate::emit::readable;
use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::{BlockCause, Blocked, Verdict};
use crate::search::cannot_make::{CannotMake, Cause, Cite, Lack};

/// At most this many units are named per object.
const MAX_UNITS: usize = 3;

/// `unit 12 (pour, FOON.txt:345)`.
pub fn unit_name(p: &Problem, u: UnitId) -> String {
    let name = format!(
        "unit {} ({}, {})",
        u.0,
        p.foon.motion_name(u),
        p.foon.locate(u)
    );
    readable::printable(&name).into_owned()
}

/// One sentence: which unit cannot run, the input it lacks, and why.
pub fn blocked(p: &Problem, b: &Blocked) -> String {
    let missing = describe(p, b.missing);
    let Some(u) = b.unit else {
        return format!(
            "the goal {missing} is not in the kitchen and no unit of the tree makes it"
        );
    };
    let unit = unit_name(p, u);
    match b.cause {
        BlockCause::NotAvailable => format!(
            "{unit} needs {missing}, which is not in the kitchen and made by no unit of the tree"
        ),
        BlockCause::OwnOutput => format!("{unit} needs {missing}, which only that same unit makes"),
        BlockCause::Cycle => format!(
            "{unit} needs {missing}, which only units that cannot run before it make (a cycle)"
        ),
    }
}

/// One line of a derivation, typed, so that its wording and its place
/// (a numbered cause, a note, the conclusion) are never guessed from text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Line {
    /// A cause, numbered from 1 in the order given.
    Cause(String),
    /// What the derivation leaves out: objects that cannot be made on the
    /// chains not shown, and the blocking objects those chains lead to.
    Hidden {
        /// Objects on the chains left out.
        objects: usize,
        /// Blocking objects whose chains are left out.
        blocking: usize,
    },
    /// The goal's own cause, which closes the derivation.
    Conclusion(String),
}

impl Line {
    /// The sentence as the JSON derivation and a one-line summary give it.
    pub fn text(&self) -> String {
        match self {
            Line::Cause(s) | Line::Conclusion(s) => s.clone(),
            Line::Hidden { objects, blocking } => {
                let what = if *objects == 0 {
                    String::new()
                } else {
                    format!(
                        ", through {} more {} that cannot be made,",
                        objects,
                        readable::noun(*objects, "object")
                    )
                };
                format!(
                    "(The chains to {}{what} are not shown.)",
                    readable::count(*blocking, "more blocking object")
                )
            }
        }
    }
}

/// The derivation, one line per cause, the goal's last.
pub fn derivation_lines(p: &Problem, c: &CannotMake) -> Vec<Line> {
    let n = c.causes.len();
    let mut lines: Vec<Line> = Vec::with_capacity(n + 1);
    for (i, cause) in c.causes.iter().enumerate() {
        if i + 1 == n {
            if c.unexplained > 0 {
                lines.push(Line::Hidden {
                    objects: c.hidden,
                    blocking: c.unexplained,
                });
            }
            lines.push(Line::Conclusion(sentence(p, cause)));
        } else {
            lines.push(Line::Cause(sentence(p, cause)));
        }
    }
    lines
}

/// The derivation as sentences, the goal's last.
pub fn derivation(p: &Problem, c: &CannotMake) -> Vec<String> {
    derivation_lines(p, c).iter().map(Line::text).collect()
}

/// The units a sentence names: every unit that leads on to a cause not yet
/// named by an earlier unit (so no chain is cut), then others up to
/// [`MAX_UNITS`], in the order given.
fn units_named(cause: &Cause) -> Vec<&Lack> {
    let mut cited: Vec<usize> = Vec::new();
    let mut keep = vec![false; cause.units.len()];
    for (k, l) in cause.units.iter().enumerate() {
        for (_, c) in l.needs() {
            if let Cite::Cause(i) = c
                && !cited.contains(&i)
            {
                cited.push(i);
                keep[k] = true;
            }
        }
    }
    let mut room = MAX_UNITS.saturating_sub(keep.iter().filter(|&&k| k).count());
    for k in keep.iter_mut() {
        if !*k && room > 0 {
            *k = true;
            room -= 1;
        }
    }
    cause
        .units
        .iter()
        .zip(keep)
        .filter_map(|(l, k)| k.then_some(l))
        .collect()
}

fn sentence(p: &Problem, cause: &Cause) -> String {
    let name = describe(p, cause.object);
    if cause.units.is_empty() {
        return format!("{name} is not in the kitchen and no unit makes it.");
    }
    let cite = |x: ObjId, how: Cite| match how {
        Cite::Itself => format!("{} itself", describe(p, x)),
        Cite::Cause(i) => format!("{} ({})", describe(p, x), i + 1),
        Cite::Hidden => describe(p, x),
        Cite::Cycle => format!("{}, which needs this in turn (a cycle)", describe(p, x)),
    };
    let named = units_named(cause);
    let units: Vec<String> = named
        .iter()
        .map(|l| {
            let needs: Vec<String> = l.needs().map(|(x, how)| cite(x, how)).collect();
            format!("{} needs {}", unit_name(p, l.unit), and_list(&needs))
        })
        .collect();
    let more = cause.units.len() - named.len();
    let tail = if more > 0 {
        format!("; and {} like them", readable::count(more, "more unit"))
    } else {
        String::new()
    };
    let head = if cause.units.len() == 1 {
        "the only unit that makes it, "
    } else {
        "every unit that makes it needs what cannot be made: "
    };
    format!(
        "{name} is not in the kitchen, and {head}{}{tail}.",
        units.join("; ")
    )
}

/// `a`, `a and b`, `a, b and c`.
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// At most `max` objects, described, then `… and N more`; ` | ` between
/// them, since an object's own description holds `;` and `,`.
pub(crate) fn names(p: &Problem, v: &[ObjId], max: usize) -> String {
    readable::bounded(v.iter().map(|&o| describe(p, o)), max, readable::OBJECT_SEP)
}

/// An object as a sentence names it: described on one line, its control
/// characters escaped.
pub(crate) fn describe(p: &Problem, o: ObjId) -> String {
    readable::printable(&p.foon.describe(o)).into_owned()
}

/// The whole report.
pub fn report(p: &Problem, c: &CannotMake) -> String {
    let mut out = format!(
        "{} cannot be made from this kitchen:\n",
        describe(p, c.goal)
    );
    let mut n = 0;
    for line in derivation_lines(p, c) {
        match line {
            Line::Cause(l) => {
                n += 1;
                out.push_str(&format!("  {n}. {l}\n"));
            }
            Line::Hidden { .. } => out.push_str(&format!("  {}\n", line.text())),
            Line::Conclusion(l) => out.push_str(&format!("  So: {l}\n")),
        }
    }
    out.push_str(&format!(
        "  Every route fails on: {}\n",
        names(p, &c.blockers, MAX_LISTED)
    ));
    if let Some(a) = &c.additions {
        let count = if a.len() == 1 {
            "one object".to_string()
        } else {
            format!("{} objects", a.len())
        };
        out.push_str(&format!(
            "  Adding {count} to the kitchen would make it possible: {}\n",
            names(p, a, MAX_LISTED)
        ));
    }
    out
}

/// Objects a report lists (blocking, additions) before `… and N more`.
pub const MAX_LISTED: usize = 12;

/// Objects the one-line summary lists before `… and N more`.
pub const MAX_SUMMARY: usize = 4;

/// One line: the blockers and the additions.
pub fn summary(p: &Problem, c: &CannotMake) -> String {
    let mut s = format!(
        "cannot be made: every route fails on {}",
        names(p, &c.blockers, MAX_SUMMARY)
    );
    if let Some(a) = &c.additions {
        s.push_str(&format!(
            "; adding {} would make it possible",
            names(p, a, MAX_SUMMARY)
        ));
    }
    s
}

/// Why a row has no executable tree, in one line.
pub fn why(p: &Problem, r: &Row) -> Option<String> {
    match &r.outcome {
        Outcome::NotInFoon(e) => Some(e.to_string().lines().next().unwrap_or_default().to_string()),
        Outcome::Tree {
            verdict: Verdict::Blocked(b),
            ..
        } => Some(blocked(p, b)),
        Outcome::Tree { .. } => None,
        Outcome::CannotMake { why, .. } => Some(summary(p, why)),
    }
}
