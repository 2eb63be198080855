// Network layouts per class and options.
#include "fx/layout.h"

#include <string>

namespace neatfx::fx {

NetworkLayout network_layout(EffectClass cls, const EffectSettings& s) {
    NetworkLayout l;
    if (cls == EffectClass::Plane) {
        l.inputs = {"Px", "Pz", "Dc"};
        l.outputs = {"Vx", "Vz", "R", "G", "B"};
    } else {
        l.inputs = {"Px", "Py", "Pz", cls == EffectClass::Beam ? "Dt" : "Dc"};
        l.outputs = {"Vx", "Vy", "Vz", "R", "G", "B"};
    }
    l.class_inputs = static_cast<int>(l.inputs.size());
    l.class_outputs = static_cast<int>(l.outputs.size());
    auto add_input = [&](bool on, const char* name, int& index) {
        if (!on) return;
        index = static_cast<int>(l.inputs.size());
        l.inputs.push_back(name);
    };
    auto add_output = [&](bool on, const char* name, int& index) {
        if (!on) return;
        index = static_cast<int>(l.outputs.size());
        l.outputs.push_back(name);
    };
    add_input(s.input_age, "Age", l.input_age);
    add_input(s.input_random, "Rnd", l.input_random);
    add_input(s.input_time, "T", l.input_time);
    add_output(s.output_size, "Size", l.output_size);
    add_output(s.output_alpha, "A", l.output_alpha);
    return l;
}

std::string check_layout(const neat::Genome& genome, const NetworkLayout& layout) {
    auto join = [](const std::vector<std::string>& names) {
        std::string out;
        for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
        return out;
    };
    const int in = genome.num_inputs(), out = genome.num_outputs();
    if (in != static_cast<int>(layout.inputs.size()))
        return "genome: " + std::to_string(in) + " inputs, the layout needs " +
               std::to_string(layout.inputs.size()) + " (" + join(layout.inputs) + ")";
    if (out != static_cast<int>(layout.outputs.size()))
        return "genome: " + std::to_string(out) + " outputs, the layout needs " +
               std::to_string(layout.outputs.size()) + " (" + join(layout.outputs) + ")";
    if (genome.count(neat::NodeKind::Bias) != 1) return "genome: needs exactly one bias node";
    return {};
}

}  // namespace neatfx::fx
