// The main screen (paper Fig. 4a): the nine candidates in a 3x3 grid, each live in its own
// texture with its caption underneath in words (its look: "rising orange swirl"; then the
// function and spawn shape; what the network sees on hover). Click selects, ctrl/shift-click adds to or removes from the
// selection, double-click zooms, the star in a cell's corner marks a favourite, its Not this
// button rejects it (drawn dimmed and crossed). Until the designer's first new generation a hint
// over the grid says what to do.
#pragma once

#include "app/actions.h"
#include "app/candidates.h"
#include "app/probe.h"

namespace neatfx::app {

struct MainScreen {
    void Draw(const iec::Session& session, const View& view, Stage& stage, Actions& act, Probe& probe);
    int hovered = -1;  ///< the cell under the mouse when the grid was last drawn, or -1 (X rejects it)
};

}  // namespace neatfx::app
