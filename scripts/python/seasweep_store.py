#!/usr/bin/env python3
"""A SeaSweep store as xarray datasets in Capytaine's conventions (docs/post-processing.md).

    import seasweep_store
    hulls = seasweep_store.open_store("sweep.h5")          # {hull name: xarray.Dataset}
    rao = hulls["wigley-1"]["RAO"].sel(radiating_dof="Heave", forward_speed=..., wave_direction=np.pi)

Each hull's dataset has complex-valued variables over the dimensions
  wave_direction (rad), forward_speed (m s-1), wave_steepness (lambda/H), omega (rad s-1)
with the coordinates `period`, `wavenumber`, `wavelength` and `wavelength_ratio` along omega,
`heading` (the store's, deg) along wave_direction, `froude_number` along forward_speed and
`encounter_omega` over (wave_direction, forward_speed, omega), as a Capytaine user expects:
  - time convention x(t) = Re{X exp(-i omega t)}: the store's Re{X exp(+i omega_e t)} conjugated, so
    that angle(X) is the phase lag (the store's X = |X| exp(-i lag));
  - axes x forward, y to port, z up, about the store's origin (in the waterline below the CG): the
    store's x aft, y to starboard turned by 180 degrees about z, so surge, sway, roll and pitch (and
    V2, V4, V5) change sign;
  - wave_direction beta: the direction the waves travel to, from +x towards +y, in rad; head seas
    (heading 180) are beta = pi, beam seas from starboard (heading 90) beta = pi/2, following seas 0;
  - `RAO` (radiating_dof Surge ... Yaw) per metre of wave amplitude: m/m, and rad/m for rotations
    (the store's roll, pitch, yaw per wave slope k zeta_a times k);
  - with coefficients: `added_mass`, `radiation_damping` (radiating_dof, influenced_dof) at the
    encounter frequency, `excitation_force` (influenced_dof) per metre of wave amplitude, SI units;
  - with loads: `sectional_load` (cut, load_component) in the store's normalisation, `cut_x` x forward;
  - `done` and `status` per condition: only done == 1 and status > 0 hold data (NaN elsewhere).
Deep water only (water_depth = inf). Stores of schema_version 1 (`load`) are read as well."""
import math

import h5py
import numpy as np
import xarray as xr

DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
# Component signs of the 180-degree turn about z from (x aft, y starboard) to (x forward, y port).
DOF_SIGN = np.array([-1.0, -1.0, 1.0, -1.0, -1.0, 1.0])
LOAD_COMPONENTS = ["V2", "V3", "V4", "V5", "V6"]
LOAD_SIGN = np.array([-1.0, 1.0, -1.0, -1.0, 1.0])  # V2 (y force), V4 (x moment), V5 (y moment) turn
CONDITION_DIMS = ("wave_direction", "forward_speed", "wave_steepness")


def _group_name(hull):
    """The hull group's name (docs/store-schema.md, "Hull groups")."""
    name = "".join(c if c.isascii() and (c.isalnum() or c in "_.+-") else "_" for c in hull)
    return name if name[:1].isalnum() or name[:1] == "_" else "_" + name


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _complex(values):
    """The store's trailing (re, im) pair as complex numbers in Capytaine's exp(-i omega t): conjugated."""
    return values[..., 0] - 1j * values[..., 1]


def _hull_dataset(f, root, index, name):
    g = f[f"hulls/{_group_name(name)}"]
    lpp = float(g.attrs["Lpp"])
    gravity = float(g.attrs.get("gravity", root.attrs["gravity"]))
    rho = float(g.attrs.get("water_density", root.attrs["water_density"]))
    ratio = root["wavelength_ratio"].values
    k = 2 * math.pi / (ratio * lpp)  # deep water: the store's `wavenumber`, known for every hull
    omega = np.sqrt(gravity * k)
    heading = root["heading"].values
    froude = root["froude_number"].values
    speed = root["forward_speed"].values[index]
    coords = {
        "wave_direction": ("wave_direction", np.radians(heading), {"units": "rad"}),
        "heading": ("wave_direction", heading, {"units": "degree", "long_name": "the store's heading"}),
        "forward_speed": ("forward_speed", speed, {"units": "m s-1"}),
        "froude_number": ("forward_speed", froude),
        "wave_steepness": ("wave_steepness", root["wave_steepness"].values),
        "omega": ("omega", omega, {"units": "rad s-1"}),
        "period": ("omega", 2 * math.pi / omega, {"units": "s"}),
        "wavenumber": ("omega", k, {"units": "rad m-1"}),
        "wavelength": ("omega", ratio * lpp, {"units": "m"}),
        "wavelength_ratio": ("omega", ratio),
        "radiating_dof": DOFS,
        "influenced_dof": DOFS,
        "g": gravity,
        "rho": rho,
        "water_depth": np.inf,
    }
    # The store's omega_e = omega - omega^2 V cos(heading) / g; in exp(-i omega_e t) it keeps its value.
    omega_e = omega[None, None, :] - omega[None, None, :] ** 2 * speed[None, :, None] * \
        np.cos(np.radians(heading))[:, None, None] / gravity
    coords["encounter_omega"] = (("wave_direction", "forward_speed", "omega"), omega_e, {"units": "rad s-1"})

    motion = _complex(root["motion"].values[index]) * DOF_SIGN
    motion[..., 3:] *= k[:, None]  # rotations per wave slope -> rad per metre of wave amplitude
    data = {
        "RAO": (CONDITION_DIMS + ("omega", "radiating_dof"), motion,
                {"long_name": "motion per wave amplitude", "units": "m m-1 (Surge, Sway, Heave), rad m-1"}),
        "done": (CONDITION_DIMS, root["done"].values[index]),
        "status": (CONDITION_DIMS, root["status"].values[index]),
    }
    if "added_mass" in g:
        sign2 = DOF_SIGN[:, None] * DOF_SIGN[None, :]
        # The store's (dof, dof_j): force of mode dof per motion of mode dof_j, i.e. (influenced, radiating).
        for store_name, name_out in (("added_mass", "added_mass"), ("damping", "radiation_damping")):
            m = np.swapaxes(g[store_name][()] * sign2, -1, -2)
            data[name_out] = (CONDITION_DIMS + ("omega", "radiating_dof", "influenced_dof"), m,
                              {"units": _text(g[store_name].attrs["units"]), "long_name":
                               "at the encounter frequency, with the speed terms, about the store's origin"})
        data["excitation_force"] = (CONDITION_DIMS + ("omega", "influenced_dof"),
                                    _complex(g["excitation"][()]) * DOF_SIGN,
                                    {"units": "N m-1, N m m-1", "long_name": "Froude-Krylov + diffraction"})
    load = next((g[v] for v in ("sectional_load", "load") if v in g), None)
    if load is not None:
        coords["load_component"] = LOAD_COMPONENTS
        coords["cut_x"] = ("cut", -g["cut_x"][()], {"units": "m", "long_name": "cut position, x forward"})
        data["sectional_load"] = (CONDITION_DIMS + ("omega", "cut", "load_component"),
                                  _complex(load[()]) * LOAD_SIGN,
                                  {"long_name": "on the part forward of the cut, the store's normalisation",
                                   "units": "1"})
    if "pressure" in g:
        data["pressure"] = (CONDITION_DIMS + ("omega", "pressure_point"), _complex(g["pressure"][()]),
                            {"units": "1", "long_name": "p / (rho g zeta_a)"})
    attrs = {"hull_name": name, "Lpp": lpp, "store": f.filename,
             "conventions": "Capytaine: exp(-i omega t), x forward, y port, z up, wave_direction in rad "
                            "(the direction the waves travel to); docs/post-processing.md"}
    return xr.Dataset(data, coords=coords, attrs=attrs).sortby("omega")


def open_store(path):
    """{hull name: xarray.Dataset} of a SeaSweep store, in Capytaine's conventions (module docstring)."""
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        root = ds.load()
    hulls = [str(h) for h in root["hull"].values]
    with h5py.File(path, "r") as f:
        return {name: _hull_dataset(f, root, i, name) for i, name in enumerate(hulls)}
