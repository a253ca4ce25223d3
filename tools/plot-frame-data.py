#!/usr/bin/env python3
"""Plots channels of a `render --data` file against time: yaw and pitch, the mouth
shapes' share of the expression, and the lips' opening in output pixels (the distance
between two feature points), with the spoken lines shaded.

    tools/plot-frame-data.py FRAMES.jsonl OUT.png [--lips UPPER LOWER]

Needs python3-matplotlib. The default lip points are the synthetic actor's middle inner
lip points (48 and 49)."""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data")
    parser.add_argument("out")
    parser.add_argument("--lips", nargs=2, type=int, default=[48, 49], metavar=("UPPER", "LOWER"))
    args = parser.parse_args()
    with open(args.data) as f:
        header = json.loads(f.readline())
        if header.get("format") not in ("omokage-frame-data/2", "omokage-frame-data/3"):
            raise SystemExit(f"{args.data}: not an omokage-frame-data/2 or /3 file")
        rows = [json.loads(line) for line in f]
    times = [r["time"] for r in rows]
    upper, lower = args.lips
    opening = [((r["points"][lower][0] - r["points"][upper][0]) ** 2 +
                (r["points"][lower][1] - r["points"][upper][1]) ** 2) ** 0.5 for r in rows]
    mouth = [sum(w for name, w in r["expression"].items() if name.startswith("mouth_"))
             for r in rows]
    fig, (angles, lips) = plt.subplots(2, 1, figsize=(9, 4.6), sharex=True)
    angles.plot(times, [r["yaw"] for r in rows], label="yaw")
    angles.plot(times, [r["pitch"] for r in rows], label="pitch")
    angles.set_ylabel("degrees")
    angles.legend(loc="upper right")
    lips.plot(times, opening, color="tab:red", label=f"lip opening (points {upper}-{lower}), px")
    share = lips.twinx()
    share.plot(times, mouth, color="tab:gray", linewidth=0.8, label="mouth shapes' weight")
    share.set_ylim(0, 1.05)
    share.set_ylabel("weight")
    lips.set_ylabel("pixels")
    lips.set_xlabel("seconds")
    lips.legend(loc="upper left", fontsize=8)
    share.legend(loc="upper right", fontsize=8)
    # Shade each spoken line and name it.
    start = None
    for r, t in zip(rows + [{"speech": ""}], times + [times[-1]]):
        if r["speech"] and start is None:
            start, text = t, r["speech"]
        elif not r["speech"] and start is not None:
            for axis in (angles, lips):
                axis.axvspan(start, t, color="tab:blue", alpha=0.08)
            angles.text(start, angles.get_ylim()[1], " " + text[:40], va="top", fontsize=7)
            start = None
    fig.suptitle(f"{args.data}: {header['frames']} frames at {header['fps']} fps", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
