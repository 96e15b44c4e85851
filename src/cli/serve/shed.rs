//! Room for a new client when every connection slot is taken: the oldest
//! connection that is not serving a request (waiting for a head, slowly
//! sent or never finished, or kept alive idle) is closed for it. Without
//! this, 128 clients that each sent half a head held every other client
//! off until their head timeout (issue 27); a request being answered, its
//! body included, is never cut.

use axum::body::Body;
use http_body_util::BodyExt;
use hyper::body::Incoming;
use std::future::Future;
use std::pin::Pin;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use tokio::sync::Notify;

/// One connection: the requests it is serving, and the signal that
/// closes it.
#[derive(Default)]
pub struct Conn {
    busy: AtomicUsize,
    /// Notified to close the connection.
    pub close: Notify,
}

/// The connections open, oldest first.
#[derive(Default)]
pub struct Conns {
    open: Mutex<Vec<Arc<Conn>>>,
}

impl Conns {
    /// A new connection, listed.
    pub fn open(&self) -> Arc<Conn> {
        let c = Arc::new(Conn::default());
        self.lock().push(c.clone());
        c
    }

    /// The connection has ended.
    pub fn ended(&self, c: &Arc<Conn>) {
        self.lock().retain(|x| !Arc::ptr_eq(x, c));
    }

    /// Closes the oldest connection that serves no request; false when
    /// every one is serving.
    pub fn shed_one(&self) -> bool {
        let mut open = self.lock();
        let Some(i) = open.iter().position(|c| c.busy.load(Ordering::SeqCst) == 0) else {
            return false;
        };
        let c = open.remove(i);
        c.close.notify_one();
        true
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Arc<Conn>>> {
        self.open.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// Counts a request as served from its head until its answer's body is
/// written or dropped.
struct Busy(Arc<Conn>);

impl Busy {
    fn new(c: &Arc<Conn>) -> Self {
        c.busy.fetch_add(1, Ordering::SeqCst);
        Busy(c.clone())
    }
}

impl Drop for Busy {
    fn drop(&mut self) {
        self.0.busy.fetch_sub(1, Ordering::SeqCst);
    }
}

/// A connection's service: `inner`, each request counted on `conn`.
#[derive(Clone)]
pub struct Counted<S> {
    /// The service.
    pub inner: S,
    /// Its connection.
    pub conn: Arc<Conn>,
}

type Answer = axum::response::Response;

impl<S> hyper::service::Service<axum::http::Request<Incoming>> for Counted<S>
where
    S: hyper::service::Service<
            axum::http::Request<Incoming>,
            Response = Answer,
            Error = std::convert::Infallible,
        >,
    S::Future: Send + 'static,
{
    type Response = Answer;
    type Error = std::convert::Infallible;
    type Future = Pin<Box<dyn Future<Output = Result<Answer, Self::Error>> + Send>>;

    fn call(&self, req: axum::http::Request<Incoming>) -> Self::Future {
        let busy = Busy::new(&self.conn);
        let answer = self.inner.call(req);
        Box::pin(async move {
            let answer = answer.await?;
            Ok(answer.map(|body| {
                // The count goes with the body, dropped once it is written.
                Body::new(body.map_frame(move |frame| {
                    let _held = &busy;
                    frame
                }))
            }))
        })
    }
}
