#include "solver/model/compile_fe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "parser/text_util.hpp"
#include "solver/fe/elements.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "solver/mb/multibody.hpp"

namespace occ::solver {

using parser::DeckIndex;
using parser::Record;

namespace {

const std::vector<std::string> kFeKeywords = {
    "FE_MODEL",        "CONTROL_FE_MODEL", "CONTROL_FE_TIME_STEP", "PART",           "PROPERTY.MEM3",
    "PROPERTY.MEM4",   "PROPERTY.SHELL3",  "PROPERTY.SHELL4",      "PROPERTY.SOLID8", "PROPERTY.TRUSS",
    "MATERIAL.NULL",   "MATERIAL.ISOLIN",  "MATERIAL.ISOTEN",      "MATERIAL.MOONEY_RIVLIN",
    "MATERIAL.FOAM",   "MATERIAL.ISOPLA",  "GROUP_FE",             "SUPPORT",        "INITIAL.FE_MODEL", "OUTPUT_FE",
    "RIGID_ELEMENT"};

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string leaf(const std::string& path) { return path.substr(path.rfind('/') + 1); }

// The ids of an `ids` attribute (validated by the index: integers, FIRST:LAST, ALL).
// ALL is returned as an empty vector with all = true.
std::vector<long> parse_ids(const std::string& text, bool& all) {
    std::vector<long> out;
    all = false;
    for (const std::string& tok : parser::split_ws(text)) {
        if (tok == "ALL") {
            all = true;
            continue;
        }
        const auto colon = tok.find(':');
        const long lo = std::stol(tok.substr(0, colon));
        const long hi = colon == std::string::npos ? lo : std::stol(tok.substr(colon + 1));
        for (long i = lo; i <= hi; ++i) out.push_back(i);
    }
    return out;
}

// Point masses (body frame) -> mass, centre and inertia about the centre.
struct MassSum {
    double m = 0;
    Vec3 first = Vec3::Zero();   // sum m r
    Mat3 second = Mat3::Zero();  // sum m (r.r I - r r^T): inertia about the body origin
    void add(double mass, const Vec3& r) {
        m += mass;
        first += mass * r;
        second += mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    MassProperties properties() const {
        MassProperties p;
        p.mass = m;
        if (m <= 0) return p;
        p.com = first / m;
        p.inertia = second - m * (p.com.squaredNorm() * Mat3::Identity() - p.com * p.com.transpose());
        return p;
    }
};

class FeCompiler {
public:
    FeCompiler(const DeckIndex& ix, Model& m, const FeCompileMaps& maps) : ix_(ix), m_(m), maps_(maps), fe_(m.fe) {}

    FeGroups groups() const { return FeGroups{group_nodes_, group_model_, group_listed_, group_elements_}; }

    void run() {
        const Record& root = ix_.deck().root;
        for (const Record* s : ix_.children(root, "SYSTEM.MODEL"))
            for (const Record* f : ix_.children(*s, "FE_MODEL")) fe_model(*s, *f);
        if (fe_.empty()) return;
        check_materials();
        fe::compute_lumped_mass(fe_, m_.functions);
        check_initial_geometry();
        rigid_element_groups();   // before mass scaling: the elements inside one need none
        fe::apply_mass_scaling(fe_, m_.functions);
        for (const Record* s : ix_.children(root, "SYSTEM.MODEL")) {
            for (const Record* r : ix_.children(*s, "SUPPORT")) support(*r, nullptr);
            for (const Record* f : ix_.children(*s, "FE_MODEL"))
                for (const Record* r : ix_.children(*f, "SUPPORT")) support(*r, f);
        }
        rigid_element_bodies();
        initial_motion_bodies();
        check_unsupported();
        move_mass_to_bodies();
        for (const Record* r : ix_.children(root, "OUTPUT_FE")) {
            FeOutput o;
            o.name = r->name();
            o.loc = r->loc;
            if (o.name == "time") ix_.fail(*r, "NAME", "\"time\" is reserved for the time axis of /time_history");
            const int mi = fe_model_index_.at(ix_.ref(*r, "FE_MODEL"));
            // ALL (the default) resolves to every PART of the deck: it means the FE model's own.
            bool all = r->find("PART_LIST") == nullptr;
            if (!all)
                for (const std::string& tok : parser::split_ws(*r->find("PART_LIST"))) all = all || tok == "ALL";
            o.element_stress = ix_.str(*r, "ELEMENT_STRESS") == "ON";
            for (const Record* p : ix_.refs(*r, "PART_LIST")) {
                const int pi = part_index(*p);
                if (pi < 0 || fe_.parts[static_cast<size_t>(pi)].fe_model != mi) {
                    if (all) continue;
                    ix_.fail(*r, "PART_LIST", "PART \"" + p->name() + "\" is not in FE_MODEL \"" +
                                                  leaf(fe_.models[static_cast<size_t>(mi)].name) + "\"");
                }
                o.parts.push_back(pi);
                if (!o.element_stress) continue;
                const fe::Part& part = fe_.parts[static_cast<size_t>(pi)];
                if (part.rigid) {
                    // No stress is computed for it (it moves with its support): nothing to write.
                    if (all) continue;
                    const bool null = fe_.materials[static_cast<size_t>(part.material)].kind == fe::MaterialKind::Null;
                    ix_.fail(*r, "PART_LIST",
                             "PART \"" + p->name() + "\" " +
                                 (null ? "has MATERIAL.NULL" : "is rigid (MATERIAL.ISOLIN RIGID=ON)") +
                                 ": it carries no stress, so ELEMENT_STRESS=ON has nothing to write for it; leave it "
                                 "out of PART_LIST (or give it its own OUTPUT_FE with ELEMENT_STRESS=OFF)");
                }
                for (int b = 0; b < static_cast<int>(fe_.blocks.size()); ++b)
                    if (fe_.blocks[static_cast<size_t>(b)].part == pi) o.stress_blocks.push_back(b);
            }
            std::sort(o.stress_blocks.begin(), o.stress_blocks.end());
            if (o.element_stress && o.stress_blocks.empty())
                m_.warnings.push_back(parser::error_prefix(ix_.deck(), *r, "ELEMENT_STRESS") +
                                      "writes nothing: every listed part is rigid or has MATERIAL.NULL");
            m_.fe_outputs.push_back(std::move(o));
        }
        for (const Record* s : ix_.children(root, "SYSTEM.MODEL"))
            for (const Record* r : ix_.children(*s, "INITIAL.FE_MODEL")) {
                fe::FeModelInfo& info = fe_.models[static_cast<size_t>(fe_model_index_.at(ix_.ref(*r, "FE_MODEL")))];
                if (info.settle_time > 0) ix_.fail(*r, "FE_MODEL", "the FE model already has an INITIAL.FE_MODEL");
                info.settle_time = ix_.real(*r, "SETTLE_TIME");
                info.settle_damping = r->find("SETTLE_DAMPING") ? ix_.real(*r, "SETTLE_DAMPING") : 20 / info.settle_time;
            }
    }

private:
    struct ModelNames {                               // per FE_MODEL: ids -> indices
        std::unordered_map<long, int> node, element_block, element_index, part;
    };

    void fe_model(const Record& sys, const Record& f) {
        fe::FeModelInfo info;
        info.name = ix_.path_of(f);
        info.system = maps_.systems.at(&sys);
        info.loc = f.loc;
        if (const Record* c = ix_.child(f, "CONTROL_FE_TIME_STEP")) {
            info.reduction_factor = ix_.real(*c, "REDUCTION_FACTOR");
            if (info.reduction_factor > 1)
                ix_.fail(*c, "REDUCTION_FACTOR", "must not exceed 1: the step would be longer than the stable (Courant) step");
            info.min_step = ix_.real(*c, "MIN_STEP");
            info.max_step = c->find("MAX_STEP") ? ix_.real(*c, "MAX_STEP") : 0.0;
            if (info.max_step > 0 && info.max_step < info.min_step)
                ix_.fail(*c, "MAX_STEP", "must not be below MIN_STEP (" + fmt(info.min_step) +
                                            " s): the mass scaling would add mass for a step the model never takes");
            info.cycles = c->find("NR_OF_CYCLES") ? static_cast<int>(ix_.integer(*c, "NR_OF_CYCLES")) : 0;
            info.variable_step = ix_.str(*c, "TIME_STEP_MTH") == "VARIABLE";
        }
        bool at_rest = false;
        if (const Record* c = ix_.child(f, "CONTROL_FE_MODEL")) {
            info.hourglass = ix_.str(*c, "HOURGLASS") == "ON";
            at_rest = ix_.str(*c, "INITIAL_MOTION") == "REST";
        }
        const int mi = static_cast<int>(fe_.models.size());
        starts_at_rest_.push_back(at_rest);
        placed_on_.push_back(-1);
        fe_model_index_[&f] = mi;
        fe_.models.push_back(info);
        ModelNames& names = names_[mi];

        for (const Record* r : ix_.children(f))
            if (r->keyword.rfind("MATERIAL.", 0) == 0) material(*r);
        for (const Record* r : ix_.children(f))
            if (r->keyword.rfind("PROPERTY.", 0) == 0) property(*r);
        for (const Record* r : ix_.children(f, "PART")) part(*r, mi, names);

        std::vector<const Record*> coords, elements;
        for (const Record* t : ix_.children(f, "TABLE")) {
            const std::string type = ix_.str(*t, "TYPE");
            if (type == "COORDINATE.CARTESIAN") coords.push_back(t);
            else if (type.rfind("ELEMENT.", 0) == 0) elements.push_back(t);
        }
        if (coords.empty()) ix_.fail(f, "", "has no nodes: add a <TABLE TYPE=\"COORDINATE.CARTESIAN\"> with | ID X Y Z | rows");
        const int first_node = fe_.node_count();
        for (const Record* t : coords) nodes(*t, mi, names);
        if (const Record* c = ix_.child(f, "CRDSYS_OBJECT_1.MB")) placed_on_[static_cast<size_t>(mi)] = place(*c, first_node);
        for (const Record* t : elements) element_table(*t, mi, names);
        for (const Record* g : ix_.children(f, "GROUP_FE")) group(*g, mi, names);
    }

    // The FE model's coordinates are given in the frame `c` (on its body where the body starts):
    // a mesh written in its body's frame follows the positioned dummy (POS_*, INITIAL.JOINT_POS).
    // Returns the body (-1: the reference space).
    int place(const Record& c, int first_node) {
        int body = -1;
        const Frame local = maps_.frame_of(c);
        Vec3 origin = local.origin;
        Mat3 rot = local.rot;
        if (const Record* b = ix_.ref(c, "BODY")) {
            if (!initial_pose_) {
                initial_pose_ = std::make_unique<mb::MbState>();
                mb::init(m_, *initial_pose_);
            }
            body = maps_.bodies.at(b);
            const auto bi = static_cast<size_t>(body);
            const Mat3& R = initial_pose_->body_rot[bi];
            origin = initial_pose_->body_pos[bi] + R * origin;
            rot = R * rot;
        }
        for (int n = first_node; n < fe_.node_count(); ++n) {
            double* x = fe_.x0.data() + 3 * static_cast<size_t>(n);
            const Vec3 g = origin + rot * Vec3(x[0], x[1], x[2]);
            x[0] = g[0], x[1] = g[1], x[2] = g[2];
        }
        return body;
    }

    // CONTROL_FE_MODEL INITIAL_MOTION=BODY: the body that carries each model, whose rigid
    // motion its free nodes start with (the body it is placed on, else its supports' one body).
    void initial_motion_bodies() {
        std::vector<std::vector<int>> support_bodies(fe_.models.size());
        for (const fe::Support& s : fe_.supports) {
            auto& b = support_bodies[static_cast<size_t>(fe_.node_model[static_cast<size_t>(s.nodes.front())])];
            if (std::find(b.begin(), b.end(), s.body) == b.end()) b.push_back(s.body);
        }
        for (size_t mi = 0; mi < fe_.models.size(); ++mi) {
            int body = placed_on_[mi];
            if (body < 0 && support_bodies[mi].size() == 1) body = support_bodies[mi].front();
            fe_.models[mi].initial_motion_body = starts_at_rest_[mi] ? -1 : body;
        }
    }

    void material(const Record& r) {
        fe::Material mat;
        mat.name = ix_.path_of(r);
        mat.loc = r.loc;
        const std::string& k = r.keyword;
        auto real_or = [&](const char* a, double d) { return r.find(a) ? ix_.real(r, a) : d; };
        auto fn = [&](const char* a) {
            const Record* f = ix_.ref(r, a);
            return f ? maps_.functions.at(f) : -1;
        };
        // What most materials share (required where the schema has them).
        mat.density = k == "MATERIAL.NULL" ? ix_.real(r, "DENSITY_NULL") : ix_.real(r, "DENSITY");
        mat.E = real_or("E", 0);
        mat.nu = real_or("NU", 0);
        if (k == "MATERIAL.NULL") {
            mat.kind = fe::MaterialKind::Null;
            mat.contact_e = real_or("CONTACT_E", 0);
            mat.contact_nu = real_or("CONTACT_NU", 0);
        } else if (k == "MATERIAL.ISOLIN") {
            mat.kind = fe::MaterialKind::IsoLin;
            damping(r, mat);
            mat.rigid = ix_.str(r, "RIGID") == "ON";
        } else if (k == "MATERIAL.ISOTEN") {
            mat.kind = fe::MaterialKind::IsoTen;
        } else if (k == "MATERIAL.MOONEY_RIVLIN") {
            mat.kind = fe::MaterialKind::MooneyRivlin;
            mat.mr_a = ix_.real(r, "A");
            mat.mr_b = ix_.real(r, "B");
            damping(r, mat);
            mat.E = 4 * (mat.mr_a + mat.mr_b) * (1 + mat.nu);   // small strain: G = 2(A + B), E = 2G(1 + nu)
        } else if (k == "MATERIAL.FOAM") {
            mat.kind = fe::MaterialKind::Foam;
            mat.load_function = fn("LOAD_FUNC");
            mat.unload_function = fn("UNLOAD_FUNC");
            mat.e_tension = real_or("E_TENSION", 0);
            mat.hys_slope = real_or("HYS_SLOPE", 0);
            const std::string h = ix_.str(r, "HYS_MODEL");
            mat.hysteresis = h == "1" ? fe::FoamHysteresis::Shifted : h == "2" ? fe::FoamHysteresis::Slope
                                                                                : fe::FoamHysteresis::None;
            const std::string rm = ix_.str(r, "RATE_MODEL");
            mat.rate = rm == "COWPER_SYMONDS" ? fe::RateModel::CowperSymonds
                       : rm == "JOHNSON_COOK" ? fe::RateModel::JohnsonCook
                                              : fe::RateModel::None;
            mat.rate_d = real_or("RATE_D", 0);
            mat.rate_p = real_or("RATE_P", 0);
            mat.rate_filter = real_or("RATE_FILTER", 0);
        } else if (k == "MATERIAL.ISOPLA") {
            mat.kind = fe::MaterialKind::IsoPla;
            mat.yield_stress = ix_.real(r, "YIELD_STRESS");
            mat.hardening_function = fn("HARD_FUNC");
        }
        material_[&r] = static_cast<int>(fe_.materials.size());
        fe_.materials.push_back(std::move(mat));
    }

    void damping(const Record& r, fe::Material& mat) {
        mat.damp_coef = ix_.real(r, "DAMP_COEF");
        mat.damping = mat.damp_coef <= 0                                ? fe::DampMethod::None
                      : ix_.str(r, "DAMP_MTH") == "CONSTANT" ? fe::DampMethod::Constant
                                                              : fe::DampMethod::ElementStep;
    }

    void property(const Record& r) {
        fe::Property p;
        p.name = ix_.path_of(r);
        p.loc = r.loc;
        const std::string& k = r.keyword;
        if (r.find("THICK")) p.thickness = ix_.real(r, "THICK");
        if (r.find("AREA") || k == "PROPERTY.TRUSS") p.area = ix_.real(r, "AREA");
        if (k == "PROPERTY.MEM4" || k == "PROPERTY.SHELL4" || k == "PROPERTY.SOLID8") p.hourglass = ix_.real(r, "HOURGLASS_PAR");
        if (k == "PROPERTY.SHELL3" || k == "PROPERTY.SHELL4") {
            p.thickness_points = static_cast<int>(ix_.integer(r, "INT_POINT"));
            if (p.thickness_points > 9) ix_.fail(r, "INT_POINT", "at most 9 through-thickness points");
        }
        if (k == "PROPERTY.SOLID8") {
            p.full_integration = ix_.str(r, "FULL_INT") == "ON";
            p.bulk_quadratic = ix_.real(r, "BULK_VISC_QUAD");
            p.bulk_linear = ix_.real(r, "BULK_VISC_LIN");
        }
        property_[&r] = static_cast<int>(fe_.properties.size());
        property_keyword_.push_back(k);
        fe_.properties.push_back(std::move(p));
    }

    void part(const Record& r, int mi, ModelNames& names) {
        fe::Part p;
        p.name = ix_.path_of(r);
        p.id = static_cast<int>(ix_.integer(r, "ID"));
        p.fe_model = mi;
        p.loc = r.loc;
        p.material = material_.at(ix_.ref(r, "MATERIAL"));
        p.property = property_.at(ix_.ref(r, "PROPERTY"));
        const fe::Material& mat = fe_.materials[static_cast<size_t>(p.material)];
        p.rigid = mat.rigid || mat.kind == fe::MaterialKind::Null;
        if (names.part.count(p.id)) ix_.fail(r, "ID", "part id " + std::to_string(p.id) + " is used twice in this FE_MODEL");
        names.part[p.id] = static_cast<int>(fe_.parts.size());
        part_record_.push_back(&r);
        fe_.parts.push_back(std::move(p));
    }

    void nodes(const Record& t, int mi, ModelNames& names) {
        const parser::Table& tab = ix_.table(t);
        const int cid = tab.column("ID"), cx = tab.column("X"), cy = tab.column("Y"), cz = tab.column("Z");
        for (size_t i = 0; i < tab.rows.size(); ++i) {
            const auto& row = tab.rows[i];
            const long id = std::lround(row[static_cast<size_t>(cid)]);
            if (names.node.count(id))
                fail_row(t, tab, i, "node " + std::to_string(id) + " is defined twice in this FE_MODEL");
            names.node[id] = fe_.node_count();
            fe_.node_ids.push_back(static_cast<std::int32_t>(id));
            fe_.node_model.push_back(mi);
            fe_.x0.insert(fe_.x0.end(), {row[static_cast<size_t>(cx)], row[static_cast<size_t>(cy)], row[static_cast<size_t>(cz)]});
        }
    }

    [[noreturn]] void fail_row(const Record& t, const parser::Table& tab, size_t row, const std::string& what) const {
        const parser::SourceLoc loc{t.loc.file, tab.row_lines[row]};
        throw parser::DeckError(ix_.deck().where(loc) + ": TABLE TYPE=\"" + ix_.str(t, "TYPE") + "\" row " +
                                    std::to_string(row + 1) + ": " + what,
                                loc);
    }

    // The formulation of an element table type with a property keyword, or a message.
    static bool formulation_of(const std::string& type, const std::string& prop, bool full, fe::Formulation& out) {
        using F = fe::Formulation;
        if (type == "ELEMENT.TRUSS2" && prop == "PROPERTY.TRUSS") out = F::Truss;
        else if (type == "ELEMENT.TRIAD3" && prop == "PROPERTY.MEM3") out = F::Membrane3;
        else if (type == "ELEMENT.TRIAD3" && prop == "PROPERTY.SHELL3") out = F::Shell3;
        else if (type == "ELEMENT.QUAD4" && prop == "PROPERTY.MEM4") out = F::Membrane4;
        else if (type == "ELEMENT.QUAD4" && prop == "PROPERTY.SHELL4") out = F::Shell4;
        else if (type == "ELEMENT.HEXA8" && prop == "PROPERTY.SOLID8") out = full ? F::Solid8Full : F::Solid8Reduced;
        else if (type == "ELEMENT.TETRA4" && prop == "PROPERTY.SOLID8") out = F::Tetra4;
        else return false;
        return true;
    }

    static const char* properties_for(const std::string& type) {
        if (type == "ELEMENT.TRUSS2") return "PROPERTY.TRUSS";
        if (type == "ELEMENT.TRIAD3") return "PROPERTY.MEM3 or PROPERTY.SHELL3";
        if (type == "ELEMENT.QUAD4") return "PROPERTY.MEM4 or PROPERTY.SHELL4";
        return "PROPERTY.SOLID8";
    }

    void element_table(const Record& t, int mi, ModelNames& names) {
        const parser::Table& tab = ix_.table(t);
        const std::string type = ix_.str(t, "TYPE");
        const int cid = tab.column("ID"), cpart = tab.column("PART");
        const int nn = type == "ELEMENT.TRUSS2" ? 2 : type == "ELEMENT.TRIAD3" ? 3 : type == "ELEMENT.HEXA8" ? 8 : 4;
        std::array<int, 8> cn{};
        for (int k = 0; k < nn; ++k) cn[static_cast<size_t>(k)] = tab.column("N" + std::to_string(k + 1));
        for (size_t i = 0; i < tab.rows.size(); ++i) {
            const auto& row = tab.rows[i];
            const long id = std::lround(row[static_cast<size_t>(cid)]);
            const long pid = std::lround(row[static_cast<size_t>(cpart)]);
            auto pit = names.part.find(pid);
            if (pit == names.part.end())
                fail_row(t, tab, i, "element " + std::to_string(id) + ": no PART with ID=" + std::to_string(pid) +
                                        " in this FE_MODEL" + part_list(mi));
            const int part = pit->second;
            const fe::Part& P = fe_.parts[static_cast<size_t>(part)];
            const std::string& pk = property_keyword_[static_cast<size_t>(P.property)];
            fe::Formulation form{};
            if (!formulation_of(type, pk, fe_.properties[static_cast<size_t>(P.property)].full_integration, form))
                fail_row(t, tab, i, "element " + std::to_string(id) + " of PART \"" + leaf(P.name) + "\": a " +
                                        type.substr(8) + " element needs " + properties_for(type) + ", the part has " + pk);
            if (names.element_block.count(id))
                fail_row(t, tab, i, "element id " + std::to_string(id) + " is used twice in this FE_MODEL");
            // The block of (part, formulation): created at first use, in deck order.
            const auto key = std::make_pair(part, static_cast<int>(form));
            auto bit = block_of_.find(key);
            if (bit == block_of_.end()) {
                fe::ElementBlock b;
                b.formulation = form;
                b.part = part;
                b.loc = t.loc;
                bit = block_of_.emplace(key, static_cast<int>(fe_.blocks.size())).first;
                fe_.blocks.push_back(std::move(b));
            }
            fe::ElementBlock& b = fe_.blocks[static_cast<size_t>(bit->second)];
            std::set<long> distinct;
            for (int k = 0; k < nn; ++k) {
                const long nid = std::lround(row[static_cast<size_t>(cn[static_cast<size_t>(k)])]);
                auto nit = names.node.find(nid);
                if (nit == names.node.end())
                    fail_row(t, tab, i, "element " + std::to_string(id) + ": node " + std::to_string(nid) +
                                            " (N" + std::to_string(k + 1) + ") is not in the COORDINATE.CARTESIAN table of FE_MODEL \"" +
                                            leaf(fe_.models[static_cast<size_t>(mi)].name) + "\"");
                if (!distinct.insert(nid).second)
                    fail_row(t, tab, i, "element " + std::to_string(id) + ": node " + std::to_string(nid) +
                                            " appears twice (a degenerate element; use a " +
                                            (nn == 4 && type == "ELEMENT.QUAD4" ? std::string("TRIAD3") : std::string("lower-order element")) + ")");
                b.nodes.push_back(nit->second);
            }
            names.element_block[id] = bit->second;
            names.element_index[id] = b.count;
            b.ids.push_back(static_cast<std::int32_t>(id));
            b.rows.push_back(tab.row_lines[i]);
            ++b.count;
        }
    }

    std::string part_list(int mi) const {
        std::string s;
        int n = 0;
        for (const auto& p : fe_.parts)
            if (p.fe_model == mi) s += (n++ ? ", " : " (parts: ") + std::to_string(p.id);
        return n ? s + ")" : " (it has no PART)";
    }

    void group(const Record& g, int mi, const ModelNames& names) {
        std::vector<int> nodes = node_list(g, mi, names);
        group_listed_[&g] = nodes;
        std::vector<std::pair<int, int>>& elements = group_elements_[&g];
        bool all = false;
        if (g.find("ELEMENT_LIST")) {
            for (long id : parse_ids(ix_.str(g, "ELEMENT_LIST"), all)) {
                auto it = names.element_block.find(id);
                if (it == names.element_block.end())
                    ix_.fail(g, "ELEMENT_LIST", "element " + std::to_string(id) + " is not in FE_MODEL \"" +
                                                    leaf(fe_.models[static_cast<size_t>(mi)].name) + "\"");
                const fe::ElementBlock& b = fe_.blocks[static_cast<size_t>(it->second)];
                const int nn = fe::nodes_per_element(b.formulation), e = names.element_index.at(id);
                for (int k = 0; k < nn; ++k) nodes.push_back(b.nodes[static_cast<size_t>(e * nn + k)]);
                elements.emplace_back(it->second, e);
            }
            if (all)
                for (size_t bi = 0; bi < fe_.blocks.size(); ++bi) {
                    const auto& b = fe_.blocks[bi];
                    if (fe_.parts[static_cast<size_t>(b.part)].fe_model != mi) continue;
                    nodes.insert(nodes.end(), b.nodes.begin(), b.nodes.end());
                    for (int e = 0; e < b.count; ++e) elements.emplace_back(static_cast<int>(bi), e);
                }
        }
        for (const Record* p : ix_.refs(g, "PART_LIST")) {
            const int pi = part_index(*p);
            for (size_t bi = 0; bi < fe_.blocks.size(); ++bi) {
                const auto& b = fe_.blocks[bi];
                if (b.part != pi) continue;
                nodes.insert(nodes.end(), b.nodes.begin(), b.nodes.end());
                for (int e = 0; e < b.count; ++e) elements.emplace_back(static_cast<int>(bi), e);
            }
        }
        std::sort(elements.begin(), elements.end());
        elements.erase(std::unique(elements.begin(), elements.end()), elements.end());
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        if (nodes.empty()) ix_.fail(g, "", "the group has no nodes");
        group_nodes_[&g] = std::move(nodes);
        group_model_[&g] = mi;
    }

    int part_index(const Record& p) const {
        for (size_t i = 0; i < part_record_.size(); ++i)
            if (part_record_[i] == &p) return static_cast<int>(i);
        return -1;
    }

    // NODE_LIST (ids, ranges, ALL) minus NODE_LIST_EXCL, as node indices of FE model mi.
    std::vector<int> node_list(const Record& r, int mi, const ModelNames& names) const {
        std::vector<int> nodes;
        if (!r.find("NODE_LIST")) return nodes;
        bool all = false;
        for (long id : parse_ids(ix_.str(r, "NODE_LIST"), all)) nodes.push_back(node_in(r, "NODE_LIST", mi, names, id));
        if (all)
            for (int i = 0; i < fe_.node_count(); ++i)
                if (fe_.node_model[static_cast<size_t>(i)] == mi) nodes.push_back(i);
        if (r.find("NODE_LIST_EXCL")) {
            bool all_ex = false;
            std::set<int> ex;
            for (long id : parse_ids(ix_.str(r, "NODE_LIST_EXCL"), all_ex)) ex.insert(node_in(r, "NODE_LIST_EXCL", mi, names, id));
            if (all_ex) return {};
            std::erase_if(nodes, [&](int n) { return ex.count(n) > 0; });
        }
        return nodes;
    }

    int node_in(const Record& r, const char* attr, int mi, const ModelNames& names, long id) const {
        auto it = names.node.find(id);
        if (it == names.node.end())
            ix_.fail(r, attr, "node " + std::to_string(id) + " is not in FE_MODEL \"" +
                                  leaf(fe_.models[static_cast<size_t>(mi)].name) + "\"");
        return it->second;
    }

    void check_materials() {
        for (const fe::Material& mat : fe_.materials) {
            try {
                fe::check_material(mat, m_.functions);
            } catch (const parser::DeckError& e) {
                throw parser::DeckError(m_.where(mat.loc) + ": " + e.what(), mat.loc);
            }
        }
    }

    void check_initial_geometry() {
        for (int b = 0; b < static_cast<int>(fe_.blocks.size()); ++b) {
            const fe::KernelContext ctx = fe::kernel_context(fe_, m_.functions, b);
            // What a kernel refuses about its part (a material it has no stress mode for, a
            // thickness ...) is a deck error at the property's line.
            try {
                fe::BlockState bs;
                fe::init_block_state(ctx, fe_.x0.data(), bs);
            } catch (const parser::DeckError& e) {
                throw parser::DeckError(m_.where(e.loc()) + ": " + e.what(), e.loc());
            }
            for (int e = 0; e < ctx.block.count; ++e) {
                const double vol = fe::element_volume(ctx, e, fe_.x0.data());
                if (!(vol > 0)) {
                    const parser::SourceLoc loc{ctx.block.loc.file, ctx.block.rows[static_cast<size_t>(e)]};
                    throw parser::DeckError(m_.where(loc) + ": element " + std::to_string(ctx.block.ids[static_cast<size_t>(e)]) +
                                                " of PART \"" + leaf(ctx.part.name) + "\" (" +
                                                fe::formulation_name(ctx.block.formulation) + ") starts with " +
                                                (fe::nodes_per_element(ctx.block.formulation) >= 4 &&
                                                         ctx.block.formulation != fe::Formulation::Shell4 &&
                                                         ctx.block.formulation != fe::Formulation::Membrane4
                                                     ? "volume "
                                                     : "size ") +
                                                fmt(vol) + ": its nodes are numbered inside out or coincide",
                                            loc);
                }
            }
        }
    }

    void support(const Record& r, const Record* enclosing) {
        const Record* fm = r.find("FE_MODEL") ? ix_.ref(r, "FE_MODEL") : enclosing;
        if (!fm) {
            // In a SYSTEM.MODEL without FE_MODEL: the system's only FE model.
            const Record* sys = ix_.entry(r).parent;
            auto kids = ix_.children(*sys, "FE_MODEL");
            if (kids.size() != 1)
                ix_.fail(r, "FE_MODEL", kids.empty() ? "names no FE_MODEL and the system has none"
                                                     : "must name the FE_MODEL: the system has several");
            fm = kids[0];
        }
        const int mi = fe_model_index_.at(fm);
        const ModelNames& names = names_.at(mi);
        fe::Support s;
        s.loc = r.loc;
        s.body = maps_.bodies.at(ix_.ref(r, "BODY"));
        std::vector<std::int32_t> nodes = node_list(r, mi, names);
        for (const Record* g : ix_.refs(r, "GROUP_LIST")) {
            auto it = group_nodes_.find(g);
            if (it == group_nodes_.end() || group_model_.at(g) != mi)
                ix_.fail(r, "GROUP_LIST", "\"" + g->name() + "\" is not a GROUP_FE of FE_MODEL \"" +
                                              leaf(fe_.models[static_cast<size_t>(mi)].name) +
                                              "\" (a SUPPORT ties the nodes of one FE model)");
            nodes.insert(nodes.end(), it->second.begin(), it->second.end());
        }
        std::sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        if (nodes.empty()) ix_.fail(r, "", "supports no nodes: give NODE_LIST or GROUP_LIST");
        fe_.node_supported.resize(fe_.node_ids.size(), 0);
        for (int n : nodes) {
            if (support_of_.count(n)) {
                const fe::Support& other = fe_.supports[static_cast<size_t>(support_of_[n])];
                ix_.fail(r, "", "node " + std::to_string(fe_.node_ids[static_cast<size_t>(n)]) +
                                    " is already supported by the SUPPORT at " + m_.where(other.loc) +
                                    " (a node moves with one body)");
            }
            support_of_[n] = static_cast<int>(fe_.supports.size());
            fe_.node_supported[static_cast<size_t>(n)] = 1;
        }
        s.nodes = std::move(nodes);
        fe_.supports.push_back(std::move(s));
    }

    // RIGID_ELEMENT: the nodes of its groups move as one rigid body; RIGID_ELEMENTs sharing
    // nodes are one body (MADYMO merges them). With a supported node the whole group joins
    // that body (a Support, as a rigid part); else it is a free body of its nodes' masses.
    void rigid_element_groups() {
        struct Raw {
            const Record* r;
            int mi;
            std::vector<int> nodes;
        };
        std::vector<Raw> raws;
        for (const Record* s : ix_.children(ix_.deck().root, "SYSTEM.MODEL"))
            for (const Record* f : ix_.children(*s, "FE_MODEL"))
                for (const Record* r : ix_.children(*f, "RIGID_ELEMENT")) {
                    Raw raw{r, fe_model_index_.at(f), {}};
                    for (const Record* g : ix_.refs(*r, "GROUP_LIST")) {
                        auto it = group_nodes_.find(g);
                        if (it == group_nodes_.end() || group_model_.at(g) != raw.mi)
                            ix_.fail(*r, "GROUP_LIST", "\"" + g->name() + "\" is not a GROUP_FE of FE_MODEL \"" +
                                                           leaf(fe_.models[static_cast<size_t>(raw.mi)].name) + "\"");
                        raw.nodes.insert(raw.nodes.end(), it->second.begin(), it->second.end());
                    }
                    std::sort(raw.nodes.begin(), raw.nodes.end());
                    raw.nodes.erase(std::unique(raw.nodes.begin(), raw.nodes.end()), raw.nodes.end());
                    if (raw.nodes.empty()) ix_.fail(*r, "GROUP_LIST", "its groups have no nodes");
                    raws.push_back(std::move(raw));
                }
        if (raws.empty()) return;
        // Union-find over the records by shared nodes; the smallest record index is the root.
        std::vector<size_t> up(raws.size());
        for (size_t i = 0; i < up.size(); ++i) up[i] = i;
        auto root = [&](size_t i) {
            while (up[i] != i) i = up[i] = up[up[i]];
            return i;
        };
        std::unordered_map<int, size_t> owner;
        for (size_t i = 0; i < raws.size(); ++i)
            for (int n : raws[i].nodes) {
                auto [it, fresh] = owner.emplace(n, i);
                if (fresh) continue;
                const size_t a = root(it->second), b = root(i);
                if (a != b) up[std::max(a, b)] = std::min(a, b);
            }
        std::map<size_t, size_t> element_of;   // root record -> rigid element
        std::vector<const Record*> first;      // per rigid element: its first record (messages)
        for (size_t i = 0; i < raws.size(); ++i) {
            const size_t k = root(i);
            auto [it, fresh] = element_of.emplace(k, fe_.rigid_elements.size());
            if (fresh) {
                fe::RigidElement re;
                re.name = ix_.path_of(*raws[k].r);
                re.loc = raws[k].r->loc;
                re.fe_model = raws[k].mi;
                fe_.rigid_elements.push_back(std::move(re));
                first.push_back(raws[k].r);
            }
            fe::RigidElement& re = fe_.rigid_elements[it->second];
            if (i != k) re.merged.push_back(ix_.path_of(*raws[i].r));
            re.nodes.insert(re.nodes.end(), raws[i].nodes.begin(), raws[i].nodes.end());
        }
        std::vector<int> owner_of(fe_.node_ids.size(), -1);   // node -> its rigid element
        for (size_t e = 0; e < fe_.rigid_elements.size(); ++e) {
            fe::RigidElement& re = fe_.rigid_elements[e];
            std::sort(re.nodes.begin(), re.nodes.end());
            re.nodes.erase(std::unique(re.nodes.begin(), re.nodes.end()), re.nodes.end());
            for (int n : re.nodes) owner_of[static_cast<size_t>(n)] = static_cast<int>(e);
        }
        rigid_first_ = std::move(first);
        // A block whose every element lies inside one rigid element deforms never: it keeps its
        // mass but computes no forces and sets no time step (a steel part made rigid does not
        // keep its short step).
        for (fe::ElementBlock& b : fe_.blocks) {
            const int nn = fe::nodes_per_element(b.formulation);
            bool inert = b.count > 0;
            for (int e = 0; inert && e < b.count; ++e) {
                const int o = owner_of[static_cast<size_t>(b.nodes[static_cast<size_t>(e * nn)])];
                for (int k = 0; inert && k < nn; ++k)
                    inert = o >= 0 && owner_of[static_cast<size_t>(b.nodes[static_cast<size_t>(e * nn + k)])] == o;
            }
            b.inert = inert;
        }
    }

    // With a supported node a rigid element joins that body (a Support, as a rigid part); else
    // it is a free body of its nodes' masses (mass scaling included).
    void rigid_element_bodies() {
        const std::vector<const Record*>& first = rigid_first_;
        fe_.node_supported.resize(fe_.node_ids.size(), 0);
        for (size_t e = 0; e < fe_.rigid_elements.size(); ++e) {
            fe::RigidElement& re = fe_.rigid_elements[e];
            const Record& rec = *first[e];
            const std::string merged =
                re.merged.empty() ? "" : " (merged with " + join_leaves(re.merged) + ": they share nodes)";
            // Supported? Then it moves with that one body.
            int on = -1;   // index of the first support met
            for (int n : re.nodes) {
                auto it = support_of_.find(n);
                if (it == support_of_.end()) continue;
                if (on < 0) {
                    on = it->second;
                    continue;
                }
                const fe::Support& a = fe_.supports[static_cast<size_t>(on)];
                const fe::Support& b = fe_.supports[static_cast<size_t>(it->second)];
                if (a.body == b.body) continue;
                const int first_id = fe_.node_ids[static_cast<size_t>(first_node_of(re, on))];
                ix_.fail(rec, "", "node " + std::to_string(first_id) + " is supported on " + body_name(a.body) + " (SUPPORT at " +
                                      m_.where(a.loc) + ") and node " + std::to_string(fe_.node_ids[static_cast<size_t>(n)]) +
                                      " on " + body_name(b.body) + " (SUPPORT at " + m_.where(b.loc) + ")" + merged +
                                      ": a rigid element moves with one body");
            }
            if (on >= 0) {
                re.free = false;
                re.body = fe_.supports[static_cast<size_t>(on)].body;
                fe::Support s;
                s.body = re.body;
                s.loc = re.loc;
                for (int n : re.nodes)
                    if (!support_of_.count(n)) {
                        support_of_[n] = static_cast<int>(fe_.supports.size());
                        fe_.node_supported[static_cast<size_t>(n)] = 1;
                        s.nodes.push_back(n);
                    }
                if (!s.nodes.empty()) fe_.supports.push_back(std::move(s));
                continue;
            }
            // Free: mass, centre and inertia about it of the nodal point masses (+ the shell
            // nodes' rotational inertia, the same about every axis).
            MassSum sum;   // about the first node: no cancellation far from the origin
            const Vec3 ref = node_x0(re.nodes.front());
            for (int n : re.nodes) sum.add(fe_.mass[static_cast<size_t>(n)], node_x0(n) - ref);
            const MassProperties p = sum.properties();
            if (!(p.mass > 0))
                ix_.fail(rec, "", "its " + std::to_string(re.nodes.size()) + " nodes have no mass" + merged +
                                      " (they belong to no element with density): a free rigid body needs mass; give its "
                                      "groups nodes of elements with mass, or SUPPORT a node on a body");
            re.mass = p.mass;
            re.com0 = ref + p.com;
            re.inertia = p.inertia;
            if (!fe_.rot_inertia.empty())
                for (int n : re.nodes) re.inertia += fe_.rot_inertia[static_cast<size_t>(n)] * Mat3::Identity();
            const Vec3 pm = Eigen::SelfAdjointEigenSolver<Mat3>(re.inertia).eigenvalues();
            if (!(pm[0] > 1e-9 * pm[2]))
                ix_.fail(rec, "", "its nodes with mass lie on one line" + merged + " (principal moments of inertia " + fmt(pm[0]) +
                                      " " + fmt(pm[1]) + " " + fmt(pm[2]) +
                                      " kg*m^2): a free rigid body needs inertia about every axis; add nodes off that "
                                      "line to its groups, or SUPPORT a node on a body");
            re.inertia_inv = re.inertia.inverse();
            re.offset.reserve(3 * re.nodes.size());
            fe_.node_rigid.resize(fe_.node_ids.size(), -1);
            for (int n : re.nodes) {
                const Vec3 r = node_x0(n) - re.com0;
                re.offset.insert(re.offset.end(), {r.x(), r.y(), r.z()});
                fe_.node_rigid[static_cast<size_t>(n)] = static_cast<std::int32_t>(e);
            }
        }
    }

    Vec3 node_x0(int n) const {
        const auto i = 3 * static_cast<size_t>(n);
        return {fe_.x0[i], fe_.x0[i + 1], fe_.x0[i + 2]};
    }
    std::string body_name(int body) const {
        return body < 0 ? std::string("the reference space")
                        : "BODY \"" + leaf(m_.bodies[static_cast<size_t>(body)].name) + "\"";
    }
    int first_node_of(const fe::RigidElement& re, int support) const {
        for (int n : re.nodes) {
            auto it = support_of_.find(n);
            if (it != support_of_.end() && it->second == support) return n;
        }
        return re.nodes.front();
    }
    static std::string join_leaves(const std::vector<std::string>& paths) {
        std::string s;
        for (const auto& p : paths) s += (s.empty() ? "" : ", ") + ("RIGID_ELEMENT \"" + leaf(p) + "\"");
        return s;
    }

    bool in_free_rigid(size_t n) const { return !fe_.node_rigid.empty() && fe_.node_rigid[n] >= 0; }
    std::vector<const Record*> rigid_first_;   // per rigid element: its first RIGID_ELEMENT (messages)

    // Rigid parts and massless (NULL) nodes cannot move on their own (a free rigid element
    // moves them).
    void check_unsupported() {
        fe_.node_supported.resize(fe_.node_ids.size(), 0);
        for (const auto& b : fe_.blocks) {
            const fe::Part& p = fe_.parts[static_cast<size_t>(b.part)];
            const int nn = fe::nodes_per_element(b.formulation);
            for (int e = 0; e < b.count; ++e)
                for (int k = 0; k < nn; ++k) {
                    const auto n = static_cast<size_t>(b.nodes[static_cast<size_t>(e * nn + k)]);
                    if (fe_.node_supported[n] || in_free_rigid(n)) continue;
                    if (p.rigid)
                        throw parser::DeckError(m_.where(p.loc) + ": PART \"" + leaf(p.name) + "\": node " +
                                                    std::to_string(fe_.node_ids[n]) + " of element " +
                                                    std::to_string(b.ids[static_cast<size_t>(e)]) +
                                                    " is not supported: a rigid or NULL-material part moves only with "
                                                    "the body it is supported on (add it to a SUPPORT)",
                                                p.loc);
                }
        }
        for (size_t n = 0; n < fe_.node_ids.size(); ++n)
            if (!fe_.node_supported[n] && !in_free_rigid(n) && !(fe_.mass[n] > 0)) {
                const fe::FeModelInfo& info = fe_.models[static_cast<size_t>(fe_.node_model[n])];
                throw parser::DeckError(m_.where(info.loc) + ": FE_MODEL \"" + leaf(info.name) + "\": node " +
                                            std::to_string(fe_.node_ids[n]) +
                                            " has no mass (it belongs to no element, or only to NULL-material elements) "
                                            "and is not supported: it cannot move",
                                        info.loc);
            }
    }

    // The free nodes of parts that are partly supported (a flesh on its bone, thesis 3.3.1)
    // belong to the segment of the body holding most of the part's supported nodes: per body,
    // their masses at the initial positions in its frame. A node of two such parts counts once,
    // with the first part; a part with no supported node (the abdominal insert) is no segment's.
    std::vector<MassSum> attached_free_mass(const mb::MbState& st) const {
        std::vector<MassSum> sums(m_.bodies.size());
        std::vector<int> node_body(fe_.node_ids.size(), -1);
        for (const fe::Support& s : fe_.supports)
            for (int n : s.nodes) node_body[static_cast<size_t>(n)] = s.body;
        std::vector<std::map<int, int>> part_bodies(fe_.parts.size());   // body -> supported nodes of the part
        std::vector<int> seen(fe_.node_ids.size(), -1);                   // the part that counted the node
        for (const auto& b : fe_.blocks)
            for (int n : b.nodes) {
                const auto ni = static_cast<size_t>(n);
                if (!fe_.node_supported[ni] || node_body[ni] < 0 || seen[ni] == b.part) continue;
                seen[ni] = b.part;   // each node once per part (a block's elements share their nodes)
                ++part_bodies[static_cast<size_t>(b.part)][node_body[ni]];
            }
        std::vector<char> counted(fe_.node_ids.size(), 0);
        for (const auto& b : fe_.blocks) {
            const auto& pb = part_bodies[static_cast<size_t>(b.part)];
            if (pb.empty() || fe_.parts[static_cast<size_t>(b.part)].rigid) continue;
            const int body = std::max_element(pb.begin(), pb.end(), [](const auto& a, const auto& c) {
                                 return a.second < c.second;
                             })->first;
            const auto bi = static_cast<size_t>(body);
            for (int n : b.nodes) {
                const auto ni = static_cast<size_t>(n);
                if (counted[ni] || fe_.node_supported[ni] || in_free_rigid(ni)) continue;
                counted[ni] = 1;
                const Vec3 r = st.body_rot[bi].transpose() * (node_x0(n) - st.body_pos[bi]);
                sums[bi].add(fe_.mass[ni], r);
            }
        }
        return sums;
    }

    // The supported nodes' masses act on their bodies (the source's solver dropped them,
    // thesis 7.4; ours keeps total mass and momentum). Positions relative to the bodies come
    // from the initial configuration of the trees.
    void move_mass_to_bodies() {
        if (fe_.supports.empty()) return;
        mb::MbState st;
        mb::init(m_, st);
        std::vector<MassSum> sums(m_.bodies.size());
        for (fe::Support& s : fe_.supports) {
            s.local.clear();
            for (int n : s.nodes) {
                const Vec3 x(fe_.x0[3 * static_cast<size_t>(n)], fe_.x0[3 * static_cast<size_t>(n) + 1],
                             fe_.x0[3 * static_cast<size_t>(n) + 2]);
                if (s.body < 0) {
                    s.local.push_back(x);
                    continue;
                }
                const Vec3 r = st.body_rot[static_cast<size_t>(s.body)].transpose() * (x - st.body_pos[static_cast<size_t>(s.body)]);
                s.local.push_back(r);
                sums[static_cast<size_t>(s.body)].add(fe_.mass[static_cast<size_t>(n)], r);
            }
        }
        const std::vector<MassSum> attached = attached_free_mass(st);
        for (size_t b = 0; b < m_.bodies.size(); ++b) {
            Body& body = m_.bodies[b];
            body.fe = sums[b].properties();
            body.fe_attached = attached[b].properties();
            const MassProperties deck{body.mass, body.com, body.inertia};
            if (!body.compensate) {
                body.own = deck;
                const MassProperties total = combine(deck, body.fe, +1);
                body.mass = total.mass;
                body.com = total.com;
                body.inertia = total.inertia;
                continue;
            }
            // COMPENSATE=ON: the deck's values are the segment's; the body keeps the rest, the
            // supported nodes and the free nodes of its partly supported parts taken off.
            body.target = deck;
            body.own = combine(combine(deck, body.fe, -1), body.fe_attached, -1);
            auto fail = [&](const std::string& what) {
                throw parser::DeckError(m_.where(body.loc) + ": BODY.RIGID \"" + leaf(body.name) +
                                            "\" COMPENSATE=\"ON\": cannot be compensated: " + what,
                                        body.loc);
            };
            if (body.own.mass <= 1e-9 * deck.mass)
                fail("the supported FE nodes and its parts' free nodes weigh " + fmt(body.fe.mass + body.fe_attached.mass) +
                     " kg, the segment's MASS is " + fmt(deck.mass) +
                     " kg: the FE mass must be smaller than the target");
            Eigen::SelfAdjointEigenSolver<Mat3> es(body.own.inertia);
            const Vec3 p = es.eigenvalues();
            if (p.minCoeff() <= 1e-12 * std::max(1e-300, p.cwiseAbs().maxCoeff()) || p[0] + p[1] < p[2] * (1 - 1e-9))
                fail("what remains after the supported FE nodes is not a physical inertia (principal moments " + fmt(p[0]) +
                     " " + fmt(p[1]) + " " + fmt(p[2]) +
                     " kg*m^2): the FE mass lies too far from the centre of gravity for the target INERTIA");
            // The kernel moves the body with its supported nodes; the free nodes move themselves.
            const MassProperties moved = combine(body.own, body.fe, +1);
            body.mass = moved.mass;
            body.com = moved.com;
            body.inertia = moved.inertia;
        }
    }

    const DeckIndex& ix_;
    Model& m_;
    const FeCompileMaps& maps_;
    fe::FeModel& fe_;
    std::map<int, ModelNames> names_;
    std::unordered_map<const Record*, int> fe_model_index_, material_, property_;
    std::vector<std::string> property_keyword_;
    std::vector<const Record*> part_record_;
    std::map<std::pair<int, int>, int> block_of_;
    std::unordered_map<const Record*, std::vector<int>> group_nodes_, group_listed_;
    std::unordered_map<const Record*, int> group_model_;
    std::unordered_map<const Record*, std::vector<std::pair<int, int>>> group_elements_;
    std::unordered_map<int, int> support_of_;
    std::unique_ptr<mb::MbState> initial_pose_;   // the bodies where they start (placing FE models)
    std::vector<int> placed_on_;                 // per FE model: the body of its CRDSYS_OBJECT_1.MB (-1 none)
    std::vector<bool> starts_at_rest_;           // per FE model: CONTROL_FE_MODEL INITIAL_MOTION=REST
};

}  // namespace

FeGroups compile_fe(const DeckIndex& index, Model& model, const FeCompileMaps& maps) {
    FeCompiler c(index, model, maps);
    c.run();
    return c.groups();
}

FeSurface fe_surface(const DeckIndex& ix, const Model& m, const FeGroups& groups, const Record& g) {
    const fe::FeModel& F = m.fe;
    FeSurface S;
    S.name = ix.path_of(g);
    S.loc = g.loc;
    const std::vector<int>& gn = groups.nodes.at(&g);
    S.fe_model = groups.model.at(&g);
    const std::vector<std::int32_t> group_nodes(gn.begin(), gn.end());
    const std::vector<std::pair<int, int>>& elements = groups.elements.at(&g);
    const std::vector<fe::SurfaceSegment> segs =
        fe::surface_segments(F, S.fe_model, group_nodes, elements.empty() ? nullptr : &elements);
    std::vector<std::int32_t> nodes;
    for (const int n : groups.listed.at(&g)) nodes.push_back(n);   // the user's NODE_LIST, every node
    for (const fe::SurfaceSegment& s : segs) {
        S.segments.push_back(s.nodes);
        for (const std::int32_t n : s.nodes)
            if (n >= 0) nodes.push_back(n);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    if (nodes.empty())
        ix.fail(g, "", "has no contact surface: none of its elements is a shell or membrane or has a free solid face "
                       "(give it the PART_LIST of the parts that touch, or a NODE_LIST)");
    S.nodes = nodes;
    S.area.assign(nodes.size(), 0.0);
    S.half_thickness.assign(nodes.size(), 0.0);
    S.deformable.assign(nodes.size(), 0);
    auto slot = [&](std::int32_t n) {
        return static_cast<size_t>(std::lower_bound(S.nodes.begin(), S.nodes.end(), n) - S.nodes.begin());
    };
    auto X = [&](std::int32_t n) {
        const double* p = F.x0.data() + 3 * static_cast<size_t>(n);
        return Vec3(p[0], p[1], p[2]);
    };
    std::vector<std::vector<std::pair<int, int>>> elems(nodes.size());
    for (const fe::SurfaceSegment& s : segs) {
        const bool tri = s.nodes[3] < 0;
        const int k = tri ? 3 : 4;
        // |(x2 - x0) x (x3 - x1)| / 2 for a quadrilateral (exact when flat), half the cross product for a triangle
        const Vec3 a = tri ? Vec3((X(s.nodes[1]) - X(s.nodes[0])).cross(X(s.nodes[2]) - X(s.nodes[0])))
                           : Vec3((X(s.nodes[2]) - X(s.nodes[0])).cross(X(s.nodes[3]) - X(s.nodes[1])));
        const double area = 0.5 * a.norm();
        const fe::ElementBlock& B = F.blocks[static_cast<size_t>(s.block)];
        const fe::Part& P = F.parts[static_cast<size_t>(B.part)];
        const bool sheet = B.formulation == fe::Formulation::Shell3 || B.formulation == fe::Formulation::Shell4 ||
                           B.formulation == fe::Formulation::Membrane3 || B.formulation == fe::Formulation::Membrane4;
        for (int i = 0; i < k; ++i) {
            const std::int32_t n = s.nodes[static_cast<size_t>(i)];
            const size_t j = slot(n);
            S.area[j] += area / k;
            elems[j].emplace_back(s.block, s.element);
            if (!P.rigid && F.mass[static_cast<size_t>(n)] > 0) S.deformable[j] = 1;
            if (sheet)
                S.half_thickness[j] = std::max(S.half_thickness[j], 0.5 * F.properties[static_cast<size_t>(P.property)].thickness);
        }
    }
    for (const fe::SurfaceSegment& s : segs) {
        std::array<std::int32_t, 4> sl{-1, -1, -1, -1};
        double t = 0;
        for (int i = 0; i < 4; ++i)
            if (s.nodes[static_cast<size_t>(i)] >= 0) {
                sl[static_cast<size_t>(i)] = static_cast<std::int32_t>(slot(s.nodes[static_cast<size_t>(i)]));
            }
        const fe::ElementBlock& B = F.blocks[static_cast<size_t>(s.block)];
        if (B.formulation == fe::Formulation::Shell3 || B.formulation == fe::Formulation::Shell4 ||
            B.formulation == fe::Formulation::Membrane3 || B.formulation == fe::Formulation::Membrane4)
            t = 0.5 * F.properties[static_cast<size_t>(F.parts[static_cast<size_t>(B.part)].property)].thickness;
        S.segment_slots.push_back(sl);
        S.segment_block.push_back(s.block);
        S.segment_element.push_back(s.element);
        S.segment_half_thickness.push_back(t);
    }
    S.elem_first.assign(1, 0);
    for (auto& e : elems) {
        std::sort(e.begin(), e.end());
        e.erase(std::unique(e.begin(), e.end()), e.end());
        for (const auto& [b, el] : e) {
            S.elem_block.push_back(b);
            S.elem_index.push_back(el);
        }
        S.elem_first.push_back(static_cast<std::int32_t>(S.elem_block.size()));
    }
    // the edges of the solids' faces (edge-to-edge contact; a sheet's edges are left out) with
    // the two faces that share them, sorted by their nodes
    std::vector<std::array<std::int32_t, 3>> half;   // (a < b, segment)
    for (size_t s = 0; s < S.segments.size(); ++s) {
        if (S.segment_half_thickness[s] > 0) continue;
        const auto& seg = S.segments[s];
        const int k = seg[3] < 0 ? 3 : 4;
        for (int i = 0; i < k; ++i) {
            const std::int32_t a = seg[static_cast<size_t>(i)], b = seg[static_cast<size_t>((i + 1) % k)];
            half.push_back({std::min(a, b), std::max(a, b), static_cast<std::int32_t>(s)});
        }
    }
    std::sort(half.begin(), half.end());
    for (size_t i = 0; i < half.size();) {
        size_t j = i + 1;
        while (j < half.size() && half[j][0] == half[i][0] && half[j][1] == half[i][1]) ++j;
        if (j - i == 2) {   // a closed surface's edge; an open rim (one face) or a non-manifold edge has no wedge
            S.edges.push_back({half[i][0], half[i][1]});
            S.edge_segments.push_back({half[i][2], half[i + 1][2]});
        }
        i = j;
    }
    std::vector<std::pair<std::int32_t, std::int32_t>> at;   // (node, edge)
    for (size_t e = 0; e < S.edges.size(); ++e)
        for (const std::int32_t n : S.edges[e]) at.emplace_back(n, static_cast<std::int32_t>(e));
    std::sort(at.begin(), at.end());
    S.edge_first.assign(1, 0);
    for (size_t e = 0; e < S.edges.size(); ++e) {
        for (const std::int32_t n : S.edges[e])
            for (auto it = std::lower_bound(at.begin(), at.end(), std::make_pair(n, std::int32_t{-1})); it != at.end() && it->first == n; ++it)
                if (it->second != static_cast<std::int32_t>(e)) S.edge_neighbours.push_back(it->second);
        S.edge_first.push_back(static_cast<std::int32_t>(S.edge_neighbours.size()));
    }
    return S;
}

const std::vector<std::string>& compiled_fe_keywords() { return kFeKeywords; }

int orient_sheets(const DeckIndex& ix, const Model& m, const Record& g, FeSurface& S) {
    const size_t n = S.segments.size();
    // edge (a < b) -> the sheet segments using it, with +1 when they go a -> b
    std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::pair<size_t, int>>> edges;
    auto corners = [&](size_t s) { return S.segments[s][3] < 0 ? 3 : 4; };
    for (size_t s = 0; s < n; ++s) {
        if (!(S.segment_half_thickness[s] > 0)) continue;
        const int k = corners(s);
        for (int i = 0; i < k; ++i) {
            const std::int32_t a = S.segments[s][static_cast<size_t>(i)], b = S.segments[s][static_cast<size_t>((i + 1) % k)];
            edges[{std::min(a, b), std::max(a, b)}].emplace_back(s, a < b ? 1 : -1);
        }
    }
    std::vector<int> o(n, 0);   // +1 keep, -1 turn, 0 not reached
    int turned = 0;
    for (size_t start = 0; start < n; ++start) {
        if (o[start] != 0 || !(S.segment_half_thickness[start] > 0)) continue;
        o[start] = 1;
        std::vector<size_t> stack{start};
        while (!stack.empty()) {
            const size_t s = stack.back();
            stack.pop_back();
            const int k = corners(s);
            for (int i = 0; i < k; ++i) {
                const std::int32_t a = S.segments[s][static_cast<size_t>(i)], b = S.segments[s][static_cast<size_t>((i + 1) % k)];
                const auto& users = edges[{std::min(a, b), std::max(a, b)}];
                if (users.size() != 2) continue;   // a free edge, or a junction of three sheets: no constraint
                const int dir_s = a < b ? 1 : -1;
                for (const auto& [t, dir_t] : users) {
                    if (t == s) continue;
                    // agreeing neighbours go along their shared edge in opposite directions
                    const int want = -dir_s * o[s] * dir_t;
                    if (o[t] == 0) {
                        o[t] = want;
                        stack.push_back(t);
                    } else if (o[t] != want) {
                        const fe::ElementBlock& B = m.fe.blocks[static_cast<size_t>(S.segment_block[t])];
                        ix.fail(g, "", "its shells cannot be oriented: going round the sheet through element " +
                                           std::to_string(B.ids[static_cast<size_t>(S.segment_element[t])]) +
                                           " turns its normal over (a Moebius strip); a contact surface needs a front "
                                           "and a back");
                    }
                }
            }
        }
    }
    for (size_t s = 0; s < n; ++s) {
        if (o[s] != -1) continue;
        ++turned;
        auto& seg = S.segments[s];
        auto& sl = S.segment_slots[s];
        if (seg[3] < 0) {
            std::swap(seg[1], seg[2]);
            std::swap(sl[1], sl[2]);
        } else {
            std::swap(seg[1], seg[3]);
            std::swap(sl[1], sl[3]);
        }
    }
    return turned;
}

}  // namespace occ::solver
