#!/usr/bin/python3
"""Independent check of `edmc eval --mpeg`: MPEG D1/D2 PSNR written from the definitions alone.

usage: scripts/mpeg_check.py SOURCE_DIR DECODED_DIR [--grid N] [--peak P|side|diag]
                             [--compare EDMC.json] [--tolerance DB] [--frames N] [--no-vertices]

SOURCE_DIR and DECODED_DIR hold OBJ frames (v and f lines; `edmc decode` writes them), paired in
natural file-name order. Nothing here comes from edmc's code: its own OBJ reader and cleaning,
its own grid sampling (numpy, vectorised over faces), scipy's k-d tree for the nearest points.

Definitions (docs/results.md (issue 18)): the sampling grid spans the source sequence's bounding box
with step (largest side) / (grid - 1); each face is hit by the grid lines along the axis nearest
its normal (V-DMC mmetric `sample --mode grid --useNormal`; nodes on an edge count), each hit
carries the face normal; the
vertices the faces use are added with area-weighted normals; identical points merge (mean
normal). Per direction A -> B: nearest b of every a, D1 = mean |a-b|^2, D2 = mean ((a-b).n_b)^2.
Symmetric MSE = max of the directions; PSNR = 10 log10(3 p^2 / MSE), p the peak (default the
box's largest side, V-DMC's choice); sequence = mean of the frames' PSNR.

With --compare, exits 1 if any frame's D1 or D2 PSNR differs from edmc's by more than
--tolerance dB (default 0.1). Needs python3-numpy and python3-scipy.
"""
import argparse
import json
import os
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

MAX_PSNR = 999.99
EDGE_SLACK = 1e-12  # a grid node on an edge belongs to the face


def natural_key(name):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def list_frames(folder):
    names = [n for n in os.listdir(folder) if n.lower().endswith(".obj")]
    return [os.path.join(folder, n) for n in sorted(names, key=natural_key)]


def read_obj(path):
    """Vertices (float32, as edmc stores them) and triangles (fan-split polygons, 0-based)."""
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = []
                for token in line.split()[1:]:
                    i = int(token.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                for k in range(1, len(idx) - 1):
                    faces.append((idx[0], idx[k], idx[k + 1]))
    return np.asarray(verts, dtype=np.float32), np.asarray(faces, dtype=np.int64).reshape(-1, 3)


def clean(verts, faces):
    """Drops faces with a repeated corner, no area, or the vertex set of an earlier face."""
    ok = (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])
    faces = faces[ok]
    v = verts.astype(np.float64)
    cross = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    faces = faces[np.linalg.norm(cross, axis=1) > 0]
    _, first = np.unique(np.sort(faces, axis=1), axis=0, return_index=True)
    return faces[np.sort(first)]


def grid_points(v, faces, origin, step, lines):
    """Hits of the grid lines along each face's dominant normal axis, with the face normals."""
    a, b, c = v[faces[:, 0]], v[faces[:, 1]], v[faces[:, 2]]
    n = np.cross(b - a, c - a)
    k = np.argmax(np.abs(n), axis=1)  # first maximum: ties go to the lower axis
    i = np.where(k == 0, 1, 0)
    j = np.where(k == 2, 1, 2)
    rows = np.arange(len(faces))

    def axis(m, ax):
        return m[rows, ax]

    lo_i = np.minimum(np.minimum(axis(a, i), axis(b, i)), axis(c, i))
    hi_i = np.maximum(np.maximum(axis(a, i), axis(b, i)), axis(c, i))
    lo_j = np.minimum(np.minimum(axis(a, j), axis(b, j)), axis(c, j))
    hi_j = np.maximum(np.maximum(axis(a, j), axis(b, j)), axis(c, j))
    u0 = np.maximum(-lines, np.ceil((lo_i - origin[i]) / step))
    u1 = np.minimum(2 * lines - 1, np.floor((hi_i - origin[i]) / step))
    v0 = np.maximum(-lines, np.ceil((lo_j - origin[j]) / step))
    v1 = np.minimum(2 * lines - 1, np.floor((hi_j - origin[j]) / step))
    nu = np.maximum(u1 - u0 + 1, 0).astype(np.int64)
    nv = np.maximum(v1 - v0 + 1, 0).astype(np.int64)
    counts = nu * nv
    f = np.repeat(rows, counts)
    local = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    uu = u0[f] + local % nu[f]
    vv = v0[f] + local // nu[f]
    fi, fj, fk = i[f], j[f], k[f]
    qi = origin[fi] + uu * step
    qj = origin[fj] + vv * step
    ai, aj = a[f, fi], a[f, fj]
    ei, ej = b[f, fi] - ai, b[f, fj] - aj
    gi, gj = c[f, fi] - ai, c[f, fj] - aj
    det = ei * gj - gi * ej
    wb = ((qi - ai) * gj - gi * (qj - aj)) / det
    wc = (ei * (qj - aj) - (qi - ai) * ej) / det
    wa = 1 - wb - wc
    inside = (wa >= -EDGE_SLACK) & (wb >= -EDGE_SLACK) & (wc >= -EDGE_SLACK)
    f, fi, fj, fk = f[inside], fi[inside], fj[inside], fk[inside]
    pts = np.empty((len(f), 3))
    pts[np.arange(len(f)), fi] = qi[inside]
    pts[np.arange(len(f)), fj] = qj[inside]
    pts[np.arange(len(f)), fk] = wa[inside] * a[f, fk] + wb[inside] * b[f, fk] + wc[inside] * c[f, fk]
    unit = n / np.linalg.norm(n, axis=1)[:, None]
    return pts.astype(np.float32), unit[f].astype(np.float32)


def sample(verts, faces, origin, step, lines, vertices=True):
    v = verts.astype(np.float64)
    pts, nrm = grid_points(v, faces, origin, step, lines)
    if not vertices:  # mmetric's grid sampling proper, without the vertices edmc adds
        uniq, inverse = np.unique(pts, axis=0, return_inverse=True)
        summed = np.zeros((len(uniq), 3))
        np.add.at(summed, inverse.reshape(-1), nrm.astype(np.float64))
        return uniq, summed / np.maximum(np.linalg.norm(summed, axis=1), 1e-300)[:, None]
    used = np.unique(faces)
    vn = np.zeros_like(v)
    cross = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    for corner in range(3):
        np.add.at(vn, faces[:, corner], cross)
    length = np.linalg.norm(vn, axis=1)
    vn = np.where(length[:, None] > 0, vn / np.maximum(length, 1e-300)[:, None], 0)
    pts = np.concatenate([pts, verts[used]])
    nrm = np.concatenate([nrm, vn[used].astype(np.float32)])
    uniq, inverse = np.unique(pts, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    summed = np.zeros((len(uniq), 3))
    np.add.at(summed, inverse, nrm.astype(np.float64))
    length = np.linalg.norm(summed, axis=1)
    merged = np.where(length[:, None] > 0, summed / np.maximum(length, 1e-300)[:, None], 0)
    return uniq, merged


def directed(a_pts, b_pts, b_nrm):
    _, idx = cKDTree(b_pts.astype(np.float64)).query(a_pts.astype(np.float64))
    e = a_pts.astype(np.float64) - b_pts[idx].astype(np.float64)
    d1 = np.sum(e * e, axis=1)
    n = b_nrm[idx]
    along = np.sum(e * n, axis=1)
    d2 = np.where(np.sum(n * n, axis=1) > 0, along * along, d1)
    return d1.mean(), d2.mean()


def psnr(mse, peak):
    return MAX_PSNR if mse <= 0 else min(MAX_PSNR, 10 * np.log10(3 * peak * peak / mse))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source")
    ap.add_argument("decoded")
    ap.add_argument("--grid", type=int, default=1024)
    ap.add_argument("--peak", default="side")
    ap.add_argument("--frames", type=int, default=0, help="compare only the first N frames")
    ap.add_argument("--no-vertices", action="store_true", help="grid points only (mmetric), to see what the vertices add")
    ap.add_argument("--compare", help="edmc eval --mpeg --json output to check against")
    ap.add_argument("--tolerance", type=float, default=0.1)
    args = ap.parse_args()
    src_paths, dec_paths = list_frames(args.source), list_frames(args.decoded)
    if args.frames:
        src_paths, dec_paths = src_paths[: args.frames], dec_paths[: args.frames]
    if len(src_paths) != len(dec_paths) or not src_paths:
        sys.exit(f"{len(src_paths)} source frames, {len(dec_paths)} decoded")
    sources = [read_obj(p) for p in src_paths]
    lo = np.min([v[np.unique(clean(v, f))].min(axis=0) for v, f in sources], axis=0).astype(np.float64)
    hi = np.max([v[np.unique(clean(v, f))].max(axis=0) for v, f in sources], axis=0).astype(np.float64)
    step = (hi - lo).max() / (args.grid - 1)
    peak = {"side": (hi - lo).max(), "diag": np.linalg.norm(hi - lo)}.get(args.peak)
    peak = float(args.peak) if peak is None else peak
    rows = []
    for t, ((sv, sf), dp) in enumerate(zip(sources, dec_paths)):
        dv, df = read_obj(dp)
        s_pts, s_nrm = sample(sv, clean(sv, sf), lo, step, args.grid, not args.no_vertices)
        d_pts, d_nrm = sample(dv, clean(dv, df), lo, step, args.grid, not args.no_vertices)
        sd1, sd2 = directed(s_pts, d_pts, d_nrm)
        ds1, ds2 = directed(d_pts, s_pts, s_nrm)
        d1, d2 = max(sd1, ds1), max(sd2, ds2)
        rows.append((t, len(s_pts), len(d_pts), d1, psnr(d1, peak), d2, psnr(d2, peak)))
    print(f"peak {peak:.6g}, grid {args.grid}, step {step:.6g}")
    print(" frame  src_points  dec_points      D1 MSE  D1 PSNR      D2 MSE  D2 PSNR")
    for r in rows:
        print("%6d  %10d  %10d  %10.4e  %7.3f  %10.4e  %7.3f" % r)
    mean1 = np.mean([r[4] for r in rows])
    mean2 = np.mean([r[6] for r in rows])
    print(f"D1 PSNR (mean over frames) {mean1:.4f} dB   D2 PSNR {mean2:.4f} dB")
    if not args.compare:
        return
    edmc = json.load(open(args.compare))
    worst = 0.0
    for r, f in zip(rows, edmc["per_frame"]):
        worst = max(worst, abs(r[4] - f["d1_psnr"]), abs(r[6] - f["d2_psnr"]))
    worst = max(worst, abs(mean1 - edmc["d1_psnr"]), abs(mean2 - edmc["d2_psnr"]))
    print(f"edmc: D1 {edmc['d1_psnr']:.4f} dB, D2 {edmc['d2_psnr']:.4f} dB; largest difference {worst:.4f} dB "
          f"(tolerance {args.tolerance})")
    if len(edmc["per_frame"]) != len(rows) or worst > args.tolerance:
        sys.exit(1)


if __name__ == "__main__":
    main()
