// The search's tuning options, shared by `neatfx evolve-to` and `neatfx bench evolve-to`
// (search/target_search.h, SearchOptions); validate_search checks them.
#pragma once

#include <CLI/CLI.hpp>

#include "search/target_search.h"

namespace neatfx::cli {

inline void add_search_tuning(CLI::App& cmd, search::SearchOptions& o) {
    cmd.add_option("--population", o.population, "NEAT's population")->capture_default_str()->group("Tuning");
    cmd.add_option("--strength-spread", o.strength_spread,
                   "NEAT's mutation strengths spread log-uniformly over this ratio (1: the designer's step)")
        ->capture_default_str()->group("Tuning");
    cmd.add_option("--refine-share", o.refine_share, "Share of the budget for the (1+lambda)-ES refinement")
        ->capture_default_str()->group("Tuning");
}

}  // namespace neatfx::cli
