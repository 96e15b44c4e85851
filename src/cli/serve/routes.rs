//! The paths the server answers: the page's files ([`super::assets`]) and
//! the JSON API under `/api/` (docs/serve.md). Every answer comes from one
//! shared, read-only [`Dataset`]; a changed kitchen is a copy made for the
//! request. Requests are admitted by a memory budget ([`super::budget`]);
//! the searches run on blocking threads, at most one per core at
//! once, each bounded in time.

use super::answer::{Body, Fail};
use super::answer_size::{self, tree_bytes};
use super::assets;
use super::budget::{self, Budget, Ticket};
use super::guard::Hosts;
use super::params::{Query, RETRIEVAL_PARAMS, Retrieval, kitchen_body};
use axum::Router;
use axum::body::Bytes;
use axum::extract::State as Shared;
use axum::http::{StatusCode, Uri};
use axum::response::{IntoResponse, Response};
use axum::routing::{MethodRouter, get};
use foon::{Algorithm, Dataset, Mode, ObjId, ObjectSpec, Selection, UnitId};
use foon::{Outcome, Row};
use foon::{print::json, print::picture};
use serde::Serialize;
use std::sync::{Arc, OnceLock};
use std::time::{Duration, Instant};
use tokio::sync::Semaphore;

/// The largest request body: a kitchen of some thousand objects fits.
pub const BODY_BYTES: usize = 4 << 20;

/// The time a request's body may take to arrive once its head has: a
/// kitchen of [`BODY_BYTES`] comes in well under a second on any link a
/// page is served over (docs/serve.md).
pub const BODY_TIME: Duration = Duration::from_secs(5);
/// The longest a request may wait for a free core.
pub const QUEUE_TIME: Duration = Duration::from_secs(20);
/// The longest one piece of work (a search, an experiment) may take, by
/// default.
pub const WORK_TIME: Duration = Duration::from_secs(60);
/// The most units a picture of the graph may have, as `foon draw`'s default.
pub const MAX_DRAW_UNITS: u32 = 150;
/// The most suggestions one look-up returns.
pub const MAX_SUGGESTIONS: u32 = 200;

/// What every request shares.
pub struct State {
    /// The data, loaded once.
    pub data: Dataset,
    /// One permit per core: the searches under way.
    workers: Arc<Semaphore>,
    /// The experiment of the loaded kitchen, sound and paper, once run.
    experiments: [OnceLock<String>; 2],
    /// The memory the requests may hold, shared out by estimate.
    pub budget: Budget,
    /// The longest one piece of work may take ([`WORK_TIME`] unless the
    /// hidden `--work-time` of the tests says otherwise).
    pub work_time: Duration,
    /// The hosts the server answers to.
    pub hosts: Hosts,
}

/// The share of the budget a piece of work holds, which it may add to.
pub struct Room<'a> {
    budget: &'a Budget,
    ticket: &'a Ticket,
}

impl Room<'_> {
    /// Adds `bytes` for `what`, refused when it is not free now.
    pub fn take(&self, bytes: u64, what: &str) -> Result<(), Fail> {
        self.budget.take_now(self.ticket, bytes, what)
    }
}

impl State {
    pub fn new(data: Dataset, budget: Budget, work_time: Duration, hosts: Hosts) -> State {
        let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
        State {
            data,
            workers: Arc::new(Semaphore::new(cores)),
            experiments: [OnceLock::new(), OnceLock::new()],
            budget,
            work_time,
            hosts,
        }
    }

    /// The memory a search holds, and a copy of the problem when the
    /// request brings its own kitchen (the copy holds about what the loaded
    /// data does).
    fn search_bytes(&self, own_kitchen: bool) -> u64 {
        self.data.problem.search_bytes() + if own_kitchen { self.budget.baseline } else { 0 }
    }

    /// The rows of an experiment as NDJSON: a row's line without its tree
    /// is under a KiB, a why-not's derivation aside.
    fn experiment_bytes(&self) -> u64 {
        (self.data.goals.len() * Algorithm::DEFAULT.len()) as u64 * (4 << 10)
    }

    /// The work was cut short: past its deadline, or Ctrl-C.
    fn cut_short(&self, deadline: Instant) -> Fail {
        if Instant::now() >= deadline {
            Fail::unavailable(format!(
                "the work took longer than {} s and was stopped; its answer is not given (try a faster algorithm)",
                self.work_time.as_secs_f64()
            ))
        } else {
            stopped()
        }
    }

    /// The memory a request to `path` holds, estimated before its body is
    /// read: the body and what is parsed of it, a search, a copy of the
    /// problem when a body may bring a kitchen, an experiment's rows. Taken
    /// whole on admission (a request that took a part and waited for the
    /// rest could wait on others that wait on it); only the answer, sized
    /// once the search is done, is added after, and then only if free.
    fn need(&self, path: &str, body: u64) -> u64 {
        let mut need = budget::REQUEST_BYTES + budget::body_bytes(body);
        if path.starts_with("/api/") {
            need += self.search_bytes(body > 0);
        }
        if path == "/api/experiment" {
            need += self.experiment_bytes();
        }
        need
    }

    /// Runs `f` on a blocking thread once a core is free, within
    /// [`QUEUE_TIME`] and the work time. Work that was stopped (its
    /// deadline, Ctrl-C) is a 503 whatever it answered.
    async fn work<T: Send + 'static>(
        self: &Arc<State>,
        ticket: Ticket,
        f: impl FnOnce(&State, &Room) -> Result<T, Fail> + Send + 'static,
    ) -> Result<T, Fail> {
        let permit = tokio::time::timeout(QUEUE_TIME, self.workers.clone().acquire_owned())
            .await
            .map_err(|_| Fail::unavailable("the server is busy; try again"))?
            .map_err(|_| stopped())?;
        let me = self.clone();
        // The permit and the ticket go with the work, which stops at its
        // deadline (the long searches poll it as they poll Ctrl-C) and so
        // gives its core and its memory back soon after the answer below
        // has timed out.
        let deadline = Instant::now() + self.work_time;
        let task = tokio::task::spawn_blocking(move || {
            let _permit = permit;
            foon::interrupt::with_deadline(deadline, || {
                let room = Room {
                    budget: &me.budget,
                    ticket: &ticket,
                };
                let answer = f(&me, &room);
                if foon::interrupt::requested() {
                    return Err(me.cut_short(deadline));
                }
                answer
            })
        });
        match tokio::time::timeout(self.work_time, task).await {
            Ok(Ok(answer)) => answer,
            Ok(Err(_)) => Err(Fail {
                status: StatusCode::INTERNAL_SERVER_ERROR,
                message: "the search failed unexpectedly (a bug: please report it)".into(),
            }),
            Err(_) => Err(self.cut_short(deadline)),
        }
    }
}

/// The server's routes.
pub fn router(state: Arc<State>) -> Router {
    let whole = QUEUE_TIME + state.work_time + Duration::from_secs(5);
    Router::new()
        .route("/", get(page))
        .route("/app.js", get(page))
        .route("/style.css", get(page))
        .route("/index.html", get(page))
        .route("/api/info", get(info))
        .route("/api/goals", get(goals))
        .route("/api/kitchen", get(kitchen))
        .route("/api/objects", get(objects))
        .route("/api/object", get(object))
        .route("/api/unit", get(unit))
        .route("/api/search", retrieval_route(search_json))
        .route("/api/tree.svg", retrieval_route(tree_svg))
        .route("/api/why-not", get(why_not_get).post(why_not_post))
        .route("/api/around", get(around))
        .route("/api/around.svg", get(around_svg))
        .route("/api/experiment", get(experiment_get).post(experiment_post))
        .route("/api/schedule", get(schedule))
        .route("/api/schedule.svg", get(schedule_svg))
        .fallback(|uri: Uri| async move { Fail::not_found(uri.path()) })
        .layer(axum::extract::DefaultBodyLimit::max(BODY_BYTES))
        .layer(tower_http::limit::RequestBodyLimitLayer::new(BODY_BYTES))
        .layer(axum::middleware::from_fn_with_state(state.clone(), admit))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            from_here,
        ))
        .layer(axum::middleware::from_fn(head_within_bound))
        .layer(tower_http::timeout::TimeoutLayer::with_status_code(
            StatusCode::SERVICE_UNAVAILABLE,
            whole,
        ))
        .layer(axum::middleware::from_fn(move |r, n| {
            errors_as_json(r, n, whole)
        }))
        .with_state(state)
}

/// The most headers a request may have.
pub const MAX_HEADERS: usize = 100;

/// Refuses a request whose head (its target and headers) is over
/// [`super::listen::HEAD_BYTES`], or that has more than [`MAX_HEADERS`]
/// headers, with 431. hyper's buffer bound, set to the same size, stops a
/// head that comes in many reads, but one that arrives in a single read may
/// pass it (a header of 100 KB did); hyper's own count is set past what the
/// buffer holds, so that this check, with its JSON error, is the one met.
async fn head_within_bound(
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let headers: usize = request
        .headers()
        .iter()
        .map(|(name, value)| name.as_str().len() + value.len() + 4)
        .sum();
    let too_large = |message: String| {
        Fail {
            status: StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
            message,
        }
        .into_response()
    };
    if request.uri().to_string().len() + headers > super::listen::HEAD_BYTES {
        return too_large(format!(
            "the request's head is over {} KiB",
            super::listen::HEAD_BYTES >> 10
        ));
    }
    if request.headers().len() > MAX_HEADERS {
        return too_large(format!(
            "the request has {} headers, more than {MAX_HEADERS}",
            request.headers().len()
        ));
    }
    next.run(request).await
}

/// Refuses a request from another site or through another name
/// ([`Hosts::check`]).
async fn from_here(
    Shared(s): Shared<Arc<State>>,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    match s
        .hosts
        .check(request.method(), request.uri(), request.headers())
    {
        Ok(()) => next.run(request).await,
        Err(f) => f.into_response(),
    }
}

/// Admits a request once the memory it will take ([`State::need`], from its
/// body's length before the body is read) is free in the budget; the share
/// goes with the request as a [`Ticket`], which its answer adds to.
async fn admit(
    Shared(s): Shared<Arc<State>>,
    mut request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    use axum::body::HttpBody;
    let body = request.body().size_hint();
    let body = body.exact().unwrap_or(match body.upper() {
        Some(n) => n,
        None => BODY_BYTES as u64,
    });
    // The body is read before its share is taken: a client that sends it
    // slowly would otherwise hold a search's share while it trickles in.
    // A body declared over the bound is left to the limit layers (413).
    let body = if body > 0 && body <= BODY_BYTES as u64 {
        let (parts, b) = request.into_parts();
        let read = tokio::time::timeout(BODY_TIME, axum::body::to_bytes(b, BODY_BYTES));
        let bytes = match read.await {
            Ok(Ok(bytes)) => bytes,
            // Past the bound (a body of no declared length), or the
            // client went.
            Ok(Err(_)) => {
                return Fail {
                    status: StatusCode::PAYLOAD_TOO_LARGE,
                    message: format!("the request's body is over {} MiB", BODY_BYTES >> 20),
                }
                .into_response();
            }
            Err(_) => {
                return Fail {
                    status: StatusCode::REQUEST_TIMEOUT,
                    message: format!(
                        "the request's body did not arrive within {} s",
                        BODY_TIME.as_secs()
                    ),
                }
                .into_response();
            }
        };
        let n = bytes.len() as u64;
        request = axum::extract::Request::from_parts(parts, axum::body::Body::from(bytes));
        n
    } else {
        body
    };
    let ticket = Ticket::default();
    let need = s.need(request.uri().path(), body.min(BODY_BYTES as u64));
    if let Err(f) = s
        .budget
        .take(&ticket, need, "the request", QUEUE_TIME)
        .await
    {
        return f.into_response();
    }
    request.extensions_mut().insert(ticket);
    next.run(request).await
}

/// Gives the answers of the bounds above, which tower-http writes as plain
/// text (413: `length limit exceeded`) or with no body at all (503 past the
/// time limit), the JSON error every other answer has.
async fn errors_as_json(
    request: axum::extract::Request,
    next: axum::middleware::Next,
    whole: Duration,
) -> Response {
    let r = next.run(request).await;
    let json = r
        .headers()
        .get(axum::http::header::CONTENT_TYPE)
        .is_some_and(|t| t.as_bytes().starts_with(b"application/json"));
    let message = match r.status() {
        StatusCode::PAYLOAD_TOO_LARGE if !json => {
            format!("the request's body is over {} MiB", BODY_BYTES >> 20)
        }
        StatusCode::SERVICE_UNAVAILABLE if !json => {
            format!("the request took longer than {} s", whole.as_secs_f64())
        }
        _ => return r,
    };
    Fail {
        status: r.status(),
        message,
    }
    .into_response()
}

type Answer = Result<Body, Fail>;

/// What a handler that works on a blocking thread takes: the shared state,
/// the request's share of the budget ([`admit`] gave it) and its URI.
struct Call {
    s: Arc<State>,
    t: Ticket,
    uri: Uri,
}

impl axum::extract::FromRequestParts<Arc<State>> for Call {
    type Rejection = Fail;

    async fn from_request_parts(
        parts: &mut axum::http::request::Parts,
        s: &Arc<State>,
    ) -> Result<Call, Fail> {
        let t = parts.extensions.get::<Ticket>().cloned().ok_or(Fail {
            status: StatusCode::INTERNAL_SERVER_ERROR,
            message: "the request was not admitted (a bug: please report it)".into(),
        })?;
        Ok(Call {
            s: s.clone(),
            t,
            uri: parts.uri.clone(),
        })
    }
}

async fn page(uri: Uri) -> Response {
    match assets::get(uri.path()) {
        Some(a) => a.into_response(),
        None => Fail::not_found(uri.path()).into_response(),
    }
}

#[derive(Serialize)]
struct AlgorithmInfo {
    name: &'static str,
    paper: bool,
    available: bool,
}

async fn info(Shared(s): Shared<Arc<State>>, uri: Uri) -> Answer {
    Query::parse(&uri, &[])?;
    let d = &s.data;
    let f = &d.problem.foon;
    Ok(Body::json(&serde_json::json!({
        "name": d.name,
        "units": f.units().len(),
        "objects": f.objects().len(),
        "goals": d.goals.len(),
        "kitchen": d.kitchen_objects().len(),
        "algorithms": Algorithm::all().iter().map(|&a| AlgorithmInfo {
            name: a.name(),
            paper: a.is_paper(),
            available: a != Algorithm::MinCost || d.costs.is_some(),
        }).collect::<Vec<_>>(),
        "experiment_algorithms": Algorithm::DEFAULT.iter().map(|a| a.name()).collect::<Vec<_>>(),
    })))
}

async fn goals(Shared(s): Shared<Arc<State>>, uri: Uri) -> Answer {
    Query::parse(&uri, &[])?;
    Ok(Body::json(&s.data.goals))
}

/// An object for the page: its id, label, one-line description and the
/// object in the shape of `kitchen.json`.
#[derive(Serialize)]
struct ObjectJson {
    id: u32,
    label: String,
    describe: String,
    object: ObjectSpec,
    in_kitchen: bool,
}

fn object_json(d: &Dataset, o: ObjId) -> ObjectJson {
    let f = &d.problem.foon;
    let object = f.object(o).to_spec(&f.names);
    ObjectJson {
        id: o.0,
        label: object.label.clone(),
        describe: f.describe(o),
        object,
        in_kitchen: d.problem.in_kitchen(o),
    }
}

async fn kitchen(Shared(s): Shared<Arc<State>>, uri: Uri) -> Answer {
    Query::parse(&uri, &[])?;
    let d = &s.data;
    let all: Vec<ObjectJson> = d
        .kitchen_objects()
        .into_iter()
        .map(|o| object_json(d, o))
        .collect();
    Ok(Body::json(&all))
}

async fn objects(Call { s, t, uri }: Call) -> Answer {
    let q = Query::parse(&uri, &["q", "limit"])?;
    let text = q.required("q")?.to_string();
    let limit = q.number("limit", 20, MAX_SUGGESTIONS)? as usize;
    s.work(t, move |s, _| {
        let d = &s.data;
        let found: Vec<ObjectJson> = d
            .objects_matching(&text, limit)
            .into_iter()
            .map(|o| object_json(d, o))
            .collect();
        let mut labels: Vec<&str> = Vec::new();
        for o in &found {
            if !labels.contains(&o.label.as_str()) {
                labels.push(&o.label);
            }
        }
        Ok(Body::json(
            &serde_json::json!({ "labels": labels, "objects": found }),
        ))
    })
    .await
}

/// A unit in a list: its id, motion and where it was written.
#[derive(Serialize)]
struct UnitRef {
    unit: u32,
    motion: String,
    at: String,
}

fn unit_ref(d: &Dataset, u: UnitId) -> UnitRef {
    let f = &d.problem.foon;
    UnitRef {
        unit: u.0,
        motion: f.motion_name(u).to_string(),
        at: f.locate(u),
    }
}

async fn object(Shared(s): Shared<Arc<State>>, uri: Uri) -> Answer {
    let q = Query::parse(&uri, &["id"])?;
    let d = &s.data;
    let f = &d.problem.foon;
    let id = q.required_number("id", u32::MAX)?;
    if id as usize >= f.objects().len() {
        return Err(Fail::bad(format!(
            "parameter \"id\": no object {id}; the FOON has objects 0 to {}",
            f.objects().len().saturating_sub(1)
        )));
    }
    let o = ObjId(id);
    let refs = |units: &[UnitId]| units.iter().map(|&u| unit_ref(d, u)).collect::<Vec<_>>();
    let used_by: Vec<UnitId> = d.problem.consumers(o).to_vec();
    Ok(Body::json(&serde_json::json!({
        "object": object_json(d, o),
        "made_by": refs(f.producers(o)),
        "used_by": refs(&used_by),
    })))
}

async fn unit(Shared(s): Shared<Arc<State>>, uri: Uri) -> Answer {
    let q = Query::parse(&uri, &["id"])?;
    let id = q.required_number("id", u32::MAX)?;
    let source = s.data.unit_source(id)?;
    let d = &s.data;
    let u = UnitId(source.unit);
    Ok(Body::json(&serde_json::json!({
        "unit": source.unit,
        "motion": source.motion,
        "at": source.at,
        "text": source.text,
        "inputs": d.problem.foon.inputs(u).iter().map(|&o| object_json(d, o)).collect::<Vec<_>>(),
        "outputs": d.problem.foon.outputs(u).iter().map(|&o| object_json(d, o)).collect::<Vec<_>>(),
    })))
}

/// Runs one retrieval on the loaded data or on a copy with the request's
/// kitchen, and shapes its answer with `shape`.
async fn retrieve(s: Arc<State>, t: Ticket, r: Retrieval, shape: Shape) -> Answer {
    s.work(t, move |s, room| {
        let mode = if r.paper { Mode::Paper } else { Mode::Sound };
        let changed = r.kitchen.as_ref().map(|k| s.data.with_kitchen(k));
        let d = changed.as_ref().unwrap_or(&s.data);
        let row = d.search(&r.goal, r.algorithm, mode)?;
        if foon::interrupt::requested() {
            // Cut short: the work's end says why; nothing is built of it.
            return Err(stopped());
        }
        if let Outcome::NotInFoon(e) = &row.outcome {
            return Err(foon::Error::Goal(e.clone()).into());
        }
        shape(d, &row, mode, room)
    })
    .await
}

/// Takes the memory the answer of `row` will hold, before it is made.
fn room_for(d: &Dataset, row: &Row, shape: answer_size::Shape, room: &Room) -> Result<(), Fail> {
    if let Outcome::Tree { found, .. } = &row.outcome {
        room.take(tree_bytes(&d.problem, &found.tree, shape), "the answer")?;
    }
    Ok(())
}

/// Exactly `foon search --format json`.
fn search_json(d: &Dataset, row: &Row, mode: Mode, room: &Room) -> Answer {
    room_for(d, row, answer_size::Shape::Json, room)?;
    Ok(Body::json(&json::row(&d.problem, row, mode, false, true)))
}

/// Exactly `foon search --format svg`.
fn tree_svg(d: &Dataset, row: &Row, _: Mode, room: &Room) -> Answer {
    room_for(d, row, answer_size::Shape::Svg, room)?;
    let p = &d.problem;
    let pic = match &row.outcome {
        Outcome::Tree {
            goal,
            found,
            verdict,
            ..
        } => picture::of_tree(p, *goal, row.algorithm, &found.tree, verdict),
        Outcome::CannotMake { why, .. } => picture::cannot_make(p, why),
        Outcome::NotInFoon(e) => return Err(foon::Error::Goal(e.clone()).into()),
    };
    Ok(Body::svg(picture::svg::picture(&pic)))
}

/// Whether the goal can be made and, if not, why: the report `foon search`
/// prints (without its `# ` marks) and the `cannot_make` key of its JSON.
fn why_not_json(d: &Dataset, row: &Row, mode: Mode, _: &Room) -> Answer {
    let p = &d.problem;
    let report = match &row.outcome {
        Outcome::CannotMake { why, .. } => Some(foon::print::why_not::report(p, why)),
        _ => None,
    };
    let j = json::row(p, row, mode, false, false);
    Ok(Body::json(&serde_json::json!({
        "goal": j.goal,
        "goal_object": j.goal_object,
        "algorithm": j.algorithm,
        "can_make": report.is_none(),
        "report": report,
        "cannot_make": j.cannot_make,
    })))
}

fn no_query(uri: &Uri) -> Result<(), Fail> {
    Query::parse(uri, &[]).map(|_| ())
}

/// What a retrieval's answer is made into.
type Shape = fn(&Dataset, &Row, Mode, &Room) -> Answer;

/// A retrieval's path: `GET` with a query string, `POST` with a JSON body.
fn retrieval_route(shape: Shape) -> MethodRouter<Arc<State>> {
    get(move |Call { s, t, uri }: Call| async move {
        let r = Retrieval::from_query(&Query::parse(&uri, &RETRIEVAL_PARAMS)?)?;
        retrieve(s, t, r, shape).await
    })
    .post(move |Call { s, t, uri }: Call, body: Bytes| async move {
        no_query(&uri)?;
        retrieve(s, t, Retrieval::from_body(&body)?, shape).await
    })
}

/// The why-not asks a sound search: `optimal` unless another is named.
fn why_not_retrieval(mut r: Retrieval, named: bool) -> Retrieval {
    if !named {
        r.algorithm = Algorithm::Optimal;
    }
    r.paper = false;
    r
}

async fn why_not_get(Call { s, t, uri }: Call) -> Answer {
    let q = Query::parse(&uri, &["goal", "goal_json", "algorithm"])?;
    let r = why_not_retrieval(Retrieval::from_query(&q)?, q.get("algorithm").is_some());
    retrieve(s, t, r, why_not_json).await
}

async fn why_not_post(Call { s, t, uri }: Call, body: Bytes) -> Answer {
    no_query(&uri)?;
    let named = serde_json::from_slice::<serde_json::Value>(&body)
        .is_ok_and(|v| v.get("algorithm").is_some());
    let r = why_not_retrieval(Retrieval::from_body(&body)?, named);
    retrieve(s, t, r, why_not_json).await
}

fn around_selection(q: &Query) -> Result<Selection, Fail> {
    Ok(Selection::Around {
        label: q.required("label")?.to_string(),
        radius: q.number("radius", 1, 20)?,
    })
}

async fn around(Call { s, t, uri }: Call) -> Answer {
    let q = Query::parse(&uri, &["label", "radius"])?;
    let selection = around_selection(&q)?;
    s.work(t, move |s, _| {
        let d = &s.data;
        let units = d.select(&selection)?;
        let refs: Vec<UnitRef> = units.iter().map(|&u| unit_ref(d, u)).collect();
        Ok(Body::json(&serde_json::json!({ "units": refs })))
    })
    .await
}

/// Exactly `foon draw --around LABEL --radius N --max-units M`.
async fn around_svg(Call { s, t, uri }: Call) -> Answer {
    let q = Query::parse(&uri, &["label", "radius", "max_units"])?;
    let selection = around_selection(&q)?;
    let max = q.number("max_units", MAX_DRAW_UNITS, MAX_DRAW_UNITS)? as usize;
    s.work(t, move |s, _| {
        let pic = s.data.draw(&selection, max)?;
        Ok(Body::svg(picture::svg::picture(&pic)))
    })
    .await
}

/// Exactly `foon experiment --format json [--paper]`: every goal with the
/// five algorithms, one JSON object per line.
fn experiment_lines(d: &Dataset, paper: bool) -> Result<Option<String>, Fail> {
    let mode = if paper { Mode::Paper } else { Mode::Sound };
    let run = d.experiment(
        &Algorithm::DEFAULT,
        mode,
        |_, _| {},
        &foon::interrupt::requested,
    )?;
    if !run.complete {
        return Ok(None);
    }
    let mut text = String::new();
    for r in &run.rows {
        text += &serde_json::to_string(&json::row(&d.problem, r, mode, paper, false))
            .expect("serializable");
        text.push('\n');
    }
    Ok(Some(text))
}

fn stopped() -> Fail {
    Fail::unavailable("the server is stopping")
}

async fn experiment_get(Call { s, t, uri }: Call) -> Answer {
    let paper = Query::parse(&uri, &["paper"])?.switch("paper")?;
    s.work(t, move |s, _| {
        let cache = &s.experiments[paper as usize];
        if let Some(text) = cache.get() {
            return Ok(Body::ndjson(text.clone()));
        }
        let text = experiment_lines(&s.data, paper)?.ok_or_else(stopped)?;
        Ok(Body::ndjson(cache.get_or_init(|| text).clone()))
    })
    .await
}

async fn experiment_post(Call { s, t, uri }: Call, body: Bytes) -> Answer {
    let paper = Query::parse(&uri, &["paper"])?.switch("paper")?;
    let kitchen = kitchen_body(&body)?;
    s.work(t, move |s, _| {
        let d = s.data.with_kitchen(&kitchen);
        let text = experiment_lines(&d, paper)?.ok_or_else(stopped)?;
        Ok(Body::ndjson(text))
    })
    .await
}

/// The most search nodes a schedule of the page may spend (the CLI's
/// default): the work time bounds it too.
pub const MAX_SCHEDULE_NODES: u32 = foon::DEFAULT_NODES as u32;

/// A schedule's query: the goal as a retrieval's (its `algorithm`, when
/// given, picks the one tree to schedule), `agents`, `human_steps`,
/// `max_nodes`. Duration and motion lists are the CLI's and Python's.
fn schedule_ask(q: &Query) -> Result<(foon::Goal, foon::ScheduleAsk), Fail> {
    let r = Retrieval::from_query(q)?;
    let human = q
        .get("human_steps")
        .map(|_| q.number("human_steps", 0, 64))
        .transpose()?;
    let tree = match (human, q.get("algorithm")) {
        (Some(_), Some(_)) => {
            return Err(Fail::bad(
                "human_steps chooses the tree itself (the most likely); drop algorithm",
            ));
        }
        (Some(m), None) => foon::ScheduleTree::HumanSteps(m as usize),
        (None, Some(_)) => foon::ScheduleTree::Algorithm(r.algorithm),
        (None, None) => foon::ScheduleTree::Best,
    };
    let ask = foon::ScheduleAsk {
        agents: q.get("agents").unwrap_or("robot,person").to_string(),
        durations: Vec::new(),
        agent_motions: Vec::new(),
        human_rates: None,
        tree,
        nodes: q.number("max_nodes", MAX_SCHEDULE_NODES, MAX_SCHEDULE_NODES)? as u64,
    };
    Ok((r.goal, ask))
}

const SCHEDULE_PARAMS: [&str; 6] = [
    "goal",
    "goal_json",
    "algorithm",
    "agents",
    "human_steps",
    "max_nodes",
];

/// Schedules on a blocking thread and shapes the answer with `shape`.
async fn scheduled(
    s: Arc<State>,
    t: Ticket,
    uri: Uri,
    shape: fn(&Dataset, &foon::ScheduleAnswer) -> Answer,
) -> Answer {
    let (goal, ask) = schedule_ask(&Query::parse(&uri, &SCHEDULE_PARAMS)?)?;
    s.work(t, move |s, _| {
        let answer = s.data.schedule_ask(std::slice::from_ref(&goal), &ask)?;
        shape(&s.data, &answer)
    })
    .await
}

/// Exactly `foon schedule --format json`.
async fn schedule(Call { s, t, uri }: Call) -> Answer {
    scheduled(s, t, uri, |d, a| {
        Ok(Body::json(&foon::print::schedule::json(&d.problem, a)))
    })
    .await
}

/// Exactly `foon schedule --format svg`; a schedule that could not be
/// made is its text, as a 422.
async fn schedule_svg(Call { s, t, uri }: Call) -> Answer {
    scheduled(s, t, uri, |d, a| {
        match foon::print::schedule::svg(&d.problem, a) {
            Some(svg) => Ok(Body::svg(svg)),
            None => Err(Fail {
                status: StatusCode::UNPROCESSABLE_ENTITY,
                message: foon::print::schedule::text(&d.problem, a),
            }),
        }
    })
    .await
}
