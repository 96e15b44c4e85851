//! `foon serve`: a local web page over the library. The server loads the
//! data once and answers every request from that one read-only dataset;
//! the page, its script and its style are compiled into the binary
//! ([`assets`]), so it works offline and reads no file after the load.

mod answer;
mod assets;
mod listen;
mod params;
mod routes;

use super::args::DataArgs;
use super::exit::Done;
use super::out::{Out, warn_line};
use clap::Args;
use foon::{Error, interrupt};
use std::net::IpAddr;
use std::path::PathBuf;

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
    /// The address to listen on. The default answers this machine only;
    /// another (0.0.0.0: every interface) lets other machines in.
    #[arg(long, default_value = "127.0.0.1")]
    host: IpAddr,
}

/// Serves until Ctrl-C.
pub fn run(a: ServeArgs, out: &mut Out) -> Result<Done, Error> {
    let data = a.data.load_with_costs(a.costs.as_ref())?;
    // Ctrl-C sets the flag the server watches (and running searches stop
    // at it) instead of ending the process; a second one ends it at once.
    let _polling = interrupt::polling();
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| Error::Usage(format!("cannot start the server's threads: {e}")))?;
    let state = std::sync::Arc::new(routes::State::new(data));
    runtime.block_on(async {
        let place = std::net::SocketAddr::new(a.host, a.port);
        let listener = tokio::net::TcpListener::bind(place)
            .await
            .map_err(|e| Error::io(&format!("listening on {place}"), e))?;
        let addr = listener
            .local_addr()
            .map_err(|e| Error::io(&format!("listening on {place}"), e))?;
        out.line(&format!(
            "foon serve: {} at http://{addr}/ (Ctrl-C stops it)",
            state.data.name
        ))?;
        out.flush()?;
        listen::serve(listener, routes::router(state)).await;
        Ok::<(), Error>(())
    })?;
    warn_line("foon serve: stopped");
    Ok(Done::Yes)
}
