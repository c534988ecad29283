//! A small static file server for `cargo xtask serve`, on the standard library alone.
//!
//! It exists so that serving the page needs nothing beyond the Rust toolchain (no Python, no
//! npm package). It answers GET and HEAD for files under one directory, with the Content-Type
//! browsers insist on (`application/wasm` for `WebAssembly.instantiateStreaming`, a JavaScript
//! type for ES modules), and the page's security headers from `www/_headers` (the file static
//! hosts read; see [`site_headers`]). It is for local development: loopback only, one thread
//! per connection, no caching; connections are kept alive (HTTP/1.1), so the page's forty-odd files
//! do not each wait for a new connection.
//!
//! A file with a precompressed copy beside it (`<file>.br`, `<file>.gz`, written by `cargo
//! xtask build`) goes out as that copy when the request's `Accept-Encoding` takes it (brotli
//! first), with `Content-Encoding` and the original's Content-Type, and every response for
//! such a file says `Vary: Accept-Encoding`. A copy older than its file is never sent.
//!
//! What a client may send is bounded ([`LIMITS`]): a request line or header line of at most
//! 8 KiB, at most 100 header lines and 64 KiB of head, the head whole within 10 s of its first
//! byte, 5 s idle between requests. Beyond them the request is answered 414, 431, 400 or 408
//! and the connection closed, the server having read no more than the limits (lines are read
//! through `take`), so no request grows its memory.

use std::io::{BufRead, BufReader, ErrorKind, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::Result;

/// Binds `127.0.0.1:port` (0 picks a free port), prints the URL, and serves `root` forever.
pub fn serve(root: &Path, port: u16) -> Result {
    if !root.join("index.html").is_file() {
        return Err(format!("{} has no index.html", root.display()));
    }
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    let bound = listener.local_addr().map_err(|e| e.to_string())?;
    println!(
        "Serving {} at http://{bound}/  (Ctrl-C stops)",
        root.display()
    );
    serve_on(listener, root.to_path_buf(), true);
    Ok(())
}

/// Serves `root` on an already bound listener until the process ends; `log` prints a line
/// per request.
pub fn serve_on(listener: TcpListener, root: PathBuf, log: bool) {
    serve_within(listener, root, log, LIMITS);
}

/// [`serve_on`] within `limits`.
fn serve_within(listener: TcpListener, root: PathBuf, log: bool, limits: Limits) {
    let headers = Arc::new(site_headers(&root));
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        let root = root.clone();
        let headers = Arc::clone(&headers);
        // A thread per connection: browsers open several at once, and one slow or idle
        // connection must not hold up the others.
        std::thread::spawn(move || {
            if let Err(e) = handle(stream, &root, &headers, log, &limits) {
                eprintln!("serve: {e}");
            }
        });
    }
}

/// The headers of the `/*` block of `root/_headers` (the format static hosts read: a path
/// pattern on its own line, then indented `Name: value` lines; `#` starts a comment), sent
/// with every response. Without the file, only `X-Content-Type-Options: nosniff`.
pub fn site_headers(root: &Path) -> Vec<(String, String)> {
    let text = std::fs::read_to_string(root.join("_headers")).unwrap_or_default();
    let mut headers = Vec::new();
    let mut in_block = false;
    for line in text.lines() {
        if line.trim_start().starts_with('#') || line.trim().is_empty() {
            continue;
        }
        if !line.starts_with([' ', '\t']) {
            in_block = line.trim() == "/*";
            continue;
        }
        if let (true, Some((name, value))) = (in_block, line.split_once(':')) {
            headers.push((name.trim().to_owned(), value.trim().to_owned()));
        }
    }
    if headers.is_empty() {
        headers.push(("X-Content-Type-Options".into(), "nosniff".into()));
    }
    headers
}

/// An HTTP response: status code, reason, Content-Type, body, and its Content-Encoding.
struct Response {
    status: u16,
    reason: &'static str,
    content_type: &'static str,
    body: Vec<u8>,
    /// `br` or `gzip` when the body is a precompressed copy.
    encoding: Option<&'static str>,
    /// Whether the file has precompressed copies (the response then varies by encoding).
    vary: bool,
}

impl Response {
    fn error(status: u16, reason: &'static str) -> Self {
        Response {
            status,
            reason,
            content_type: "text/plain; charset=utf-8",
            body: format!("{status} {reason}\n").into_bytes(),
            encoding: None,
            vary: false,
        }
    }
}

/// The precompressed copies a server may send, by preference: `(encoding, file suffix)`.
const ENCODINGS: [(&str, &str); 2] = [("br", "br"), ("gzip", "gz")];

/// Whether an `Accept-Encoding` value takes `encoding` (listed, and not with `q=0`).
fn accepts(accept_encoding: &str, encoding: &str) -> bool {
    accept_encoding.split(',').any(|item| {
        let mut parts = item.split(';');
        let name = parts.next().unwrap_or("").trim();
        let refused = parts.any(|p| {
            p.trim()
                .strip_prefix("q=")
                .and_then(|q| q.trim().parse::<f64>().ok())
                .is_some_and(|q| q == 0.0)
        });
        (name.eq_ignore_ascii_case(encoding) || name == "*") && !refused
    })
}

/// What a client may send and how long it may take; beyond them a request is refused with a
/// status (414, 431, 400 or 408) and its connection closed, having read no more than the limits
/// allow (a 300 MB header line once took the server to 311 MB).
#[derive(Clone, Copy, Debug)]
struct Limits {
    /// The longest request line or header line, in bytes, its line end included (else 414 for
    /// the request line, 431 for a header line).
    line: usize,
    /// The most header lines of one request (else 431).
    headers: usize,
    /// The most bytes of one request's head, request line and header lines together (else 431).
    head: usize,
    /// How long a connection may sit idle waiting for its next request (it is then closed).
    idle: Duration,
    /// How long a request's head may take to arrive whole, from its first byte (else 408): a
    /// client sending a byte now and then cannot hold its connection.
    head_time: Duration,
}

/// The server's limits (docs/build.md, "The xtask server's limits").
const LIMITS: Limits = Limits {
    line: 8 * 1024,
    headers: 100,
    head: 64 * 1024,
    idle: Duration::from_secs(5),
    head_time: Duration::from_secs(10),
};

/// After a refusal, how much more of the request is read (and dropped) and for how long, so
/// that the client sees the answer rather than a reset of the connection.
const LINGER_BYTES: usize = 4 * 1024 * 1024;
const LINGER_TIME: Duration = Duration::from_secs(2);

/// The connection's stream, read with a deadline: each read may wait only until `deadline`
/// (the socket's read timeout is set before every read), so the time a request may take is a
/// total, not a wait per read.
struct Timed {
    stream: TcpStream,
    deadline: Instant,
}

impl Read for Timed {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let left = self.deadline.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return Err(ErrorKind::TimedOut.into());
        }
        self.stream.set_read_timeout(Some(left))?;
        self.stream.read(buf)
    }
}

/// Whether an error is a read that ran out of time.
fn timed_out(e: &std::io::Error) -> bool {
    matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut)
}

/// The head of a request: what the server reads of it.
#[derive(Debug, PartialEq)]
struct Head {
    method: String,
    target: String,
    version: String,
    accept_encoding: String,
    /// The Connection header, lower-cased.
    connection: String,
}

/// Why no head was read.
#[derive(Debug)]
enum Unread {
    /// The client closed the connection (or sent only part of a head before closing).
    Closed,
    /// A head this server refuses: the status and reason to answer with.
    Refused(u16, &'static str),
    /// Another error of the connection.
    Failed(std::io::Error),
}

/// One line of at most `max` bytes into `line` (cleared first), its line end included; never
/// reads more than `max` bytes. `Ok(false)` when no whole line came: either `max` bytes without
/// a line end (too long) or the end of the input.
fn read_line(reader: &mut impl BufRead, max: usize, line: &mut Vec<u8>) -> std::io::Result<bool> {
    line.clear();
    Read::take(&mut *reader, max as u64).read_until(b'\n', line)?;
    Ok(line.ends_with(b"\n"))
}

/// Reads one request's head (request line and header lines, to the empty line), within
/// `limits`: never more than `limits.head` plus one line's bytes, whatever the client sends.
fn read_head(reader: &mut impl BufRead, limits: &Limits) -> std::result::Result<Head, Unread> {
    let mut line = Vec::new();
    let mut total = 0;
    // One line; `too_long` is the refusal for a line over the limit.
    let mut next = |line: &mut Vec<u8>, too_long: (u16, &'static str)| {
        let whole = read_line(reader, limits.line, line).map_err(|e| {
            if timed_out(&e) {
                Unread::Refused(408, "Request Timeout")
            } else {
                Unread::Failed(e)
            }
        })?;
        total += line.len();
        if !whole && line.len() < limits.line {
            return Err(Unread::Closed);
        }
        if !whole {
            return Err(Unread::Refused(too_long.0, too_long.1));
        }
        if total > limits.head {
            return Err(Unread::Refused(431, "Request Header Fields Too Large"));
        }
        while line.last().is_some_and(|b| *b == b'\n' || *b == b'\r') {
            line.pop();
        }
        Ok(())
    };
    const BAD: Unread = Unread::Refused(400, "Bad Request");
    next(&mut line, (414, "URI Too Long"))?;
    let request_line = std::str::from_utf8(&line).map_err(|_| BAD)?;
    let parts: Vec<&str> = request_line.split(' ').collect();
    let [method, target, version] = parts[..] else {
        return Err(BAD);
    };
    if method.is_empty() || target.is_empty() || !version.starts_with("HTTP/1.") {
        return Err(BAD);
    }
    let mut head = Head {
        method: method.to_owned(),
        target: target.to_owned(),
        version: version.to_owned(),
        accept_encoding: String::new(),
        connection: String::new(),
    };
    // Only Accept-Encoding and Connection are needed, but a client may wait until all have
    // been read.
    let too_large = (431, "Request Header Fields Too Large");
    for _ in 0..=limits.headers {
        next(&mut line, too_large)?;
        if line.is_empty() {
            return Ok(head);
        }
        // Header values may hold bytes that are not UTF-8 (obs-text); only two are read.
        let text = String::from_utf8_lossy(&line);
        let Some((name, value)) = text.split_once(':') else {
            return Err(BAD);
        };
        let name = name.trim();
        if name.eq_ignore_ascii_case("accept-encoding") {
            head.accept_encoding = value.trim().to_owned();
        } else if name.eq_ignore_ascii_case("connection") {
            head.connection = value.trim().to_ascii_lowercase();
        }
    }
    Err(Unread::Refused(too_large.0, too_large.1))
}

/// Serves the requests of one connection, one after another, until the client closes it, asks
/// for `Connection: close` (or speaks HTTP/1.0 without asking to keep it), stays idle for
/// `limits.idle`, or sends a head beyond `limits` (answered with its status, then closed).
/// Keeping connections open matters for the page: it loads about forty files, and a new
/// connection (and thread) for each one held its last module back by a hundred milliseconds
/// and more on a loaded machine (BENCHMARKS.md, "Targets of issue 16").
fn handle(
    stream: TcpStream,
    root: &Path,
    headers: &[(String, String)],
    log: bool,
    limits: &Limits,
) -> std::io::Result<()> {
    stream.set_nodelay(true)?;
    let mut reader = BufReader::new(Timed {
        stream: stream.try_clone()?,
        deadline: Instant::now(),
    });
    loop {
        // Idle until the next request's first byte, then its head within `head_time`.
        reader.get_mut().deadline = Instant::now() + limits.idle;
        match reader.fill_buf() {
            Ok([]) => return Ok(()),
            Err(e) if timed_out(&e) => return Ok(()),
            Err(e) => return Err(e),
            Ok(_) => {}
        }
        reader.get_mut().deadline = Instant::now() + limits.head_time;
        let head = match read_head(&mut reader, limits) {
            Ok(head) => head,
            Err(Unread::Closed) => return Ok(()),
            Err(Unread::Failed(e)) => return Err(e),
            Err(Unread::Refused(status, reason)) => {
                if log {
                    println!("serve: refused a request: {status} {reason}");
                }
                let response = Response::error(status, reason);
                write_response(&stream, &response, headers, false, false)?;
                linger(&stream, reader.get_mut());
                return Ok(());
            }
        };
        let keep_alive = if head.version == "HTTP/1.1" {
            !head.connection.split(',').any(|t| t.trim() == "close")
        } else {
            head.connection.split(',').any(|t| t.trim() == "keep-alive")
        };
        let response = match head.method.as_str() {
            "GET" | "HEAD" => respond(root, &head.target, &head.accept_encoding),
            _ => Response::error(405, "Method Not Allowed"),
        };
        if log {
            println!("serve: {} {} {}", head.method, head.target, response.status);
        }
        let head_only = head.method == "HEAD";
        write_response(&stream, &response, headers, head_only, keep_alive)?;
        if !keep_alive {
            return Ok(());
        }
    }
}

/// Closes a refused connection: no more writes, then what the client still sends is read and
/// dropped (into a fixed buffer, at most [`LINGER_BYTES`] for at most [`LINGER_TIME`]) so
/// that the answer is not lost to a reset; the connection closes when the thread ends.
fn linger(stream: &TcpStream, reader: &mut Timed) {
    let _ = stream.shutdown(std::net::Shutdown::Write);
    reader.deadline = Instant::now() + LINGER_TIME;
    let mut sink = [0u8; 8192];
    let mut dropped = 0;
    while dropped < LINGER_BYTES {
        match reader.read(&mut sink) {
            Ok(0) | Err(_) => return,
            Ok(n) => dropped += n,
        }
    }
}

/// Writes the status line, the headers and (unless HEAD) the body.
fn write_response(
    mut stream: &TcpStream,
    response: &Response,
    headers: &[(String, String)],
    head_only: bool,
    keep_alive: bool,
) -> std::io::Result<()> {
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nConnection: {}\r\n",
        response.status,
        response.reason,
        response.content_type,
        response.body.len(),
        if keep_alive { "keep-alive" } else { "close" }
    );
    if let Some(encoding) = response.encoding {
        head.push_str(&format!("Content-Encoding: {encoding}\r\n"));
    }
    if response.vary {
        head.push_str("Vary: Accept-Encoding\r\n");
    }
    for (name, value) in headers {
        head.push_str(&format!("{name}: {value}\r\n"));
    }
    if response.status == 405 {
        head.push_str("Allow: GET, HEAD\r\n");
    }
    head.push_str("\r\n");
    // Head and body in one write: with Nagle's algorithm off, two writes would be two packets.
    let mut out = head.into_bytes();
    if !head_only {
        out.extend_from_slice(&response.body);
    }
    stream.write_all(&out)?;
    stream.flush()
}

/// The response to a GET of `target` (a request target such as `/pkg/gaitwave.js?v=2`) from
/// a client sending `accept_encoding`.
fn respond(root: &Path, target: &str, accept_encoding: &str) -> Response {
    let path = match resolve(root, target) {
        Ok(path) => path,
        Err(response) => return response,
    };
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let Some(original) = modified(&path) else {
        return Response::error(404, "Not Found");
    };
    // Copies at least as new as the file, in order of preference.
    let copies: Vec<(&'static str, PathBuf)> = ENCODINGS
        .iter()
        .map(|(encoding, suffix)| {
            let mut name = path.clone().into_os_string();
            name.push(format!(".{suffix}"));
            (*encoding, PathBuf::from(name))
        })
        .filter(|(_, copy)| modified(copy).is_some_and(|t| t >= original))
        .collect();
    let chosen = copies
        .iter()
        .find(|(encoding, _)| accepts(accept_encoding, encoding));
    let (file, encoding) = match chosen {
        Some((encoding, copy)) => (copy.as_path(), Some(*encoding)),
        None => (path.as_path(), None),
    };
    match std::fs::read(file) {
        Ok(body) => Response {
            status: 200,
            reason: "OK",
            content_type: content_type(&path),
            body,
            encoding,
            vary: !copies.is_empty(),
        },
        Err(_) => Response::error(404, "Not Found"),
    }
}

/// Maps a request target to a file under `root`, refusing anything that could leave it.
///
/// The path is percent-decoded first, so `%2e%2e` is caught like `..`; a directory (and `/`)
/// means its `index.html`.
fn resolve(root: &Path, target: &str) -> std::result::Result<PathBuf, Response> {
    let path = target.split(['?', '#']).next().unwrap_or("");
    if !path.starts_with('/') {
        return Err(Response::error(400, "Bad Request"));
    }
    let decoded = percent_decode(path).ok_or_else(|| Response::error(400, "Bad Request"))?;
    let mut file = root.to_path_buf();
    for segment in decoded.split('/') {
        if segment == ".." || segment.contains(['\\', '\0']) {
            return Err(Response::error(403, "Forbidden"));
        }
        if !segment.is_empty() && segment != "." {
            file.push(segment);
        }
    }
    if file.is_dir() {
        file.push("index.html");
    }
    Ok(file)
}

/// Decodes `%XX` escapes; `None` for a malformed escape or a result that is not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The Content-Type for a file, by extension.
fn content_type(path: &Path) -> &'static str {
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match extension.as_deref() {
        Some("html" | "htm") => "text/html; charset=utf-8",
        // ES modules must be served with a JavaScript type or the browser refuses them.
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        // Required by WebAssembly.instantiateStreaming, which the wasm-bindgen glue uses.
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("csv") => "text/csv; charset=utf-8",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("txt") => "text/plain; charset=utf-8",
        Some("md") => "text/markdown; charset=utf-8",
        _ => "application/octet-stream",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;
    use std::net::SocketAddr;

    /// A small site in a fresh temporary directory, served on a free port. Dropping it
    /// removes the directory, also when the test panics (the serving thread only ever reads
    /// from it, so a request after that is a 404, not a crash).
    struct Site {
        root: PathBuf,
        addr: SocketAddr,
    }

    impl Drop for Site {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.root);
        }
    }

    fn site(name: &str) -> Site {
        site_within(name, LIMITS)
    }

    /// [`site`] served within `limits`.
    fn site_within(name: &str, limits: Limits) -> Site {
        let root = std::env::temp_dir().join(format!("xtask-serve-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        // The guard exists before the first write, so a failed write leaves nothing behind.
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let site = Site {
            root,
            addr: listener.local_addr().unwrap(),
        };
        let root = &site.root;
        std::fs::create_dir_all(root.join("pkg")).unwrap();
        std::fs::write(root.join("index.html"), "<title>Gaitwave</title>").unwrap();
        std::fs::write(root.join("pkg/gaitwave_bg.wasm"), b"\0asm\x01\0\0\0").unwrap();
        std::fs::write(root.join("pkg/gaitwave.js"), "export {};").unwrap();
        std::fs::write(root.join("pkg/index.html"), "pkg index").unwrap();
        std::fs::copy(
            crate::tools::repo_root().join("www/_headers"),
            root.join("_headers"),
        )
        .unwrap();
        let served = root.clone();
        std::thread::spawn(move || serve_within(listener, served, true, limits));
        site
    }

    /// Sends `raw` as it is on a new connection and returns (status line, headers, body).
    fn raw_request(addr: SocketAddr, raw: &[u8]) -> (String, String, Vec<u8>) {
        let mut stream = TcpStream::connect(addr).unwrap();
        stream.write_all(raw).unwrap();
        read_response(&mut stream)
    }

    /// Reads one response to the end of the connection: (status line, headers, body).
    fn read_response(stream: &mut TcpStream) -> (String, String, Vec<u8>) {
        let mut raw = Vec::new();
        stream.read_to_end(&mut raw).unwrap();
        let split = raw.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
        let head = String::from_utf8(raw[..split].to_vec()).unwrap();
        let (status, headers) = head.split_once("\r\n").unwrap();
        (
            status.to_string(),
            headers.to_string(),
            raw[split + 4..].to_vec(),
        )
    }

    /// Sends one raw request and returns (status line, headers, body).
    fn request(addr: SocketAddr, method: &str, target: &str) -> (String, String, Vec<u8>) {
        request_with(addr, method, target, "")
    }

    /// [`request`] with more header lines (each ending in `\r\n`).
    fn request_with(
        addr: SocketAddr,
        method: &str,
        target: &str,
        more: &str,
    ) -> (String, String, Vec<u8>) {
        let mut stream = TcpStream::connect(addr).unwrap();
        write!(
            stream,
            "{method} {target} HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n{more}\r\n"
        )
        .unwrap();
        read_response(&mut stream)
    }

    /// A reader that counts the bytes read from it.
    struct Counted<R> {
        inner: R,
        read: std::rc::Rc<std::cell::Cell<usize>>,
    }

    impl<R: Read> Read for Counted<R> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let n = self.inner.read(buf)?;
            self.read.set(self.read.get() + n);
            Ok(n)
        }
    }

    /// An endless input: `start`, then `line` over and over; read through a BufReader, with
    /// the count of the bytes taken from it.
    fn endless(
        start: &[u8],
        line: &[u8],
    ) -> (
        BufReader<Counted<IterRead>>,
        std::rc::Rc<std::cell::Cell<usize>>,
    ) {
        let read = std::rc::Rc::new(std::cell::Cell::new(0));
        let lines = std::iter::repeat(line.to_vec());
        let bytes = std::iter::once(start.to_vec()).chain(lines).flatten();
        let counted = Counted {
            inner: IterRead(Box::new(bytes)),
            read: std::rc::Rc::clone(&read),
        };
        (BufReader::new(counted), read)
    }

    /// Bytes from an iterator, as a reader.
    struct IterRead(Box<dyn Iterator<Item = u8>>);

    impl Read for IterRead {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let mut n = 0;
            for slot in buf.iter_mut() {
                let Some(b) = self.0.next() else { break };
                *slot = b;
                n += 1;
            }
            Ok(n)
        }
    }

    /// The most a head may make the server read: the head's limit, one more line, and what
    /// the BufReader buffers ahead (8 KiB).
    const MOST_READ: usize = LIMITS.head + LIMITS.line + 8 * 1024;

    fn refusal(result: std::result::Result<Head, Unread>) -> u16 {
        match result {
            Err(Unread::Refused(status, _)) => status,
            other => panic!("not refused: {other:?}"),
        }
    }

    #[test]
    fn an_endless_line_is_refused_having_read_no_more_than_its_limit() {
        let (mut reader, read) = endless(b"GET /", b"a");
        assert_eq!(refusal(read_head(&mut reader, &LIMITS)), 414);
        assert!(read.get() <= LIMITS.line + 8 * 1024, "read {}", read.get());
        let (mut reader, read) = endless(b"GET / HTTP/1.1\r\nX-Long: ", b"b");
        assert_eq!(refusal(read_head(&mut reader, &LIMITS)), 431);
        assert!(read.get() <= MOST_READ, "read {}", read.get());
    }

    #[test]
    fn endless_headers_are_refused_having_read_no_more_than_the_limit() {
        let (mut reader, read) = endless(b"GET / HTTP/1.1\r\n", b"X-A: b\r\n");
        assert_eq!(refusal(read_head(&mut reader, &LIMITS)), 431);
        assert!(read.get() <= MOST_READ, "read {}", read.get());
        // Headers of 4 KiB each, under the line limit: the head's 64 KiB stop them.
        let line = format!("X-B: {}\r\n", "c".repeat(4000));
        let (mut reader, read) = endless(b"GET / HTTP/1.1\r\n", line.as_bytes());
        assert_eq!(refusal(read_head(&mut reader, &LIMITS)), 431);
        assert!(read.get() <= MOST_READ, "read {}", read.get());
    }

    #[test]
    fn a_head_is_read_to_its_empty_line() {
        let text =
            "GET /a?b HTTP/1.1\r\nHost: x\r\nAccept-Encoding: br\r\nConnection: Close\r\n\r\nnext";
        let mut reader = BufReader::new(text.as_bytes());
        let head = read_head(&mut reader, &LIMITS).unwrap();
        assert_eq!(
            head,
            Head {
                method: "GET".into(),
                target: "/a?b".into(),
                version: "HTTP/1.1".into(),
                accept_encoding: "br".into(),
                connection: "close".into(),
            }
        );
        let mut rest = String::new();
        reader.read_to_string(&mut rest).unwrap();
        assert_eq!(rest, "next");
        // A head cut short is a closed connection, not a request.
        let mut reader = BufReader::new(&b"GET / HTTP/1.1\r\nHost: x\r\n"[..]);
        assert!(matches!(
            read_head(&mut reader, &LIMITS),
            Err(Unread::Closed)
        ));
    }

    /// The process's resident memory, in bytes (Linux); None elsewhere.
    fn resident() -> Option<usize> {
        let status = std::fs::read_to_string("/proc/self/status").ok()?;
        let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
        let kb: usize = line.split_whitespace().nth(1)?.parse().ok()?;
        Some(kb * 1024)
    }

    #[test]
    fn a_long_request_line_gets_414_and_a_long_header_431() {
        let site = site("long");
        for (start, want) in [
            ("GET /", "HTTP/1.1 414 URI Too Long"),
            (
                "GET / HTTP/1.1\r\nX-Long: ",
                "HTTP/1.1 431 Request Header Fields Too Large",
            ),
        ] {
            let mut stream = TcpStream::connect(site.addr).unwrap();
            let mut writer = stream.try_clone().unwrap();
            // 1 MiB without a line end, written beside the read (the server stops reading).
            let sending = std::thread::spawn(move || {
                let chunk = [b'a'; 64 * 1024];
                let _ = writer.write_all(start.as_bytes());
                for _ in 0..16 {
                    if writer.write_all(&chunk).is_err() {
                        break;
                    }
                }
            });
            let (status, headers, _) = read_response(&mut stream);
            assert_eq!(status, want);
            assert!(headers.contains("Connection: close"), "{headers}");
            sending.join().unwrap();
        }
        // The server still serves.
        let (status, _, body) = request(site.addr, "GET", "/");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert_eq!(body, b"<title>Gaitwave</title>");
    }

    #[test]
    fn a_256_mb_header_line_does_not_grow_the_server() {
        let site = site("memory");
        let before = resident();
        let mut stream = TcpStream::connect(site.addr).unwrap();
        let mut writer = stream.try_clone().unwrap();
        let sending = std::thread::spawn(move || {
            let chunk = [b'a'; 64 * 1024];
            let _ = writer.write_all(b"GET / HTTP/1.1\r\nX-Long: ");
            let mut sent = 0;
            for _ in 0..4096 {
                match writer.write_all(&chunk) {
                    Ok(()) => sent += chunk.len(),
                    Err(_) => break,
                }
            }
            sent
        });
        // The answer may be lost to a reset once the server stops reading; the memory is what counts.
        let mut raw = Vec::new();
        let _ = stream.read_to_end(&mut raw);
        let sent = sending.join().unwrap();
        assert!(
            sent < 64 * 1024 * 1024,
            "the server read {sent} bytes of one header"
        );
        if let (Some(before), Some(after)) = (before, resident()) {
            let grown = after.saturating_sub(before);
            assert!(grown < 16 * 1024 * 1024, "grew by {grown} bytes");
        }
        let (status, _, _) = request(site.addr, "GET", "/");
        assert_eq!(status, "HTTP/1.1 200 OK");
    }

    #[test]
    fn too_many_headers_are_refused_and_a_normal_request_still_served() {
        let site = site("headercount");
        let headers = |n: usize| (0..n).map(|i| format!("X-{i}: v\r\n")).collect::<String>();
        // Host and Connection are two of the hundred.
        let (status, _, _) = request_with(site.addr, "GET", "/", &headers(98));
        assert_eq!(status, "HTTP/1.1 200 OK");
        let (status, headers_sent, _) = request_with(site.addr, "GET", "/", &headers(99));
        assert_eq!(status, "HTTP/1.1 431 Request Header Fields Too Large");
        assert!(headers_sent.contains("Connection: close"));
        let (status, _, body) = request(site.addr, "GET", "/index.html");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert_eq!(body, b"<title>Gaitwave</title>");
    }

    #[test]
    fn malformed_heads_get_400() {
        let site = site("malformed");
        for raw in [
            &b"GARBAGE\r\n\r\n"[..],
            b"\r\n\r\n",
            b"GET / HTTP/1.1 extra\r\n\r\n",
            b"GET / SPDY/3\r\n\r\n",
            b"GET /\xff HTTP/1.1\r\n\r\n",
            b"GET / HTTP/1.1\r\nno colon here\r\n\r\n",
        ] {
            let (status, _, _) = raw_request(site.addr, raw);
            assert_eq!(
                status,
                "HTTP/1.1 400 Bad Request",
                "{}",
                String::from_utf8_lossy(raw)
            );
        }
        // A header value that is not UTF-8 is no reason to refuse.
        let (status, _, _) = raw_request(
            site.addr,
            b"GET / HTTP/1.1\r\nX-A: \xe9\r\nConnection: close\r\n\r\n",
        );
        assert_eq!(status, "HTTP/1.1 200 OK");
    }

    /// Limits with short times, for the tests of time.
    const QUICK: Limits = Limits {
        idle: Duration::from_millis(300),
        head_time: Duration::from_millis(500),
        ..LIMITS
    };

    #[test]
    fn a_head_sent_a_byte_at_a_time_is_cut_off_with_408() {
        let site = site_within("trickle", QUICK);
        let mut stream = TcpStream::connect(site.addr).unwrap();
        let mut writer = stream.try_clone().unwrap();
        // A header byte every 50 ms: each read has something, the head never ends.
        let started = Instant::now();
        let sending = std::thread::spawn(move || {
            let _ = writer.write_all(b"GET / HTTP/1.1\r\nX-Slow: ");
            for _ in 0..100 {
                std::thread::sleep(Duration::from_millis(50));
                if writer.write_all(b"s").is_err() {
                    break;
                }
            }
        });
        let (status, _, _) = read_response(&mut stream);
        let took = started.elapsed();
        assert_eq!(status, "HTTP/1.1 408 Request Timeout");
        assert!(took < Duration::from_secs(3), "took {took:?}");
        sending.join().unwrap();
    }

    #[test]
    fn an_idle_connection_is_closed() {
        let site = site_within("idle", QUICK);
        let mut stream = TcpStream::connect(site.addr).unwrap();
        let started = Instant::now();
        let mut raw = Vec::new();
        stream.read_to_end(&mut raw).unwrap();
        assert!(raw.is_empty());
        assert!(started.elapsed() < Duration::from_secs(3));
        // After a request too: the connection kept alive is closed once idle.
        let mut stream = TcpStream::connect(site.addr).unwrap();
        write!(stream, "GET / HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
        let mut raw = Vec::new();
        stream.read_to_end(&mut raw).unwrap();
        assert!(String::from_utf8(raw)
            .unwrap()
            .ends_with("<title>Gaitwave</title>"));
    }

    #[test]
    fn serves_index_wasm_and_modules_with_their_types() {
        let site = site("types");
        let addr = site.addr;
        let (status, headers, body) = request(addr, "GET", "/");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(headers.contains("Content-Type: text/html; charset=utf-8"));
        assert_eq!(body, b"<title>Gaitwave</title>");

        let (status, headers, body) = request(addr, "GET", "/pkg/gaitwave_bg.wasm");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(headers.contains("Content-Type: application/wasm"));
        assert_eq!(body, b"\0asm\x01\0\0\0");

        let (_, headers, _) = request(addr, "GET", "/pkg/gaitwave.js?cache=1");
        assert!(headers.contains("Content-Type: text/javascript"));

        let (_, _, body) = request(addr, "GET", "/pkg/");
        assert_eq!(body, b"pkg index");
    }

    #[test]
    fn sends_a_fresh_precompressed_copy_the_client_accepts() {
        let site = site("encodings");
        let addr = site.addr;
        let pkg = site.root.join("pkg");
        std::fs::write(pkg.join("gaitwave_bg.wasm.br"), b"brotli bytes").unwrap();
        std::fs::write(pkg.join("gaitwave_bg.wasm.gz"), b"gzip bytes").unwrap();
        let wasm = "/pkg/gaitwave_bg.wasm";
        let both = "Accept-Encoding: gzip, deflate, br\r\n";
        let (_, headers, body) = request_with(addr, "GET", wasm, both);
        assert_eq!(body, b"brotli bytes");
        assert!(headers.contains("Content-Encoding: br\r\n"), "{headers}");
        assert!(
            headers.contains("Content-Type: application/wasm"),
            "{headers}"
        );
        assert!(headers.contains("Vary: Accept-Encoding"), "{headers}");
        assert!(headers.contains("Content-Length: 12"), "{headers}");
        let gzip_only = "Accept-Encoding: gzip;q=1.0, br;q=0\r\n";
        let (_, headers, body) = request_with(addr, "GET", wasm, gzip_only);
        assert_eq!(body, b"gzip bytes");
        assert!(headers.contains("Content-Encoding: gzip\r\n"), "{headers}");
        // No Accept-Encoding: the file itself, still marked as varying.
        let (_, headers, body) = request(addr, "GET", wasm);
        assert_eq!(body, b"\0asm\x01\0\0\0");
        assert!(!headers.contains("Content-Encoding"), "{headers}");
        assert!(headers.contains("Vary: Accept-Encoding"), "{headers}");
        // A file without copies does not vary.
        let (_, headers, _) = request_with(addr, "GET", "/pkg/gaitwave.js", both);
        assert!(!headers.contains("Content-Encoding") && !headers.contains("Vary"));
        // A copy older than its file (a rebuild without copies) is never sent.
        std::thread::sleep(Duration::from_millis(20));
        std::fs::write(pkg.join("gaitwave_bg.wasm"), b"\0asm\x01\0\0\0new").unwrap();
        let (_, headers, body) = request_with(addr, "GET", wasm, both);
        assert_eq!(body, b"\0asm\x01\0\0\0new");
        assert!(!headers.contains("Content-Encoding"), "{headers}");
    }

    #[test]
    fn accept_encoding_lists_are_read() {
        assert!(accepts("gzip, deflate, br, zstd", "br"));
        assert!(accepts("GZIP", "gzip"));
        assert!(accepts("*", "br"));
        assert!(!accepts("br;q=0, gzip", "br"));
        assert!(!accepts("", "gzip"));
        assert!(!accepts("identity", "gzip"));
    }

    #[test]
    fn head_sends_the_length_but_no_body() {
        let site = site("head");
        let addr = site.addr;
        let (status, headers, body) = request(addr, "HEAD", "/index.html");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(headers.contains("Content-Length: 23"));
        assert!(body.is_empty());
    }

    #[test]
    fn keeps_a_connection_open_until_the_client_closes_it() {
        let site = site("keepalive");
        let mut stream = TcpStream::connect(site.addr).unwrap();
        // Two requests on one connection: the first keeps it open, the second closes it.
        write!(
            stream,
            "GET /index.html HTTP/1.1\r\nHost: localhost\r\n\r\n"
        )
        .unwrap();
        write!(
            stream,
            "GET /pkg/gaitwave.js HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        let mut raw = Vec::new();
        stream.read_to_end(&mut raw).unwrap();
        let text = String::from_utf8(raw).unwrap();
        let (first, second) = text.split_once("<title>Gaitwave</title>").unwrap();
        assert!(first.starts_with("HTTP/1.1 200 OK\r\n"));
        assert!(first.contains("Connection: keep-alive\r\n"));
        assert!(first.contains("Content-Length: 23\r\n"));
        assert!(second.starts_with("HTTP/1.1 200 OK\r\n"));
        assert!(second.contains("Connection: close\r\n"));
        assert!(second.ends_with("\r\n\r\nexport {};"));
    }

    #[test]
    fn http_1_0_closes_unless_asked_to_keep_alive() {
        let site = site("http10");
        let mut stream = TcpStream::connect(site.addr).unwrap();
        write!(stream, "GET /index.html HTTP/1.0\r\n\r\n").unwrap();
        let mut raw = Vec::new();
        stream.read_to_end(&mut raw).unwrap();
        let text = String::from_utf8(raw).unwrap();
        assert!(text.contains("Connection: close\r\n"));
        assert!(text.ends_with("<title>Gaitwave</title>"));
    }

    #[test]
    fn refuses_traversal_missing_files_and_other_methods() {
        let site = site("refuse");
        let addr = site.addr;
        for target in ["/../Cargo.toml", "/pkg/../../x", "/%2e%2e/x", "/a\\..\\b"] {
            let (status, _, _) = request(addr, "GET", target);
            assert_eq!(status, "HTTP/1.1 403 Forbidden", "{target}");
        }
        let (status, _, _) = request(addr, "GET", "/missing.js");
        assert_eq!(status, "HTTP/1.1 404 Not Found");
        let (status, _, _) = request(addr, "GET", "/bad%zz");
        assert_eq!(status, "HTTP/1.1 400 Bad Request");
        let (status, headers, _) = request(addr, "POST", "/");
        assert_eq!(status, "HTTP/1.1 405 Method Not Allowed");
        assert!(headers.contains("Allow: GET, HEAD"));
    }

    #[test]
    fn content_types_by_extension() {
        for (name, want) in [
            ("a.mjs", "text/javascript; charset=utf-8"),
            ("a.CSS", "text/css; charset=utf-8"),
            ("a.json", "application/json"),
            ("a.csv", "text/csv; charset=utf-8"),
            ("a.svg", "image/svg+xml"),
            ("a.png", "image/png"),
            ("a.txt", "text/plain; charset=utf-8"),
            ("a.md", "text/markdown; charset=utf-8"),
            ("a.bvh", "application/octet-stream"),
        ] {
            assert_eq!(content_type(Path::new(name)), want, "{name}");
        }
    }

    #[test]
    fn sends_the_security_headers_of_www_headers() {
        let site = site("headers");
        for target in ["/", "/pkg/gaitwave.js", "/missing"] {
            let (_, headers, _) = request(site.addr, "GET", target);
            for expected in [
                "X-Content-Type-Options: nosniff",
                "Referrer-Policy: no-referrer",
                "Cross-Origin-Opener-Policy: same-origin",
                "X-Frame-Options: DENY",
            ] {
                assert!(
                    headers.contains(expected),
                    "{target}: no {expected} in {headers}"
                );
            }
            let csp = headers
                .lines()
                .find_map(|l| l.strip_prefix("Content-Security-Policy: "))
                .unwrap_or_else(|| panic!("{target}: no CSP in {headers}"));
            assert!(csp.contains("frame-ancestors 'none'") && csp.contains("worker-src 'self'"));
        }
    }

    /// The header's policy is the page's meta policy plus what only a header can carry, so
    /// the two cannot drift apart.
    #[test]
    fn header_policy_is_the_meta_policy_plus_frame_ancestors() {
        let www = crate::tools::repo_root().join("www");
        let headers = site_headers(&www);
        let csp = &headers
            .iter()
            .find(|(n, _)| n == "Content-Security-Policy")
            .expect("www/_headers has a CSP")
            .1;
        let html = std::fs::read_to_string(www.join("index.html")).unwrap();
        let meta = html
            .split("http-equiv=\"Content-Security-Policy\" content=\"")
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .expect("index.html has a CSP meta tag");
        assert_eq!(csp, &format!("{meta}; frame-ancestors 'none'"));
    }

    #[test]
    fn without_a_headers_file_only_nosniff() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        assert_eq!(
            site_headers(&dir),
            vec![("X-Content-Type-Options".to_owned(), "nosniff".to_owned())]
        );
    }
}
