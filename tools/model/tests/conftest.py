"""Shared fixtures: small random models, their exported directories, realistic inputs."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hmdposer_model import ModelConfig, HMDPoserNet, export_model_dir  # noqa: E402
from hmdposer_model.randomize import randomize_  # noqa: E402

# Two transformer layers and a wider hidden size than the fixture, still quick to export.
SMALL = ModelConfig(hidden_size=64, num_layers=2, nhead=4, block_num=2, dim_feedforward=128, head_hidden=48)

torch.set_num_threads(1)


@pytest.fixture(scope="session")
def small_model() -> HMDPoserNet:
    return randomize_(HMDPoserNet(SMALL), seed=11).eval()


@pytest.fixture(scope="session")
def small_model_dir(small_model, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("small-model")
    export_model_dir(small_model, out, {"source": "random-init", "tool": "tests"}, body_model_kind="open-body")
    return out


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(1234)
