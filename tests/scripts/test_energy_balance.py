#!/usr/bin/python3
"""Issue 4: the energy balance holds within 1 % on every deck with an FE model.

Decks covered: every shipped deck with an FE_MODEL (found by grep under decks/ and tests/,
malformed decks excluded; today only decks/examples/hybrid_bar.xml: the C++ tests build their
FE decks in memory), and variants of hybrid_bar.xml this script writes to a temp dir:
- mass_scaling: CONTROL_FE_TIME_STEP MIN_STEP above the natural step (the bar gets mass) and a
  multibody step that uses it;
- subcycling: NR_OF_CYCLES=4 at the deck's step, and a 10 x longer multibody step that the FE
  models subcycle on their own;
- prestress: INITIAL.FE_MODEL SETTLE_TIME (the settled internal energy is in the balance's start);
- all three together.

The balance error is the solver's documented /energy/balance_error (docs/hdf5-layout.md:
total - external_work minus its initial value, total = kinetic + potential + internal +
hourglass + contact), max over time of its magnitude, divided by the largest energy term over
time: max of kinetic, internal, hourglass, contact, |external_work| and the change of
potential (the potential's datum is arbitrary). The script also recombines the terms itself
and checks the recorded balance_error agrees, so a term left out of `total` would show.
Measured (h = 1e-4): 3.5e-4 of the 3.56 J swing, but 3 % of the bar's strain + hourglass energy
(0.04 J), which the swing dwarfs. Most of it is the multibody EULER integrator's first-order
error: the same arm without its FE model misses 4.7e-4 J of 1.01 J at h = 1e-4, 2.4e-4 J at 5e-5;
the 10 x longer step gives 10 x the error. So 1 % of the largest term does not bound the FE
energies' own error on this deck.
Each measured value goes to $OCC_VERIFICATION_LOG (tests/support/verification.hpp format).
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

occusim = os.environ["OCC_BINARY"]
src = os.environ["OCC_SOURCE_DIR"]
TOL = 0.01


def record(test, quantity, measured, tolerance, unit=""):
    path = os.environ.get("OCC_VERIFICATION_LOG")
    if not path:
        return
    line = "%s\t%s\t%.6g\t%.6g\t%s\t%s\n" % (test, quantity, measured, tolerance, unit,
                                             "pass" if measured <= tolerance else "FAIL")
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    try:
        os.write(fd, line.encode())   # one write per line with O_APPEND, as the C++ tests
    finally:
        os.close(fd)


def fe_decks():
    found = []
    for root in ("decks", "tests"):
        for p in sorted(glob.glob(os.path.join(src, root, "**", "*.xml"), recursive=True)):
            if os.sep + "malformed" + os.sep in p:
                continue
            # the hybrid DoTSID's load cases are a minute each: their balance is asserted by
            # tests/solver/test_dotsid_hybrid.cpp (DotsidLgi.RunsAndBalancesItsEnergy) and
            # tests/solver/test_dotsid_ebs.cpp (the EBS decks)
            if os.path.join(src, "decks", "lgi") in p or os.path.join(src, "decks", "ebs") in p:
                continue
            with open(p, errors="replace") as f:
                text = f.read()
                if "<FE_MODEL" in text and "<MADYMO_INCLUDE" not in text:
                    found.append(p)
    return found


def balance(h5):
    with h5py.File(h5, "r") as f:
        assert f["run"].attrs["status"] == "completed", f["run"].attrs["message"]
        e = {k: f["energy"][k][:] for k in f["energy"]}
    for k in ("kinetic", "internal", "hourglass", "contact", "external_work", "total", "potential", "balance_error"):
        assert k in e, (k, sorted(e))
        assert np.all(np.isfinite(e[k])), k
    # The recorded balance is the documented recombination (nothing left out of `total`).
    total = e["kinetic"] + e["potential"] + e["internal"] + e["hourglass"] + e["contact"]
    assert np.allclose(total, e["total"], rtol=1e-12, atol=1e-12)
    mine = (total - e["external_work"]) - (total[0] - e["external_work"][0])
    assert np.allclose(mine, e["balance_error"], rtol=1e-9, atol=1e-12), np.max(np.abs(mine - e["balance_error"]))
    scale = max(np.max(np.abs(e[k])) for k in ("kinetic", "internal", "hourglass", "contact", "external_work"))
    scale = max(scale, np.max(np.abs(e["potential"] - e["potential"][0])))
    assert scale > 0
    err = np.max(np.abs(e["balance_error"]))
    i = int(np.argmax(np.abs(e["balance_error"])))
    return err / scale, err, scale, e["time"][i], e


def variant(text, name, tmp):
    p = os.path.join(tmp, name + ".xml")
    with open(p, "w") as f:
        f.write(text)
    return p


def sub(text, old, new):
    assert text.count(old) == 1, old
    return text.replace(old, new)


failures = []
rows = []


def run(label, deck, tmp, expect=(), settled=False):
    check = subprocess.run([occusim, "check", deck], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    for phrase in expect:
        assert re.search(phrase, check.stdout), (label, phrase, check.stdout)
    cycles = re.search(r"(\d+) FE cycle", check.stdout)
    out = os.path.join(tmp, label + ".h5")
    r = subprocess.run([occusim, "run", deck, "-o", out, "--quiet"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, (label, r.stdout + r.stderr)
    rel, err, scale, t, e = balance(out)
    if settled:   # the pre-stressed start keeps the settled strain energy: the balance starts from it
        assert e["internal"][0] + e["hourglass"][0] > 0, (label, e["internal"][0])
    fe_scale = np.max(e["internal"] + e["hourglass"])
    record("EnergyBalance." + label, "max |balance_error| / largest energy", rel, TOL, "relative")
    rows.append((label, rel, err, scale, t))
    print(f"{label}: balance error {rel:.3g} ({err:.3g} J at t = {t:.4g} s of {scale:.3g} J; "
          f"max kinetic {np.max(e['kinetic']):.3g} J, internal {np.max(e['internal']):.3g} J, "
          f"hourglass {np.max(e['hourglass']):.3g} J, external {np.max(np.abs(e['external_work'])):.3g} J)"
          + (f" [{cycles.group(0)}]" if cycles else "")
          + f"; the same error is {err / fe_scale:.3g} of the largest FE strain + hourglass energy (not asserted)")
    if not rel <= TOL:
        failures.append(label)


decks = fe_decks()
bar = os.path.join(src, "decks", "examples", "hybrid_bar.xml")
assert bar in decks, decks
with open(bar) as f:
    base = f.read()
ctl = '<CONTROL_FE_TIME_STEP REDUCTION_FACTOR="0.9"/>'
step = 'TIME_STEP="1e-4" INT_MTH'
with tempfile.TemporaryDirectory() as tmp:
    for d in decks:
        run(os.path.splitext(os.path.basename(d))[0], d, tmp)
    settle = '    <INITIAL.FE_MODEL FE_MODEL="Bar_fem" SETTLE_TIME="0.05"/>\n  </SYSTEM.MODEL>'
    variants = {
        "hybrid_bar_mass_scaling": (sub(sub(base, ctl, '<CONTROL_FE_TIME_STEP REDUCTION_FACTOR="0.9" MIN_STEP="2e-4"/>'),
                                        step, 'TIME_STEP="2e-4" INT_MTH'), [r"mass scaling \(MIN_STEP\): Bar_prt \+"]),
        "hybrid_bar_subcycling": (sub(base, ctl, '<CONTROL_FE_TIME_STEP REDUCTION_FACTOR="0.9" NR_OF_CYCLES="4"/>'),
                                  [r"-> 4 FE cycles per step \(NR_OF_CYCLES 4\)"]),
        "hybrid_bar_subcycling_long_step": (sub(base, step, 'TIME_STEP="1e-3" INT_MTH'), []),
        "hybrid_bar_prestress": (sub(base, "  </SYSTEM.MODEL>", settle), [], True),
        "hybrid_bar_all": (sub(sub(sub(base, ctl, '<CONTROL_FE_TIME_STEP REDUCTION_FACTOR="0.9" MIN_STEP="2e-4" '
                                                  'NR_OF_CYCLES="4"/>'),
                                   step, 'TIME_STEP="1e-3" INT_MTH'), "  </SYSTEM.MODEL>", settle), [r"mass scaling", r"-> 5 FE cycles per step \(NR_OF_CYCLES 4\)"], True),
    }
    for label, (text, expect, *settled) in variants.items():
        run(label, variant(text, label, tmp), tmp, expect, bool(settled))

assert not failures, "energy balance above 1 %: " + ", ".join(failures)
