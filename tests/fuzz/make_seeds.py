#!/usr/bin/env python3
"""Regenerates the seed corpora of tests/fuzz/corpus (small files only, synthetic meshes).

    python3 tests/fuzz/make_seeds.py build/app/edmc

A UV sphere of 98 vertices, stretched a little more each frame, is encoded in the stream's
modes (Huffman and adaptive R/T, residuals, two GoFs with a simplification layout, all-intra),
so the stream fuzzer starts from every chunk type; a second sequence, where a small sphere
appears and goes, gives refinement, patch and deleted-face chunks. OBJ and PLY seeds are frames of it plus
hand-written files with the syntax the readers accept (polygons, v/vt/vn, comments, CRLF).
"""
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def sphere(frame, rings=8, segments=12):
    stretch = 1.0 + 0.05 * frame
    verts = [(0.0, stretch, 0.0)]
    for r in range(1, rings):
        phi = math.pi * r / rings
        for s in range(segments):
            theta = 2 * math.pi * s / segments + 0.02 * frame * r
            verts.append((math.sin(phi) * math.cos(theta), stretch * math.cos(phi), math.sin(phi) * math.sin(theta)))
    verts.append((0.0, -stretch, 0.0))
    faces, bottom = [], len(verts) - 1
    ring = lambda r, s: 1 + (r - 1) * segments + s % segments
    for s in range(segments):
        faces.append((0, ring(1, s), ring(1, s + 1)))
        faces.append((bottom, ring(rings - 1, s + 1), ring(rings - 1, s)))
    for r in range(1, rings - 1):
        for s in range(segments):
            a, b, c, d = ring(r, s), ring(r, s + 1), ring(r + 1, s), ring(r + 1, s + 1)
            faces += [(a, c, b), (b, c, d)]
    return verts, faces


def with_satellite(frame):
    """The sphere, and in frames 1 and 2 a small second sphere beside it: surface that appears
    and goes inside a GoF, so the encoder sends a patch and deleted faces (format 1.2)."""
    verts, faces = sphere(frame)
    if frame in (1, 2):
        small, small_faces = sphere(0, 5, 8)
        base = len(verts)
        verts = verts + [(0.3 * x + 1.8 + 0.1 * frame, 0.3 * y, 0.3 * z) for x, y, z in small]
        faces = faces + [(a + base, b + base, c + base) for a, b, c in small_faces]
    return verts, faces


def write_obj(path, verts, faces):
    with open(path, "w") as f:
        f.writelines("v %.6f %.6f %.6f\n" % v for v in verts)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)


def main():
    edmc = sys.argv[1] if len(sys.argv) > 1 else "build/app/edmc"
    out = {t: os.path.join(HERE, "corpus", t) for t in ("stream", "obj", "ply")}
    for d in out.values():
        os.makedirs(d, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        seq = os.path.join(tmp, "seq")
        os.makedirs(seq)
        for t in range(4):
            write_obj(os.path.join(seq, "f%d.obj" % t), *sphere(t))
        p_frames = ["--max-drift", "0", "--no-mode-decision", "--nodes", "12"]
        modes = {
            "huffman": ["--gof", "4", "--residual", "off"] + p_frames,
            "adaptive": ["--gof", "4", "--rt", "adaptive", "--residual", "off"] + p_frames,
            "adaptive_residual": ["--gof", "4", "--rt", "adaptive", "--residual", "0.002"] + p_frames,
            "huffman_residual": ["--gof", "4", "--residual", "0.002"] + p_frames,
            "two_gofs_simplify": ["--gof", "2", "--rt", "adaptive", "--node-layout", "simplify"] + p_frames,
            "intra": ["--intra", "--qp", "8"],
        }
        for name, flags in modes.items():
            subprocess.run([edmc, "encode", seq, "-o", os.path.join(out["stream"], name + ".edm"), "-y", "-q"] + flags,
                           check=True)
        edited = os.path.join(tmp, "edited")
        os.makedirs(edited)
        for t in range(4):
            write_obj(os.path.join(edited, "f%d.obj" % t), *with_satellite(t))
        subprocess.run([edmc, "encode", edited, "-o", os.path.join(out["stream"], "edits.edm"), "-y", "-q", "--gof", "4",
                        "--rt", "adaptive", "--residual", "0.002", "--patches", "always", "--refine", "always",
                        "--patch-threshold", "0.01"] + p_frames, check=True)
        subprocess.run([edmc, "decode", os.path.join(out["stream"], "intra.edm"), "-o", os.path.join(tmp, "ply"),
                        "--format", "ply", "-q"], check=True)
        os.replace(os.path.join(tmp, "ply", "frame_0000.ply"), os.path.join(out["ply"], "sphere_binary.ply"))
    write_obj(os.path.join(out["obj"], "sphere.obj"), *sphere(0, 4, 6))
    with open(os.path.join(out["obj"], "syntax.obj"), "w", newline="") as f:
        f.write("# comment\r\nmtllib a.mtl\r\no thing\r\nv 0 0 0\r\nv 1 0 0 1\r\nv 1 1 0 0.5 0.5 0.5\r\n"
                "v 0 1 0\r\nvt 0 0\r\nvn 0 0 1\r\ng side\r\nusemtl m\r\nf 1/1/1 2/1/1 3/1/1 4/1/1\r\n"
                "f 1//1 3//1 4//1\r\nf +1/1 2/1 3/1\r\ns off\r\nl 1 2\r\n")
    with open(os.path.join(out["ply"], "ascii.ply"), "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment seed\nelement vertex 4\nproperty float x\nproperty float y\n"
                "property float z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n3 0 1 2\n4 0 2 3 1\n")


if __name__ == "__main__":
    main()
