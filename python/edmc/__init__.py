"""edmc from Python: encode, decode and evaluate human dynamic meshes (docs/python.md).

    import edmc
    data = edmc.encode("../shared/data/tvm/dancer", gof=10, nodes=150)   # or [(vertices, faces), ...]
    for vertices, faces, frame_type in edmc.decode(data):                  # or a path to an .edm
        ...
    report = edmc.evaluate("../shared/data/tvm/dancer", data, mpeg=True)    # edmc eval's JSON as a dict
    edmc.info("seq.edm")

Frames are (vertices, faces) pairs: vertices an (n, 3) float array, faces an (m, 3) integer array
of 0-based vertex indices (anything with .vertices and .faces, such as a trimesh.Trimesh, works
too). Errors raise edmc.Error subclasses carrying the CLI's messages. encode and evaluate run with
the GIL released and stop on Ctrl-C (KeyboardInterrupt).
"""
import os

from . import _edmc
from ._edmc import (BadInputError, CancelledError, CorruptStreamError, Error, InternalError, OutputError,
                    UsageError)

__version__ = _edmc.__version__
__all__ = ["encode", "decode", "evaluate", "info", "read", "write", "Error", "UsageError", "BadInputError",
           "CorruptStreamError", "OutputError", "CancelledError", "InternalError"]


def _is_path(x):
    return isinstance(x, (str, os.PathLike))


def _pairs(frames):
    out = []
    for f in frames:
        if hasattr(f, "vertices") and hasattr(f, "faces"):
            out.append((f.vertices, f.faces))
        else:
            out.append(f)
    return out


def encode(frames, gof=10, nodes=150, *, qp=None, level=None, intra=False, node_layout=None, lambda_=None,
           key_frame=None, node_reuse=None, residual=None, max_error=None, max_drift=None, mode_decision=True,
           rt=None, segment=None, threads=0):
    """Encodes a sequence and returns the .edm stream as bytes.

    frames: a list of (vertices, faces) pairs, or a path (folder of .obj/.ply frames, printf pattern,
    or one mesh file). The options are `edmc encode`'s flags (None = the codec's default; see
    `edmc encode --help`); residual is "off", "auto" or a step relative to the bbox diagonal. The
    same input and options give the same bytes as the CLI.
    """
    opts = dict(gof=gof, nodes=nodes, qp=qp, level=level, intra=intra, node_layout=node_layout, lambda_=lambda_,
                key_frame=key_frame, node_reuse=node_reuse, max_error=max_error, max_drift=max_drift,
                mode_decision=mode_decision, rt=rt, segment=segment, threads=threads,
                residual=None if residual is None else str(residual))
    if _is_path(frames):
        return _edmc.encode_path(os.fspath(frames), opts)
    return _edmc.encode_frames(_pairs(frames), opts)


def _open(stream):
    if _is_path(stream):
        return _edmc.Decoder.from_path(os.fspath(stream))
    return _edmc.Decoder.from_bytes(bytes(stream))


def decode(stream):
    """Iterates the frames of a stream (bytes or a path to an .edm) as (vertices, faces, frame_type):
    float32 (n, 3), int64 (m, 3), and "I" or "P". One GoF is decoded at a time. The stream is
    parsed and checked before the first frame, so a corrupt one raises here, not mid-way."""
    decoder = _open(stream)

    def frames():
        for g in range(decoder.gofs):
            yield from decoder.decode_gof(g)

    return frames()


def info(stream):
    """The header and frame table of a stream (bytes or a path), as `edmc info` shows them."""
    return _open(stream).info()


def _input(x, allow_stream):
    if _is_path(x):
        return os.fspath(x), "path"
    if allow_stream and isinstance(x, (bytes, bytearray, memoryview)):
        return bytes(x), "stream"
    return _pairs(x), "frames"


def evaluate(source, decoded, *, mpeg=False, peak="side", mpeg_grid=1024, samples=10, threads=0):
    """`edmc eval SOURCE DECODED` as a dict with the keys of its --json report.

    source: a path or a list of frames. decoded: a path (sequence or .edm), a list of frames, or
    stream bytes (from encode). mpeg=True adds D1/D2 MSE and PSNR; peak is "side" (the source
    sequence box's largest side, V-DMC's choice), "diag" or a number.
    """
    src, src_kind = _input(source, allow_stream=False)
    dec, dec_kind = _input(decoded, allow_stream=True)
    opts = dict(mpeg=mpeg, peak=str(peak), mpeg_grid=mpeg_grid, samples=samples, threads=threads)
    return _edmc.evaluate(src, src_kind, dec, dec_kind, opts)


def read(path):
    """The frames of a sequence (folder, printf pattern or mesh file) as (vertices, faces) pairs,
    validated and cleaned exactly as `edmc encode` reads them."""
    return _edmc.read_frames(os.fspath(path))


def write(path, vertices, faces, overwrite=False):
    """Writes one frame as .obj or binary .ply (by extension), atomically."""
    _edmc.write_frame(os.fspath(path), vertices, faces, overwrite)
