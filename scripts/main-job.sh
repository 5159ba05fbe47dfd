#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the main job: the
# hybrid DoTSID struck by the linear guided impactor 50/00/00 at 6.3 m/s (thesis test 13,
# decks/lgi/lgi_50_00_00.xml), printing the model summary's head, the injury criteria (TTI(d),
# pelvis peak, HIC15) and the paths of the HDF5 and XDMF files written.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
deck=${1:-decks/lgi/lgi_50_00_00.xml}
mkdir -p out
out="out/$(basename "${deck%.xml}").h5"
# The summary goes to a file first: a pipe into head would end check with SIGPIPE under pipefail.
./build/release/occusim check "$deck" > out/check.txt
head -n 8 out/check.txt
grep -A3 "initial position" out/check.txt
echo "running $deck (about 110 s) ..."
./build/release/occusim run "$deck" -o "$out" --quiet
./build/release/occusim post "$out" | tail -n +3
echo "HDF5 results written to: $(pwd)/$out"
if [ -f "${out%.h5}.xdmf" ]; then echo "XDMF (ParaView) written to: $(pwd)/${out%.h5}.xdmf"; fi
