"""pytest suite of the Python package (python/, docs/python.md): run by ctest (label python)
against the package pip-installed into a fresh venv (tests/python/run_installed.sh; or with
PYTHONPATH=build/python against the build tree), with EDMC_CLI at the edmc binary, so that every
result can be checked against the CLI's, byte for byte where the CLI writes bytes."""
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import edmc

CLI = os.environ.get("EDMC_CLI", "edmc")
ASSETS = os.environ.get("EDMC_ASSETS", os.path.join(os.path.dirname(__file__), "..", "..", "assets"))
SHARED = os.environ.get("EDMC_SHARED_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))
CESIUM = os.path.join(ASSETS, "cesiumman")
DANCER = os.path.join(SHARED, "tvm", "dancer")


def cli(*args):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


@pytest.fixture(scope="module")
def frames():
    """The first 4 CesiumMan frames as (vertices, faces) pairs."""
    return edmc.read(CESIUM)[:4]


@pytest.fixture(scope="module")
def folder(tmp_path_factory, frames):
    d = tmp_path_factory.mktemp("cesium4")
    for t, (v, f) in enumerate(frames):
        edmc.write(d / f"f{t}.obj", v, f)
    return d


def test_read_gives_numpy_frames(frames):
    v, f = frames[0]
    assert v.dtype == np.float32 and v.ndim == 2 and v.shape[1] == 3
    assert f.dtype == np.int32 and f.shape[1] == 3  # as Open3D and DracoPy hold faces
    assert f.min() >= 0 and f.max() < len(v)


def test_encode_from_arrays_is_the_cli_stream(frames, folder, tmp_path):
    data = edmc.encode(frames, gof=4, nodes=40)
    out = tmp_path / "cli.edm"
    code, _, err = cli("encode", str(folder), "-o", str(out), "--gof", "4", "--nodes", "40", "-q")
    assert code == 0, err
    assert data == out.read_bytes()
    assert edmc.encode(str(folder), gof=4, nodes=40) == data  # from a path, the same bytes


def test_decode_is_the_cli_decode(frames, folder, tmp_path):
    data = edmc.encode(frames, gof=4, nodes=40)
    stream = tmp_path / "s.edm"
    stream.write_bytes(data)
    code, _, err = cli("decode", str(stream), "-o", str(tmp_path / "cli"), "-q")
    assert code == 0, err
    decoded = list(edmc.decode(data))
    types = [t for _, _, t in decoded]
    assert types == [f["type"] for f in edmc.info(data)["frame_table"]]
    assert types[0] == "I" and "P" in types
    assert list(edmc.decode(stream)) and len(list(edmc.decode(str(stream)))) == 4
    for i, (v, f, _) in enumerate(decoded):
        edmc.write(tmp_path / f"py_{i}.obj", v, f)
        assert (tmp_path / f"py_{i}.obj").read_bytes() == (tmp_path / "cli" / f"frame_{i:04d}.obj").read_bytes()


def test_decoded_frames_have_no_ghosts(tmp_path):
    """A stream with deleted faces leaves vertices in no face (ghosts, kept inside the codec):
    decode returns what `edmc decode` writes, without them."""
    stream = os.path.join(os.path.dirname(__file__), "..", "fixtures", "streams", "v1.2_cesiumman_edits.edm")
    code, _, err = cli("decode", stream, "-o", str(tmp_path / "cli"), "-q")
    assert code == 0, err
    decoded = list(edmc.decode(stream))
    for i, (v, f, _) in enumerate(decoded):
        assert np.unique(f).size == len(v), f"frame {i} returns vertices in no face"
        edmc.write(tmp_path / f"py_{i}.obj", v, f)
        assert (tmp_path / f"py_{i}.obj").read_bytes() == (tmp_path / "cli" / f"frame_{i:04d}.obj").read_bytes()


def test_evaluate_is_eval_json(frames, folder, tmp_path):
    data = edmc.encode(frames, gof=4, nodes=40)
    stream = tmp_path / "s.edm"
    stream.write_bytes(data)
    code, out, err = cli("eval", str(folder), str(stream), "--mpeg", "--json", "-", "-q")
    assert code == 0, err
    expected = json.loads(out)
    for report in (edmc.evaluate(str(folder), data, mpeg=True), edmc.evaluate(frames, stream, mpeg=True)):
        assert report.keys() == expected.keys()
        for key in ("bpvf", "rmse_seq", "hausdorff", "d1_psnr", "d2_psnr", "peak"):
            assert report[key] == pytest.approx(expected[key], rel=1e-7), key
        assert [f.keys() for f in report["per_frame"]] == [f.keys() for f in expected["per_frame"]]
        assert [f["type"] for f in report["per_frame"]] == [f["type"] for f in expected["per_frame"]]
    # Frames against frames: no rate, the same distortion.
    decoded = [(v, f) for v, f, _ in edmc.decode(data)]
    plain = edmc.evaluate(frames, decoded)
    assert plain["bits"] == 0 and "d1_psnr" not in plain
    assert plain["rmse_seq"] == pytest.approx(expected["rmse_seq"], rel=1e-7)


def test_info(frames):
    data = edmc.encode(frames, gof=2, nodes=40)
    i = edmc.info(data)
    assert i["frames"] == 4 and i["bytes"] == len(data) and i["gof_size"] == 2
    types = [f["type"] for f in i["frame_table"]]
    assert types[0] == "I" and types.count("I") == i["gofs"] >= 2  # a GoF starts at every I-frame
    assert sum(f["bits"] for f in i["frame_table"]) <= 8 * len(data)


def test_trimesh_like_objects(frames):
    class Mesh:
        def __init__(self, v, f):
            self.vertices, self.faces = v, f

    assert edmc.encode([Mesh(v, f) for v, f in frames], gof=4, nodes=40) == edmc.encode(frames, gof=4, nodes=40)


def test_errors_carry_the_cli_messages(tmp_path, frames):
    bad = tmp_path / "bad.edm"
    bad.write_bytes(b"EDMC\x00\x01\x00\x00" + b"\x00" * 40)
    code, _, err = cli("info", str(bad))
    with pytest.raises(edmc.CorruptStreamError) as e:
        edmc.info(bad)
    assert code == 3 and err.strip() == f"edmc: error: {e.value}"
    with pytest.raises(edmc.CorruptStreamError):
        edmc.decode(b"not a stream")
    with pytest.raises(edmc.BadInputError):
        edmc.encode(tmp_path / "missing")
    code, _, err = cli("encode", str(CESIUM), "-o", str(tmp_path / "x.edm"), "--qp", "99")
    with pytest.raises(edmc.UsageError) as e:
        edmc.encode(frames, qp=99)
    assert code == 1 and str(e.value) in err
    v, f = frames[0]
    broken = f.copy()
    broken[0, 0] = len(v) + 5
    with pytest.raises(edmc.BadInputError, match="out of range"):
        edmc.encode([(v, broken)])
    with pytest.raises(edmc.BadInputError, match=r"\(n, 3\)"):
        edmc.encode([(v[:, :2], f)])
    with pytest.raises(edmc.UsageError):
        edmc.evaluate(frames, frames, mpeg=True, peak="tall")
    assert issubclass(edmc.BadInputError, ValueError) and issubclass(edmc.Error, RuntimeError)


def test_encode_releases_the_gil(frames):
    result = {}
    worker = threading.Thread(target=lambda: result.update(data=edmc.encode(frames * 3, gof=4, nodes=40)))
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1  # this thread keeps running Python while the encoder works
        time.sleep(0.001)
    worker.join()
    assert result["data"] and ticks > 20


def test_ctrl_c_cancels_an_encode():
    # The ADMM optimiser on dancer runs for half a minute (CesiumMan, if the shared data is absent,
    # several seconds); SIGINT after 0.5 s must stop it within a couple of seconds.
    source = DANCER if os.path.isdir(DANCER) else CESIUM
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        edmc.encode(source, node_layout="admm", threads=1)
    elapsed = time.monotonic() - start
    timer.cancel()
    assert elapsed < 4, f"the encode stopped {elapsed:.1f} s after start"


def test_mesh_shaped_inputs(frames):
    """trimesh (.vertices, .faces), Open3D (.vertices, .triangles) and DracoPy (.points, .faces,
    possibly flat) objects encode as the pairs they hold."""
    class Open3D:
        def __init__(self, v, f):
            self.vertices, self.triangles = v.astype(float), f

    class DracoPy:
        def __init__(self, v, f):
            self.points, self.faces = v.ravel().tolist(), f.astype(np.uint32).ravel()

    expected = edmc.encode(frames, gof=4, nodes=40)
    assert edmc.encode([Open3D(v, f) for v, f in frames], gof=4, nodes=40) == expected
    assert edmc.encode([DracoPy(v, f) for v, f in frames], gof=4, nodes=40) == expected
    decoded = list(edmc.decode(expected))
    assert edmc.evaluate(frames, decoded)["rmse_seq"] == edmc.evaluate(frames, [(d.vertices, d.faces) for d in decoded])["rmse_seq"]


def test_float_faces_are_refused(frames):
    v, f = frames[0]
    with pytest.raises(edmc.BadInputError, match=r"faces must be an integer array \(got dtype float64\)"):
        edmc.encode([(v, f.astype(np.float64))])
    with pytest.raises(edmc.BadInputError, match="integer array"):
        edmc.write("/nonexistent/x.obj", v, f + 0.5)


def test_decoded_faces_are_int32_unless_asked(frames):
    data = edmc.encode(frames, gof=4, nodes=40)
    first = next(edmc.decode(data))
    assert first.faces.dtype == np.int32 and first.vertices.dtype == np.float32 and first.type == "I"
    wide = next(edmc.decode(data, face_dtype=np.int64))
    assert wide.faces.dtype == np.int64 and np.array_equal(wide.faces, first.faces)


class CountingDecoder:
    """Wraps a Sequence's decoder to count the GoFs it decodes."""

    def __init__(self, inner):
        self.inner, self.decoded = inner, []

    def decode_gof(self, g):
        self.decoded.append(g)
        return self.inner.decode_gof(g)


def test_open_gives_len_indexing_and_ranges(frames, tmp_path):
    data = edmc.encode(frames * 3, gof=4, nodes=40)  # 12 frames, 3+ GoFs
    everything = list(edmc.decode(data))
    seq = edmc.open(data)
    assert len(seq) == len(everything) == 12
    table = seq.info["frame_table"]
    for i in (0, 5, 11, -1, -12):
        want = everything[i]
        got = seq[i]
        assert got.type == want.type and np.array_equal(got.vertices, want.vertices)
        assert np.array_equal(got.faces, want.faces)
    assert [f.type for f in seq[2:9:3]] == [f.type for f in everything[2:9:3]]
    assert [np.array_equal(a.vertices, b.vertices) for a, b in zip(seq.frames(3, 7), everything[3:7])] == [True] * 4
    with pytest.raises(IndexError):
        seq[12]
    # Only the GoFs holding the frames asked for are decoded, each once when walking forward.
    path = tmp_path / "s.edm"
    path.write_bytes(data)
    seq = edmc.open(path)
    seq._decoder = CountingDecoder(seq._decoder)
    seq[-1]
    assert seq._decoder.decoded == [table[-1]["gof"]]
    seq._decoder.decoded.clear()
    seq[0:12]
    assert seq._decoder.decoded == sorted(set(f["gof"] for f in table))


def test_runs_the_installed_package():
    """Under ctest the suite runs against the pip-installed package, not the source or build tree."""
    prefix = os.environ.get("EDMC_INSTALLED_PREFIX")
    if not prefix:
        pytest.skip("run against a build tree (PYTHONPATH), not an installed package")
    here = os.path.realpath(edmc.__file__)
    assert here.startswith(os.path.realpath(prefix) + os.sep), here
    assert os.path.exists(os.path.join(os.path.dirname(here), os.path.basename(edmc._edmc.__file__)))


def test_export_writes_what_edmc_decode_format_writes(frames, tmp_path):
    # edmc.export over decoded frames gives the files `edmc decode --format` gives, byte for byte
    # (both go through ExportFrames), and refuses an unknown format with the CLI's usage error.
    data = edmc.encode(frames, gof=4, nodes=40)
    stream = tmp_path / "c.edm"
    stream.write_bytes(data)
    for fmt, extra in (("glb", ["--glb-draco"]), ("drc", []), ("ply", [])):
        out_cli = tmp_path / ("cli_" + fmt)
        code, _, err = cli("decode", str(stream), "-o", str(out_cli), "--format", fmt, *extra, "-q")
        assert code == 0, err
        out_py = tmp_path / ("py_" + fmt)
        edmc.export(edmc.decode(data), out_py, fmt, glb_draco=bool(extra))
        names = sorted(os.listdir(out_cli))
        assert names == sorted(os.listdir(out_py)) and len(names) == len(frames)
        for n in names:
            assert (out_cli / n).read_bytes() == (out_py / n).read_bytes(), (fmt, n)
    with pytest.raises(edmc.UsageError):
        edmc.export(edmc.decode(data), tmp_path / "bad", "fbx")
    with pytest.raises(TypeError):
        edmc.export(edmc.decode(data), tmp_path / "bad2", "glb", colour=True)
