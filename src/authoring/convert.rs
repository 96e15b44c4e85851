//! `foon convert`: one FOON between its written forms, the plain text
//! dialect, the ID'd dialect and JSON (`docs/json-schema.md`). Every form
//! carries all the model holds (units in order, motion and object notes,
//! each unit's first place as a `# source:` comment in text), so a round
//! trip through any of them reads back to the same graph.

use crate::error::Error;
use crate::format::Dialect;
use crate::model::graph::Foon;
use std::path::Path;

/// A written form of a FOON, as `--to` names it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Format {
    /// FOON text with `O`, `S`, `M` (the universal FOON's dialect).
    Plain,
    /// FOON text with `O12`, `S3`, `M4` (the FOON-111 subgraphs' dialect).
    Ided,
    /// The JSON form.
    Json,
    /// The lab's JSON form (FOON_API's, which FOON_view loads).
    LabJson,
}

impl std::str::FromStr for Format {
    type Err = String;

    fn from_str(s: &str) -> Result<Format, String> {
        match s {
            "plain" | "text" | "txt" => Ok(Format::Plain),
            "ided" | "id" => Ok(Format::Ided),
            "json" => Ok(Format::Json),
            "lab-json" | "lab" => Ok(Format::LabJson),
            _ => Err(format!(
                "`{s}` is not a FOON format: expected plain, ided, json or lab-json"
            )),
        }
    }
}

impl Format {
    /// Its name as `--to` takes it: `plain`, `ided` or `json`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Plain => "plain",
            Format::Ided => "ided",
            Format::Json => "json",
            Format::LabJson => "lab-json",
        }
    }

    /// The format an output path asks for: JSON for `.json`, else plain.
    pub fn for_path(path: &Path) -> Format {
        match path.extension().and_then(|e| e.to_str()) {
            Some("json") => Format::Json,
            _ => Format::Plain,
        }
    }
}

/// `f` in `format`. `sources` adds the `# source:` comments to text (JSON
/// always carries them).
pub fn render(f: &Foon, format: Format, sources: bool) -> String {
    let mut out = String::new();
    match format {
        Format::Plain => crate::format::foon_text::write_foon(f, Dialect::Plain, sources, &mut out),
        Format::Ided => crate::format::foon_text::write_foon(f, Dialect::Ided, sources, &mut out),
        Format::Json => crate::format::foon_json::write_foon(f, &mut out),
        Format::LabJson => crate::format::lab_json::write_lab_json(f, &mut out),
    }
    out
}

/// Converts `input` to `output` (atomically) or returns the text when
/// `output` is `None`; the file's report comes back too.
pub fn convert(
    input: &crate::load::Input,
    output: Option<&Path>,
    format: Format,
    sources: bool,
    opts: crate::load::files::ReadOptions,
) -> Result<(Option<String>, Vec<crate::load::files::FileRead>), Error> {
    let (f, reads) = crate::load::files::read_all(std::slice::from_ref(input), opts, |_| {})?;
    let text = render(&f, format, sources);
    match output {
        Some(p) => {
            crate::util::atomic_file::write_atomic(p, text.as_bytes())?;
            Ok((None, reads))
        }
        None => Ok((Some(text), reads)),
    }
}
