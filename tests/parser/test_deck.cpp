// Deck reading: includes, defines, references, lists, tables, DISABLE, round trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "parser/reference_doc.hpp"
#include "parser/writer.hpp"
#include "solver/model/compile.hpp"

namespace fs = std::filesystem;
using namespace occ::parser;

namespace {

std::string deck_text(const std::string& body) {
    return "<MADYMO RELEASE=\"R2021\">\n" + body + "\n</MADYMO>\n";
}

std::string error_of(const std::string& text) {
    try {
        Deck d = read_deck_text(text, "t.xml");
        DeckIndex ix(d);
        occ::solver::compile(ix);
    } catch (const occ::UserError& e) { return e.what(); }
    return "no error";
}

const char* kChain = R"(
  <CONTROL_ANALYSIS.TIME TIME_END="1" TIME_STEP="1e-3"/>
  <FUNCTION.XY NAME="g"><TABLE TYPE="XY_PAIR"><![CDATA[
    | XI YI |
      0  -9.81
      1  -9.81
  ]]></TABLE></FUNCTION.XY>
  <SYSTEM.MODEL ID="7" NAME="S">
    <BODY.RIGID ID="3" NAME="B1" MASS="1" INERTIA="1 1 1 0 0 0"/>
    <BODY.RIGID ID="4" NAME="B2" MASS="2" INERTIA="1 1 1 0 0 0"/>
    <JOINT.FREE NAME="J1"><CRDSYS_OBJECT_2.MB BODY="B1"/></JOINT.FREE>
    <JOINT.REVO NAME="J2"><CRDSYS_OBJECT_1.MB BODY="3"/><CRDSYS_OBJECT_2.MB BODY="/S/B2"/></JOINT.REVO>
  </SYSTEM.MODEL>
)";

}  // namespace

TEST(Deck, RecordsKeepFileAndLine) {
    Deck d = read_deck_text(deck_text(kChain), "t.xml");
    DeckIndex ix(d);
    const Record* sys = ix.children(d.root, "SYSTEM.MODEL").at(0);
    const Record* b2 = ix.children(*sys, "BODY.RIGID").at(1);
    EXPECT_EQ(d.where(*b2), "t.xml:11");
    EXPECT_EQ(ix.path_of(*b2), "/S/B2");
}

TEST(Deck, IncludesAreRelativeToTheIncludingFileAndDefinesAreGlobal) {
    std::string main = std::string(OCC_TEST_DATA) + "/decks/include/main.xml";
    Deck d = read_deck(main);
    ASSERT_EQ(d.files.size(), 4u);   // main, "common defs.xml" (a space in the name), bodies, joints
    EXPECT_EQ(fs::path(d.files[3].path).filename(), "joints.xml");
    EXPECT_EQ(d.files[3].included_from, 2);
    DeckIndex ix(d);
    auto model = occ::solver::compile(ix);
    ASSERT_EQ(model.bodies.size(), 2u);
    // The main deck's MASS_UPPER wins over the include's REDEFINE="IGNORE" default.
    EXPECT_DOUBLE_EQ(model.bodies[0].mass, 2.5);
    EXPECT_DOUBLE_EQ(model.bodies[1].mass, 5.0);
    // A record from an include reports the include's own file and line.
    const Record* sys = ix.children(d.root, "SYSTEM.MODEL").at(0);
    const Record* lower = ix.children(*sys, "BODY.RIGID").at(1);
    EXPECT_NE(d.where(*lower).find("parts/bodies.xml:4"), std::string::npos) << d.where(*lower);
}

TEST(Deck, ReferencesByNameIdPathAndEnclosingScope) {
    Deck d = read_deck_text(deck_text(std::string(kChain) + R"(
  <LOAD.SYSTEM_ACC AZ_FUNC="g" SYSTEM_LIST="7"/>
  <OUTPUT_JOINT_DOF NAME="a" JOINT="/S/J2"/>
  <OUTPUT_JOINT_DOF NAME="b" JOINT="/7/J1"/>
)"), "t.xml");
    DeckIndex ix(d);
    auto m = occ::solver::compile(ix);
    ASSERT_EQ(m.joints.size(), 2u);
    EXPECT_EQ(m.joints[1].parent, 0);   // BODY="3": by id
    EXPECT_EQ(m.joints[1].child, 1);    // BODY="/S/B2": absolute path
    ASSERT_EQ(m.accelerations.size(), 1u);
    EXPECT_EQ(m.accelerations[0].systems, std::vector<int>{0});   // SYSTEM_LIST="7": by id
    EXPECT_EQ(m.joint_outputs[0].joint, 1);
    EXPECT_EQ(m.joint_outputs[1].joint, 0);   // "/7/J1": a numeric id as a path segment
    EXPECT_DOUBLE_EQ(m.functions[0](0.5), -9.81);   // "g" found from inside the system via the enclosing scope
}

TEST(Deck, RelativeReferenceAndAllWithExclusion) {
    std::string body = R"(
  <CONTROL_ANALYSIS.TIME TIME_END="1" TIME_STEP="1e-3"/>
  <FUNCTION.XY NAME="g"><TABLE TYPE="XY_PAIR">| XI YI |
 0 1</TABLE></FUNCTION.XY>
  <SYSTEM.MODEL NAME="A">
    <BODY.RIGID NAME="B" MASS="1" INERTIA="1 1 1 0 0 0"/>
    <JOINT.FREE NAME="J"><CRDSYS_OBJECT_2.MB BODY="B"/></JOINT.FREE>
    <INITIAL.JOINT_POS JOINT="../A/J" D1="1"/>
  </SYSTEM.MODEL>
  <SYSTEM.MODEL NAME="C">
    <BODY.RIGID NAME="B" MASS="1" INERTIA="1 1 1 0 0 0"/>
    <JOINT.FREE NAME="J"><CRDSYS_OBJECT_2.MB BODY="B"/></JOINT.FREE>
  </SYSTEM.MODEL>
  <LOAD.SYSTEM_ACC AZ_FUNC="g" SYSTEM_LIST="ALL" SYSTEM_LIST_EXCL="C"/>
)";
    Deck d = read_deck_text(deck_text(body), "t.xml");
    DeckIndex ix(d);
    auto m = occ::solver::compile(ix);
    EXPECT_DOUBLE_EQ(m.joints[0].q0[0], 1.0);
    EXPECT_EQ(m.accelerations[0].systems, std::vector<int>{0});
}

TEST(Deck, UnknownReferenceSuggestsTheClosestNames) {
    std::string e = error_of(deck_text(R"(
  <CONTROL_ANALYSIS.TIME TIME_END="1" TIME_STEP="1e-3"/>
  <SYSTEM.MODEL NAME="DoTSID">
    <BODY.RIGID NAME="Tibia_L_bod" MASS="1" INERTIA="1 1 1 0 0 0"/>
    <JOINT.REVO NAME="Knee_L_jnt"><CRDSYS_OBJECT_2.MB BODY="Tibia_L_bd"/></JOINT.REVO>
  </SYSTEM.MODEL>)"));
    // The example of a good error the project was founded on, to the character.
    EXPECT_EQ(e, "t.xml:6: JOINT.REVO \"Knee_L_jnt\": CRDSYS_OBJECT_2.MB BODY=\"Tibia_L_bd\": no such body in system "
                 "\"DoTSID\" (did you mean \"Tibia_L_bod\"?)");
}

TEST(Deck, DisableSwitchesABlockOffButKeepsIt) {
    std::string body = std::string(kChain) + R"(<DISABLE><NOT_A_KEYWORD/><OUTPUT_JOINT_DOF NAME="x" JOINT="nope"/></DISABLE>)";
    Deck d = read_deck_text(deck_text(body), "t.xml");
    DeckIndex ix(d);
    auto m = occ::solver::compile(ix);
    EXPECT_TRUE(m.joint_outputs.empty());
    EXPECT_EQ(d.root.children.back().keyword, "DISABLE");   // still in the Deck, for the writer
}

TEST(Deck, TablesParseHeaderRowsAndExpressions) {
    Deck d = read_deck_text(deck_text(R"(
  <DEFINE VAR_NAME="K" VALUE="1000"/>
  <FUNCTION.XY NAME="f">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0     0
      0.01  #K*0.01
      0.02  (#K * 0.03)
    ]]></TABLE>
  </FUNCTION.XY>)"), "t.xml");
    DeckIndex ix(d);
    const Record* f = ix.children(d.root, "FUNCTION.XY").at(0);
    const Table& t = ix.table(*ix.child(*f, "TABLE"));
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(t.columns, (std::vector<std::string>{"XI", "YI"}));
    EXPECT_DOUBLE_EQ(t.rows[1][1], 10);
    EXPECT_DOUBLE_EQ(t.rows[2][1], 30);
    EXPECT_EQ(t.row_lines[2], 9);   // line 1 <MADYMO>, 2 blank, 3 DEFINE, 4 FUNCTION.XY, 5 TABLE, 6 header
}

TEST(Deck, TableErrorsNameTheRowLine) {
    std::string e = error_of(deck_text(R"(<FUNCTION.XY NAME="f">
<TABLE TYPE="XY_PAIR"><![CDATA[
| XI YI |
0 0
1 2 3
]]></TABLE></FUNCTION.XY>)"));
    EXPECT_EQ(e, "t.xml:6: TABLE TYPE=\"XY_PAIR\": row has 3 values; the header | XI YI | names 2");
}

TEST(Deck, EditAndWriteBack) {
    Deck d = read_deck_text(deck_text(kChain), "t.xml");
    Record& sys = d.root.children[2];
    ASSERT_EQ(sys.keyword, "SYSTEM.MODEL");
    sys.children[0].set("MASS", "1.5");
    Record out;
    out.keyword = "OUTPUT_JOINT_DOF";
    out.set("NAME", "J1_dof");
    out.set("JOINT", "/S/J1");
    d.root.children.push_back(out);
    Deck again = read_deck_text(write_deck_text(d), "w.xml");
    EXPECT_EQ(first_difference(d, again), "");
    auto m = occ::solver::compile(DeckIndex(again));
    EXPECT_DOUBLE_EQ(m.bodies[0].mass, 1.5);
    EXPECT_EQ(m.joint_outputs.size(), 1u);
}

// parse(write(parse(x))) == parse(x) for every readable deck the project ships or tests with.
TEST(Deck, RoundTripOfEveryDeck) {
    std::vector<fs::path> roots = {fs::path(OCC_SOURCE_DIR) / "decks", fs::path(OCC_TEST_DATA)};
    int checked = 0;
    fs::path tmp = fs::temp_directory_path() / ("occ_roundtrip_" + std::to_string(::getpid()));
    for (const auto& root : roots) {
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            if (entry.path().extension() != ".xml") continue;
            Deck d;
            try {
                d = read_deck(entry.path().string());
            } catch (const occ::UserError&) {
                continue;   // malformed decks (tests/malformed) and include fragments
            }
            SCOPED_TRACE(entry.path().string());
            // Inline: one file.
            Deck inl = read_deck_text(write_deck_text(d, IncludeMode::Inline), "inline.xml");
            EXPECT_EQ(first_difference(d, inl), "");
            // Keep: the include tree written beside the output, then read from disk again.
            fs::path out = tmp / std::to_string(checked) / "sub" / "deck.xml";
            write_deck(d, out.string(), IncludeMode::Keep);
            Deck kept = read_deck(out.string());
            EXPECT_EQ(first_difference(d, kept), "");
            EXPECT_EQ(kept.files.size(), d.files.size());
            ++checked;
        }
    }
    fs::remove_all(tmp);
    EXPECT_GE(checked, 2);
}

TEST(Schema, ImplementedKeywordsAreExactlyTheCompiledOnes) {
    const auto& compiled = occ::solver::compiled_keywords();
    for (const auto& k : Schema::builtin().keywords()) {
        bool c = std::find(compiled.begin(), compiled.end(), k.name) != compiled.end();
        EXPECT_EQ(k.implemented, c) << k.name << ": schema STATUS and solver/model/compile.cpp disagree";
    }
    for (const auto& name : compiled) EXPECT_NE(Schema::builtin().keyword(name), nullptr) << name;
}

TEST(Schema, CommittedDeckReferenceIsTheGeneratedOne) {
    std::ifstream in(fs::path(OCC_SOURCE_DIR) / "docs" / "deck-reference.md");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_TRUE(ss.str() == deck_reference_markdown())
        << "docs/deck-reference.md is out of date: regenerate it with `occusim reference > docs/deck-reference.md`";
}

TEST(Schema, NotImplementedKeywordIsRefusedWithItsLine) {
    // Every keyword of the built-in schema is implemented now, so the refusal is checked with the
    // built-in schema plus one keyword of its own marked planned: a deck that uses a planned
    // keyword is refused at its line, never run without it.
    std::ifstream in(fs::path(OCC_SOURCE_DIR) / "parser" / "keywords.schema");
    std::stringstream text;
    text << in.rdbuf() << R"(
KEYWORD TEST.PLANNED
  IN SYSTEM.MODEL
  NAMED
  STATUS planned testing
  DOC A keyword of this test only.
  ATTR NAME | name | required | - | Name.
)";
    const Schema schema = Schema::parse(text.str());
    std::string chain = kChain;
    chain.insert(chain.find("  </SYSTEM.MODEL>"), "    <TEST.PLANNED NAME=\"k\"/>\n");
    std::string e = "no error";
    try {
        Deck d = read_deck_text(deck_text(chain), "t.xml");
        DeckIndex ix(d, schema);
        occ::solver::compile(ix);
    } catch (const occ::UserError& err) { e = err.what(); }
    EXPECT_EQ(e, "t.xml:14: TEST.PLANNED \"k\": TEST.PLANNED is not implemented yet (it comes with testing); "
                 "remove it or wrap it in <DISABLE> to run the rest of the deck");
}
