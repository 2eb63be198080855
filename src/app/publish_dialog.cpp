/// The Publish dialog (publish_dialog.h).
#include "app/publish_dialog.h"

#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/style.h"
#include "server/client.h"

namespace neatfx::app {

LineageParents session_lineage(const iec::Session& session) {
    LineageParents out;
    for (int g = 0; g < session.generation_count(); ++g) {
        for (const evo::EffectAsset& c : session.generation(g).candidates) {
            if (!c.lineage.id.empty()) out.emplace(c.lineage.id, c.lineage.parents);
        }
    }
    return out;
}

void PublishDialog::Request(const iec::Session& session, const View& view, Actions& act) {
    if (view.target_slot < 0) return act.error("select a candidate to publish (click it), or zoom into one");
    const evo::EffectAsset& c = session.candidate(view.target_slot);
    if (slot != view.target_slot || title[0] == '\0') {
        const std::string name = !c.metadata.name.empty() ? c.metadata.name : view.target_look;
        std::snprintf(title, sizeof title, "%s", name.c_str());
    }
    slot = view.target_slot;
    if (server[0] == '\0') std::snprintf(server, sizeof server, "%s", view.prefs->gallery_server.c_str());
    if (token[0] == '\0') std::snprintf(token, sizeof token, "%s", view.prefs->gallery_token.c_str());
    const std::string parent = nearest_gallery_ancestor(c.lineage.id, session_lineage(session), session.gallery_ids());
    std::snprintf(branch_of, sizeof branch_of, "%s", parent.c_str());
    failed.clear();
    waiting_for = 0;
    open = true;
}

void PublishDialog::Draw(const View& view, Actions& act, Probe& probe) {
    if (open) ImGui::OpenPopup("Publish");
    open = false;
    if (!ImGui::BeginPopupModal("Publish", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
        return;
    if (waiting_for > 0 && view.publish_count >= waiting_for) {  // the answer came
        waiting_for = 0;
        failed = view.publish_error;
        if (failed.empty()) {
            ImGui::CloseCurrentPopup();
            ImGui::EndPopup();
            return;
        }
    }
    ImGui::Text("Candidate %d to a gallery server (neatfx serve):", slot + 1);
    const ImGuiInputTextFlags f = ImGuiInputTextFlags_AutoSelectAll;
    // No field takes the keyboard on its own: a click in one selects its text, so typing replaces it.
    ImGui::SetNextItemWidth(420.0f);
    ImGui::InputText("Title", title, sizeof title, f);
    probe.rect("publish_dialog/title", last_item_rect());
    ImGui::SetNextItemWidth(420.0f);
    ImGui::InputTextWithHint("Server", "http://host:port", server, sizeof server, f);
    probe.rect("publish_dialog/server", last_item_rect());
    // A malformed address is said under its field as it is typed, and cannot be published to.
    const server::ServerAddress address = server::parse_server_address(server);
    const std::string address_problem = server[0] != '\0' ? address.error : "";
    if (!address_problem.empty()) ImGui::TextColored(kColourError, "%s", address_problem.c_str());
    probe.value("publish_dialog/server_problem", address_problem);
    ImGui::SetNextItemWidth(420.0f);
    ImGui::InputTextWithHint("Token", "neatfx serve --add-user NAME prints one", token, sizeof token,
                             f | ImGuiInputTextFlags_Password);
    probe.rect("publish_dialog/token", last_item_rect());
    ImGui::SetNextItemWidth(200.0f);
    ImGui::InputTextWithHint("Branch of", "none: a new root", branch_of, sizeof branch_of, f | ImGuiInputTextFlags_CharsHexadecimal);
    probe.rect("publish_dialog/branch_of", last_item_rect());
    ImGui::SameLine();
    if (ImGui::SmallButton("Clear")) branch_of[0] = '\0';
    probe.rect("publish_dialog/clear_branch", last_item_rect());
    ImGui::TextDisabled(branch_of[0] != '\0' ? "Its lineage on the gallery goes on from that effect."
                                             : "No gallery effect it descends from: it starts a lineage of its own.");
    ImGui::TextDisabled("The server and token are kept in the preferences file (mode 0600).");
    const bool ready = title[0] != '\0' && !address.url.empty() && token[0] != '\0' && slot >= 0;
    const bool can_publish = ready && !view.publishing && waiting_for == 0;
    probe.value("publish_dialog/can_publish", can_publish);
    ImGui::BeginDisabled(!can_publish);
    const bool go = ImGui::Button("Publish");
    ImGui::EndDisabled();
    probe.rect("publish_dialog/publish", last_item_rect());
    ImGui::SameLine();
    if (ImGui::Button(waiting_for > 0 ? "Close (it goes on)" : "Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        waiting_for = 0;
        ImGui::CloseCurrentPopup();
    }
    if (waiting_for > 0) ImGui::TextColored(kColourInfo, "Publishing...");
    else if (!failed.empty()) ImGui::TextColored(kColourError, "%s", failed.c_str());
    if (go) {
        failed.clear();
        waiting_for = view.publish_count + 1;
        act.start_publish(slot, {title, server, token, branch_of});
    }
    probe.value("publish_dialog/slot", slot);
    probe.value("publish_dialog/title_text", title);
    probe.value("publish_dialog/server_text", server);
    probe.value("publish_dialog/branch_of_text", branch_of);
    probe.value("publish_dialog/token_set", token[0] != '\0');
    probe.value("publish_dialog/waiting", waiting_for > 0);
    probe.value("publish_dialog/failed", failed);
    ImGui::EndPopup();
}

}  // namespace neatfx::app
