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

/// Writes `f` in `format` to `out`. `sources` adds the `# source:` comments
/// to text (JSON always carries them).
fn render_into(f: &Foon, format: Format, sources: bool, out: &mut String) {
    match format {
        Format::Plain => crate::format::foon_text::write_foon(f, Dialect::Plain, sources, out),
        Format::Ided => crate::format::foon_text::write_foon(f, Dialect::Ided, sources, out),
        Format::Json => crate::format::foon_json::write_foon(f, out),
        Format::LabJson => crate::format::lab_json::write_lab_json(f, out),
    }
}

/// The length in bytes of [`render_into`]'s text, found without holding it.
pub fn rendered_len(f: &Foon, format: Format, sources: bool) -> usize {
    match format {
        Format::Plain => crate::format::foon_text::foon_len(f, Dialect::Plain, sources),
        Format::Ided => crate::format::foon_text::foon_len(f, Dialect::Ided, sources),
        Format::Json => crate::format::foon_json::json_len(f),
        // The lab's form has no counting writer: measured by writing it.
        Format::LabJson => {
            let mut s = String::new();
            crate::format::lab_json::write_lab_json(f, &mut s);
            s.len()
        }
    }
}

/// [`render`], refused before the text is made when it would not fit in
/// the memory limit beside what the process holds; `what` names the FOON in
/// the message.
pub fn render_within(
    f: &Foon,
    format: Format,
    sources: bool,
    limit: Option<crate::util::limits::MemoryLimit>,
    what: &str,
) -> Result<String, Error> {
    let need = rendered_len(f, format, sources);
    if let Some(l) = limit {
        l.check_room(
            &format!("{what}: writing it as {} text", format.name()),
            need as u64,
        )?;
    }
    let mut out = String::with_capacity(need);
    render_into(f, format, sources, &mut out);
    Ok(out)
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
    let inputs = std::slice::from_ref(input);
    let (f, reads) = crate::load::files::read_all(inputs, opts, |_| {})?;
    let limit = opts
        .memory_limit
        .or_else(crate::util::limits::MemoryLimit::of_machine);
    let what = crate::load::files::describe(inputs);
    let text = render_within(&f, format, sources, limit, &what)?;
    match output {
        Some(p) => {
            crate::util::atomic_write::write_atomic(p, text.as_bytes())?;
            Ok((None, reads))
        }
        None => Ok((Some(text), reads)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::util::limits::MemoryLimit;

    #[test]
    fn the_text_is_measured_before_it_is_made_and_refused_past_the_limit() {
        let data = crate::Dataset::example();
        let f = &data.problem.foon;
        for format in [Format::Plain, Format::Ided, Format::Json] {
            for sources in [false, true] {
                let mut text = String::new();
                render_into(f, format, sources, &mut text);
                assert_eq!(rendered_len(f, format, sources), text.len());
                let roomy = MemoryLimit::megabytes(1 << 30);
                let within = render_within(f, format, sources, Some(roomy), "f.txt").unwrap();
                assert_eq!(within, text);
            }
        }
        if crate::util::limits::resident_memory().is_some() {
            let tiny = MemoryLimit::megabytes(0);
            let e = render_within(f, Format::Json, true, Some(tiny), "f.txt").unwrap_err();
            let e = e.to_string();
            assert!(
                e.starts_with("f.txt: writing it as json text needs about "),
                "{e}"
            );
            assert!(e.ends_with("more than the limit of 0 MiB set by --memory-limit"));
        }
    }
}
