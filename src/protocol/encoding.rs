//! The two encodings of a WebSocket session (JSON text frames, protobuf binary frames), both
//! directions, for the server's socket and the client's alike.

use prost::Message as _;

use super::lenient::Lenient;
use super::proto as pb;
use super::{
    client_message_to_json, client_message_to_proto, inbound_from_json, outbound_to_json,
    outbound_to_proto, server_message_to_json, Inbound, JsonServerMessage, Outbound, ServiceError,
};

crate::named_enum! {
    /// How a WebSocket session's messages are written; its first message decides.
    pub enum Encoding: "encoding" {
        /// Text frames of the JSON mirror (docs/ws-schema.json).
        Json = "json",
        /// Binary frames of the protobuf messages.
        Protobuf = "protobuf",
    }
}

/// One received WebSocket data frame's content, borrowed from the socket's buffer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Payload<'a> {
    Text(&'a str),
    Binary(&'a [u8]),
}

/// One WebSocket data frame to send.
#[derive(Debug, Clone, PartialEq)]
pub enum Encoded {
    Text(String),
    Binary(Vec<u8>),
}

impl Encoded {
    pub fn as_payload(&self) -> Payload<'_> {
        match self {
            Encoded::Text(text) => Payload::Text(text),
            Encoded::Binary(bytes) => Payload::Binary(bytes),
        }
    }
}

impl Encoding {
    /// The encoding a session whose first data frame is `payload` uses.
    pub fn of_first(payload: Payload<'_>) -> Encoding {
        match payload {
            Payload::Text(_) => Encoding::Json,
            Payload::Binary(_) => Encoding::Protobuf,
        }
    }

    /// Decodes a client frame; a frame of the other kind is an invalid message.
    pub fn decode_client(self, payload: Payload<'_>) -> Result<Inbound, ServiceError> {
        match (self, payload) {
            (Encoding::Json, Payload::Text(text)) => inbound_from_json(text),
            (Encoding::Protobuf, Payload::Binary(bytes)) => Lenient::decode(bytes).into_inbound(),
            (Encoding::Json, Payload::Binary(_)) => Err(ServiceError::invalid_message(
                "binary frame on a JSON session (the first message chose text)",
            )),
            (Encoding::Protobuf, Payload::Text(_)) => Err(ServiceError::invalid_message(
                "text frame on a protobuf session (the first message chose binary)",
            )),
        }
    }

    /// Encodes a server message; `Close` has no frame of its own (the socket's close frame
    /// carries it) and yields None.
    pub fn encode_server(self, message: &Outbound) -> Option<Encoded> {
        Some(match self {
            Encoding::Json => {
                let json = outbound_to_json(message)?;
                Encoded::Text(serde_json::to_string(&json).expect("server messages serialise"))
            }
            Encoding::Protobuf => Encoded::Binary(outbound_to_proto(message)?.encode_to_vec()),
        })
    }

    /// Encodes a client message (the client side of the WebSocket transports).
    pub fn encode_client(self, message: Inbound) -> Encoded {
        match self {
            Encoding::Json => Encoded::Text(
                serde_json::to_string(&client_message_to_json(message))
                    .expect("client messages serialise"),
            ),
            Encoding::Protobuf => Encoded::Binary(client_message_to_proto(message).encode_to_vec()),
        }
    }

    /// Decodes a server frame into the JSON mirror (what the client prints, whatever the
    /// transport); None for a frame this build cannot read.
    pub fn decode_server(payload: Payload<'_>) -> Option<JsonServerMessage> {
        match payload {
            Payload::Text(text) => serde_json::from_str(text).ok(),
            Payload::Binary(bytes) => pb::ServerMessage::decode(bytes)
                .ok()
                .and_then(server_message_to_json),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_of_the_other_kind_is_an_invalid_message() {
        let end = Encoding::Json.encode_client(Inbound::End);
        let end = end.as_payload();
        assert!(matches!(
            Encoding::Json.decode_client(end),
            Ok(Inbound::End)
        ));
        let error = Encoding::Protobuf.decode_client(end).unwrap_err();
        assert_eq!(error.code(), pb::ErrorCode::InvalidMessage);
        let binary = Encoding::Protobuf.encode_client(Inbound::End);
        assert_eq!(Encoding::of_first(binary.as_payload()), Encoding::Protobuf);
        assert!(Encoding::Json.decode_client(binary.as_payload()).is_err());
    }
}
