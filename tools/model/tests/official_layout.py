"""Minimal independent re-statement of the official HMD_imu_HME_Universe module tree.

Built from plain nn.LSTM + torch.nn.utils.weight_norm (the API the official code uses), so its
state_dict has the official keys and its forward is the official computation. Tests save it the
way the official train.py does and check that hmdposer_model reproduces it.
"""

from __future__ import annotations

import warnings

import torch
from torch import nn

TOKENS = ("head", "lhand", "rhand", "lfoot", "rfoot", "pelvis", "lhand_inhead", "rhand_inhead")
READS = {
    "head": [(0, 6), (36, 42), (72, 75), (81, 84)],
    "lhand": [(6, 12), (42, 48), (75, 78), (84, 87)],
    "rhand": [(12, 18), (48, 54), (78, 81), (87, 90)],
    "lfoot": [(18, 24), (54, 60), (126, 129)],
    "rfoot": [(24, 30), (60, 66), (129, 132)],
    "pelvis": [(30, 36), (66, 72), (132, 135)],
    "lhand_inhead": [(90, 96), (102, 108), (114, 117), (120, 123)],
    "rhand_inhead": [(96, 102), (108, 114), (117, 120), (123, 126)],
}


class _Backbone(nn.Module):
    def __init__(self, layers, hidden, nhead, blocks, d_ff):
        super().__init__()
        for token in TOKENS:
            reads = READS[token]
            outs = [hidden // 4] * 4 if len(reads) == 4 else [(hidden - 16) // 2] * 2 + [16]
            mlps = [nn.Sequential(nn.Linear(b - a, o), nn.LeakyReLU()) for (a, b), o in zip(reads, outs)]
            setattr(self, token + "_linear_embeddings", nn.ModuleList(mlps))
        self.norm = nn.LayerNorm(hidden, eps=1e-6)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FutureWarning)
            self.time_encoder = nn.ModuleList()
            for _ in range(blocks):
                row = nn.ModuleList()
                for _ in range(8):
                    lstm = nn.LSTM(hidden, hidden, 1, batch_first=True)
                    lstm = nn.utils.weight_norm(lstm, "weight_ih_l0")
                    lstm = nn.utils.weight_norm(lstm, "weight_hh_l0")
                    row.append(lstm)
                self.time_encoder.append(row)
        layer = nn.TransformerEncoderLayer(hidden, nhead=nhead, dim_feedforward=d_ff, batch_first=True)
        self.spatial_encoder = nn.ModuleList(
            nn.TransformerEncoder(layer, num_layers=layers, enable_nested_tensor=False) for _ in range(blocks)
        )

    def forward(self, x):
        b, t = x.shape[:2]
        toks = []
        for token in TOKENS:
            mlps = getattr(self, token + "_linear_embeddings")
            toks.append(self.norm(torch.cat([m(x[..., a:z]) for m, (a, z) in zip(mlps, READS[token])], -1)))
        feats = torch.stack(toks, dim=-2)
        for lstms, encoder in zip(self.time_encoder, self.spatial_encoder):
            seq = torch.stack([lstms[i](feats[:, :, i, :], None)[0] for i in range(8)], dim=-2)
            feats = encoder(seq.reshape(b * t, 8, -1)).reshape(b, t, 8, -1)
        return feats


class OfficialLayoutNet(nn.Module):
    def __init__(self, layers=3, hidden=256, nhead=8, blocks=2, d_ff=2048, head_hidden=256):
        super().__init__()
        self.backbone = _Backbone(layers, hidden, nhead, blocks, d_ff)
        self.pose_est = nn.Sequential(nn.Linear(8 * hidden, head_hidden), nn.LeakyReLU(), nn.Linear(head_hidden, 132))
        self.shape_est = nn.Sequential(nn.Linear(8 * hidden, head_hidden), nn.LeakyReLU(), nn.Linear(head_hidden, 16))

    def forward(self, x):
        flat = self.backbone(x).reshape(x.shape[0], x.shape[1], -1)
        return self.pose_est(flat), self.shape_est(flat)


def scramble_(net: nn.Module, seed: int) -> nn.Module:
    """Give every tensor its own values of roughly unit scale per row (g stays positive)."""
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for name, p in net.named_parameters():
            noise = torch.randn(p.shape, generator=gen)
            if name.endswith("_g"):
                p.copy_(0.5 + noise.abs() * 0.5)
            elif p.dim() >= 2:
                p.copy_(noise / p.shape[-1] ** 0.5)
            elif "norm" in name and name.endswith("weight"):
                p.copy_(1.0 + 0.1 * noise)
            else:
                p.copy_(0.1 * noise)
    return net
