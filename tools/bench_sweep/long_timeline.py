#!/usr/bin/env python3
"""One long timeline with the content of a whole sweep: variation k's keyframes and speech
line, shifted to start at k times the variation's duration. Reads the sweep file (the
base timeline's keyframes, duration and speech) and its manifest (what each variation
got); the sweep's variables here are the ones tools/bench_sweep/sweep.yaml names.

  long_timeline.py SWEEP.yaml MANIFEST.jsonl > long.yaml
"""
import json
import sys


def main():
    sweep_path, manifest_path = sys.argv[1:3]
    rows = [json.loads(line) for line in open(manifest_path)][1:]
    keyframes, speech = [], []
    length = 3.0
    for row in rows:
        start = row["variation"] * length
        a, nod = row["amplitude"], row["nod"]
        keyframes += [
            {"time": start, "yaw": 0, "pitch": 0, "expression": {"neutral": 1}},
            {"time": start + 1, "yaw": a, "pitch": nod, "expression": row["mood"]},
            {"time": start + 2, "yaw": -a, "pitch": -nod, "expression": {"neutral": 1}},
        ]
        speech.append({"time": start + 0.2, "text": row["text"], "voice": row["voice"]})
    out = ["format: omokage-timeline/1", "actor: builtin:synthetic",
           "video: {width: 480, height: 480, fps: 30}",
           "duration: %g" % (length * len(rows)), "smooth: true",
           'background: "#1c2230"', "keyframes:"]
    out += ["  - " + json.dumps(k) for k in keyframes]
    out += ["speech:"] + ["  - " + json.dumps(s) for s in speech]
    print("\n".join(out))


if __name__ == "__main__":
    main()
