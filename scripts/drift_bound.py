#!/usr/bin/env python3
"""Issue 16's drift bound: with `--gof 10 --nodes 150 --qp 10`, no frame may end above 4x its
GoF's I-frame error (symmetric METRO RMS, `edmc eval`) unless it was refined, patched or cut.

    python3 scripts/drift_bound.py [--edmc build/app/edmc] [--data ../shared/data] [--out DIR]
                                   [--frames N] [SEQUENCE ...]

For each sequence: encode, `edmc eval --json` for the per-frame errors, `edmc info` for each
frame's edits (split edges, deleted faces, patch vertices); prints per sequence the worst ratio
of a P-frame's error to its GoF's I-frame error, and every frame above 4x without an edit.
Exit status 1 when some frame breaks the bound.
"""
import argparse
import json
import os
import subprocess
import sys

SEQUENCES = ["tvm/dancer", "tvm/basketball_player", "samba", "samba_tvm", "cesiumman"]
FLAGS = ["--gof", "10", "--nodes", "150", "--qp", "10"]


def frame_edits(edmc, stream):
    """Per frame index: (type, edited) from `edmc info`'s frame table."""
    out = subprocess.run([edmc, "info", stream], check=True, capture_output=True, text=True).stdout
    edits, in_table = {}, False
    for line in out.splitlines():
        cols = line.split()
        if cols[:2] == ["frame", "type"]:
            in_table = True
            continue
        if in_table and len(cols) >= 12 and cols[0].isdigit():
            split, deleted, patch = (int(c) for c in cols[-3:])
            edits[int(cols[0])] = (cols[1], split + deleted + patch > 0)
        elif in_table and not cols:
            in_table = False
    return edits


def check(edmc, data, seq, out, frames):
    name = seq.replace("/", "_")
    stream, report = os.path.join(out, name + ".edm"), os.path.join(out, name + ".json")
    rng = ["--frames", ":%d" % frames] if frames else []
    subprocess.run([edmc, "encode", os.path.join(data, seq), "-o", stream, "-y", "-q"] + FLAGS + rng, check=True)
    subprocess.run([edmc, "eval", os.path.join(data, seq), stream, "--json", report, "-y", "-q"] + rng,
                   check=True, stdout=subprocess.DEVNULL)
    per_frame = json.load(open(report))["per_frame"]
    edits = frame_edits(edmc, stream)
    worst, broken, i_error = 0.0, [], None
    for f in per_frame:
        if f["type"] == "I":
            i_error = f["rms_sym"]
            continue
        ratio = f["rms_sym"] / max(i_error, 1e-30)
        edited = edits.get(f["frame"], ("P", False))[1]
        worst = max(worst, ratio)
        if ratio > 4 and not edited:
            broken.append((f["frame"], ratio))
    i_count = sum(1 for f in per_frame if f["type"] == "I")
    print("%-24s frames %3d  I %2d  worst P / I-frame error %5.2f  above 4x without an edit: %s"
          % (seq, len(per_frame), i_count, worst, ", ".join("%d (%.1fx)" % b for b in broken) or "none"))
    return not broken


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--edmc", default="build/app/edmc")
    p.add_argument("--data", default="../shared/data")
    p.add_argument("--out", default="out/drift_bound")
    p.add_argument("--frames", type=int, default=0, help="first N frames only (0 = all)")
    p.add_argument("sequences", nargs="*", default=SEQUENCES)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    ok = all([check(a.edmc, a.data, s, a.out, a.frames) for s in a.sequences])
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
