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

use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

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
    let headers = Arc::new(site_headers(&root));
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        let root = root.clone();
        let headers = Arc::clone(&headers);
        // A thread per connection: browsers open several at once, and one slow or idle
        // connection must not hold up the others.
        std::thread::spawn(move || {
            if let Err(e) = handle(stream, &root, &headers, log) {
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

/// How long a kept-alive connection may sit idle before the server closes it.
const IDLE: Duration = Duration::from_secs(5);

/// Serves the requests of one connection, one after another, until the client closes it, asks
/// for `Connection: close` (or speaks HTTP/1.0 without asking to keep it), or stays idle for
/// [`IDLE`]. Keeping connections open matters for the page: it loads about forty files, and a
/// new connection (and thread) for each one held its last module back by a hundred
/// milliseconds and more on a loaded machine (BENCHMARKS.md, "Targets of issue 16").
fn handle(
    stream: TcpStream,
    root: &Path,
    headers: &[(String, String)],
    log: bool,
) -> std::io::Result<()> {
    stream.set_read_timeout(Some(IDLE))?;
    stream.set_nodelay(true)?;
    let mut reader = BufReader::new(stream.try_clone()?);
    loop {
        let mut request_line = String::new();
        match reader.read_line(&mut request_line) {
            // The client closed the connection, or it sat idle: done.
            Ok(0) => return Ok(()),
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) =>
            {
                return Ok(())
            }
            Err(e) => return Err(e),
            Ok(_) => {}
        }
        // Only Accept-Encoding and Connection are needed, but a client may wait until all
        // have been read.
        let mut header = String::new();
        let mut accept_encoding = String::new();
        let mut connection = String::new();
        while reader.read_line(&mut header)? > 0 && header != "\r\n" && header != "\n" {
            if let Some((name, value)) = header.split_once(':') {
                let name = name.trim();
                if name.eq_ignore_ascii_case("accept-encoding") {
                    accept_encoding = value.trim().to_string();
                } else if name.eq_ignore_ascii_case("connection") {
                    connection = value.trim().to_ascii_lowercase();
                }
            }
            header.clear();
        }
        let mut parts = request_line.split_whitespace();
        let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
        let version = parts.next().unwrap_or("");
        let keep_alive = if version == "HTTP/1.1" {
            !connection.split(',').any(|t| t.trim() == "close")
        } else {
            connection.split(',').any(|t| t.trim() == "keep-alive")
        };
        let response = match method {
            "GET" | "HEAD" => respond(root, target, &accept_encoding),
            _ => Response::error(405, "Method Not Allowed"),
        };
        if log {
            println!("serve: {method} {target} {}", response.status);
        }
        // A request this server cannot read (no method) ends the connection too.
        let keep_alive = keep_alive && !method.is_empty();
        write_response(&stream, &response, headers, method == "HEAD", keep_alive)?;
        if !keep_alive {
            return Ok(());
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
        std::thread::spawn(move || serve_on(listener, served, true));
        site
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
