// The network layout of each class (paper III-B, Fig. 3), plus the optional extra inputs and
// outputs of EffectSettings: input and output names in genome order, and the matching
// neat::MinimalLayout. Class inputs come first, then the extras in the order Age, Rnd, T; the
// bias is a genome node, never an input column. Outputs: class outputs, then Size, A.
//
//   generic, trail: Px Py Pz Dc [Age Rnd T] (+bias) -> Vx Vy Vz R G B [Size A]
//   beam:           Px Py Pz Dt [Age Rnd T] (+bias) -> Vx Vy Vz R G B [Size A]
//   plane:          Px Pz Dc    [Age Rnd T] (+bias) -> Vx Vz R G B    [Size A]
//
// Positions are relative to the system position; Dc is the distance to the system centre
// (plane: to the quad's centre), Dt the distance to the beam target.
#pragma once

#include <string>
#include <vector>

#include "fx/settings.h"
#include "neat/genome.h"
#include "net/program.h"

namespace neatfx::fx {

struct NetworkLayout {
    std::vector<std::string> inputs;   ///< input column names, genome input order, no bias
    std::vector<std::string> outputs;  ///< output names, genome output order
    int class_inputs = 0;   ///< inputs that come from the class (4, plane 3)
    int class_outputs = 0;  ///< outputs that come from the class (6, plane 5)
    int input_age = -1, input_random = -1, input_time = -1;  ///< indices of the extras, or -1
    int output_size = -1, output_alpha = -1;                 ///< indices of the extras, or -1

    /// The minimal-genome layout: these inputs, a bias, these outputs.
    neat::MinimalLayout minimal() const {
        return {static_cast<int>(inputs.size()), static_cast<int>(outputs.size()), true};
    }
    /// The names for net::compile.
    net::IoNames io_names() const { return {inputs, outputs}; }
};

/// The layout for class `cls` with the options of `s` (only the input_*/output_* flags matter).
NetworkLayout network_layout(EffectClass cls, const EffectSettings& s);

/// Empty if `genome` fits `layout` (that many inputs and outputs and one bias node), else what
/// does not ("genome: 5 inputs, the beam layout needs 4 (Px Py Pz Dt)").
std::string check_layout(const neat::Genome& genome, const NetworkLayout& layout);

}  // namespace neatfx::fx
