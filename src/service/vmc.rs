//! VMC protocol sender (OSC over UDP): a session that names one of the operator's
//! `--vmc-target`s has every pose also sent there as Unity humanoid bones, by one task that owns
//! the sockets. Clients name targets, never addresses: the server is no UDP reflector.

use std::collections::BTreeMap;
use std::net::SocketAddr;
use std::sync::Arc;

use rosc::{OscMessage, OscPacket, OscType};
use tokio::net::UdpSocket;
use tokio::sync::mpsc;
use tracing::warn;

use crate::protocol::{is_vmc_target_name, ServiceError};
use crate::rig::{RigPose, UNITY_BONES};
use crate::service::metrics::Metrics;

/// Largest datagram sent: a frame is split into bundles below a typical path MTU, so that no
/// receiver depends on IP fragments arriving.
pub const MAX_DATAGRAM_BYTES: usize = 1200;

/// Frames queued for the sender before new ones are dropped (counted): 2 s of 64 sessions.
const QUEUE_CAPACITY: usize = 8192;

/// Most `--vmc-target`s one server takes.
pub const MAX_TARGETS: usize = 64;

pub const ROOT_ADDRESS: &str = "/VMC/Ext/Root/Pos";
pub const BONE_ADDRESS: &str = "/VMC/Ext/Bone/Pos";
pub const TIME_ADDRESS: &str = "/VMC/Ext/T";
pub const OK_ADDRESS: &str = "/VMC/Ext/OK";

/// The operator's VMC destinations, by name.
pub type Targets = BTreeMap<String, SocketAddr>;

/// Parses `--vmc-target` values, `NAME=HOST:PORT` each (HOST resolved now, first address).
pub fn parse_targets(values: &[String]) -> Result<Targets, String> {
    use std::net::ToSocketAddrs;
    if values.len() > MAX_TARGETS {
        return Err(format!(
            "at most {MAX_TARGETS} targets, got {}",
            values.len()
        ));
    }
    let mut targets = Targets::new();
    for value in values {
        let (name, address) = value
            .split_once('=')
            .ok_or_else(|| format!("{value:?} is not NAME=HOST:PORT"))?;
        if !is_vmc_target_name(name) {
            return Err(format!(
                "target name {name:?}: 1 to 32 of A-Z a-z 0-9 _ - (what a session's \
                 start.output.vmc_target names)"
            ));
        }
        let resolved = address
            .to_socket_addrs()
            .map_err(|e| format!("{name}: {address:?} is not HOST:PORT ({e})"))?
            .next()
            .ok_or_else(|| format!("{name}: {address:?} resolves to no address"))?;
        if resolved.port() == 0 {
            return Err(format!("{name}: port 0"));
        }
        if targets.insert(name.to_owned(), resolved).is_some() {
            return Err(format!("target {name:?} given twice"));
        }
    }
    Ok(targets)
}

struct Frame {
    target: SocketAddr,
    time_s: f64,
    rig: Box<RigPose>,
}

/// The sender's handle: resolves a session's target name into its stream.
#[derive(Clone)]
pub struct Vmc {
    targets: Arc<Targets>,
    tx: mpsc::Sender<Frame>,
    metrics: Arc<Metrics>,
}

impl Vmc {
    /// Binds one UDP socket per address family the targets use and starts the sender task,
    /// which ends once this handle and every stream are dropped.
    pub async fn spawn(targets: Targets, metrics: Arc<Metrics>) -> std::io::Result<Vmc> {
        let v4 = match targets.values().any(SocketAddr::is_ipv4) {
            true => Some(UdpSocket::bind("0.0.0.0:0").await?),
            false => None,
        };
        let v6 = match targets.values().any(SocketAddr::is_ipv6) {
            true => Some(UdpSocket::bind("[::]:0").await?),
            false => None,
        };
        let (tx, rx) = mpsc::channel(QUEUE_CAPACITY);
        tokio::spawn(send_frames(rx, v4, v6, Arc::clone(&metrics)));
        Ok(Vmc {
            targets: Arc::new(targets),
            tx,
            metrics,
        })
    }

    /// The stream for a session naming `name`, or why it is refused.
    pub fn stream(&self, name: &str) -> Result<VmcStream, ServiceError> {
        match self.targets.get(name) {
            Some(&target) => Ok(VmcStream {
                target,
                tx: self.tx.clone(),
                metrics: Arc::clone(&self.metrics),
            }),
            None => Err(unknown_target(name, self.targets.keys())),
        }
    }
}

/// The refusal for a name no `--vmc-target` gave (or any name, on a server with none).
pub fn unknown_target<'a>(name: &str, known: impl Iterator<Item = &'a String>) -> ServiceError {
    let known: Vec<&str> = known.map(String::as_str).collect();
    let message = match known.is_empty() {
        true => format!("no VMC target {name:?}: this server has none (--vmc-target)"),
        false => format!(
            "no VMC target {name:?} on this server; it has {}",
            known.join(", ")
        ),
    };
    ServiceError::invalid_start("start.output.vmc_target", message)
}

/// One session's VMC output.
#[derive(Clone)]
pub struct VmcStream {
    target: SocketAddr,
    tx: mpsc::Sender<Frame>,
    metrics: Arc<Metrics>,
}

impl VmcStream {
    /// Queues one posed Unity rig for sending; a full queue drops it (counted), never waits.
    pub fn send(&self, time_s: f64, rig: Box<RigPose>) {
        let frame = Frame {
            target: self.target,
            time_s,
            rig,
        };
        if self.tx.try_send(frame).is_err() {
            self.metrics.vmc_frames_dropped.inc();
        }
    }
}

async fn send_frames(
    mut rx: mpsc::Receiver<Frame>,
    v4: Option<UdpSocket>,
    v6: Option<UdpSocket>,
    metrics: Arc<Metrics>,
) {
    let mut warned = false;
    while let Some(frame) = rx.recv().await {
        let socket = match frame.target {
            SocketAddr::V4(_) => v4.as_ref(),
            SocketAddr::V6(_) => v6.as_ref(),
        };
        let Some(socket) = socket else { continue };
        for datagram in encode_frame(frame.time_s, &frame.rig) {
            match socket.send_to(&datagram, frame.target).await {
                Ok(_) => {
                    metrics.vmc_datagrams_sent.inc();
                }
                Err(error) => {
                    // A receiver that is not listening makes some systems report ICMP errors
                    // on the next send; count them all, say it once.
                    metrics.vmc_send_errors.inc();
                    if !std::mem::replace(&mut warned, true) {
                        warn!(target = %frame.target, %error, "VMC send failed");
                    }
                }
            }
        }
    }
}

fn message(addr: &str, args: Vec<OscType>) -> OscPacket {
    OscPacket::Message(OscMessage {
        addr: addr.to_owned(),
        args,
    })
}

fn pose_args(name: &str, position: glam::DVec3, rotation: glam::DQuat) -> Vec<OscType> {
    let mut args = vec![OscType::String(name.to_owned())];
    let values = position.to_array().into_iter().chain(rotation.to_array());
    args.extend(values.map(|v| OscType::Float(v as f32)));
    args
}

/// One frame's OSC messages: the root at the origin, every bone (the hips at their position in
/// Unity's world, the others at their T-pose offset, each with its rotation), the time, OK.
pub fn frame_messages(time_s: f64, rig: &RigPose) -> Vec<OscPacket> {
    let origin = pose_args("root", glam::DVec3::ZERO, glam::DQuat::IDENTITY);
    let mut messages = vec![message(ROOT_ADDRESS, origin)];
    for (bone, name) in UNITY_BONES.iter().enumerate() {
        let position = match bone {
            0 => rig.hips_position,
            _ => rig.offsets[bone],
        };
        let args = pose_args(name, position, rig.bones[bone]);
        messages.push(message(BONE_ADDRESS, args));
    }
    messages.push(message(TIME_ADDRESS, vec![OscType::Float(time_s as f32)]));
    messages.push(message(OK_ADDRESS, vec![OscType::Int(1)]));
    messages
}

/// `frame_messages` packed into as few OSC bundles as fit `MAX_DATAGRAM_BYTES` each, in order
/// (the time and OK in the last), encoded. A bundle is "#bundle\0", a time tag (1:
/// "immediately") and each element's big-endian size and bytes (OSC 1.0): assembled here, so
/// that each message is encoded once.
pub fn encode_frame(time_s: f64, rig: &RigPose) -> Vec<Vec<u8>> {
    let bundle = || {
        let mut bytes = Vec::with_capacity(MAX_DATAGRAM_BYTES);
        bytes.extend_from_slice(b"#bundle\0");
        bytes.extend_from_slice(&1u64.to_be_bytes());
        bytes
    };
    let mut datagrams = Vec::new();
    let mut current = bundle();
    let mut empty = true;
    for packet in frame_messages(time_s, rig) {
        let message = rosc::encoder::encode(&packet).expect("OSC encodes");
        if current.len() + 4 + message.len() > MAX_DATAGRAM_BYTES && !empty {
            datagrams.push(std::mem::replace(&mut current, bundle()));
        }
        current.extend_from_slice(&(message.len() as u32).to_be_bytes());
        current.extend_from_slice(&message);
        empty = false;
    }
    datagrams.push(current);
    datagrams
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DQuat, DVec3};

    fn rig() -> RigPose {
        RigPose {
            hips_position: DVec3::new(0.1, 0.95, -0.2),
            bones: std::array::from_fn(|i| DQuat::from_rotation_y(0.01 * i as f64)),
            offsets: std::array::from_fn(|i| DVec3::new(0.0, 0.01 * i as f64, 0.0)),
        }
    }

    #[test]
    fn a_full_queue_drops_frames_and_counts_them_without_waiting() {
        let info = crate::protocol::model_info_from_proto(Default::default());
        let metrics = Arc::new(Metrics::new(&info));
        // A queue of one that nobody drains: a sender that fell behind.
        let (tx, _rx) = mpsc::channel(1);
        let stream = VmcStream {
            target: "127.0.0.1:9".parse().unwrap(),
            tx,
            metrics: Arc::clone(&metrics),
        };
        for _ in 0..3 {
            stream.send(0.0, Box::new(rig()));
        }
        assert_eq!(metrics.vmc_frames_dropped.get(), 2);
    }

    #[test]
    fn targets_are_operator_names_with_addresses() {
        let targets = parse_targets(&["studio=127.0.0.1:39539".into(), "b-2=[::1]:9000".into()]);
        let targets = targets.unwrap();
        assert_eq!(targets["studio"], "127.0.0.1:39539".parse().unwrap());
        assert_eq!(targets["b-2"], "[::1]:9000".parse().unwrap());
        for bad in [
            "127.0.0.1:39539",
            "a.b=127.0.0.1:1",
            "x=127.0.0.1:0",
            "x=nowhere",
            "=127.0.0.1:1",
        ] {
            assert!(parse_targets(&[bad.into()]).is_err(), "{bad}");
        }
        let twice = ["x=127.0.0.1:1".to_owned(), "x=127.0.0.1:2".to_owned()];
        assert!(parse_targets(&twice).unwrap_err().contains("twice"));
    }

    #[test]
    fn a_frame_is_bundles_under_the_datagram_limit_that_decode_to_every_bone() {
        let datagrams = encode_frame(12.5, &rig());
        assert!(
            datagrams.len() >= 2,
            "22 bones do not fit one 1200-byte datagram"
        );
        let mut bones = Vec::new();
        let mut tail = Vec::new();
        for datagram in &datagrams {
            assert!(datagram.len() <= MAX_DATAGRAM_BYTES, "{}", datagram.len());
            let (rest, packet) = rosc::decoder::decode_udp(datagram).unwrap();
            assert!(rest.is_empty());
            let OscPacket::Bundle(bundle) = packet else {
                panic!("not a bundle");
            };
            assert_eq!(bundle.timetag, rosc::OscTime::from((0, 1)), "immediately");
            for packet in bundle.content {
                let OscPacket::Message(m) = packet else {
                    panic!("nested bundle");
                };
                match m.addr.as_str() {
                    BONE_ADDRESS => bones.push(m.args),
                    _ => tail.push(m),
                }
            }
        }
        let names: Vec<String> = bones
            .iter()
            .map(|a| a[0].clone().string().unwrap())
            .collect();
        assert_eq!(names, UNITY_BONES);
        let hips: Vec<f32> = bones[0][1..]
            .iter()
            .map(|v| v.clone().float().unwrap())
            .collect();
        let q = DQuat::IDENTITY;
        assert_eq!(
            hips,
            [0.1, 0.95, -0.2, q.x as f32, q.y as f32, q.z as f32, 1.0]
        );
        let addresses: Vec<&str> = tail.iter().map(|m| m.addr.as_str()).collect();
        assert_eq!(addresses, [ROOT_ADDRESS, TIME_ADDRESS, OK_ADDRESS]);
        assert_eq!(tail[1].args, [OscType::Float(12.5)]);
    }
}
