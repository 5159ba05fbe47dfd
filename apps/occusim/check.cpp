#include <cstdio>
#include <iostream>

#include "apps/occusim/verbs.hpp"
#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "parser/reference_doc.hpp"
#include "solver/contact/contact.hpp"
#include "solver/coupling.hpp"
#include "solver/model/compile.hpp"
#include "solver/mass_properties.hpp"
#include "solver/model/summary.hpp"

namespace occ::app {

int check(const Options& opt) {
    parser::Deck deck = parser::read_deck(opt.deck);
    parser::DeckIndex index(deck);
    solver::Model model = solver::compile(index);
    std::cout << solver::model_summary(model) << solver::contact::contact_summary(model)
              << solver::coupling_summary(model) << solver::mass_properties_summary(model);
    for (const auto& w : model.warnings) std::cerr << "warning: " << w << "\n";
    return 0;
}

int reference() {
    std::cout << parser::deck_reference_markdown();
    return 0;
}

}  // namespace occ::app
