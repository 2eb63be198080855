// Straight-line network code (shader/network.h).
#include "shader/network.h"

#include "net/activation.h"
#include "shader/literal.h"

namespace neatfx::shader {

std::string nan_to_zero(const std::string& x) { return "(isnan(" + x + ") ? 0.0 : " + x + ")"; }

void write_tanh(Writer& w, const std::string& out, const std::string& x, const std::string& tmp) {
    const std::string c = literal(net::kTanhClamp, "tanh clamp");
    const std::string tx = tmp + "x", tu = tmp + "u";
    w.line("float " + tx + " = clamp(" + x + ", -" + c + ", " + c + ");");
    w.line("float " + tu + " = " + tx + " * " + tx + ";");
    std::string p = literal(net::kTanhP[0], "tanh P");
    for (int k = 1; k < 6; ++k) p = "(" + p + " * " + tu + " + " + literal(net::kTanhP[k], "tanh P") + ")";
    std::string q = literal(net::kTanhQ[0], "tanh Q");
    for (int k = 1; k < 4; ++k) q = "(" + q + " * " + tu + " + " + literal(net::kTanhQ[k], "tanh Q") + ")";
    w.line("float " + out + " = clamp(" + tx + " * " + p + " / " + q + ", -1.0, 1.0);");
}

void write_activation(Writer& w, neat::Activation a, const std::string& out, const std::string& sum) {
    using neat::Activation;
    if (a == Activation::Tanh) {  // the +-9.1 clamp subsumes the +-64 one, as in net/
        write_tanh(w, out, nan_to_zero(sum), out + "_");
        return;
    }
    const std::string lim = literal(net::kInputLimit, "input limit");
    const std::string x = out + "_in";
    w.line("float " + x + " = clamp(" + nan_to_zero(sum) + ", -" + lim + ", " + lim + ");");
    const std::string half_slope = literal(0.5f * net::kSigmoidSlope, "sigmoid slope");
    const std::string tl = literal(net::kTangentLimit, "tangent limit");
    switch (a) {
        case Activation::BipolarSigmoid: write_tanh(w, out, x + " * " + half_slope, out + "_"); break;
        case Activation::Tanh: break;
        case Activation::Sine: w.line("float " + out + " = sin(" + x + ");"); break;
        case Activation::Cosine: w.line("float " + out + " = cos(" + x + ");"); break;
        case Activation::Tangent:
            w.line("float " + out + " = clamp(sin(" + x + ") / cos(" + x + "), -" + tl + ", " + tl + ");");
            break;
        case Activation::Ramp: w.line("float " + out + " = clamp(" + x + ", -1.0, 1.0);"); break;
        case Activation::Step: w.line("float " + out + " = " + x + " < 0.0 ? -1.0 : 1.0;"); break;
        case Activation::Gaussian:
            w.line("float " + out + "_e = exp(-(" + x + " * " + x + "));");
            w.line("float " + out + " = (" + out + "_e + " + out + "_e) - 1.0;");
            break;
        case Activation::Abs: w.line("float " + out + " = abs(" + x + ");"); break;
        case Activation::Identity: w.line("float " + out + " = " + x + ";"); break;
        case Activation::Sigmoid:
            write_tanh(w, out + "_t", x + " * " + half_slope, out + "_");
            w.line("float " + out + " = (" + out + "_t + 1.0) * 0.5;");
            break;
    }
}

std::vector<std::string> write_network(Writer& w, const net::Program& p,
                                       std::span<const std::string> inputs) {
    if (p.num_state_slots > 0)
        throw GenerateError("the network has recurrent connections (per-particle network state), "
                            "which generated code does not carry");
    if (inputs.size() != p.num_inputs)
        throw GenerateError("the network has " + std::to_string(p.num_inputs) + " inputs, " +
                            std::to_string(inputs.size()) + " given");
    auto var = [](uint32_t index) { return "n" + std::to_string(index); };
    for (uint32_t i = 0; i < p.num_inputs; ++i)
        w.line("float " + var(i) + " = " + inputs[i] + ";  // " + p.input_names[i]);
    if (p.has_bias) w.line("float " + var(p.bias_index()) + " = 1.0;  // bias");
    for (const net::ProgramNode& node : p.nodes) {
        std::string sum;
        for (uint32_t e = node.first_edge; e < node.first_edge + node.num_edges; ++e) {
            const std::string term = var(p.edge_source[e]) + " * " +
                                     "(" + literal(p.edge_weight[e], "genome: a connection weight") + ")";
            sum = sum.empty() ? term : sum + " + " + term;
        }
        const std::string s = var(node.index) + "_sum";
        w.line(w.precise() + "float " + s + " = " + (sum.empty() ? "0.0" : sum) + ";");
        write_activation(w, node.activation, var(node.index), s);
    }
    std::vector<std::string> out;
    for (uint32_t o = 0; o < p.num_outputs; ++o) out.push_back(var(p.output_index[o]));
    return out;
}

}  // namespace neatfx::shader
