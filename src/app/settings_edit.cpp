/// The settings panel's commits (settings_edit.h).
#include "app/settings_edit.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "evo/genes.h"

namespace neatfx::app {

namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

/// Lower-case first letter of what follows "key: " in a validate_settings message.
std::string reason_of(const std::string& message) {
    const size_t colon = message.find(": ");
    std::string r = colon == std::string::npos ? message : message.substr(colon + 2);
    return r;
}

}  // namespace

std::vector<const fx::SettingField*> changed_fields(const fx::EffectSettings& before, const fx::EffectSettings& after,
                                                    fx::EffectClass cls, bool genes) {
    std::vector<const fx::SettingField*> out;
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (evo::is_gene(f) != genes || !f.applies_to(cls)) continue;
        const bool differ = f.type == fx::FieldType::Text ? before.*f.text != after.*f.text
                                                          : fx::field_value(before, f) != fx::field_value(after, f);
        if (differ) out.push_back(&f);
    }
    return out;
}

fx::EffectSettings with_fields(fx::EffectSettings base, const fx::EffectSettings& from,
                               const std::vector<const fx::SettingField*>& fields) {
    for (const fx::SettingField* f : fields) {
        if (f->type == fx::FieldType::Text) base.*f->text = from.*f->text;
        else fx::set_field_value(base, *f, fx::field_value(from, *f));
    }
    return base;
}

std::string designer_words(const std::string& message) {
    // Longest keys first, whole words only, so "shape_size.x" is not read as "shape".
    std::vector<const fx::SettingField*> fields;
    for (const fx::SettingField& f : fx::settings_schema()) fields.push_back(&f);
    std::sort(fields.begin(), fields.end(), [](auto* a, auto* b) { return a->key.size() > b->key.size(); });
    std::string out;
    for (size_t i = 0; i < message.size();) {
        bool replaced = false;
        if (i == 0 || !word_char(message[i - 1])) {
            for (const fx::SettingField* f : fields) {
                const size_t n = f->key.size();
                if (message.compare(i, n, f->key) == 0 && (i + n == message.size() || !word_char(message[i + n]))) {
                    out += f->label;
                    i += n;
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) out += message[i++];
    }
    return out;
}

std::string format_value(const fx::SettingField& f, double v) {
    if (f.type == fx::FieldType::Flag) return v != 0 ? "on" : "off";
    if (f.type == fx::FieldType::Choice) {
        const auto i = static_cast<size_t>(std::clamp(v, 0.0, double(f.choices.size() - 1)));
        return std::string(f.choices[i]);
    }
    const std::string fmt(f.format.empty() ? "%.3f" : f.format);
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt.c_str(), v);
    return buf;
}

std::string make_valid(fx::EffectSettings& s, fx::EffectClass cls) {
    const std::string problem = fx::validate_settings(s);
    if (problem.empty()) return "";
    const fx::EffectSettings before = s;
    s = fx::clamp_settings(s, cls);
    std::string out;
    const std::string why = designer_words(reason_of(problem));
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (f.type == fx::FieldType::Text || fx::field_value(before, f) == fx::field_value(s, f)) continue;
        if (!out.empty()) out += " ";
        out += std::string(f.label) + " is now " + format_value(f, fx::field_value(s, f));
        // The problem's own field gets its reason; one clamped to its range says so.
        if (problem.rfind(std::string(f.key) + ":", 0) == 0) out += ": it " + why;
        else out += " (its range is " + format_value(f, f.lo) + " to " + format_value(f, f.hi) + ")";
        out += ".";
    }
    return out.empty() ? designer_words(problem) : out;
}

}  // namespace neatfx::app
