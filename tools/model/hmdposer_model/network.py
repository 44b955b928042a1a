"""HMD-Poser network: per-part embeddings, 2 x (8 LSTMs + spatial transformer), pose/shape heads.

Attribute names mirror the official `HMD_imu_HME_Universe` so its state_dict keys load unchanged.
"""

from __future__ import annotations

from typing import Optional, Sequence

import torch
from torch import nn

from .config import OFFICIAL, ModelConfig

FEATURE_DIM = 135
NUM_JOINTS = 22
POSE_DIM = NUM_JOINTS * 6
BETAS_DIM = 16
PART_NAMES = ("head", "lhand", "rhand", "lfoot", "rfoot", "pelvis", "lhand_inhead", "rhand_inhead")
NUM_PARTS = len(PART_NAMES)

# Feature slices each part token reads, in the order of its embedding list (official order).
PART_SLICES: dict[str, tuple[tuple[int, int], ...]] = {
    "head": ((0, 6), (36, 42), (72, 75), (81, 84)),
    "lhand": ((6, 12), (42, 48), (75, 78), (84, 87)),
    "rhand": ((12, 18), (48, 54), (78, 81), (87, 90)),
    "lfoot": ((18, 24), (54, 60), (126, 129)),
    "rfoot": ((24, 30), (60, 66), (129, 132)),
    "pelvis": ((30, 36), (66, 72), (132, 135)),
    "lhand_inhead": ((90, 96), (102, 108), (114, 117), (120, 123)),
    "rhand_inhead": ((96, 102), (108, 114), (117, 120), (123, 126)),
}


def _embedding_widths(part: str, hidden: int) -> list[int]:
    if len(PART_SLICES[part]) == 4:
        return [hidden // 4] * 4
    # rotation, rotation delta, acceleration: the acceleration gets a fixed 16 channels.
    return [(hidden - 16) // 2, (hidden - 16) // 2, 16]


class WeightNormLSTM(nn.Module):
    """Single-layer batch-first LSTM whose matrices are stored as weight-norm (g, v) pairs.

    Parameter names equal those torch.nn.utils.weight_norm leaves on an nn.LSTM
    (`weight_ih_l0_g`, `weight_ih_l0_v`, ...), so official checkpoints load as they are.
    """

    def __init__(self, hidden: int):
        super().__init__()
        self.hidden = hidden
        gates = 4 * hidden
        self.bias_ih_l0 = nn.Parameter(torch.zeros(gates))
        self.bias_hh_l0 = nn.Parameter(torch.zeros(gates))
        self.weight_ih_l0_g = nn.Parameter(torch.ones(gates, 1))
        self.weight_ih_l0_v = nn.Parameter(torch.empty(gates, hidden))
        self.weight_hh_l0_g = nn.Parameter(torch.ones(gates, 1))
        self.weight_hh_l0_v = nn.Parameter(torch.empty(gates, hidden))
        nn.init.orthogonal_(self.weight_ih_l0_v)
        nn.init.orthogonal_(self.weight_hh_l0_v)

    def plain_weights(self) -> tuple[torch.Tensor, torch.Tensor]:
        """w = g * v / ||v|| per output row, by the same kernel the official hook calls."""
        return (
            torch._weight_norm(self.weight_ih_l0_v, self.weight_ih_l0_g, 0),
            torch._weight_norm(self.weight_hh_l0_v, self.weight_hh_l0_g, 0),
        )

    def forward(self, x: torch.Tensor, state: Optional[tuple[torch.Tensor, torch.Tensor]]):
        w_ih, w_hh = self.plain_weights()
        return run_lstm(x, state, w_ih, w_hh, self.bias_ih_l0, self.bias_hh_l0)


class PlainLSTM(nn.Module):
    """The export form of a WeightNormLSTM: the folded matrices as ordinary tensors."""

    def __init__(self, source: WeightNormLSTM):
        super().__init__()
        with torch.no_grad():
            w_ih, w_hh = source.plain_weights()
        self.weight_ih_l0 = nn.Parameter(w_ih.detach().clone())
        self.weight_hh_l0 = nn.Parameter(w_hh.detach().clone())
        self.bias_ih_l0 = nn.Parameter(source.bias_ih_l0.detach().clone())
        self.bias_hh_l0 = nn.Parameter(source.bias_hh_l0.detach().clone())

    def forward(self, x: torch.Tensor, state: Optional[tuple[torch.Tensor, torch.Tensor]]):
        return run_lstm(x, state, self.weight_ih_l0, self.weight_hh_l0, self.bias_ih_l0, self.bias_hh_l0)


def run_lstm(x, state, w_ih, w_hh, b_ih, b_hh):
    """aten::lstm on [B, T, H] with state [1, B, H]; the ONNX exporter maps it to one LSTM op."""
    if state is None:
        # The official code passes None, which PyTorch treats as a zero state.
        zeros = x.new_zeros(1, x.shape[0], w_hh.shape[1])
        state = (zeros, zeros)
    out, h, c = torch.lstm(x, state, [w_ih, w_hh, b_ih, b_hh], True, 1, 0.0, False, False, True)
    return out, (h, c)


def _embedding(width_in: int, width_out: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(width_in, width_out), nn.LeakyReLU())


class TemporalSpatialBackbone(nn.Module):
    def __init__(self, config: ModelConfig):
        super().__init__()
        hidden = config.hidden_size
        for part in PART_NAMES:
            widths = _embedding_widths(part, hidden)
            layers = [_embedding(end - start, w) for (start, end), w in zip(PART_SLICES[part], widths)]
            setattr(self, f"{part}_linear_embeddings", nn.ModuleList(layers))
        # One LayerNorm shared by all eight part tokens, as in the official model.
        self.norm = nn.LayerNorm(hidden, eps=1e-6)
        self.num_block = config.block_num
        self.time_encoder = nn.ModuleList(
            nn.ModuleList(WeightNormLSTM(hidden) for _ in range(NUM_PARTS)) for _ in range(config.block_num)
        )
        self.spatial_encoder = nn.ModuleList(
            nn.TransformerEncoder(
                nn.TransformerEncoderLayer(
                    hidden,
                    nhead=config.nhead,
                    dim_feedforward=config.dim_feedforward,
                    batch_first=True,
                ),
                num_layers=config.num_layers,
                enable_nested_tensor=False,
            )
            for _ in range(config.block_num)
        )

    def embed(self, x: torch.Tensor) -> torch.Tensor:
        """[B, T, 135] -> [B, T, 8, H] normalised part tokens."""
        tokens = []
        for part in PART_NAMES:
            embeddings = getattr(self, f"{part}_linear_embeddings")
            pieces = [emb(x[..., start:end]) for emb, (start, end) in zip(embeddings, PART_SLICES[part])]
            tokens.append(self.norm(torch.cat(pieces, dim=-1)))
        return torch.stack(tokens, dim=-2)

    def forward(self, x: torch.Tensor, states: Optional[Sequence[tuple[torch.Tensor, torch.Tensor]]]):
        """Returns features [B, T, 8, H] and the final (h, c) per LSTM, k = block * 8 + part."""
        batch, time = x.shape[0], x.shape[1]
        tokens = self.embed(x)
        final_states = []
        for block in range(self.num_block):
            temporal = []
            for part in range(NUM_PARTS):
                k = block * NUM_PARTS + part
                out, state = self.time_encoder[block][part](tokens[:, :, part, :], None if states is None else states[k])
                temporal.append(out)
                final_states.append(state)
            # The transformer mixes the 8 part tokens of one frame; time is folded into the batch.
            mixed = self.spatial_encoder[block](torch.stack(temporal, dim=-2).reshape(batch * time, NUM_PARTS, -1))
            tokens = mixed.reshape(batch, time, NUM_PARTS, -1)
        return tokens, final_states


class HMDPoserNet(nn.Module):
    """`HMD_imu_HME_Universe` with an explicit-state streaming forward."""

    def __init__(self, config: ModelConfig = OFFICIAL):
        super().__init__()
        self.config = config
        self.backbone = TemporalSpatialBackbone(config)
        flat = config.hidden_size * NUM_PARTS
        self.pose_est = nn.Sequential(
            nn.Linear(flat, config.head_hidden), nn.LeakyReLU(), nn.Linear(config.head_hidden, POSE_DIM)
        )
        self.shape_est = nn.Sequential(
            nn.Linear(flat, config.head_hidden), nn.LeakyReLU(), nn.Linear(config.head_hidden, BETAS_DIM)
        )

    @property
    def num_lstm(self) -> int:
        return self.config.block_num * NUM_PARTS

    def _heads(self, feats: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        flat = feats.reshape(feats.shape[0], feats.shape[1], -1)
        return self.pose_est(flat), self.shape_est(flat)

    def forward_sequence(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Official-style whole-sequence call (LSTM state None): the numerical reference."""
        feats, _ = self.backbone(x, None)
        return self._heads(feats)

    def forward(self, x: torch.Tensor, h0: torch.Tensor, c0: torch.Tensor):
        """Streaming step: x [B, T, 135], h0/c0 [B, 16, H] -> pose6d, betas, hn, cn (batch-first state)."""
        # State-major views: one slice per LSTM in, one concat out, so the graph stays small.
        h_all, c_all = h0.transpose(0, 1), c0.transpose(0, 1)
        states = [(h_all[k : k + 1], c_all[k : k + 1]) for k in range(self.num_lstm)]
        feats, final = self.backbone(x, states)
        pose6d, betas = self._heads(feats)
        hn = torch.cat([h for h, _ in final], dim=0).transpose(0, 1)
        cn = torch.cat([c for _, c in final], dim=0).transpose(0, 1)
        return pose6d, betas, hn, cn

    def zero_state(self, batch: int) -> tuple[torch.Tensor, torch.Tensor]:
        shape = (batch, self.num_lstm, self.config.hidden_size)
        return torch.zeros(shape), torch.zeros(shape)
