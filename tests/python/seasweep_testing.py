"""Shared helpers for the Python integration tests: small hulls, configs, the binary, store comparison."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

SOURCE = os.environ.get("SEASWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BINARY = os.environ.get("SEASWEEP_BINARY", os.path.join(SOURCE, "build", "apps", "seasweep", "seasweep"))


def run(args, check=True, **kw):
    """Runs seasweep with `args`; returns the CompletedProcess (text output)."""
    p = subprocess.run([BINARY] + list(args), capture_output=True, text=True, **kw)
    if check and p.returncode != 0:
        raise AssertionError(f"seasweep {' '.join(args)} exited {p.returncode}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}")
    return p


def make_hulls(folder, stations=15, offsets=9):
    """Writes the sample hulls at a coarse resolution into `folder` (fast section tables)."""
    subprocess.run([sys.executable, os.path.join(SOURCE, "scripts", "python", "make_hulls.py"), "--out", folder,
                    "--wigley-stations", str(stations), "--wigley-offsets", str(offsets)], check=True)


def write_config(folder, hulls, headings=(180.0, 135.0, 90.0), froude=(0.0, 0.2), steepness=(30.0, 60.0),
                 ratios="{ start = 0.5, stop = 3.0, step = 0.25 }", frequency_count=16, store="sweep.h5", name="config.toml"):
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        f.write("[sweep]\n")
        f.write(f'name = "test"\nhulls = [{", ".join(repr(h).replace(chr(39), chr(34)) for h in hulls)}]\nstore = "{store}"\n')
        f.write("\n[conditions]\n")
        f.write(f"headings_deg = {list(headings)}\nfroude_numbers = {list(froude)}\nwave_steepness = {list(steepness)}\n")
        f.write(f"wavelength_ratios = {ratios}\n")
        f.write(f"\n[numerics]\nfrequency_count = {frequency_count}\n")
    return path


def datasets(path):
    """Every dataset of a store: name -> (dtype, raw bytes or list of strings)."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                data = obj[()]
                if obj.dtype.kind in "OSU":
                    out[name] = ("text", [x.decode() if isinstance(x, bytes) else str(x) for x in np.ravel(data)])
                else:
                    out[name] = (str(obj.dtype), np.ascontiguousarray(data).tobytes())
        f.visititems(visit)
    return out


def assert_same_data(a, b):
    da, db = datasets(a), datasets(b)
    assert sorted(da) == sorted(db), f"different variables: {sorted(set(da) ^ set(db))}"
    different = [name for name in da if da[name] != db[name]]
    assert not different, f"{a} and {b} differ in {different}"


def temp_dir(prefix):
    return tempfile.mkdtemp(prefix=prefix)
