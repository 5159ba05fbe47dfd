#!/usr/bin/python3
"""Check that an occusim run file follows docs/hdf5-layout.md, with h5py only.

    /usr/bin/python3 check_h5_layout.py RUN.h5 [--min-samples K] [--status S] [--swmr]

Exits 0 with a one-line summary when the file conforms, 1 with one line per deviation
otherwise, 2 when the file cannot be opened at all.

The file is opened the plain way first. A file whose writer still runs or was killed
keeps HDF5's "open for writing" flags and refuses plain readers; it is then opened with
swmr=True (what HDF5 intends for it) and a note says so. A file whose status is
"completed" or "failed" must open the plain way. --swmr opens with swmr=True only.

After a crash a data set may hold more rows than its time vector (the time vector is
the commit mark: its length counts the complete rows); for status "running" the
checks accept rows >= the time vector's length, otherwise they require equality.
/fe/<OUTPUT>/<type>/* (OUTPUT_FE ELEMENT_STRESS=ON) must have one row per /kinematics/time
entry and one element per /mesh/<type> element. An .xdmf file beside the .h5 is checked too: one frame per /kinematics/time entry, and
every HDF5 dataset it names must exist with the dimensions (or the XDMF 3 subset
"file:/path|start:stride:count:dataspace") it states.
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

STANDARD_ENERGY = ["kinetic", "internal", "hourglass", "contact", "external_work", "total"]
RUN_STRINGS = ["version", "deck", "deck_sha256", "status", "message"]
RUN_NUMBERS = {"wall_seconds": "f", "steps": "i", "dt_min": "f", "dt_max": "f"}
ELEMENT_NODES = {"hex8": 8, "penta6": 6, "tet4": 4, "quad4": 4, "tri3": 3, "bar2": 2}


class Checker:
    def __init__(self, path):
        self.path = path
        self.errors = []
        self.notes = []
        self.status = None

    def error(self, msg):
        self.errors.append(msg)

    # --- helpers ------------------------------------------------------------
    @staticmethod
    def is_str(v):
        return isinstance(v, (str, bytes, np.bytes_, np.str_))

    @staticmethod
    def as_str(v):
        return v.decode() if isinstance(v, (bytes, np.bytes_)) else str(v)

    def string_attr(self, obj, name):
        if name not in obj.attrs:
            self.error(f"{obj.name}: missing attribute '{name}'")
            return None
        v = obj.attrs[name]
        if not self.is_str(v):
            self.error(f"{obj.name}@{name}: expected a string, got {type(v).__name__} {v!r}")
            return None
        return self.as_str(v)

    def number_attr(self, obj, name, kind):
        if name not in obj.attrs:
            self.error(f"{obj.name}: missing attribute '{name}'")
            return None
        v = np.asarray(obj.attrs[name])
        if v.shape != () or v.dtype.kind not in ("f" if kind == "f" else "iu"):
            self.error(f"{obj.name}@{name}: expected a scalar {'float' if kind == 'f' else 'integer'}, "
                       f"got {v.dtype} {v.shape}")
            return None
        return v[()]

    def dataset(self, group, name, kind, rank):
        """group[name] as a dataset of dtype kind ('f8', 'int', 'str') and given rank, or None."""
        if name not in group:
            self.error(f"{group.name}: missing dataset '{name}'")
            return None
        d = group[name]
        if not isinstance(d, h5py.Dataset):
            self.error(f"{d.name}: expected a dataset, found a group")
            return None
        ok = True
        if kind == "f8":
            ok = d.dtype == np.float64
        elif kind == "int":
            ok = d.dtype.kind in "iu"
        elif kind == "str":
            ok = h5py.check_string_dtype(d.dtype) is not None
        if not ok:
            self.error(f"{d.name}: expected dtype {kind}, got {d.dtype}")
            return None
        if len(d.shape) != rank:
            self.error(f"{d.name}: expected rank {rank}, got shape {d.shape}")
            return None
        return d

    def rows_match(self, d, n, what):
        rows = d.shape[0]
        if self.status == "running":
            if rows < n:
                self.error(f"{d.name}: {rows} rows, fewer than {what}'s {n}")
        elif rows != n:
            self.error(f"{d.name}: {rows} rows but {what} has {n}")

    def time_vector(self, group, name="time"):
        t = self.dataset(group, name, "f8", 1)
        if t is None:
            return None, 0
        v = t[()]
        if not np.all(np.isfinite(v)):
            self.error(f"{t.name}: holds non-finite values")
        if v.size > 1 and np.any(np.diff(v) < 0):
            self.error(f"{t.name}: is not non-decreasing")
        return v, v.size

    # --- groups ---------------------------------------------------------------
    def check_run(self, f):
        if "run" not in f or not isinstance(f["run"], h5py.Group):
            self.error("missing group /run")
            return
        run = f["run"]
        s = {k: self.string_attr(run, k) for k in RUN_STRINGS}
        for k, kind in RUN_NUMBERS.items():
            self.number_attr(run, k, kind)
        self.status = s["status"]
        if s["status"] is not None and s["status"] not in ("running", "completed", "failed"):
            self.error(f"/run@status: '{s['status']}' is none of running, completed, failed")
        if s["status"] == "failed" and not s["message"]:
            self.error("/run@message: empty although status is 'failed'")
        sha = s["deck_sha256"]
        if sha and not re.fullmatch(r"[0-9a-f]{64}", sha):
            self.error(f"/run@deck_sha256: '{sha}' is not 64 lower-case hex digits")

    def check_time_history(self, f):
        if "time_history" not in f:
            self.error("missing group /time_history")
            return 0
        g = f["time_history"]
        _, n = self.time_vector(g)
        for name, d in g.items():
            if name == "time":
                continue
            if not isinstance(d, h5py.Dataset):
                self.error(f"{d.name}: expected a dataset [n, k], found a group")
                continue
            if self.dataset(g, name, "f8", 2) is None:
                continue
            self.rows_match(d, n, "/time_history/time")
            comps = self.string_attr(d, "components")
            if comps is not None:
                c = comps.split()
                if len(c) != d.shape[1]:
                    self.error(f"{d.name}@components: '{comps}' names {len(c)} components, dataset has {d.shape[1]}")
                if len(set(c)) != len(c):
                    self.error(f"{d.name}@components: '{comps}' repeats a name")
            for a in ("unit", "signal_type", "filter"):
                self.string_attr(d, a)
        return n

    def check_injury(self, f):
        if "injury" not in f:
            self.error("missing group /injury")
            return
        for name, d in f["injury"].items():
            if not isinstance(d, h5py.Dataset) or d.shape != () or d.dtype.kind != "f":
                self.error(f"/injury/{name}: expected a scalar float dataset")
                continue
            self.string_attr(d, "unit")
            t = [self.number_attr(d, k, "f") if k in d.attrs else None for k in ("t1", "t2")]
            if t[0] is not None and t[1] is not None and t[0] > t[1]:
                self.error(f"{d.name}: window t1={t[0]} after t2={t[1]}")

    def check_energy(self, f):
        if "energy" not in f:
            self.error("missing group /energy")
            return
        g = f["energy"]
        _, n = self.time_vector(g)
        for k in STANDARD_ENERGY:
            if k not in g:
                self.error(f"/energy: missing dataset '{k}'")
        for name in g:
            if name == "time":
                continue
            d = self.dataset(g, name, "f8", 1)
            if d is not None:
                self.rows_match(d, n, "/energy/time")

    def check_kinematics_and_mesh(self, f):
        for grp in ("kinematics", "mesh"):
            if grp not in f:
                self.error(f"missing group /{grp}")
                return
        k, mesh = f["kinematics"], f["mesh"]
        t, m = self.time_vector(k)
        pos = self.dataset(k, "body_position", "f8", 3)
        quat = self.dataset(k, "body_orientation", "f8", 3)
        nodes = self.dataset(k, "node_coordinates", "f8", 3)
        names = self.dataset(k, "body_names", "str", 1)
        nb = None
        for d, last in ((pos, 3), (quat, 4), (nodes, 3)):
            if d is None:
                continue
            self.rows_match(d, m, "/kinematics/time")
            if d.shape[2] != last:
                self.error(f"{d.name}: last dimension is {d.shape[2]}, expected {last}")
        if pos is not None and quat is not None:
            nb = pos.shape[1]
            if quat.shape[1] != nb:
                self.error(f"/kinematics: body_position has {nb} bodies, body_orientation {quat.shape[1]}")
            if m > 0 and nb > 0 and quat.shape[2] == 4:
                norms = np.linalg.norm(quat[:m], axis=2)
                if not np.allclose(norms, 1.0, atol=1e-6):
                    self.error(f"{quat.name}: quaternions are not unit (norms {norms.min()}..{norms.max()})")
        if names is not None and nb is not None and names.shape[0] != nb:
            self.error(f"{names.name}: {names.shape[0]} names for {nb} bodies")

        ids = self.dataset(mesh, "node_ids", "int", 1)
        parts = self.dataset(mesh, "part_names", "str", 1)
        nn = ids.shape[0] if ids is not None else None
        if nodes is not None and nn is not None and nodes.shape[1] != nn:
            self.error(f"{nodes.name}: {nodes.shape[1]} nodes but /mesh/node_ids has {nn}")
        np_ = parts.shape[0] if parts is not None else None
        for name, g in mesh.items():
            if not isinstance(g, h5py.Group):
                continue
            if name not in ELEMENT_NODES:
                self.error(f"{g.name}: unknown element type (known: {' '.join(ELEMENT_NODES)})")
                continue
            conn = self.dataset(g, "connectivity", "int", 2)
            part = self.dataset(g, "part", "int", 1)
            if conn is None:
                continue
            ne = conn.shape[0]
            if conn.shape[1] != ELEMENT_NODES[name]:
                self.error(f"{conn.name}: {conn.shape[1]} nodes per element, {name} has {ELEMENT_NODES[name]}")
            c = conn[()]
            if c.size and nn is not None and (c.min() < 0 or c.max() >= nn):
                self.error(f"{conn.name}: node rows {c.min()}..{c.max()} outside 0..{nn - 1}")
            if part is not None:
                if part.shape[0] != ne:
                    self.error(f"{part.name}: {part.shape[0]} entries for {ne} elements")
                p = part[()]
                if p.size and np_ is not None and (p.min() < 0 or p.max() >= np_):
                    self.error(f"{part.name}: part indices {p.min()}..{p.max()} outside 0..{np_ - 1}")
            if "element_ids" in g:
                e = self.dataset(g, "element_ids", "int", 1)
                if e is not None and e.shape[0] != ne:
                    self.error(f"{e.name}: {e.shape[0]} ids for {ne} elements")
        return m

    def check_fe(self, f, m):
        """/fe/<OUTPUT>/<type>/<field>: [m, n_elements] or [m, n_elements, k] per /mesh/<type>."""
        if "fe" not in f:
            return
        for out_name, out in f["fe"].items():
            if not isinstance(out, h5py.Group):
                self.error(f"{out.name}: expected a group per OUTPUT_FE, found a dataset")
                continue
            self.string_attr(out, "time")
            self.string_attr(out, "parts")
            for type_name, g in out.items():
                if not isinstance(g, h5py.Group) or type_name not in ELEMENT_NODES:
                    self.error(f"{g.name}: expected a group named after an element type ({' '.join(ELEMENT_NODES)})")
                    continue
                conn = f.get(f"mesh/{type_name}/connectivity")
                if conn is None:
                    self.error(f"{g.name}: there is no /mesh/{type_name}")
                    continue
                ne = conn.shape[0]
                for name, d in g.items():
                    if not isinstance(d, h5py.Dataset) or d.dtype != np.float64 or len(d.shape) not in (2, 3):
                        self.error(f"{g.name}/{name}: expected a float64 dataset [frames, elements(, k)]")
                        continue
                    self.rows_match(d, m, "/kinematics/time")
                    if d.shape[1] != ne:
                        self.error(f"{d.name}: {d.shape[1]} elements, /mesh/{type_name} has {ne}")
                    self.string_attr(d, "unit")
                    if len(d.shape) == 3:
                        comps = self.string_attr(d, "components")
                        if comps is not None and len(comps.split()) != d.shape[2]:
                            self.error(f"{d.name}@components: '{comps}' names {len(comps.split())}, dataset has {d.shape[2]}")

    def check_xdmf(self, f, m):
        xdmf = os.path.splitext(self.path)[0] + ".xdmf"
        if not os.path.exists(xdmf):
            return
        try:
            root = ET.parse(xdmf).getroot()
        except ET.ParseError as e:
            self.error(f"{xdmf}: not well-formed XML: {e}")
            return
        if root.tag != "Xdmf" or root.get("Version", "").split(".")[0] != "3":
            self.error(f"{xdmf}: root is not <Xdmf Version=\"3...\">")
        h5name = os.path.basename(self.path)
        temporal = [g for g in root.iter("Grid") if g.get("CollectionType") == "Temporal"]
        if len(temporal) != 1:
            self.error(f"{xdmf}: expected one temporal collection, found {len(temporal)}")
        else:
            frames = [g for g in temporal[0] if g.tag == "Grid"]
            if len(frames) != m:
                self.error(f"{xdmf}: {len(frames)} frames, /kinematics/time has {m}")
        for item in root.iter("DataItem"):
            if item.get("Format") != "HDF":
                continue
            text = (item.text or "").strip()
            ref, _, subset = text.partition("|")
            file_part, _, obj = ref.partition(":")
            if file_part != h5name:
                self.error(f"{xdmf}: DataItem refers to '{file_part}', not '{h5name}'")
                continue
            if obj not in f or not isinstance(f[obj], h5py.Dataset):
                self.error(f"{xdmf}: DataItem refers to missing dataset '{obj}'")
                continue
            shape = f[obj].shape
            try:
                dims = tuple(int(x) for x in item.get("Dimensions", "").split())
                parts = [tuple(int(x) for x in p.split()) for p in subset.split(":")] if subset else []
            except ValueError:
                self.error(f"{xdmf}: DataItem '{text}': Dimensions or subset are not integers")
                continue
            if not subset:
                if dims != shape:
                    self.error(f"{xdmf}: DataItem '{obj}' has Dimensions {dims}, the dataset {shape}")
                continue
            # XDMF 3 subset: start:stride:count:dataspace
            if len(parts) != 4 or any(len(p) != len(shape) for p in parts):
                self.error(f"{xdmf}: DataItem '{text}': subset is not start:stride:count:dataspace of rank {len(shape)}")
                continue
            start, stride, count, space = parts
            if space != shape:
                self.error(f"{xdmf}: DataItem '{text}': dataspace {space}, the dataset {shape}")
            if any(c < 1 or s0 + (c - 1) * st >= n for s0, st, c, n in zip(start, stride, count, shape)):
                self.error(f"{xdmf}: DataItem '{text}': subset outside the dataset {shape}")
            if int(np.prod(count)) != int(np.prod(dims)):
                self.error(f"{xdmf}: DataItem '{text}': {int(np.prod(count))} values selected, Dimensions {dims}")
            if (obj == "/kinematics/node_coordinates" or obj.startswith("/fe/")) and start[0] >= m:
                self.error(f"{xdmf}: DataItem '{text}': frame {start[0]} beyond /kinematics/time's {m} entries")

    def run(self, min_samples, want_status, swmr_only):
        f = None
        if not swmr_only:
            try:
                f = h5py.File(self.path, "r")
            except OSError as e:
                if "already open for write" not in str(e):
                    print(f"{self.path}: cannot open: {e}", file=sys.stderr)
                    return 2
                self.notes.append("plain open refused (the writer did not close the file); opened with swmr=True")
        if f is None:
            try:
                f = h5py.File(self.path, "r", swmr=True)
            except OSError as e:
                print(f"{self.path}: cannot open, not even with swmr=True: {e}", file=sys.stderr)
                return 2
        with f:
            self.check_run(f)
            if self.notes and self.status in ("completed", "failed"):
                self.error(f"status is '{self.status}' but the file is still marked open for writing")
            n = self.check_time_history(f)
            self.check_injury(f)
            self.check_energy(f)
            m = self.check_kinematics_and_mesh(f)
            if m is not None:
                self.check_fe(f, m)
                self.check_xdmf(f, m)
            if min_samples is not None and n < min_samples:
                self.error(f"/time_history/time: {n} samples, fewer than --min-samples {min_samples}")
            if want_status is not None and self.status != want_status:
                self.error(f"/run@status: '{self.status}', expected '{want_status}'")
            n_out = sum(1 for k in f["time_history"] if k != "time") if "time_history" in f else 0
        for note in self.notes:
            print(f"{self.path}: note: {note}")
        if self.errors:
            for e in self.errors:
                print(f"{self.path}: {e}", file=sys.stderr)
            print(f"{self.path}: {len(self.errors)} deviation(s) from docs/hdf5-layout.md", file=sys.stderr)
            return 1
        print(f"{self.path}: ok: status {self.status}, {n} samples, {n_out} time histories")
        return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file")
    ap.add_argument("--min-samples", type=int, help="require at least this many time-history samples")
    ap.add_argument("--status", choices=["running", "completed", "failed"], help="require this /run@status")
    ap.add_argument("--swmr", action="store_true", help="open with swmr=True only")
    a = ap.parse_args()
    sys.exit(Checker(a.file).run(a.min_samples, a.status, a.swmr))


if __name__ == "__main__":
    main()
