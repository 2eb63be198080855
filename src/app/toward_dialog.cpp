// The Evolve toward dialog and the status bar's search progress (toward_dialog.h).
#include "app/toward_dialog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/style.h"

namespace neatfx::app {

namespace {

/// "Gen 4 (from 3), candidate 2 \"campfire\"": a star as the list names it.
std::string star_label(const iec::Session& session, const iec::Favourite& f) {
    std::string s = session.label(f.generation) + ", candidate " + std::to_string(f.slot + 1);
    if (!f.name.empty()) s += " \"" + f.name + "\"";
    return s;
}

}  // namespace

void TowardDialog::Request(const iec::Session& session, const View& view, Actions& act) {
    if (view.toward_job) return act.error("a search is running: wait for it or cancel it (status bar)");
    using K = TowardTarget::Kind;
    kind = view.target_slot >= 0 ? K::Candidate : !session.favourites().empty() ? K::Star : K::File;
    star = std::clamp(star, 0, std::max(0, static_cast<int>(session.favourites().size()) - 1));
    if (path[0] == '\0') std::snprintf(path, sizeof path, "%s/", view.effects_folder.string().c_str());
    open = true;
}

void TowardDialog::Draw(const iec::Session& session, const View& view, Actions& act, Probe& probe) {
    if (open) ImGui::OpenPopup("Evolve toward");
    open = false;
    if (!ImGui::BeginPopupModal("Evolve toward", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
        return;
    using K = TowardTarget::Kind;
    const auto favs = session.favourites();
    ImGui::TextUnformatted("Search for nine effects close to a reference, in the background.");
    ImGui::TextDisabled("They come in as a new generation (Ctrl+Z goes back); breed from there.");
    ImGui::Separator();
    auto choice = [&](const char* label, K k, bool enabled, const char* id) {
        ImGui::BeginDisabled(!enabled);
        if (ImGui::RadioButton(label, kind == k)) kind = k;
        ImGui::EndDisabled();
        probe.rect(std::string("toward_dialog/") + id, last_item_rect());
    };
    const std::string selected = view.target_slot >= 0 ? "The selected candidate (" + std::to_string(view.target_slot + 1) + ")"
                                                       : std::string("The selected candidate (none selected)");
    choice(selected.c_str(), K::Candidate, view.target_slot >= 0, "candidate");
    choice(favs.empty() ? "A star (none yet)" : "A star", K::Star, !favs.empty(), "star");
    if (kind == K::Star && !favs.empty()) {
        star = std::clamp(star, 0, static_cast<int>(favs.size()) - 1);
        ImGui::SetNextItemWidth(420.0f);
        if (ImGui::BeginCombo("##toward_star", star_label(session, favs[static_cast<size_t>(star)]).c_str())) {
            for (int k = 0; k < static_cast<int>(favs.size()); ++k) {
                if (ImGui::Selectable(star_label(session, favs[static_cast<size_t>(k)]).c_str(), k == star)) star = k;
            }
            ImGui::EndCombo();
        }
    }
    choice("A file: an effect (.neatfx) or a clip (.gif, a flipbook .png, a folder of .png)", K::File, true, "file");
    if (kind == K::File) {
        ImGui::SetNextItemWidth(420.0f);
        ImGui::InputText("Path##toward", path, sizeof path, ImGuiInputTextFlags_AutoSelectAll);
        probe.rect("toward_dialog/path", last_item_rect());
        // A clip filmed from another side is judged from that side (neatfx evolve-to --camera).
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted("A clip's camera:");
        ImGui::SameLine();
        if (ImGui::RadioButton("framed automatically", !typed_camera)) typed_camera = false;
        probe.rect("toward_dialog/camera_auto", last_item_rect());
        ImGui::SameLine();
        if (ImGui::RadioButton("filmed from", typed_camera)) typed_camera = true;
        probe.rect("toward_dialog/camera_typed", last_item_rect());
        ImGui::BeginDisabled(!typed_camera);
        ImGui::SetNextItemWidth(160.0f);
        ImGui::InputTextWithHint("##toward_camera", "120,50,30", camera, sizeof camera, ImGuiInputTextFlags_AutoSelectAll);
        probe.rect("toward_dialog/camera_text", last_item_rect());
        ImGui::SameLine();
        ImGui::TextUnformatted("yaw, pitch, distance (degrees, degrees, units)");
        ImGui::EndDisabled();
        ImGui::TextDisabled("as neatfx render --camera takes it; for clips only (an effect is judged by what it does)");
        probe.value("toward_dialog/camera", typed_camera ? std::string(camera) : std::string("framed"));
    }
    ImGui::Separator();
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Time:");
    for (const int s : kTowardBudgets) {
        ImGui::SameLine();
        const std::string label = std::to_string(s) + " s";
        if (ImGui::RadioButton(label.c_str(), seconds == s)) seconds = s;
        probe.rect("toward_dialog/budget_" + std::to_string(s), last_item_rect());
    }
    const bool ready = kind == K::Candidate ? view.target_slot >= 0
                       : kind == K::Star    ? !favs.empty()
                                            : path[0] != '\0' && (!typed_camera || camera[0] != '\0');
    ImGui::BeginDisabled(!ready);
    const bool go = ImGui::Button("Start");
    ImGui::EndDisabled();
    probe.rect("toward_dialog/start", last_item_rect());
    ImGui::SameLine();
    if (ImGui::Button("Cancel##toward_dialog") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
        ImGui::CloseCurrentPopup();
    probe.value("toward_dialog/kind", kind == K::Candidate ? "candidate" : kind == K::Star ? "star" : "file");
    probe.value("toward_dialog/seconds", seconds);
    if (go && ready) {
        TowardTarget t;
        t.kind = kind;
        if (kind == K::Candidate) t.generation = session.current(), t.slot = view.target_slot;
        if (kind == K::Star) t.generation = favs[static_cast<size_t>(star)].generation, t.slot = favs[static_cast<size_t>(star)].slot;
        if (kind == K::File) t.file = path, t.camera = typed_camera ? camera : "";
        act.start_evolve_toward(t, seconds);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void TowardDialog::DrawProgress(const View& view, Actions& act, Probe& probe) {
    const search::BackgroundSearch& job = *view.toward_job;
    ImGui::TextColored(kColourInfo, "Evolving toward %s", view.toward_name.c_str());
    ImGui::SameLine();
    char text[96];
    const double best = job.best();
    if (job.cancelling()) std::snprintf(text, sizeof text, "cancelling...");
    else if (job.evaluations() == 0) std::snprintf(text, sizeof text, "starting...");
    else if (std::isfinite(best)) std::snprintf(text, sizeof text, "%zu tried, closest %.3f", job.evaluations(), best);
    else std::snprintf(text, sizeof text, "%zu tried", job.evaluations());
    ImGui::ProgressBar(static_cast<float>(job.fraction()),
                       ImVec2(std::clamp(ImGui::GetContentRegionAvail().x * 0.35f, 160.0f, 380.0f), 0), text);
    probe.rect("toward/bar", last_item_rect());
    ImGui::SameLine();
    ImGui::BeginDisabled(job.cancelling());
    if (ImGui::Button("Cancel##toward")) act.cancel_evolve_toward();
    ImGui::EndDisabled();
    probe.rect("toward/cancel_button", last_item_rect());
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("stop the search; nothing changes");
}

}  // namespace neatfx::app
