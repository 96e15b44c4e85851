//! `foon generate`: a synthetic universal FOON.

use super::exit::Done;
use super::out::Out;
use clap::Args;
use foon::Error;
use foon::interrupt;
use foon::limits::MemoryLimit;
use foon::print::readable;
use std::path::PathBuf;

#[derive(Args)]
pub struct GenerateArgs {
    /// Functional units, after duplicates are dropped.
    #[arg(long, value_name = "N")]
    units: usize,
    /// Seed: the same seed gives the same files.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Directory to write FOON.txt, kitchen.json, goal_nodes.json, motion.txt, utensils.txt into (new or empty).
    #[arg(short, long, value_name = "DIR")]
    out: PathBuf,
    /// Write into a directory that is not empty, replacing those five files (its other files are kept).
    #[arg(long)]
    force: bool,
    /// Memory generation may use, in MiB (2^20 bytes). Default: what the machine has available.
    #[arg(long, value_name = "MiB")]
    memory_limit: Option<u64>,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
}

pub fn run(a: GenerateArgs, out: &mut Out) -> Result<Done, Error> {
    if a.units == 0 {
        return Err(Error::Usage("--units: expected at least 1 unit".into()));
    }
    let limit = a.memory_limit.map(MemoryLimit::megabytes);
    if let Some(l) = limit.or_else(MemoryLimit::of_machine) {
        l.check_generate(a.units)?;
    }
    if !a.force {
        foon::require_empty(&a.out)?;
    }
    let _polling = interrupt::polling();
    let options = foon::GenerateOptions {
        units: a.units,
        seed: a.seed,
    };
    let mut bar = foon::print::term::Progress::new(a.units);
    let generated = foon::generate_watched(
        options,
        &mut |made| bar.update(made, "units"),
        &interrupt::requested,
    );
    bar.finish();
    let Some(g) = generated else {
        return Err(Error::Interrupted("nothing was written".into()));
    };
    // Ctrl-C from here stops the writing too: the five files are written
    // as one, so all of them or none.
    g.write_dir_until(&a.out, &interrupt::requested)?;
    if a.format.json() {
        let j = serde_json::json!({
            "units": g.foon.units().len(),
            "objects": g.foon.objects().len(),
            "goals": g.goals.len(),
            "dir": a.out.display().to_string(),
        });
        out.line(&j.to_string())?;
        return Ok(Done::Yes);
    }
    out.line(&format!(
        "wrote {}, {}, {} to {}",
        readable::count(g.foon.units().len(), "unit"),
        readable::count(g.foon.objects().len(), "object"),
        readable::count(g.goals.len(), "goal"),
        a.out.display()
    ))?;
    Ok(Done::Yes)
}
