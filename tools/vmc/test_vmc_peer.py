"""An independent VMC peer: python-osc receives what `hmdposer serve --vmc-target` sends.

Starts the server binary (HMDPOSER_BIN, default target/debug/hmdposer) with a VMC target on a
loopback port this test listens on, streams the demo motion through `hmdposer client --rig
unity-humanoid --vmc-target peer`, and checks each received frame with python-osc's own OSC
parser against the poses the client printed: every Unity bone once, the hips where the pose's
root is and turned as its first bone, one /VMC/Ext/T per pose in order.

    cargo build --bins && python3 -m pytest -q tools/vmc
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import threading
import time
import urllib.request
from pathlib import Path

import pytest
from pythonosc.osc_bundle import OscBundle
from pythonosc.osc_message import OscMessage

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("HMDPOSER_BIN", ROOT / "target/debug/hmdposer"))
UNITY_BONES = [
    "Hips", "LeftUpperLeg", "RightUpperLeg", "Spine", "LeftLowerLeg", "RightLowerLeg", "Chest",
    "LeftFoot", "RightFoot", "UpperChest", "LeftToes", "RightToes", "Neck", "LeftShoulder",
    "RightShoulder", "Head", "LeftUpperArm", "RightUpperArm", "LeftLowerArm", "RightLowerArm",
    "LeftHand", "RightHand",
]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def messages(datagram: bytes):
    """Flattens one datagram's bundle (VMC frames are bundles of messages)."""
    assert OscBundle.dgram_is_bundle(datagram)
    for item in OscBundle(datagram):
        assert isinstance(item, OscMessage), "no nested bundles"
        yield item.address, list(item.params)


@pytest.fixture()
def server(tmp_path):
    if not BIN.exists():
        # CI names the binary: there it must exist.
        assert "HMDPOSER_BIN" not in os.environ, f"HMDPOSER_BIN={BIN} does not exist"
        pytest.skip(f"{BIN} is not built (cargo build --bins)")
    receiver = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    receiver.bind(("127.0.0.1", 0))
    receiver.settimeout(0.2)
    grpc, http = free_port(), free_port()
    process = subprocess.Popen(
        [str(BIN), "serve", "--grpc-addr", f"127.0.0.1:{grpc}", "--http-addr",
         f"127.0.0.1:{http}", "--vmc-target", f"peer=127.0.0.1:{receiver.getsockname()[1]}",
         "--no-web-page"],
        stdout=subprocess.DEVNULL, stderr=open(tmp_path / "server.log", "wb"),
    )
    try:
        deadline = time.monotonic() + 120
        while True:
            assert process.poll() is None, (tmp_path / "server.log").read_text()
            try:
                if urllib.request.urlopen(f"http://127.0.0.1:{http}/readyz").status == 200:
                    break
            except OSError:
                pass
            assert time.monotonic() < deadline, "server not ready within 120 s"
            time.sleep(0.1)
        yield http, receiver
    finally:
        process.terminate()
        process.wait(timeout=30)
        receiver.close()


def test_python_osc_decodes_every_frame(server, tmp_path):
    http, receiver = server
    out = tmp_path / "poses.jsonl"
    # Read while the session runs: an unpaced session's burst would overflow a socket buffer
    # left unread until the end.
    datagrams: list[bytes] = []
    done = threading.Event()

    def read():
        while not done.is_set():
            try:
                datagrams.append(receiver.recv(65536))
            except socket.timeout:
                continue

    reader = threading.Thread(target=read)
    reader.start()
    subprocess.run(
        [str(BIN), "client", "--url", f"ws://127.0.0.1:{http}/v1/track", "--demo", "1",
         "--no-pace", "--rig", "unity-humanoid", "--vmc-target", "peer", "--out", str(out)],
        check=True, capture_output=True, timeout=120,
    )
    poses = [json.loads(line) for line in out.read_text().splitlines()]
    assert len(poses) >= 50
    deadline = time.monotonic() + 20
    while len(datagrams) < 2 * len(poses) and time.monotonic() < deadline:
        time.sleep(0.05)
    done.set()
    reader.join()
    received = []
    for datagram in datagrams:
        assert len(datagram) <= 1200
        received.extend(messages(datagram))
    per_frame = 1 + len(UNITY_BONES) + 2
    assert len(received) == len(poses) * per_frame
    for i, pose in enumerate(poses):
        frame = received[i * per_frame:(i + 1) * per_frame]
        assert frame[0] == ("/VMC/Ext/Root/Pos", ["root", 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
        bones = frame[1:1 + len(UNITY_BONES)]
        assert [b[0] for b in bones] == ["/VMC/Ext/Bone/Pos"] * len(UNITY_BONES)
        assert [b[1][0] for b in bones] == UNITY_BONES
        hips = bones[0][1]
        assert hips[1:4] == pytest.approx(pose["root_position"], abs=1e-6)
        for (_, args), q in zip(bones, pose["rig_quats"]):
            assert args[4:] == pytest.approx(q, abs=1e-6)
        assert frame[-2] == ("/VMC/Ext/T", [pytest.approx(pose["tick_time_s"], abs=1e-4)])
        assert frame[-1] == ("/VMC/Ext/OK", [1])
