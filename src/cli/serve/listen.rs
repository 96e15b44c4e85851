//! The accept loop: HTTP/1 connections, each bounded in the time its
//! request head may take and in its whole life, at most
//! [`MAX_CONNECTIONS`] at once; it ends when Ctrl-C is pressed, giving the
//! requests under way a moment to finish.

use axum::Router;
use hyper::server::conn::http1;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use std::sync::Arc;
use std::time::Duration;
use tokio::net::TcpListener;
use tokio::sync::Semaphore;

/// Connections served at once; more wait in the listen queue.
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
    let mut tick = tokio::time::interval(STOP_POLL);
    loop {
        tokio::select! {
            _ = tick.tick() => {
                if foon::interrupt::requested() {
                    break;
                }
            }
            slot = slots.clone().acquire_owned() => {
                let Ok(slot) = slot else { break };
                let stream = tokio::select! {
                    accepted = listener.accept() => match accepted {
                        Ok((stream, _)) => stream,
                        // Out of file descriptors and the like: wait, retry.
                        Err(_) => {
                            tokio::time::sleep(STOP_POLL).await;
                            continue;
                        }
                    },
                    _ = tick.tick() => {
                        if foon::interrupt::requested() {
                            break;
                        }
                        continue;
                    }
                };
                let conn = http1::Builder::new()
                    .timer(TokioTimer::new())
                    .header_read_timeout(HEAD_TIME)
                    .max_buf_size(HEAD_BYTES)
                    // hyper's own count would answer 431 with no body; the
                    // routes count headers against their bound instead.
                    .max_headers(HEAD_BYTES / 4)
                    .serve_connection(TokioIo::new(stream), TowerToHyperService::new(app.clone()));
                let conn = graceful.watch(conn);
                tokio::spawn(async move {
                    let _ = tokio::time::timeout(CONNECTION_TIME, conn).await;
                    drop(slot);
                });
            }
        }
    }
    drop(listener);
    let _ = tokio::time::timeout(DRAIN_TIME, graceful.shutdown()).await;
}
