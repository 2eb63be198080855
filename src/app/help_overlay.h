// The key and mouse help (F1 or ?): every shortcut in words, over the editor.
#pragma once

#include "app/actions.h"
#include "app/probe.h"

namespace neatfx::app {

struct HelpOverlay {
    void Draw(const View& view, Actions& act, Probe& probe);
};

}  // namespace neatfx::app
