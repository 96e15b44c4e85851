//! `foon cli-flags` (hidden): every command and its flags as JSON lines,
//! read off clap's own tree, so a test can check that the shared flags are
//! spelled one way everywhere and that docs/cli.md's table says so.

use super::exit::Done;
use super::out::Out;
use clap::{Arg, Command};
use foon::Error;

/// Prints one JSON line per command that runs (a group such as `export`
/// is not one; its subcommands are).
pub fn run(root: &Command, out: &mut Out) -> Result<Done, Error> {
    let mut lines = Vec::new();
    walk(root, "", &mut lines);
    for l in lines {
        out.line(&l)?;
    }
    Ok(Done::Yes)
}

fn walk(c: &Command, prefix: &str, lines: &mut Vec<String>) {
    for sub in c.get_subcommands().filter(|s| !s.is_hide_set()) {
        let name = format!("{prefix}{}", sub.get_name());
        if sub.has_subcommands() {
            walk(sub, &format!("{name} "), lines);
            continue;
        }
        let args: Vec<_> = sub
            .get_arguments()
            .filter(|a| a.get_long().is_some() && a.get_long() != Some("help"))
            .map(arg)
            .collect();
        lines.push(serde_json::json!({"command": name, "args": args}).to_string());
    }
}

fn arg(a: &Arg) -> serde_json::Value {
    let flag = !a.get_action().takes_values();
    serde_json::json!({
        "long": a.get_long(),
        "short": a.get_short().map(String::from),
        "aliases": a.get_all_aliases().unwrap_or_default(),
        "value_name": a.get_value_names().and_then(|v| v.first()).map(|s| s.to_string()),
        "values": if flag { Vec::new() } else {
            a.get_possible_values().iter().map(|v| v.get_name().to_string()).collect()
        },
        "value_aliases": a.get_possible_values().iter()
            .flat_map(|v| v.get_name_and_aliases().skip(1).map(String::from).collect::<Vec<_>>())
            .collect::<Vec<_>>(),
        "default": a.get_default_values().first().map(|d| d.to_string_lossy().to_string()),
        "flag": flag,
    })
}
