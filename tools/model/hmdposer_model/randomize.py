"""Independent random weights for benchmark and test models.

A TransformerEncoder deep-copies one layer, so a fresh model has identical layers and the ONNX
exporter would merge their initialisers; every tensor here is drawn separately instead.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from .network import HMDPoserNet, WeightNormLSTM


def randomize_(model: HMDPoserNet, seed: int) -> HMDPoserNet:
    """Re-draw every parameter from its own stream with activations of realistic scale."""
    gen = torch.Generator().manual_seed(seed)

    def uniform_(tensor: torch.Tensor, bound: float) -> None:
        tensor.copy_(torch.rand(tensor.shape, generator=gen) * 2 * bound - bound)

    with torch.no_grad():
        for module in model.modules():
            if isinstance(module, nn.Linear):
                bound = 1.0 / math.sqrt(module.in_features)
                uniform_(module.weight, math.sqrt(3.0) * bound)
                uniform_(module.bias, bound)
            elif isinstance(module, nn.LayerNorm):
                module.weight.copy_(1.0 + 0.1 * torch.randn(module.weight.shape, generator=gen))
                module.bias.copy_(0.1 * torch.randn(module.bias.shape, generator=gen))
            elif isinstance(module, nn.MultiheadAttention):
                bound = math.sqrt(6.0 / (2 * module.embed_dim))
                uniform_(module.in_proj_weight, bound)
                uniform_(module.in_proj_bias, 0.1)
            elif isinstance(module, WeightNormLSTM):
                for v in (module.weight_ih_l0_v, module.weight_hh_l0_v):
                    v.copy_(torch.randn(v.shape, generator=gen))
                # Row norms around 1 keep the gates in their sensitive range.
                for g in (module.weight_ih_l0_g, module.weight_hh_l0_g):
                    g.copy_(0.5 + torch.rand(g.shape, generator=gen))
                uniform_(module.bias_ih_l0, 0.1)
                uniform_(module.bias_hh_l0, 0.1)
    return model


def seeded_model(config, seed: int) -> HMDPoserNet:
    """The eval-mode random model make_random.py and make_fixtures.py export for (config, seed).

    One definition, so add_weights.py can rebuild the same weights for an existing directory.
    """
    # The constructor's own draws are all overwritten; seeding it anyway keeps runs reproducible
    # should a parameter ever escape randomize_.
    torch.manual_seed(seed)
    return randomize_(HMDPoserNet(config), seed).eval()
