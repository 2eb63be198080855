// The Stars tab: the session's favourites (starred candidates), each with its name to type,
// a button that goes back to its generation and picks it, and one that removes the star.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "app/actions.h"
#include "app/probe.h"

namespace neatfx::app {

struct FavouritesPanel {
    /// Names being typed, by (generation, slot); committed when the field is left or on Enter.
    std::map<std::pair<int, int>, std::string> drafts;
    void Draw(const iec::Session& session, Actions& act, Probe& probe);
};

}  // namespace neatfx::app
