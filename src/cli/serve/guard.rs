//! Who may talk to the server: a web page on another site must not read
//! the data or fire work at it, even through a name rebound to this
//! machine (DNS rebinding). Every request, the page's files included, is
//! checked:
//! * its `Host` must be a loopback name or address, the address the server
//!   listens on, or the name `--host` gave (any address when it listens on
//!   every interface: a rebound name is a name, never an address);
//! * an `Origin`, when sent, must be the server's own as that `Host` names
//!   it, and a browser's `Sec-Fetch-Site` must say the same origin (or that
//!   the user typed the address);
//! * a `POST` must say its body is `application/json` (a cross-site form or
//!   a `no-cors` fetch cannot).

use super::answer::Fail;
use axum::http::{HeaderMap, Method, StatusCode, Uri, header};
use std::net::IpAddr;

/// The hosts the server answers to.
#[derive(Clone, Debug)]
pub struct Hosts {
    /// The address listened on.
    pub bound: IpAddr,
    /// The name `--host` gave, when it gave a name (lower case).
    pub name: Option<String>,
}

fn forbidden(message: String) -> Fail {
    Fail {
        status: StatusCode::FORBIDDEN,
        message,
    }
}

/// The host part of a `Host` value (`name`, `name:port`, `[v6]:port`),
/// lower case, without a final dot.
fn host_part(value: &str) -> String {
    let host = if let Some(rest) = value.strip_prefix('[') {
        rest.split(']').next().unwrap_or("")
    } else {
        match value.rsplit_once(':') {
            Some((h, port)) if port.bytes().all(|b| b.is_ascii_digit()) => h,
            _ => value,
        }
    };
    host.trim_end_matches('.').to_ascii_lowercase()
}

impl Hosts {
    fn allows(&self, host: &str) -> bool {
        if host == "localhost" || host.ends_with(".localhost") {
            // Browsers resolve these to loopback themselves (RFC 6761).
            return true;
        }
        if self.name.as_deref() == Some(host) {
            return true;
        }
        match host.parse::<IpAddr>() {
            Ok(ip) => ip.is_loopback() || ip == self.bound || self.bound.is_unspecified(),
            Err(_) => false,
        }
    }

    /// Refuses a request from where the server does not answer (403), one
    /// that names where it goes twice (400), or a `POST` whose body is not
    /// said to be JSON (415).
    pub fn check(&self, method: &Method, uri: &Uri, headers: &HeaderMap) -> Result<(), Fail> {
        let quoted = |v: &str| format!("{:?}", foon::print::excerpt(v));
        // Two of a header the checks read: which one a proxy or a browser
        // would take is not known, so neither is.
        for name in [
            header::HOST,
            header::ORIGIN,
            header::CONTENT_TYPE,
            header::HeaderName::from_static("sec-fetch-site"),
        ] {
            if headers.get_all(&name).iter().nth(1).is_some() {
                return Err(Fail {
                    status: StatusCode::BAD_REQUEST,
                    message: format!("the request has more than one {name} header"),
                });
            }
        }
        let Some(host) = headers.get(header::HOST) else {
            return Err(forbidden("the request has no Host header".into()));
        };
        let host = host.to_str().unwrap_or("");
        if !self.allows(&host_part(host)) {
            return Err(forbidden(format!(
                "Host {} is not this server's: it answers to localhost, loopback addresses and the address it listens on (foon serve --host NAME to add a name)",
                quoted(host)
            )));
        }
        // An absolute target (`GET http://name/api/info`) names the host
        // again, and HTTP/1.1 says it wins over `Host`: it must be this
        // server's as well, and the same.
        if let Some(authority) = uri.authority() {
            let a = authority.as_str();
            if !self.allows(&host_part(a)) || !a.eq_ignore_ascii_case(host) {
                return Err(forbidden(format!(
                    "the target names {}, not this server's Host {}",
                    quoted(a),
                    quoted(host)
                )));
            }
        }
        if let Some(origin) = headers.get(header::ORIGIN) {
            let origin = origin.to_str().unwrap_or("");
            if origin != format!("http://{host}") {
                return Err(forbidden(format!(
                    "Origin {} is not this server's (http://{}): pages of other sites may not use it",
                    quoted(origin),
                    foon::print::excerpt(host)
                )));
            }
        }
        if let Some(site) = headers.get("sec-fetch-site") {
            let site = site.to_str().unwrap_or("");
            if site != "same-origin" && site != "none" {
                return Err(forbidden(format!(
                    "Sec-Fetch-Site is {}: pages of other sites may not use this server",
                    quoted(site)
                )));
            }
        }
        if method == Method::POST {
            let json = headers
                .get(header::CONTENT_TYPE)
                .and_then(|t| t.to_str().ok())
                .and_then(|t| t.split(';').next())
                .is_some_and(|t| t.trim().eq_ignore_ascii_case("application/json"));
            if !json {
                return Err(Fail {
                    status: StatusCode::UNSUPPORTED_MEDIA_TYPE,
                    message: "a POST's body must be JSON, sent with Content-Type: application/json"
                        .into(),
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_host_part_drops_the_port_and_the_brackets() {
        assert_eq!(host_part("127.0.0.1:8321"), "127.0.0.1");
        assert_eq!(host_part("[::1]:8321"), "::1");
        assert_eq!(host_part("LocalHost."), "localhost");
        assert_eq!(host_part("evil.example.com:80"), "evil.example.com");
    }

    #[test]
    fn names_are_refused_unless_given_addresses_only_when_listening_everywhere() {
        let local = Hosts {
            bound: "127.0.0.1".parse().unwrap(),
            name: None,
        };
        assert!(local.allows("127.0.0.1") && local.allows("::1") && local.allows("localhost"));
        assert!(!local.allows("evil.example.com") && !local.allows("192.168.1.5"));
        let every = Hosts {
            bound: "0.0.0.0".parse().unwrap(),
            name: Some("kitchen.lan".into()),
        };
        assert!(every.allows("192.168.1.5") && every.allows("kitchen.lan"));
        assert!(!every.allows("evil.example.com"));
    }
}
