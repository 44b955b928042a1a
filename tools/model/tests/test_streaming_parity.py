"""The exported streaming graph, fed frame by frame, equals the whole-sequence PyTorch reference."""

from __future__ import annotations

import numpy as np
import onnxruntime as ort
import pytest
import torch

from hmdposer_model import SCENARIO_MASKS, synthetic_features

FRAMES = 300
TOLERANCE = 1e-4


@pytest.fixture(scope="module")
def session(small_model_dir):
    return ort.InferenceSession(str(small_model_dir / "model.onnx"), providers=["CPUExecutionProvider"])


def _reference(model, x):
    with torch.no_grad():
        pose, betas = model.forward_sequence(torch.from_numpy(x))
        _, _, hn, cn = model(torch.from_numpy(x), *model.zero_state(x.shape[0]))
    return pose.numpy(), betas.numpy(), hn.numpy(), cn.numpy()


def _stream(session, x, hidden, chunks):
    h = np.zeros((x.shape[0], 16, hidden), np.float32)
    c = np.zeros_like(h)
    poses, betas, start = [], [], 0
    for size in chunks:
        pose, beta, h, c = session.run(None, {"features": x[:, start : start + size], "h0": h, "c0": c})
        poses.append(pose)
        betas.append(beta)
        start += size
    assert start == x.shape[1]
    return np.concatenate(poses, axis=1), np.concatenate(betas, axis=1), h, c


@pytest.mark.parametrize("scenario", sorted(SCENARIO_MASKS))
def test_frame_by_frame_equals_whole_sequence(small_model, session, scenario):
    x = synthetic_features(np.random.default_rng(7), 2, FRAMES, scenario)
    want = _reference(small_model, x)
    got = _stream(session, x, small_model.config.hidden_size, [1] * FRAMES)
    diffs = [float(np.abs(g - w).max()) for g, w in zip(got, want)]
    print(f"{scenario}: max abs diff pose6d {diffs[0]:.2e}, betas {diffs[1]:.2e}, hn {diffs[2]:.2e}, cn {diffs[3]:.2e}")
    assert max(diffs) < TOLERANCE
    # The reference must actually move, or the comparison proves nothing.
    assert want[0].std() > 0.1 and np.abs(want[3]).max() > 0.1


def test_mixed_chunks_equal_single_frames(small_model, session):
    x = synthetic_features(np.random.default_rng(8), 3, 84, "hmd-2imu")
    single = _stream(session, x, small_model.config.hidden_size, [1] * 84)
    mixed = _stream(session, x, small_model.config.hidden_size, [1, 4, 16, 1, 16, 4, 4, 1, 16, 1, 16, 4])
    for a, b in zip(single, mixed):
        assert np.abs(a - b).max() < 1e-5


def test_pytorch_streaming_equals_whole_sequence(small_model):
    x = torch.from_numpy(synthetic_features(np.random.default_rng(9), 2, 40, "hmd"))
    with torch.no_grad():
        want_pose, _ = small_model.forward_sequence(x)
        h, c = small_model.zero_state(2)
        poses = []
        for start in range(0, 40, 8):
            pose, _, h, c = small_model(x[:, start : start + 8], h, c)
            poses.append(pose)
    assert torch.allclose(torch.cat(poses, dim=1), want_pose, atol=1e-5, rtol=0)


def test_batch_rows_are_independent(small_model, session):
    x = synthetic_features(np.random.default_rng(10), 4, 12, "hmd-3imu")
    hidden = small_model.config.hidden_size
    together = _stream(session, x, hidden, [12])
    alone = _stream(session, x[2:3], hidden, [12])
    for a, b in zip(together, alone):
        assert np.abs(a[2:3] - b).max() < 1e-5
