//! The gRPC front end: `hmdposer.v1.PoseTracker` on tonic. Each `Track` stream is one session
//! (`TrackMany` streams are the relay's); decoding happens here, everything else in the store.

use std::pin::Pin;
use std::sync::Arc;

use futures_util::Stream;
use tokio::sync::mpsc;
use tonic::{Request, Response, Status, Streaming};

use crate::service::error::ServiceError;
use crate::service::proto as pb;
use crate::service::proto::pose_tracker_server::PoseTracker;
use crate::service::relay;
use crate::service::store::{SessionGuard, SessionId, StoreHandle, OUTBOUND_CAPACITY};
use crate::service::wire::{self, Closing, Inbound, ModelInfo, Outbound};
use crate::service::Readiness;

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
        let params = match wire::inbound_from_proto(first) {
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
        Ok(Response::new(wire::model_info_to_proto(&self.model_info)))
    }
}

/// Forwards the client's messages; a half-close ends the session like `End`, a broken stream
/// frees it.
async fn read_client(store: StoreHandle, id: SessionId, mut inbound: Streaming<pb::ClientMessage>) {
    loop {
        match inbound.message().await {
            Ok(Some(message)) => {
                let message = wire::inbound_from_proto(message);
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
                let encoded = wire::outbound_to_proto(&message).expect("only Close has no message");
                Some((Ok(encoded), Some((outbound, guard))))
            }
        }
    })
}
