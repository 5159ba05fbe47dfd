#!/usr/bin/env python3
"""Writes docs/verification.md from the verification log the tests append to.

usage: verification-report.py LOG.tsv OUT.md
The log has one line per measured quantity: test, quantity, measured, tolerance, unit,
pass|FAIL (tests/support/verification.hpp). Exits 1 if any line failed.
To refresh the committed page after a full test run:
    python3 scripts/verification-report.py build/release/verification.tsv docs/verification.md
"""
import sys
from collections import OrderedDict


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    log, out = sys.argv[1], sys.argv[2]
    rows = []
    try:
        with open(log) as f:
            for line in f:
                parts = line.rstrip("\n").split("\t")
                if len(parts) == 6:
                    rows.append(parts)
    except FileNotFoundError:
        pass
    groups = OrderedDict()
    for r in sorted(rows, key=lambda r: (r[0], r[1])):
        groups.setdefault(r[0].split(".")[0], []).append(r)
    failed = [r for r in rows if r[5] != "pass"]
    with open(out, "w") as f:
        f.write("# Verification results\n\n")
        f.write("Written by `scripts/verification-report.py` from what the tests measured in a full "
                "`ctest` run (tests/support/verification.hpp); each row is a physical model against "
                "an analytic or independent reference, with the tolerance argued in the test's source.\n\n")
        f.write("| test | quantity | measured | tolerance | unit | result |\n|---|---|---|---|---|---|\n")
        for _, rs in groups.items():
            for r in rs:
                # a pipe inside a cell (|f - 1|) would split the markdown row
                f.write("| %s | %s | %s | %s | %s | %s |\n" % tuple(str(c).replace("|", "\\|") for c in r))
        f.write("\n%d quantities, %d failed.\n" % (len(rows), len(failed)))
    for r in failed:
        print("verification FAILED: %s %s = %s (tolerance %s)" % (r[0], r[1], r[2], r[3]), file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
