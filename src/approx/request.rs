//! What a caller asks for: a dish type and the ingredients, each in a
//! state, from a recipe file (`{"id", "type", "ingredients": [{"object",
//! "state"}]}`) or a line (`salad: cucumber (chopped), feta cheese`).

use crate::error::{Error, ParseError, Result};
use serde::Deserialize;

/// One requested ingredient.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Wanted {
    /// The ingredient (`cucumber`).
    pub object: String,
    /// The state it should be in, if given (`chopped`).
    pub state: Option<String>,
}

/// A request: the recipe's id, its dish type and its ingredients as given
/// (repeats and all; the method merges them).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Request {
    /// The recipe's id (the file's, or `ingredients` for a line).
    pub id: String,
    /// The dish type (`salad`), if given.
    pub dish_type: Option<String>,
    /// The ingredients.
    pub ingredients: Vec<Wanted>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RecipeJson {
    id: Option<String>,
    #[serde(rename = "type")]
    dish_type: Option<String>,
    ingredients: Vec<IngredientJson>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct IngredientJson {
    object: String,
    state: Option<String>,
}

/// A name as a request gives it, as the FOON writes names: lower case, each
/// run of white space (a tab, a line break) one space, none at the ends. A
/// tab or a line break kept in a name would end up in the FOON text written
/// for the tree, where it splits a line into two that mean something else.
fn name_of(s: &str) -> String {
    s.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase()
}

/// The most ingredients a recipe may list: each one missing from the
/// dish is spliced in and the whole adapted tree checked again, so the work
/// grows with the square of the ingredients (2,000 FOON labels took 52 s);
/// the shared recipes list at most 19.
pub const MAX_INGREDIENTS: usize = 64;

fn too_many(n: usize) -> String {
    format!(
        "the recipe lists {n} ingredients; at most {MAX_INGREDIENTS} are adapted (a recipe lists a few dozen at most)"
    )
}

impl Request {
    /// A recipe file's text; `name` is the file, for messages.
    pub fn from_json(text: &str, name: &str) -> Result<Request> {
        // A byte-order mark is dropped, as from every input.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let r: RecipeJson = serde_json::from_str(text).map_err(|e| {
            // The place is said once, before the message, as for every file.
            let said = e.to_string();
            let said = said.rfind(" at line ").map_or(said.as_str(), |at| &said[..at]);
            Error::Parse(ParseError {
                path: name.to_string(),
                line: e.line().max(1),
                column: Some(e.column().max(1)),
                message: format!(
                    "expected a recipe {{\"id\", \"type\", \"ingredients\": [{{\"object\", \"state\"}}]}}: {}",
                    crate::error::excerpt_to(said, 300)
                ),
                in_unit: false,
            })
        })?;
        let stem = std::path::Path::new(name)
            .file_stem()
            .map_or(name.to_string(), |s| s.to_string_lossy().into_owned());
        let ingredients: Vec<Wanted> = r
            .ingredients
            .into_iter()
            .filter(|i| !i.object.trim().is_empty())
            .map(|i| Wanted {
                object: name_of(&i.object),
                state: i.state.map(|s| name_of(&s)).filter(|s| !s.is_empty()),
            })
            .collect();
        if ingredients.len() > MAX_INGREDIENTS {
            return Err(Error::parse(name, 1, too_many(ingredients.len())));
        }
        if ingredients.is_empty() {
            return Err(Error::Parse(ParseError {
                path: name.to_string(),
                line: 1,
                column: None,
                message: "the recipe lists no ingredients (expected at least one {\"object\", \"state\"})".into(),
                in_unit: false,
            }));
        }
        Ok(Request {
            id: r.id.unwrap_or(stem),
            dish_type: r.dish_type.map(|t| name_of(&t)).filter(|t| !t.is_empty()),
            ingredients,
        })
    }

    /// A line `type: a, b (state), …`; the type and its colon may be left
    /// out.
    pub fn from_line(line: &str) -> Result<Request> {
        let (dish_type, list) = match line.split_once(':') {
            Some((t, rest)) => (Some(name_of(t)).filter(|t| !t.is_empty()), rest),
            None => (None, line),
        };
        // Without its type a request cannot be answered as a cook would (a
        // "banana pancake" is a pancake, not whatever dish fits best).
        if dish_type.is_none() {
            return Err(Error::Usage(format!(
                "--ingredients: '{}' names no dish type; expected \"type: a, b (state), …\" (e.g. \"pancake: banana (mashed), flour, egg\")",
                crate::error::excerpt(line.trim())
            )));
        }
        let mut ingredients = Vec::new();
        for item in list.split(',') {
            let item = item.trim();
            if item.is_empty() {
                continue;
            }
            let (object, state) = match item.split_once('(') {
                Some((o, s)) => {
                    let Some(s) = s.trim().strip_suffix(')') else {
                        return Err(Error::Usage(format!(
                            "--ingredients: '{}' opens a state with ( but does not close it; expected \"type: a, b (state), …\"",
                            crate::error::excerpt(item)
                        )));
                    };
                    (o.trim(), Some(name_of(s)).filter(|s| !s.is_empty()))
                }
                None => (item, None),
            };
            if object.is_empty() {
                return Err(Error::Usage(format!(
                    "--ingredients: '{}' has a state but no ingredient",
                    crate::error::excerpt(item)
                )));
            }
            ingredients.push(Wanted {
                object: name_of(object),
                state,
            });
        }
        if ingredients.len() > MAX_INGREDIENTS {
            return Err(Error::Usage(format!(
                "--ingredients: {}",
                too_many(ingredients.len())
            )));
        }
        if ingredients.is_empty() {
            return Err(Error::Usage(
                "--ingredients lists no ingredient; expected \"type: a, b (state), …\"".into(),
            ));
        }
        Ok(Request {
            id: "ingredients".into(),
            dish_type,
            ingredients,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tab or a line break in a name became part of an object's label,
    /// and the tree written as FOON text split its lines there.
    #[test]
    fn white_space_in_a_name_is_one_space() {
        let r = Request::from_line("Sal\tad: to\tma\nto (Sli  ced)").unwrap();
        assert_eq!(r.dish_type.as_deref(), Some("sal ad"));
        assert_eq!(r.ingredients[0].object, "to ma to");
        assert_eq!(r.ingredients[0].state.as_deref(), Some("sli ced"));
        let j = r#"{"id": "x", "type": "a\nb", "ingredients": [{"object": " to\tma\r\nto ", "state": "whole\n"}]}"#;
        let r = Request::from_json(j, "x.json").unwrap();
        assert_eq!(r.dish_type.as_deref(), Some("a b"));
        assert_eq!(r.ingredients[0].object, "to ma to");
        assert_eq!(r.ingredients[0].state.as_deref(), Some("whole"));
    }

    #[test]
    fn a_line_gives_type_ingredients_and_states() {
        let r = Request::from_line("Salad: cucumber (Chopped), feta cheese, , tomato ()").unwrap();
        assert_eq!(r.dish_type.as_deref(), Some("salad"));
        let got: Vec<(&str, Option<&str>)> = r
            .ingredients
            .iter()
            .map(|w| (w.object.as_str(), w.state.as_deref()))
            .collect();
        assert_eq!(
            got,
            [
                ("cucumber", Some("chopped")),
                ("feta cheese", None),
                ("tomato", None)
            ]
        );
        assert!(Request::from_line("salad: a (b").is_err());
        assert!(Request::from_line("salad:").is_err());
    }

    #[test]
    fn a_recipe_file_is_read_and_a_bad_one_named() {
        let r = Request::from_json(
            r#"{"id": "x1", "type": "soup", "ingredients": [{"object": "Leek", "state": "sliced"}]}"#,
            "r/x1.json",
        )
        .unwrap();
        assert_eq!(r.id, "x1");
        assert_eq!(r.ingredients[0].object, "leek");
        let e =
            Request::from_json(r#"{"type": "soup", "ingredients": []}"#, "r/x2.json").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("r/x2.json:1: the recipe lists no"),
            "{e}"
        );
        let e = Request::from_json("[1]", "r/x3.json").unwrap_err();
        assert!(e.to_string().starts_with("r/x3.json:1:"), "{e}");
    }
}
