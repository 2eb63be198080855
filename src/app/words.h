// The editor's words for designers: what a candidate's network sees (from the port table in
// fx/layout.cpp), a look word and a sentence for each activation function, shape names without
// underscores, and text cut to a width. Pure (no ImGui): tests read it directly.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>

#include "evo/descriptor.h"
#include "evo/step.h"
#include "fx/effect.h"
#include "fx/layout.h"
#include "neat/activation.h"

namespace neatfx::app {

/// "position, distance from centre, age": the layout's inputs in words (the three position
/// inputs together say "position"; the plane's two say "position X, position Z").
std::string inputs_phrase(const fx::NetworkLayout& layout);

/// A word for how the function makes effects look ("smooth", "wavy", "stepped", ...).
std::string_view activation_look(neat::Activation a);
/// One sentence for a tooltip: what the function does to an effect.
std::string_view activation_help(neat::Activation a);
/// "bipolar sigmoid": the file name with spaces.
std::string spaced(std::string_view name);

/// `text` cut so that width(result) <= max_width, ending in "..." when cut (whole UTF-8
/// characters only). `width` measures a string (ImGui::CalcTextSize in the editor).
std::string fit_text(const std::string& text, float max_width, const std::function<float(const std::string&)>& width);

/// The port table's row named `name` ("Dc", "Vx"), or nullptr ("bias", a hidden node).
const fx::PortInfo* port_by_name(std::string_view name);
/// "Distance from centre" for "Dc"; "bias" and unknown names as they are.
std::string port_words(std::string_view name);

/// The strength control's three steps and their words (evo/step.h).
using evo::change_words;
using evo::kLargeChange;
using evo::kMediumChange;
using evo::kSmallChange;

/// One line for a designer on what an effect class is ("Beam: a line of particles between two
/// points, like lightning or a laser").
std::string_view class_help(fx::EffectClass c);

/// A colour for a designer: "white", "grey", "red", "orange", "yellow", "green", "cyan", "blue",
/// "purple" or "pink", "dark ..." when dim; rgb 0..1.
std::string colour_word(const std::array<float, 3>& rgb);
/// An effect's look in a few words, from its behaviour: whether it rises or falls, its colour
/// (young to old when that changes a lot) and its motion (evo::classify): "rising orange swirl",
/// "blue burst", "yellow to red fountain"; beams, planes and trails name their class with the
/// motion as an adjective ("swirling green trail"). "dark" for an effect that hardly shows.
std::string look_words(const evo::Descriptor& d, fx::EffectClass cls);

/// A setting's label with its unit for a designer ("Lifetime (shortest)", "s" -> "... (s)").
std::string with_unit(std::string_view label, std::string_view unit);

}  // namespace neatfx::app
