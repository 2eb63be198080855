// The interactive-evolution session (iec/session.h).
#include "iec/session.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <utility>

#include "fx/effect.h"
#include "fx/layout.h"
#include "evo/genes.h"
#include "evo/reset.h"
#include "io/readable_text.h"
#include "evo/variation.h"
#include "fx/settings_schema.h"
#include "io/effect_file.h"
#include "neat/activation.h"

namespace neatfx::iec {

std::string clean_text(const std::string& in, size_t max_bytes) {
    std::string out;
    for (size_t i = 0; i < in.size();) {
        const auto c = static_cast<unsigned char>(in[i]);
        size_t n = io::utf8_sequence_length(in, i);
        const bool ok = n > 1 || (n == 1 && c >= 0x20 && c != 0x7F);
        if (!ok) n = 1;
        if (out.size() + n > max_bytes) break;
        if (ok) out.append(in, i, n);
        else out.push_back('?');
        i += n;
    }
    return out;
}

namespace {


std::string no_slot(int slot) { return "no candidate " + std::to_string(slot) + " (slots are 0..8)"; }

}  // namespace

std::string Session::caught(const std::function<void()>& step) {
    try {
        step();
        return "";
    } catch (const std::exception& e) {
        return std::string("could not make the candidates: ") + e.what();
    }
}

namespace {

}  // namespace

std::string_view origin_name(Origin o) {
    switch (o) {
        case Origin::Random: return "random";
        case Origin::Offspring: return "offspring";
        case Origin::Seed: return "seed";
        case Origin::Edit: return "edit";
        case Origin::Search: return "search";
    }
    return "random";
}

std::optional<Origin> origin_from_name(std::string_view name) {
    for (Origin o : {Origin::Random, Origin::Offspring, Origin::Seed, Origin::Edit, Origin::Search})
        if (origin_name(o) == name) return o;
    return std::nullopt;
}

std::string Caption::text() const { return activation + " | " + shape + " | " + inputs; }

// --- construction and breeding ---------------------------------------------------------------

Session::Session(uint64_t seed, fx::EffectClass cls, net::ThreadPool* pool) : pool_(pool) {
    state_.cls = static_cast<int>(cls) < fx::kEffectClassCount ? cls : fx::EffectClass::Generic;
    state_.settings = fx::default_settings(state_.cls);
    state_.rng.reseed(seed);
    Generation g;
    g.origin = Origin::Random;
    g.candidates = random_candidates();
    state_.generations.push_back(std::move(g));
    state_.current = 0;
}

std::array<evo::EffectAsset, kCandidates> Session::random_candidates(const evo::Pins& pins) {
    evo::BreedSettings b = state_.evolution;
    b.pins = pins;
    std::vector<evo::EffectAsset> fresh =
        evo::editor_reset(state_.cls, state_.settings, b, kCandidates, state_.rng.next(), pool_);
    std::array<evo::EffectAsset, kCandidates> out;
    std::move(fresh.begin(), fresh.end(), out.begin());
    return out;
}

std::array<evo::EffectAsset, kCandidates> Session::breed(std::span<const evo::EffectAsset> parents,
                                                         bool keep_first, Steer steer, const evo::Pins& pins,
                                                         const evo::Listening* listening) {
    // A candidate is a whole effect: offspring inherit their parents' settings (and mutate their
    // genes, the pinned ones held), and a kept parent is exactly the candidate that was picked.
    evo::BreedSettings b = state_.evolution;
    b.pins = pins;
    std::vector<evo::EffectAsset> nine =
        evo::editor_generation(parents, kCandidates, keep_first, b, steer, state_.rng.next(), pool_, listening);
    std::array<evo::EffectAsset, kCandidates> out;
    std::move(nine.begin(), nine.end(), out.begin());
    return out;
}

void Session::sync_fixed_settings() {
    // The class and designer-fixed settings of the generation on screen become those of the next
    // reset (an undo of a reset of another class also takes back the class).
    const fx::Effect& e = cur().candidates[0].effect.get();
    if (e.cls != state_.cls) {
        state_.cls = e.cls;
        state_.settings = e.settings;
        return;
    }
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (evo::is_gene(f)) continue;
        if (f.type == fx::FieldType::Text) state_.settings.*f.text = e.settings.*f.text;
        else fx::set_field_value(state_.settings, f, fx::field_value(e.settings, f));
    }
}

Generation Session::edit_node(const std::string& what) const {
    Generation g = cur();
    g.parent = state_.current;
    g.origin = Origin::Edit;
    g.bred_from.clear();
    g.source = clean_text(what, kMaxSourceBytes);
    return g;
}

std::string Session::edit(std::span<const int> slots, std::span<const fx::EffectSettings> values,
                          evo::SettingsPart part, const std::string& what,
                          std::span<const fx::SettingField* const> pin) {
    if (values.size() != 1 && values.size() != slots.size())
        return "one set of settings, or one per candidate (" + std::to_string(slots.size()) + ")";
    for (const fx::EffectSettings& v : values)
        if (std::string err = fx::validate_settings(v); !err.empty()) return "settings." + err;
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    Generation g = edit_node(what);
    bool changed_any = false;
    for (size_t k = 0; k < slots.size(); ++k) {
        const int slot = slots[k];
        if (slot < 0 || slot >= kCandidates) return no_slot(slot);
        evo::EffectAsset& c = g.candidates[static_cast<size_t>(slot)];
        std::string err;
        auto next = evo::with_settings(c.effect, values[values.size() == 1 ? 0 : k], part, state_.rng, &err);
        if (!next) return err;
        changed_any = changed_any || !(*next == c.effect);
        c.effect = std::move(*next);
    }
    if (!values.empty()) g.pins = evo::pin_fields(g.pins, pin, values[0], g.candidates[0].effect->cls);
    if (!changed_any && g.pins == cur().pins) return "";
    push_generation(std::move(g));
    return "";
}

std::string Session::edit_pins(evo::Pins pins, const std::string& what) {
    if (pins == cur().pins) return "";
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    Generation g = edit_node(what);
    g.pins = std::move(pins);
    push_generation(std::move(g));
    return "";
}

void Session::move_to(int index) {
    state_.undo.push_back(state_.current);
    if (state_.undo.size() > kMaxUndo) state_.undo.erase(state_.undo.begin());
    state_.redo.clear();
    state_.current = index;
    sync_fixed_settings();
    changed();
}

void Session::push_generation(Generation g) {
    state_.generations.push_back(std::move(g));
    move_to(static_cast<int>(state_.generations.size()) - 1);
}

// --- actions -------------------------------------------------------------------------------------

std::string Session::select(int slot, bool additive) {
    if (slot < 0 || slot >= kCandidates) return no_slot(slot);
    auto& sel = cur().selection;
    const std::vector<int> before = sel;
    if (!additive) sel.clear();
    if (std::find(sel.begin(), sel.end(), slot) == sel.end()) sel.push_back(slot);
    const bool unrejected = std::erase(cur().rejected, slot) > 0;  // picked: no longer rejected
    if (sel != before || unrejected) changed();
    return "";
}

std::string Session::toggle_select(int slot) {
    if (slot < 0 || slot >= kCandidates) return no_slot(slot);
    auto& sel = cur().selection;
    const auto it = std::find(sel.begin(), sel.end(), slot);
    if (it == sel.end()) sel.push_back(slot), std::erase(cur().rejected, slot);
    else sel.erase(it);
    changed();
    return "";
}

void Session::clear_selection() {
    if (cur().selection.empty()) return;
    cur().selection.clear();
    changed();
}

std::string Session::note_gallery_id(const std::string& lineage, const std::string& gallery_id) {
    if (lineage.empty() || !evo::valid_effect_id(lineage)) return "not an effect's lineage id: \"" + clean_text(lineage, 40) + "\"";
    if (gallery_id.empty() || !evo::valid_effect_id(gallery_id)) return "not a gallery id: \"" + clean_text(gallery_id, 40) + "\"";
    if (state_.gallery_ids.size() >= kMaxGalleryIds && !state_.gallery_ids.contains(lineage))
        return "this session remembers the most gallery links it can (" + std::to_string(kMaxGalleryIds) + ")";
    state_.gallery_ids[lineage] = gallery_id;
    changed();
    return "";
}

std::string Session::toggle_reject(int slot) {
    if (slot < 0 || slot >= kCandidates) return no_slot(slot);
    auto& rej = cur().rejected;
    if (std::erase(rej, slot) == 0) {
        rej.push_back(slot);
        std::erase(cur().selection, slot);  // rejected: never bred
    }
    changed();
    return "";
}

std::span<const int> Session::rejected() const { return cur().rejected; }

bool Session::is_rejected(int slot) const {
    return std::find(cur().rejected.begin(), cur().rejected.end(), slot) != cur().rejected.end();
}

std::string Session::new_generation(Steer steer) {
    if (cur().selection.empty()) return "select a candidate first";
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    std::vector<evo::EffectAsset> parents;
    for (const int s : cur().selection) parents.push_back(cur().candidates[static_cast<size_t>(s)]);
    Generation g;
    g.parent = state_.current;
    g.origin = Origin::Offspring;
    g.bred_from = cur().selection;
    g.pins = cur().pins;
    if (std::string err = caught([&] {
            const evo::Listening listening = evo::listen_to(galleries());
            g.candidates = breed(parents, state_.evolution.keep_parent, steer, g.pins, &listening);
        });
        !err.empty())
        return err;
    push_generation(std::move(g));
    return "";
}

std::string Session::reset() {
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; start a new session";
    Generation g;
    g.origin = Origin::Random;
    if (cur().candidates[0].effect->cls == state_.cls) g.pins = cur().pins;  // another class: none
    if (std::string err = caught([&] { g.candidates = random_candidates(g.pins); }); !err.empty()) return err;
    push_generation(std::move(g));
    return "";
}

std::string Session::reset_as(fx::EffectClass cls) {
    if (static_cast<int>(cls) >= fx::kEffectClassCount) return "unknown effect class";
    if (cls == state_.cls) return reset();
    const fx::EffectClass cls_before = state_.cls;
    const fx::EffectSettings settings_before = state_.settings;
    state_.cls = cls;
    state_.settings = fx::default_settings(cls);
    if (std::string err = reset(); !err.empty()) {
        state_.cls = cls_before;
        state_.settings = settings_before;
        return err;
    }
    return "";
}

std::string Session::go_to(int index) {
    if (index < 0 || index >= generation_count())
        return "no generation " + std::to_string(index) + " (the session has 0.." +
               std::to_string(generation_count() - 1) + ")";
    if (index != state_.current) move_to(index);
    return "";
}

std::string Session::undo() {
    if (state_.undo.empty()) return "nothing to undo";
    state_.redo.push_back(state_.current);
    state_.current = state_.undo.back();
    state_.undo.pop_back();
    sync_fixed_settings();
    changed();
    return "";
}

std::string Session::redo() {
    if (state_.redo.empty()) return "nothing to redo";
    state_.undo.push_back(state_.current);
    if (state_.undo.size() > kMaxUndo) state_.undo.erase(state_.undo.begin());
    state_.current = state_.redo.back();
    state_.redo.pop_back();
    sync_fixed_settings();
    changed();
    return "";
}

std::string Session::load_effect_as_seed(const evo::EffectAsset& file, const std::string& source) {
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; start a new session";
    if (!evo::valid_effect_id(file.lineage.id)) return "cannot open this effect: lineage.id: not a valid id";
    for (const auto& p : file.lineage.parents)
        if (!evo::valid_effect_id(p)) return "cannot open this effect: lineage.parents: not a valid id";
    if (file.lineage.parents.size() > evo::kMaxParents)
        return "cannot open this effect: lineage.parents: too many";
    evo::EffectAsset seed = file;
    for (std::string* text : {&seed.metadata.name, &seed.metadata.author, &seed.metadata.notes})
        *text = clean_text(*text, evo::kMaxMetadataBytes);  // what a session file can hold
    if (seed.lineage.id.empty()) seed.lineage.id = evo::new_effect_id(state_.rng);
    Generation g;
    g.origin = Origin::Seed;
    g.source = clean_text(source.empty() ? seed.metadata.name : source, kMaxSourceBytes);
    if (std::string err = caught([&] { g.candidates = breed(std::span<const evo::EffectAsset>(&seed, 1), true, Steer::AsSet, {}); });
        !err.empty())
        return err;
    state_.cls = seed.effect->cls;
    state_.settings = seed.effect->settings;
    push_generation(std::move(g));
    return "";
}

std::string Session::open_effect(const std::filesystem::path& path) {
    evo::EffectAsset f;
    try {
        f = io::load_effect(path);
    } catch (const io::EffectFileError& e) {
        return e.what();
    }
    return load_effect_as_seed(f, path.filename().string());
}

std::string Session::save_candidate(int slot, const std::filesystem::path& path,
                                    const std::string& name) const {
    if (slot < 0 || slot >= kCandidates) return no_slot(slot);
    evo::EffectAsset f = cur().candidates[static_cast<size_t>(slot)];
    if (!name.empty()) f.metadata.name = clean_text(name, evo::kMaxMetadataBytes);
    try {
        io::save_effect(path, f);
    } catch (const io::EffectFileError& e) {
        return e.what();
    }
    return "";
}

std::string Session::set_class(fx::EffectClass cls) {
    if (static_cast<int>(cls) >= fx::kEffectClassCount) return "unknown effect class";
    state_.cls = cls;
    changed();
    return "";
}

std::string Session::set_settings(const fx::EffectSettings& settings) {
    static constexpr int kAll[] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    const uint64_t before = revision_;
    if (std::string err = edit(kAll, std::span(&settings, 1), evo::SettingsPart::Fixed, "settings of all nine");
        !err.empty())
        return err;
    if (revision_ != before || cur().candidates[0].effect->cls == state_.cls) sync_fixed_settings();
    return "";
}

std::string Session::edit_candidates(std::span<const int> slots, const fx::EffectSettings& values,
                                     const std::string& what, std::span<const fx::SettingField* const> pin) {
    return edit(slots, std::span(&values, 1), evo::SettingsPart::Genes, what, pin);
}

std::string Session::edit_candidates(std::span<const int> slots, std::span<const fx::EffectSettings> values,
                                     const std::string& what, std::span<const fx::SettingField* const> pin) {
    if (values.size() != slots.size())
        return "one set of settings per candidate: " + std::to_string(values.size()) + " for " +
               std::to_string(slots.size());
    return edit(slots, values, evo::SettingsPart::Genes, what, pin);
}

std::string Session::unpin(std::string_view key) {
    const evo::Pin* p = evo::find_pin(cur().pins, key);
    if (p == nullptr) return "";
    return edit_pins(evo::unpin(cur().pins, key), "unpinned " + std::string(p->field->label));
}

std::string Session::clear_pins() { return edit_pins({}, "cleared the pins"); }

std::string Session::set_evolution(const EvolutionSettings& evolution) {
    if (std::string err = evo::validate_breed(evolution); !err.empty()) return err;
    state_.evolution = evolution;
    state_.evolution.pins.clear();  // the generation's (Generation::pins)
    changed();
    return "";
}

// --- favourites -----------------------------------------------------------------------------------

std::string Session::star(int generation, int slot, const std::string& name) {
    if (generation < 0 || generation >= generation_count()) return "no generation " + std::to_string(generation);
    if (slot < 0 || slot >= kCandidates) return no_slot(slot);
    if (favourite(generation, slot) != nullptr) return name.empty() ? "" : rename_favourite(generation, slot, name);
    if (state_.favourites.size() >= kMaxGenerations) return "this session holds the most favourites it can";
    state_.favourites.push_back({generation, slot, clean_text(name, evo::kMaxMetadataBytes)});
    changed();
    return "";
}

std::string Session::unstar(int generation, int slot) {
    auto& f = state_.favourites;
    const auto it = std::find_if(f.begin(), f.end(), [&](const Favourite& x) { return x.generation == generation && x.slot == slot; });
    if (it == f.end()) return "";
    f.erase(it);
    changed();
    return "";
}

std::string Session::rename_favourite(int generation, int slot, const std::string& name) {
    for (Favourite& x : state_.favourites) {
        if (x.generation != generation || x.slot != slot) continue;
        const std::string clean = clean_text(name, evo::kMaxMetadataBytes);
        if (clean != x.name) {
            x.name = clean;
            changed();
        }
        return "";
    }
    return "candidate " + std::to_string(slot + 1) + " of generation " + std::to_string(generation) + " is not starred";
}

const Favourite* Session::favourite(int generation, int slot) const {
    for (const Favourite& x : state_.favourites)
        if (x.generation == generation && x.slot == slot) return &x;
    return nullptr;
}

// --- accessors -----------------------------------------------------------------------------------

std::span<const evo::EffectAsset, kCandidates> Session::candidates() const {
    return std::span<const evo::EffectAsset, kCandidates>(cur().candidates);
}

const evo::EffectAsset& Session::candidate(int slot) const {
    return cur().candidates[static_cast<size_t>(std::clamp(slot, 0, kCandidates - 1))];
}

Caption Session::caption(int slot) const {
    const fx::Effect& e = candidate(slot).effect.get();
    Caption c;
    c.activation = std::string(neat::activation_name(e.genome.hidden_activation));
    if (e.genome.per_node_activation) c.activation += " (per node)";
    c.shape = std::string(fx::shape_name(e.settings.shape));
    for (const auto& name : fx::effect_layout(e).input_names()) c.inputs += (c.inputs.empty() ? "" : " ") + name;
    c.structure = std::to_string(e.genome.num_hidden()) + " hidden, " +
                  std::to_string(e.genome.num_enabled_connections()) + " connections";
    return c;
}

std::span<const int> Session::selection() const { return cur().selection; }

bool Session::is_selected(int slot) const {
    const auto& sel = cur().selection;
    return std::find(sel.begin(), sel.end(), slot) != sel.end();
}

const Generation& Session::generation(int index) const {
    return state_.generations[static_cast<size_t>(std::clamp(index, 0, generation_count() - 1))];
}

std::string Session::label(int index) const {
    return history_list()[static_cast<size_t>(std::clamp(index, 0, generation_count() - 1))].label;
}

std::vector<HistoryEntry> Session::history_list() const {
    std::vector<HistoryEntry> out;
    out.reserve(state_.generations.size());
    int bred = 0;
    for (size_t i = 0; i < state_.generations.size(); ++i) {
        const Generation& g = state_.generations[i];
        HistoryEntry h;
        h.index = static_cast<int>(i);
        h.parent = g.parent;  // always an earlier index: generations are only appended
        const HistoryEntry* up = h.parent < 0 ? nullptr : &out[static_cast<size_t>(h.parent)];
        h.depth = up == nullptr ? 0 : up->depth + 1;
        h.current = h.index == state_.current;
        const bool edit = g.origin == Origin::Edit && up != nullptr;
        h.number = edit ? up->number : bred++;
        h.node = edit ? up->node : h.index;
        h.edit = edit ? up->edit + 1 : 0;
        const std::string head = "Gen " + std::to_string(h.number);
        const std::string from = up == nullptr ? "" : std::to_string(up->number);
        switch (g.origin) {
            case Origin::Random: h.label = head + " (random)"; break;
            case Origin::Seed: h.label = head + " (opened " + (g.source.empty() ? "effect" : g.source) + ")"; break;
            case Origin::Edit:
                h.label = head + ", edit " + std::to_string(h.edit) + (g.source.empty() ? "" : ": " + g.source);
                break;
            case Origin::Search: h.label = head + " (from " + from + ", " + g.source + ")"; break;  // "toward fire"
            case Origin::Offspring:
                h.label = head + " (from " + from;
                if (g.bred_from.size() > 1) h.label += ", " + std::to_string(g.bred_from.size()) + " parents";
                if (!g.source.empty()) h.label += ", " + g.source;
                h.label += ")";
                break;
        }
        out.push_back(std::move(h));
    }
    return out;
}

std::vector<int> Session::children(int index) const {
    std::vector<int> out;
    for (size_t i = 0; i < state_.generations.size(); ++i)
        if (state_.generations[i].parent == index) out.push_back(static_cast<int>(i));
    return out;
}

}  // namespace neatfx::iec
