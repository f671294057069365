#!/usr/bin/env python3
"""Draws the paper's Fig. 4 and Fig. 6 from `edmc-bench layouts --plots DIR` with gnuplot.

usage: scripts/plot_layouts.py DIR FRAME.obj OUTDIR   (needs gnuplot: apt-get install gnuplot-nox)

DIR holds what the bench wrote: fig6_<sequence>.dat (sequence RMSE against the node count for
uniform's seed mean and min-max, simplify and admm) and fig4_<layout>_<nodes>.csv (the first
GoF's key nodes on tvm/dancer's decoded I-frame). FRAME.obj is dancer's first source frame (the
body's height and axis for scripts/node_split.py's head/torso-against-limbs rule).
Writes OUTDIR/fig6_layouts.png (one panel per sequence) and OUTDIR/fig4_layouts.png (admm and
uniform at 150 nodes, front view, nodes coloured by region, and the shares at 150/70/50 nodes).
"""
import glob
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import node_split  # noqa: E402  (the same rule as the studio's Fig. 4 count)


def fig6(data_dir, out):
    files = sorted(glob.glob(os.path.join(data_dir, "fig6_*.dat")))
    if not files:
        return None
    cols = 3
    rows = (len(files) + cols - 1) // cols
    panels = []
    for path in files:
        name = os.path.basename(path)[5:-4].replace("tvm_", "")
        panels.append(f"""set title '{name}'
plot '{path}' using 1:2:3:4 with yerrorlines pt 7 lw 2 title 'uniform (seed mean, min-max)', \\
     '' using 1:5 with linespoints pt 5 lw 2 title 'simplify', \\
     '' using 1:6 with linespoints pt 9 ps 1.4 lw 2 title 'admm'
""")
    script = f"""set terminal pngcairo size {480 * cols},{380 * rows} font 'DejaVu Sans,10'
set output '{out}'
set multiplot layout {rows},{cols} title 'Fig. 6: sequence RMSE / bbox diagonal against key nodes (GoF 10, qp 10, no residuals)'
set xlabel 'key nodes'
set ylabel 'RMSE / diag'
set termoption noenhanced
set format y '%.2e'
set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1
set grid
set key top right font ',8'
{''.join(panels)}unset multiplot
"""
    subprocess.run(["gnuplot"], input=script.encode(), check=True)
    return out


def shares(csv_path, frame):
    p = node_split.count(csv_path, *frame)
    n = max(sum(p.values()), 1)
    return p, n


def fig4(data_dir, obj, out):
    vertices = node_split.read_obj_vertices(obj)
    frame = node_split.body_frame(vertices)
    tmp = tempfile.mkdtemp()
    body = os.path.join(tmp, "body.dat")
    with open(body, "w") as f:
        for v in vertices[::7]:
            f.write(f"{v[0]} {v[1]}\n")
    panels, lines = [], []
    for layout in ("admm", "uniform"):
        csv_path = os.path.join(data_dir, f"fig4_{layout}_150.csv")
        if not os.path.exists(csv_path):
            return None
        split = {"head/torso": os.path.join(tmp, f"{layout}_core.dat"), "limbs": os.path.join(tmp, f"{layout}_limbs.dat")}
        with open(split["head/torso"], "w") as core, open(split["limbs"], "w") as limbs:
            for row in node_split.csv.DictReader(open(csv_path)):
                x, y, z = float(row["x"]), float(row["y"]), float(row["z"])
                part = node_split.classify((x, y, z), *frame)
                (core if part == "head/torso" else limbs).write(f"{x} {y}\n")
        text = []
        for n in (150, 70, 50):
            p, total = shares(os.path.join(data_dir, f"fig4_{layout}_{n}.csv"), frame)
            text.append(f"{n}: {100 * p['head/torso'] / total:.0f}% head/torso, "
                        f"{100 * (p['arms'] + p['legs']) / total:.0f}% limbs")
            lines.append(f"{layout} {n} nodes: head/torso {p['head/torso']}, arms {p['arms']}, legs {p['legs']}")
        title = "\\n".join([f"{layout}, 150 nodes"] + text)
        panels.append(f"""set title "{title}" font ',10'
plot '{body}' using 1:2 with dots lc rgb '#bbbbbb' notitle, \\
     '{split["head/torso"]}' using 1:2 with points pt 7 ps 1.1 lc rgb '#d62728' title 'head/torso', \\
     '{split["limbs"]}' using 1:2 with points pt 7 ps 1.1 lc rgb '#1f77b4' title 'limbs'
""")
    script = f"""set terminal pngcairo size 1000,760 font 'DejaVu Sans,10' noenhanced
set output '{out}'
set multiplot layout 1,2 title 'Fig. 4: key nodes on tvm/dancer (first GoF, front view)'
set size ratio -1
unset xtics
unset ytics
set key bottom center horizontal
{''.join(panels)}unset multiplot
"""
    subprocess.run(["gnuplot"], input=script.encode(), check=True)
    print("\n".join(lines))
    return out


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    data_dir, obj, out_dir = sys.argv[1:]
    for made in (fig6(data_dir, os.path.join(out_dir, "fig6_layouts.png")),
                 fig4(data_dir, obj, os.path.join(out_dir, "fig4_layouts.png"))):
        if made:
            print(made)


if __name__ == "__main__":
    main()
