"""Skeleton contact sheets (front and side views at several time steps) for eyeballing clips."""

from __future__ import annotations

import numpy as np

BONES = [(0, 1), (0, 2), (0, 3), (1, 4), (2, 5), (3, 6), (4, 7), (5, 8), (6, 9), (7, 10), (8, 11),
         (9, 12), (9, 13), (9, 14), (12, 15), (13, 16), (14, 17), (16, 18), (17, 19), (18, 20), (19, 21)]
LEFT = {1, 4, 7, 10, 13, 16, 18, 20}


def contact_sheet(joints, path, title, times, fps=60, heading=None):
    """joints [T,22,3] z-up world. Each column is one time; rows: front and side views in the
    body's heading frame (front: looking at the person; side: from their right)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frames = [min(int(t * fps), len(joints) - 1) for t in times]
    fig, axes = plt.subplots(2, len(frames), figsize=(1.5 * len(frames), 5.6), dpi=80)
    for col, f in enumerate(frames):
        j = joints[f]
        hips = j[1] - j[2]
        left = np.array([hips[0], hips[1], 0.0]) / max(np.linalg.norm(hips[:2]), 1e-9)
        fwd = np.cross(left, np.array([0.0, 0.0, 1.0]))
        centre = j[0] * np.array([1, 1, 0])
        rel = j - centre
        views = [(rel @ left, "front"), (rel @ fwd, "side")]  # front: body-left on the right; side: forward to the right
        for row, (x, name) in enumerate(views):
            ax = axes[row, col]
            z = rel[:, 2]
            for a, b in BONES:
                colour = "tab:red" if b in LEFT else "tab:blue"
                ax.plot([x[a], x[b]], [z[a], z[b]], color=colour, lw=2.0)
            ax.scatter(x, z, s=5, c="k", zorder=3)
            ax.axhline(0.0, color="0.5", lw=0.8)
            ax.set_xlim(-0.8, 0.8)
            ax.set_ylim(-0.05, 2.1)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            if row == 0:
                ax.set_title(f"{f / fps:.1f}s", fontsize=7)
            if col == 0:
                ax.set_ylabel(name, fontsize=7)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout(pad=0.3)
    fig.savefig(path)
    plt.close(fig)


# Contact sheets committed under docs/images/ (procedural clips only: nothing derived from the
# DeepMimic clips is committed). name: (seed, activities in order, seconds)
DOC_SHEETS = {
    "motion_locomotion": (21, ["idle", "walk", "turn", "jog", "walk"], 22.0),
    "motion_lower_body": (22, ["squat", "kneel", "lunge", "crouch", "jump", "kick"], 26.0),
    "motion_upper_body": (23, ["reach", "point", "wave", "two_hand", "lean", "dance"], 24.0),
}


def telling_times(clip) -> list[float]:
    """Two moments per activity (a third and two thirds in), jumps in flight, kicks at full
    extension: the frames that show what each activity looks like."""
    times = []
    for kind, start, end in clip["segments"]:
        events = [(k, at, p) for k, at, p in clip["events"] if start <= at < end]
        if events:
            for k, at, p in events[:2]:
                times.append(at + (0.15 if k == "jump" else p["duration"] / 2))
        else:
            times += [start + (end - start) / 3, start + 2 * (end - start) / 3]
    last = len(clip["joints"]) / 60 - 0.1
    return [t for t in times if t < last]


def main() -> None:
    import argparse
    import pathlib

    import procedural
    from skeleton import Body

    parser = argparse.ArgumentParser(description="render the documentation contact sheets")
    parser.add_argument("--out", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parents[2] / "docs" / "images")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    body = Body()
    for name, (seed, kinds, seconds) in DOC_SHEETS.items():
        clip = procedural.generate(body, np.random.default_rng(seed), seconds, kinds=kinds, in_order=True)
        times = telling_times(clip)
        title = " | ".join(f"{k} {a:.1f}-{b:.1f}s" for k, a, b in clip["segments"] if a < seconds)
        contact_sheet(clip["joints"], args.out / f"{name}.png", title, times)
        print(args.out / f"{name}.png")


if __name__ == "__main__":
    main()
