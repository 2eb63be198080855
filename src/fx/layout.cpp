// The port table and the layout of each class (fx/layout.h).
#include "fx/layout.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fx/effect_class.h"
#include "neat/markings.h"

namespace neatfx::fx {

namespace {

constexpr std::array<PortInfo, kInputCount> kInputs = {{
    {"Px", "Position X", "units", "Where the particle is, left to right, from the effect's centre."},
    {"Py", "Height", "units", "How high the particle is above the effect's centre."},
    {"Pz", "Position Z", "units", "Where the particle is, front to back, from the effect's centre."},
    {"Dc", "Distance from centre", "units",
     "How far the particle is from the centre (plane: a corner from its quad's centre)."},
    {"Dt", "Distance to target", "units", "How far the beam point is from the beam's target."},
    {"Age", "Age", "0..1", "How far through its life the particle is: 0 at birth, 1 at death."},
    {"Rnd", "Random", "-1..1", "A number fixed at birth, different for every particle."},
    {"T", "Time", "-1..1",
     "Where the effect is in its loop, going smoothly round once every loop period (or the "
     "seconds since the effect started)."},
}};

constexpr std::array<PortInfo, kOutputCount> kOutputs = {{
    {"Vx", "Velocity X", "units/s", "Moves the particle left or right."},
    {"Vy", "Up-velocity", "units/s", "Moves the particle up or down."},
    {"Vz", "Velocity Z", "units/s", "Moves the particle forwards or back."},
    {"R", "Red", "0..1", "How much red the particle glows with."},
    {"G", "Green", "0..1", "How much green the particle glows with."},
    {"B", "Blue", "0..1", "How much blue the particle glows with."},
    {"Size", "Size", "0..2x", "Grows or shrinks the particle around its set size."},
    {"A", "Opacity", "0..1", "How opaque the particle is."},
    {"Vr", "Outward speed", "units/s", "Moves the particle away from (or towards) the axis."},
    {"Vs", "Burst speed", "units/s", "Moves the particle away from (or towards) the centre."},
    {"Vt", "Swirl speed", "units/s", "Moves the particle around the axis."},
    {"Va", "Speed along the axis", "units/s", "Moves the particle along the axis (up, or along a beam)."},
}};

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
    return out;
}

}  // namespace

const PortInfo& input_info(Input input) { return kInputs.at(static_cast<size_t>(input)); }
const PortInfo& output_info(Output output) { return kOutputs.at(static_cast<size_t>(output)); }

std::vector<std::string> NetworkLayout::input_names() const {
    std::vector<std::string> out;
    for (Input i : inputs) out.emplace_back(input_info(i).name);
    return out;
}

std::vector<std::string> NetworkLayout::output_names() const {
    std::vector<std::string> out;
    for (Output o : outputs) out.emplace_back(output_info(o).name);
    return out;
}

bool NetworkLayout::has(Input input) const {
    return std::find(inputs.begin(), inputs.end(), input) != inputs.end();
}

bool NetworkLayout::has(Output output) const {
    return std::find(outputs.begin(), outputs.end(), output) != outputs.end();
}

neat::MinimalLayout NetworkLayout::minimal() const {
    return neat::MinimalLayout::named(input_names(), output_names(), true);
}

NetworkLayout network_layout(EffectClass cls, const EffectSettings& s) {
    NetworkLayout l;
    const VelocityFrame frame = s.velocity_frame;
    const ClassInfo& info = class_info(cls);
    if (info.planar) {
        l.inputs = {Input::Px, Input::Pz, info.distance};
        if (frame == VelocityFrame::Cartesian) l.outputs = {Output::Vx, Output::Vz};
        else l.outputs = {Output::Vr, Output::Vt};  // in the plane of the quads
    } else {
        l.inputs = {Input::Px, Input::Py, Input::Pz, info.distance};
        switch (frame) {
            case VelocityFrame::Cartesian: l.outputs = {Output::Vx, Output::Vy, Output::Vz}; break;
            case VelocityFrame::Cylinder: l.outputs = {Output::Vr, Output::Va, Output::Vt}; break;
            case VelocityFrame::Sphere: l.outputs = {Output::Vs, Output::Va, Output::Vt}; break;
        }
    }
    l.outputs.insert(l.outputs.end(), {Output::R, Output::G, Output::B});
    if (s.input_age) l.inputs.push_back(Input::Age);
    if (s.input_random) l.inputs.push_back(Input::Rnd);
    if (s.input_time) l.inputs.push_back(Input::T);
    if (info.planar && s.output_rise) l.outputs.push_back(Output::Vy);
    if (s.output_size) l.outputs.push_back(Output::Size);
    if (s.output_alpha) l.outputs.push_back(Output::A);
    return l;
}

float time_input(const EffectSettings& s, double seconds) {
    if (s.time_mode == TimeMode::SinceStart) return static_cast<float>(seconds);
    const double period = s.loop_period;
    if (!(period > 0.0)) return 0.0f;  // never in a checked effect (0.5 s at least)
    const double phase = seconds - period * std::floor(seconds / period);  // [0, period)
    return static_cast<float>(std::sin(2.0 * std::numbers::pi * phase / period));
}

std::string check_layout(const neat::Genome& genome, const NetworkLayout& layout) {
    const neat::MinimalLayout want = layout.minimal();
    std::vector<neat::NodeId> in, out;
    int bias = 0;
    for (const auto& n : genome.nodes) {
        if (n.kind == neat::NodeKind::Input) in.push_back(n.id);
        if (n.kind == neat::NodeKind::Output) out.push_back(n.id);
        if (n.kind == neat::NodeKind::Bias) ++bias;
    }
    if (in.size() != want.inputs.size())
        return "genome: " + std::to_string(in.size()) + " inputs, the layout needs " +
               std::to_string(want.inputs.size()) + " (" + join(layout.input_names()) + ")";
    if (out.size() != want.outputs.size())
        return "genome: " + std::to_string(out.size()) + " outputs, the layout needs " +
               std::to_string(want.outputs.size()) + " (" + join(layout.output_names()) + ")";
    for (size_t k = 0; k < in.size(); ++k)
        if (in[k] != want.inputs[k])
            return "genome: input " + std::to_string(k) + " is not the node of input " +
                   std::string(input_info(layout.inputs[k]).name);
    for (size_t k = 0; k < out.size(); ++k)
        if (out[k] != want.outputs[k])
            return "genome: output " + std::to_string(k) + " is not the node of output " +
                   std::string(output_info(layout.outputs[k]).name);
    if (bias != 1) return "genome: needs exactly one bias node";
    if (genome.nodes[want.inputs.size()].id != neat::io_node_id(neat::NodeKind::Bias, "bias"))
        return "genome: the bias node does not have the bias id";
    return {};
}

}  // namespace neatfx::fx
