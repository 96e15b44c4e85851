//! The accept loop: HTTP/1 connections, each bounded in the time its
//! request head may take and in its whole life, at most
//! [`MAX_CONNECTIONS`] at once (past that, the oldest connection serving no
//! request is closed for the new one: `shed`); it ends when Ctrl-C is
//! pressed, giving the requests under way a moment to finish.

use super::shed::{Conns, Counted};
use axum::Router;
use hyper::server::conn::http1;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use std::sync::Arc;
use std::time::Duration;
use tokio::net::TcpListener;
use tokio::sync::Semaphore;

/// Connections served at once; past it an idle one is closed, and when
/// every one is serving, more wait in the listen queue.
pub const MAX_CONNECTIONS: usize = 128;
/// The time a client has to send a request's head (slow clients would
/// otherwise hold a connection forever).
pub const HEAD_TIME: Duration = Duration::from_secs(10);
/// The longest a connection lives, however busy.
pub const CONNECTION_TIME: Duration = Duration::from_secs(600);
/// How long the requests under way get after Ctrl-C.
const DRAIN_TIME: Duration = Duration::from_millis(2500);
/// How long the work still running after that gets before the process
/// ends: the two stay within the 3 s docs/serve.md promises.
pub const LEFT_TIME: Duration = Duration::from_millis(300);
/// How often the loop looks at the Ctrl-C flag.
const STOP_POLL: Duration = Duration::from_millis(100);
/// The read buffer, which bounds a request's head.
pub const HEAD_BYTES: usize = 64 << 10;

/// Serves `app` on `listener` until Ctrl-C.
pub async fn serve(listener: TcpListener, app: Router) {
    let graceful = GracefulShutdown::new();
    let slots = Arc::new(Semaphore::new(MAX_CONNECTIONS));
    let conns = Arc::new(Conns::default());
    let mut tick = tokio::time::interval(STOP_POLL);
    loop {
        let stream = tokio::select! {
            _ = tick.tick() => {
                if foon::interrupt::requested() {
                    break;
                }
                continue;
            }
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => stream,
                // Out of file descriptors and the like: wait, retry.
                Err(_) => {
                    tokio::time::sleep(STOP_POLL).await;
                    continue;
                }
            },
        };
        // A slot: a free one, else one an idle connection gives up, else
        // the first a serving one frees.
        let slot = match slots.clone().try_acquire_owned() {
            Ok(slot) => slot,
            Err(_) => {
                conns.shed_one();
                let mut waiting = std::pin::pin!(slots.clone().acquire_owned());
                let slot = loop {
                    tokio::select! {
                        slot = &mut waiting => break slot.ok(),
                        _ = tick.tick() => {
                            if foon::interrupt::requested() {
                                break None;
                            }
                        }
                    }
                };
                let Some(slot) = slot else { break };
                slot
            }
        };
        let conn_state = conns.open();
        let service = Counted {
            inner: TowerToHyperService::new(app.clone()),
            conn: conn_state.clone(),
        };
        let conn = http1::Builder::new()
            .timer(TokioTimer::new())
            .header_read_timeout(HEAD_TIME)
            .max_buf_size(HEAD_BYTES)
            // hyper's own count would answer 431 with no body; the
            // routes count headers against their bound instead.
            .max_headers(HEAD_BYTES / 4)
            .serve_connection(TokioIo::new(stream), service);
        let conn = graceful.watch(conn);
        let conns = conns.clone();
        tokio::spawn(async move {
            tokio::select! {
                _ = tokio::time::timeout(CONNECTION_TIME, conn) => {}
                // Shed for a new client: dropping it closes it.
                _ = conn_state.close.notified() => {}
            }
            conns.ended(&conn_state);
            drop(slot);
        });
    }
    drop(listener);
    let _ = tokio::time::timeout(DRAIN_TIME, graceful.shutdown()).await;
}
