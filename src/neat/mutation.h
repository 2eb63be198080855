// NEAT mutations (Stanley and Miikkulainen 2002, section 3.1): weight perturbation, add
// connection, add node (split), toggle enable, and the NEAT Particles paper's genome-level
// hidden activation function (section III-B), the output nodes' function, plus the CPPN-style
// per-node option.
#pragma once

#include <vector>

#include "neat/genome.h"
#include "neat/markings.h"
#include "neat/random.h"

namespace neatfx::neat {

struct MutationSettings {
    double weight_mutate_prob = 0.8;    ///< chance a genome's weights are mutated (2002: 0.8)
    double weight_perturb_prob = 0.9;   ///< per gene: perturb, else replace (2002: 0.9)
    double weight_perturb_power = 0.5;  ///< std-dev of the gaussian perturbation, usually 0.1-1
    double weight_replace_range = 2.0;  ///< replacements uniform in +-this
    double weight_limit = 8.0;          ///< weights are clamped to +-this
    double add_connection_prob = 0.05;  ///< 2002: 0.05 (small populations), 0.3 (large)
    double add_node_prob = 0.03;        ///< 2002: 0.03
    double toggle_enable_prob = 0.0;    ///< flip one gene's enabled flag
    double activation_change_prob = 0.0;  ///< pick a new genome-level hidden activation
    double output_activation_prob = 0.0;  ///< pick a new function for the output nodes
    double node_activation_prob = 0.0;  ///< per-node option: change one hidden node's function
    int add_connection_tries = 20;      ///< random pairs tried before add-connection gives up
    bool feed_forward = true;           ///< never create a cycle (recurrence off)
    /// Functions that activation mutations may pick (empty: the paper's Table I set).
    std::vector<Activation> allowed_activations;

    friend bool operator==(const MutationSettings&, const MutationSettings&) = default;
};

/// Applies each mutation with its probability, as the 2002 paper does for offspring.
/// Returns true if the structure changed (a node or connection was added).
/// Markings come from content (neat/markings.h), so no history is needed.
bool mutate(Genome& genome, const MutationSettings& settings, Rng& rng);

/// Perturbs each enabled-or-not weight (gaussian, weight_perturb_power) or replaces it.
void mutate_weights(Genome& genome, const MutationSettings& settings, Rng& rng);

/// Adds a connection between two unconnected nodes (no duplicates, nothing into an input or
/// bias, no cycle when feed_forward). Returns false if no valid pair was found.
bool mutate_add_connection(Genome& genome, const MutationSettings& settings, Rng& rng);

/// Splits a random enabled connection in->out: in->new with weight 1, new->out with the old
/// weight, the old gene disabled; the new node is next_split_node_id. Returns false if there is no
/// enabled connection.
bool mutate_add_node(Genome& genome, Rng& rng);

/// Flips the enabled flag of one random connection; re-enabling respects feed_forward.
bool mutate_toggle_enable(Genome& genome, const MutationSettings& settings, Rng& rng);

/// Picks a different genome-level hidden activation from the allowed set.
bool mutate_activation(Genome& genome, const MutationSettings& settings, Rng& rng);

/// Gives the output nodes a different function from the allowed set (the genome's
/// output_activation and each output node's own field).
bool mutate_output_activation(Genome& genome, const MutationSettings& settings, Rng& rng);

/// Per-node option: gives one hidden node a different function from the allowed set.
bool mutate_node_activation(Genome& genome, const MutationSettings& settings, Rng& rng);

}  // namespace neatfx::neat
