//! The HTTP/1.1 server of the viewer, on `std::net` with `httparse` for the request head.
//!
//! Every rule that keeps one request from hurting the process or the user is here:
//! one request per connection (`Connection: close`), a thread per connection up to
//! [`MAX_CONNECTIONS`], a deadline for the whole request ([`REQUEST_TIMEOUT`]), a bounded head
//! ([`MAX_HEAD_BYTES`]), a body never read past the length the route expects (a longer declared
//! one is answered 413 and the connection closed unread), and for writes: exact `Host`, `Origin`
//! absent or the page's own, the per-run token and `Content-Type: application/octet-stream`.

use std::io::{Read, Write};
use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::sync::Arc;
use std::time::{Duration, Instant};

use cager::{Error, Result};

use crate::{Reply, Viewer};

/// Connections served at once; one more is answered 503 at once (a browser opens at most 6).
pub const MAX_CONNECTIONS: usize = 32;
/// Time a client has to send its whole request (head and body), from the connection's accept.
pub const REQUEST_TIMEOUT: Duration = Duration::from_secs(20);
/// Time one write of the answer may block (a client that stops reading is dropped).
pub const WRITE_TIMEOUT: Duration = Duration::from_secs(30);
/// Request line and headers together, in bytes.
pub const MAX_HEAD_BYTES: usize = 16 * 1024;
/// Headers per request.
const MAX_HEADERS: usize = 48;
/// The header that carries the per-run token on every write.
pub const TOKEN_HEADER: &str = "X-Cager-Token";
/// The one body type `/api/save` accepts (the page's; a form or `text/plain` post is refused).
pub const SAVE_CONTENT_TYPE: &str = "application/octet-stream";

/// What the server needs of a request's head.
#[derive(Debug, Default)]
struct Head {
    method: String,
    path: String,
    host: Option<String>,
    origin: Option<String>,
    content_type: Option<String>,
    token: Option<String>,
    content_length: Option<u64>,
    chunked: bool,
    /// Bytes of the body that arrived with the head.
    body_start: Vec<u8>,
}

/// True if a request's `Host` header names this server: exactly `127.0.0.1:PORT` or
/// `localhost:PORT` (byte for byte: browsers send these lower-case, unpadded): a page from
/// elsewhere that rebinds its DNS name to 127.0.0.1 cannot use the API.
///
/// ```
/// use cager_view::host_allowed;
/// assert!(host_allowed(Some("127.0.0.1:8080"), 8080));
/// assert!(host_allowed(Some("localhost:8080"), 8080));
/// assert!(!host_allowed(Some("LOCALHOST:8080"), 8080));
/// assert!(!host_allowed(Some("127.0.0.1:8081"), 8080)); // another port
/// assert!(!host_allowed(Some("evil.example:8080"), 8080)); // a rebound name
/// assert!(!host_allowed(Some(" 127.0.0.1:8080"), 8080)); // padded
/// assert!(!host_allowed(None, 8080));
/// ```
pub fn host_allowed(host: Option<&str>, port: u16) -> bool {
    let Some(host) = host else { return false };
    [format!("127.0.0.1:{port}"), format!("localhost:{port}")]
        .iter()
        .any(|h| h == host)
}

/// True if a write's `Origin` may write: absent (a non-browser client), or exactly
/// `http://HOST` (byte for byte) for the request's own allowed `host` (the page this server
/// served).
/// `null` (sandboxed frames, `file:` pages) and every other origin are refused.
///
/// ```
/// use cager_view::origin_allowed;
/// assert!(origin_allowed(None, "127.0.0.1:8080"));
/// assert!(origin_allowed(Some("http://127.0.0.1:8080"), "127.0.0.1:8080"));
/// assert!(!origin_allowed(Some("http://evil.example"), "127.0.0.1:8080"));
/// assert!(!origin_allowed(Some("null"), "127.0.0.1:8080"));
/// assert!(!origin_allowed(Some("http://localhost:8080"), "127.0.0.1:8080"));
/// ```
pub fn origin_allowed(origin: Option<&str>, host: &str) -> bool {
    match origin {
        None => true,
        Some(o) => o.strip_prefix("http://") == Some(host),
    }
}

/// Equal strings, compared in time independent of where they differ.
fn same_secret(a: &str, b: &str) -> bool {
    a.len() == b.len()
        && a.bytes()
            .zip(b.bytes())
            .fold(0u8, |acc, (x, y)| acc | (x ^ y))
            == 0
}

/// A per-run random token: 32 hex digits from the operating system's generator.
pub(crate) fn random_token() -> Result<String> {
    let mut bytes = [0u8; 16];
    getrandom::fill(&mut bytes)
        .map_err(|e| Error::Invalid(format!("no random numbers for the page's token: {e}")))?;
    Ok(bytes.iter().map(|b| format!("{b:02x}")).collect())
}

/// The HTTP server of a [`Viewer`], bound to 127.0.0.1.
pub struct ViewServer {
    listener: TcpListener,
    viewer: Arc<Viewer>,
    port: u16,
    exit_after_save: bool,
    request_timeout: Duration,
}

impl ViewServer {
    /// Listens on 127.0.0.1:`options.port` (0: a free port the OS picks).
    pub fn bind(viewer: Viewer, options: &crate::ViewOptions) -> Result<ViewServer> {
        let addr = SocketAddr::from(([127, 0, 0, 1], options.port));
        let listener = TcpListener::bind(addr)
            .map_err(|e| Error::Invalid(format!("cannot listen on {addr}: {e}")))?;
        let port = listener
            .local_addr()
            .map_err(|e| Error::Invalid(format!("cannot listen on {addr}: {e}")))?
            .port();
        Ok(ViewServer {
            listener,
            viewer: Arc::new(viewer),
            port,
            exit_after_save: options.exit_after_save,
            request_timeout: REQUEST_TIMEOUT,
        })
    }

    /// Sets the time a client has to send its whole request (default [`REQUEST_TIMEOUT`]).
    pub fn with_request_timeout(mut self, timeout: Duration) -> ViewServer {
        self.request_timeout = timeout;
        self
    }

    /// The page's address, `http://127.0.0.1:PORT/`.
    pub fn url(&self) -> String {
        format!("http://127.0.0.1:{}/", self.port)
    }

    /// Serves until the process ends, or until the first save when `exit_after_save` is set
    /// (then returns the saved path). Each connection gets its own thread (at most
    /// [`MAX_CONNECTIONS`] at once), so a slow client delays nobody else.
    pub fn run(self) -> Result<Option<PathBuf>> {
        let (saved_tx, saved_rx) = mpsc::channel::<PathBuf>();
        let active = Arc::new(AtomicUsize::new(0));
        // A save ends the server when exit_after_save: its thread sends the path, then wakes
        // the blocking accept below with a connection of its own.
        let wake = SocketAddr::from(([127, 0, 0, 1], self.port));
        for stream in self.listener.incoming() {
            if let Ok(p) = saved_rx.try_recv() {
                return Ok(Some(p));
            }
            // A connection that failed before accept completed concerns that client only.
            let Ok(stream) = stream else { continue };
            if active.load(Ordering::SeqCst) >= MAX_CONNECTIONS {
                refuse_busy(stream);
                continue;
            }
            active.fetch_add(1, Ordering::SeqCst);
            let (viewer, count, saved_tx) = (
                Arc::clone(&self.viewer),
                Arc::clone(&active),
                saved_tx.clone(),
            );
            let (port, timeout, exit) = (self.port, self.request_timeout, self.exit_after_save);
            let spawned = std::thread::Builder::new()
                .name("cager-view-conn".into())
                .spawn(move || {
                    let saved = serve_connection(stream, &viewer, port, timeout);
                    count.fetch_sub(1, Ordering::SeqCst);
                    if let (Some(p), true) = (saved, exit) {
                        let _ = saved_tx.send(p);
                        let _ = TcpStream::connect(wake);
                    }
                });
            if spawned.is_err() {
                // The connection went with the closure; the server goes on.
                active.fetch_sub(1, Ordering::SeqCst);
            }
        }
        Ok(None)
    }
}

/// Answers 503 to a connection over the limit, without reading it.
fn refuse_busy(mut stream: TcpStream) {
    let _ = stream.set_write_timeout(Some(Duration::from_secs(1)));
    let reply = Reply::error(
        503,
        format!("{MAX_CONNECTIONS} connections are open: try again"),
    );
    write_reply(&mut stream, &reply, false);
}

/// Serves the one request of `stream`; returns the saved path if it saved.
fn serve_connection(
    mut stream: TcpStream,
    viewer: &Viewer,
    port: u16,
    timeout: Duration,
) -> Option<PathBuf> {
    let deadline = Instant::now() + timeout;
    if stream.set_write_timeout(Some(WRITE_TIMEOUT)).is_err() {
        return None;
    }
    let (reply, head_only) = match read_request(&mut stream, deadline, viewer, port) {
        Ok((head, body)) => {
            let reply = viewer.handle(&head.method, &head.path, &body);
            (reply, head.method.eq_ignore_ascii_case("HEAD"))
        }
        Err(reply) => (reply, false),
    };
    write_reply(&mut stream, &reply, head_only);
    reply.saved.clone()
}

/// Reads the head, applies the rules, reads the body. An `Err` is the answer to send instead.
fn read_request(
    stream: &mut TcpStream,
    deadline: Instant,
    viewer: &Viewer,
    port: u16,
) -> std::result::Result<(Head, Vec<u8>), Reply<'static>> {
    let mut head = read_head(stream, deadline)?;
    if !host_allowed(head.host.as_deref(), port) {
        return Err(Reply::error(
            403,
            format!("requests must be addressed to 127.0.0.1:{port} or localhost:{port}"),
        ));
    }
    let write =
        !(head.method.eq_ignore_ascii_case("GET") || head.method.eq_ignore_ascii_case("HEAD"));
    if write {
        check_write(&head, viewer.token())?;
    }
    if head.chunked {
        return Err(Reply::error(
            411,
            "chunked request bodies are not accepted: send Content-Length",
        ));
    }
    let len = head.content_length.unwrap_or(0);
    let limit = if write {
        viewer.body_limit(&head.path)
    } else {
        0
    };
    if len > limit as u64 {
        return Err(Reply::error(
            413,
            format!("request body of {len} bytes; at most {limit} expected"),
        ));
    }
    let len = len as usize;
    let mut body = std::mem::take(&mut head.body_start);
    if body.len() > len {
        return Err(Reply::error(
            400,
            "more bytes than Content-Length: one request per connection",
        ));
    }
    let start = body.len();
    body.resize(len, 0);
    read_full(stream, &mut body[start..], deadline)?;
    Ok((head, body))
}

/// Origin, token and content type of a write (the host is checked before).
fn check_write(head: &Head, token: &str) -> std::result::Result<(), Reply<'static>> {
    let host = head.host.as_deref().unwrap_or_default();
    if !origin_allowed(head.origin.as_deref(), host) {
        return Err(Reply::error(
            403,
            format!(
                "writes are accepted from the page at http://{host}/ only, not from Origin {}",
                head.origin.as_deref().unwrap_or_default()
            ),
        ));
    }
    if !head.token.as_deref().is_some_and(|t| same_secret(t, token)) {
        return Err(Reply::error(
            403,
            format!("a write needs the {TOKEN_HEADER} header of the page this server served"),
        ));
    }
    let ct = head.content_type.as_deref().unwrap_or_default();
    let essence = ct.split(';').next().unwrap_or_default().trim();
    if !essence.eq_ignore_ascii_case(SAVE_CONTENT_TYPE) {
        return Err(Reply::error(
            415,
            format!("Content-Type {ct:?}: a write must be {SAVE_CONTENT_TYPE}"),
        ));
    }
    Ok(())
}

/// Sets the read timeout to what is left before `deadline` (an error once it has passed).
fn time_left(stream: &TcpStream, deadline: Instant) -> std::result::Result<(), Reply<'static>> {
    let left = deadline.saturating_duration_since(Instant::now());
    if left.is_zero() || stream.set_read_timeout(Some(left)).is_err() {
        return Err(timeout());
    }
    Ok(())
}

fn timeout() -> Reply<'static> {
    Reply::error(408, "the request did not arrive in time")
}

/// Fills `buf` from the stream before `deadline`.
fn read_full(
    stream: &mut TcpStream,
    mut buf: &mut [u8],
    deadline: Instant,
) -> std::result::Result<(), Reply<'static>> {
    while !buf.is_empty() {
        time_left(stream, deadline)?;
        match stream.read(buf) {
            Ok(0) => {
                return Err(Reply::error(
                    400,
                    "the connection closed before the whole body arrived",
                ))
            }
            Ok(n) => buf = &mut buf[n..],
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(_) => return Err(timeout()),
        }
    }
    Ok(())
}

/// Reads and parses the request line and headers (at most [`MAX_HEAD_BYTES`]).
fn read_head(
    stream: &mut TcpStream,
    deadline: Instant,
) -> std::result::Result<Head, Reply<'static>> {
    let mut buf = vec![0u8; MAX_HEAD_BYTES];
    let mut filled = 0;
    loop {
        if filled == buf.len() {
            return Err(Reply::error(
                431,
                format!("request head over {MAX_HEAD_BYTES} bytes"),
            ));
        }
        time_left(stream, deadline)?;
        match stream.read(&mut buf[filled..]) {
            Ok(0) => return Err(Reply::error(400, "the connection closed mid-request")),
            Ok(n) => filled += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(_) => return Err(timeout()),
        }
        let mut headers = [httparse::EMPTY_HEADER; MAX_HEADERS];
        let mut req = httparse::Request::new(&mut headers);
        match req.parse(&buf[..filled]) {
            Ok(httparse::Status::Partial) => continue,
            Ok(httparse::Status::Complete(end)) => {
                return head_of(&req, buf[end..filled].to_vec());
            }
            Err(httparse::Error::TooManyHeaders) => {
                return Err(Reply::error(
                    431,
                    format!("more than {MAX_HEADERS} request headers"),
                ))
            }
            Err(e) => return Err(Reply::error(400, format!("malformed request: {e}"))),
        }
    }
}

/// The fields of a parsed head. A repeated Host, Origin, token, type or length is refused (two
/// values could be read differently by two checks).
fn head_of(
    req: &httparse::Request<'_, '_>,
    body_start: Vec<u8>,
) -> std::result::Result<Head, Reply<'static>> {
    let mut head = Head {
        method: req.method.unwrap_or_default().to_string(),
        path: req.path.unwrap_or_default().to_string(),
        body_start,
        ..Head::default()
    };
    for h in req.headers.iter() {
        let value = || {
            std::str::from_utf8(h.value)
                .map(str::to_string)
                .map_err(|_| Reply::error(400, format!("header {} is not UTF-8", h.name)))
        };
        let slot = match h.name.to_ascii_lowercase().as_str() {
            "host" => &mut head.host,
            "origin" => &mut head.origin,
            "content-type" => &mut head.content_type,
            n if n.eq_ignore_ascii_case(TOKEN_HEADER) => &mut head.token,
            "content-length" => {
                let v = value()?;
                let len = v.parse::<u64>().map_err(|_| {
                    Reply::error(400, format!("Content-Length {v:?} is not a number"))
                })?;
                if head.content_length.replace(len).is_some() {
                    return Err(Reply::error(400, "more than one Content-Length"));
                }
                continue;
            }
            "transfer-encoding" => {
                head.chunked = true;
                continue;
            }
            _ => continue,
        };
        if slot.replace(value()?).is_some() {
            return Err(Reply::error(400, format!("header {} given twice", h.name)));
        }
    }
    Ok(head)
}

/// Writes the answer and closes the connection. A client that went away is not the server's
/// problem.
fn write_reply(stream: &mut TcpStream, reply: &Reply<'_>, head_only: bool) {
    let reason = match reply.status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        408 => "Request Timeout",
        409 => "Conflict",
        411 => "Length Required",
        413 => "Content Too Large",
        415 => "Unsupported Media Type",
        431 => "Request Header Fields Too Large",
        503 => "Service Unavailable",
        _ => "Error",
    };
    let head = format!(
        "HTTP/1.1 {} {reason}\r\nContent-Type: {}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n\
         X-Frame-Options: DENY\r\nContent-Security-Policy: frame-ancestors 'none'\r\n\
         Connection: close\r\n\r\n",
        reply.status,
        reply.content_type,
        reply.body.len()
    );
    let _ = stream.write_all(head.as_bytes());
    if !head_only {
        let _ = stream.write_all(&reply.body);
    }
    let _ = stream.flush();
    let _ = stream.shutdown(Shutdown::Write);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tests::fixture;
    use crate::{encode_f32, ViewOptions};
    use cager::container::CagerFile;

    /// A server on a free port, serving from its own thread; (port, token, folder).
    fn start(timeout: Duration) -> (u16, String, tempfile::TempDir) {
        let (server, token, dir) = bound(false);
        let server = server.with_request_timeout(timeout);
        let port = server.port;
        std::thread::spawn(move || server.run());
        (port, token, dir)
    }

    /// A server saving to `out.cager` beside its input; (server, token, folder).
    fn bound(exit_after_save: bool) -> (ViewServer, String, tempfile::TempDir) {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("t.cager");
        fixture().write(&input).unwrap();
        let options = ViewOptions {
            input,
            save_to: Some(dir.path().join("out.cager")),
            port: 0,
            exit_after_save,
            frames_note: None,
            top_k: None,
        };
        let viewer = Viewer::new(fixture(), None, &options).unwrap();
        let token = viewer.token().to_string();
        (ViewServer::bind(viewer, &options).unwrap(), token, dir)
    }

    /// Sends `raw`, then reads the answer (up to 5 s).
    fn ask(port: u16, raw: &[u8]) -> String {
        let mut s = TcpStream::connect(("127.0.0.1", port)).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
        s.write_all(raw).unwrap();
        let mut out = Vec::new();
        let _ = s.read_to_end(&mut out);
        String::from_utf8_lossy(&out).into_owned()
    }

    fn get_meta(port: u16) -> String {
        ask(
            port,
            format!("GET /api/meta HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n").as_bytes(),
        )
    }

    fn good_body() -> Vec<u8> {
        encode_f32(fixture().cages.iter().flatten().flatten().copied())
    }

    /// A save request: `extra` header lines (each ending in CRLF) after Host and Content-Length.
    fn save(port: u16, host: &str, extra: &str, body: &[u8]) -> String {
        let mut raw = format!(
            "POST /api/save HTTP/1.1\r\nHost: {host}\r\nContent-Length: {}\r\n{extra}\r\n",
            body.len()
        )
        .into_bytes();
        raw.extend_from_slice(body);
        ask(port, &raw)
    }

    #[test]
    fn a_huge_declared_body_is_refused_unread_and_the_server_lives_on() {
        let (port, token, dir) = start(REQUEST_TIMEOUT);
        let head = format!(
            "POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Length: 1000000000000\r\n\
             {TOKEN_HEADER}: {token}\r\nContent-Type: application/octet-stream\r\n\r\n"
        );
        let answer = ask(port, head.as_bytes());
        assert!(answer.starts_with("HTTP/1.1 413"), "{answer}");
        // Without credentials too (the order of checks must not matter to survival).
        let bare = format!(
            "POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Length: 1000000000000\r\n\r\n"
        );
        assert!(ask(port, bare.as_bytes()).starts_with("HTTP/1.1 403"));
        assert!(get_meta(port).starts_with("HTTP/1.1 200"), "still serving");
        assert!(!dir.path().join("out.cager").exists());
    }

    #[test]
    fn a_stalled_request_delays_nobody_and_times_out() {
        let (port, token, _dir) = start(Duration::from_millis(1500));
        // A body that never arrives, and a head that never ends.
        let mut stalled_body = TcpStream::connect(("127.0.0.1", port)).unwrap();
        stalled_body
            .write_all(
                format!(
                    "POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Length: 288\r\n\
                     {TOKEN_HEADER}: {token}\r\nContent-Type: application/octet-stream\r\n\r\nab"
                )
                .as_bytes(),
            )
            .unwrap();
        let mut stalled_head = TcpStream::connect(("127.0.0.1", port)).unwrap();
        stalled_head
            .write_all(b"GET /api/meta HTTP/1.1\r\nHo")
            .unwrap();
        let t = Instant::now();
        assert!(get_meta(port).starts_with("HTTP/1.1 200"));
        assert!(
            t.elapsed() < Duration::from_millis(1000),
            "served while two requests stall: {:?}",
            t.elapsed()
        );
        for mut s in [stalled_body, stalled_head] {
            s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
            let mut out = String::new();
            let _ = s.read_to_string(&mut out);
            assert!(out.starts_with("HTTP/1.1 408"), "{out}");
        }
    }

    #[test]
    fn an_endless_header_line_is_cut_at_the_limit() {
        let (port, _token, _dir) = start(REQUEST_TIMEOUT);
        let mut raw = b"GET /api/meta HTTP/1.1\r\nX-Long: ".to_vec();
        raw.resize(MAX_HEAD_BYTES + 10, b'a');
        assert!(ask(port, &raw).starts_with("HTTP/1.1 431"));
        assert!(get_meta(port).starts_with("HTTP/1.1 200"));
    }

    #[test]
    fn cross_site_writes_are_refused() {
        let (port, token, dir) = start(REQUEST_TIMEOUT);
        let host = format!("127.0.0.1:{port}");
        let body = good_body();
        let bin = "Content-Type: application/octet-stream\r\n";
        let tok = format!("{TOKEN_HEADER}: {token}\r\n");
        let cases = [
            // A page elsewhere: a simple (unpreflighted) text/plain post, with or without token.
            (
                "Origin: http://evil.example\r\nContent-Type: text/plain\r\n".to_string(),
                403,
            ),
            (format!("Origin: http://evil.example\r\n{bin}{tok}"), 403),
            (format!("Origin: null\r\n{bin}{tok}"), 403),
            // The right origin but another port, or no token, or a wrong one.
            (
                format!("Origin: http://127.0.0.1:{}\r\n{bin}{tok}", port ^ 1),
                403,
            ),
            (format!("Origin: http://{host}\r\n{bin}"), 403),
            (format!("{bin}{TOKEN_HEADER}: {}\r\n", "0".repeat(32)), 403),
            // The token but a form or text body type.
            (
                format!("{tok}Content-Type: application/x-www-form-urlencoded\r\n"),
                415,
            ),
            (format!("{tok}Content-Type: text/plain\r\n"), 415),
            (tok.clone(), 415),
            (format!("{tok}{tok}{bin}"), 400),
        ];
        for (extra, status) in &cases {
            let answer = save(port, &host, extra, &body);
            assert!(
                answer.starts_with(&format!("HTTP/1.1 {status}")),
                "{extra:?}: {answer}"
            );
        }
        for bad_host in [
            format!("LOCALHOST:{port}"),
            format!("127.0.0.1 :{port}"),
            format!("127.0.0.1:{port} x"),
            format!("127.0.0.1:{port}."),
            "evil.example".into(),
        ] {
            let answer = save(port, &bad_host, &format!("{bin}{tok}"), &body);
            assert!(answer.starts_with("HTTP/1.1 403"), "{bad_host:?}: {answer}");
        }
        assert!(!dir.path().join("out.cager").exists(), "nothing written");
        // The page's own request writes.
        let answer = save(
            port,
            &format!("localhost:{port}"),
            &format!("Origin: http://localhost:{port}\r\n{bin}{tok}"),
            &body,
        );
        assert!(answer.starts_with("HTTP/1.1 200"), "{answer}");
        assert_eq!(
            CagerFile::read(&dir.path().join("out.cager"))
                .unwrap()
                .cages,
            fixture().cages
        );
    }

    /// A blend is a write: the same guards as a save; its body limit is the largest blend's.
    #[test]
    fn blends_need_the_page_credentials_and_a_bounded_body() {
        let (port, token, _dir) = start(REQUEST_TIMEOUT);
        let host = format!("127.0.0.1:{port}");
        let body = crate::tests::blend_body(2, &[0.5, 0.5], &[0, 2]);
        let post = |extra: &str, body: &[u8]| {
            let mut raw = format!(
                "POST /api/blend HTTP/1.1\r\nHost: {host}\r\nContent-Length: {}\r\n{extra}\r\n",
                body.len()
            )
            .into_bytes();
            raw.extend_from_slice(body);
            ask(port, &raw)
        };
        let bin = format!("Content-Type: {SAVE_CONTENT_TYPE}\r\n");
        let tok = format!("{TOKEN_HEADER}: {token}\r\n");
        assert!(post(&bin, &body).starts_with("HTTP/1.1 403"), "no token");
        assert!(
            post(&format!("Origin: http://evil.example\r\n{bin}{tok}"), &body)
                .starts_with("HTTP/1.1 403")
        );
        assert!(post("Content-Type: text/plain\r\n", &body).starts_with("HTTP/1.1 403"));
        assert!(
            post(&format!("{tok}Content-Type: text/plain\r\n"), &body).starts_with("HTTP/1.1 415")
        );
        let answer = post(&format!("Origin: http://{host}\r\n{bin}{tok}"), &body);
        assert!(answer.starts_with("HTTP/1.1 200"), "{answer}");
        assert!(answer.contains("\"cage\":["), "{answer}");
        // Longer than the largest blend (4 keys): refused unread.
        let huge = format!(
            "POST /api/blend HTTP/1.1\r\nHost: {host}\r\nContent-Length: {}\r\n{bin}{tok}\r\n",
            crate::blend_body_max(8) + 1
        );
        assert!(ask(port, huge.as_bytes()).starts_with("HTTP/1.1 413"));
        // A write to a route that takes no body.
        let other = format!(
            "POST /api/meta HTTP/1.1\r\nHost: {host}\r\nContent-Length: 1\r\n{bin}{tok}\r\nx"
        );
        assert!(ask(port, other.as_bytes()).starts_with("HTTP/1.1 413"));
        assert!(get_meta(port).starts_with("HTTP/1.1 200"));
    }

    /// Pages, a foreign Host, a too-long body, then a good save that ends the server.
    #[test]
    fn serves_and_stops_after_save() {
        let (server, token, dir) = bound(true);
        let port = server.port;
        let handle = std::thread::spawn(move || server.run());
        let host = format!("127.0.0.1:{port}");
        let get = |path: &str, host: &str| {
            ask(
                port,
                format!("GET {path} HTTP/1.1\r\nHost: {host}\r\n\r\n").as_bytes(),
            )
        };
        assert!(get("/api/meta", &host).starts_with("HTTP/1.1 200"));
        assert!(get("/api/meta", "evil.example").starts_with("HTTP/1.1 403"));
        assert!(get("/missing", &host).starts_with("HTTP/1.1 404"));
        let creds = format!("{TOKEN_HEADER}: {token}\r\nContent-Type: {SAVE_CONTENT_TYPE}\r\n");
        let long = vec![0u8; good_body().len() + 1];
        assert!(save(port, &host, &creds, &long).starts_with("HTTP/1.1 413"));
        assert!(save(port, &host, &creds, &good_body()).starts_with("HTTP/1.1 200"));
        let saved = handle.join().unwrap().unwrap();
        assert_eq!(saved, Some(dir.path().join("out.cager")));
    }

    #[test]
    fn the_page_carries_the_token_and_it_differs_per_run() {
        let (port, token, _dir) = start(REQUEST_TIMEOUT);
        let page = ask(
            port,
            format!("GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n").as_bytes(),
        );
        assert!(
            page.contains(&format!("<meta name=\"cager-token\" content=\"{token}\">")),
            "{page}"
        );
        assert!(page.contains("X-Frame-Options: DENY"));
        assert_eq!(token.len(), 32);
        let (_, other, _dir2) = start(REQUEST_TIMEOUT);
        assert_ne!(token, other);
    }
}
