//! The `foon` command: a thin layer of argument parsing over the library.

use clap::{Args, Parser, Subcommand, ValueEnum};
use foon::authoring::inputs::{FileRead, ReadOptions};
use foon::authoring::{self, convert::Format as FoonFormat, lint};
use foon::emit::{self, json, table};
use foon::experiment::{self, Outcome, Row};
use foon::limits::MemoryLimit;
use foon::parse::OnBadUnit;
use foon::search::Mode;
use foon::search::reachability::Reachability;
use foon::{Algorithm, DataPaths, Dataset, Error, Level, ObjectSpec, interrupt};
use std::io::{IsTerminal, Write};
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
    /// Merge subgraphs (files or directories, either dialect or JSON) into a universal FOON.
    Merge(MergeArgs),
    /// Convert a FOON between the plain dialect, the ID'd dialect and JSON.
    Convert(ConvertArgs),
    /// Count the units, objects, motions and states of a FOON and rank them.
    Stats(StatsArgs),
    /// Report the defects of a FOON: self-requiring and duplicate units, unobtainable objects, similar labels, unknown motions.
    Lint(LintArgs),
    /// Draw a small FOON, a range of its units, or the units around an object.
    Draw(DrawArgs),
    /// Write a goal as a planning task for other tools (`export pddl`).
    #[command(subcommand)]
    Export(ExportCommand),
    /// Check a planner's plan (sas_plan) for a goal: read it back as a task tree and simulate it.
    Check(CheckArgs),
    /// Write a synthetic universal FOON with the shape of the real one.
    Generate(GenerateArgs),
    /// Print the shape of a FOON: the figures the generator imitates.
    Shape(ShapeArgs),
}

#[derive(Subcommand)]
enum ExportCommand {
    /// Write DIR/domain.pddl and DIR/problem.pddl: the units relevant to the goal as actions of cost 1.
    Pddl(PddlArgs),
}

#[derive(Args)]
struct PddlArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalArgs,
    /// Directory to write domain.pddl and problem.pddl into (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Also delete the inputs a unit changes (those not among its outputs).
    #[arg(long)]
    consume: bool,
}

#[derive(Args)]
struct CheckArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalArgs,
    /// The plan: one `(fu-<unit>-...)` action per line, `;` comments (Fast Downward's sas_plan).
    #[arg(long, value_name = "FILE")]
    plan: PathBuf,
}

/// Which goal.
#[derive(Args)]
struct GoalArgs {
    /// The goal: a label from the goal list, or of a finished dish in the FOON.
    #[arg(long, required_unless_present = "goal_json")]
    goal: Option<String>,
    /// The goal as a JSON object {"label", "states", "ingredients", "container"}.
    #[arg(long, value_name = "JSON", conflicts_with = "goal")]
    goal_json: Option<String>,
}

impl GoalArgs {
    fn resolve(&self, data: &Dataset) -> Result<(foon::ObjId, ObjectSpec), Error> {
        let p = &data.problem;
        match (&self.goal, &self.goal_json) {
            (_, Some(text)) => {
                let spec: ObjectSpec = serde_json::from_str(text)
                    .map_err(|e| Error::Usage(format!("--goal-json: {e}; expected {{\"label\", \"states\", \"ingredients\", \"container\"}}")))?;
                Ok((foon::goal::find(p, &spec)?, spec))
            }
            (Some(label), None) => foon::goal::resolve(p, &data.goals, label),
            (None, None) => unreachable!("clap requires one of them"),
        }
    }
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
struct ShapeArgs {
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
    #[command(flatten)]
    level: LevelArg,
    /// Memory the load may use, in MB; a FOON that needs more is refused.
    /// Default: what the machine has available (MemAvailable).
    #[arg(long, value_name = "MB")]
    memory_limit: Option<u64>,
}

/// Level of detail of the graph (applies to every object as it is read).
#[derive(Args, Clone, Copy, Debug)]
struct LevelArg {
    /// Level of detail: 3 = full object, 2 = label and states, 1 = label only.
    #[arg(long, default_value = "3", value_name = "1|2|3")]
    level: Level,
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
        let data = Dataset::load_at(&paths, self.level.level)?;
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
    /// The tree as a Graphviz DOT graph (paper's colours; Graphviz lays it out).
    Dot,
    /// The tree as an SVG picture, laid out by foon itself.
    Svg,
}

#[derive(Args)]
struct SearchArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalArgs,
    /// ids, gbfs-success, gbfs-inputs, optimal, max-success or min-cost.
    #[arg(long, short, default_value = "ids", value_parser = parse_algorithm)]
    algorithm: Algorithm,
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[command(flatten)]
    how: HowArgs,
}

/// How the searches run.
#[derive(Args, Clone, Debug)]
struct HowArgs {
    /// Run the paper's algorithms exactly as the paper defines them (trees
    /// may not be executable) instead of the sound versions.
    #[arg(long)]
    paper: bool,
    /// Per-motion costs for min-cost: motion<TAB>cost per line (unlisted motions cost 1).
    #[arg(long, value_name = "FILE")]
    costs: Option<PathBuf>,
}

impl HowArgs {
    fn settings(&self, algorithms: &[Algorithm]) -> Result<experiment::Settings, Error> {
        let costs = match &self.costs {
            Some(path) => Some(foon::parse::read_costs_str(
                &foon::parse::read_to_string(path)?,
                &path.display().to_string(),
            )?),
            None if algorithms.contains(&Algorithm::MinCost) => {
                return Err(Error::Usage(
                    "min-cost needs --costs FILE (motion<TAB>cost per line)".into(),
                ));
            }
            None => None,
        };
        Ok(experiment::Settings {
            mode: if self.paper { Mode::Paper } else { Mode::Sound },
            costs,
        })
    }
}

#[derive(Args)]
struct ExperimentArgs {
    #[command(flatten)]
    data: DataArgs,
    /// Algorithms to run, comma-separated (also: min-cost, with --costs).
    #[arg(long, value_delimiter = ',', value_parser = parse_algorithm, default_value = "ids,gbfs-success,gbfs-inputs,optimal,max-success")]
    algorithms: Vec<Algorithm>,
    /// Reproduce the paper: its algorithms as it defines them, and its own
    /// figures beside ours.
    #[command(flatten)]
    how: HowArgs,
    /// Write each tree to DIR/output_<algorithm>_<goal>.txt.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// One JSON object per line instead of the table.
    #[arg(long)]
    json: bool,
    /// Write a picture of each tree to DIR/tree_<algorithm>_<goal>.svg.
    #[arg(long, value_name = "DIR")]
    svg: Option<PathBuf>,
    /// Write a web page of the results to DIR/index.html (pictures in DIR/trees/).
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
}

#[derive(Copy, Clone, Debug, ValueEnum)]
enum PictureFormat {
    Svg,
    Dot,
}

#[derive(Args)]
struct DrawArgs {
    #[command(flatten)]
    data: DataArgs,
    /// Only units START-END (unit ids, inclusive), e.g. one recipe's units.
    #[arg(long, value_name = "START-END", conflicts_with = "around")]
    unit_range: Option<String>,
    /// Only the units within --radius steps of objects with this label.
    #[arg(long, value_name = "LABEL")]
    around: Option<String>,
    /// Steps from the --around object: 1 = units that use or make it.
    #[arg(long, default_value_t = 1, requires = "around")]
    radius: u32,
    /// Refuse to draw more units than this (a bigger picture is unreadable).
    #[arg(long, default_value_t = 150)]
    max_units: usize,
    #[arg(long, value_enum, default_value = "svg")]
    format: PictureFormat,
}

#[derive(Args)]
struct MergeArgs {
    /// Subgraph files, or directories whose .txt and .json files are read in name order.
    #[arg(required = true, value_name = "FILES-OR-DIRS")]
    inputs: Vec<PathBuf>,
    /// The universal FOON to write (plain dialect; replaced atomically).
    #[arg(short, long, value_name = "OUT")]
    out: PathBuf,
    #[command(flatten)]
    read: ReadArgs,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct ConvertArgs {
    /// The FOON to convert (plain, ID'd or JSON; told apart by content).
    #[arg(value_name = "INPUT")]
    input: PathBuf,
    /// Where to write (atomically); standard output without it.
    #[arg(short, long, value_name = "OUT")]
    out: Option<PathBuf>,
    /// Output format: plain, ided or json [default: json for a .json OUT, else plain].
    #[arg(long, value_parser = parse_format)]
    to: Option<FoonFormat>,
    /// Leave out the `# source: FILE:LINE` comments in text output.
    #[arg(long)]
    no_sources: bool,
    #[command(flatten)]
    read: ReadArgs,
}

#[derive(Args)]
struct StatsArgs {
    /// FOON files or directories (read as one FOON).
    #[arg(required = true, value_name = "FILES-OR-DIRS")]
    inputs: Vec<PathBuf>,
    /// How many entries in each ranking.
    #[arg(long, default_value = "10")]
    top: usize,
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    read: ReadArgs,
}

#[derive(Args)]
struct LintArgs {
    /// FOON files or directories (read as one FOON) [default: FOON.txt in --data].
    #[arg(value_name = "FILES-OR-DIRS")]
    inputs: Vec<PathBuf>,
    /// Directory holding FOON.txt, kitchen.json, motion.txt, utensils.txt.
    #[arg(long, value_name = "DIR")]
    data: Option<PathBuf>,
    /// The kitchen (enables the unobtainable-object check).
    #[arg(long, value_name = "FILE")]
    kitchen: Option<PathBuf>,
    /// Motion success rates (enables the unknown-motion check).
    #[arg(long, value_name = "FILE")]
    motions: Option<PathBuf>,
    /// Utensil labels (for the utensil rule of required inputs).
    #[arg(long, value_name = "FILE")]
    utensils: Option<PathBuf>,
    /// Print the findings as one JSON object.
    #[arg(long)]
    json: bool,
    /// Findings are an error: exit with status 1 when there are any.
    #[arg(long)]
    deny: bool,
    #[command(flatten)]
    read: ReadArgs,
}

/// How FOON files are read by the authoring commands.
#[derive(Args, Clone, Copy, Debug)]
struct ReadArgs {
    #[command(flatten)]
    level: LevelArg,
    /// Leave out defective units (a broken line, no motion line) with a warning naming file and line, instead of stopping.
    #[arg(long)]
    skip_bad_units: bool,
}

impl ReadArgs {
    fn options(&self) -> ReadOptions {
        ReadOptions {
            level: self.level.level,
            on_bad_unit: if self.skip_bad_units {
                OnBadUnit::Skip
            } else {
                OnBadUnit::Fail
            },
        }
    }
}

/// Warns about the units a read left out.
fn warn_skipped(reads: &[FileRead]) {
    for r in reads {
        for e in &r.skipped {
            eprintln!("warning: skipped a defective unit: {e}");
        }
    }
}

fn parse_format(s: &str) -> Result<FoonFormat, String> {
    s.parse()
}

fn parse_algorithm(s: &str) -> Result<Algorithm, String> {
    s.parse()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let mut exit = ExitCode::SUCCESS;
    if let Err(e) = interrupt::install() {
        eprintln!("warning: {e}; Ctrl-C will end the process at once");
    }
    let result = match cli.command {
        Command::Search(a) => search(a).map(|code| {
            exit = code;
        }),
        Command::Experiment(a) => experiment(a),
        Command::Merge(a) => merge(a),
        Command::Convert(a) => convert(a),
        Command::Stats(a) => stats(a),
        Command::Lint(a) => return lint(a),
        Command::Draw(a) => draw(a),
        Command::Export(ExportCommand::Pddl(a)) => export_pddl(a),
        Command::Check(a) => check_plan(a).map(|code| {
            exit = code;
        }),
        Command::Generate(a) => generate(a),
        Command::Shape(a) => shape(a),
    };
    match result {
        Ok(()) => exit,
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

/// Prints the tree of one goal. Exit status 1 when the goal cannot be made.
fn search(a: SearchArgs) -> Result<ExitCode, Error> {
    let data = a.data.load()?;
    let p = &data.problem;
    let settings = a.how.settings(&[a.algorithm])?;
    let (goal, spec) = a.goal.resolve(&data)?;
    let start = Instant::now();
    let outcome = experiment::run_one(p, &Reachability::compute(p), goal, a.algorithm, &settings);
    let row = Row {
        goal: spec,
        algorithm: a.algorithm,
        outcome,
        seconds: start.elapsed().as_secs_f64(),
    };
    if let Format::Json = a.format {
        let mut out = serde_json::to_string_pretty(&json::row(p, &row, settings.mode, false, true))
            .expect("serializable");
        out.push('\n');
        print!("{out}");
        return Ok(exit_for(&row));
    }
    let (found, verdict) = match &row.outcome {
        Outcome::Tree { found, verdict, .. } => (found, verdict),
        Outcome::CannotMake { why, .. } => {
            let report = emit::explain::report(p, why);
            match a.format {
                Format::Text | Format::Foon => print!("{}", emit::text::commented(&report)),
                _ => eprint!("{report}"),
            }
            return Ok(ExitCode::from(1));
        }
        Outcome::NotInFoon(msg) => {
            return Err(Error::Goal {
                message: msg.clone(),
            });
        }
    };
    let order = emit::display_order(&found.tree, verdict);
    let out = match a.format {
        Format::Text => emit::text::search_result(p, &row, settings.mode, found, verdict, &order),
        Format::Foon => {
            let mut out = String::new();
            emit::foon_text::write_units(&p.foon, &order, &mut out);
            out
        }
        Format::Dot | Format::Svg | Format::Json => {
            let pic = emit::picture::of_tree(p, goal, a.algorithm, &found.tree, verdict);
            match a.format {
                Format::Dot => emit::dot::picture(&pic),
                _ => emit::svg::picture(&pic),
            }
        }
    };
    print!("{out}");
    Ok(exit_for(&row))
}

/// 1 when the goal cannot be made (sound mode), else 0: a tree that is not
/// executable is still the answer the paper's algorithms give.
fn exit_for(row: &Row) -> ExitCode {
    match row.outcome {
        Outcome::CannotMake { .. } => ExitCode::from(1),
        _ => ExitCode::SUCCESS,
    }
}

fn experiment(a: ExperimentArgs) -> Result<(), Error> {
    let mut data = a.data.load()?;
    if let Some(path) = &a.data.goals {
        data.goals = Dataset::read_goals(path)?;
    }
    let p = &data.problem;
    let settings = a.how.settings(&a.algorithms)?;
    let paper = a.how.paper;
    // From here on Ctrl-C stops between goals; the goals done are printed
    // (and written), and nothing is half-written.
    let _polling = interrupt::polling();
    let mut progress = emit::term::Progress::new(data.goals.len() * a.algorithms.len());
    let (rows, complete) = experiment::run_with(
        p,
        &data.goals,
        &a.algorithms,
        &settings,
        |done, goal| progress.update(done, goal),
        &interrupt::requested,
    );
    progress.finish();
    if let Some(dir) = &a.svg {
        emit::report::write_pictures(p, &rows, dir)?;
    }
    if let Some(dir) = &a.report {
        let heading = format!("foon experiment: {}", data_name(&a.data));
        emit::report::write(p, &rows, paper, &heading, dir)?;
    }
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
                &serde_json::to_string(&json::row(p, r, settings.mode, paper, false))
                    .expect("serializable"),
            );
            out.push('\n');
        }
        print!("{out}");
    } else {
        let style = emit::term::Style::detect();
        print!(
            "{}",
            table::experiment_styled(p, &rows, &a.algorithms, paper, style)
        );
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

fn shape(a: ShapeArgs) -> Result<(), Error> {
    let data = a.data.load()?;
    let s = foon::generate::stats::FoonStats::measure(&data.problem);
    let mut rows = vec![vec!["figure".to_string(), "value".to_string()]];
    rows.extend(s.lines().into_iter().map(|(k, v)| vec![k.to_string(), v]));
    print!("{}", table::aligned(&rows));
    Ok(())
}

/// What the data is, for headings: the FOON file, or the embedded example.
fn data_name(d: &DataArgs) -> String {
    match (&d.foon, &d.data) {
        (Some(f), _) => f.display().to_string(),
        (None, Some(dir)) => dir.display().to_string(),
        (None, None) => "the embedded example".to_string(),
    }
}

fn draw(a: DrawArgs) -> Result<(), Error> {
    let data = a.data.load()?;
    let p = &data.problem;
    let f = &p.foon;
    let (units, heading) = match (&a.unit_range, &a.around) {
        (Some(r), _) => (
            foon::select::unit_range(f, r)?,
            format!("{}: units {r}", data_name(&a.data)),
        ),
        (None, Some(label)) => (
            foon::select::around(f, label, a.radius)?,
            format!(
                "{}: units within {} step(s) of {label}",
                data_name(&a.data),
                a.radius
            ),
        ),
        (None, None) => (f.unit_ids().collect(), data_name(&a.data)),
    };
    if units.len() > a.max_units {
        return Err(Error::Usage(format!(
            "{} units to draw, more than --max-units {}: choose some with --unit-range or --around LABEL --radius N",
            units.len(),
            a.max_units
        )));
    }
    let pic = emit::picture::of_units(p, &units, format!("{heading} ({} units)", units.len()));
    match a.format {
        PictureFormat::Svg => print!("{}", emit::svg::picture(&pic)),
        PictureFormat::Dot => print!("{}", emit::dot::picture(&pic)),
    }
    Ok(())
}

fn export_pddl(a: PddlArgs) -> Result<(), Error> {
    let data = a.data.load()?;
    let p = &data.problem;
    let (goal, _) = a.goal.resolve(&data)?;
    let form = if a.consume {
        foon::export::pddl::Form::Consume
    } else {
        foon::export::pddl::Form::DeleteFree
    };
    let w = foon::export::pddl::write(p, goal, form, &a.out)?;
    println!(
        "wrote {} and {} ({} form): {} actions, {} propositions",
        w.domain.display(),
        w.problem.display(),
        form.name(),
        w.actions,
        w.propositions
    );
    if !p.in_kitchen(goal) && !Reachability::compute(p).can_make(goal) {
        println!(
            "note: the goal cannot be made from this kitchen; a complete planner proves this task unsolvable"
        );
    }
    Ok(())
}

/// Exit status 1 when the plan is not executable.
fn check_plan(a: CheckArgs) -> Result<ExitCode, Error> {
    let data = a.data.load()?;
    let p = &data.problem;
    let (goal, _) = a.goal.resolve(&data)?;
    let path = a.plan.display().to_string();
    let text = foon::parse::read_to_string(&a.plan)?;
    let steps = foon::parse::plan::read_plan_str(&text, &path, p)?;
    let c = foon::plan::check(p, goal, &steps);
    print!("{}", emit::plan::check_result(p, &path, &steps, &c));
    Ok(if c.is_executable() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Inputs this large get a progress indication (on a terminal only).
const PROGRESS_FILES: usize = 100;
const PROGRESS_BYTES: u64 = 16 << 20;

fn merge(a: MergeArgs) -> Result<(), Error> {
    let show = std::io::stderr().is_terminal();
    let mut shown = false;
    let merged = authoring::merge::merge_into(&a.inputs, &a.out, a.read.options(), |p| {
        if show && (p.files >= PROGRESS_FILES || p.bytes >= PROGRESS_BYTES) {
            eprint!("\r{}", emit::authoring::progress(&p));
            let _ = std::io::stderr().flush();
            shown = true;
        }
    });
    if shown {
        eprintln!();
    }
    let (summary, reads) = merged?;
    warn_skipped(&reads);
    if a.json {
        println!("{}", serde_json::to_string(&summary).expect("serializable"));
    } else {
        print!(
            "{}",
            emit::authoring::merge_summary(&summary, &a.out.display().to_string())
        );
    }
    Ok(())
}

fn convert(a: ConvertArgs) -> Result<(), Error> {
    let format =
        a.to.or_else(|| a.out.as_deref().map(FoonFormat::for_path))
            .unwrap_or(FoonFormat::Plain);
    let (text, reads) = authoring::convert::convert(
        &a.input,
        a.out.as_deref(),
        format,
        !a.no_sources,
        a.read.options(),
    )?;
    warn_skipped(&reads);
    if let Some(text) = text {
        print!("{text}");
    }
    Ok(())
}

fn stats(a: StatsArgs) -> Result<(), Error> {
    let (f, reads) = authoring::inputs::read_all(&a.inputs, a.read.options(), |_| {})?;
    warn_skipped(&reads);
    let s = authoring::stats::stats(&f, a.top);
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&s).expect("serializable")
        );
    } else {
        print!("{}", emit::authoring::stats(&s));
    }
    Ok(())
}

/// Exit status 1 for findings under `--deny`, 2 for input errors.
fn lint(a: LintArgs) -> ExitCode {
    match lint_run(&a) {
        Ok(n) if n > 0 && a.deny => ExitCode::from(1),
        Ok(_) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn lint_run(a: &LintArgs) -> Result<usize, Error> {
    let inputs = lint::Inputs {
        foon: a.inputs.clone(),
        data: a.data.clone(),
        kitchen: a.kitchen.clone(),
        motions: a.motions.clone(),
        utensils: a.utensils.clone(),
    };
    let report = lint::run(&inputs, a.read.options())?;
    warn_skipped(&report.reads);
    for note in &report.notes {
        eprintln!("note: {note}");
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&emit::authoring::lint_json(&report.findings))
                .expect("serializable")
        );
    } else {
        print!("{}", emit::authoring::lint(&report.findings));
    }
    Ok(report.findings.len())
}
