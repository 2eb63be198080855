// The main screen (paper Fig. 4a): the nine candidates in a 3x3 grid, each live in its own
// texture with its caption underneath (activation, generation shape, inputs, network size).
// Click selects (highlighted), ctrl/shift-click adds to or removes from the selection,
// double-click zooms.
#pragma once

namespace neatfx::app {

class App;

struct MainScreen {
    void Draw(App& app);
};

}  // namespace neatfx::app
