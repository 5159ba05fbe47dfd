#!/usr/bin/python3
"""`occusim run` on a hybrid deck (decks/examples/hybrid_bar.xml: a rubber bar of one-point
hexahedra supported on a rigid arm swinging on a hinge under gravity), read with h5py.

Checks what must hold whatever the element details:
- the layout of design.md with the mesh, node coordinates and an .xdmf file whose every
  dataset exists with the shape it declares (tests/output/check_h5_layout.py);
- the supported nodes ride on the arm: their distance to the hinge axis stays what it was
  (rigid support, exact to rounding), while the free end's changes only by the bar's strain;
- the energy balance of the hybrid model (kinetic + potential + internal + hourglass -
  external work) stays within 1 % of the largest kinetic energy: gravity does 2.5 J of work
  on the swinging model, so a missing or double-counted support load would show at once;
- OUTPUT_FE ELEMENT_STRESS=ON: /fe/Bar_energy/hex8/{stress, von_mises} [frames, 32(, 6)], which
  the .xdmf references as cell attributes of every frame (ParaView's Xdmf3 reader gives them,
  where pvpython is installed); von_mises is sqrt(3 J2) of the stress; and the stress is the
  bar's: its complementary energy sum V sigma : C^-1 : sigma / 2 (ISOLIN E = 5 MPa, NU = 0.45,
  V from the frame's nodes) equals the internal energy the kernels integrate, within 1 %
  (the hypoelastic rate form and Hooke's energy differ by O(strain), 0.3 % at most here:
  measured about 2e-4). A stress in the wrong units, averaged wrongly or of the wrong element
  would miss by far more; the frame is verified in tests/fe/test_element_stress.cpp.
  The deck runs with the bulk viscosity off (BULK_VISC_QUAD = BULK_VISC_LIN = 0 on its
  PROPERTY.SOLID8): its heat is part of the internal energy (1.9 % of it here by default), and
  the comparison is with the stored elastic energy.
"""
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET

import h5py
import numpy as np

occusim = os.environ["OCC_BINARY"]
src = os.environ["OCC_SOURCE_DIR"]
deck = os.path.join(src, "decks", "examples", "hybrid_bar.xml")

check = subprocess.run([occusim, "check", deck], capture_output=True, text=True)
assert check.returncode == 0, check.stderr
for phrase in ["finite elements: 1 FE model(s), 81 nodes, 32 elements", "ten critical elements per part",
               "9 nodes, 0.044 kg -> /Arm/Arm_bod",
               "element stress of 32 elements at every TIME_STEP_ANI frame, /fe/Bar_energy"]:
    assert phrase in check.stdout, phrase + "\n" + check.stdout

with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "bar.h5")
    with open(deck) as f:
        text = f.read()
    prop = '<PROPERTY.SOLID8 ID="1" NAME="Solid_prp"/>'
    assert text.count(prop) == 1, "the deck's solid property changed: update this test"
    elastic = os.path.join(tmp, "hybrid_bar.xml")
    with open(elastic, "w") as f:
        f.write(text.replace(prop, '<PROPERTY.SOLID8 ID="1" NAME="Solid_prp" BULK_VISC_QUAD="0" BULK_VISC_LIN="0"/>'))
    r = subprocess.run([occusim, "run", elastic, "-o", out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    layout = subprocess.run(["/usr/bin/python3", os.path.join(src, "tests", "output", "check_h5_layout.py"), out,
                             "--status", "completed"], capture_output=True, text=True)
    assert layout.returncode == 0, layout.stdout + layout.stderr
    assert os.path.exists(os.path.join(tmp, "bar.xdmf"))
    with h5py.File(out, "r") as f:
        x = f["kinematics/node_coordinates"][:]
        ids = f["mesh/node_ids"][:]
        assert x.shape[1:] == (81, 3), x.shape
        assert f["mesh/hex8/connectivity"].shape == (32, 8)
        # Hinge axis: the y axis through (-0.2, *, 1).
        def radius(frame, node):
            p = frame[node]
            return np.hypot(p[0] + 0.2, p[2] - 1.0)
        root = [int(np.where(ids == n)[0][0]) for n in (1, 10, 19)]     # supported (x = 0 face)
        tip = int(np.where(ids == 9)[0][0])                             # free end (x = 0.4)
        for n in root:
            r0 = radius(x[0], n)
            assert max(abs(radius(fr, n) - r0) for fr in x) < 1e-9 * r0, "a supported node left its body"
        rt = [radius(fr, tip) for fr in x]
        assert max(rt) - min(rt) < 0.02 * rt[0], (min(rt), max(rt))   # the rubber stretches a little
        assert max(rt) - min(rt) > 1e-6, "the bar never deformed"
        e = {k: f["energy"][k][:] for k in f["energy"]}
        # OUTPUT_FE: the part's energies are the model's FE energies (one part, no restraints).
        th = f["time_history/Bar_energy"]
        assert th.attrs["components"].split() == ["Bar_prt_INTERNAL", "Bar_prt_HOURGLASS"], th.attrs["components"]
        assert np.array_equal(f["time_history/time"][:], e["time"])
        assert np.allclose(th[:, 0], e["internal"], rtol=1e-12, atol=1e-15)
        assert np.allclose(th[:, 1], e["hourglass"], rtol=1e-12, atol=1e-15)
        assert th[-1, 0] > 0
        assert e["external_work"][-1] > 1.0, e["external_work"][-1]   # gravity on the free nodes and supports
        worst = np.max(np.abs(e["balance_error"]))
        assert worst < 0.01 * np.max(e["kinetic"]), (worst, np.max(e["kinetic"]))
        print(f"energy balance: {worst:.3g} J of {np.max(e['kinetic']):.3g} J kinetic")

        # OUTPUT_FE ELEMENT_STRESS=ON
        tk = f["kinematics/time"][:]
        g = f["fe/Bar_energy/hex8"]
        assert sorted(g) == ["stress", "von_mises"], list(g)   # no shells, no ISOPLA
        s, vm = g["stress"][:], g["von_mises"][:]
        assert s.shape == (tk.size, 32, 6) and vm.shape == (tk.size, 32), (s.shape, vm.shape)
        assert g["stress"].attrs["components"] == "XX YY ZZ XY YZ ZX" and g["stress"].attrs["unit"] == "Pa"
        assert f["fe/Bar_energy"].attrs["parts"] == "/Arm/Bar_fem/Bar_prt"
        assert np.all(np.isfinite(s)) and np.all(s[0] == 0)
        j2 = 0.5 * ((s[..., 0] - s[..., 1]) ** 2 + (s[..., 1] - s[..., 2]) ** 2 + (s[..., 2] - s[..., 0]) ** 2) \
            + 3 * np.sum(s[..., 3:] ** 2, axis=-1)
        assert np.allclose(vm, np.sqrt(j2), rtol=1e-12, atol=0)
        E, nu = 5e6, 0.45
        conn = f["mesh/hex8/connectivity"][:]

        def volumes(frame):   # six tetrahedra per hexahedron (Kuhn split along nodes 1-7)
            p = frame[conn]
            v = 0
            for a, b, c, d in ((0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)):
                v = v + np.einsum("ij,ij->i", np.cross(p[:, b] - p[:, a], p[:, c] - p[:, a]), p[:, d] - p[:, a]) / 6
            return v
        worst = 0
        for i in range(1, tk.size):
            S = s[i]
            tr = S[:, 0] + S[:, 1] + S[:, 2]
            w = ((1 + nu) * (np.sum(S[:, :3] ** 2, 1) + 2 * np.sum(S[:, 3:] ** 2, 1)) - nu * tr ** 2) / (2 * E)
            j = int(np.argmin(np.abs(e["time"] - tk[i])))
            assert abs(e["time"][j] - tk[i]) < 1e-9
            worst = max(worst, abs(np.sum(w * volumes(x[i])) / e["internal"][j] - 1))
        assert worst < 0.01, worst
        print(f"element stress: complementary energy vs internal energy {worst:.3g} relative (tolerance 0.01)")

    # The .xdmf gives ParaView the stress as cell data of every frame.
    root = ET.parse(os.path.join(tmp, "bar.xdmf")).getroot()
    frames = [gr for gr in root.iter("Grid") if gr.get("GridType") == "Uniform"]
    assert len(frames) == tk.size, (len(frames), tk.size)
    for i, gr in enumerate(frames):
        attrs = {a.get("Name"): a for a in gr.iter("Attribute")}
        for name, kind, ref in (("Bar_energy/stress", "Matrix", "/fe/Bar_energy/hex8/stress|%d 0 0:" % i),
                                ("Bar_energy/von_mises", "Scalar", "/fe/Bar_energy/hex8/von_mises|%d 0:" % i)):
            assert name in attrs, (i, sorted(attrs))
            a = attrs[name]
            assert a.get("Center") == "Cell" and a.get("AttributeType") == kind, a.attrib
            assert ref in a.find("DataItem").text, a.find("DataItem").text
    if shutil.which("pvpython"):
        script = os.path.join(tmp, "pv.py")
        with open(script, "w") as sf:
            sf.write("""import sys
from paraview.simple import Xdmf3ReaderS, servermanager
r = Xdmf3ReaderS(FileName=[sys.argv[1]])
r.UpdatePipelineInformation()
t = list(r.TimestepValues)
r.UpdatePipeline(t[-1])
d = servermanager.Fetch(r)
while not d.IsA("vtkUnstructuredGrid"):
    d = d.GetBlock(0) if d.IsA("vtkMultiBlockDataSet") else d.GetPiece(0)
vm, s = d.GetCellData().GetArray("Bar_energy/von_mises"), d.GetCellData().GetArray("Bar_energy/stress")
print(len(t), vm.GetNumberOfTuples(), s.GetNumberOfComponents(), " ".join(repr(vm.GetValue(k)) for k in range(32)))
""")
        pv = subprocess.run(["pvpython", script, os.path.join(tmp, "bar.xdmf")], capture_output=True, text=True,
                            timeout=300)
        assert pv.returncode == 0, pv.stdout + pv.stderr
        words = pv.stdout.split()
        assert words[:3] == [str(tk.size), "32", "6"], pv.stdout
        assert np.allclose([float(w) for w in words[3:]], vm[-1], rtol=1e-15, atol=0), pv.stdout
        print("paraview: von_mises and stress are cell data of every frame")
