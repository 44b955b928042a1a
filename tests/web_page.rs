//! The avatar page the server embeds (web/dist): served at `/` with its content types, cache
//! headers, ETags and content security policy; `--no-web-page` hides it. The page itself runs
//! in a browser in web/test/browser.test.js (`.ci/run`).

use std::collections::HashMap;
use std::net::SocketAddr;

use tokio::io::{AsyncReadExt, AsyncWriteExt};

use crate::server_support::{config, limits, TestServer};

struct Answer {
    status: u16,
    headers: HashMap<String, String>,
    body: Vec<u8>,
}

/// GET `path` with extra header lines; the whole response.
async fn get(addr: SocketAddr, path: &str, extra: &str) -> Answer {
    let mut stream = tokio::net::TcpStream::connect(addr).await.unwrap();
    let request = format!("GET {path} HTTP/1.0\r\nHost: {addr}\r\n{extra}\r\n");
    stream.write_all(request.as_bytes()).await.unwrap();
    let mut bytes = Vec::new();
    stream.read_to_end(&mut bytes).await.unwrap();
    let split = bytes.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
    let head = String::from_utf8(bytes[..split].to_vec()).unwrap();
    let mut lines = head.lines();
    let status = lines
        .next()
        .unwrap()
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let headers = lines
        .filter_map(|line| line.split_once(':'))
        .map(|(k, v)| (k.trim().to_ascii_lowercase(), v.trim().to_owned()))
        .collect();
    Answer {
        status,
        headers,
        body: bytes[split + 4..].to_vec(),
    }
}

#[tokio::test]
async fn the_page_and_its_assets_are_served_with_their_headers() {
    let server = TestServer::start(limits()).await;
    let page = get(server.http, "/", "").await;
    assert_eq!(page.status, 200);
    assert_eq!(page.headers["content-type"], "text/html; charset=utf-8");
    assert_eq!(page.headers["cache-control"], "no-cache");
    assert_eq!(page.headers["x-content-type-options"], "nosniff");
    let csp = &page.headers["content-security-policy"];
    for rule in [
        "default-src 'none'",
        "script-src 'self'",
        "connect-src 'self'",
        "frame-ancestors 'none'",
    ] {
        assert!(csp.contains(rule), "CSP {csp:?} lacks {rule:?}");
    }
    assert!(!csp.contains("unsafe-inline") && !csp.contains("unsafe-eval"));
    let html = String::from_utf8(page.body).unwrap();
    let script = html
        .split('"')
        .find(|part| part.starts_with("/assets/app-") && part.ends_with(".js"))
        .expect("index.html loads its bundled script");

    let js = get(server.http, script, "").await;
    assert_eq!(js.status, 200);
    assert_eq!(js.headers["content-type"], "text/javascript; charset=utf-8");
    assert_eq!(
        js.headers["cache-control"],
        "public, max-age=31536000, immutable"
    );
    assert!(
        js.body.len() > 10_000,
        "the bundle (three.js and the client) is embedded"
    );
    assert_eq!(
        js.headers["content-length"].parse::<usize>().unwrap(),
        js.body.len()
    );

    // A browser revalidating index.html with its ETag gets 304 and no body.
    let etag = &page.headers["etag"];
    let again = get(server.http, "/", &format!("If-None-Match: {etag}\r\n")).await;
    assert_eq!(again.status, 304);
    assert!(again.body.is_empty());
    let changed = get(server.http, "/", "If-None-Match: \"other\"\r\n").await;
    assert_eq!(changed.status, 200);

    assert_eq!(get(server.http, "/assets/nothing.js", "").await.status, 404);
    assert_eq!(
        get(server.http, "/assets/../Cargo.toml", "").await.status,
        404
    );
    server.stop().await;
}

#[tokio::test]
async fn no_web_page_hides_it_and_keeps_the_api() {
    let mut config = config(limits());
    config.web_page = false;
    let server = TestServer::start_config(config).await;
    assert_eq!(get(server.http, "/", "").await.status, 404);
    assert_eq!(get(server.http, "/v1/model", "").await.status, 200);
    server.stop().await;
}
