//! A dataset: the five standard files of a FOON experiment, read from a
//! directory, from single paths, or from the example embedded in the binary.

use crate::error::{Error, Result};
use crate::graph::FoonBuilder;
use crate::object::ObjectSpec;
use crate::parse::{self, Motions, Utensils};
use crate::problem::Problem;
use std::path::{Path, PathBuf};

/// Where each file comes from; a `None` falls back to `dir`, then to the
/// embedded example.
#[derive(Clone, Debug, Default)]
pub struct DataPaths {
    pub dir: Option<PathBuf>,
    pub foon: Option<PathBuf>,
    pub kitchen: Option<PathBuf>,
    pub goals: Option<PathBuf>,
    pub motions: Option<PathBuf>,
    pub utensils: Option<PathBuf>,
    /// The memory a load may use; `None`: what the machine has available
    /// (see [`crate::limits`]).
    pub memory_limit: Option<crate::limits::MemoryLimit>,
}

/// A problem and its list of goals.
#[derive(Clone, Debug)]
pub struct Dataset {
    pub problem: Problem,
    pub goals: Vec<ObjectSpec>,
}

/// The example FOON written for this project (`examples/kitchen/`): a few
/// recipes with one goal that can be made, one that cannot, and one that
/// needs the utensil rule.
pub mod example {
    pub const FOON: &str = include_str!("../examples/kitchen/foon.txt");
    pub const KITCHEN: &str = include_str!("../examples/kitchen/kitchen.json");
    pub const GOALS: &str = include_str!("../examples/kitchen/goal_nodes.json");
    pub const MOTIONS: &str = include_str!("../examples/kitchen/motion.txt");
    pub const UTENSILS: &str = include_str!("../examples/kitchen/utensils.txt");
}

/// From this size of FOON text on, the reader uses two threads.
const PIPED_FROM: u64 = 8 << 20;

/// The standard file names inside a data directory.
const FOON_NAMES: [&str; 2] = ["FOON.txt", "foon.txt"];

enum Source<'a> {
    File(PathBuf),
    Embedded(&'a str, &'a str),
}

impl Source<'_> {
    fn name(&self) -> String {
        match self {
            Source::File(p) => p.display().to_string(),
            Source::Embedded(name, _) => format!("<example>/{name}"),
        }
    }

    fn text(&self) -> Result<String> {
        match self {
            Source::File(p) => parse::read_to_string(p),
            Source::Embedded(_, t) => Ok(t.to_string()),
        }
    }
}

impl DataPaths {
    fn pick(
        &self,
        given: &Option<PathBuf>,
        names: &[&str],
        embedded: (&'static str, &'static str),
    ) -> Result<Source<'static>> {
        if let Some(p) = given {
            return Ok(Source::File(p.clone()));
        }
        if let Some(dir) = &self.dir {
            for n in names {
                let p = dir.join(n);
                if p.exists() {
                    return Ok(Source::File(p));
                }
            }
            return Err(Error::io(
                &dir.join(names[0]).display().to_string(),
                std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    "no such file in the data directory",
                ),
            ));
        }
        Ok(Source::Embedded(embedded.0, embedded.1))
    }

    /// True when nothing points outside the embedded example.
    pub fn is_example(&self) -> bool {
        self.dir.is_none()
            && self.foon.is_none()
            && self.kitchen.is_none()
            && self.goals.is_none()
            && self.motions.is_none()
            && self.utensils.is_none()
    }
}

impl Dataset {
    pub fn load(paths: &DataPaths) -> Result<Dataset> {
        Dataset::load_at(paths, crate::level::Level::Full)
    }

    /// Loads the dataset with the FOON built at a level of detail; kitchen
    /// entries and goals are matched at that level too.
    pub fn load_at(paths: &DataPaths, level: crate::level::Level) -> Result<Dataset> {
        let foon_src = paths.pick(&paths.foon, &FOON_NAMES, ("foon.txt", example::FOON))?;
        let kitchen = paths.pick(
            &paths.kitchen,
            &["kitchen.json"],
            ("kitchen.json", example::KITCHEN),
        )?;
        let goals = paths.pick(
            &paths.goals,
            &["goal_nodes.json"],
            ("goal_nodes.json", example::GOALS),
        )?;
        let motions = paths.pick(
            &paths.motions,
            &["motion.txt"],
            ("motion.txt", example::MOTIONS),
        )?;
        let utensils = paths.pick(
            &paths.utensils,
            &["utensils.txt"],
            ("utensils.txt", example::UTENSILS),
        )?;
        let mut builder = FoonBuilder::at_level(level);
        match &foon_src {
            Source::File(p) => {
                let f = std::fs::File::open(p).map_err(|e| Error::io(&foon_src.name(), e))?;
                let limit = paths
                    .memory_limit
                    .or_else(crate::limits::MemoryLimit::of_machine);
                let mut size = 0;
                if let Ok(m) = f.metadata() {
                    if let Some(l) = limit {
                        l.check_text_size(&foon_src.name(), m.len())?;
                    }
                    builder.reserve_for_text(m.len());
                    size = m.len();
                }
                builder.memory_limit = limit;
                // Two threads pay off only past a few megabytes.
                let read = if size >= PIPED_FROM {
                    parse::read_foon_piped
                } else {
                    parse::read_foon_with
                };
                read(f, &foon_src.name(), &mut builder, parse::OnBadUnit::Fail)?;
            }
            Source::Embedded(_, t) => {
                parse::read_foon(t.as_bytes(), &foon_src.name(), &mut builder)?;
            }
        }
        let kitchen = parse::read_objects_str(&kitchen.text()?, &kitchen.name())?;
        let goals = parse::read_objects_str(&goals.text()?, &goals.name())?;
        let motions: Motions = parse::read_motions_str(&motions.text()?, &motions.name())?;
        let utensils: Utensils = parse::read_utensils_str(&utensils.text()?, &utensils.name())?;
        let problem = Problem::new(builder.finish(), &kitchen, &utensils, &motions);
        Ok(Dataset { problem, goals })
    }

    /// The embedded example.
    pub fn example() -> Dataset {
        Dataset::load(&DataPaths::default()).expect("the embedded example is valid")
    }

    /// Loads just a goal list, for `--goals` given on its own.
    pub fn read_goals(path: &Path) -> Result<Vec<ObjectSpec>> {
        parse::read_objects(path)
    }
}
