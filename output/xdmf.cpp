#include "output/xdmf.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "output/h5_reader.hpp"

namespace occ::output {
namespace {

struct Topology {
    const char* type;
    const char* xdmf;
};
constexpr Topology topologies[] = {{"hex8", "Hexahedron"}, {"penta6", "Wedge"},         {"tet4", "Tetrahedron"},
                                   {"quad4", "Quadrilateral"}, {"tri3", "Triangle"}, {"bar2", "Polyline"}};

std::string number(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
    std::filesystem::path p(h5_path);
    p.replace_extension(".xdmf");
    return p.string();
}

std::string write_xdmf(const std::string& h5_path) {
    RunFile f(h5_path);
    const std::size_t nn = f.n_nodes();
    const auto blocks = f.mesh_blocks();
    std::size_t n_elements = 0;
    for (const auto& b : blocks) n_elements += b.n_elements;
    if (nn == 0 || n_elements == 0) return "";
    const auto times = f.kinematics_time();
    const auto coord_shape = f.shape("/kinematics/node_coordinates");
    if (coord_shape.size() != 3 || coord_shape[1] != nn || coord_shape[2] != 3 || coord_shape[0] < times.size())
        throw UserError("run file '" + h5_path + "': /kinematics/node_coordinates does not match /mesh/node_ids (" +
                        std::to_string(nn) + " nodes) and /kinematics/time (" + std::to_string(times.size()) +
                        " frames)");
    // Cell fields sampled with the kinematics, /fe/<OUTPUT>/<type>/<field> [m, n_elements(, k)]
    // (OUTPUT_FE ELEMENT_STRESS=ON): a cell attribute "<OUTPUT>/<field>" on that type's grid.
    struct CellField {
        std::string name, path;
        std::vector<std::size_t> shape;
    };
    std::vector<std::pair<std::string, std::vector<CellField>>> cell_fields;   // per element type
    for (const auto& b : blocks) cell_fields.push_back({b.type, {}});
    if (f.exists("/fe"))
        for (const auto& out : f.members("/fe")) {
            if (out.dataset) continue;
            for (const auto& type : f.members("/fe/" + out.name)) {
                if (type.dataset) continue;
                for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
                    if (blocks[bi].type != type.name) continue;
                    for (const auto& d : f.members("/fe/" + out.name + "/" + type.name)) {
                        if (!d.dataset) continue;
                        const std::string path = "/fe/" + out.name + "/" + type.name + "/" + d.name;
                        const auto sh = f.shape(path);
                        if ((sh.size() != 2 && sh.size() != 3) || sh[1] != blocks[bi].n_elements || sh[0] < times.size())
                            continue;   // not a per-element field of every frame
                        cell_fields[bi].second.push_back({out.name + "/" + d.name, path, sh});
                    }
                }
            }
        }
    const std::string h5 = std::filesystem::path(h5_path).filename().string();
    const std::string nns = std::to_string(nn);
    const std::string coord_dims = std::to_string(coord_shape[0]) + " " + nns + " 3";

    std::string x;
    x += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
    x += "<!-- written by occusim from " + h5 + ": the kinematics, one grid per /kinematics/time entry -->\n";
    x += "<Xdmf Version=\"3.0\">\n  <Domain>\n";
    x += "    <Grid Name=\"kinematics\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t i = 0; i < times.size(); ++i) {
        const bool single = blocks.size() == 1;
        const std::string ind = single ? "      " : "        ";
        if (!single) {
            x += "      <Grid Name=\"frame " + std::to_string(i) +
                 "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
            x += "        <Time Value=\"" + number(times[i]) + "\"/>\n";
        }
        for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
            const auto& b = blocks[bi];
            const char* xdmf_type = nullptr;
            for (const auto& t : topologies)
                if (b.type == t.type) xdmf_type = t.xdmf;
            if (!xdmf_type)
                throw UserError("run file '" + h5_path + "': /mesh/" + b.type +
                                " is an element type XDMF output does not know");
            const std::string ne = std::to_string(b.n_elements);
            x += ind + "<Grid Name=\"" + b.type + (single ? " frame " + std::to_string(i) : "") +
                 "\" GridType=\"Uniform\">\n";
            if (single) x += ind + "  <Time Value=\"" + number(times[i]) + "\"/>\n";
            x += ind + "  <Topology TopologyType=\"" + xdmf_type + "\" NumberOfElements=\"" + ne + "\"" +
                 (b.type == "bar2" ? " NodesPerElement=\"2\"" : "") + ">\n";
            x += ind + "    <DataItem Dimensions=\"" + ne + " " + std::to_string(b.nodes_per_element) +
                 "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" + h5 + ":/mesh/" + b.type +
                 "/connectivity</DataItem>\n";
            x += ind + "  </Topology>\n";
            x += ind + "  <Geometry GeometryType=\"XYZ\">\n";
            // XDMF 3's own subset syntax, "file:/path|start:stride:count:dataspace" (what
            // ParaView's Xdmf3 readers read; they skip ItemType="HyperSlab" geometry).
            x += ind + "    <DataItem Dimensions=\"" + nns + " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" +
                 h5 + ":/kinematics/node_coordinates|" + std::to_string(i) + " 0 0:1 1 1:1 " + nns + " 3:" + coord_dims +
                 "</DataItem>\n";
            x += ind + "  </Geometry>\n";
            x += ind + "  <Attribute Name=\"part\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
            x += ind + "    <DataItem Dimensions=\"" + ne + "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" + h5 +
                 ":/mesh/" + b.type + "/part</DataItem>\n";
            x += ind + "  </Attribute>\n";
            for (const CellField& c : cell_fields[bi].second) {
                // That frame of the field, in XDMF 3's subset syntax as the geometry.
                const bool tensor = c.shape.size() == 3;
                const std::string k = tensor ? std::to_string(c.shape[2]) : "";
                const std::string dims = ne + (tensor ? " " + k : "");
                const std::string space = std::to_string(c.shape[0]) + " " + dims;
                const std::string subset = tensor ? std::to_string(i) + " 0 0:1 1 1:1 " + ne + " " + k + ":" + space
                                                  : std::to_string(i) + " 0:1 1:1 " + ne + ":" + space;
                x += ind + "  <Attribute Name=\"" + c.name + "\" AttributeType=\"" + (tensor ? "Matrix" : "Scalar") +
                     "\" Center=\"Cell\">\n";
                x += ind + "    <DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" +
                     h5 + ":" + c.path + "|" + subset + "</DataItem>\n";
                x += ind + "  </Attribute>\n";
            }
            x += ind + "  <Attribute Name=\"node_id\" AttributeType=\"Scalar\" Center=\"Node\">\n";
            x += ind + "    <DataItem Dimensions=\"" + nns + "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" +
                 h5 + ":/mesh/node_ids</DataItem>\n";
            x += ind + "  </Attribute>\n";
            x += ind + "</Grid>\n";
        }
        if (!single) x += "      </Grid>\n";
    }
    x += "    </Grid>\n  </Domain>\n</Xdmf>\n";

    const std::string out = xdmf_path_for(h5_path);
    const std::string tmp = out + ".tmp";
    {
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        o << x;
        o.close();
        if (!o) throw UserError("cannot write '" + tmp + "' (XDMF for run file '" + h5_path + "')");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, out, ec);
    if (ec) throw UserError("cannot rename '" + tmp + "' to '" + out + "': " + ec.message());
    return out;
}

}  // namespace occ::output
