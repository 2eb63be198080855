/// Designer words (words.h).
#include "app/words.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "fx/effect_class.h"

namespace neatfx::app {

namespace {

struct ActivationWords {
    std::string_view look, help;
};

/// By neat::Activation, in enum order.
constexpr std::array<ActivationWords, neat::kActivationCount> kActivationWords = {{
    {"smooth", "Smooth, even changes that level off: flowing jets and soft gradients."},
    {"smooth", "Smooth, even changes that level off: flowing jets and soft gradients."},
    {"wavy", "Repeats as it goes: waves, ripples, rings and swirls."},
    {"wavy", "Repeats as it goes: waves, ripples, rings and swirls."},
    {"spiky", "Mostly calm with sudden jumps: sparks, cracks and streaks."},
    {"linear", "Changes in straight lines up to a limit: clean, geometric motion."},
    {"stepped", "Jumps between two values: hard edges, bands and split streams."},
    {"bell", "Strongest in the middle, fading to the sides: shells and halos."},
    {"mirrored", "The same on both sides of zero: symmetric shapes."},
    {"linear", "Follows its input directly (within limits)."},
    {"one-sided", "Only positive values: motion and colour lean one way."},
}};

std::string first_lower(std::string_view s) {
    std::string out(s);
    if (out.size() > 1 && std::isupper(static_cast<unsigned char>(out[0])) &&
        !std::isupper(static_cast<unsigned char>(out[1])))
        out[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(out[0])));
    return out;
}

}  // namespace

std::string inputs_phrase(const fx::NetworkLayout& layout) {
    using fx::Input;
    std::string out;
    auto add = [&](const std::string& w) { out += (out.empty() ? "" : ", ") + w; };
    const bool all_position = layout.has(Input::Px) && layout.has(Input::Py) && layout.has(Input::Pz);
    bool said_position = false;
    for (Input in : layout.inputs) {
        const bool position = in == Input::Px || in == Input::Py || in == Input::Pz;
        if (position && all_position) {
            if (!said_position) add("position");
            said_position = true;
            continue;
        }
        add(first_lower(fx::input_info(in).label));
    }
    return out;
}

std::string_view activation_look(neat::Activation a) {
    return kActivationWords.at(static_cast<size_t>(a)).look;
}

std::string_view activation_help(neat::Activation a) {
    return kActivationWords.at(static_cast<size_t>(a)).help;
}

std::string spaced(std::string_view name) {
    std::string out(name);
    for (char& c : out)
        if (c == '_') c = ' ';
    return out;
}

std::string fit_text(const std::string& text, float max_width, const std::function<float(const std::string&)>& width) {
    if (width(text) <= max_width) return text;
    static const std::string kDots = "...";
    size_t n = text.size();
    while (n > 0) {
        --n;
        while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // a whole character
        std::string cut = text.substr(0, n);
        while (!cut.empty() && cut.back() == ' ') cut.pop_back();
        if (width(cut + kDots) <= max_width) return cut + kDots;
    }
    return width(kDots) <= max_width ? kDots : std::string();
}

std::string with_unit(std::string_view label, std::string_view unit) {
    if (unit.empty()) return std::string(label);
    return std::string(label) + " (" + std::string(unit) + ")";
}

const fx::PortInfo* port_by_name(std::string_view name) {
    for (int i = 0; i < fx::kInputCount; ++i)
        if (const auto& p = fx::input_info(static_cast<fx::Input>(i)); p.name == name) return &p;
    for (int i = 0; i < fx::kOutputCount; ++i)
        if (const auto& p = fx::output_info(static_cast<fx::Output>(i)); p.name == name) return &p;
    return nullptr;
}

std::string port_words(std::string_view name) {
    const fx::PortInfo* p = port_by_name(name);
    return std::string(p != nullptr ? p->label : name);
}

std::string_view class_help(fx::EffectClass c) { return fx::class_info(c).help; }

std::string colour_word(const std::array<float, 3>& rgb) {
    const float r = std::clamp(rgb[0], 0.0f, 1.0f), g = std::clamp(rgb[1], 0.0f, 1.0f), b = std::clamp(rgb[2], 0.0f, 1.0f);
    const float hi = std::max({r, g, b}), lo = std::min({r, g, b});
    const float sat = hi > 0.0f ? (hi - lo) / hi : 0.0f;
    if (hi < 0.08f) return "black";
    if (sat < 0.25f) return hi > 0.6f ? "white" : "grey";
    float hue = 0.0f;  // degrees
    if (hi == r) hue = 60.0f * std::fmod((g - b) / (hi - lo) + 6.0f, 6.0f);
    else if (hi == g) hue = 60.0f * ((b - r) / (hi - lo) + 2.0f);
    else hue = 60.0f * ((r - g) / (hi - lo) + 4.0f);
    struct Band {
        float below;
        const char* name;
    };
    static constexpr Band kBands[] = {{15, "red"},   {45, "orange"},  {70, "yellow"}, {165, "green"}, {200, "cyan"},
                                      {255, "blue"}, {290, "purple"}, {340, "pink"},  {361, "red"}};
    const char* name = "red";
    for (const Band& band : kBands) {
        if (hue < band.below) {
            name = band.name;
            break;
        }
    }
    return (hi < 0.35f ? "dark " : "") + std::string(name);
}

std::string look_words(const evo::Descriptor& d, fx::EffectClass cls) {
    const evo::Snapshot& s = d.at.back();
    if (!d.finite || s.alive <= 0.0f || s.coverage < 0.002f) return "dark";
    const evo::MotionKind kind = evo::classify(d);
    const std::string young = colour_word(d.colour_by_age[0]), old = colour_word(d.colour_by_age[2]);
    const std::string colour = d.colour_change > 0.35f && young != old ? young + " to " + old : colour_word(s.colour);
    if (const std::string_view noun = fx::class_info(cls).noun; !noun.empty()) {
        static constexpr const char* kAdjective[evo::kMotionKindCount] = {"still", "straight", "bursting", "swirling",
                                                                          "arcing", "ring-shaped", "drifting"};
        return std::string(kAdjective[static_cast<int>(kind)]) + " " + colour + " " + std::string(noun);
    }
    static constexpr const char* kNoun[evo::kMotionKindCount] = {"glow", "jet", "burst", "swirl", "fountain", "ring", "drift"};
    const char* rise = kind == evo::MotionKind::Fountain ? "" : s.rise > 0.3f ? "rising " : s.rise < -0.3f ? "falling " : "";
    return rise + colour + " " + kNoun[static_cast<int>(kind)];
}

}  // namespace neatfx::app
