// Session::restore's checks of a whole session state (iec/session.h), apart from the actions.
#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fx/effect.h"
#include "evo/pins.h"
#include "fx/layout.h"
#include "iec/session.h"

namespace neatfx::iec {

namespace {

std::string at(const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

std::string check_slots(const std::vector<int>& slots, const std::string& where) {
    std::array<bool, kCandidates> seen{};
    for (size_t k = 0; k < slots.size(); ++k) {
        const int s = slots[k];
        if (s < 0 || s >= kCandidates) return at(where.c_str(), k) + ": slot " + std::to_string(s) + " is not 0..8";
        if (seen[static_cast<size_t>(s)]) return at(where.c_str(), k) + ": slot " + std::to_string(s) + " twice";
        seen[static_cast<size_t>(s)] = true;
    }
    return "";
}

}  // namespace

// --- restore -------------------------------------------------------------------------------------

std::optional<Session> Session::restored(SessionState state, std::string* error) {
    Session s{Unset{}};
    std::string err = s.restore(std::move(state));
    if (error) *error = err;
    if (!err.empty()) return std::nullopt;
    return s;
}

std::string Session::restore(SessionState st) {
    if (static_cast<int>(st.cls) >= fx::kEffectClassCount) return "class: unknown class";
    if (std::string err = fx::validate_settings(st.settings); !err.empty()) return "settings." + err;
    if (std::string err = evo::validate_breed(st.evolution); !err.empty()) return err;
    if (!st.evolution.pins.empty()) return "evolution.pins: the pins are the generations' (Generation::pins)";
    const size_t n = st.generations.size();
    if (n == 0) return "generations: a session holds at least one generation";
    if (n > kMaxGenerations) return "generations: more than " + std::to_string(kMaxGenerations);
    for (size_t i = 0; i < n; ++i) {
        const Generation& g = st.generations[i];
        const std::string w = at("generations", i);
        if (g.parent < -1 || g.parent >= static_cast<int>(i))
            return w + ".parent: " + std::to_string(g.parent) + " is not -1 or an earlier generation";
        const bool has_parent = g.origin == Origin::Offspring || g.origin == Origin::Edit || g.origin == Origin::Search;
        if (has_parent != (g.parent >= 0))
            return w + ".parent: offspring and edits have a parent generation, as do searches; random and seed roots do not";
        if (g.origin == Origin::Offspring && g.bred_from.empty()) return w + ".bred_from: empty";
        if (g.origin != Origin::Offspring && !g.bred_from.empty()) return w + ".bred_from: only offspring have one";
        if (std::string err = check_slots(g.bred_from, w + ".bred_from"); !err.empty()) return err;
        if (std::string err = check_slots(g.selection, w + ".selection"); !err.empty()) return err;
        if (std::string err = check_slots(g.rejected, w + ".rejected"); !err.empty()) return err;
        for (size_t k = 0; k < g.rejected.size(); ++k)
            if (std::find(g.selection.begin(), g.selection.end(), g.rejected[k]) != g.selection.end())
                return w + "." + at("rejected", k) + ": slot " + std::to_string(g.rejected[k]) + " is also selected";
        if (g.source.size() > kMaxSourceBytes) return w + ".source: longer than " + std::to_string(kMaxSourceBytes) + " bytes";
        for (size_t k = 0; k < g.candidates.size(); ++k) {  // each a CheckedEffect already
            if (g.candidates[k].effect->cls != g.candidates[0].effect->cls)
                return w + "." + at("candidates", k) + ": class differs from candidates[0]";
        }
        if (std::string err = evo::check_pins(g.pins, g.candidates[0].effect->cls); !err.empty()) return w + "." + err;
    }
    if (st.current < 0 || static_cast<size_t>(st.current) >= n)
        return "current: " + std::to_string(st.current) + " is not a generation index";
    for (const auto* stack : {&st.undo, &st.redo}) {
        const char* name = stack == &st.undo ? "undo" : "redo";
        if (stack->size() > kMaxUndo) return std::string(name) + ": more than " + std::to_string(kMaxUndo) + " entries";
        for (size_t k = 0; k < stack->size(); ++k)
            if ((*stack)[k] < 0 || static_cast<size_t>((*stack)[k]) >= n)
                return at(name, k) + ": " + std::to_string((*stack)[k]) + " is not a generation index";
    }
    if ((st.rng.s[0] | st.rng.s[1] | st.rng.s[2] | st.rng.s[3]) == 0) return "rng: the all-zero state is not allowed";
    if (st.favourites.size() > kMaxGenerations) return "favourites: more than " + std::to_string(kMaxGenerations);
    for (size_t k = 0; k < st.favourites.size(); ++k) {
        const Favourite& f = st.favourites[k];
        const std::string w = at("favourites", k);
        if (f.generation < 0 || static_cast<size_t>(f.generation) >= n)
            return w + ".generation: " + std::to_string(f.generation) + " is not a generation index";
        if (f.slot < 0 || f.slot >= kCandidates) return w + ".slot: " + std::to_string(f.slot) + " is not 0..8";
        if (f.name.size() > evo::kMaxMetadataBytes)
            return w + ".name: longer than " + std::to_string(evo::kMaxMetadataBytes) + " bytes";
        for (size_t e = 0; e < k; ++e)
            if (st.favourites[e].generation == f.generation && st.favourites[e].slot == f.slot)
                return w + ": the same candidate as " + at("favourites", e);
    }
    state_ = std::move(st);
    described_.clear();
    // The next reset's designer-fixed settings are those of the generation on screen, as after
    // every move; a session from before a setting existed (the time mode of format-2 effects)
    // gets the value its candidates migrated to.
    sync_fixed_settings();
    changed();
    mark_saved();
    return "";
}

}  // namespace neatfx::iec
