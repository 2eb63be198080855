// The network layout of each class (paper III-B, Fig. 3) and the options of EffectSettings: the
// one table of network inputs and outputs (file name, designer label, unit) and, per effect, the
// ports in column order. The System binds its columns from it; the editor, `neatfx info` and the
// shader generator read the same table (docs/architecture.md, "Layouts").
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fx/settings.h"
#include "neat/genome.h"
#include "net/program.h"

namespace neatfx::fx {

/// What a network input reads, per element.
enum class Input : uint8_t { Px, Py, Pz, Dc, Dt, Age, Rnd, T };
/// What a network output drives, per element. Vr, Vs, Vt, Va are the velocity in the effect's
/// frame (settings.velocity_frame): out from the axis, out from the centre, around the axis,
/// along the axis (the axis is vertical; a beam's runs from the system to its target).
enum class Output : uint8_t { Vx, Vy, Vz, R, G, B, Size, A, Vr, Vs, Vt, Va };

inline constexpr int kInputCount = 8;
inline constexpr int kOutputCount = 12;

/// One row of the port table.
struct PortInfo {
    std::string_view name;   ///< in files and compiled programs ("Px")
    std::string_view label;  ///< for designers ("Position X")
    std::string_view unit;   ///< "units", "0..1", "s"
    std::string_view help;   ///< one sentence for a tooltip
};

/// The table rows, indexed by the enums.
const PortInfo& input_info(Input input);
const PortInfo& output_info(Output output);

struct NetworkLayout {
    std::vector<Input> inputs;    ///< input columns, genome input order (the bias is a node)
    std::vector<Output> outputs;  ///< output columns, genome output order

    std::vector<std::string> input_names() const;
    std::vector<std::string> output_names() const;
    /// True if the layout has this port.
    bool has(Input input) const;
    bool has(Output output) const;
    /// The minimal-genome layout: these inputs, a bias, these outputs, ids from the names.
    neat::MinimalLayout minimal() const;
    /// The names for net::compile.
    net::IoNames io_names() const { return {input_names(), output_names()}; }
};

/// The layout for class `cls` with the options of `s` (the input_*/output_* flags and the
/// velocity frame): class inputs, then Age, Rnd, T; velocity and colour outputs, then (plane) Vy,
/// Size, A. In the cartesian frame (the paper's):
///   generic, trail: Px Py Pz Dc -> Vx Vy Vz R G B;  beam: Px Py Pz Dt -> ...;
///   plane: Px Pz Dc -> Vx Vz R G B (corners keep a fixed y velocity).
/// The cylinder frame has Vr Va Vt for Vx Vy Vz (plane: Vr Vt), the sphere frame Vs Va Vt.
NetworkLayout network_layout(EffectClass cls, const EffectSettings& s);

/// The network's input T at `seconds` since the system started: with TimeMode::Loop
/// sin(2*pi * (seconds mod P) / P) for P = loop_period, a phase in [-1, 1] that repeats every P
/// seconds and is smooth across the seam; with TimeMode::SinceStart the seconds themselves. The
/// one definition: the System feeds it, and the shader generator (shader/effect_code.cpp) writes
/// the same formula for the GPU and the engines (docs/architecture.md, "Time").
float time_input(const EffectSettings& s, double seconds);

/// Empty if `genome` fits `layout` (its input, bias and output nodes are the layout's, in
/// order), else what does not ("genome: 5 inputs, the beam layout needs 4 (Px Py Pz Dt)").
std::string check_layout(const neat::Genome& genome, const NetworkLayout& layout);

}  // namespace neatfx::fx
