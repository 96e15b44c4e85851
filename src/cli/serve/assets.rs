//! The page's files, compiled into the binary: the server serves these
//! and nothing else, so no path a client sends can reach the file system.

use axum::http::header;
use axum::response::{IntoResponse, Response};

/// An embedded file: its type and text.
pub struct Asset {
    pub content_type: &'static str,
    pub text: &'static str,
}

const INDEX: Asset = Asset {
    content_type: "text/html; charset=utf-8",
    text: include_str!("../../../web/index.html"),
};
const SCRIPT: Asset = Asset {
    content_type: "text/javascript; charset=utf-8",
    text: include_str!("../../../web/app.js"),
};
const STYLE: Asset = Asset {
    content_type: "text/css; charset=utf-8",
    text: include_str!("../../../web/style.css"),
};

/// The file at `path`, matched exactly.
pub fn get(path: &str) -> Option<&'static Asset> {
    match path {
        "/" | "/index.html" => Some(&INDEX),
        "/app.js" => Some(&SCRIPT),
        "/style.css" => Some(&STYLE),
        _ => None,
    }
}

impl IntoResponse for &'static Asset {
    fn into_response(self) -> Response {
        (
            [
                (header::CONTENT_TYPE, self.content_type),
                // The page works offline and loads nothing from elsewhere.
                (
                    header::CONTENT_SECURITY_POLICY,
                    "default-src 'self'; img-src 'self' data:; style-src 'self' 'unsafe-inline'",
                ),
                (header::X_CONTENT_TYPE_OPTIONS, "nosniff"),
            ],
            self.text,
        )
            .into_response()
    }
}
