// An interactive-evolution session (NEAT Particles paper, section III-E, Fig. 4): nine candidate
// effects, a selection, new generation, reset, a generation tree with undo/redo, all seeded. No
// GUI: the editor redraws from this state every frame. Breeding is evo/breed.h; how the tree,
// undo and autosave work is in docs/architecture.md ("The session").
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fx/settings.h"
#include "evo/asset.h"
#include "evo/breed.h"
#include "evo/genes.h"
#include "evo/pins.h"
#include "evo/variation.h"
#include "net/thread_pool.h"
#include "neat/random.h"
#include "search/target_search.h"

namespace neatfx::iec {

inline constexpr int kCandidates = 9;            ///< candidates per generation (a 3x3 grid)
inline constexpr size_t kMaxGenerations = 10000;   ///< nodes in one session's tree (a long day is ~300)
inline constexpr size_t kMaxUndo = 10000;          ///< undo (and redo) entries; the oldest drop off
inline constexpr size_t kMaxSourceBytes = 4096;    ///< Generation::source text

/// How offspring are made: the breeding settings (evo/breed.h) and whether the parent is kept.
/// Edited by the editor's evolution panel; checked by set_evolution. Its `pins` stay empty: the
/// pins are the generation's (Generation::pins), which breeding is given.
struct EvolutionSettings : evo::BreedSettings {
    /// Put the (first selected) parent unchanged into slot 0 of the new generation, so a good
    /// candidate is never lost.
    bool keep_parent = true;

    friend bool operator==(const EvolutionSettings&, const EvolutionSettings&) = default;
};

/// How a generation came to be.
enum class Origin : uint8_t {
    Random,     ///< reset (or the session's first generation): nine random minimal effects
    Offspring,  ///< new_generation: bred from `bred_from` slots of the parent generation
    Seed,       ///< load_effect_as_seed: an opened effect in slot 0 and eight mutants of it
    Edit,       ///< a settings edit: the parent's nine with some settings changed (`source` says which)
    Search,     ///< enter_search: the nine a search toward a target handed back (`source`: "toward NAME")
};

/// Stable lower-case names ("random", "offspring", "seed", "edit", "search") and their inverse.
std::string_view origin_name(Origin o);
std::optional<Origin> origin_from_name(std::string_view name);

/// One node of the generation tree.
struct Generation {
    int parent = -1;             ///< index of the generation bred (or edited) from; -1 for a root
    Origin origin = Origin::Random;
    std::vector<int> bred_from;  ///< Offspring: the parent's slots selected, in selection order
    std::array<evo::EffectAsset, kCandidates> candidates;
    std::vector<int> selection;  ///< slots selected in this generation now, in click order (favourite first)
    std::vector<int> rejected;   ///< slots rejected ("Not this") in this generation, in order; never selected
    std::string source;          ///< Seed: the opened effect's name or file; Edit: what changed
    /// Genes the designer set by hand (evo/pins.h): every offspring of this generation, and a
    /// reset of its class, gets them. Inherited by children and resets of the class; an edit
    /// pins what it sets, unpin and clear_pins take them off; a seed or another class starts with none.
    evo::Pins pins;
};

/// A starred candidate: slot `slot` of generation `generation`, with the designer's name for it.
struct Favourite {
    int generation = 0;
    int slot = 0;
    std::string name;  ///< "" until named; at most evo::kMaxMetadataBytes

    friend bool operator==(const Favourite&, const Favourite&) = default;
};

/// Everything a session is; what the session file stores. Session::restore checks it.
struct SessionState {
    fx::EffectClass cls = fx::EffectClass::Generic;  ///< class of reset's new candidates
    /// The designer-fixed settings (texture, blend, budget, target, ...) of the next reset, kept
    /// equal to the generation on screen's; its gene fields are unused (each candidate draws its own).
    fx::EffectSettings settings;
    EvolutionSettings evolution;
    std::vector<Generation> generations;  ///< the tree; a parent always precedes its children
    int current = 0;                  ///< index of the generation on screen
    std::vector<int> undo, redo;      ///< generation indices; the back is the next to pop
    Rng rng;                          ///< the session generator (its state words are saved)
    std::vector<Favourite> favourites;  ///< starred candidates, in the order they were starred
    /// Lineage id -> gallery id of each effect opened from a gallery server or published to one
    /// (the editor's "Branch of" is the nearest of these among a candidate's ancestors).
    std::map<std::string, std::string> gallery_ids;
};

/// Gallery ids a session remembers (each entry is two ids of at most evo::kMaxIdBytes).
inline constexpr size_t kMaxGalleryIds = 10000;

/// What the editor prints under a candidate (paper Fig. 4): "tanh · sphere · Px Py Pz Dc".
struct Caption {
    std::string activation;  ///< the genome's hidden activation ("bipolar_sigmoid", "sine", ...)
    std::string shape;       ///< the generation shape ("sphere", "ring", ...)
    std::string inputs;      ///< the network inputs, space-separated ("Px Py Pz Dc")
    std::string structure;   ///< size of the network ("2 hidden, 33 connections")
    /// One line: activation · shape · inputs.
    std::string text() const;
};

/// A row of the history panel.
struct HistoryEntry {
    int index = 0;       ///< generation index (go_to's argument)
    int parent = -1;     ///< parent index, -1 for a root
    int depth = 0;       ///< steps from its root (0 for a root)
    std::string label;   ///< "Gen 7 (from 6)", "Gen 0 (random)", "Gen 3 (opened fire)", "Gen 3, edit 2: ttl", ...
    bool current = false;
    /// The generation as a designer counts it: the bred ones (every origin but Edit) 0, 1, 2, ...
    /// in the order they were made; an edit has the number of the generation it changed.
    int number = 0;
    int node = 0;  ///< the bred generation an edit folds into (through edits only); its own index if bred
    int edit = 0;  ///< 0 for a bred generation; k for the k-th edit in a row on its node
};

/// Well-formed UTF-8 (RFC 3629) without control characters, at most `max_bytes`: other bytes
/// become '?', and a cut never splits a character. Keeps labels safe to write as JSON.
std::string clean_text(const std::string& in, size_t max_bytes);

/// How far a new generation moves from its parents, on top of the strength control (evo/step.h).
using evo::Steer;

class Session {
public:
    /// A session whose first generation (index 0, not undoable) is nine random minimal
    /// candidates of class `cls` with default_settings(cls); all randomness comes from `seed`.
    /// `pool` (optional, as set_thread_pool) describes the reset's pool in parallel.
    explicit Session(uint64_t seed = 1, fx::EffectClass cls = fx::EffectClass::Generic,
                     net::ThreadPool* pool = nullptr);

    // --- selection (in the current generation) --------------------------------------------
    /// Selects slot `slot` (0..8): alone, or added to the selection when `additive` (ctrl/shift).
    std::string select(int slot, bool additive = false);
    /// Adds slot to the selection, or removes it if selected.
    std::string toggle_select(int slot);
    /// Nothing selected.
    void clear_selection();
    /// "Not this": rejects slot `slot` (dropping it from the selection), or takes a rejection back.
    /// Rejected candidates are never bred, and the designer model reads them (new_generation).
    /// Like the selection, a mark on the generation: going back to it shows it again.
    std::string toggle_reject(int slot);
    std::span<const int> rejected() const;  ///< slots rejected in the current generation
    bool is_rejected(int slot) const;

    // --- generations ------------------------------------------------------------------------
    /// Nine offspring of the selected candidates, as a new child of the current generation
    /// (which becomes current, with an empty selection): keep_parent puts the first selected
    /// parent, exactly as picked, in slot 0, and evo::editor_offspring gives the rest (mutants
    /// of each parent and, with several, crossovers; picked to differ, at the strength's step;
    /// docs/architecture.md, "Guided variation"), listening to the designer model fitted to the
    /// galleries from the root to here (galleries()). `steer` varies that step (evo::StepSettings):
    /// MoreLikeThis explores near the pick, SurpriseMe jumps far, FineTune moves weights only. "select a candidate first" when nothing is selected.
    std::string new_generation(Steer steer = Steer::AsSet);
    /// The slider gallery (Koyama's Sequential Gallery, on one line): nine points from candidate
    /// `from` to candidate `to` of the generation on screen, evenly spaced in genome space
    /// (evo::blend), `from` itself in slot 0 and `to` in slot 8, as a new child of the current
    /// generation bred from both ("slider from 1 to 5" in the history); one undo goes back. Both
    /// must be distinct slots 0..8; a rejected one is refused, as it is never bred.
    std::string slider(int from, int to);
    /// The slider on a plane: the 3x3 spanned by candidates a (top left), b (top right) and c
    /// (bottom left), each cell a convex blend of the three, the bottom right the midpoint of b and
    /// c ("plane of 1, 5 and 7"); the three are their cells exactly. As slider otherwise.
    std::string plane(int a, int b, int c);
    /// The slider from candidate 1 toward where the designer's picks point: to the breeding pool's
    /// candidate that the designer model (fitted to galleries()) puts closest to its estimate
    /// (evo::aimed_mutant), "slider from 1 toward your aim". Refused, with why, while the model
    /// has not learned enough to be trusted. As slider otherwise.
    std::string aimed_slider();
    /// The slider's cells for the selection on screen: the first three selected (a plane), the
    /// first two (a line), or slot 0 (the kept parent) and the one selected; none when nothing or
    /// only slot 0 is selected (then the slider aims: aimed_slider).
    std::vector<int> slider_cells() const;
    /// The options evolve_toward searches with for a budget of `evaluations` or `seconds`
    /// (search::SearchOptions' defaults otherwise): the seed is the session generator's next draw,
    /// which enter_search takes, so a cancelled search leaves the generator as it was; the pins
    /// on screen when the target is of their class.
    search::SearchOptions toward_options(size_t evaluations, double seconds, fx::EffectClass target_cls) const;
    /// Enters the nine a finished search::search_toward handed back (closest first, apart from
    /// each other) as one new generation, a child of the one on screen labelled "toward `name`",
    /// with the closest selected; its class becomes the session's. One undo step goes back. A
    /// cancelled search, or one with fewer than nine candidates, is refused and changes nothing.
    std::string enter_search(const search::SearchResult& result, const std::string& name);
    /// Both on this thread: search::search_toward(target, toward_options(...), pool, progress,
    /// cancel), then enter_search. A failed or cancelled search says why and changes nothing.
    std::string evolve_toward(const evo::EffectAsset& target, size_t evaluations, double seconds,
                              const std::string& name, net::ThreadPool* pool = nullptr,
                              const search::SearchProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);
    /// Nine new random minimal candidates of class cls() and settings(), as a new root. A reset in
    /// the class on screen keeps its pins (the nine draw everything else), one in another class
    /// (reset_as) starts with none; either is one undo step.
    std::string reset();
    /// A reset in class `cls`, which later resets keep, with cls's default settings (as when the
    /// designer picks another class): one undo step gives back the generation and class before.
    std::string reset_as(fx::EffectClass cls);
    /// Makes generation `index` current (any past one; new_generation from there branches).
    std::string go_to(int index);
    /// Back to the generation before the last change of generation (with its selection).
    std::string undo();
    /// Forward again after undo.
    std::string redo();
    /// Open effect: a new root whose slot 0 is `file` (given a lineage id if it has none) and
    /// slots 1-8 eight offspring of it; class and settings become the file's. `source` names
    /// it in the history ("" = the file's metadata name). Refuses an invalid effect.
    std::string load_effect_as_seed(const evo::EffectAsset& file, const std::string& source = "");
    /// load_effect_as_seed of io::load_effect(path); the load error is returned, never thrown.
    std::string open_effect(const std::filesystem::path& path);
    /// Save effect: candidate `slot` of the current generation to `path` (atomic), with
    /// `name` as its metadata name when not empty. Returns the io error message on failure.
    std::string save_candidate(int slot, const std::filesystem::path& path,
                               const std::string& name = "") const;

    // --- settings -------------------------------------------------------------------------
    /// The class for the next reset (the current candidates keep theirs; moving to another
    /// generation sets it to that generation's class).
    std::string set_class(fx::EffectClass cls);
    /// The designer-fixed fields of `settings` (texture, blend, budget, target, view-like fields;
    /// checked by fx::validate_settings) for all nine and the next reset, as one edit: a new
    /// generation (Origin::Edit) the undo of which restores the old ones. Genes are ignored.
    std::string set_settings(const fx::EffectSettings& settings);
    /// The gene fields of `values` (shape, sizes, emission, lifetimes, speed, life curves,
    /// inputs, ...) for the candidates in `slots`, as one edit (`what` names it in the history);
    /// a changed input set refits their genomes. The other candidates keep theirs. The rows in
    /// `pin` (the ones the designer set by hand) become pinned at their values in `values`
    /// (evo::pin_fields; Generation::pins).
    std::string edit_candidates(std::span<const int> slots, const fx::EffectSettings& values,
                                const std::string& what = "", std::span<const fx::SettingField* const> pin = {});
    /// The same with one set of values per slot (`values[k]` for `slots[k]`, the sizes equal),
    /// so one field edited across several candidates keeps each one's other genes; pins take
    /// their values from `values[0]`.
    std::string edit_candidates(std::span<const int> slots, std::span<const fx::EffectSettings> values,
                                const std::string& what = "", std::span<const fx::SettingField* const> pin = {});
    /// Takes the pin off row `key` (with the rest of its emission pattern), as one edit: offspring
    /// may vary it again. "" also when it was not pinned (then nothing changes).
    std::string unpin(std::string_view key);
    /// Takes every pin off, as one edit ("" also when there were none).
    std::string clear_pins();
    /// The pins of the generation on screen, in schema order.
    std::span<const evo::Pin> pins() const { return cur().pins; }
    /// New evolution settings (checked by evo::validate_breed), used by later new_generation.
    std::string set_evolution(const EvolutionSettings& evolution);

    // --- favourites (not undoable: like the selection, they mark, they do not change effects) --
    /// Stars slot `slot` of generation `generation` (already starred: renames it when `name`
    /// is not empty). "" or why not.
    std::string star(int generation, int slot, const std::string& name = "");
    /// Removes the star ("" also when there was none).
    std::string unstar(int generation, int slot);
    /// Names a starred candidate.
    std::string rename_favourite(int generation, int slot, const std::string& name);
    std::span<const Favourite> favourites() const { return state_.favourites; }

    // --- gallery links (not undoable: a fact about an effect, not a change to one) --------------
    /// Remembers that the effect of lineage id `lineage` is `gallery_id` on a gallery server
    /// (opened from it or published to it); "" or why not (an id empty or not valid_effect_id, or
    /// kMaxGalleryIds already remembered).
    std::string note_gallery_id(const std::string& lineage, const std::string& gallery_id);
    const std::map<std::string, std::string>& gallery_ids() const { return state_.gallery_ids; }
    /// The favourite at (generation, slot), or nullptr.
    const Favourite* favourite(int generation, int slot) const;

    // --- what the UI draws ------------------------------------------------------------------
    std::span<const evo::EffectAsset, kCandidates> candidates() const;
    const evo::EffectAsset& candidate(int slot) const;  ///< slot 0..8 (clamped)
    Caption caption(int slot) const;
    std::span<const int> selection() const;  ///< slots in click order
    bool is_selected(int slot) const;
    int current() const { return state_.current; }
    int generation_count() const { return static_cast<int>(state_.generations.size()); }
    const Generation& generation(int index) const;  ///< index clamped to the tree
    std::vector<HistoryEntry> history_list() const;  ///< every generation, in index order
    std::vector<int> children(int index) const;       ///< child indices, ascending
    std::string label(int index) const;  ///< history_list()[index].label
    bool can_undo() const { return !state_.undo.empty(); }
    bool can_redo() const { return !state_.redo.empty(); }
    fx::EffectClass cls() const { return state_.cls; }
    const fx::EffectSettings& settings() const { return state_.settings; }
    const EvolutionSettings& evolution() const { return state_.evolution; }

    /// Threads for simulating the candidate pools of new generations and resets (the editor's;
    /// nullptr: this thread). Not part of the session's state: results do not depend on it.
    void set_thread_pool(net::ThreadPool* pool) { pool_ = pool; }

    /// What the designer model reads: the generations from the root to the current one (the
    /// last evo::kModelHistory), each with what was shown, the selection (favourite first) and the
    /// rejections. Undo and go_to rewind it, since it follows the path to the generation on screen.
    std::vector<evo::Gallery> galleries() const;

    // --- persistence --------------------------------------------------------------------------
    /// Everything, with the RNG state; what save_session writes.
    const SessionState& state() const { return state_; }
    /// Replaces the whole session by `state` after checking it (indices in range, parents
    /// before children, one layout per generation, ...). Returns "" or "field.path: what is
    /// wrong"; on error nothing changes.
    std::string restore(SessionState state);
    /// A session holding `state`, checked as restore() checks it, with no reset drawn first
    /// (loading a file simulates nothing). nullopt and `*error` set when restore() refuses it.
    static std::optional<Session> restored(SessionState state, std::string* error);

    /// Grows by one with every change of state (actions, settings); starts at 0.
    uint64_t revision() const { return revision_; }
    /// True if the state changed since mark_saved() (or since construction / restore).
    bool dirty() const { return revision_ != saved_revision_; }
    void mark_saved() { saved_revision_ = revision_; }

private:
    struct Unset {};
    explicit Session(Unset) {}  ///< no generation yet: only for restored()
    /// Nine of a reset of cls() and settings(), each with `pins`.
    std::array<evo::EffectAsset, kCandidates> random_candidates(const evo::Pins& pins = {});
    /// A kept first parent (exactly as picked) and offspring, each with `pins`; `listening` (the
    /// designer model) chooses among the pool when given.
    std::array<evo::EffectAsset, kCandidates> breed(std::span<const evo::EffectAsset> parents, bool keep_first,
                                                    Steer steer, const evo::Pins& pins,
                                                    const evo::Listening* listening = nullptr);
    void push_generation(Generation g);
    /// Runs a step that breeds, resets or describes (evo/ may throw): "" when it returned, else a
    /// sentence naming the failure. Actions call it before changing the state, so they never throw.
    /// The slider's checks of `cells` (as slider, plane and aimed_slider refuse), "" if fine.
    std::string check_slider_cells(std::span<const int> cells) const;
    /// Enters the slider gallery `make` builds from a seed (the generator's next draw, taken only
    /// when it succeeds) as a new generation bred from `from`, labelled `source`.
    std::string enter_slider(std::vector<int> from, std::string source,
                             const std::function<std::array<evo::EffectAsset, kCandidates>(uint64_t)>& make);
    /// The nine on the line from a to b (a and b themselves at the ends).
    static std::array<evo::EffectAsset, kCandidates> line(const evo::EffectAsset& a, const evo::EffectAsset& b, uint64_t seed);
    static std::string caught(const std::function<void()>& step);
    /// `values` holds one entry for every slot, or one per slot; the rows of `pin` are pinned.
    std::string edit(std::span<const int> slots, std::span<const fx::EffectSettings> values, evo::SettingsPart part,
                     const std::string& what, std::span<const fx::SettingField* const> pin = {});
    /// The generation on screen copied as an Edit node under it, `what` naming the edit.
    Generation edit_node(const std::string& what) const;
    /// The generation on screen again as an Edit node with `pins` (unpin, clear_pins).
    std::string edit_pins(evo::Pins pins, const std::string& what);
    void sync_fixed_settings();  ///< state_.settings' fixed fields from the generation on screen
    void move_to(int index);  ///< current = index, pushing the old one onto undo, clearing redo
    Generation& cur() { return state_.generations[static_cast<size_t>(state_.current)]; }
    const Generation& cur() const { return state_.generations[static_cast<size_t>(state_.current)]; }
    void changed() { ++revision_; }
    /// The descriptors of generation `index`'s nine, described once (a cache, not state).
    const std::array<evo::Descriptor, kCandidates>& described(int index) const;

    struct Described {
        std::array<std::string, kCandidates> ids;  ///< the candidates' lineage ids when described
        std::array<evo::Descriptor, kCandidates> d;
    };
    mutable std::vector<Described> described_;  ///< by generation index
    SessionState state_;
    uint64_t revision_ = 0, saved_revision_ = 0;
    net::ThreadPool* pool_ = nullptr;  ///< describes breeding pools in parallel (not session state)
};

}  // namespace neatfx::iec
