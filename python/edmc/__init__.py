"""edmc from Python: encode, decode and evaluate human dynamic meshes (docs/python.md).

    import edmc
    data = edmc.encode("../shared/data/tvm/dancer", gof=10, nodes=150)   # or [(vertices, faces), ...]
    for vertices, faces, frame_type in edmc.decode(data):                  # or a path to an .edm
        ...
    seq = edmc.open("seq.edm"); seq[12]; seq[10:20]                        # random access, per GoF
    report = edmc.evaluate("../shared/data/tvm/dancer", data, mpeg=True)    # edmc eval's JSON as a dict
    edmc.info("seq.edm")

Frames are (vertices, faces) pairs: vertices an (n, 3) float array, faces an (m, 3) integer array
of 0-based vertex indices. Mesh objects work too: trimesh-shaped (.vertices, .faces),
Open3D-shaped (.vertices, .triangles) and DracoPy-shaped (.points, .faces). Errors raise
edmc.Error subclasses carrying the CLI's messages. encode and evaluate run with the GIL released
and stop on Ctrl-C (KeyboardInterrupt).
"""
import collections
import os

import numpy as np

from . import _edmc
from ._edmc import (BadInputError, CancelledError, CorruptStreamError, Error, InternalError, OutputError,
                    UsageError)

__version__ = _edmc.__version__
__all__ = ["encode", "encode_options", "decode", "open", "Sequence", "DecodedFrame", "evaluate", "info", "read",
           "write", "export", "Error", "UsageError", "BadInputError", "CorruptStreamError", "OutputError", "CancelledError",
           "InternalError"]

# A decoded frame: unpacks as (vertices, faces, type), and has .vertices/.faces like a trimesh.
DecodedFrame = collections.namedtuple("DecodedFrame", "vertices faces type")

# (vertex attribute, face attribute) of the mesh objects accepted in place of a pair.
_MESH_SHAPES = (("vertices", "faces"), ("vertices", "triangles"), ("points", "faces"))


def _is_path(x):
    return isinstance(x, (str, os.PathLike))


def _pair(f):
    for va, fa in _MESH_SHAPES:
        if hasattr(f, va) and hasattr(f, fa):
            # Open3D's Vector3dVector and DracoPy's flat lists become (n, 3) arrays here.
            v, faces = np.asarray(getattr(f, va)), np.asarray(getattr(f, fa))
            return (v.reshape(-1, 3) if v.ndim == 1 else v, faces.reshape(-1, 3) if faces.ndim == 1 else faces)
    return f


def _pairs(frames):
    return [_pair(f) for f in frames]


def encode_options():
    """The options edmc.encode takes: one dict per `edmc encode` flag (name, flag, kind, metavar,
    default as the flag's text, help, input), from the table the CLI and the C++ API read."""
    return _edmc.encode_options()


def encode(source, /, gof=None, nodes=None, **options):
    """Encodes a sequence and returns the .edm stream as bytes.

    source: a list of (vertices, faces) pairs or mesh objects, or a path (folder of .obj/.ply
    frames, printf pattern, or one mesh file). Every `edmc encode` flag is a keyword, named as
    the flag with '_' for '-' (gof, nodes, qp, patches, refine, node_seed, frames, bbox_from, ...;
    edmc.encode_options() lists them with their help); lambda is also spelt lambda_. Unset
    options (or None) take the codec's default. Text options take the flag's words (patches=
    "always", refine=2, residual=0.0005); switches take True. The same input and options give
    the same bytes as the CLI.
    """
    options.update(gof=gof, nodes=nodes)  # positional too, as in earlier versions: encode(seq, 10, 150)
    if "lambda_" in options:
        options["lambda"] = options.pop("lambda_")
    if "mode_decision" in options:  # the spelling of earlier versions
        options["no_mode_decision"] = not options.pop("mode_decision")
    if _is_path(source):
        return _edmc.encode_path(os.fspath(source), options)
    return _edmc.encode_frames(_pairs(source), options)


def _open(stream):
    if _is_path(stream):
        return _edmc.Decoder.from_path(os.fspath(stream))
    return _edmc.Decoder.from_bytes(bytes(stream))


def _frames_of(gof, face_dtype):
    for v, f, t in gof:
        yield DecodedFrame(v, f if face_dtype is None or f.dtype == face_dtype else f.astype(face_dtype), t)


def decode(stream, face_dtype=np.int32):
    """Iterates the frames of a stream (bytes or a path to an .edm) as DecodedFrame(vertices,
    faces, type): float32 (n, 3), (m, 3) faces of face_dtype (int32, as Open3D and DracoPy
    hold them), and "I" or "P". One GoF is decoded at a time. The stream is parsed and checked
    before the first frame, so a corrupt one raises here, not mid-way. Vertex order and count
    differ from the source (docs/python.md)."""
    decoder = _open(stream)

    def frames():
        for g in range(decoder.gofs):
            yield from _frames_of(decoder.decode_gof(g), face_dtype)

    return frames()


class Sequence:
    """A stream opened for random access (edmc.open): len(), seq[i] (negative too), seq[a:b:s]
    (a list) and seq.frames(a, b, s) (an iterator). Only the GoFs holding the asked frames are
    decoded (a P-frame needs its GoF's I-frame and the P-frames before it); the last GoF decoded
    is kept, so walking forward decodes each GoF once."""

    def __init__(self, stream, face_dtype=np.int32):
        self._decoder = _open(stream)
        self._face_dtype = face_dtype
        self._info = self._decoder.info()
        table = self._info["frame_table"]
        self._gof_of = [f["gof"] for f in table]
        self._gof_start = {}
        for i, g in enumerate(self._gof_of):
            self._gof_start.setdefault(g, i)
        self._cached = (None, None)

    def __len__(self):
        return len(self._gof_of)

    @property
    def info(self):
        """edmc.info of the stream."""
        return self._info

    def _gof(self, g):
        if self._cached[0] != g:
            self._cached = (g, list(_frames_of(self._decoder.decode_gof(g), self._face_dtype)))
        return self._cached[1]

    def _frame(self, i):
        g = self._gof_of[i]
        return self._gof(g)[i - self._gof_start[g]]

    def frames(self, start=0, stop=None, step=1):
        """Iterates frames range(start, stop, step) (slice rules), decoding only their GoFs."""
        for i in range(*slice(start, stop, step).indices(len(self))):
            yield self._frame(i)

    def __getitem__(self, key):
        if isinstance(key, slice):
            return list(self.frames(key.start, key.stop, key.step))
        i = int(key)
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(f"frame {key} out of range ({len(self)} frames)")
        return self._frame(i)

    def __iter__(self):
        return self.frames()


def open(stream, face_dtype=np.int32):  # noqa: A001 (edmc.open, as in io.open)
    """A Sequence over a stream (bytes or a path to an .edm): len, indexing, slices."""
    return Sequence(stream, face_dtype)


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
    """The frames of a sequence (folder, printf pattern or mesh file) as (vertices, faces) pairs
    (float32, int32), validated and cleaned exactly as `edmc encode` reads them."""
    return _edmc.read_frames(os.fspath(path))


def write(path, vertices, faces, overwrite=False):
    """Writes one frame as .obj or binary .ply (by extension), atomically."""
    _edmc.write_frame(os.fspath(path), vertices, faces, overwrite)


def export(frames, folder, format="glb", *, draco_qp=11, draco_level=7, glb_draco=False, manifest=False, fps=30.0,
           first_index=0, overwrite=False):
    """Writes frames ((vertices, faces) pairs, decoded frames or mesh-shaped objects) to
    folder/frame_%04d.<format> as `edmc decode --format` does: "obj", "ply", "drc" (Draco
    bitstreams draco_decoder reads) or "glb" (glTF 2.0 binary; glb_draco: with
    KHR_draco_mesh_compression); manifest=True also writes manifest.json at fps. All files appear
    at once; a call that fails leaves none (docs/export.md)."""
    opts = dict(draco_qp=draco_qp, draco_level=draco_level, glb_draco=glb_draco, manifest=manifest, fps=fps,
                first_index=first_index, overwrite=overwrite)
    _edmc.export_frames([_pair(f)[:2] if isinstance(f, tuple) else _pair(f) for f in frames], os.fspath(folder),
                        format, opts)
