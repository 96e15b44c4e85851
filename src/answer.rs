//! What a retrieval returns: one [`Row`] per goal and algorithm, with its
//! [`Outcome`] — a checked tree, "cannot be made" with the reason, or a goal
//! the FOON does not have — and how the search was asked to run
//! ([`Settings`]). The CLI, the experiment runner and every printer share
//! these types.

use crate::error::GoalError;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::cannot_make::CannotMake;
use crate::search::reachability::Reachability;
use crate::search::{self, Algorithm, Found, Mode, Retrieval};

/// One goal, one algorithm: what the search gave.
#[derive(Clone, Debug)]
pub struct Row {
    /// The goal as asked for.
    pub goal: ObjectSpec,
    /// The algorithm that ran.
    pub algorithm: Algorithm,
    /// What it gave.
    pub outcome: Outcome,
    /// Time of the search and its check, in seconds.
    pub seconds: f64,
}

/// What a search gave.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// The goal is not an object of the FOON; the error says what is close.
    NotInFoon(GoalError),
    /// A tree, checked.
    Tree {
        /// The goal object.
        goal: ObjId,
        /// The tree and what the search knows of it.
        found: Found,
        /// The check's verdict: executable, or where it is blocked.
        verdict: Verdict,
        /// Whether the goal can be made from the kitchen at all.
        reachable: bool,
    },
    /// Sound mode: the goal cannot be made from this kitchen, and why.
    CannotMake {
        /// The goal object.
        goal: ObjId,
        /// The derivation, the blocking objects and the fewest additions.
        why: Box<CannotMake>,
    },
}

/// How an experiment searches.
#[derive(Clone, Debug, Default)]
pub struct Settings {
    /// Sound (the default) or the paper's reproduction.
    pub mode: Mode,
    /// The user's costs, for `min-cost`.
    pub costs: Option<search::exact::cost::MotionCosts>,
}

impl Settings {
    /// The paper's reproduction.
    pub fn paper() -> Settings {
        Settings {
            mode: Mode::Paper,
            costs: None,
        }
    }
}

impl Row {
    /// The number of units of the tree, if there is one.
    pub fn units(&self) -> Option<usize> {
        match &self.outcome {
            Outcome::Tree { found, .. } => Some(found.tree.units.len()),
            Outcome::NotInFoon(_) | Outcome::CannotMake { .. } => None,
        }
    }

    /// Success probability of the tree: the product of its motions' rates.
    pub fn probability(&self, p: &Problem) -> Option<f64> {
        match &self.outcome {
            Outcome::Tree { found, .. } => Some(found.tree.probability(p)),
            _ => None,
        }
    }

    /// The tree can be executed from the kitchen.
    pub fn executable(&self) -> bool {
        matches!(&self.outcome, Outcome::Tree { verdict, .. } if verdict.is_executable())
    }

    /// The goal can be made from the kitchen at all.
    pub fn reachable(&self) -> bool {
        matches!(
            &self.outcome,
            Outcome::Tree {
                reachable: true,
                ..
            }
        )
    }
}

/// Runs one search and checks its tree.
pub fn run_one(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    algorithm: Algorithm,
    settings: &Settings,
) -> Outcome {
    outcome(
        p,
        reach,
        goal,
        search::retrieve(
            p,
            reach,
            goal,
            algorithm,
            settings.mode,
            settings.costs.as_ref(),
        ),
    )
}

/// [`run_one`], `None` when Ctrl-C stopped the search ([`search::try_retrieve`]).
pub fn run_one_until_stopped(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    algorithm: Algorithm,
    settings: &Settings,
) -> Option<Outcome> {
    let r = search::try_retrieve(
        p,
        reach,
        goal,
        algorithm,
        settings.mode,
        settings.costs.as_ref(),
    )
    .ok()?;
    Some(outcome(p, reach, goal, r))
}

/// A search's answer, its tree checked.
fn outcome(p: &Problem, reach: &Reachability, goal: ObjId, r: Retrieval) -> Outcome {
    match r {
        Retrieval::Tree(found) => {
            let verdict = found.tree.check(p);
            Outcome::Tree {
                goal,
                found,
                verdict,
                reachable: reach.can_make(goal),
            }
        }
        Retrieval::CannotMake(why) => Outcome::CannotMake { goal, why },
    }
}

/// The mode a row ran in, as printed: the exact searches are the same in
/// both modes, so they are always `sound`.
pub fn effective_mode(algorithm: Algorithm, mode: Mode) -> &'static str {
    match mode {
        Mode::Paper if algorithm.is_paper() => "paper",
        _ => "sound",
    }
}

/// Longest goal part of a file name, in bytes, before it is cut (and a
/// hash of the whole label added): file names stay far below the 255 bytes
/// file systems allow.
pub const STEM_MAX: usize = 64;

/// What a goal's trees are called in file names when no other goal of the
/// run shares the name: its label with every character other than a letter,
/// a digit, `-` and `_` made `_` (spaces, `/`, `\`, `:`, `*`, `?`, dots,
/// control characters), so the name is safe everywhere and never hidden;
/// cut to [`STEM_MAX`] bytes with `~` and a hash of the label added when
/// longer. Ordinary labels keep the course's names: `greek salad` gives
/// `greek_salad`. [`GoalNames`] makes the names unique among a run's goals.
pub fn file_stem(goal: &ObjectSpec) -> String {
    let base: String = goal
        .label
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if base.len() <= STEM_MAX {
        return base;
    }
    let mut end = STEM_MAX;
    while !base.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}~{:08x}", &base[..end], fnv(goal.label.as_bytes()) as u32)
}

/// FNV-1a, 64 bits: a hash that is the same on every machine and in every
/// version, as file names must be.
fn fnv(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// A goal's identity as the FOON compares objects: label, states,
/// ingredients and container normalized, states and ingredients as sets.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct GoalKey(String, Vec<String>, Vec<String>, Option<String>);

impl GoalKey {
    fn of(goal: &ObjectSpec) -> GoalKey {
        let n = |s: &String| crate::util::intern::normalize(s).into_owned();
        let set = |v: &[String]| {
            let mut v: Vec<String> = v.iter().map(n).collect();
            v.sort();
            v.dedup();
            v
        };
        GoalKey(
            n(&goal.label),
            set(&goal.states),
            set(&goal.ingredients),
            goal.container.as_ref().map(n),
        )
    }

    fn bytes(&self) -> Vec<u8> {
        let mut b = self.0.clone().into_bytes();
        for part in [&self.1, &self.2] {
            b.push(0);
            b.extend(part.join("\x1f").bytes());
        }
        b.push(0);
        b.extend(self.3.as_deref().unwrap_or("").bytes());
        b
    }
}

/// The names of a run's goals, in files and in tables, unique per goal
/// (goals equal as objects are one goal).
///
/// * In file names ([`GoalNames::stem`]): [`file_stem`], and where two
///   goals would get the same stem (the same label with other states,
///   labels that differ only in characters made `_` or in case), each of
///   them gets `~` and a hash of the whole goal (8 hex digits of FNV-1a of
///   its label, states, ingredients and container): `onion~1f0c9a2e`. The
///   hash depends on the goal alone, not on the order or the other goals;
///   should two hashes meet, the later goal gets `~2`, `~3`, … too.
/// * In tables ([`GoalNames::shown`]): the label, or where two goals share
///   it, the goal described in full: `onion (chopped; in [bowl])`.
#[derive(Clone, Debug, Default)]
pub struct GoalNames {
    index: std::collections::HashMap<GoalKey, usize>,
    stems: Vec<String>,
    shown: Vec<String>,
}

impl GoalNames {
    /// The names of `goals` (repeats allowed).
    pub fn new<'a>(goals: impl IntoIterator<Item = &'a ObjectSpec>) -> GoalNames {
        let mut index = std::collections::HashMap::new();
        let mut specs: Vec<(&ObjectSpec, GoalKey)> = Vec::new();
        for g in goals {
            let k = GoalKey::of(g);
            if !index.contains_key(&k) {
                index.insert(k.clone(), specs.len());
                specs.push((g, k));
            }
        }
        let base: Vec<String> = specs.iter().map(|(g, _)| file_stem(g)).collect();
        let count = |of: &dyn Fn(usize) -> String| {
            let mut c = std::collections::HashMap::<String, usize>::new();
            for i in 0..specs.len() {
                *c.entry(of(i)).or_default() += 1;
            }
            c
        };
        // Case-insensitive file systems see `Onion` and `onion` as one.
        let stems_seen = count(&|i| base[i].to_lowercase());
        let mut stems: Vec<String> = (0..specs.len())
            .map(|i| {
                if stems_seen[&base[i].to_lowercase()] > 1 {
                    format!("{}~{:08x}", base[i], fnv(&specs[i].1.bytes()) as u32)
                } else {
                    base[i].clone()
                }
            })
            .collect();
        let mut taken = std::collections::HashSet::new();
        for s in &mut stems {
            let mut n = 1;
            let first = s.clone();
            while !taken.insert(s.to_lowercase()) {
                n += 1;
                *s = format!("{first}~{n}");
            }
        }
        let labels_seen = count(&|i| specs[i].1.0.clone());
        let shown = specs
            .iter()
            .map(|(g, k)| {
                if labels_seen[&k.0] > 1 {
                    describe(g)
                } else {
                    g.label.clone()
                }
            })
            .collect();
        GoalNames {
            index,
            stems,
            shown,
        }
    }

    /// The names of the goals of `rows`.
    pub fn of_rows(rows: &[Row]) -> GoalNames {
        GoalNames::new(rows.iter().map(|r| &r.goal))
    }

    fn at(&self, goal: &ObjectSpec) -> Option<usize> {
        self.index.get(&GoalKey::of(goal)).copied()
    }

    /// The goal's part of file names: unique among the goals named.
    pub fn stem(&self, goal: &ObjectSpec) -> String {
        match self.at(goal) {
            Some(i) => self.stems[i].clone(),
            None => file_stem(goal),
        }
    }

    /// The goal as a table shows it: its label, described in full where
    /// another goal has the same label.
    pub fn shown<'a>(&'a self, goal: &'a ObjectSpec) -> &'a str {
        match self.at(goal) {
            Some(i) => &self.shown[i],
            None => &goal.label,
        }
    }
}

/// `onion (chopped; contains {salt}; in [bowl])`, as the FOON describes
/// objects.
fn describe(g: &ObjectSpec) -> String {
    crate::check::describe::describe(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(label: &str, states: &[&str]) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ..ObjectSpec::default()
        }
    }

    #[test]
    fn ordinary_labels_keep_the_course_names() {
        for (label, stem) in [
            ("greek salad", "greek_salad"),
            ("cilantro-lime rice", "cilantro-lime_rice"),
            ("macaroni and cheese", "macaroni_and_cheese"),
            ("ice", "ice"),
        ] {
            assert_eq!(file_stem(&spec(label, &[])), stem);
            let names = GoalNames::new([&spec(label, &[])]);
            assert_eq!(names.stem(&spec(label, &[])), stem);
            assert_eq!(names.shown(&spec(label, &[])), label);
        }
    }

    #[test]
    fn odd_labels_give_safe_names() {
        for label in [
            "a/b",
            "a\\b",
            "c:*?d",
            ".hidden",
            "..",
            "tab\there",
            "nul\0x",
            "new\nline",
        ] {
            let s = file_stem(&spec(label, &[]));
            assert!(
                s.chars()
                    .all(|c| c.is_alphanumeric() || c == '-' || c == '_'),
                "{label:?} gave {s:?}"
            );
            assert!(!s.starts_with('.'));
        }
        let long = "x".repeat(300);
        let s = file_stem(&spec(&long, &[]));
        assert_eq!(s.len(), STEM_MAX + 9, "{s}");
        let other = format!("{}y", "x".repeat(299));
        assert_ne!(s, file_stem(&spec(&other, &[])), "cut labels keep apart");
        let wide = "é".repeat(300);
        assert!(file_stem(&spec(&wide, &[])).len() <= STEM_MAX + 9);
    }

    #[test]
    fn goals_sharing_a_label_get_names_of_their_own() {
        let chopped = spec("onion", &["chopped"]);
        let sliced = spec("onion", &["sliced"]);
        let names = GoalNames::new([&chopped, &sliced, &chopped]);
        let (a, b) = (names.stem(&chopped), names.stem(&sliced));
        assert_ne!(a, b);
        assert!(
            a.starts_with("onion~") && b.starts_with("onion~"),
            "{a} {b}"
        );
        assert_eq!(names.shown(&chopped), "onion (chopped)");
        assert_eq!(names.shown(&sliced), "onion (sliced)");
        // The same in any order, and beside other goals.
        let again = GoalNames::new([&spec("ice", &[]), &sliced, &chopped]);
        assert_eq!(again.stem(&chopped), a);
        assert_eq!(again.stem(&sliced), b);
        // Labels that differ only where characters become `_`, or in case.
        let names = GoalNames::new([&spec("a b", &[]), &spec("a/b", &[]), &spec("A b", &[])]);
        let stems: std::collections::HashSet<String> = ["a b", "a/b", "A b"]
            .iter()
            .map(|l| names.stem(&spec(l, &[])).to_lowercase())
            .collect();
        assert_eq!(stems.len(), 2, "`A b` and `a b` are one goal: {stems:?}");
        // Equal as objects: one goal, one name.
        let names = GoalNames::new([&spec("Onion", &["chopped"]), &chopped]);
        assert_eq!(names.stem(&chopped), "Onion");
    }
}
