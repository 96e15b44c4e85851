//! `foon serve`: a local web page over the library. The server loads the
//! data once and answers every request from that one read-only dataset;
//! the page, its script and its style are compiled into the binary
//! ([`assets`]), so it works offline and reads no file after the load.

mod answer;
mod answer_size;
mod assets;
mod budget;
mod guard;
mod listen;
mod params;
mod routes;
mod shed;

use super::args::DataArgs;
use super::exit::Done;
use super::out::{Out, warn_line};
use clap::Args;
use foon::{Error, interrupt};
use std::net::{IpAddr, SocketAddr, ToSocketAddrs};
use std::path::PathBuf;
use std::time::Duration;

#[derive(Args)]
pub struct ServeArgs {
    #[command(flatten)]
    data: DataArgs,
    /// Per-motion costs for min-cost: motion<TAB>cost per line (unlisted motions cost 1).
    #[arg(long, value_name = "FILE")]
    costs: Option<PathBuf>,
    /// The port to listen on; 0 takes any free one (the URL printed names it).
    #[arg(long, default_value_t = 8321)]
    port: u16,
    /// The address to listen on, or a name of this machine. The default
    /// answers this machine only; another (0.0.0.0: every interface) lets
    /// other machines in. Requests must name the server by a loopback name
    /// or address, the address listened on, or this name.
    #[arg(long, default_value = "127.0.0.1", value_name = "ADDRESS-OR-NAME")]
    host: String,
    /// The longest one search may take, in seconds (for the tests: the
    /// server's bound is 60 s; docs/serve.md).
    #[arg(long, hide = true, default_value_t = routes::WORK_TIME.as_secs_f64(), value_parser = seconds)]
    work_time: f64,
}

fn seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if s > 0.0 && s <= 3600.0 => Ok(s),
        _ => Err(format!(
            "{:?}: expected seconds above 0, at most 3600",
            foon::print::excerpt(text)
        )),
    }
}

/// Where `--host` says to listen, and the name it gave if it gave one.
fn place(host: &str, port: u16) -> Result<(SocketAddr, Option<String>), Error> {
    if let Ok(ip) = host.parse::<IpAddr>() {
        return Ok((SocketAddr::new(ip, port), None));
    }
    let found = (host, port)
        .to_socket_addrs()
        .map_err(|e| Error::io(&format!("--host {}", foon::print::excerpt(host)), e))?
        .next()
        .ok_or_else(|| {
            Error::Usage(format!(
                "--host {}: the name has no address",
                foon::print::excerpt(host)
            ))
        })?;
    Ok((found, Some(host.trim_end_matches('.').to_ascii_lowercase())))
}

/// Serves until Ctrl-C.
pub fn run(a: ServeArgs, out: &mut Out) -> Result<Done, Error> {
    let (place, name) = place(&a.host, a.port)?;
    let mut data = a.data.load_with_costs(a.costs.as_ref())?;
    // The server judges the limit by what its requests hold (its budget),
    // not by the resident size the steps of a load check, which stays high
    // after a burst.
    let limit = data.memory_limit.take();
    // Ctrl-C sets the flag the server watches (and running searches stop
    // at it) instead of ending the process; a second one ends it at once.
    let _polling = interrupt::polling();
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| Error::Usage(format!("cannot start the server's threads: {e}")))?;
    let work_time = Duration::from_secs_f64(a.work_time);
    let served = runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind(place)
            .await
            .map_err(|e| Error::io(&format!("listening on {place}"), e))?;
        let addr = listener
            .local_addr()
            .map_err(|e| Error::io(&format!("listening on {place}"), e))?;
        let hosts = guard::Hosts {
            bound: addr.ip(),
            name,
        };
        let state = std::sync::Arc::new(routes::State::new(
            data,
            budget::Budget::new(limit),
            work_time,
            hosts,
        ));
        out.line(&format!(
            "foon serve: {} at http://{addr}/ (Ctrl-C stops it)",
            state.data.name
        ))?;
        out.flush()?;
        listen::serve(listener, routes::router(state)).await;
        Ok::<(), Error>(())
    });
    // Work that has not stopped by now is left to end with the process.
    runtime.shutdown_timeout(listen::LEFT_TIME);
    served?;
    warn_line("foon serve: stopped");
    Ok(Done::Yes)
}
