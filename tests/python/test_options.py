"""edmc.encode against `edmc encode`: every CLI flag is a keyword, and the same options give the
same bytes (docs/python.md). The flag list comes from the CLI's --help, the keywords from the
option table behind edmc.encode_options(), so a flag missing from one side fails here."""
import os
import re
import subprocess

import pytest

import edmc

CLI = os.environ.get("EDMC_CLI", "edmc")
ASSETS = os.environ.get("EDMC_ASSETS", os.path.join(os.path.dirname(__file__), "..", "..", "assets"))
CESIUM = os.path.join(ASSETS, "cesiumman")
# `edmc encode`'s own flags that are not encoder options: where to write, and the usual two.
NOT_OPTIONS = {"--output", "--yes", "--quiet", "--help"}


def cli_encode(tmp_path, *flags):
    out = tmp_path / "cli.edm"
    r = subprocess.run([CLI, "encode", CESIUM, "-o", str(out), "-q", "-y", *flags], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out.read_bytes()


def test_every_encode_flag_is_an_option():
    r = subprocess.run([CLI, "encode", "--help"], capture_output=True, text=True)
    assert r.returncode == 0
    flags = set(re.findall(r"^\s+(--[a-z][a-z-]*)", r.stdout, re.M))
    assert {"--gof", "--patches", "--bbox-from"} <= flags  # the help parsed at all
    table = {o["flag"]: o for o in edmc.encode_options()}
    assert flags - NOT_OPTIONS == set(table)
    for flag, o in table.items():
        assert o["name"].replace("_", "-") == flag[2:]
        assert o["help"] and o["kind"] in ("int", "number", "text", "switch")


def test_defaults_spelt_out_are_the_defaults(tmp_path):
    """Every option given its documented default: the same bytes as none (so every keyword is
    taken, and no row's default lies)."""
    frames = edmc.read(CESIUM)[:4]
    spelt = {}
    for o in edmc.encode_options():
        if o["kind"] == "switch":
            spelt[o["name"]] = False
        elif o["default"]:
            spelt[o["name"]] = {"int": int, "number": float}.get(o["kind"], str)(o["default"])
    assert len(spelt) == len(edmc.encode_options()) - 1  # all but bbox_from (no default box)
    assert edmc.encode(frames, **spelt) == edmc.encode(frames)


@pytest.mark.parametrize("options", [
    dict(gof=5, nodes=40, patches="always", refine="off", patch_threshold=0.002, delete_threshold=0.003,
         node_seed=5, frames="2:12"),
    dict(gof=4, nodes=30, qp=12, refine=2, patches="auto", frames="0:16:2", bbox_from=CESIUM, max_drift=0.02,
         tangential="on", tangential_step=1.5),
    dict(gof=2, nodes=20, node_layout="admm", admm_schedule="balanced", node_reuse=2, reuse_tolerance=1.2,
         frames="0:4", key_frame="farthest", rt="huffman", no_mode_decision=True),
])
def test_encode_is_edmc_encode_byte_for_byte(tmp_path, options):
    flags = []
    for name, value in options.items():
        flags += ["--" + name.replace("_", "-")] + ([] if value is True else [str(value)])
    expected = cli_encode(tmp_path, *flags)
    assert edmc.encode(CESIUM, **options) == expected
    frames = edmc.read(CESIUM)  # in memory, frames= picks the same ones
    assert edmc.encode(frames, **options) == expected


def test_option_errors(tmp_path):
    frames = edmc.read(CESIUM)[:2]
    with pytest.raises(edmc.UsageError, match="unknown encode option 'patch'"):
        edmc.encode(frames, patch="always")
    with pytest.raises(edmc.UsageError, match="--patches must be auto, always or off"):
        edmc.encode(frames, patches="sometimes")
    with pytest.raises(edmc.UsageError, match="--refine must be"):
        edmc.encode(frames, refine=9)
    with pytest.raises(edmc.BadInputError, match="--frames selects none"):
        edmc.encode(frames, frames="5:9")
    with pytest.raises(edmc.BadInputError):
        edmc.encode(frames, bbox_from=tmp_path / "missing")
    r = subprocess.run([CLI, "encode", CESIUM, "-o", str(tmp_path / "x.edm"), "--patches", "sometimes"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "--patches must be auto, always or off (got 'sometimes')" in r.stderr
