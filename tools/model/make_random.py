"""Write a random-weight model directory (benchmarks, smoke tests): official or tiny size.

Example: python3 tools/model/make_random.py --preset official models/local/official-random
"""

from __future__ import annotations

import argparse
from pathlib import Path


from hmdposer_model import OFFICIAL, TINY, export_model_dir
from hmdposer_model.manifest import BODY_MODEL_KINDS
from hmdposer_model.randomize import seeded_model

PRESETS = {"official": OFFICIAL, "tiny": TINY}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out_dir", type=Path)
    parser.add_argument("--preset", choices=sorted(PRESETS), default="official")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--body-model", choices=BODY_MODEL_KINDS, default="smplh-neutral")
    args = parser.parse_args()

    model = seeded_model(PRESETS[args.preset], args.seed)
    provenance = {
        "source": "random-init",
        "tool": "tools/model/make_random.py",
        "preset": args.preset,
        "seed": args.seed,
    }
    export_model_dir(model, args.out_dir, provenance, body_model_kind=args.body_model)
    print(f"wrote {args.out_dir} ({args.preset}, seed {args.seed})")


if __name__ == "__main__":
    main()
