//! `foon compile-vectors` and the table it writes, end to end: the table
//! answers `approx` as the text it was compiled from (`--vectors` and
//! `FOON_VECTORS`), and a cut or corrupt table is refused with exit status 2
//! and a message naming the file and what was expected.

use std::path::Path;
use std::process::{Command, Output};

fn foon(args: &[&str], vectors_env: Option<&Path>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_foon"));
    c.args(args).env_remove("FOON_VECTORS");
    if let Some(v) = vectors_env {
        c.env("FOON_VECTORS", v);
    }
    c.output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A made-up model of the example kitchen's words in 8 dimensions, with
/// `zucchini` beside `cucumber` (so the answer substitutes one for the
/// other) and `tomato` given twice (the first line counts).
fn small_model() -> String {
    let words = "tomato cucumber salad lemon lemonade juice olive oil water sugar flour pancake \
                 batter milk bowl glass knife spoon pan stove whisk squeezer chopped sliced whole";
    let mut text = String::new();
    let vector = |seed: usize| -> Vec<f64> {
        (0..8)
            .map(|d| ((seed * 8 + d) as f64 * 0.731).sin())
            .collect()
    };
    let line = |w: &str, v: &[f64]| {
        let xs: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
        format!("{w} {}\n", xs.join(" "))
    };
    for (i, w) in words.split_whitespace().enumerate() {
        text.push_str(&line(w, &vector(i + 1)));
    }
    let near: Vec<f64> = vector(2).iter().map(|x| x + 0.05).collect();
    text.push_str(&line("zucchini", &near));
    text.push_str(&line("tomato", &[0.5; 8]));
    text
}

/// The JSON answer without its time.
fn answer(o: &Output) -> serde_json::Value {
    assert!(o.status.code().is_some_and(|c| c < 2), "{}", stderr(o));
    let mut j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    j.as_object_mut().unwrap().remove("time_ms");
    j
}

fn compiled(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let text = dir.join("small.txt");
    std::fs::write(&text, small_model()).unwrap();
    let table = dir.join("small.fvt");
    let o = foon(
        &[
            "compile-vectors",
            text.to_str().unwrap(),
            "-o",
            table.to_str().unwrap(),
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        (j["words"].as_u64(), j["dims"].as_u64()),
        (Some(26), Some(8))
    );
    (text, table)
}

const REQUEST: &str = "salad: tomato (chopped), zucchini (sliced), olive oil";

/// Requests whose answers hang on the model's cosines (checked: they change
/// when the table gives each word another word's vector).
const BY_COSINE: [&str; 2] = [
    "salad: zucchini, lime, oil",
    "pancake: flour, milk, egg, zucchini",
];

#[test]
fn a_compiled_table_answers_as_its_text() {
    let dir = tempfile::tempdir().unwrap();
    let (text, table) = compiled(dir.path());
    let ask = |request: &str, vectors: &Path| {
        answer(&foon(
            &[
                "approx",
                "--ingredients",
                request,
                "--vectors",
                vectors.to_str().unwrap(),
                "--json",
            ],
            None,
        ))
    };
    for request in BY_COSINE {
        assert_eq!(ask(request, &table), ask(request, &text), "{request}");
    }
    let from_text = ask(REQUEST, &text);
    assert_eq!(ask(REQUEST, &table), from_text);
    // The made-up model's own choice: zucchini takes cucumber's place.
    assert_eq!(from_text["splices"][0]["role"], "cucumber", "{from_text:#}");
    let by_env = answer(&foon(
        &["approx", "--ingredients", REQUEST, "--json"],
        Some(&table),
    ));
    assert_eq!(by_env, from_text);
}

#[test]
fn a_cut_or_corrupt_table_is_refused_with_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let (_, table) = compiled(dir.path());
    let bytes = std::fs::read(&table).unwrap();
    let bad = dir.path().join("bad.fvt");
    let ask = |bytes: &[u8]| {
        std::fs::write(&bad, bytes).unwrap();
        foon(
            &[
                "approx",
                "--ingredients",
                REQUEST,
                "--vectors",
                bad.to_str().unwrap(),
            ],
            None,
        )
    };
    let o = ask(&bytes[..bytes.len() - 5]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let want = format!(
        "bad.fvt:1: word-vector table, byte {}: expected {} bytes for 26 words of 8 dimensions",
        bytes.len() - 5,
        bytes.len()
    );
    assert!(stderr(&o).contains(&want), "{}", stderr(&o));
    // Every vector's first number made NaN: the first word looked up is
    // named, and nothing is printed.
    let mut corrupt = bytes.clone();
    let vectors_at = bytes.len() - 26 * 8 * 4;
    for v in corrupt[vectors_at..].chunks_exact_mut(32) {
        v[..4].copy_from_slice(&f32::NAN.to_le_bytes());
    }
    let o = ask(&corrupt);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    assert!(
        stderr(&o).contains("bad.fvt:1: word-vector table, byte ")
            && stderr(&o).contains("expected the unit vector of '"),
        "{}",
        stderr(&o)
    );
    // A table is not compiled again.
    let o = foon(
        &[
            "compile-vectors",
            table.to_str().unwrap(),
            "-o",
            bad.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("is a word-vector table already"),
        "{}",
        stderr(&o)
    );
}
