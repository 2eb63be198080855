// The gallery's pages (web/pages.h): plain HTML with one stylesheet, no script but the preview's.
#include "web/pages.h"

#include <cstdio>
#include <ctime>

#include "web/html.h"

namespace neatfx::web {

namespace {

std::string asset_url(std::string_view prefix, std::string_view name) { return std::string(prefix) + std::string(name); }

std::string document(std::string_view title, std::string_view prefix, const std::string& body) {
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
           "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
           escape_html(title) + "</title>\n<link rel=\"stylesheet\" href=\"" + asset_url(prefix, "style.css") +
           "\">\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

std::string effect_url(const gallery::EffectRecord& r, std::string_view what) {
    return "/effects/" + checked_id(r.id, what);
}

std::string gif_url(const std::string& id) { return "/api/effects/" + id + "/preview.gif"; }

std::string shown_title(const gallery::EffectRecord& r) {
    return escape_html(r.title.empty() ? "untitled" : r.title);
}

std::string rating_text(const gallery::EffectRecord& r) {
    if (r.ratings <= 0) return "unrated";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f of 5 (%lld rating%s)", r.rating, static_cast<long long>(r.ratings),
                  r.ratings == 1 ? "" : "s");
    return buf;
}

std::string date_text(int64_t created) {
    const std::time_t t = static_cast<std::time_t>(created);
    std::tm tm{};
    if (gmtime_r(&t, &tm) == nullptr) return "";
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
    return buf;
}

/// "Title by Author": a link to the effect's page.
std::string effect_link(const gallery::EffectRecord& r, std::string_view what) {
    return "<a href=\"" + effect_url(r, what) + "\">" + shown_title(r) + "</a> by " + escape_html(r.author);
}

/// A file name for the download: the title's letters and digits, then the id.
std::string download_name(const gallery::EffectRecord& r) {
    std::string slug;
    for (const char c : r.title) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        if (keep) slug += c;
        else if (!slug.empty() && slug.back() != '-') slug += '-';
        if (slug.size() >= 40) break;
    }
    while (!slug.empty() && slug.back() == '-') slug.pop_back();
    return (slug.empty() ? "effect" : slug) + "-" + r.id + ".neatfx";
}

/// The canvas, its data and the runtime; or, unsupported, the reason and `fallback` (may be "").
std::string preview_block(const Preview& p, std::string_view prefix, const std::string& fallback_gif) {
    if (!p.unsupported.empty()) {
        std::string s = "<figure class=\"preview\">\n<p class=\"preview-note\">No live preview: " +
                        escape_html(p.unsupported) + ".</p>\n";
        if (!fallback_gif.empty())
            s += "<img src=\"" + fallback_gif + "\" alt=\"rendered preview\" width=\"256\" height=\"256\">\n";
        return s + "</figure>\n";
    }
    // The data is JSON of numbers and generated code only; "</" is still broken up so nothing in it
    // can end the script element.
    std::string data;
    for (size_t i = 0; i < p.data_json.size(); ++i) {
        data += p.data_json[i];
        if (p.data_json[i] == '<' && i + 1 < p.data_json.size() && p.data_json[i + 1] == '/') data += "\\";
    }
    return "<figure class=\"preview\">\n<canvas id=\"nfx-preview\" class=\"nfx-preview\" width=\"" +
           std::to_string(p.width) + "\" height=\"" + std::to_string(p.height) +
           "\" data-preview=\"nfx-preview-data\" data-glow=\"" + asset_url(prefix, "glow.png") +
           "\"></canvas>\n<script type=\"application/json\" id=\"nfx-preview-data\">" + data +
           "</script>\n<figcaption>Live preview (WebGL 2), simulated in this page.</figcaption>\n</figure>\n"
           "<script src=\"" + asset_url(prefix, "mesh.js") + "\"></script>\n<script src=\"" +
           asset_url(prefix, "preview.js") + "\"></script>\n";
}

}  // namespace

std::string gallery_page(std::span<const gallery::EffectRecord> items, const GalleryQuery& q, bool has_more) {
    if (q.sort != "new" && q.sort != "top") throw PageError("sort: \"" + escape_html(q.sort) + "\" is not new or top");
    if (q.offset < 0 || q.limit < 1 || q.limit > 100) throw PageError("offset or limit out of range");
    auto page_link = [&](std::string_view sort, int64_t offset) {
        return "/?sort=" + std::string(sort) + "&amp;offset=" + std::to_string(offset) + "&amp;limit=" +
               std::to_string(q.limit);
    };
    std::string b = "<header><h1>neatfx gallery</h1>\n<nav class=\"sort\">";
    for (const std::string_view s : {"new", "top"}) {
        const bool on = s == q.sort;
        b += std::string(" <a href=\"") + page_link(s, 0) + "\"" + (on ? " aria-current=\"page\"" : "") + ">" +
             (s == "new" ? "Newest" : "Top rated") + "</a>";
    }
    b += "</nav></header>\n<ul class=\"gallery\">\n";
    for (const gallery::EffectRecord& r : items) {
        const std::string url = effect_url(r, "gallery");
        b += "<li><a href=\"" + url + "\"><img src=\"" + gif_url(r.id) + "\" alt=\"" + shown_title(r) +
             "\" width=\"160\" height=\"160\" loading=\"lazy\"><span class=\"title\">" + shown_title(r) +
             "</span></a><span class=\"author\">by " + escape_html(r.author) + "</span><span class=\"class\">" +
             escape_html(r.effect_class) + "</span><span class=\"rating\">" + rating_text(r) + "</span></li>\n";
    }
    if (items.empty()) b += "<li class=\"empty\">Nothing published here yet.</li>\n";
    b += "</ul>\n<nav class=\"pages\">";
    if (q.offset > 0) b += "<a rel=\"prev\" href=\"" + page_link(q.sort, q.offset > q.limit ? q.offset - q.limit : 0) + "\">Previous</a> ";
    if (has_more) b += "<a rel=\"next\" href=\"" + page_link(q.sort, q.offset + q.limit) + "\">Next</a>";
    b += "</nav>\n";
    return document("neatfx gallery", kAssetPrefix, b);
}

std::string effect_page(const gallery::EffectRecord& e, std::span<const gallery::EffectRecord> ancestors,
                        std::span<const gallery::EffectRecord> children, const Preview& preview) {
    const std::string& id = checked_id(e.id, "effect");
    std::string b = "<header><nav><a href=\"/\">neatfx gallery</a></nav>\n<h1>" + shown_title(e) +
                    "</h1>\n<p class=\"byline\">by <span class=\"author\">" + escape_html(e.author) +
                    "</span> · <span class=\"class\">" + escape_html(e.effect_class) + "</span> · " +
                    date_text(e.created) + " · <span class=\"rating\">" + rating_text(e) + "</span></p></header>\n";
    b += preview_block(preview, kAssetPrefix, gif_url(id));
    b += "<p><a class=\"branch\" href=\"/api/effects/" + id + "\" download=\"" + escape_html(download_name(e)) +
         "\">Branch in neatfx</a> (open the file in the editor as a seed; the lineage goes on)</p>\n";
    if (!e.parents.empty()) {
        b += "<section class=\"parents\"><h2>Branched from</h2>\n<ul>\n";
        for (const std::string& p : e.parents) {
            const gallery::EffectRecord* known = nullptr;
            for (const gallery::EffectRecord& a : ancestors)
                if (a.id == p) known = &a;
            b += "<li>" + (known ? effect_link(*known, "parent")
                                 : "<a href=\"/effects/" + checked_id(p, "parent") + "\">" + p + "</a>") + "</li>\n";
        }
        b += "</ul></section>\n";
    }
    b += "<section class=\"lineage\"><h2>Lineage</h2>\n<ol>\n";
    for (const gallery::EffectRecord& a : ancestors) b += "<li>" + effect_link(a, "lineage") + "</li>\n";
    b += "<li aria-current=\"page\">" + shown_title(e) + " by " + escape_html(e.author) + "</li>\n</ol></section>\n";
    b += "<section class=\"children\"><h2>Branches</h2>\n";
    if (children.empty()) b += "<p>No one has branched from this effect yet.</p>\n";
    else {
        b += "<ul>\n";
        for (const gallery::EffectRecord& c : children) b += "<li>" + effect_link(c, "children") + "</li>\n";
        b += "</ul>\n";
    }
    b += "</section>\n";
    return document(e.title.empty() ? "untitled" : e.title, kAssetPrefix, b);
}

std::string standalone_page(std::string_view title, const Preview& preview) {
    if (!preview.unsupported.empty()) throw PageError(preview.unsupported);
    const std::string b = "<header><h1>" + escape_html(title) + "</h1></header>\n" + preview_block(preview, "", "");
    return document(title, "", b);
}

}  // namespace neatfx::web
