"""Turn an official HMD-Poser checkpoint into a model directory (never downloads anything).

Example: python3 tools/model/import_official.py pretrained_model_protocol1.pt models/local/official
The checkpoint is a dict with 'state_dict' (as the official train.py saves it) or a bare
state_dict; it must load with strict=True into the config its tensor shapes imply.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hmdposer_model import OFFICIAL, export_model_dir
from hmdposer_model.checkpoint import CheckpointError, load_checkpoint
from hmdposer_model.config import ConfigInferenceError


def import_official(checkpoint: Path, out_dir: Path, nhead: int = OFFICIAL.nhead) -> dict:
    model, digest = load_checkpoint(checkpoint, nhead=nhead)
    provenance = {
        "source": "official-checkpoint",
        "checkpoint": Path(checkpoint).name,
        "checkpoint_sha256": digest,
        "tool": "tools/model/import_official.py",
        "upstream": "https://github.com/Pico-AI-Team/HMD-Poser (MIT)",
    }
    return export_model_dir(model, out_dir, provenance, body_model_kind="smplh-neutral")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("checkpoint", type=Path)
    parser.add_argument("out_dir", type=Path)
    parser.add_argument(
        "--nhead", type=int, default=OFFICIAL.nhead, help="attention heads (not visible in the shapes; official 8)"
    )
    args = parser.parse_args()
    try:
        manifest = import_official(args.checkpoint, args.out_dir, nhead=args.nhead)
    except (CheckpointError, ConfigInferenceError) as err:
        sys.exit(f"import_official: {err}")
    print(f"wrote {args.out_dir} (config {manifest['config']}, onnx sha256 {manifest['onnx_sha256']})")


if __name__ == "__main__":
    main()
