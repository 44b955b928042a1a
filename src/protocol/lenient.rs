//! Lenient decoding of gRPC client messages: a message whose bytes are not a valid protobuf
//! becomes a value the session answers with an `invalid_message` error, and the stream goes
//! on. With tonic's own codec a decode error breaks the whole stream (and the poses owed).

use std::marker::PhantomData;

use prost::bytes::Buf;
use prost::Message;
use tonic::codec::{BufferSettings, Codec, DecodeBuf, Decoder};
use tonic::Status;
use tonic_prost::ProstEncoder;

use super::proto as pb;
use super::{inbound_from_proto, Inbound, ServiceError};

/// A client message as read off the stream: decoded, or why its bytes could not be.
#[derive(Debug)]
pub struct Lenient<T>(pub Result<T, prost::DecodeError>);

impl<T> Lenient<T> {
    /// The message, or the `invalid_message` error its client is told.
    pub fn into_result(self) -> Result<T, ServiceError> {
        self.0
            .map_err(|e| ServiceError::invalid_message(format!("bad protobuf message: {e}")))
    }
}

impl Lenient<pb::ClientMessage> {
    /// Decodes `bytes` (a WebSocket binary frame; gRPC's codec decodes its own).
    pub fn decode(bytes: &[u8]) -> Self {
        Lenient(pb::ClientMessage::decode(bytes))
    }

    /// The client message the bytes held, or the error its client is told.
    pub fn into_inbound(self) -> Result<Inbound, ServiceError> {
        self.into_result().and_then(inbound_from_proto)
    }
}

/// tonic's prost codec for what the server sends, `Lenient` for what it reads.
#[derive(Debug)]
pub struct LenientCodec<E, D>(PhantomData<(E, D)>);

impl<E, D> Default for LenientCodec<E, D> {
    fn default() -> Self {
        LenientCodec(PhantomData)
    }
}

impl<E, D> Codec for LenientCodec<E, D>
where
    E: Message + Send + 'static,
    D: Message + Default + Send + 'static,
{
    type Encode = E;
    type Decode = Lenient<D>;
    type Encoder = ProstEncoder<E>;
    type Decoder = LenientDecoder<D>;

    fn encoder(&mut self) -> Self::Encoder {
        ProstEncoder::new(BufferSettings::default())
    }

    fn decoder(&mut self) -> Self::Decoder {
        LenientDecoder(PhantomData)
    }
}

#[derive(Debug)]
pub struct LenientDecoder<D>(PhantomData<D>);

impl<D: Message + Default> Decoder for LenientDecoder<D> {
    type Item = Lenient<D>;
    type Error = Status;

    fn decode(&mut self, buf: &mut DecodeBuf<'_>) -> Result<Option<Self::Item>, Status> {
        let decoded = D::decode(&mut *buf);
        // A failed decode may stop midway: the rest of this message's bytes must go too, or the
        // next message's header would be read from them.
        let rest = buf.remaining();
        buf.advance(rest);
        Ok(Some(Lenient(decoded)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_message_is_an_invalid_message_error() {
        let good = pb::ClientMessage {
            message: Some(pb::client_message::Message::End(pb::End {})),
        };
        let decoded = Lenient(pb::ClientMessage::decode(good.encode_to_vec().as_slice()));
        assert_eq!(decoded.into_result().unwrap(), good);
        // Field 1 (start) as a length-delimited value that runs past the end.
        let bad = Lenient(pb::ClientMessage::decode(&[0x0a, 0x7f, 0x01][..]));
        let error = bad.into_result().unwrap_err();
        assert_eq!(error.code(), pb::ErrorCode::InvalidMessage);
        assert!(
            error.to_string().contains("bad protobuf message"),
            "{error}"
        );
    }
}
