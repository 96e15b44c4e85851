//! `--json`, the one alias every command with a JSON form takes: the same
//! as `--format json`, so neither spelling is refused anywhere.

use clap::Args;

/// `--json`: the same as `--format json`.
#[derive(Args, Clone, Copy, Debug)]
pub struct JsonFlag {
    /// The same as --format json.
    #[arg(long, conflicts_with = "format")]
    pub json: bool,
}

impl JsonFlag {
    /// `json` when `--json` was given, else the `--format` chosen.
    pub fn or<F>(self, json: F, format: F) -> F {
        if self.json { json } else { format }
    }
}

/// `--format` of the commands whose output is a summary or a report: for
/// people, or one JSON object.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TextOrJson {
    /// For people.
    Text,
    /// JSON.
    Json,
}

/// `--format text|json` and `--json`, for the commands that print text or
/// JSON and nothing else.
#[derive(Args, Clone, Copy, Debug)]
pub struct TextOrJsonArgs {
    /// What to print: text for people, or JSON.
    #[arg(long, value_enum, default_value = "text")]
    pub format: TextOrJson,
    #[command(flatten)]
    pub json: JsonFlag,
}

impl TextOrJsonArgs {
    /// Whether JSON was asked for (`--format json` or `--json`).
    pub fn json(self) -> bool {
        self.json.or(TextOrJson::Json, self.format) == TextOrJson::Json
    }
}
