//! Accepting connections on either port: a per-address connection limit, back-off when accept
//! fails, and with TLS the handshake, bounded in time and off the accept loop.

use std::collections::HashMap;
use std::io;
use std::net::{IpAddr, SocketAddr};
use std::pin::Pin;
use std::sync::{Arc, Mutex};
use std::task::{Context, Poll};
use std::time::Duration;

use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

use crate::service::metrics::{ConnectionRefusal, Metrics};
use crate::service::tls::{Alpn, Tls};

/// How one port admits connections.
#[derive(Clone)]
pub struct Admission {
    /// The port's name in metrics and logs ("grpc", "http").
    pub port: &'static str,
    /// Most open connections from one IP address.
    pub max_per_ip: usize,
    /// With TLS: a client must finish its handshake within `handshake_timeout`.
    pub tls: Option<(Arc<Tls>, Alpn)>,
    pub handshake_timeout: Duration,
    pub metrics: Arc<Metrics>,
}

impl Admission {
    fn refused(&self, reason: &'static str) {
        let labels = ConnectionRefusal {
            port: self.port,
            reason,
        };
        self.metrics
            .connections_refused
            .get_or_create(&labels)
            .inc();
    }
}

/// An admitted connection, plain or TLS; it holds its address's slot until dropped.
pub struct Conn {
    io: Io,
    peer: SocketAddr,
    local: Option<SocketAddr>,
    _slot: IpSlot,
}

enum Io {
    Plain(TcpStream),
    Tls(Box<tokio_rustls::server::TlsStream<TcpStream>>),
}

impl Conn {
    pub fn peer(&self) -> SocketAddr {
        self.peer
    }
}

/// Admitted connections of `listener`, in the order they become usable. The listener closes
/// when the stream is dropped.
pub fn incoming(listener: TcpListener, admission: Admission) -> ReceiverStream<io::Result<Conn>> {
    let (ready, incoming) = mpsc::channel(64);
    tokio::spawn(accept_loop(listener, admission, ready));
    ReceiverStream::new(incoming)
}

async fn accept_loop(
    listener: TcpListener,
    admission: Admission,
    ready: mpsc::Sender<io::Result<Conn>>,
) {
    let per_ip = Arc::new(PerIp::default());
    let local = listener.local_addr().ok();
    loop {
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(accepted) => accepted,
                Err(error) => {
                    // Out of file descriptors, usually: back off instead of spinning.
                    tracing::warn!(%error, port = admission.port, "accepting a connection");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            _ = ready.closed() => return,
        };
        let Some(slot) = per_ip.admit(peer.ip(), admission.max_per_ip) else {
            admission.refused("too_many_from_address");
            tracing::debug!(%peer, port = admission.port, "refused: too many from this address");
            continue;
        };
        let _ = stream.set_nodelay(true);
        let Some(tls) = admission.tls.clone() else {
            let conn = Conn {
                io: Io::Plain(stream),
                peer,
                local,
                _slot: slot,
            };
            if ready.send(Ok(conn)).await.is_err() {
                return;
            }
            continue;
        };
        // A handshake waits on the client: never on the accept loop.
        let ready = ready.clone();
        let admission = admission.clone();
        tokio::spawn(async move {
            let (tls, alpn) = tls;
            let handshake = tls.acceptor(alpn).accept(stream);
            let reason = match tokio::time::timeout(admission.handshake_timeout, handshake).await {
                Ok(Ok(stream)) => {
                    let conn = Conn {
                        io: Io::Tls(Box::new(stream)),
                        peer,
                        local,
                        _slot: slot,
                    };
                    let _ = ready.send(Ok(conn)).await;
                    return;
                }
                Ok(Err(error)) => {
                    tracing::debug!(%peer, %error, port = admission.port, "TLS handshake failed");
                    "tls_handshake_failed"
                }
                Err(_) => "tls_handshake_timeout",
            };
            admission.refused(reason);
        });
    }
}

/// Open connections per client address, released by each connection's slot.
#[derive(Default)]
struct PerIp(Mutex<HashMap<IpAddr, usize>>);

struct IpSlot {
    table: Arc<PerIp>,
    ip: IpAddr,
}

impl PerIp {
    fn admit(self: &Arc<Self>, ip: IpAddr, max: usize) -> Option<IpSlot> {
        let mut table = self.0.lock().unwrap_or_else(|e| e.into_inner());
        let open = table.entry(ip).or_insert(0);
        if *open >= max {
            return None;
        }
        *open += 1;
        Some(IpSlot {
            table: Arc::clone(self),
            ip,
        })
    }
}

impl Drop for IpSlot {
    fn drop(&mut self) {
        let mut table = self.table.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(open) = table.get_mut(&self.ip) {
            *open -= 1;
            if *open == 0 {
                table.remove(&self.ip);
            }
        }
    }
}

impl AsyncRead for Conn {
    fn poll_read(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        match &mut self.get_mut().io {
            Io::Plain(stream) => Pin::new(stream).poll_read(cx, buf),
            Io::Tls(stream) => Pin::new(stream.as_mut()).poll_read(cx, buf),
        }
    }
}

impl AsyncWrite for Conn {
    fn poll_write(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        match &mut self.get_mut().io {
            Io::Plain(stream) => Pin::new(stream).poll_write(cx, buf),
            Io::Tls(stream) => Pin::new(stream.as_mut()).poll_write(cx, buf),
        }
    }

    fn poll_write_vectored(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        match &mut self.get_mut().io {
            Io::Plain(stream) => Pin::new(stream).poll_write_vectored(cx, bufs),
            Io::Tls(stream) => Pin::new(stream.as_mut()).poll_write_vectored(cx, bufs),
        }
    }

    fn is_write_vectored(&self) -> bool {
        match &self.io {
            Io::Plain(stream) => stream.is_write_vectored(),
            Io::Tls(stream) => stream.is_write_vectored(),
        }
    }

    fn poll_flush(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        match &mut self.get_mut().io {
            Io::Plain(stream) => Pin::new(stream).poll_flush(cx),
            Io::Tls(stream) => Pin::new(stream.as_mut()).poll_flush(cx),
        }
    }

    fn poll_shutdown(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        match &mut self.get_mut().io {
            Io::Plain(stream) => Pin::new(stream).poll_shutdown(cx),
            Io::Tls(stream) => Pin::new(stream.as_mut()).poll_shutdown(cx),
        }
    }
}

impl tonic::transport::server::Connected for Conn {
    type ConnectInfo = tonic::transport::server::TcpConnectInfo;

    fn connect_info(&self) -> Self::ConnectInfo {
        tonic::transport::server::TcpConnectInfo {
            local_addr: self.local,
            remote_addr: Some(self.peer),
        }
    }
}
