r"""Run one head-on collision in a real DEM code with a snippet's settings, and measure what it gives.

What a DEM code does is decided by running it: :func:`measure` puts two spheres (or a sphere and the wall
``z = 0``) where a snippet of :mod:`derivation.applications.dem` has its one placeholder line, gives them the
relative normal speed ``g`` (zero total momentum), runs the code step by step until the contact is over and
reports the coefficient of restitution ``eps`` (relative normal speed after over before), the duration of the
contact (steps with a positive overlap times the timestep), the number of those steps and the code's version.

Codes (CONVENTIONS.md, "Real DEM codes"):

* ``lammps`` -- the ``lammps`` Python module of the package index (``pip install "lammps[mpi]"``; its library
  links against ``libmpi.so.12`` of the ``mpich`` wheel, loaded first with ``RTLD_GLOBAL``), run in a fresh
  interpreter per collision;
* ``liggghts`` -- the ``liggghts`` executable of the OS package (``apt-get install liggghts``);
* ``yade`` -- the ``yade`` executable of the OS package (``apt-get install yade``), in batch mode;
* ``kratos`` -- Kratos DEM of the package index (``pip install KratosMultiphysics KratosDEMApplication``), its
  ``DEMAnalysisStage`` run in a fresh interpreter on ``.mdpa`` files written for the collision;
* ``mercurydpm`` -- a source build of MercuryDPM named by the environment variable ``DERIVATION_MERCURYDPM``
  (the folder ``build-mercurydpm.sh`` makes: ``src/Kernel``, ``build/Kernel``, ``build/libMercuryBase.a``); the
  snippet, a whole driver file, is compiled with ``g++`` (cached by its hash) and run.

Each runs in a subprocess with a time limit, so that a snippet that does not run gives one clear error.

Examples
--------
>>> sorted(RUNNERS)
['kratos', 'lammps', 'liggghts', 'mercurydpm', 'yade']
>>> placeholder("units si\n# ... create the box ...\ntimestep 1e-6", "#")
1
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

from ..checks import InputError, nonnegative, positive

__all__ = ["RUNNERS", "measure", "version", "available", "placeholder", "CodeUnavailable", "kratos_document"]


class CodeUnavailable(InputError):
    """The DEM code asked for is not installed here (the message says how to install it)."""


def placeholder(snippet, comment):
    """The index of the one line of ``snippet`` where the user's box, atoms or bodies go (``# ...``, ``// ...``).

    Raises InputError naming ``snippet`` unless there is exactly one.
    """
    marks = [i for i, line in enumerate(snippet.splitlines()) if line.strip().startswith(comment + " ...")]
    if len(marks) != 1:
        raise InputError(f"snippet: it must have exactly one placeholder line starting with '{comment} ...' (where the "
                         f"box and the particles go), found {len(marks)}", name="snippet")
    return marks[0]


def _integrates(snippet):
    """Whether a LAMMPS or LIGGGHTS snippet has its own integrator (a ``fix ID group nve...``): then the runner adds
    none (two would move every atom twice a step)."""
    return any(w[:1] == ["fix"] and len(w) > 3 and w[3].startswith("nve") for w in map(str.split, snippet.splitlines()))


def _masses(radii, densities):
    return [4.0 / 3.0 * math.pi * r**3 * d for r, d in zip(radii, densities, strict=True)]


def _geometry(g, radii, densities, pair, wall):
    """Types, radii, masses, positions (x or z) and velocities of the one or two bodies of the collision."""
    if wall is not None:
        i = wall
        R, (m,) = radii[i - 1], _masses([radii[i - 1]], [densities[i - 1]])
        return {"wall": True, "types": [i], "radii": [R], "masses": [m], "velocities": [-g]}
    i, j = pair
    (Ri, Rj), (mi, mj) = (radii[i - 1], radii[j - 1]), _masses([radii[i - 1], radii[j - 1]],
                                                               [densities[i - 1], densities[j - 1]])
    return {"wall": False, "types": [i, j], "radii": [Ri, Rj], "masses": [mi, mj],
            "velocities": [g * mj / (mi + mj), -g * mi / (mi + mj)]}


# --- LAMMPS: the driver runs in a fresh interpreter; its input is one JSON document on standard input ---
_LAMMPS_DRIVER = r'''
import ctypes, glob, json, os, sys
for lib in glob.glob(os.path.join(sys.prefix, "lib", "libmpi.so.12")):
    ctypes.CDLL(lib, mode=ctypes.RTLD_GLOBAL)
import lammps
job = json.loads(sys.stdin.read())
L = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
geo = job["geometry"]
R = max(geo["radii"])
ntypes = job["ntypes"]
for k, line in enumerate(job["snippet"].splitlines()):
    if k == job["placeholder"]:
        span = 4 * R + 2 * sum(geo["radii"])
        lo = -R if geo["wall"] else -span
        L.command(f"region box block {-span!r} {span!r} {-span!r} {span!r} {lo!r} {span!r} units box")
        L.command(f"create_box {ntypes} box")
        gap = job["gap"]
        if geo["wall"]:
            places = [(0.0, 0.0, geo["radii"][0] + gap)]
        else:
            # above the plane z = 0, where a wall of the snippet may be
            places = [(-geo["radii"][0] - gap / 2, 0.0, span / 2), (geo["radii"][1] + gap / 2, 0.0, span / 2)]
        for n, (t, r, (x, y, z)) in enumerate(zip(geo["types"], geo["radii"], places), 1):
            L.command(f"create_atoms {t} single {x!r} {y!r} {z!r} units box")
            L.command(f"set atom {n} diameter {2 * r!r}")
            L.command(f"set atom {n} density {job['densities'][t - 1]!r}")
        axis = "vz" if geo["wall"] else "vx"
        for n, v in enumerate(geo["velocities"], 1):
            L.command(f"set atom {n} {axis} {v!r}")
        continue
    L.command(line)
if not job["integrates"]:  # a snippet without its own integrator: the one its timestep was measured with
    L.command("fix derivation_nve all nve/sphere")
L.command("run 0")
dt = L.extract_global("dt")
k = 2 if geo["wall"] else 0

def state():
    n = L.extract_global("nlocal")
    ids = L.numpy.extract_atom("id")[:n]
    order = ids.argsort()
    return L.numpy.extract_atom("x")[:n][order, k].copy(), L.numpy.extract_atom("v")[:n][order, k].copy()

def overlap(x):
    if geo["wall"]:
        return geo["radii"][0] - x[0]
    return geo["radii"][0] + geo["radii"][1] - (x[1] - x[0])

def speed(v):
    return v[0] if geo["wall"] else v[1] - v[0]

x, v = state()
before = last = speed(v)
was = overlap(x)
steps = contact = 0
ended = False
peak = jump = 0.0
edges = [0.0, 0.0, 0.0, 0.0]
while steps < job["max_steps"]:
    L.command("run 1 pre no post no")
    steps += 1
    x, v = state()
    now, s = overlap(x), speed(v)
    jump = max(jump, abs(s - last))
    if now > 0:
        if not contact:
            edges[:2] = [was, now]
        contact += 1
        peak = max(peak, now)
    elif contact:
        if not ended:
            edges[2:] = [was, now]
            ended = True
        # apart: the speed is final once no force acts (at once for a contact that ends at zero overlap; a JKR
        # contact pulls on to its pull-off distance beyond it)
        if s == last:
            break
    elif steps > 1000:
        raise SystemExit("the particles never touched: is the placeholder where the box and atoms go?")
    was, last = now, s
else:
    raise SystemExit("the contact did not end within %d steps" % job["max_steps"])
print(json.dumps({"version": L.version(), "eps": -speed(v) / before, "steps": contact, "dt": dt, "peak": peak,
                  "jump": jump, "edges": edges}))
'''


def _lammps_version_text(number):
    # 20250722 -> "22 Jul 2025", the way LAMMPS names its releases
    months = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()
    s = str(number)
    return f"{int(s[6:8])} {months[int(s[4:6]) - 1]} {s[:4]}"


def _run(cmd, stdin, timeout, code, env=None, cwd=None):
    try:
        # errors="replace": LIGGGHTS prints bytes that are not UTF-8 in some warnings (seen at e = 1e-6)
        r = subprocess.run(cmd, input=stdin, capture_output=True, text=True, encoding="utf-8", errors="replace",
                           timeout=timeout, env=env, cwd=cwd)
    except subprocess.TimeoutExpired:
        raise InputError(f"snippet: {code} did not finish the collision within {timeout} s", name="snippet") from None
    except FileNotFoundError:
        raise CodeUnavailable(f"{code} is not installed here ({_INSTALL[code]})") from None
    return r


def _last_json(r, code):
    for line in reversed(r.stdout.splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    lines = r.stderr.strip().splitlines() + r.stdout.strip().splitlines()
    errors = [line.split("ERROR", 1)[1].lstrip(": ") for line in lines if "ERROR" in line]
    tail = errors[0] if errors else (lines or ["no output"])[-1]
    raise InputError(f"snippet: {code} stopped with: {' '.join(tail.split())[:300]}", name="snippet")


def _lammps(snippet, geometry, densities, ntypes, gap, max_steps, timeout):
    job = {"snippet": snippet, "placeholder": placeholder(snippet, "#"), "geometry": geometry,
           "integrates": _integrates(snippet),
           "densities": densities, "ntypes": ntypes, "gap": gap, "max_steps": max_steps}
    r = _run([sys.executable, "-c", _LAMMPS_DRIVER], json.dumps(job), timeout, "lammps")
    if "No module named 'lammps'" in r.stderr:
        raise CodeUnavailable(f"lammps is not installed here ({_INSTALL['lammps']})")
    out = _last_json(r, "lammps")
    return {**out, "version": _lammps_version_text(out["version"])}


def _liggghts_input(snippet, geometry, densities, ntypes, gap, steps, out):
    mark = placeholder(snippet, "#")
    lines = snippet.splitlines()
    R = max(geometry["radii"])
    span = 4 * R + 2 * sum(geometry["radii"])
    lo = -R if geometry["wall"] else -span
    if geometry["wall"]:
        places = [(0.0, 0.0, geometry["radii"][0] + gap)]
    else:
        # above the plane z = 0, where a wall of the snippet may be
        places = [(-geometry["radii"][0] - gap / 2, 0.0, span / 2), (geometry["radii"][1] + gap / 2, 0.0, span / 2)]
    # the box has an atom type for every material the snippet defines (its walls' types too)
    materials = [len(line.split()) - 6 for line in lines if line.split()[2:6] == ["all", "property/global",
                                                                                   "youngsModulus", "peratomtype"]]
    box = [f"region derivation_box block {-span!r} {span!r} {-span!r} {span!r} {lo!r} {span!r} units box",
           f"create_box {max([ntypes] + materials)} derivation_box"]
    axis = "vz" if geometry["wall"] else "vx"
    for n, (t, r, (x, y, z)) in enumerate(zip(geometry["types"], geometry["radii"], places, strict=True), 1):
        box += [f"create_atoms {t} single {x!r} {y!r} {z!r} units box",
                f"set atom {n} diameter {2 * r!r} density {densities[t - 1]!r}"]
    if 1 not in geometry["types"]:  # LIGGGHTS refuses a granular run whose atom types do not start from 1:
        # a spectator of type 1 at rest, far from the collision (it never touches the others)
        box += [f"create_atoms 1 single {0.9 * span!r} {0.9 * span!r} {0.9 * span!r} units box",
                f"set atom {len(geometry['types']) + 1} diameter {2 * R * 1e-3!r} density {densities[0]!r}"]
    box.append("velocity all set 0 0 0 units box")
    for n, v in enumerate(geometry["velocities"], 1):
        box.append(f"set atom {n} {axis} {v!r}")
    k = "z" if geometry["wall"] else "x"
    run = [] if _integrates(snippet) else ["fix derivation_nve all nve/sphere"]
    names = []
    for n in range(1, len(geometry["types"]) + 1):
        run += [f"variable derivation_p{n} equal {k}[{n}]", f"variable derivation_v{n} equal v{k}[{n}]"]
        names += [f"${{derivation_p{n}}}", f"${{derivation_v{n}}}"]
    run += [f'fix derivation_print all print 1 "{" ".join(names)}" file {out} screen no', f"run {steps}"]
    return "\n".join(lines[:mark] + box + lines[mark + 1:] + run) + "\n"


def _overlap(r, geometry):
    # a printed row: (position, speed) of each body along the line of the collision
    if geometry["wall"]:
        return geometry["radii"][0] - r[0]
    return geometry["radii"][0] + geometry["radii"][1] - (r[2] - r[0])


def _contact_of(rows, geometry, gap):
    """What the runners report of a contact (``eps``, ``steps`` in contact, the ``peak`` overlap, the largest
    change of the relative speed in one step ``jump`` and the overlaps either side of the contact's start and end,
    ``edges``) from the printed positions and speeds, or None if the contact has not ended.  The rows start after
    the first step: before it the bodies were ``gap`` apart at the speed given."""
    def speed(r):
        return r[1] if geometry["wall"] else r[3] - r[1]

    v = geometry["velocities"]
    before = v[0] if geometry["wall"] else v[1] - v[0]
    contact, peak, jump, edges = 0, 0.0, 0.0, [0.0, 0.0, 0.0, 0.0]
    was, last = -gap, before
    for r in rows:
        now, s = _overlap(r, geometry), speed(r)
        jump = max(jump, abs(s - last))
        if now > 0:
            if not contact:
                edges[:2] = [was, now]
            contact += 1
            peak = max(peak, now)
        elif contact:
            edges[2:] = [was, now]
            return {"eps": -s / before, "steps": contact, "peak": peak, "jump": jump, "edges": edges}
        was, last = now, s
    return None


def _liggghts(snippet, geometry, densities, ntypes, gap, max_steps, timeout):
    if shutil.which("liggghts") is None:
        raise CodeUnavailable(f"liggghts is not installed here ({_INSTALL['liggghts']})")
    dt = _timestep_of(snippet, "liggghts")
    steps = 20000
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "derivation_collision.txt")
        while True:
            path = os.path.join(tmp, "in.derivation")
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(_liggghts_input(snippet, geometry, densities, ntypes, gap, steps, out))
            r = _run(["liggghts", "-in", path, "-log", "none"], None, timeout, "liggghts")
            errors = [line for line in r.stdout.splitlines() + r.stderr.splitlines() if "ERROR" in line]
            if r.returncode or errors:
                tail = (errors or (r.stderr + r.stdout).strip().splitlines() or ["no output"])[0]
                raise InputError(f"snippet: liggghts stopped with: {' '.join(tail.split('ERROR', 1)[-1].split()).lstrip(': ')[:300]}", name="snippet")
            with open(out, encoding="utf-8") as fh:
                rows = [[float(x) for x in line.split()] for line in fh if line.strip() and not line.startswith("#")]
            if not any(_overlap(r, geometry) > 0 for r in rows):
                if steps >= max_steps:
                    raise InputError("snippet: the particles never touched: is the placeholder where the box and "
                                     "atoms go?", name="snippet")
            done = _contact_of(rows, geometry, gap)
            if done is not None:
                return {**done, "version": _liggghts_version(), "dt": dt}
            if steps >= max_steps:
                raise InputError(f"snippet: the contact did not end within {steps} steps", name="snippet")
            steps *= 10


@functools.lru_cache(maxsize=1)
def _yade_version():
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "v.py")
        with open(script, "w", encoding="utf-8") as fh:
            fh.write('print("DERIVATION", version)\n')
        r = subprocess.run(["yade", "-n", "-x", script], capture_output=True, text=True, timeout=120)
    return next((line.split()[1] for line in r.stdout.splitlines() if line.startswith("DERIVATION")), None)


@functools.lru_cache(maxsize=1)
def _liggghts_version():
    r = subprocess.run(["liggghts", "-in", "/dev/null", "-log", "none"], capture_output=True, text=True, timeout=60)
    first = (r.stdout.strip().splitlines() or ["LIGGGHTS"])[0]
    # "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...)"
    if "LIGGGHTS-PUBLIC" in first:
        return "LIGGGHTS-PUBLIC " + first.split("LIGGGHTS-PUBLIC", 1)[1].split(",")[0].strip()
    return first


_YADE_DRIVER = r'''
import json
job = json.loads(open(JOB).read())
geo = job["geometry"]
if geo["wall"]:
    r0 = geo["radii"][0]
    ids = [O.bodies.append(sphere((0, 0, r0 + job["gap"]), r0, material=MATS[geo["types"][0]]))]
    O.bodies.append(wall(0, axis=2, material=MATS[geo["types"][0]]))
    axis = 2
else:
    r0, r1 = geo["radii"]
    ids = [O.bodies.append(sphere((-r0 - job["gap"] / 2, 0, 0), r0, material=MATS[geo["types"][0]])),
           O.bodies.append(sphere((r1 + job["gap"] / 2, 0, 0), r1, material=MATS[geo["types"][1]]))]
    axis = 0
for i, v in zip(ids, geo["velocities"]):
    vel = [0.0, 0.0, 0.0]
    vel[axis] = v
    O.bodies[i].state.vel = tuple(vel)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop(geoms, [ip2], [law]), NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))]

def overlap():
    p = [O.bodies[i].state.pos[axis] for i in ids]
    return r0 - p[0] if geo["wall"] else r0 + r1 - (p[1] - p[0])

def speed():
    v = [O.bodies[i].state.vel[axis] for i in ids]
    return v[0] if geo["wall"] else v[1] - v[0]

before = last = speed()
was, steps, contact, peak, jump, edges = overlap(), 0, 0, 0.0, 0.0, [0.0, 0.0, 0.0, 0.0]
while steps < job["max_steps"]:
    O.step()
    steps += 1
    now, s = overlap(), speed()
    jump = max(jump, abs(s - last))
    if now > 0:
        if not contact:
            edges[:2] = [was, now]
        contact += 1
        peak = max(peak, now)
    elif contact:
        edges[2:] = [was, now]
        break
    elif steps > 1000:
        raise SystemExit("the particles never touched: is the placeholder where the bodies go?")
    was, last = now, s
else:  # an adhesive contact that lasts: reported as stuck by measure()
    raise SystemExit("the contact did not end within %d steps" % job["max_steps"])
print("DERIVATION " + json.dumps({"version": version, "eps": -speed() / before, "steps": contact, "dt": O.dt,
                                  "peak": peak, "jump": jump, "edges": edges}))
'''


def _yade(snippet, geometry, densities, ntypes, gap, max_steps, timeout):
    if shutil.which("yade") is None:
        raise CodeUnavailable(f"yade is not installed here ({_INSTALL['yade']})")
    mark = placeholder(snippet, "#")
    lines = snippet.splitlines()
    mats = "MATS = {" + ", ".join(f"{t}: mat{t}" for t in range(1, ntypes + 1)) + "}"
    with tempfile.TemporaryDirectory() as tmp:
        job = os.path.join(tmp, "job.json")
        with open(job, "w", encoding="utf-8") as fh:
            json.dump({"geometry": geometry, "gap": gap, "max_steps": max_steps}, fh)
        script = os.path.join(tmp, "collision.py")
        # the bodies and the engines go after the whole snippet: its lines after the placeholder (the functors,
        # O.dt) must exist before the engines are built
        with open(script, "w", encoding="utf-8") as fh:
            fh.write("\n".join(lines[:mark] + lines[mark + 1:] + [f"JOB = {job!r}", mats, _YADE_DRIVER]) + "\n")
        r = _run(["yade", "-n", "-x", script], None, timeout, "yade")
    for line in reversed(r.stdout.splitlines()):
        if line.startswith("DERIVATION "):
            return json.loads(line.split(" ", 1)[1])
    lines = [x for x in (r.stderr + "\n" + r.stdout).splitlines() if x.strip()]
    # the driver's own exits (SystemExit prints its message alone) first, then Python's errors
    own = [x for x in lines if "did not end within" in x or "never touched" in x]
    errors = own or [x for x in lines if "Error" in x or "error" in x or "SystemExit" in x]
    tail = (errors or lines or ["no output"])[-1]
    raise InputError(f"snippet: yade stopped with: {' '.join(tail.split())[:300]}", name="snippet")


# --- Kratos: the driver runs in a fresh interpreter in a folder of its own; its input is one JSON document on
# standard input: the snippet's materials and time step, and the bodies (written as the .mdpa files Kratos reads) ---
_KRATOS_DRIVER = r"""
import importlib.metadata, json, os, sys
job = json.loads(sys.stdin.read())
os.chdir(job["folder"])
import KratosMultiphysics as K
K.Logger.GetDefaultOutput().SetSeverity(K.Logger.Severity.WARNING)
from KratosMultiphysics.DEMApplication.DEM_analysis_stage import DEMAnalysisStage

geo, gap = job["geometry"], job["gap"]
materials = job["materials"]
names = {m["material_id"]: m["material_name"] for m in materials["materials"]}
sphere_ids = [i for i in names if not names[i].startswith("wall")]
if geo["wall"]:
    r0 = geo["radii"][0]
    places, axis = [(0.0, 0.0, r0 + gap)], "Z"
else:
    r0, r1 = geo["radii"]
    places, axis = [(-r0 - gap / 2, 0.0, 0.0), (r1 + gap / 2, 0.0, 0.0)], "X"
empty = "Begin ModelPartData\nEnd ModelPartData\nBegin Properties 0\nEnd Properties\n"
lines = [empty, "Begin Nodes"] + [f"{n} {x!r} {y!r} {z!r}" for n, (x, y, z) in enumerate(places, 1)] + ["End Nodes"]
lines += ["Begin Elements SphericParticle3D"] + [f"{n} 0 {n}" for n in range(1, len(places) + 1)] + ["End Elements"]
lines += ["Begin NodalData RADIUS"] + [f"{n} 0 {r!r}" for n, r in enumerate(geo["radii"], 1)] + ["End NodalData"]
lines += [f"Begin NodalData VELOCITY_{axis}"] + [f"{n} 0 {v!r}" for n, v in enumerate(geo["velocities"], 1)]
lines += ["End NodalData"]
for n, t in enumerate(geo["types"], 1):
    lines += [f"Begin SubModelPart body{n}", "Begin SubModelPartNodes", str(n), "End SubModelPartNodes",
              "Begin SubModelPartElements", str(n), "End SubModelPartElements", "End SubModelPart"]
with open("collisionDEM.mdpa", "w") as fh:
    fh.write("\n".join(lines) + "\n")
table = [[f"SpheresPart.body{n}", names[sphere_ids[t - 1]]] for n, t in enumerate(geo["types"], 1)]
walls = empty
if geo["wall"]:
    L = 20 * r0
    walls = "\n".join([empty, "Begin Nodes", f"1 {-L!r} {-L!r} 0.0", f"2 {L!r} {-L!r} 0.0", f"3 {L!r} {L!r} 0.0",
                       f"4 {-L!r} {L!r} 0.0", "End Nodes", "Begin Conditions RigidFace3D3N", "1 0 1 2 3", "2 0 1 3 4",
                       "End Conditions", "Begin SubModelPart plane", "Begin SubModelPartNodes", "1", "2", "3", "4",
                       "End SubModelPartNodes", "Begin SubModelPartConditions", "1", "2", "End SubModelPartConditions",
                       "End SubModelPart"]) + "\n"
    table.append(["RigidFacePart.plane", f"wall{geo['types'][0]}"])
with open("collisionDEM_FEM_boundary.mdpa", "w") as fh:
    fh.write(walls)
for tag in ("DEM_Inlet", "DEM_Clusters"):
    with open(f"collision{tag}.mdpa", "w") as fh:
        fh.write(empty)
with open("MaterialsDEM.json", "w") as fh:
    json.dump({**materials, "material_assignation_table": table}, fh)
parameters = {"Dimension": 3, "GravityX": 0.0, "GravityY": 0.0, "GravityZ": 0.0, "RotationOption": False,
              "dem_inlet_option": False, "solver_settings": {"RemoveBallsInitiallyTouchingWalls": False,
              "strategy": "sphere_strategy", "material_import_settings": {"materials_filename": "MaterialsDEM.json"}},
              "problem_name": "collision", "do_print_results_option": False}
parameters.update(job["parameters"])
# an end well past the longest run allowed (Kratos counts its steps to it: no infinity), no output before it
end = 10.0 * job["max_steps"] * parameters["MaxTimeStep"]
parameters.update({"FinalTime": end, "OutputTimeStep": end, "GraphExportFreq": end})
k = 2 if geo["wall"] else 0

class Collision(DEMAnalysisStage):
    steps = contact = 0
    done = False
    was = last = None
    peak = jump = 0.0
    edges = [0.0, 0.0, 0.0, 0.0]

    def state(self):
        nodes = [self.spheres_model_part.GetNode(n) for n in range(1, len(places) + 1)]
        x = [(node.X, node.Y, node.Z)[k] for node in nodes]
        v = [node.GetSolutionStepValue(K.VELOCITY)[k] for node in nodes]
        return x, v

    def overlap(self, x):
        return r0 - x[0] if geo["wall"] else r0 + r1 - (x[1] - x[0])

    def speed(self, v):
        return v[0] if geo["wall"] else v[1] - v[0]

    def KeepAdvancingSolutionLoop(self):
        return not self.done and self.steps < job["max_steps"]

    def FinalizeSolutionStep(self):
        super().FinalizeSolutionStep()
        self.steps += 1
        x, v = self.state()
        now, s = self.overlap(x), self.speed(v)
        if self.was is None:  # the first step: before it the bodies were gap apart at the speed given
            self.was, self.last = -gap, geo["before"]
        self.jump = max(self.jump, abs(s - self.last))
        if now > 0:
            if not self.contact:
                self.edges[:2] = [self.was, now]
            self.contact += 1
            self.peak = max(self.peak, now)
        elif self.contact:
            self.edges[2:] = [self.was, now]
            self.done, self.after = True, s
            self.dt = self.spheres_model_part.ProcessInfo[K.DELTA_TIME]
        elif self.steps > 1000:
            raise SystemExit("the particles never touched")
        self.was, self.last = now, s

    def PrintResultsForGid(self, time):
        pass

stage = Collision(K.Model(), K.Parameters(json.dumps(parameters)))
stage.Run()
if not stage.done:
    raise SystemExit("the contact did not end within %d steps" % job["max_steps"])
print(json.dumps({"version": importlib.metadata.version("KratosDEMApplication"),
                  "eps": -stage.after / geo["before"], "steps": stage.contact, "dt": stage.dt, "peak": stage.peak,
                  "jump": stage.jump, "edges": stage.edges}))
"""


def kratos_document(snippet):
    """The JSON document of a Kratos snippet, checked: its one ``"...": "..."`` placeholder member, the
    ``MaterialsDEM.json`` materials and relations, and the ``ProjectParameters.json`` ``MaxTimeStep``.

    Raises InputError naming ``snippet`` for anything else.
    """
    try:
        doc = json.loads(snippet)
    except ValueError as exc:
        raise InputError(f"snippet: not the JSON of a Kratos snippet ({exc})", name="snippet") from None
    if not isinstance(doc, dict):
        raise InputError("snippet: a Kratos snippet is a JSON object", name="snippet")
    marks = sum(1 for k, v in doc.items() if k == "..." and v == "...")
    if marks != 1:
        raise InputError("snippet: it must have exactly one placeholder member \"...\": \"...\" (where your own "
                         "entries go)", name="snippet")
    materials, project = doc.get("MaterialsDEM.json"), doc.get("ProjectParameters.json")
    if not isinstance(materials, dict) or not isinstance(materials.get("materials"), list) \
            or not isinstance(materials.get("material_relations"), list):
        raise InputError("snippet: it must give the MaterialsDEM.json materials and material_relations", name="snippet")
    if not isinstance(project, dict) or "MaxTimeStep" not in project:
        raise InputError("snippet: it must set the timestep (ProjectParameters.json MaxTimeStep)", name="snippet")
    return doc


def _kratos(snippet, geometry, densities, ntypes, gap, max_steps, timeout):
    doc = kratos_document(snippet)
    project = doc["ProjectParameters.json"]
    materials = {k: v for k, v in doc["MaterialsDEM.json"].items() if k in ("materials", "material_relations")}
    spheres = [m for m in materials["materials"] if not str(m.get("material_name", "")).startswith("wall")]
    if len(spheres) < max(geometry["types"]):
        raise InputError(f"snippet: it defines {len(spheres)} particle material(s) in MaterialsDEM.json, the collision "
                         f"needs type {max(geometry['types'])}", name="snippet")
    with tempfile.TemporaryDirectory() as tmp:
        job = {"folder": tmp, "geometry": {**geometry, "before": geometry["velocities"][0] if geometry["wall"]
                                           else geometry["velocities"][1] - geometry["velocities"][0]},
               "gap": gap, "max_steps": max_steps, "materials": materials, "parameters": project}
        # one thread: two bodies gain nothing from more, and the run is the same on every machine
        r = _run([sys.executable, "-c", _KRATOS_DRIVER], json.dumps(job), timeout, "kratos",
                 env={**os.environ, "OMP_NUM_THREADS": "1"})
    if "No module named 'KratosMultiphysics'" in r.stderr:  # the driver's import: no second interpreter to ask
        raise CodeUnavailable(f"kratos is not installed here ({_INSTALL['kratos']})")
    if r.returncode:  # the driver's or Kratos's last word: the end of its traceback or its exit message
        tail = (r.stderr.strip().splitlines() or r.stdout.strip().splitlines() or ["no output"])[-1]
        raise InputError(f"snippet: kratos stopped with: {' '.join(tail.split())[:300]}", name="snippet")
    return _last_json(r, "kratos")


# --- MercuryDPM: no package; the snippet (a whole driver file) is compiled against a source build, with its
# ``main`` renamed and a measuring subclass and ``main`` of ours after it; the bodies come on standard input ---
#: The environment variable naming a MercuryDPM build: a folder with ``src/Kernel`` (the source), ``build/Kernel``
#: (the configured ``CMakeDefinitions.h``) and ``build/libMercuryBase.a``, as the project's build tool makes it
MERCURYDPM_ENV = "DERIVATION_MERCURYDPM"

_MERCURY_BODIES = r"""
{   // derivation measure: the bodies of one head-on collision, read from standard input
    int wall = 0, n = 0;
    std::cin >> wall >> n;
    double span = 0;
    // an adhesive species that reaches beyond contact (ReversibleAdhesiveSpecies: to f_max / k_a): the bodies start
    // that much further apart, the second (or the sphere above the wall) moved away, so that they come in from
    // outside its reach
    const double reach = speciesHandler.getObject(0)->getInteractionDistance();
    for (int k = 0; k < n; ++k) {
        int type;
        double radius, x, z, vx, vz;
        std::cin >> type >> radius >> x >> z >> vx >> vz;
        if (wall) z += reach; else if (k == 1) x += reach;
        SphericalParticle body;
        body.setSpecies(speciesHandler.getObject(type - 1 < (int) speciesHandler.getNumberOfObjects() ? type - 1 : 0));
        body.setRadius(radius);
        body.setPosition(Vec3D(x, 0.0, z));
        body.setVelocity(Vec3D(vx, 0.0, vz));
        particleHandler.copyAndAddObject(body);
        span = std::max(span, 20.0 * radius);
    }
    setMin(Vec3D(-span, -span, -span));
    setMax(Vec3D(span, span, span));
    setGravity(Vec3D(0.0, 0.0, 0.0));
}
"""

_MERCURY_MEASURE = r"""
#undef main
#include "CMakeDefinitions.h"
class DerivationCollision final : public %(cls)s
{
public:
    bool wall = false, done = false, started = false;
    long steps = 0, contact = 0, max_steps = 0;
    double after = 0, was = 0, last = 0, peak = 0, jump = 0, edges[4] = {0, 0, 0, 0};

    // the overlap plus the species' reach beyond contact (0 but for an adhesive species that reaches out): the
    // collision is on while it is positive, and eps is the speed out of the reach over the speed into it
    double reach() const { return speciesHandler.getObject(0)->getInteractionDistance(); }

    double overlap() const
    {
        const BaseParticle* a = particleHandler.getObject(0);
        if (wall) return a->getRadius() + reach() - a->getPosition().Z;
        const BaseParticle* b = particleHandler.getObject(1);
        return a->getRadius() + b->getRadius() + reach() - (b->getPosition().X - a->getPosition().X);
    }

    double speed() const
    {
        const BaseParticle* a = particleHandler.getObject(0);
        if (wall) return a->getVelocity().Z;
        return particleHandler.getObject(1)->getVelocity().X - a->getVelocity().X;
    }

    void actionsAfterTimeStep() override
    {
        %(cls)s::actionsAfterTimeStep();
        ++steps;
        const double now = overlap(), s = speed();
        jump = std::max(jump, std::abs(s - last));
        if (now > 0) {
            if (!contact) { edges[0] = was; edges[1] = now; }
            ++contact;
            peak = std::max(peak, now);
        }
        else if (contact) { done = true; after = s; edges[2] = was; edges[3] = now; }
        else if (steps > 1000) { std::cerr << "the particles never touched" << std::endl; std::exit(3); }
        was = now;
        last = s;
    }

    void actionsBeforeTimeLoop() override
    {
        %(cls)s::actionsBeforeTimeLoop();
        was = overlap();
        last = speed();
    }

    bool continueSolve() const override { return !done && steps < max_steps; }
};

int main()
{
    DerivationCollision problem;
    int wall = 0;
    long max_steps = 0;
    double before = 0;
    std::cin >> max_steps >> before >> wall;  // then the bodies, read in setupInitialConditions
    problem.wall = wall;
    problem.max_steps = max_steps;
    problem.setName("derivation_collision");
    problem.setFileType(FileType::NO_FILE);
    problem.setTimeMax(1e300);
    problem.solve();
    if (!problem.done) { std::cerr << "the contact did not end within " << max_steps << " steps" << std::endl; return 4; }
    std::printf("{\"eps\": %%.17g, \"steps\": %%ld, \"dt\": %%.17g, \"revision\": \"%%s\", \"peak\": %%.17g, "
                "\"jump\": %%.17g, \"edges\": [%%.17g, %%.17g, %%.17g, %%.17g]}\n",
                -problem.after / before, problem.contact, problem.getTimeStep(), getRevision().c_str(),
                problem.peak - problem.reach(),
                problem.jump, problem.edges[0], problem.edges[1], problem.edges[2], problem.edges[3]);
    return 0;
}
"""


def _mercurydpm_build():
    """``(source Kernel, build Kernel, library)`` of the build :data:`MERCURYDPM_ENV` names, or None."""
    root = os.environ.get(MERCURYDPM_ENV)
    if not root:
        return None
    src, build = os.path.join(root, "src", "Kernel"), os.path.join(root, "build", "Kernel")
    lib = os.path.join(root, "build", "libMercuryBase.a")
    ok = os.path.isfile(os.path.join(src, "Mercury3D.h")) and os.path.isfile(os.path.join(build, "CMakeDefinitions.h"))
    return (src, build, lib) if ok and os.path.isfile(lib) and shutil.which("g++") else None


def _mercurydpm_source(snippet):
    """The snippet with the bodies at its placeholder and our measuring class and ``main`` after it."""
    classes = re.findall(r"^\s*class\s+(\w+)\s*(?:final\s*)?:\s*public\s+Mercury3D\b", snippet, flags=re.M)
    if len(classes) != 1:
        raise InputError("snippet: a MercuryDPM snippet is a driver file with exactly one class deriving Mercury3D "
                         f"(as derivation calibrate --for mercurydpm prints it), found {len(classes)}", name="snippet")
    lines = snippet.splitlines()
    lines[placeholder(snippet, "//")] = _MERCURY_BODIES
    return "\n".join(lines) + "\n" + _MERCURY_MEASURE % {"cls": classes[0]}


def _mercurydpm_binary(source, build, timeout):
    """The compiled driver of ``source`` (kept in a cache folder by the hash of the source and the build, since
    a compile takes longer than most runs)."""
    src, inc, lib = build
    key = hashlib.sha256("\0".join([source, src, inc, lib, str(os.path.getmtime(lib))]).encode()).hexdigest()[:24]
    cache = os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"),
                         "derivation", "mercurydpm")
    binary = os.path.join(cache, key)
    if os.path.isfile(binary):
        return binary
    os.makedirs(cache, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        cpp = os.path.join(tmp, "collision.cpp")
        with open(cpp, "w", encoding="utf-8") as fh:
            fh.write(source)
        cmd = ["g++", "-std=c++17", "-O2", "-DUNIX", "-DMERCURYDPM_LOGLEVEL=Log::DEFAULT", "-Dmain=derivation_snippet_main",
               f"-I{src}", f"-I{inc}", cpp, "-o", os.path.join(tmp, "drv"), lib, "-llapack", "-lblas"]
        r = _run(cmd, "", timeout, "g++")
        if r.returncode:
            errors = [x for x in r.stderr.splitlines() if "error" in x] or r.stderr.strip().splitlines() or ["no output"]
            raise InputError(f"snippet: it does not compile against the MercuryDPM build: {' '.join(errors[0].split())[:300]}",
                             name="snippet")
        os.replace(os.path.join(tmp, "drv"), binary)
    return binary


def _mercurydpm(snippet, geometry, densities, ntypes, gap, max_steps, timeout):
    build = _mercurydpm_build()
    if build is None:
        raise CodeUnavailable(f"mercurydpm is not installed here ({_INSTALL['mercurydpm']})")
    binary = _mercurydpm_binary(_mercurydpm_source(snippet), build, timeout)
    if geometry["wall"]:
        (r0,), (v0,) = geometry["radii"], geometry["velocities"]
        bodies = [(geometry["types"][0], r0, 0.0, r0 + gap, 0.0, v0)]
        before = v0
    else:  # above the wall z = 0 a snippet with a wall has
        (r0, r1), (v0, v1) = geometry["radii"], geometry["velocities"]
        z = 10.0 * max(r0, r1)
        bodies = [(geometry["types"][0], r0, -r0 - gap / 2, z, v0, 0.0),
                  (geometry["types"][1], r1, r1 + gap / 2, z, v1, 0.0)]
        before = v1 - v0
    words = [max_steps, repr(before), int(geometry["wall"]), int(geometry["wall"]), len(bodies)]
    words += [repr(float(w)) if isinstance(w, float) else w for b in bodies for w in b]
    with tempfile.TemporaryDirectory() as tmp:
        r = _run([binary], " ".join(map(str, words)) + "\n", timeout, "mercurydpm", cwd=tmp)
    if r.returncode:
        tail = (r.stderr.strip().splitlines() or r.stdout.strip().splitlines() or ["no output"])[-1]
        raise InputError(f"snippet: mercurydpm stopped with: {' '.join(tail.split())[:300]}", name="snippet")
    out = _last_json(r, "mercurydpm")
    return {**out, "version": f"revision {out['revision']}"}


RUNNERS = {"lammps": _lammps, "liggghts": _liggghts, "yade": _yade, "kratos": _kratos,
           "mercurydpm": _mercurydpm}
#: The codes that are Python packages, by the module that must import
_MODULES = {"lammps": "lammps", "kratos": "KratosMultiphysics.DEMApplication"}
_INSTALL = {"lammps": 'pip install "lammps[mpi]"', "liggghts": "apt-get install liggghts",
            "yade": "apt-get install yade", "kratos": "pip install KratosMultiphysics KratosDEMApplication",
            "mercurydpm": f"no package: build it from source and set {MERCURYDPM_ENV} to the build, see the README"}


def available(code):
    """Whether ``code`` can be run here."""
    if code == "mercurydpm":  # a source build named by the environment, and a compiler
        return _mercurydpm_build() is not None
    if code in _MODULES:  # a Python package: importable by the interpreter that runs the driver
        r = subprocess.run([sys.executable, "-c", f"import {_MODULES[code]}"], capture_output=True)
        return r.returncode == 0
    return shutil.which(code) is not None


def version(code):
    """The version of the installed code, as the code names it (None where it is not installed)."""
    if not available(code):
        return None
    if code == "lammps":
        probe = ("import ctypes, glob, os, sys\n"
                 "for lib in glob.glob(os.path.join(sys.prefix, 'lib', 'libmpi.so.12')):\n"
                 "    ctypes.CDLL(lib, mode=ctypes.RTLD_GLOBAL)\n"
                 "import lammps\nL = lammps.lammps(cmdargs=['-log', 'none', '-screen', 'none'])\nprint(L.version())")
        r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
        return _lammps_version_text(r.stdout.split()[-1])
    if code == "liggghts":
        return _liggghts_version()
    if code == "yade":
        return _yade_version()
    if code == "kratos":
        return importlib.metadata.version("KratosDEMApplication")
    if code == "mercurydpm":  # the revision the build tool wrote into the configured sources
        with open(os.path.join(_mercurydpm_build()[1], "CMakeDefinitions.cc"), encoding="utf-8") as fh:
            found = re.search(r'getRevision\(\)\s*\{\s*return\s*"([^"]*)"', fh.read())
        return f"revision {found.group(1)}" if found else "revision unknown"
    return None  # pragma: no cover - next step


def measure(code, snippet, g, radii, densities, pair=None, wall=None, phase=0.5, timeout=300, max_steps=2 * 10**6):
    """One head-on collision in a real DEM code with the settings of ``snippet``.

    Parameters
    ----------
    code : {"lammps", "liggghts", "yade", "kratos", "mercurydpm"}
    snippet : str
        Input for the code with exactly one placeholder line (``# ...``) where the box and the particles go
        (Kratos: the JSON with one ``"...": "..."`` member), as ``derivation calibrate --for CODE`` prints it.
    g : float
        Relative normal impact speed (positive).
    radii, densities : sequence of float
        One entry per particle type of the snippet.
    pair : (int, int), optional
        The two particle types that collide (default ``(1, 1)``).
    wall : int, optional
        Instead of a pair: a sphere of this type falls on the wall ``z = 0`` (the snippet's wall).
    phase : float
        Where in its first step the contact starts, as a fraction of the step in [0, 1) (the bodies start
        ``phase g dt`` apart); the code's error in eps depends on it.
    max_steps : int
        The steps after which a contact that has not ended is reported as lasting (an adhesive contact below its
        sticking velocity never ends): then ``stuck`` is True, ``eps`` 0 and the other figures None.

    Returns
    -------
    dict
        ``code``, ``version``, ``eps``, ``duration`` (the steps with a positive overlap times the timestep),
        ``steps_per_collision``, and for benchmarks: ``rebound_speed`` (``eps g``), ``contact_time`` (the time of
        positive overlap with its two ends interpolated linearly between steps: good to the square of the step,
        where ``duration`` is good to a step), ``max_overlap`` (the largest overlap at a step) and ``max_force``
        (the largest change of the relative speed in one step times ``m_eff / dt``: the code's contact force,
        averaged over a step, from its motion and not from its own force output).
    """
    if code not in RUNNERS:
        raise InputError(f"code must be one of {', '.join(RUNNERS)}, got {code!r}", name="code")
    g = positive(g, "g")
    radii = [positive(r, "radius") for r in radii]
    densities = [positive(d, "density") for d in densities]
    if len(radii) != len(densities):
        raise InputError(f"radius and density must give one value per particle type, got {len(radii)} and "
                         f"{len(densities)}", name="radius")
    ntypes = len(radii)
    if wall is not None and pair is not None:
        raise InputError("give pair or wall, not both")
    pair = (1, 1) if pair is None and wall is None else pair
    for t in ([wall] if wall is not None else list(pair)):
        if not (isinstance(t, int) and 1 <= t <= ntypes):
            raise InputError(f"{'wall' if wall is not None else 'pair'} must name particle types 1 to {ntypes}, "
                             f"got {t!r}")
    if "\0" in snippet:
        raise InputError("snippet: it contains a NUL byte (the DEM codes read text, and stop reading there)",
                         name="snippet")
    geometry = _geometry(g, radii, densities, pair, wall)
    dt = _timestep_of(snippet, code)
    if not g * dt >= 1e-15 * min(radii):  # hopeless before a step is run (a code would run its 2e6 steps first)
        raise InputError(f"g and the timestep move the spheres by g dt = {g * dt:.3g} m a step, below the resolution "
                         f"of their positions (1e-15 of the radius, {1e-15 * min(radii):.3g} m): no collision can be "
                         "followed; a larger timestep or speed", name="g")
    phase = nonnegative(phase, "phase")   # a float: numpy's scalars print as np.float64(...) in an input file
    if not phase < 1:
        raise InputError(f"phase must lie in [0, 1), got {phase!r}", name="phase")
    gap = phase * g * dt
    if not (isinstance(max_steps, int) and max_steps >= 10):
        raise InputError(f"max_steps must be an integer of at least 10, got {max_steps!r}", name="max_steps")
    try:
        out = RUNNERS[code](snippet, geometry, densities, ntypes, gap, max_steps, timeout)
    except InputError as exc:
        if "did not end within" not in str(exc):
            raise
        return {"code": code, "version": version(code), "eps": 0.0, "stuck": True, "duration": None,
                "steps_per_collision": None, "rebound_speed": 0.0, "contact_time": None, "max_overlap": None,
                "max_force": None}
    masses = geometry["masses"]
    m_eff = masses[0] if wall is not None else masses[0] * masses[1] / (masses[0] + masses[1])
    return {"code": code, "version": out["version"], "eps": out["eps"], "stuck": False,
            "duration": out["steps"] * out["dt"],
            "steps_per_collision": out["steps"], "rebound_speed": out["eps"] * g,
            "contact_time": _contact_time(out["steps"], out["edges"]) * out["dt"], "max_overlap": out["peak"],
            "max_force": m_eff * out["jump"] / out["dt"]}


def _contact_time(steps, edges):
    """The time of positive overlap in steps, its start and end placed between the steps either side by linear
    interpolation of the overlap (``edges``: before and at the first step in contact, at the last and after)."""
    b0, a0, a1, b1 = edges
    start = a0 / (a0 - b0) if a0 > b0 else 1.0
    end = a1 / (a1 - b1) if a1 > b1 else 1.0
    return steps - 1 + start + end


def _timestep_of(snippet, code):
    if code == "kratos":
        return positive(kratos_document(snippet)["ProjectParameters.json"]["MaxTimeStep"], "timestep")
    if code == "mercurydpm":
        found = re.findall(r"^\s*setTimeStep\(([^)]*)\);", snippet, flags=re.M)
        if len(found) == 1:
            return positive(found[0], "timestep")
        raise InputError("snippet: it must set the timestep once (setTimeStep(...);)", name="snippet")
    keys = {"lammps": "timestep", "liggghts": "timestep", "yade": "O.dt"}
    for line in snippet.splitlines():
        words = line.replace("=", " ").split()
        if words and words[0] == keys[code] and len(words) > 1:
            try:
                return positive(words[1], "timestep")
            except InputError:
                break
    raise InputError(f"snippet: it must set the timestep ({keys[code]} ...)", name="snippet")

