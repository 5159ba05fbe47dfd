"""The FE penalty between two free FE sides (a review, session 8): decks/examples/plate_foam.xml
turned into two equal foam cubes in CONTACT.FE_FE without a characteristic, the upper one on the
plate, at a multibody step of 110 us against the cubes' 125 us stable step. The spring between
two free nodes acts on their reduced mass (half the mass of either): bounded as if one side were
a wall, the run gained 2.4 J of the 20 J impact (12 %) and more kinetic energy than it started
with. The bound now takes half the lighter mass (contact_fe.cpp): the energy balance within 1 %
of the impact energy (the issue's contact tolerance), the kinetic energy never above the
impact's beyond that."""
import os
import re
import tempfile

import h5py

from cli_checks import check, finish, run, src

deck = open(os.path.join(src, "decks/examples/plate_foam.xml")).read()
fe = re.search(r'    <FE_MODEL ID="1" NAME="Foam_fem">.*?</FE_MODEL>\n', deck, re.S).group(0)


def upper(block):
    def lift(m):
        return "        %s %s %s %.6g" % (m.group(1), m.group(2), m.group(3), float(m.group(4)) + 0.0505)
    b = re.sub(r"^        (\d+) (\S+) (\S+) (\S+)$", lift, block, flags=re.M)
    for a, z in (('ID="1" NAME="Foam_fem"', 'ID="2" NAME="Upper_fem"'), ("Foam_grp", "Upper_grp"),
                 ("Foam_prt", "Upper_prt"), ("Foam_mat", "Upper_mat"), ("Solid_prp", "Upper_prp")):
        b = b.replace(a, z)
    return re.sub(r'<SUPPORT NAME="Base_sup" BODY="Base_bod" NODE_LIST="[^"]*"/>',
                  '<SUPPORT NAME="Top_sup" BODY="Plate_bod" NODE_LIST="%s"/>' % " ".join(str(i) for i in range(101, 126)), b)


d = deck.replace('TIME_STEP="2e-5"', 'TIME_STEP="1.1e-4"').replace('TIME_END="0.06"', 'TIME_END="0.02"')
d = d.replace('<CONTROL_OUTPUT TIME_STEP="1e-4"', '<CONTROL_OUTPUT TIME_STEP="1.1e-4"')
d = d.replace('POS="0 0 0.0505"', 'POS="0 0 0.1005"')
d = re.sub(r"    <SURFACE.PLANE NAME=\"Plate_srf\".*\n", "", d)
d = d.replace(fe, fe + upper(fe))
d = re.sub(r'  <CONTACT.MB_FE NAME="Crush_cnt".*?</CONTACT.MB_FE>\n',
           '  <CONTACT.FE_FE NAME="Crush_cnt" MASTER_SURFACE="/Rig/Foam_fem/Foam_grp" SLAVE_SURFACE="/Rig/Upper_fem/Upper_grp"/>\n',
           d, flags=re.S)
check("CONTACT.FE_FE" in d and "Upper_fem" in d, "the deck transformation found plate_foam.xml's pieces")
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "two_cubes.xml")
    open(path, "w").write(d)
    out = os.path.join(tmp, "two_cubes.h5")
    r = run("run", path, "-o", out, "--quiet")
    check(r.returncode == 0, "the two-cube run completes: " + r.stderr[-300:])
    if r.returncode == 0:
        with h5py.File(out, "r") as f:
            e = f["energy"]
            balance = max(abs(x) for x in e["balance_error"][:])
            ke = max(e["kinetic"][:])
            ke0 = e["kinetic"][0]
        print("balance error %.3g J, kinetic energy %.4g J at most, %.4g J at the start" % (balance, ke, ke0))
        check(balance < 0.01 * ke0, "energy balance within 1 %% of the impact energy: %.3g J" % balance)
        check(ke < 1.01 * ke0, "no kinetic energy gained: %.4g J against %.4g J" % (ke, ke0))
finish()
