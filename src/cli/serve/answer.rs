//! How the server answers: JSON, SVG or NDJSON bodies, and failures as a
//! status with a JSON `{"error": message}`; the library's errors mapped to
//! statuses in one place.

use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};

/// A request that failed: its status and a message for people.
#[derive(Debug)]
pub struct Fail {
    pub status: StatusCode,
    pub message: String,
}

impl Fail {
    /// A bad request (400).
    pub fn bad(message: impl Into<String>) -> Fail {
        Fail {
            status: StatusCode::BAD_REQUEST,
            message: message.into(),
        }
    }

    /// Nothing at this path (404).
    pub fn not_found(path: &str) -> Fail {
        Fail {
            status: StatusCode::NOT_FOUND,
            message: format!(
                "nothing at {:?}; the page is at / and the API under /api/ (docs/serve.md)",
                foon::print::excerpt(path)
            ),
        }
    }

    /// The server is busy or stopping (503).
    pub fn unavailable(message: impl Into<String>) -> Fail {
        Fail {
            status: StatusCode::SERVICE_UNAVAILABLE,
            message: message.into(),
        }
    }
}

impl From<foon::Error> for Fail {
    fn from(e: foon::Error) -> Fail {
        use foon::Error as E;
        let status = match &e {
            E::Goal(_) | E::Usage(_) | E::Parse(_) | E::TooBig { .. } => StatusCode::BAD_REQUEST,
            E::Limit(_) | E::Interrupted(_) => StatusCode::SERVICE_UNAVAILABLE,
            E::Io { .. } => StatusCode::INTERNAL_SERVER_ERROR,
        };
        Fail {
            status,
            message: e.to_string(),
        }
    }
}

/// The most characters a message has, whatever it quotes.
pub const MESSAGE_CHARS: usize = 2000;

/// `message` with every quoted part (between backquotes or double quotes:
/// serde's and the library's messages quote what was sent) cut to
/// [`foon::print::QUOTE_CHARS`], and the whole to [`MESSAGE_CHARS`], so that
/// no answer echoes a long input.
pub fn bounded(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(MESSAGE_CHARS + 8));
    let mut quoted = false;
    let mut rest = message;
    while !rest.is_empty() {
        let end = rest.find(['`', '"']).unwrap_or(rest.len());
        let run = &rest[..end];
        if quoted {
            out.push_str(&foon::print::excerpt(run));
        } else {
            out.push_str(run);
        }
        if let Some(mark) = rest[end..].chars().next() {
            out.push(mark);
            quoted = !quoted;
            rest = &rest[end + mark.len_utf8()..];
        } else {
            rest = "";
        }
    }
    foon::print::excerpt_to(&out, MESSAGE_CHARS).into_owned()
}

impl IntoResponse for Fail {
    fn into_response(self) -> Response {
        let body = serde_json::json!({ "error": bounded(&self.message) }).to_string() + "\n";
        (
            self.status,
            [(header::CONTENT_TYPE, "application/json; charset=utf-8")],
            body,
        )
            .into_response()
    }
}

/// A body and its type.
pub struct Body {
    pub content_type: &'static str,
    pub text: String,
}

impl Body {
    /// JSON, as the CLI prints it (pretty, a newline at the end).
    pub fn json(value: &impl serde::Serialize) -> Body {
        Body {
            content_type: "application/json; charset=utf-8",
            text: serde_json::to_string_pretty(value).expect("serializable") + "\n",
        }
    }

    /// An SVG picture.
    pub fn svg(text: String) -> Body {
        Body {
            content_type: "image/svg+xml; charset=utf-8",
            text,
        }
    }

    /// One JSON object per line.
    pub fn ndjson(text: String) -> Body {
        Body {
            content_type: "application/x-ndjson; charset=utf-8",
            text,
        }
    }
}

impl IntoResponse for Body {
    fn into_response(self) -> Response {
        (
            [
                (header::CONTENT_TYPE, self.content_type),
                (header::CACHE_CONTROL, "no-store"),
            ],
            self.text,
        )
            .into_response()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_message_quotes_at_most_80_characters_of_each_input() {
        let long = "x".repeat(50_000);
        let m = super::bounded(&format!(
            "unknown field `{long}`, expected \"{long}\" or `a`"
        ));
        assert!(m.len() < 300, "{}", m.len());
        assert!(m.ends_with("…\" or `a`"), "{m}");
        assert_eq!(super::bounded("plain `short` text"), "plain `short` text");
        assert!(super::bounded(&long).chars().count() <= super::MESSAGE_CHARS + 1);
    }
}
