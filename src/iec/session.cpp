// The interactive-evolution session (iec/session.h).
#include "iec/session.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fx/effect.h"
#include "fx/layout.h"
#include "neat/activation.h"
#include "neat/crossover.h"

namespace neatfx::iec {

namespace {

/// The session settings with the layout options (extra inputs/outputs) of `own`.
fx::EffectSettings for_candidate(const fx::EffectSettings& session, const fx::EffectSettings& own) {
    fx::EffectSettings s = session;
    s.input_age = own.input_age;
    s.input_random = own.input_random;
    s.input_time = own.input_time;
    s.output_size = own.output_size;
    s.output_alpha = own.output_alpha;
    return s;
}

uint64_t next_generation_number(uint64_t g) { return g == UINT64_MAX ? g : g + 1; }

/// Well-formed UTF-8 (RFC 3629) without control characters, at most `max_bytes`: other bytes
/// become '?', and a cut never splits a character. Keeps labels safe to write as JSON.
std::string clean_text(const std::string& in, size_t max_bytes) {
    std::string out;
    const auto byte = [&](size_t i) { return i < in.size() ? static_cast<unsigned char>(in[i]) : 0u; };
    for (size_t i = 0; i < in.size();) {
        const unsigned c = byte(i);
        size_t n = 0;
        unsigned lo = 0x80, hi = 0xBF;  // range of the first continuation byte
        if (c >= 0x20 && c < 0x7F) n = 1;
        else if (c >= 0xC2 && c <= 0xDF) n = 2;
        else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        bool ok = n > 0;
        for (size_t k = 1; ok && k < n; ++k) {
            const unsigned b = byte(i + k);
            ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
        }
        if (!ok) n = 1;
        if (out.size() + (ok ? n : 1) > max_bytes) break;
        if (ok) out.append(in, i, n);
        else out.push_back('?');
        i += n;
    }
    return out;
}

std::string no_slot(int slot) { return "no candidate " + std::to_string(slot) + " (slots are 0..8)"; }

}  // namespace

neat::MutationSettings default_iec_mutation() {
    neat::MutationSettings m;
    m.add_node_prob = 0.1;
    m.add_connection_prob = 0.15;
    m.activation_change_prob = 0.05;
    return m;
}

std::string_view origin_name(Origin o) {
    switch (o) {
        case Origin::Random: return "random";
        case Origin::Offspring: return "offspring";
        case Origin::Seed: return "seed";
    }
    return "random";
}

std::optional<Origin> origin_from_name(std::string_view name) {
    for (Origin o : {Origin::Random, Origin::Offspring, Origin::Seed})
        if (origin_name(o) == name) return o;
    return std::nullopt;
}

std::string Caption::text() const { return activation + " | " + shape + " | " + inputs; }

// --- construction and breeding ---------------------------------------------------------------

Session::Session(uint64_t seed, fx::EffectClass cls) {
    state_.cls = static_cast<int>(cls) < fx::kEffectClassCount ? cls : fx::EffectClass::Generic;
    state_.settings = fx::default_settings(state_.cls);
    state_.rng.reseed(seed);
    fx::Effect probe;
    probe.cls = state_.cls;
    probe.settings = state_.settings;
    state_.history = neat::InnovationHistory::for_layout(fx::effect_layout(probe).minimal());
    Generation g;
    g.origin = Origin::Random;
    g.candidates = random_candidates();
    state_.generations.push_back(std::move(g));
    state_.current = 0;
}

std::array<io::EffectFile, kCandidates> Session::random_candidates() {
    const auto& allowed = state_.evolution.mutation.allowed_activations;
    const std::span<const neat::Activation> acts =
        allowed.empty() ? std::span<const neat::Activation>(neat::kPaperActivations) : allowed;
    std::array<io::EffectFile, kCandidates> out;
    for (auto& f : out) {
        f.effect.cls = state_.cls;
        f.effect.settings = state_.settings;
        const neat::Activation act = acts[state_.rng.below(acts.size())];
        f.effect.genome = neat::minimal_genome(fx::effect_layout(f.effect).minimal(), act,
                                               neat::Activation::Identity,
                                               fx::kRandomEffectWeightRange, state_.rng);
        f.lineage.id = io::new_effect_id(state_.rng);
        state_.history.reserve_above(f.effect.genome);  // a class switch changes the layout
    }
    return out;
}

neat::MutationSettings Session::effective_mutation() const {
    const EvolutionSettings& e = state_.evolution;
    neat::MutationSettings m = e.mutation;
    m.feed_forward = true;
    const double s = e.strength;
    if (e.refine) {
        m.weight_mutate_prob = 1.0;
        m.weight_perturb_prob = 1.0;
        m.weight_perturb_power = e.refine_power * s;
        m.add_connection_prob = m.add_node_prob = m.toggle_enable_prob = 0.0;
        m.activation_change_prob = m.node_activation_prob = 0.0;
        return m;
    }
    for (double* p : {&m.weight_mutate_prob, &m.add_connection_prob, &m.add_node_prob,
                      &m.toggle_enable_prob, &m.activation_change_prob, &m.node_activation_prob})
        *p = std::min(1.0, *p * s);
    m.weight_perturb_power *= s;
    return m;
}

void Session::mutate_offspring(neat::Genome& genome) {
    if (state_.evolution.strength <= 0.0) return;  // strength 0: clones
    const neat::MutationSettings m = effective_mutation();
    if (state_.evolution.refine) {
        neat::mutate_weights(genome, m, state_.rng);
        return;
    }
    const uint64_t before = neat::genome_hash(genome);
    neat::mutate(genome, m, state_.history, state_.rng);
    // mutate() leaves about one offspring in five untouched; nine slots are too few to waste.
    if (neat::genome_hash(genome) == before) neat::mutate_weights(genome, m, state_.rng);
}

std::array<io::EffectFile, kCandidates> Session::breed(std::span<const io::EffectFile> parents,
                                                       bool keep_first) {
    state_.history.new_generation();  // one generation: identical mutations share markings
    std::array<io::EffectFile, kCandidates> out;
    size_t slot = 0;
    if (keep_first) {
        out[0] = parents[0];
        out[0].effect.settings = for_candidate(state_.settings, parents[0].effect.settings);
        slot = 1;
    }
    neat::CrossoverSettings cs;
    cs.feed_forward = true;
    for (; slot < out.size(); ++slot) {
        const io::EffectFile* a = &parents[0];
        const io::EffectFile* b = nullptr;
        if (parents.size() > 1) {
            const uint64_t ia = state_.rng.below(parents.size());
            uint64_t ib = state_.rng.below(parents.size() - 1);
            if (ib >= ia) ++ib;
            a = &parents[ia];
            b = &parents[ib];
        }
        io::EffectFile child = *a;
        if (b) child.effect.genome = neat::crossover(a->effect.genome, 0.0, b->effect.genome, 0.0, cs, state_.rng);
        mutate_offspring(child.effect.genome);
        child.effect.settings = for_candidate(state_.settings, a->effect.settings);
        child.lineage.parents = {a->lineage.id};
        uint64_t g = a->lineage.generation;
        if (b) {
            child.lineage.parents.push_back(b->lineage.id);
            g = std::max(g, b->lineage.generation);
        }
        child.lineage.generation = next_generation_number(g);
        child.lineage.id = io::new_effect_id(state_.rng);
        out[slot] = std::move(child);
    }
    return out;
}

void Session::move_to(int index) {
    state_.undo.push_back(state_.current);
    if (state_.undo.size() > kMaxUndo) state_.undo.erase(state_.undo.begin());
    state_.redo.clear();
    state_.current = index;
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
    if (sel != before) changed();
    return "";
}

std::string Session::toggle_select(int slot) {
    if (slot < 0 || slot >= kCandidates) return no_slot(slot);
    auto& sel = cur().selection;
    const auto it = std::find(sel.begin(), sel.end(), slot);
    if (it == sel.end()) sel.push_back(slot);
    else sel.erase(it);
    changed();
    return "";
}

void Session::clear_selection() {
    if (cur().selection.empty()) return;
    cur().selection.clear();
    changed();
}

std::string Session::new_generation() {
    if (cur().selection.empty()) return "select a candidate first";
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; open the effect in a new session";
    std::vector<io::EffectFile> parents;
    for (const int s : cur().selection) parents.push_back(cur().candidates[static_cast<size_t>(s)]);
    Generation g;
    g.parent = state_.current;
    g.origin = Origin::Offspring;
    g.bred_from = cur().selection;
    g.candidates = breed(parents, state_.evolution.keep_parent);
    push_generation(std::move(g));
    return "";
}

std::string Session::reset() {
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; start a new session";
    Generation g;
    g.origin = Origin::Random;
    g.candidates = random_candidates();
    push_generation(std::move(g));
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
    changed();
    return "";
}

std::string Session::redo() {
    if (state_.redo.empty()) return "nothing to redo";
    state_.undo.push_back(state_.current);
    if (state_.undo.size() > kMaxUndo) state_.undo.erase(state_.undo.begin());
    state_.current = state_.redo.back();
    state_.redo.pop_back();
    changed();
    return "";
}

std::string Session::load_effect_as_seed(const io::EffectFile& file, const std::string& source) {
    if (state_.generations.size() >= kMaxGenerations)
        return "this session holds the most generations it can; start a new session";
    io::EffectFile seed;
    try {  // exactly what an effect file may hold, so the session file can always be read back
        seed = io::effect_from_json(io::effect_to_json(file));
    } catch (const io::EffectFileError& e) {
        return std::string("cannot open this effect: ") + e.what();
    }
    if (neat::has_cycle(seed.effect.genome)) return "cannot open this effect: genome: has a cycle";
    if (seed.lineage.id.empty()) seed.lineage.id = io::new_effect_id(state_.rng);
    state_.cls = seed.effect.cls;
    state_.settings = seed.effect.settings;
    state_.history.reserve_above(seed.effect.genome);
    Generation g;
    g.origin = Origin::Seed;
    g.source = clean_text(source.empty() ? seed.metadata.name : source, kMaxSourceBytes);
    g.candidates = breed(std::span<const io::EffectFile>(&seed, 1), /*keep_first=*/true);
    push_generation(std::move(g));
    return "";
}

std::string Session::open_effect(const std::filesystem::path& path) {
    io::EffectFile f;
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
    io::EffectFile f = cur().candidates[static_cast<size_t>(slot)];
    if (!name.empty()) f.metadata.name = clean_text(name, io::kMaxMetadataBytes);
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
    if (std::string err = fx::validate_settings(settings); !err.empty()) return "settings." + err;
    for (const auto& c : cur().candidates) {  // settings valid and layout kept: cannot fail
        fx::Effect e = c.effect;
        e.settings = for_candidate(settings, e.settings);
        if (std::string err = fx::check_effect(e); !err.empty()) return err;
    }
    state_.settings = settings;
    for (auto& c : cur().candidates) c.effect.settings = for_candidate(settings, c.effect.settings);
    changed();
    return "";
}

std::string Session::set_evolution(const EvolutionSettings& evolution) {
    if (std::string err = validate_evolution(evolution); !err.empty()) return err;
    state_.evolution = evolution;
    changed();
    return "";
}

// --- accessors -----------------------------------------------------------------------------------

std::span<const io::EffectFile, kCandidates> Session::candidates() const {
    return std::span<const io::EffectFile, kCandidates>(cur().candidates);
}

const io::EffectFile& Session::candidate(int slot) const {
    return cur().candidates[static_cast<size_t>(std::clamp(slot, 0, kCandidates - 1))];
}

Caption Session::caption(int slot) const {
    const fx::Effect& e = candidate(slot).effect;
    Caption c;
    c.activation = std::string(neat::activation_name(e.genome.hidden_activation));
    if (e.genome.per_node_activation) c.activation += " (per node)";
    c.shape = std::string(fx::shape_name(e.settings.shape));
    for (const auto& name : fx::effect_layout(e).inputs) c.inputs += (c.inputs.empty() ? "" : " ") + name;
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
    const Generation& g = generation(index);
    const std::string head = "Gen " + std::to_string(std::clamp(index, 0, generation_count() - 1));
    switch (g.origin) {
        case Origin::Random: return head + " (random)";
        case Origin::Seed: return head + " (opened " + (g.source.empty() ? "effect" : g.source) + ")";
        case Origin::Offspring: break;
    }
    std::string s = head + " (from " + std::to_string(g.parent);
    if (g.bred_from.size() > 1) s += ", " + std::to_string(g.bred_from.size()) + " parents";
    return s + ")";
}

std::vector<HistoryEntry> Session::history_list() const {
    std::vector<HistoryEntry> out;
    out.reserve(state_.generations.size());
    for (size_t i = 0; i < state_.generations.size(); ++i) {
        HistoryEntry h;
        h.index = static_cast<int>(i);
        h.parent = state_.generations[i].parent;
        h.depth = h.parent < 0 ? 0 : out[static_cast<size_t>(h.parent)].depth + 1;
        h.label = label(h.index);
        h.current = h.index == state_.current;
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
