//! The `foon` command: a thin layer of argument parsing over the library.

use clap::{Args, Parser, Subcommand, ValueEnum};
use foon::emit::{self, json, table};
use foon::experiment::{self, Outcome, Row};
use foon::limits::MemoryLimit;
use foon::search::reachability::Reachability;
use foon::{Algorithm, DataPaths, Dataset, Error, ObjectSpec, Verdict, interrupt};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "foon",
    version,
    about = "Task-tree retrieval in a functional object-oriented network"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Retrieve the task tree of one goal and print it.
    Search(SearchArgs),
    /// Run every goal with every algorithm and print the table.
    Experiment(ExperimentArgs),
    /// Write a synthetic universal FOON with the shape of the real one.
    Generate(GenerateArgs),
    /// Print the shape of a FOON (the figures the generator imitates).
    Stats(StatsArgs),
}

#[derive(Args)]
struct GenerateArgs {
    /// Functional units, after duplicates are dropped.
    #[arg(long, value_name = "N")]
    units: usize,
    /// Seed: the same seed gives the same files.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Directory to write FOON.txt, kitchen.json, goal_nodes.json, motion.txt, utensils.txt into.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Memory generation may use, in MB. Default: what the machine has available.
    #[arg(long, value_name = "MB")]
    memory_limit: Option<u64>,
}

#[derive(Args)]
struct StatsArgs {
    #[command(flatten)]
    data: DataArgs,
}

/// Where the data comes from. Without any of these, the example FOON
/// embedded in the binary is used.
#[derive(Args, Clone, Debug)]
struct DataArgs {
    /// Directory holding FOON.txt, kitchen.json, goal_nodes.json, motion.txt, utensils.txt.
    #[arg(long, value_name = "DIR")]
    data: Option<PathBuf>,
    /// The FOON file (overrides the one in --data).
    #[arg(long, value_name = "FILE")]
    foon: Option<PathBuf>,
    /// The kitchen: a JSON list of objects.
    #[arg(long, value_name = "FILE")]
    kitchen: Option<PathBuf>,
    /// The goals: a JSON list of objects.
    #[arg(long, value_name = "FILE")]
    goals: Option<PathBuf>,
    /// Motion success rates: motion<TAB>rate per line.
    #[arg(long, value_name = "FILE")]
    motions: Option<PathBuf>,
    /// Utensil labels, one per line.
    #[arg(long, value_name = "FILE")]
    utensils: Option<PathBuf>,
    /// Memory the load may use, in MB; a FOON that needs more is refused.
    /// Default: what the machine has available (MemAvailable).
    #[arg(long, value_name = "MB")]
    memory_limit: Option<u64>,
}

impl DataArgs {
    fn load(&self) -> Result<Dataset, Error> {
        let paths = DataPaths {
            dir: self.data.clone(),
            foon: self.foon.clone(),
            kitchen: self.kitchen.clone(),
            goals: self.goals.clone(),
            motions: self.motions.clone(),
            utensils: self.utensils.clone(),
            memory_limit: self.memory_limit.map(MemoryLimit::megabytes),
        };
        let data = Dataset::load(&paths)?;
        let unknown = data.problem.unknown_motions();
        if !unknown.is_empty() {
            eprintln!(
                "warning: {} motion(s) used by the FOON are not in the motion list ({}); they get success rate {}",
                unknown.len(),
                unknown.join(", "),
                foon::problem::UNKNOWN_MOTION_RATE
            );
        }
        Ok(data)
    }
}

#[derive(Copy, Clone, Debug, ValueEnum)]
enum Format {
    /// A summary as `#` comments, then the tree as FOON text.
    Text,
    /// One JSON object: the keys of an `experiment --json` line plus "tree".
    Json,
    /// The tree as FOON text only.
    Foon,
}

#[derive(Args)]
struct SearchArgs {
    #[command(flatten)]
    data: DataArgs,
    /// The goal: a label from the goal list, or of a finished dish in the FOON.
    #[arg(long, required_unless_present = "goal_json")]
    goal: Option<String>,
    /// The goal as a JSON object {"label", "states", "ingredients", "container"}.
    #[arg(long, value_name = "JSON", conflicts_with = "goal")]
    goal_json: Option<String>,
    #[arg(long, short, default_value = "ids", value_parser = parse_algorithm)]
    algorithm: Algorithm,
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

#[derive(Args)]
struct ExperimentArgs {
    #[command(flatten)]
    data: DataArgs,
    /// Algorithms to run, comma-separated.
    #[arg(long, value_delimiter = ',', value_parser = parse_algorithm, default_value = "ids,gbfs-success,gbfs-inputs")]
    algorithms: Vec<Algorithm>,
    /// Print the paper's own figures beside ours.
    #[arg(long)]
    paper: bool,
    /// Write each tree to DIR/output_<algorithm>_<goal>.txt.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// One JSON object per line instead of the table.
    #[arg(long)]
    json: bool,
}

fn parse_algorithm(s: &str) -> Result<Algorithm, String> {
    s.parse()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(e) = interrupt::install() {
        eprintln!("warning: {e}; Ctrl-C will end the process at once");
    }
    let result = match cli.command {
        Command::Search(a) => search(a),
        Command::Experiment(a) => experiment(a),
        Command::Generate(a) => generate(a),
        Command::Stats(a) => stats(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e @ Error::Interrupted(_)) => {
            eprintln!("{e}");
            ExitCode::from(interrupt::EXIT_STATUS)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn search(a: SearchArgs) -> Result<(), Error> {
    let data = a.data.load()?;
    let p = &data.problem;
    let (goal, spec) = match (&a.goal, &a.goal_json) {
        (_, Some(text)) => {
            let spec: ObjectSpec = serde_json::from_str(text)
                .map_err(|e| Error::Usage(format!("--goal-json: {e}; expected {{\"label\", \"states\", \"ingredients\", \"container\"}}")))?;
            (foon::goal::find(p, &spec)?, spec)
        }
        (Some(label), None) => foon::goal::resolve(p, &data.goals, label)?,
        (None, None) => unreachable!("clap requires one of them"),
    };
    let start = Instant::now();
    let outcome = experiment::run_one(p, &Reachability::compute(p), goal, a.algorithm);
    let row = Row {
        goal: spec,
        algorithm: a.algorithm,
        outcome,
        seconds: start.elapsed().as_secs_f64(),
    };
    let Outcome::Tree { found, verdict, .. } = &row.outcome else {
        unreachable!("the goal was found")
    };
    let order = emit::display_order(&found.tree, verdict);
    let mut out = String::new();
    match a.format {
        Format::Json => {
            out = serde_json::to_string_pretty(&json::row(p, &row, false, true))
                .expect("serializable");
            out.push('\n');
        }
        Format::Text => {
            out.push_str(&format!("# goal: {}\n", p.foon.describe(goal)));
            out.push_str(&format!("# algorithm: {}\n", a.algorithm));
            out.push_str(&format!("# units: {}\n", found.tree.units.len()));
            match verdict {
                Verdict::Executable { .. } => {
                    out.push_str("# executable: yes, units in execution order\n")
                }
                Verdict::Blocked(b) => {
                    out.push_str(&format!("# executable: no: {}\n", b.explain(p)));
                }
            }
            emit::foon_text::write_units(&p.foon, &order, &mut out);
        }
        Format::Foon => emit::foon_text::write_units(&p.foon, &order, &mut out),
    }
    print!("{out}");
    Ok(())
}

fn experiment(a: ExperimentArgs) -> Result<(), Error> {
    let mut data = a.data.load()?;
    if let Some(path) = &a.data.goals {
        data.goals = Dataset::read_goals(path)?;
    }
    let p = &data.problem;
    // From here on Ctrl-C stops between goals; the goals done are printed
    // (and written), and nothing is half-written.
    let _polling = interrupt::polling();
    let (rows, complete) =
        experiment::run_until(p, &data.goals, &a.algorithms, &interrupt::requested);
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(&dir.display().to_string(), e))?;
        for r in &rows {
            if let Outcome::Tree { found, verdict, .. } = &r.outcome {
                let mut text = String::new();
                emit::foon_text::write_units(
                    &p.foon,
                    &emit::display_order(&found.tree, verdict),
                    &mut text,
                );
                let name = format!(
                    "output_{}_{}.txt",
                    r.algorithm,
                    r.goal.label.replace([' ', '/'], "_")
                );
                foon::fsutil::write_atomic(&dir.join(name), text.as_bytes())?;
            }
        }
    }
    if a.json {
        let mut out = String::new();
        for r in &rows {
            out.push_str(
                &serde_json::to_string(&json::row(p, r, a.paper, false)).expect("serializable"),
            );
            out.push('\n');
        }
        print!("{out}");
    } else {
        print!("{}", table::experiment(p, &rows, &a.algorithms, a.paper));
    }
    if !complete {
        let done = rows.len() / a.algorithms.len().max(1);
        return Err(Error::Interrupted(format!(
            "{done} of {} goals done; the output above has those",
            data.goals.len()
        )));
    }
    Ok(())
}

fn generate(a: GenerateArgs) -> Result<(), Error> {
    if a.units == 0 {
        return Err(Error::Usage("--units: expected at least 1 unit".into()));
    }
    let limit = a.memory_limit.map(MemoryLimit::megabytes);
    if let Some(l) = limit.or_else(MemoryLimit::of_machine) {
        l.check_generate(a.units)?;
    }
    let _polling = interrupt::polling();
    let options = foon::generate::Options {
        units: a.units,
        seed: a.seed,
    };
    let Some(g) = foon::generate::generate_until(options, &interrupt::requested) else {
        return Err(Error::Interrupted("nothing was written".into()));
    };
    // Ctrl-C from here waits for the files, each written whole.
    g.write_dir(&a.out)?;
    eprintln!(
        "wrote {} units, {} objects, {} goals to {}",
        g.foon.units().len(),
        g.foon.objects().len(),
        g.goals.len(),
        a.out.display()
    );
    Ok(())
}

fn stats(a: StatsArgs) -> Result<(), Error> {
    let data = a.data.load()?;
    let s = foon::generate::stats::FoonStats::measure(&data.problem);
    let mut rows = vec![vec!["figure".to_string(), "value".to_string()]];
    rows.extend(s.lines().into_iter().map(|(k, v)| vec![k.to_string(), v]));
    print!("{}", table::aligned(&rows));
    Ok(())
}
