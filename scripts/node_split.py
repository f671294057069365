#!/usr/bin/env python3
"""Counts key nodes on head/torso against limbs (docs/studio.md, "Optimised key nodes").

    python3 scripts/node_split.py NODES.csv FRAME.obj [MORE_NODES.csv ...]

NODES.csv is what `edmc-studio --nodes-csv` writes (node, vertex, x, y, z, ...: the nodes in the
frame shown), FRAME.obj the source frame they are shown on (y up). The rule, on the frame's
vertices:

  * H = the body's height (largest minus smallest y), y0 its lowest y.
  * Legs: nodes lower than the hips, y < y0 + 0.47 H (the crotch of an adult is at ~0.47 H).
  * The body's vertical axis goes through the median x and z of the vertices in the chest band
    y0 + [0.55, 0.75] H (the median, not the mean, so an arm in the band barely moves it).
  * Head/torso: nodes at or above the hips within 0.11 H of that axis (~19 cm on a 1.75 m
    person: the half-width of the chest, inside the shoulders); arms: the other nodes above the
    hips. Limbs = arms + legs.

Prints one line per CSV: the node count, head/torso, limbs (arms + legs), and the share of
each. Only the standard library: the project has no Python dependencies.
"""
import csv
import math
import statistics
import sys


def read_obj_vertices(path):
    vs = []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                x, y, z = map(float, line.split()[1:4])
                vs.append((x, y, z))
    return vs


def body_frame(vertices):
    ys = [v[1] for v in vertices]
    y0, height = min(ys), max(ys) - min(ys)
    band = [v for v in vertices if y0 + 0.55 * height <= v[1] <= y0 + 0.75 * height]
    axis = (statistics.median(v[0] for v in band), statistics.median(v[2] for v in band))
    return y0, height, axis


def classify(node, y0, height, axis):
    x, y, z = node
    if y < y0 + 0.47 * height:
        return "legs"
    if math.hypot(x - axis[0], z - axis[1]) <= 0.11 * height:
        return "head/torso"
    return "arms"


def count(nodes_csv, y0, height, axis):
    parts = {"head/torso": 0, "arms": 0, "legs": 0}
    with open(nodes_csv) as f:
        for row in csv.DictReader(f):
            parts[classify((float(row["x"]), float(row["y"]), float(row["z"])), y0, height, axis)] += 1
    return parts


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 1
    y0, height, axis = body_frame(read_obj_vertices(argv[2]))
    print(f"body height {height:.3f}, hips at y = {y0 + 0.47 * height:.3f}, axis x = {axis[0]:.3f}, z = {axis[1]:.3f}")
    for path in [argv[1]] + argv[3:]:
        p = count(path, y0, height, axis)
        n = sum(p.values())
        limbs = p["arms"] + p["legs"]
        print(f"{path}: {n} nodes, head/torso {p['head/torso']} ({100 * p['head/torso'] / max(n, 1):.0f} %), "
              f"limbs {limbs} ({100 * limbs / max(n, 1):.0f} %: arms {p['arms']}, legs {p['legs']})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
