"""The Python module nile (docs/PYTHON.md): shapes and dtypes, bit equality with `nile sample`'s
CSV for every example spec and baseline, errors as ValueError with FILE:LINE:COL, and the CLI's
bad inputs replayed through Python without a crash. ctest runs it with PYTHONPATH at the built
module and NILE_TOOL the nile tool; the working folder is the source tree."""
import io
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import nile

TOOL = os.environ["NILE_TOOL"]
SPECS = sorted(pathlib.Path("examples/specs").glob("*.nile"))
INVALID = sorted(pathlib.Path("tests/specs/invalid").glob("*.nile"))
BASELINES = ["independent", "stratified", "sobol", "owensobol", "zsobol", "paddedsobol", "zsz"]


def tool(*args):
    return subprocess.run([TOOL, *map(str, args)], capture_output=True, text=True)


def csv_columns(text):
    """`nile sample`'s CSV as {column: float32 array}, the floats exactly (%.9g reads back exactly)."""
    header, body = text.split("\n", 1)
    values = np.loadtxt(io.StringIO(body), delimiter=",", dtype=np.float64, ndmin=2)
    return {name: values[:, k].astype(np.float32) for k, name in enumerate(header.split(","))}


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


# A non-square image whose sides are no powers of two, and a region inside a larger one.
@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.stem)
def test_samples_equal_nile_sample_bit_for_bit(spec):
    sampler = nile.load(str(spec))
    csv = tool("sample", spec, "--width", 3, "--height", 2)
    assert csv.returncode == 0, csv.stderr
    columns = csv_columns(csv.stdout)
    for name in sampler.subspaces + ["film"]:
        values = sampler.samples(name, 3, 2)
        assert values.dtype == np.float32 and values.shape[:3] == (2, 3, sampler.spp)
        flat = values.reshape(-1, values.shape[-1])  # rows in the CSV's order: scanline, then s
        for axis in range(values.shape[-1]):
            assert same_bits(flat[:, axis], columns[f"{name}.{'xyz'[axis]}"]), (name, axis)


def test_spp_seed_and_region_as_in_nile_sample():
    spec = "examples/specs/tutorial.nile"
    csv = tool("sample", spec, "--width", 9, "--height", 7, "--spp", 16, "--seed", 5, "--region", "2,3,5,4")
    columns = csv_columns(csv.stdout)
    values = nile.load(spec).samples("bsdf", 9, 7, spp=16, seed=5, region=(2, 3, 5, 4))
    assert values.shape == (1, 3, 16, 3)
    for axis in range(3):
        assert same_bits(values.reshape(-1, 3)[:, axis], columns["bsdf." + "xyz"[axis]])


@pytest.mark.parametrize("name", BASELINES)
def test_baselines_equal_nile_sample_bit_for_bit(name):
    csv = tool("sample", "--baseline", name, "--dims", 5, "--width", 3, "--height", 2, "--spp", 8, "--seed", 3)
    columns = csv_columns(csv.stdout)
    values = nile.baseline(name, 5, 3, 2, 8, 3)
    assert values.dtype == np.float32 and values.shape == (2, 3, 8, 5)
    for d in range(5):
        assert same_bits(values.reshape(-1, 5)[:, d], columns[f"d{d}"])


def test_shapes_follow_each_subspace_and_load_text_equals_load():
    spec = pathlib.Path("examples/specs/fig1.nile")
    sampler = nile.load(str(spec))
    assert (sampler.name, sampler.spp, sampler.seed) == ("fig1", 16, 7)
    dims = {name: sampler.samples(name, 2, 2).shape[-1] for name in sampler.subspaces}
    assert (dims["time"], dims["a"], dims["bsdf"], dims["glossy[3]"]) == (1, 2, 3, 3)
    assert sampler.samples("film", 5, 1, spp=4).shape == (1, 5, 4, 2)
    from_text = nile.load_text(spec.read_text())
    assert same_bits(from_text.samples("h", 4, 4), sampler.samples("h", 4, 4))


def first_line(text):
    return text.splitlines()[0]


# Every invalid spec the CLI's tests use: load, load_text and check report what `nile check` does.
@pytest.mark.parametrize("spec", INVALID, ids=lambda p: p.stem)
def test_bad_specs_raise_spec_error_with_file_line_column(spec):
    expected = first_line(tool("check", spec).stderr)  # FILE:LINE:COL: error: MESSAGE
    with pytest.raises(nile.SpecError) as error:
        nile.load(str(spec))
    assert isinstance(error.value, ValueError)
    assert first_line(str(error.value)) == expected
    assert expected.startswith(f"{spec}:{error.value.line}:{error.value.column}: error: ")
    assert error.value.file == str(spec)
    with pytest.raises(nile.SpecError) as from_text:
        nile.load_text(spec.read_text(), str(spec))
    assert first_line(str(from_text.value)) == expected
    [found] = nile.check(spec.read_text(), str(spec))
    assert (found.severity, found.kind, found.line, found.column) == ("error", error.value.kind, error.value.line, error.value.column)
    assert expected.endswith(found.message)


@pytest.mark.parametrize("spec", SPECS + sorted(pathlib.Path("tests/cli/specs").glob("lint_*.nile")), ids=lambda p: p.stem)
def test_check_gives_the_lint_warnings_of_nile_check(spec):
    warnings = re.findall(r"^\S+:(\d+):(\d+): warning: (.*)$", tool("check", "--lint", spec).stderr, re.M)
    found = nile.check(spec.read_text())
    assert [(str(d.line), str(d.column), d.message) for d in found] == warnings
    assert all(d.severity == "warning" and d.kind == "poor_pair" for d in found)


def test_check_of_a_good_spec_without_warnings_is_empty():
    assert nile.check(pathlib.Path("examples/specs/tutorial.nile").read_text()) == []


def test_unreadable_and_oversized_specs():
    with pytest.raises(nile.SpecError, match="no/such.nile"):
        nile.load("no/such.nile")
    with pytest.raises(nile.SpecError):
        nile.load("tests")  # a folder
    with pytest.raises(nile.SpecError, match="larger than 1 MiB"):
        nile.load("/dev/zero")
    with pytest.raises(nile.SpecError):
        nile.load_text("")


FIG1 = nile.load("examples/specs/fig1.nile")

# The CLI's bad values (docs/BAD_INPUT.md, `nile sample` and `nile plot`) as Python arguments:
# ValueError naming what is wrong, or TypeError for what is no such value at all; never a crash.
BAD_CALLS = [
    (lambda: FIG1.samples("bsdf2", 4, 4), ValueError, r"no subspace 'bsdf2' \(choices: a, b, .*bounce\[0\.\.15\], glossy\[0\.\.3\], film\)"),
    (lambda: FIG1.samples("bounce", 4, 4), ValueError, r"no subspace 'bounce'"),
    (lambda: FIG1.samples("a", 4, 4, region=(0, 0, 5, 4)), ValueError, r"region \(X0, Y0, X1, Y1\) needs X0 < X1 <= width"),
    (lambda: FIG1.samples("a", 4, 4, region=(2, 0, 2, 4)), ValueError, r"region"),
    (lambda: FIG1.samples("a", 4, 4, region=(0, 0, 1)), TypeError, r""),
    (lambda: FIG1.samples("a", 4, 4, region=(-1, 0, 1, 1)), TypeError, r""),
    (lambda: FIG1.samples("a", 4, 4, spp=12), ValueError, r"spp 12 must be a power of two"),
    (lambda: FIG1.samples("a", 4, 4, spp=0), ValueError, r"spp 0 must be a power of two"),
    (lambda: FIG1.samples("a", 4, 4, spp=2**21), ValueError, r"must be a power of two in \[1, 2\^20\]"),
    (lambda: FIG1.samples("a", 4, 4, spp=2**20), ValueError, r"spp 1048576 does not fit examples/specs/fig1.nile:11:3: bit budget exceeded"),
    (lambda: FIG1.samples("a", 0, 4), ValueError, r"width 0"),
    (lambda: FIG1.samples("a", 4, 65537), ValueError, r"height 65537"),
    (lambda: FIG1.samples("a", -4, 4), TypeError, r""),
    (lambda: FIG1.samples("a", 4, 4, seed=-1), TypeError, r""),
    (lambda: FIG1.samples("a", 4, 4, seed=2**64), TypeError, r""),
    (lambda: FIG1.samples("a", 4.5, 4), TypeError, r""),
    (lambda: nile.baseline("halton", 2, 4, 4, 16), ValueError, r"unknown baseline 'halton' \(known: independent, "),
    (lambda: nile.baseline("sobol", 3666, 4, 4, 4), ValueError, r"baseline sobol has 3665 dimensions"),
    (lambda: nile.baseline("zsz", 2, 4, 4, 12), ValueError, r"spp 12 must be a power of two"),
    (lambda: nile.baseline("zsz", 2, 4, 4, 16, region=(0, 0, 9, 9)), ValueError, r"region"),
    (lambda: nile.baseline("zsz", -1, 4, 4, 16), TypeError, r""),
]


@pytest.mark.parametrize("call,error,message", BAD_CALLS, ids=[str(i) for i in range(len(BAD_CALLS))])
def test_bad_arguments_raise(call, error, message):
    with pytest.raises(error, match=message):
        call()
