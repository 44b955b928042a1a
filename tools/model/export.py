"""Export a checkpoint in the official key layout (e.g. one trained by this project) to a model directory.

Example: python3 tools/model/export.py run/epoch_400.pt models/local/mine --source trained-by-hmdposer
Official checkpoints should go through import_official.py, which fixes the provenance fields.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hmdposer_model import OFFICIAL, export_model_dir
from hmdposer_model.checkpoint import CheckpointError, load_checkpoint
from hmdposer_model.config import ConfigInferenceError
from hmdposer_model.manifest import BODY_MODEL_KINDS, ManifestError, PROVENANCE_SOURCES


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("checkpoint", type=Path)
    parser.add_argument("out_dir", type=Path)
    parser.add_argument("--source", choices=PROVENANCE_SOURCES, default="trained-by-hmdposer")
    parser.add_argument("--body-model", choices=BODY_MODEL_KINDS, default="smplh-neutral")
    parser.add_argument("--body-file", help="body model file already placed in OUT_DIR (e.g. body.npz)")
    parser.add_argument("--nhead", type=int, default=OFFICIAL.nhead)
    args = parser.parse_args()
    try:
        model, digest = load_checkpoint(args.checkpoint, nhead=args.nhead)
        provenance = {
            "source": args.source,
            "checkpoint": args.checkpoint.name,
            "checkpoint_sha256": digest,
            "tool": "tools/model/export.py",
        }
        manifest = export_model_dir(model, args.out_dir, provenance, args.body_model, args.body_file)
    except (CheckpointError, ConfigInferenceError, ManifestError) as err:
        sys.exit(f"export: {err}")
    print(f"wrote {args.out_dir} (onnx sha256 {manifest['onnx_sha256']})")


if __name__ == "__main__":
    main()
