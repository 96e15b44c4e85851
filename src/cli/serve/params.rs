//! What a request asks, read from its query string or its JSON body, each
//! parameter checked: a bad or unknown one is a 400 naming it and what was
//! expected.

use super::answer::Fail;
use axum::http::Uri;
use foon::{Algorithm, Goal, ObjectSpec};
use serde::Deserialize;

/// A query string's parameters, each allowed name at most once.
pub struct Query {
    pairs: Vec<(String, String)>,
}

impl Query {
    /// The parameters of `uri`; a name not in `allowed`, or given twice,
    /// is refused.
    pub fn parse(uri: &Uri, allowed: &[&str]) -> Result<Query, Fail> {
        let pairs: Vec<(String, String)> = match uri.query() {
            None => Vec::new(),
            Some(q) => {
                axum::extract::Query::<Vec<(String, String)>>::try_from_uri(uri)
                    .map_err(|e| {
                        Fail::bad(format!("query string {:?}: {e}", foon::print::excerpt(q)))
                    })?
                    .0
            }
        };
        for (i, (k, _)) in pairs.iter().enumerate() {
            if !allowed.contains(&k.as_str()) {
                return Err(Fail::bad(format!(
                    "unknown parameter {k:?}; this path takes {}",
                    expected(allowed)
                )));
            }
            if pairs[..i].iter().any(|(j, _)| j == k) {
                return Err(Fail::bad(format!("parameter {k:?} given twice")));
            }
        }
        Ok(Query { pairs })
    }

    /// The value of `name`, if given.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.pairs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// The value of `name`, which must be given.
    pub fn required(&self, name: &str) -> Result<&str, Fail> {
        self.get(name)
            .ok_or_else(|| Fail::bad(format!("parameter {name:?} is missing")))
    }

    /// A whole number `name` from 0 to `max`, `default` when absent.
    pub fn number(&self, name: &str, default: u32, max: u32) -> Result<u32, Fail> {
        match self.get(name) {
            None => Ok(default),
            Some(v) => match v.parse::<u32>() {
                Ok(n) if n <= max => Ok(n),
                _ => Err(Fail::bad(format!(
                    "parameter {name:?} is {v:?}; expected a whole number from 0 to {max}"
                ))),
            },
        }
    }

    /// A whole number `name` from 0 to `max`, which must be given.
    pub fn required_number(&self, name: &str, max: u32) -> Result<u32, Fail> {
        self.required(name)?;
        self.number(name, 0, max)
    }

    /// A switch `name`: `1`/`true` or `0`/`false`, false when absent.
    pub fn switch(&self, name: &str) -> Result<bool, Fail> {
        match self.get(name) {
            None | Some("0") | Some("false") => Ok(false),
            Some("1") | Some("true") => Ok(true),
            Some(v) => Err(Fail::bad(format!(
                "parameter {name:?} is {v:?}; expected 1, true, 0 or false"
            ))),
        }
    }
}

fn expected(allowed: &[&str]) -> String {
    match allowed {
        [] => "no parameters".to_string(),
        _ => allowed.join(", "),
    }
}

/// One retrieval: which goal, which algorithm, in which mode, from which
/// kitchen (the loaded one when `kitchen` is absent).
pub struct Retrieval {
    pub goal: Goal,
    pub algorithm: Algorithm,
    pub paper: bool,
    pub kitchen: Option<Vec<ObjectSpec>>,
}

/// The parameters a retrieval's query string takes.
pub const RETRIEVAL_PARAMS: [&str; 4] = ["goal", "goal_json", "algorithm", "paper"];

impl Retrieval {
    /// From `?goal=LABEL` (or `goal_json=OBJECT`), `algorithm=NAME`
    /// (`Algorithm::default_for` when absent, as `foon search`), `paper=1`.
    pub fn from_query(q: &Query) -> Result<Retrieval, Fail> {
        let goal = match (q.get("goal"), q.get("goal_json")) {
            (Some(_), Some(_)) => {
                return Err(Fail::bad("give the goal as goal or as goal_json, not both"));
            }
            (Some(label), None) => Goal::Label(label.to_string()),
            (None, Some(text)) => Goal::Object(
                serde_json::from_str(text)
                    .map_err(|e| Fail::bad(format!("goal_json: {e}; {OBJECT}")))?,
            ),
            (None, None) => return Err(Fail::bad("parameter \"goal\" is missing")),
        };
        let paper = q.switch("paper")?;
        Ok(Retrieval {
            goal,
            algorithm: algorithm(q.get("algorithm"), paper)?,
            paper,
            kitchen: None,
        })
    }

    /// From a JSON body `{"goal": LABEL or OBJECT, "algorithm": NAME,
    /// "paper": BOOL, "kitchen": [OBJECT, …]}`.
    pub fn from_body(body: &[u8]) -> Result<Retrieval, Fail> {
        let b: Body = serde_json::from_slice(body).map_err(|e| {
            Fail::bad(format!(
                "request body: {e}; expected {{\"goal\": LABEL or {{\"label\", \"states\", …}}, \"algorithm\": NAME, \"paper\": true|false, \"kitchen\": [objects]}}"
            ))
        })?;
        Ok(Retrieval {
            goal: match b.goal {
                GoalField::Label(l) => Goal::Label(l),
                GoalField::Object(o) => Goal::Object(o),
            },
            algorithm: algorithm(b.algorithm.as_deref(), b.paper)?,
            paper: b.paper,
            kitchen: b.kitchen,
        })
    }
}

/// How an object is written, for messages.
pub const OBJECT: &str =
    "expected an object {\"label\", \"states\", \"ingredients\", \"container\"}";

/// The algorithm named, the shared default when none is.
fn algorithm(name: Option<&str>, paper: bool) -> Result<Algorithm, Fail> {
    name.map_or(Ok(Algorithm::default_for(paper)), |n| {
        n.parse()
            .map_err(|e: String| Fail::bad(format!("algorithm: {e}")))
    })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Body {
    goal: GoalField,
    #[serde(default)]
    algorithm: Option<String>,
    #[serde(default)]
    paper: bool,
    #[serde(default)]
    kitchen: Option<Vec<ObjectSpec>>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum GoalField {
    Label(String),
    Object(ObjectSpec),
}

/// A JSON body that holds only a kitchen: `{"kitchen": [OBJECT, …]}`, for
/// the experiment and the why-not of a changed kitchen.
pub fn kitchen_body(body: &[u8]) -> Result<Vec<ObjectSpec>, Fail> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct KitchenBody {
        kitchen: Vec<ObjectSpec>,
    }
    serde_json::from_slice::<KitchenBody>(body)
        .map(|b| b.kitchen)
        .map_err(|e| {
            Fail::bad(format!(
                "request body: {e}; expected {{\"kitchen\": [objects]}}"
            ))
        })
}
