//! A small static file server for `cargo xtask serve`, on the standard library alone.
//!
//! It exists so that serving the page needs nothing beyond the Rust toolchain (no Python, no
//! npm package). It answers GET and HEAD for files under one directory, with the Content-Type
//! browsers insist on (`application/wasm` for `WebAssembly.instantiateStreaming`, a JavaScript
//! type for ES modules). It is for local development: loopback only, one thread per
//! connection, no caching, `Connection: close`.

use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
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
    serve_on(listener, root.to_path_buf());
    Ok(())
}

/// Serves `root` on an already bound listener until the process ends.
pub fn serve_on(listener: TcpListener, root: PathBuf) {
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        let root = root.clone();
        // A thread per connection: browsers open several at once, and one slow or idle
        // connection must not hold up the others.
        std::thread::spawn(move || {
            if let Err(e) = handle(stream, &root) {
                eprintln!("serve: {e}");
            }
        });
    }
}

/// An HTTP response: status code, reason, Content-Type and body.
struct Response {
    status: u16,
    reason: &'static str,
    content_type: &'static str,
    body: Vec<u8>,
}

impl Response {
    fn error(status: u16, reason: &'static str) -> Self {
        Response {
            status,
            reason,
            content_type: "text/plain; charset=utf-8",
            body: format!("{status} {reason}\n").into_bytes(),
        }
    }
}

/// Reads one request from `stream` and writes one response.
fn handle(stream: TcpStream, root: &Path) -> std::io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    let mut reader = BufReader::new(stream.try_clone()?);
    let mut request_line = String::new();
    reader.read_line(&mut request_line)?;
    // The headers are not needed, but a client may wait until they have been read.
    let mut header = String::new();
    while reader.read_line(&mut header)? > 0 && header != "\r\n" && header != "\n" {
        header.clear();
    }
    let mut parts = request_line.split_whitespace();
    let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let response = match method {
        "GET" | "HEAD" => respond(root, target),
        _ => Response::error(405, "Method Not Allowed"),
    };
    println!("serve: {method} {target} {}", response.status);
    write_response(stream, &response, method == "HEAD")
}

/// Writes the status line, the headers and (unless HEAD) the body.
fn write_response(
    mut stream: TcpStream,
    response: &Response,
    head_only: bool,
) -> std::io::Result<()> {
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n",
        response.status,
        response.reason,
        response.content_type,
        response.body.len()
    );
    if response.status == 405 {
        head.push_str("Allow: GET, HEAD\r\n");
    }
    head.push_str("\r\n");
    stream.write_all(head.as_bytes())?;
    if !head_only {
        stream.write_all(&response.body)?;
    }
    stream.flush()
}

/// The response to a GET of `target` (a request target such as `/pkg/gaitwave.js?v=2`).
fn respond(root: &Path, target: &str) -> Response {
    let path = match resolve(root, target) {
        Ok(path) => path,
        Err(response) => return response,
    };
    match std::fs::read(&path) {
        Ok(body) => Response {
            status: 200,
            reason: "OK",
            content_type: content_type(&path),
            body,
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
        let served = root.clone();
        std::thread::spawn(move || serve_on(listener, served));
        site
    }

    /// Sends one raw request and returns (status line, headers, body).
    fn request(addr: SocketAddr, method: &str, target: &str) -> (String, String, Vec<u8>) {
        let mut stream = TcpStream::connect(addr).unwrap();
        write!(
            stream,
            "{method} {target} HTTP/1.1\r\nHost: localhost\r\n\r\n"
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
    fn head_sends_the_length_but_no_body() {
        let site = site("head");
        let addr = site.addr;
        let (status, headers, body) = request(addr, "HEAD", "/index.html");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(headers.contains("Content-Length: 23"));
        assert!(body.is_empty());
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
}
