/// The Gallery tab (gallery_panel.h).
#include "app/gallery_panel.h"

#include <chrono>
#include <cstdio>

#include <imgui.h>

#include "app/library_panel.h"
#include "app/style.h"
#include "io/effect_file.h"
#include "server/client.h"

namespace neatfx::app {

GalleryPage fetch_gallery_page(const std::string& server, gallery::Sort sort, int64_t offset, size_t limit) {
    GalleryPage page;
    page.server = server;
    page.sort = sort;
    page.offset = offset;
    // One more than a page: whether there is a next one.
    server::ListAnswer list = server::list(server, sort, limit + 1, offset);
    if (!list.ok()) {
        page.error = (list.status != 0 ? "HTTP " + std::to_string(list.status) + ": " : std::string()) + list.error;
        return page;
    }
    page.more = list.effects.size() > limit;
    if (page.more) list.effects.resize(limit);
    std::string unreachable;  // once the server stops answering, the rest are not asked for
    for (gallery::EffectRecord& r : list.effects) {
        GalleryEntry e;
        const server::FileAnswer file = unreachable.empty() ? server::fetch_file(server, r.id) : server::FileAnswer{};
        if (!unreachable.empty()) {
            e.error = unreachable;
        } else if (!file.ok()) {
            e.error = file.error;
            if (file.status == 0) unreachable = file.error;
        } else {
            try {
                e.effect = io::effect_from_text(file.bytes);  // the strict loader, as a file opened from disk
            } catch (const io::EffectFileError& err) {
                e.error = err.what();
            }
        }
        e.record = std::move(r);
        page.entries.push_back(std::move(e));
    }
    return page;
}

void GalleryPanel::fetch(const View& view, Actions& act) {
    if (job.valid()) return;
    if (server.empty()) {
        page = GalleryPage{};
        page->error = "type the gallery server's address (neatfx serve prints it), then Refresh";
        return;
    }
    if (server != view.prefs->gallery_server) {
        Preferences p = *view.prefs;
        p.gallery_server = server;
        act.set_preferences(p);
    }
    job = std::async(std::launch::async, fetch_gallery_page, server, sort, offset, kPageSize);
}

void GalleryPanel::Draw(const View& view, Actions& act, Thumbnails& thumbnails, Probe& probe) {
    if (!server_set) {
        server = view.prefs->gallery_server;
        server_set = true;
        list_first_look = !server.empty();
    }
    if (job.valid() && job.wait_for(std::chrono::seconds(0)) == std::future_status::ready) page = job.get();
    const bool loading = job.valid();

    char buf[kMaxGalleryField + 1];
    std::snprintf(buf, sizeof buf, "%s", server.c_str());
    ImGui::SetNextItemWidth(-70.0f);
    const bool enter = ImGui::InputTextWithHint("##gallery_server", "http://host:port", buf, sizeof buf,
                                                ImGuiInputTextFlags_AutoSelectAll | ImGuiInputTextFlags_EnterReturnsTrue);
    probe.rect("gallery/server", last_item_rect());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The gallery server (neatfx serve prints its address)");
    server = buf;
    // A malformed address is said under its field as it is typed, and is not asked for.
    const std::string address_problem = server.empty() ? "" : server::parse_server_address(server).error;
    ImGui::SameLine();
    ImGui::BeginDisabled(loading || !address_problem.empty());
    bool refresh = ImGui::Button("Refresh") || (enter && address_problem.empty());
    probe.rect("gallery/refresh", last_item_rect());
    ImGui::EndDisabled();
    if (!address_problem.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kColourError);
        ImGui::TextWrapped("%s", address_problem.c_str());
        ImGui::PopStyleColor();
    }
    probe.value("gallery/server_problem", address_problem);
    ImGui::BeginDisabled(loading);
    if (ImGui::RadioButton("Newest", sort == gallery::Sort::New) && sort != gallery::Sort::New) {
        sort = gallery::Sort::New;
        offset = 0;
        refresh = true;
    }
    probe.rect("gallery/newest", last_item_rect());
    ImGui::SameLine();
    if (ImGui::RadioButton("Top rated", sort == gallery::Sort::Top) && sort != gallery::Sort::Top) {
        sort = gallery::Sort::Top;
        offset = 0;
        refresh = true;
    }
    probe.rect("gallery/top", last_item_rect());
    ImGui::BeginDisabled(offset == 0);
    if (ImGui::SmallButton("< Previous")) {
        offset = offset > int64_t{kPageSize} ? offset - int64_t{kPageSize} : 0;
        refresh = true;
    }
    ImGui::EndDisabled();
    probe.rect("gallery/previous", last_item_rect());
    ImGui::SameLine();
    ImGui::BeginDisabled(!page || !page->more);
    if (ImGui::SmallButton("Next >")) {
        offset += int64_t{kPageSize};
        refresh = true;
    }
    ImGui::EndDisabled();
    probe.rect("gallery/next", last_item_rect());
    ImGui::EndDisabled();
    if (list_first_look && address_problem.empty()) refresh = true;
    list_first_look = false;
    if (refresh) fetch(view, act);

    probe.value("gallery/loading", job.valid());
    probe.value("gallery/offset", offset);
    probe.value("gallery/sort", sort == gallery::Sort::Top ? "top" : "new");
    probe.value("gallery/more", page && page->more);
    if (job.valid()) {
        ImGui::TextColored(kColourInfo, "Fetching the gallery's effects...");
    }
    if (!page) return;
    if (!page->error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kColourError);
        ImGui::TextWrapped("%s: %s", page->server.c_str(), page->error.c_str());
        ImGui::PopStyleColor();
        probe.value("gallery/error", page->error);
        return;
    }
    if (page->entries.empty()) {
        ImGui::TextDisabled("No effects on this page.");
    } else {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("Effects %lld to %lld. Click one to open it as a seed: it and eight variations.",
                           static_cast<long long>(page->offset + 1),
                           static_cast<long long>(page->offset + static_cast<int64_t>(page->entries.size())));
        ImGui::PopStyleColor();
    }
    nlohmann::json shown = nlohmann::json::array();
    for (size_t i = 0; i < page->entries.size(); ++i) {
        const GalleryEntry& e = page->entries[i];
        const gallery::EffectRecord& r = e.record;
        const unsigned tex = e.effect ? thumbnails.get(*e.effect) : 0;
        std::string detail = r.author + ", " + r.effect_class;
        if (r.ratings > 0) {
            char rated[48];
            std::snprintf(rated, sizeof rated, ", rated %.1f (%lld)", r.rating, static_cast<long long>(r.ratings));
            detail += rated;
        }
        if (!e.error.empty()) detail = "cannot be opened: " + e.error;
        ImGui::PushID(static_cast<int>(i));
        const std::string tip = r.title + " (" + r.id + ")" + (r.parents.empty() ? "" : ", branched from " + r.parents.front()) +
                                (e.effect ? "\nClick: open it as a seed (it and eight variations)" : "");
        const bool clicked = library_row("##gallery", tex, r.title, detail, tip.c_str(), probe, "gallery/rows/" + std::to_string(i));
        if (clicked && e.effect) act.open_gallery_seed(*e.effect, r.id, r.title);
        ImGui::PopID();
        shown.push_back({{"id", r.id}, {"title", r.title}, {"author", r.author}, {"class", r.effect_class},
                         {"parents", r.parents}, {"opened", e.effect.has_value()}, {"thumbnail", tex != 0}, {"error", e.error}});
    }
    probe.value("gallery/entries", shown);
}

}  // namespace neatfx::app
