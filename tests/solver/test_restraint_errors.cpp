// Bad restraint decks: every compile check of CHARACTERISTIC.LOAD, RESTRAINT.* and
// COMP_SIX_DOF stops with one message naming the deck line a person must edit, the keyword,
// the attribute and what is wrong (read_deck_text + DeckIndex + compile, as `occusim check`).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/model/compile.hpp"

namespace {

// A model with a REVO hinge, a TRAN rail and the functions the cases use; `extra` goes into
// the system, `root` at the root.
std::string deck(const std::string& extra, const std::string& root = "") {
    return R"(<MADYMO RELEASE="R2021">
  <CONTROL_ANALYSIS.TIME TIME_END="0.1" TIME_STEP="1e-4"/>
  <FUNCTION.XY NAME="lin"><TABLE TYPE="XY_PAIR">| XI YI |
    0 0
    1 1000</TABLE></FUNCTION.XY>
  <FUNCTION.XY NAME="bumpy"><TABLE TYPE="XY_PAIR">| XI YI |
    0   0
    0.1 100
    0.2 80
    0.3 150</TABLE></FUNCTION.XY>
  <FUNCTION.XY NAME="offset"><TABLE TYPE="XY_PAIR">| XI YI |
    0 10
    1 1000</TABLE></FUNCTION.XY>
  <FUNCTION.XY NAME="flat"><TABLE TYPE="XY_PAIR">| XI YI |
    0   0
    0.1 50
    0.2 50</TABLE></FUNCTION.XY>
  <CHARACTERISTIC.LOAD NAME="ok" LOAD_FUNC="lin"/>
  <CHARACTERISTIC.LOAD NAME="hys" LOAD_FUNC="lin" UNLOAD_FUNC="lin" HYS_MODEL="1"/>
)" + root + R"(
  <SYSTEM.MODEL NAME="S">
    <BODY.RIGID NAME="Arm" MASS="1" INERTIA="0.1 0.1 0.1 0 0 0"/>
    <BODY.RIGID NAME="Slider" MASS="1" INERTIA="0.1 0.1 0.1 0 0 0"/>
    <JOINT.REVO NAME="Hinge"><CRDSYS_OBJECT_2.MB BODY="Arm"/></JOINT.REVO>
    <JOINT.TRAN NAME="Rail"><CRDSYS_OBJECT_1.MB BODY="Arm"/><CRDSYS_OBJECT_2.MB BODY="Slider"/></JOINT.TRAN>
    <POINT_OBJECT.MB NAME="Tip" BODY="Arm" POS="0 0 0.3"/>
)" + extra + R"(
  </SYSTEM.MODEL>
</MADYMO>
)";
}

std::string error_of(const std::string& text) {
    try {
        occ::parser::Deck d = occ::parser::read_deck_text(text, "t.xml");
        occ::parser::DeckIndex ix(d);
        occ::solver::compile(ix);
    } catch (const occ::UserError& e) { return e.what(); }
    return "no error";
}

// Line (1-based) of the first occurrence of `marker` in text.
int line_of(const std::string& text, const std::string& marker) {
    const size_t p = text.find(marker);
    EXPECT_NE(p, std::string::npos) << marker;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
}

// The message starts with "t.xml:<line of marker>: " + head and contains every piece.
void expect_error(const std::string& text, const std::string& marker, const std::string& head,
                  std::initializer_list<std::string> pieces) {
    const std::string e = error_of(text);
    const std::string prefix = "t.xml:" + std::to_string(line_of(text, marker)) + ": " + head;
    EXPECT_EQ(e.substr(0, prefix.size()), prefix) << e;
    for (const auto& p : pieces) EXPECT_NE(e.find(p), std::string::npos) << "missing \"" << p << "\" in: " << e;
}

}  // namespace

TEST(RestraintErrors, ValidDeckCompiles) {
    const std::string t = deck(R"(
    <RESTRAINT.JOINT NAME="r" JOINT="Hinge" Q1_CHAR="hys"/>
    <RESTRAINT.KELVIN NAME="k" CHAR="ok"><POINT_OBJECT_1.MB POS="0 0 1"/><POINT_OBJECT_2.MB POINT="Tip"/></RESTRAINT.KELVIN>)");
    EXPECT_EQ(error_of(t), "no error");
}

TEST(RestraintErrors, LoadFunctionNotMonotoneWithHysteresis) {
    const std::string t = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="bumpy" UNLOAD_FUNC="lin" HYS_MODEL="1"/>)");
    const int row = line_of(t, "0.2 80");
    expect_error(t, "NAME=\"bad\"", "CHARACTERISTIC.LOAD \"bad\": LOAD_FUNC=\"bumpy\": ",
                 {"HYS_MODEL=\"1\" needs a non-decreasing loading function", "decreases from row 2 (t.xml:" +
                                                                                     std::to_string(row - 1) + ") XI=0.1 YI=100",
                  "to row 3 (t.xml:" + std::to_string(row) + ") XI=0.2 YI=80"});
    // The same curve is fine for an elastic characteristic (HYS_MODEL NONE): a softening spring.
    EXPECT_EQ(error_of(deck("", R"(  <CHARACTERISTIC.LOAD NAME="soft" LOAD_FUNC="bumpy"/>)")), "no error");
}

TEST(RestraintErrors, LoadFunctionNotThroughTheOriginWithHysteresis) {
    const std::string t = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="offset" HYS_MODEL="2" HYS_SLOPE="5000"/>)");
    expect_error(t, "NAME=\"bad\"", "CHARACTERISTIC.LOAD \"bad\": LOAD_FUNC=\"offset\": ",
                 {"through the origin", "gives 10 at 0"});
}

TEST(RestraintErrors, HysModel1WithoutUnloadFunction) {
    const std::string t = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="lin" HYS_MODEL="1"/>)");
    expect_error(t, "NAME=\"bad\"", "CHARACTERISTIC.LOAD \"bad\": HYS_MODEL=\"1\": ", {"give UNLOAD_FUNC"});
}

TEST(RestraintErrors, HysModel1UnloadFunctionNotStrictlyIncreasing) {
    const std::string t = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="lin" UNLOAD_FUNC="flat" HYS_MODEL="1"/>)");
    expect_error(t, "NAME=\"bad\"", "CHARACTERISTIC.LOAD \"bad\": UNLOAD_FUNC=\"flat\": ",
                 {"strictly increasing", "row 3"});
}

TEST(RestraintErrors, HysModel2WithoutHysSlope) {
    const std::string t = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="lin" HYS_MODEL="2"/>)");
    expect_error(t, "NAME=\"bad\"", "CHARACTERISTIC.LOAD \"bad\": HYS_MODEL=\"2\": ", {"give HYS_SLOPE"});
    const std::string z = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="lin" HYS_MODEL="2" HYS_SLOPE="0"/>)");
    expect_error(z, "NAME=\"bad\"", "CHARACTERISTIC.LOAD \"bad\": HYS_SLOPE=\"0\": ", {"must be positive"});
}

TEST(RestraintErrors, RestraintOnALockedJoint) {
    const std::string t = deck(R"(
    <INITIAL.JOINT_STATUS JOINT="Hinge" STATUS="LOCK"/>
    <RESTRAINT.JOINT NAME="r" JOINT="Hinge" Q1_CHAR="ok"/>)");
    expect_error(t, "NAME=\"r\"", "RESTRAINT.JOINT \"r\": JOINT=\"Hinge\": ",
                 {"locked by INITIAL.JOINT_STATUS", "(t.xml:" + std::to_string(line_of(t, "<INITIAL.JOINT_STATUS")) + ")"});
    // The lock may come after the restraint; SIX_DOF too.
    const std::string s = deck(R"(
    <RESTRAINT.SIX_DOF NAME="six" JOINT="Rail"><COMP_SIX_DOF DOF_TYPE="D1" CHAR="ok"/></RESTRAINT.SIX_DOF>
    <INITIAL.JOINT_STATUS JOINT="Rail"/>)");
    expect_error(s, "NAME=\"six\"", "RESTRAINT.SIX_DOF \"six\": JOINT=\"Rail\": ", {"locked"});
}

// A load case that holds an included system's joint from the root (a component test's fixture,
// decks/components/thorax_component.xml) keeps the system's restraint on it, inert, with a
// warning naming both lines: the load case does not have to edit the dummy's file.
TEST(RestraintErrors, RestraintOnAJointTheLoadCaseLocks) {
    const std::string t = deck(R"(
    <RESTRAINT.JOINT NAME="r" JOINT="Hinge" Q1_CHAR="ok"/>)",
                               R"(  <INITIAL.JOINT_STATUS JOINT="/S/Hinge" STATUS="LOCK"/>)");
    occ::parser::Deck d = occ::parser::read_deck_text(t, "t.xml");
    occ::parser::DeckIndex ix(d);
    const occ::solver::Model m = occ::solver::compile(ix);
    const std::string where = "(t.xml:" + std::to_string(line_of(t, "<INITIAL.JOINT_STATUS")) + ")";
    bool warned = false;
    for (const auto& w : m.warnings)
        warned = warned || (w.rfind("t.xml:" + std::to_string(line_of(t, "NAME=\"r\"")) + ": RESTRAINT.JOINT \"r\"", 0) == 0 &&
                            w.find(where) != std::string::npos && w.find("does nothing") != std::string::npos);
    EXPECT_TRUE(warned);
    ASSERT_EQ(m.restraints.size(), 1u);
    EXPECT_TRUE(m.joints[static_cast<size_t>(m.restraints[0].joint)].locked);
}

// The fixture's exception is only that: a system that locks its own restrained joint is still
// wrong when the root locks it too (before, the root's lock turned the system's error into the
// warning).
TEST(RestraintErrors, ASystemLockingItsOwnRestrainedJointIsAnErrorWhateverTheRootDoes) {
    const std::string twice = deck(R"(
    <INITIAL.JOINT_STATUS JOINT="Hinge" STATUS="LOCK"/>
    <RESTRAINT.JOINT NAME="r" JOINT="Hinge" Q1_CHAR="ok"/>)",
                                   R"(  <INITIAL.JOINT_STATUS JOINT="/S/Hinge" STATUS="LOCK"/>)");
    expect_error(twice, "NAME=\"r\"", "RESTRAINT.JOINT \"r\": JOINT=\"Hinge\": ", {"locked by INITIAL.JOINT_STATUS", "remove the restraint or the lock"});
}

TEST(RestraintErrors, CharacteristicForACoordinateTheJointDoesNotHave) {
    const std::string t = deck(R"(
    <RESTRAINT.JOINT NAME="r" JOINT="Hinge" Q1_CHAR="ok" Q2_CHAR="ok"/>)");
    expect_error(t, "NAME=\"r\"", "RESTRAINT.JOINT \"r\": Q2_CHAR=\"ok\": ",
                 {"JOINT.REVO \"Hinge\" has 1 coordinate (R1)", "which it does not have"});
    const std::string none = deck(R"(
    <RESTRAINT.JOINT NAME="r" JOINT="Hinge"/>)");
    expect_error(none, "NAME=\"r\"", "RESTRAINT.JOINT \"r\": ", {"needs at least one Qn_CHAR"});
}

TEST(RestraintErrors, KelvinWithBothEndsOnTheSameBodyPoint) {
    const std::string t = deck(R"(
    <RESTRAINT.KELVIN NAME="k" STIFFNESS="100">
      <POINT_OBJECT_1.MB BODY="Arm" POS="0 0 0.3"/>
      <POINT_OBJECT_2.MB BODY="Arm" POS="0 0 0.3"/>
    </RESTRAINT.KELVIN>)");
    expect_error(t, "<POINT_OBJECT_2.MB", "RESTRAINT.KELVIN \"k\": POINT_OBJECT_2.MB: ",
                 {"both ends are the same point", "of body \"/S/Arm\"", "POS 0 0 0.3",
                  "POINT_OBJECT_1.MB at t.xml:" + std::to_string(line_of(t, "<POINT_OBJECT_1.MB"))});
    // The same through a named point on one end.
    const std::string p = deck(R"(
    <RESTRAINT.KELVIN NAME="k" STIFFNESS="100">
      <POINT_OBJECT_1.MB POINT="Tip"/>
      <POINT_OBJECT_2.MB BODY="Arm" POS="0 0 0.3"/>
    </RESTRAINT.KELVIN>)");
    expect_error(p, "<POINT_OBJECT_2.MB", "RESTRAINT.KELVIN \"k\": POINT_OBJECT_2.MB: ", {"both ends are the same point"});
    // Two points of the reference space at the same place too.
    const std::string r = deck(R"(
    <RESTRAINT.KELVIN NAME="k" STIFFNESS="100">
      <POINT_OBJECT_1.MB POS="1 2 3"/>
      <POINT_OBJECT_2.MB POS="1 2 3"/>
    </RESTRAINT.KELVIN>)");
    expect_error(r, "<POINT_OBJECT_2.MB", "RESTRAINT.KELVIN \"k\": POINT_OBJECT_2.MB: ", {"of the reference space"});
}

TEST(RestraintErrors, KelvinStiffnessAndCharBothOrNeither) {
    const std::string both = deck(R"(
    <RESTRAINT.KELVIN NAME="k" STIFFNESS="100" CHAR="ok">
      <POINT_OBJECT_1.MB POS="0 0 1"/><POINT_OBJECT_2.MB BODY="Arm"/>
    </RESTRAINT.KELVIN>)");
    expect_error(both, "NAME=\"k\"", "RESTRAINT.KELVIN \"k\": STIFFNESS=\"100\": ", {"not both"});
    const std::string neither = deck(R"(
    <RESTRAINT.KELVIN NAME="k" DAMP_COEF="3">
      <POINT_OBJECT_1.MB POS="0 0 1"/><POINT_OBJECT_2.MB BODY="Arm"/>
    </RESTRAINT.KELVIN>)");
    expect_error(neither, "NAME=\"k\"", "RESTRAINT.KELVIN \"k\": ", {"needs CHAR", "or STIFFNESS"});
}

TEST(RestraintErrors, KelvinEnds) {
    const std::string missing = deck(R"(
    <RESTRAINT.KELVIN NAME="k" STIFFNESS="100"><POINT_OBJECT_1.MB POS="0 0 1"/></RESTRAINT.KELVIN>)");
    expect_error(missing, "NAME=\"k\"", "RESTRAINT.KELVIN \"k\": ", {"needs a POINT_OBJECT_2.MB"});
    const std::string twice = deck(R"(
    <RESTRAINT.KELVIN NAME="k" STIFFNESS="100">
      <POINT_OBJECT_1.MB POS="0 0 1"/><POINT_OBJECT_2.MB POINT="Tip" BODY="Arm"/>
    </RESTRAINT.KELVIN>)");
    expect_error(twice, "<POINT_OBJECT_2.MB", "RESTRAINT.KELVIN \"k\": POINT_OBJECT_2.MB POINT=\"Tip\": ", {"either POINT", "not both"});
}

TEST(RestraintErrors, SixDofComponents) {
    const std::string mixed = deck(R"(
    <RESTRAINT.SIX_DOF NAME="six" JOINT="Rail">
      <COMP_SIX_DOF DOF_TYPE="D1" COUPLING_DOF="R2" CHAR="ok"/>
    </RESTRAINT.SIX_DOF>)");
    expect_error(mixed, "<COMP_SIX_DOF", "RESTRAINT.SIX_DOF \"six\": COMP_SIX_DOF COUPLING_DOF=\"R2\": ", {"couples a translation with a rotation"});
    const std::string self = deck(R"(
    <RESTRAINT.SIX_DOF NAME="six" JOINT="Rail">
      <COMP_SIX_DOF DOF_TYPE="R1" COUPLING_DOF="R1" CHAR="ok"/>
    </RESTRAINT.SIX_DOF>)");
    expect_error(self, "<COMP_SIX_DOF", "RESTRAINT.SIX_DOF \"six\": COMP_SIX_DOF COUPLING_DOF=\"R1\": ", {"another coordinate"});
    const std::string twice = deck(R"(
    <RESTRAINT.SIX_DOF NAME="six" JOINT="Rail">
      <COMP_SIX_DOF DOF_TYPE="R1" COUPLING_DOF="R2" CHAR="ok"/>
      <COMP_SIX_DOF DOF_TYPE="R2" CHAR="ok"/>
    </RESTRAINT.SIX_DOF>)");
    expect_error(twice, "<COMP_SIX_DOF DOF_TYPE=\"R2\"", "RESTRAINT.SIX_DOF \"six\": COMP_SIX_DOF DOF_TYPE=\"R2\": ",
                 {"R2 already has a LOAD_TYPE=\"ELASTIC\" component (t.xml:" + std::to_string(line_of(twice, "<COMP_SIX_DOF")) + ")"});
    const std::string hys_damping = deck(R"(
    <RESTRAINT.SIX_DOF NAME="six" JOINT="Rail">
      <COMP_SIX_DOF DOF_TYPE="D1" LOAD_TYPE="DAMPING" CHAR="hys"/>
    </RESTRAINT.SIX_DOF>)");
    expect_error(hys_damping, "<COMP_SIX_DOF", "RESTRAINT.SIX_DOF \"six\": COMP_SIX_DOF CHAR=\"hys\": ", {"function of the rate", "HYS_MODEL"});
    const std::string empty = deck(R"(
    <RESTRAINT.SIX_DOF NAME="six" JOINT="Rail"/>)");
    expect_error(empty, "NAME=\"six\"", "RESTRAINT.SIX_DOF \"six\": ", {"needs COMP_SIX_DOF children"});
}

// `occusim check` turns a bad restraint into exit code 2 and the one-line message.
TEST(RestraintErrors, CheckExitsWithTwo) {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() / ("occ_restraint_bad_" + std::to_string(::getpid()) + ".xml");
    const std::string t = deck("", R"(  <CHARACTERISTIC.LOAD NAME="bad" LOAD_FUNC="lin" HYS_MODEL="1"/>)");
    std::ofstream(p) << t;
    const std::filesystem::path err = p.string() + ".err";
    const std::string cmd = std::string(OCC_BINARY) + " check " + p.string() + " > /dev/null 2> " + err.string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::ifstream in(err);
    std::string line;
    std::getline(in, line);
    EXPECT_NE(line.find(":" + std::to_string(line_of(t, "NAME=\"bad\"")) + ": CHARACTERISTIC.LOAD \"bad\": HYS_MODEL=\"1\""),
              std::string::npos)
        << line;
    std::filesystem::remove(p);
    std::filesystem::remove(err);
}
