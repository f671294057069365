#!/usr/bin/env python3
"""Independent METRO-style check of `edmc eval` (issue 2): its own OBJ reader, its own area-uniform
sampling (numpy's RNG, not edmc's), its own exact point-to-triangle distance, brute force over
all triangles (no BVH). Prints the paper's sequence RMSE (method.md 8) for a source folder and a
decoded folder (e.g. the output of `edmc decode`).

    apt-get install -y python3-numpy   # development only; not needed to build or test edmc
    scripts/metro_check.py SOURCE_DIR DECODED_DIR [--samples-per-frame 3000]
"""
import argparse
import os
import re

import numpy as np


def read_obj(path):
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith('v '):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith('f '):
                idx = [int(tok.split('/')[0]) - 1 for tok in line.split()[1:]]
                for k in range(1, len(idx) - 1):
                    faces.append([idx[0], idx[k], idx[k + 1]])
    v = np.array(verts, dtype=np.float64)
    f = np.array(faces, dtype=np.int64)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    keep = np.linalg.norm(np.cross(b - a, c - a), axis=1) > 0
    return v, f[keep]


def frames(folder):
    names = [n for n in os.listdir(folder) if n.endswith('.obj')]
    key = lambda n: [int(t) if t.isdigit() else t for t in re.split(r'(\d+)', n)]
    return [os.path.join(folder, n) for n in sorted(names, key=key)]


def sample(v, f, n, rng):
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    tri = rng.choice(len(f), size=n, p=area / area.sum())
    r1, r2 = rng.random(n), rng.random(n)
    s = np.sqrt(r1)
    return (1 - s)[:, None] * a[tri] + (s * (1 - r2))[:, None] * b[tri] + (s * r2)[:, None] * c[tri]


def point_triangle_distance(p, a, b, c):
    """Exact distance from one point p to every triangle (a, b, c): the minimum over the
    triangle's interior projection and its three edges."""
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    n /= np.linalg.norm(n, axis=1)[:, None]
    d_plane = np.einsum('ij,ij->i', p - a, n)
    q = p - d_plane[:, None] * n
    # barycentric test of the projection
    v0, v1, v2 = ab, ac, q - a
    d00, d01, d11 = (v0 * v0).sum(1), (v0 * v1).sum(1), (v1 * v1).sum(1)
    d20, d21 = (v2 * v0).sum(1), (v2 * v1).sum(1)
    den = d00 * d11 - d01 * d01
    bv = (d11 * d20 - d01 * d21) / den
    bw = (d00 * d21 - d01 * d20) / den
    inside = (bv >= 0) & (bw >= 0) & (bv + bw <= 1)
    best = np.where(inside, np.abs(d_plane), np.inf)
    for s, e in ((a, b), (b, c), (c, a)):
        se = e - s
        t = np.clip(((p - s) * se).sum(1) / (se * se).sum(1), 0, 1)
        best = np.minimum(best, np.linalg.norm(p - (s + t[:, None] * se), axis=1))
    return best.min()


def directed_rms(va, fa, vb, fb, n, rng):
    pts = sample(va, fa, n, rng)
    a, b, c = vb[fb[:, 0]], vb[fb[:, 1]], vb[fb[:, 2]]
    d = np.array([point_triangle_distance(p, a, b, c) for p in pts])
    return np.sqrt((d * d).mean())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('source')
    ap.add_argument('decoded')
    ap.add_argument('--samples-per-frame', type=int, default=3000)
    args = ap.parse_args()
    src, dec = frames(args.source), frames(args.decoded)
    assert len(src) == len(dec), 'frame counts differ'
    rng = np.random.default_rng(12345)
    fwd, bwd, lo, hi = [], [], None, None
    for s, d in zip(src, dec):
        vs, fs = read_obj(s)
        vd, fd = read_obj(d)
        lo = vs.min(0) if lo is None else np.minimum(lo, vs.min(0))
        hi = vs.max(0) if hi is None else np.maximum(hi, vs.max(0))
        fwd.append(directed_rms(vs, fs, vd, fd, args.samples_per_frame, rng))
        bwd.append(directed_rms(vd, fd, vs, fs, args.samples_per_frame, rng))
        print(f'{os.path.basename(s)}: rms_source_to_decoded {fwd[-1]:.6e} rms_decoded_to_source {bwd[-1]:.6e}')
    rmse = max(sum(fwd), sum(bwd)) / len(src)
    diag = np.linalg.norm(hi - lo)
    print(f'rmse_seq {rmse:.6e}  rmse_seq_over_diag {rmse / diag:.6e}  diag {diag:.6g}')


if __name__ == '__main__':
    main()
