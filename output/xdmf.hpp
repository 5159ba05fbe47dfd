#pragma once
// XDMF 3 description of a run file's kinematics, so that ParaView (Xdmf3 reader)
// opens the deforming mesh: a temporal collection with one grid per /kinematics/time
// entry; geometry = that frame of /kinematics/node_coordinates (an XDMF 3 subset of
// the HDF5 dataset, "run.h5:/kinematics/node_coordinates|start:stride:count:dims"),
// topology = /mesh/<type>/connectivity, cell attribute "part", point attribute "node_id",
// and a cell attribute "<OUTPUT>/<field>" for each /fe/<OUTPUT>/<type>/<field> dataset
// [frames, elements] (Scalar) or [frames, elements, k] (Matrix, k components) of that
// type (OUTPUT_FE ELEMENT_STRESS=ON: stress, von_mises, ...), that frame of it.
// The .xdmf refers to the .h5 by its file name: keep the two side by side.
#include <string>

namespace occ::output {

// "dir/run.h5" -> "dir/run.xdmf".
std::string xdmf_path_for(const std::string& h5_path);

// Writes xdmf_path_for(h5_path) from the run file's /mesh and /kinematics (the
// writer does so on complete/fail; call it yourself for a file whose writer was
// killed, after recover_run_file). Returns the path written, or "" when the file
// has no mesh (no nodes or no elements). UserError naming the file on failure.
std::string write_xdmf(const std::string& h5_path);

}  // namespace occ::output
