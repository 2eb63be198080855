/// Drag-or-type number fields (number_field.h).
#include "app/number_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace neatfx::app {

namespace {

/// While text mode is this young and nothing was typed, a click in it (the second half of a
/// double-click) keeps the whole number selected, so typing still replaces it.
constexpr double kKeepSelectedSeconds = 0.6;
/// Frames text mode waits for the field to take the keyboard before giving up.
constexpr int kMaxWaitFrames = 4;

int keep_selected(ImGuiInputTextCallbackData* data) {
    auto* t = static_cast<NumberTyping*>(data->UserData);
    if (std::strcmp(data->Buf, t->initial) != 0) t->typed = true;
    if (!t->typed && ImGui::GetTime() - t->started < kKeepSelectedSeconds) data->SelectAll();
    return 0;
}

std::string number_text(double v, bool integer) {
    char buf[64];
    if (integer) std::snprintf(buf, sizeof buf, "%.0f", v);
    else std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

bool parse_number(const char* text, double* out) {
    while (*text == ' ') ++text;
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || !std::isfinite(v)) return false;
    *out = v;
    return true;
}

NumberResult number_field(NumberTyping& t, const char* label, double& value, double lo, double hi, double speed,
                          const char* format, bool integer) {
    NumberResult r;
    const ImGuiID id = ImGui::GetID(label);
    if (t.id == id) {
        if (t.focus) {
            ImGui::SetKeyboardFocusHere();
            t.focus = false;
        }
        const bool enter = ImGui::InputText(label, t.text, sizeof t.text,
                                            ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll |
                                                ImGuiInputTextFlags_CharsScientific | ImGuiInputTextFlags_CallbackAlways,
                                            keep_selected, &t);
        if (ImGui::IsItemActive()) t.seen_active = true;
        ++t.frames;
        const bool left = ImGui::IsItemDeactivated() || enter;
        if (left) {
            const bool cancelled = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
            double v = value;
            if (!cancelled && parse_number(t.text, &v)) {
                if (integer) v = std::round(v);
                const double clamped = std::clamp(v, lo, hi);
                if (clamped != v) {
                    r.note = number_text(v, integer) + (clamped < v ? " is above the most, " : " is below the least, ") +
                             number_text(clamped, integer) + ": set to " + number_text(clamped, integer);
                }
                r.changed = clamped != value;
                value = clamped;
                r.done = true;
            } else if (!cancelled) {
                r.note = std::string("\"") + t.text + "\" is not a number; it stays " + number_text(value, integer);
            }
            t.id = 0;
        } else if (!t.seen_active && t.frames > kMaxWaitFrames) {
            t.id = 0;  // the field never got the keyboard (the window lost focus): back to dragging
        }
        return r;
    }

    double v = value;
    const double step = speed;
    r.changed = ImGui::DragScalar(label, ImGuiDataType_Double, &v, static_cast<float>(step), &lo, &hi, format,
                                  ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoInput);
    if (r.changed) value = integer ? std::round(v) : v;
    if (ImGui::IsItemActivated()) {
        t.press_id = id;
        t.press_moved = false;
    }
    if (ImGui::IsItemActive() && (r.changed || ImGui::IsMouseDragging(ImGuiMouseButton_Left))) t.press_moved = true;
    if (ImGui::IsItemDeactivated() && t.press_id == id) {
        if (ImGui::IsItemDeactivatedAfterEdit() || t.press_moved) {
            r.done = true;
        } else {
            // A click that did not drag: type into it.
            t = NumberTyping{};
            t.id = id;
            t.focus = true;
            t.started = ImGui::GetTime();
            std::snprintf(t.text, sizeof t.text, "%s", number_text(value, integer).c_str());
            std::snprintf(t.initial, sizeof t.initial, "%s", t.text);
        }
        t.press_id = 0;
    }
    return r;
}

}  // namespace neatfx::app
