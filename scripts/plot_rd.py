#!/usr/bin/env python3
"""Plots the rate-distortion curves of `edmc-bench residuals` (its markdown report) with gnuplot.

usage: scripts/plot_rd.py REPORT.md OUTDIR   (needs gnuplot: apt-get install gnuplot-nox)
Writes OUTDIR/rd_<sequence>.png: Draco all-intra qp 8..12, ED over residual steps, ED over node
counts, and the --max-error point; RMSE / diagonal on a log axis against bpvf.
"""
import os
import re
import subprocess
import sys
import tempfile


def parse(report):
    seqs, name = {}, None
    for line in open(report):
        m = re.match(r"### (\S+)", line)
        if m:
            name = m.group(1)
            seqs.setdefault(name, [])
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if name and len(cells) > 6 and re.match(r"[\d.]+$", cells[1]):
            seqs[name].append((cells[0], float(cells[1]), float(cells[5])))
    return seqs


def series(rows):
    draco = [r for r in rows if r[0].startswith("Draco")]
    steps = [r for r in rows if "residual off" in r[0] or "x auto" in r[0]]
    nodes = [r for r in rows if re.match(r"ED \d+, residual auto$", r[0]) or "1x auto" in r[0]]
    nodes.sort(key=lambda r: r[1])
    target = [r for r in rows if "max-error" in r[0]]
    return [("Draco all-intra, qp 8..12", draco), ("ED 150 nodes, residual step 4x..0.25x auto (and off)", steps),
            ("ED, residual auto, 50..300 nodes", nodes), ("ED, --max-error 0.0005", target)]


def plot(name, rows, out):
    tmp = tempfile.mkdtemp()
    plots = []
    for i, (title, pts) in enumerate(series(rows)):
        path = os.path.join(tmp, f"{i}.dat")
        with open(path, "w") as f:
            for _, x, y in pts:
                f.write(f"{x} {y}\n")
        style = "points pt 7 ps 1.6" if len(pts) == 1 else "linespoints pt 7"
        plots.append(f"'{path}' using 1:2 with {style} title '{title}'")
    script = f"""set terminal pngcairo size 900,560 font 'DejaVu Sans,11'
set output '{out}'
set title 'Rate-distortion, {name} (GoF 10, qp 10, adaptive R/T)'
set xlabel 'bits per vertex per frame (bpvf)'
set ylabel 'sequence RMSE / bbox diagonal'
set logscale y
set grid
set key top right
plot {', '.join(plots)}
"""
    subprocess.run(["gnuplot"], input=script.encode(), check=True)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    for name, rows in parse(sys.argv[1]).items():
        if rows:
            out = os.path.join(sys.argv[2], "rd_" + name.replace("/", "_").replace("tvm_", "") + ".png")
            plot(name, rows, out)
            print(out)


if __name__ == "__main__":
    main()
