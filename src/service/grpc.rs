//! The gRPC front end: `hmdposer.v1.PoseTracker` on tonic. Each `Track` stream is one session
//! (`TrackMany` streams are the relay's); decoding happens here, everything else in the store.

use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;

use futures_util::Stream;
use tokio::net::TcpListener;
use tokio::sync::mpsc;
use tonic::transport::server::TcpIncoming;
use tonic::{Request, Response, Status, Streaming};

use crate::protocol::proto as pb;
use crate::protocol::proto::pose_tracker_server::{PoseTracker, PoseTrackerServer};
use crate::protocol::{
    self, Closing, Inbound, ModelInfo, Outbound, ServiceError, MAX_CLIENT_MESSAGE_BYTES,
};
use crate::service::relay;
use crate::service::store::{SessionGuard, SessionId, StoreHandle, OUTBOUND_CAPACITY};
use crate::service::Readiness;

/// The name clients and health checks know the service by.
const SERVICE_NAME: &str = "hmdposer.v1.PoseTracker";

/// The gRPC server on `listener`: the tracker, the standard health service (following
/// readiness) and server reflection, until `shutdown` completes.
pub fn server(
    tracker: TrackerService,
    listener: TcpListener,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<impl Future<Output = Result<(), tonic::transport::Error>> + Send> {
    let (health, health_service) = tonic_health::server::health_reporter();
    let mut ready_changes = tracker.readiness.subscribe();
    tokio::spawn(async move {
        loop {
            let status = if *ready_changes.borrow_and_update() {
                tonic_health::ServingStatus::Serving
            } else {
                tonic_health::ServingStatus::NotServing
            };
            health.set_service_status("", status).await;
            health.set_service_status(SERVICE_NAME, status).await;
            if ready_changes.changed().await.is_err() {
                return;
            }
        }
    });
    // Both reflection versions: grpcurl asks v1 first, ghz and older tools only v1alpha.
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(pb::FILE_DESCRIPTOR_SET)
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let reflection_error = |e| std::io::Error::other(format!("reflection descriptors: {e}"));
    let reflection_v1 = reflection().build_v1().map_err(reflection_error)?;
    let reflection_v1alpha = reflection().build_v1alpha().map_err(reflection_error)?;
    Ok(tonic::transport::Server::builder()
        .add_service(health_service)
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
        .add_service(
            PoseTrackerServer::new(tracker).max_decoding_message_size(MAX_CLIENT_MESSAGE_BYTES),
        )
        .serve_with_incoming_shutdown(
            TcpIncoming::from(listener).with_nodelay(Some(true)),
            shutdown,
        ))
}

pub struct TrackerService {
    store: StoreHandle,
    model_info: Arc<ModelInfo>,
    readiness: Arc<Readiness>,
}

impl TrackerService {
    pub fn new(store: StoreHandle, model_info: Arc<ModelInfo>, readiness: Arc<Readiness>) -> Self {
        TrackerService {
            store,
            model_info,
            readiness,
        }
    }
}

type ServerStream = Pin<Box<dyn Stream<Item = Result<pb::ServerMessage, Status>> + Send>>;

#[tonic::async_trait]
impl PoseTracker for TrackerService {
    type TrackStream = ServerStream;
    type TrackManyStream = relay::RelayStream;

    async fn track(
        &self,
        request: Request<Streaming<pb::ClientMessage>>,
    ) -> Result<Response<Self::TrackStream>, Status> {
        let mut inbound = request.into_inner();
        let first = inbound
            .message()
            .await?
            .ok_or_else(|| Status::invalid_argument("the stream ended before start"))?;
        let params = match protocol::inbound_from_proto(first) {
            Ok(Inbound::Start(params)) => params,
            Ok(_) => {
                let error = ServiceError::invalid_message("the first message must be start");
                return Err(error.to_status());
            }
            Err(error) => return Err(error.to_status()),
        };
        let (out, outbound) = mpsc::channel(OUTBOUND_CAPACITY);
        let id = self
            .store
            .open(params, out)
            .await
            .map_err(|e| e.to_status())?;
        let guard = self.store.guard(id);
        tokio::spawn(read_client(self.store.clone(), id, inbound));
        Ok(Response::new(Box::pin(server_stream(outbound, guard))))
    }

    async fn track_many(
        &self,
        request: Request<Streaming<pb::RelayClientMessage>>,
    ) -> Result<Response<Self::TrackManyStream>, Status> {
        let stream = relay::serve(
            self.store.clone(),
            Arc::clone(&self.readiness),
            request.into_inner(),
        );
        Ok(Response::new(stream))
    }

    async fn get_model_info(
        &self,
        _request: Request<pb::GetModelInfoRequest>,
    ) -> Result<Response<pb::ModelInfo>, Status> {
        Ok(Response::new(protocol::model_info_to_proto(
            &self.model_info,
        )))
    }
}

/// Forwards the client's messages; a half-close ends the session like `End`, a broken stream
/// frees it.
async fn read_client(store: StoreHandle, id: SessionId, mut inbound: Streaming<pb::ClientMessage>) {
    loop {
        match inbound.message().await {
            Ok(Some(message)) => {
                let message = protocol::inbound_from_proto(message);
                let ended = matches!(message, Ok(Inbound::End));
                store.forward(id, message).await;
                if ended {
                    return;
                }
            }
            Ok(None) => return store.forward(id, Ok(Inbound::End)).await,
            Err(status) => {
                tracing::debug!(session = %id, %status, "client stream broke");
                return store.disconnected(id);
            }
        }
    }
}

/// The session's outbound messages as the response stream. It holds the session guard, so
/// tonic dropping the stream (the client went away) frees the session.
fn server_stream(
    outbound: mpsc::Receiver<Outbound>,
    guard: SessionGuard,
) -> impl Stream<Item = Result<pb::ServerMessage, Status>> + Send {
    futures_util::stream::unfold(Some((outbound, guard)), |open| async move {
        let (mut outbound, guard) = open?;
        match outbound.recv().await? {
            Outbound::Close(Closing::Error(error)) => Some((Err(error.to_status()), None)),
            Outbound::Close(_) => None,
            message => {
                let encoded =
                    protocol::outbound_to_proto(&message).expect("only Close has no message");
                Some((Ok(encoded), Some((outbound, guard))))
            }
        }
    })
}
