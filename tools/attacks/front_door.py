#!/usr/bin/env python3
"""Re-runs the front-door attacks of issue #14 against a running server with plain sockets
and prints what each was held to: server RSS before and after, time to close, refusal codes.

    hmdposer serve --start-timeout-s 2 --header-read-timeout-s 2 &
    python3 tools/attacks/front_door.py --http 127.0.0.1:8080 --pid $!

Standard library only; on demand, not in CI (tests/front_door.rs asserts each bound)."""

import argparse
import base64
import json
import os
import socket
import struct
import time


def rss_mb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def upgrade(addr, headers=()):
    """A WebSocket upgrade on a fresh socket: (socket, HTTP status)."""
    host, port = addr
    sock = socket.create_connection(addr, timeout=10)
    key = base64.b64encode(os.urandom(16)).decode()
    lines = [f"GET /v1/track HTTP/1.1", f"Host: {host}:{port}", "Upgrade: websocket",
             "Connection: Upgrade", f"Sec-WebSocket-Key: {key}", "Sec-WebSocket-Version: 13",
             *headers]
    sock.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
    response = b""
    while b"\r\n\r\n" not in response:
        chunk = sock.recv(4096)
        if not chunk:
            break
        response += chunk
    status = int(response.split()[1]) if response else 0
    return sock, status


def frame_header(opcode, length):
    """A masked client frame header (mask of zeros, so the payload goes as is)."""
    head = bytes([0x80 | opcode])
    if length < 126:
        head += bytes([0x80 | length])
    elif length < 1 << 16:
        head += bytes([0x80 | 126]) + struct.pack(">H", length)
    else:
        head += bytes([0x80 | 127]) + struct.pack(">Q", length)
    return head + b"\0\0\0\0"


def send_text(sock, text):
    data = text.encode()
    sock.sendall(frame_header(0x1, len(data)) + data)


def read_until_closed(sock, limit_s):
    """Seconds until the server closes the socket (or None), and its close code if it sent one."""
    began = time.monotonic()
    sock.settimeout(0.2)
    code, data = None, b""
    while time.monotonic() - began < limit_s:
        try:
            chunk = sock.recv(65536)
        except socket.timeout:
            continue
        except OSError:
            return time.monotonic() - began, code
        if not chunk:
            return time.monotonic() - began, code
        data += chunk
        # A close frame from the server: opcode 0x8, unmasked, code in the first two bytes.
        at = data.find(b"\x88")
        if at >= 0 and len(data) >= at + 4 and code is None:
            code = struct.unpack(">H", data[at + 2:at + 4])[0]
    return None, code


def oversized_messages(addr, pid, count, megabytes):
    before = rss_mb(pid)
    socks = []
    for _ in range(count):
        sock, status = upgrade(addr)
        assert status == 101, status
        sock.sendall(frame_header(0x2, megabytes << 20))
        socks.append(sock)
    chunk = b"\0" * (1 << 20)
    sent = [0] * count
    for i, sock in enumerate(socks):
        sock.settimeout(2)
        try:
            for _ in range(megabytes):
                sock.sendall(chunk)
                sent[i] += 1
        except OSError:
            pass
    codes = [read_until_closed(sock, 5)[1] for sock in socks]
    peak = rss_mb(pid)
    for sock in socks:
        sock.close()
    return {"connections": count, "declared_mb_each": megabytes,
            "mb_accepted_before_close": sent, "close_codes": codes,
            "rss_before_mb": round(before, 1), "rss_after_mb": round(peak, 1)}


def never_starts(addr):
    sock, status = upgrade(addr)
    closed_after, code = read_until_closed(sock, 30)
    return {"upgrade": status, "closed_after_s": closed_after and round(closed_after, 2),
            "close_code": code}


def slowloris(addr):
    sock = socket.create_connection(addr, timeout=10)
    sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
    closed_after, _ = read_until_closed(sock, 30)
    return {"closed_after_s": closed_after and round(closed_after, 2)}


def cross_origin(addr):
    sock, status = upgrade(addr, ["Origin: http://evil.example"])
    sock.close()
    return {"upgrade_status": status}


def connections_per_address(addr, attempts):
    held, refused = [], 0
    for _ in range(attempts):
        try:
            sock, status = upgrade(addr)
        except OSError:
            refused += 1
            continue
        if status == 101:
            held.append(sock)
        else:
            refused += 1
            sock.close()
    count = len(held)
    for sock in held:
        sock.close()
    return {"attempted": attempts, "upgraded": count, "refused": refused}


def echoes_and_log_fields(addr):
    sock, _ = upgrade(addr)
    send_text(sock, json.dumps({"start": {"client_session_id": "a\nforged log line"}}))
    sock.settimeout(3)
    reply = sock.recv(65536)
    sock.close()
    sock, _ = upgrade(addr)
    send_text(sock, json.dumps({"start": {"x" * (1 << 20): 1}}))
    sock.settimeout(3)
    echoed = b""
    try:
        while len(echoed) < 1 << 21:
            chunk = sock.recv(65536)
            if not chunk:
                break
            echoed += chunk
    except OSError:
        pass
    sock.close()
    return {"newline_in_client_session_id": reply[2:200].decode(errors="replace"),
            "reply_bytes_to_a_1mb_field_name": len(echoed)}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--http", required=True, help="host:port of the HTTP endpoint")
    parser.add_argument("--pid", type=int, required=True, help="the server's process id")
    parser.add_argument("--connections", type=int, default=300)
    args = parser.parse_args()
    host, port = args.http.rsplit(":", 1)
    addr = (host, int(port))
    report = {
        "cross_origin_upgrade": cross_origin(addr),
        "oversized_messages": oversized_messages(addr, args.pid, 6, 60),
        "never_starts": never_starts(addr),
        "slowloris": slowloris(addr),
        "connections_from_one_address": connections_per_address(addr, args.connections),
        "echoes_and_log_fields": echoes_and_log_fields(addr),
        "rss_end_mb": round(rss_mb(args.pid), 1),
    }
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
