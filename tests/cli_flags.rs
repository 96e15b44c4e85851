//! One spelling per idea (issue 25): walks the command tree clap builds
//! (`foon cli-flags`, hidden, prints it) and fails when a command that
//! prints output lacks `--format`, when `--json` is missing beside a
//! `--format` that has JSON, when an output path is spelled other than
//! `-o/--out FILE|DIR`, or when docs/cli.md's table no longer says what the
//! commands take.

use serde_json::Value;
use std::process::Command;

/// Commands whose output is not a result to format, and why.
const NO_FORMAT: &[(&str, &str)] = &[(
    "serve",
    "prints the URL it listens on; its answers are the page and /api/",
)];

fn commands() -> Vec<Value> {
    let o = Command::new(env!("CARGO_BIN_EXE_foon"))
        .arg("cli-flags")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn name(c: &Value) -> &str {
    c["command"].as_str().unwrap()
}

/// The argument spelled `--long` (its own name or an alias).
fn arg<'a>(c: &'a Value, long: &str) -> Option<&'a Value> {
    c["args"]
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["long"] == long || a["aliases"].as_array().unwrap().iter().any(|x| x == long))
}

/// The values `--format` takes: clap's list, else the `a|b|c` of its value name.
fn format_values(a: &Value) -> Vec<String> {
    let listed: Vec<String> = a["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    if !listed.is_empty() {
        return listed;
    }
    a["value_name"]
        .as_str()
        .unwrap_or("")
        .split('|')
        .map(String::from)
        .collect()
}

#[test]
fn every_command_that_prints_output_takes_format_and_json() {
    let all = commands();
    assert!(all.len() >= 15, "too few commands: {all:?}");
    let mut faults = Vec::new();
    for c in &all {
        let n = name(c);
        if NO_FORMAT.iter().any(|(x, _)| *x == n) {
            continue;
        }
        let Some(f) = arg(c, "format") else {
            faults.push(format!("{n}: no --format"));
            continue;
        };
        let values = format_values(f);
        if values.iter().any(|v| v == "json") {
            match arg(c, "json") {
                Some(j) if j["flag"] == true => {}
                _ => faults.push(format!("{n}: --format has json but there is no --json")),
            }
        }
        if values.iter().any(|v| v == "text") && f["default"] != "text" {
            faults.push(format!(
                "{n}: --format has text but defaults to {}",
                f["default"]
            ));
        }
    }
    assert!(faults.is_empty(), "{faults:#?}");
}

#[test]
fn output_paths_and_reports_are_spelled_one_way() {
    let mut faults = Vec::new();
    for c in &commands() {
        let n = name(c);
        for a in c["args"].as_array().unwrap() {
            let long = a["long"].as_str().unwrap();
            if long == "output" {
                faults.push(format!(
                    "{n}: --output is an alias of --out, not its own flag"
                ));
            }
            if long == "out" {
                if a["short"] != "o" {
                    faults.push(format!("{n}: --out without -o"));
                }
                if a["value_name"] != "FILE" && a["value_name"] != "DIR" {
                    faults.push(format!(
                        "{n}: --out takes {}, not FILE or DIR",
                        a["value_name"]
                    ));
                }
            }
            if long == "report" && a["value_name"] != "DIR" {
                faults.push(format!("{n}: --report takes {}, not DIR", a["value_name"]));
            }
            // The one older spelling kept: approx --html FILE, beside --report DIR.
            if long == "html" && (n != "approx" || arg(c, "report").is_none()) {
                faults.push(format!("{n}: --html is spelled --report DIR"));
            }
        }
    }
    assert!(faults.is_empty(), "{faults:#?}");
}

/// The table docs/cli.md holds, built from the command tree.
fn table(all: &[Value]) -> String {
    let mut out = String::from(
        "| command | `--format` (default first) | `--json` | `-o/--out` | `--report` |\n|---|---|---|---|---|\n",
    );
    for c in all {
        let n = name(c);
        let format = match arg(c, "format") {
            None => "—".to_string(),
            Some(f) => {
                let mut values = format_values(f);
                if let Some(d) = f["default"].as_str() {
                    values.retain(|v| v != d);
                    values.insert(0, format!("**{d}**"));
                }
                let mut cell = values.join(", ");
                if f["long"] != "format" {
                    cell.push_str(&format!(" (also `--{}`)", f["long"].as_str().unwrap()));
                }
                cell
            }
        };
        let json = if arg(c, "json").is_some() {
            "yes"
        } else {
            "—"
        };
        let out_cell = match arg(c, "out") {
            None => "—".to_string(),
            Some(o) => {
                let mut cell = o["value_name"].as_str().unwrap().to_string();
                for alias in o["aliases"].as_array().unwrap() {
                    cell.push_str(&format!(" (also `--{}`)", alias.as_str().unwrap()));
                }
                cell
            }
        };
        let report = match (arg(c, "report"), arg(c, "html")) {
            (None, _) => "—".to_string(),
            (Some(_), None) => "DIR".to_string(),
            (Some(_), Some(_)) => "DIR (also `--html FILE`)".to_string(),
        };
        out.push_str(&format!(
            "| `{n}` | {format} | {json} | {out_cell} | {report} |\n"
        ));
    }
    out
}

#[test]
fn docs_cli_md_holds_the_table_of_the_commands() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cli.md"))
        .expect("docs/cli.md");
    let start =
        doc.find("<!-- flags -->\n").expect("flags start marker") + "<!-- flags -->\n".len();
    let end = doc.find("<!-- /flags -->").expect("flags end marker");
    let want = table(&commands());
    assert_eq!(
        &doc[start..end],
        want,
        "docs/cli.md's table differs from the commands; the table they have:\n{want}"
    );
}

/// Each algorithm's name (the `--algorithm` value) and family (moved from
/// the unit test of `src/search/registry.rs`).
#[test]
fn each_variant_has_its_own_entry() {
    let expected = [
        (foon::Algorithm::Ids, "ids", "DepthFirst"),
        (foon::Algorithm::GbfsSuccess, "gbfs-success", "Greedy"),
        (foon::Algorithm::GbfsInputs, "gbfs-inputs", "Greedy"),
        (foon::Algorithm::Optimal, "optimal", "Exact(Units)"),
        (
            foon::Algorithm::MaxSuccess,
            "max-success",
            "Exact(Probability)",
        ),
        (foon::Algorithm::MinCost, "min-cost", "Exact(UserCost)"),
    ];
    assert_eq!(foon::Algorithm::all().len(), expected.len());
    for (a, name, family) in expected {
        assert_eq!(a.name(), name);
        assert_eq!(format!("{:?}", a.spec().family), family);
        assert_eq!(name.parse::<foon::Algorithm>(), Ok(a));
    }
}
