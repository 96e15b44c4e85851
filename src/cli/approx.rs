//! `foon approx`: a task tree for a recipe the FOON does not hold, adapted
//! from the most similar dishes it does.

use super::args::DataArgs;
use super::exit::Done;
use super::out::Out;
use clap::{Args, ValueEnum};
use foon::Error;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum Format {
    /// The candidates as `#` comments, then the best tree as FOON text.
    Text,
    /// JSON: one object (one line per recipe with --recipes, then a summary line).
    Json,
    /// The best tree as an SVG picture.
    Svg,
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("request").required(true).args(["recipe", "ingredients", "recipes"])))]
pub struct ApproxArgs {
    #[command(flatten)]
    data: DataArgs,
    /// A recipe file: {"id", "type", "ingredients": [{"object", "state"}]}.
    #[arg(long, value_name = "FILE")]
    recipe: Option<PathBuf>,
    /// The recipe on the command line: "dish type: a, b (chopped), …".
    #[arg(long, value_name = "LIST")]
    ingredients: Option<String>,
    /// Every *.json recipe under a directory: one answer per recipe and a summary.
    #[arg(long, value_name = "DIR")]
    recipes: Option<PathBuf>,
    /// Word vectors: GloVe's text form, the compact form or a table of `foon compile-vectors` (default: $FOON_VECTORS, else the embedded subset).
    #[arg(long, value_name = "PATH")]
    vectors: Option<PathBuf>,
    /// With --recipes: also write a web page of the answers to DIR/index.html (the page holds its pictures).
    #[arg(long, value_name = "DIR", requires = "recipes")]
    report: Option<PathBuf>,
    /// The --report page written to FILE itself instead of DIR/index.html (the older spelling).
    #[arg(long, value_name = "FILE", conflicts_with = "report")]
    html: Option<PathBuf>,
    /// What to print.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
}

/// Answers the request; a recipe with no tree is a "no".
pub fn run(mut a: ApproxArgs, out: &mut Out) -> Result<Done, Error> {
    a.format = a.json.or(Format::Json, a.format);
    // The report is of a directory's recipes; with one recipe it used to
    // be dropped silently (exit 0, no file).
    if a.recipes.is_none() {
        let flag = match (&a.html, &a.report) {
            (Some(_), _) => Some("--html"),
            (_, Some(_)) => Some("--report"),
            _ => None,
        };
        if let Some(flag) = flag {
            return Err(Error::Usage(format!(
                "{flag} writes the report of --recipes DIR; with --recipe or --ingredients there is none (use --format svg for a picture)"
            )));
        }
    }
    let inputs = a.data.inputs(None);
    let data = super::exit::leak_until_exit(a.data.load()?);
    let sim = foon::load_similarity_within(a.vectors.as_deref(), data.memory_limit)?;
    let requests = match (&a.recipe, &a.ingredients, &a.recipes) {
        (Some(f), _, _) => vec![foon::read_recipe(f)?],
        (_, Some(line), _) => vec![foon::ApproxRequest::from_line(line)?],
        (_, _, Some(dir)) => foon::read_recipes(dir)?,
        _ => unreachable!("clap requires one of them"),
    };
    super::args::say_reference(
        &data.reference(
            inputs.uses_example(),
            requests
                .iter()
                .flat_map(|r| r.ingredients.iter().map(|w| w.object.as_str())),
        ),
        if requests.len() == 1 {
            "the recipe"
        } else {
            "the recipes"
        },
    );
    let many = a.recipes.is_some();
    let mut rows = Vec::with_capacity(requests.len());
    let mut bar = foon::print::term::Progress::new(requests.len());
    answer_in_order(data, &inputs, &sim, &requests, |done, answer, seconds| {
        // A table's vector found corrupt is known only when it is read: no
        // answer that lacked it is printed.
        if let Some(e) = sim.vectors.fault() {
            return Err(e);
        }
        bar.update(done, &requests[done].id);
        match a.format {
            Format::Json if many => {
                out.line(&foon::answer_json(&answer, false, seconds).to_string())?
            }
            Format::Json => out.line(
                &serde_json::to_string_pretty(&foon::answer_json(&answer, true, seconds))
                    .expect("serializable"),
            )?,
            Format::Text if many => out.print(&foon::answer_line(&answer))?,
            Format::Text => out.print(&foon::answer_text(&answer))?,
            Format::Svg => match foon::answer_svg(&answer) {
                Some(svg) => out.print(&svg)?,
                None => super::out::warn(&foon::answer_text(&answer)),
            },
        }
        rows.push((answer, seconds));
        Ok(())
    })?;
    bar.finish();
    if many {
        let s = foon::summary(&rows);
        match a.format {
            Format::Json => out.line(&foon::summary_json(&s).to_string())?,
            _ => out.line(&format!("# {}", foon::summary_line(&s)))?,
        }
        if a.html.is_some() || a.report.is_some() {
            // The page is made whole before it is written (issue 27).
            data.check_memory("writing the report page", foon::recipes_html_bytes(&rows))?;
        }
        if let Some(h) = &a.html {
            foon::write_report(h, &foon::recipes_html(&rows))?;
        }
        if let Some(dir) = &a.report {
            foon::write_report_dir(dir, &foon::recipes_html(&rows))?;
        }
    }
    Ok(if rows.iter().all(|r| r.0.best().is_some()) {
        Done::Yes
    } else {
        Done::No
    })
}

/// Each request's answer and its time, handed to `each` in the order of
/// `requests`. Recipes are independent, so they are spread over the
/// machine's cores: an approximator a thread (its caches are its own, and
/// a cache only saves work, so the answers are the same), each answer
/// handed on as soon as those before it are, so the output streams.
fn answer_in_order(
    data: &foon::Dataset,
    inputs: &foon::Inputs,
    sim: &foon::Similarity,
    requests: &[foon::ApproxRequest],
    mut each: impl FnMut(usize, foon::ApproxAnswer, f64) -> Result<(), Error>,
) -> Result<(), Error> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(requests.len());
    if threads <= 1 {
        let approx = data.approximator(inputs, sim)?;
        for (i, r) in requests.iter().enumerate() {
            let start = Instant::now();
            let answer = approx.approximate(r);
            each(i, answer, start.elapsed().as_secs_f64())?;
        }
        return Ok(());
    }
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel();
    std::thread::scope(|s| {
        for _ in 0..threads {
            let tx = tx.clone();
            let next = &next;
            s.spawn(move || {
                let approx = match data.approximator(inputs, sim) {
                    Ok(a) => a,
                    Err(e) => return drop(tx.send(Err(e))),
                };
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(r) = requests.get(i) else { break };
                    let start = Instant::now();
                    let answer = approx.approximate(r);
                    // The receiver is gone when printing failed (a closed
                    // pipe): stop after this recipe.
                    if tx
                        .send(Ok((i, answer, start.elapsed().as_secs_f64())))
                        .is_err()
                    {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut waiting = BTreeMap::new();
        let mut due = 0;
        for got in rx {
            let (i, answer, seconds) = got?;
            waiting.insert(i, (answer, seconds));
            while let Some((answer, seconds)) = waiting.remove(&due) {
                each(due, answer, seconds)?;
                due += 1;
            }
        }
        Ok(())
    })
}

/// `search --substitute`: stand-ins for what blocks a goal, with the model
/// of `FOON_VECTORS` or the embedded one.
pub fn stand_ins(
    data_args: &DataArgs,
    data: &foon::Dataset,
    why: &foon::CannotMake,
) -> Result<foon::StandIns, Error> {
    let sim = foon::load_similarity(None)?;
    let approx = data.approximator(&data_args.inputs(None), &sim)?;
    let stand_ins = approx.stand_ins(why);
    match sim.vectors.fault() {
        Some(e) => Err(e),
        None => Ok(stand_ins),
    }
}

/// The JSON of a search's row with `substitutes` added when asked for and
/// the goal cannot be made.
pub fn with_stand_ins(
    asked: bool,
    data_args: &DataArgs,
    data: &foon::Dataset,
    row: &foon::Row,
    mut j: serde_json::Value,
) -> Result<serde_json::Value, Error> {
    if let (true, foon::Outcome::CannotMake { why, .. }) = (asked, &row.outcome) {
        j["substitutes"] = foon::stand_ins_json(&stand_ins(data_args, data, why)?);
    }
    Ok(j)
}
