// The gallery's pages (web/): stored text is escaped in text and in attributes, the lineage reads
// oldest first and ends at the effect, children and the Branch download are linked, invalid ids
// are refused, the assets are a fixed set, and the preview's data holds neatfx render's camera and
// the generated shaders.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fx/system.h"
#include "io/effect_file.h"
#include "neat/genome.h"
#include "neat/random.h"
#include "render/framing.h"
#include "render/geometry.h"
#include "render/renderer.h"
#include "shader/generate.h"
#include "tests/fx/minimal_effect.h"
#include "web/assets.h"
#include "web/html.h"
#include "web/pages.h"
#include "web/preview.h"

namespace neatfx::web {
namespace {

using gallery::EffectRecord;

const std::filesystem::path kSource = NEATFX_SOURCE_DIR;
const std::string kHostile = "<script>alert(\"x\")</script> & 'quotes'";
const std::string kHostileEscaped = "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;quotes&#39;";

EffectRecord record(const std::string& id, const std::string& title, const std::string& author = "ana") {
    return EffectRecord{id, title, author, "generic", {}, 1700000000, 0, 0};
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

/// A preview that is not there, for pages whose preview does not matter.
Preview no_preview() {
    return Preview{"", "webgl: recurrent connections (per-particle network state) cannot be generated", 0, 0};
}

/// A generic effect whose first output feeds itself back (network state per particle, which no
/// generated code holds).
fx::CheckedEffect recurrent_effect(Rng& rng) {
    fx::Effect e = fixtures::minimal_effect(fx::EffectClass::Generic, rng).edit();
    neat::NodeId out = 0;
    for (const neat::NodeGene& n : e.genome.nodes)
        if (n.kind == neat::NodeKind::Output) out = n.id;
    neat::Innovation next = 0;
    for (const neat::ConnectionGene& c : e.genome.connections) next = std::max(next, c.innovation + 1);
    e.genome.connections.push_back({next, out, out, 0.5, true});
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

TEST(WebHtml, EscapesEverythingThatCouldBecomeMarkup) {
    EXPECT_EQ(escape_html(kHostile), kHostileEscaped);
    EXPECT_EQ(escape_html("plain words, ünïcode"), "plain words, ünïcode");
    EXPECT_EQ(escape_html("&amp;"), "&amp;amp;");  // text, not markup: escaped again
}

TEST(WebHtml, IdsAreSixteenLowerCaseHexDigits) {
    EXPECT_TRUE(valid_id("0123456789abcdef"));
    EXPECT_FALSE(valid_id("0123456789ABCDEF"));
    EXPECT_FALSE(valid_id("0123456789abcde"));
    EXPECT_FALSE(valid_id("0123456789abcdef0"));
    EXPECT_FALSE(valid_id("../../etc/passwd"));
    EXPECT_FALSE(valid_id("0123456789abcde/"));
    EXPECT_FALSE(valid_id(std::string("0123456789abcde\0", 16)));
    EXPECT_FALSE(valid_id(""));
}

TEST(WebPages, TheGalleryEscapesTitlesAndAuthorsInTextAndAttributes) {
    const std::vector<EffectRecord> items{record("00000000000000a1", kHostile, kHostile),
                                          record("00000000000000b2", "Fire & \"ice\"", "bo")};
    const std::string page = gallery_page(items, {}, false);
    EXPECT_EQ(page.find("<script>alert"), std::string::npos);
    EXPECT_EQ(page.find("'quotes'"), std::string::npos);
    // The title twice (the image's alt attribute and the text) and the author once.
    EXPECT_EQ(count(page, kHostileEscaped), 3u);
    EXPECT_NE(page.find("alt=\"" + kHostileEscaped + "\""), std::string::npos);
    EXPECT_NE(page.find("Fire &amp; &quot;ice&quot;"), std::string::npos);
    EXPECT_NE(page.find("<a href=\"/effects/00000000000000a1\"><img src=\"/api/effects/00000000000000a1/preview.gif\""),
              std::string::npos);
    EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(page.find("</html>"), std::string::npos);
}

TEST(WebPages, TheGalleryLinksItsSortsAndPages) {
    const std::vector<EffectRecord> items{record("00000000000000a1", "a")};
    GalleryQuery q;
    q.sort = "top";
    q.offset = 48;
    q.limit = 24;
    const std::string page = gallery_page(items, q, true);
    EXPECT_NE(page.find("href=\"/?sort=new&amp;offset=0&amp;limit=24\">Newest"), std::string::npos);
    EXPECT_NE(page.find("href=\"/?sort=top&amp;offset=0&amp;limit=24\" aria-current=\"page\">Top rated"), std::string::npos);
    EXPECT_NE(page.find("rel=\"prev\" href=\"/?sort=top&amp;offset=24&amp;limit=24\""), std::string::npos);
    EXPECT_NE(page.find("rel=\"next\" href=\"/?sort=top&amp;offset=72&amp;limit=24\""), std::string::npos);
    const std::string first = gallery_page(items, GalleryQuery{}, false);
    EXPECT_EQ(first.find("rel=\"prev\""), std::string::npos);
    EXPECT_EQ(first.find("rel=\"next\""), std::string::npos);
    EXPECT_NE(gallery_page({}, GalleryQuery{}, false).find("Nothing published here yet."), std::string::npos);
}

TEST(WebPages, TheGalleryShowsClassAndRating) {
    EffectRecord r = record("00000000000000a1", "a");
    r.effect_class = "beam";
    r.rating = 4.25;
    r.ratings = 3;
    const std::string page = gallery_page(std::vector<EffectRecord>{r, record("00000000000000b2", "b")}, {}, false);
    EXPECT_NE(page.find("<span class=\"class\">beam</span>"), std::string::npos);
    EXPECT_NE(page.find("4.2 of 5 (3 ratings)"), std::string::npos);
    EXPECT_NE(page.find(">unrated<"), std::string::npos);
}

TEST(WebPages, TheLineageReadsOldestFirstAndEndsAtTheEffect) {
    const EffectRecord a = record("00000000000000a1", "First"), b = record("00000000000000b2", "Second");
    EffectRecord self = record("00000000000000c3", "Third <b>");
    self.parents = {b.id};
    const std::vector<EffectRecord> ancestors{a, b};
    const std::vector<EffectRecord> children{record("00000000000000d4", "Child & one", "di"),
                                             record("00000000000000e5", "Child two", "ed")};
    const std::string page = effect_page(self, ancestors, children, no_preview());
    const size_t lineage = page.find("<section class=\"lineage\">");
    ASSERT_NE(lineage, std::string::npos);
    const size_t pa = page.find("<li><a href=\"/effects/00000000000000a1\">First</a>", lineage);
    const size_t pb = page.find("<li><a href=\"/effects/00000000000000b2\">Second</a>", lineage);
    const size_t pc = page.find("<li aria-current=\"page\">Third &lt;b&gt; by ana</li>", lineage);
    ASSERT_NE(pa, std::string::npos);
    ASSERT_NE(pb, std::string::npos);
    ASSERT_NE(pc, std::string::npos);
    EXPECT_LT(pa, pb);
    EXPECT_LT(pb, pc);
    EXPECT_LT(pc, page.find("</ol>", lineage));
    // The parent, by name, and the children.
    const size_t parents = page.find("<section class=\"parents\">");
    ASSERT_NE(parents, std::string::npos);
    EXPECT_NE(page.find("<li><a href=\"/effects/00000000000000b2\">Second</a> by ana</li>", parents), std::string::npos);
    const size_t kids = page.find("<section class=\"children\">");
    ASSERT_NE(kids, std::string::npos);
    EXPECT_NE(page.find("<a href=\"/effects/00000000000000d4\">Child &amp; one</a> by di", kids), std::string::npos);
    EXPECT_NE(page.find("<a href=\"/effects/00000000000000e5\">Child two</a> by ed", kids), std::string::npos);
    EXPECT_EQ(page.find("<b>"), std::string::npos);
    EXPECT_NE(page.find("<title>Third &lt;b&gt;</title>"), std::string::npos);
    // Without children the page says so.
    EXPECT_NE(effect_page(self, ancestors, {}, no_preview()).find("No one has branched"), std::string::npos);
}

TEST(WebPages, BranchDownloadsTheFileUnderASafeName) {
    EffectRecord self = record("00000000000000c3", "Blue \"fire\" / <x>", kHostile);
    const std::string page = effect_page(self, {}, {}, no_preview());
    EXPECT_NE(page.find("<a class=\"branch\" href=\"/api/effects/00000000000000c3\" "
                        "download=\"Blue-fire-x-00000000000000c3.neatfx\">Branch in neatfx</a>"),
              std::string::npos);
    EXPECT_NE(page.find(kHostileEscaped), std::string::npos);
    EXPECT_EQ(page.find("<script>alert"), std::string::npos);
    EXPECT_NE(effect_page(record("00000000000000c3", "<>"), {}, {}, no_preview()).find("download=\"effect-00000000000000c3.neatfx\""),
              std::string::npos);
}

TEST(WebPages, InvalidIdsAreRefusedAnywhere) {
    const EffectRecord good = record("00000000000000a1", "ok");
    const EffectRecord bad = record("../../etc/passwd", "bad");
    EXPECT_THROW((void)effect_page(bad, {}, {}, no_preview()), PageError);
    EXPECT_THROW((void)effect_page(good, std::vector<EffectRecord>{bad}, {}, no_preview()), PageError);
    EXPECT_THROW((void)effect_page(good, {}, std::vector<EffectRecord>{bad}, no_preview()), PageError);
    EffectRecord with_bad_parent = good;
    with_bad_parent.parents = {"\"><script>"};
    EXPECT_THROW((void)effect_page(with_bad_parent, {}, {}, no_preview()), PageError);
    EXPECT_THROW((void)gallery_page(std::vector<EffectRecord>{good, bad}, {}, false), PageError);
    try {
        (void)gallery_page(std::vector<EffectRecord>{record("<script>", "x")}, {}, false);
        FAIL() << "no error";
    } catch (const PageError& e) {
        EXPECT_STREQ(e.what(), "gallery: \"&lt;script&gt;\" is not a gallery id (16 lower-case hex digits)");
    }
    GalleryQuery q;
    q.sort = "<old>";
    EXPECT_THROW((void)gallery_page({}, q, false), PageError);
    q = {};
    q.limit = 0;
    EXPECT_THROW((void)gallery_page({}, q, false), PageError);
    q = {};
    q.offset = -1;
    EXPECT_THROW((void)gallery_page({}, q, false), PageError);
}

TEST(WebPages, AnEffectWebGlCannotShowGetsTheReasonAndTheServersGif) {
    const std::string page = effect_page(record("00000000000000c3", "recurrent"), {}, {}, no_preview());
    EXPECT_NE(page.find("No live preview: webgl: recurrent connections"), std::string::npos);
    EXPECT_NE(page.find("<img src=\"/api/effects/00000000000000c3/preview.gif\""), std::string::npos);
    EXPECT_EQ(page.find("<canvas"), std::string::npos);
    EXPECT_EQ(page.find("preview.js"), std::string::npos);
    EXPECT_EQ(page.find("mesh.js"), std::string::npos);
    EXPECT_THROW((void)standalone_page("recurrent", no_preview()), PageError);
}

TEST(WebPages, ThePreviewDataCannotEndItsScriptElement) {
    const Preview p{"{\"x\":\"</script><script>alert(1)</script>\"}", "", 64, 64};
    const std::string page = effect_page(record("00000000000000c3", "x"), {}, {}, p);
    EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
    EXPECT_NE(page.find("{\"x\":\"<\\/script><script>alert(1)<\\/script>\"}</script>"), std::string::npos);
    EXPECT_NE(page.find("<canvas id=\"nfx-preview\" class=\"nfx-preview\" width=\"64\" height=\"64\""), std::string::npos);
    // The beams' and planes' geometry first: the runtime calls it.
    EXPECT_NE(page.find("<script src=\"/assets/mesh.js\"></script>\n<script src=\"/assets/preview.js\"></script>"),
              std::string::npos);
    EXPECT_NE(page.find("data-glow=\"/assets/glow.png\""), std::string::npos);
    // The standalone page loads the same assets from beside itself.
    const std::string alone = standalone_page("x & y", p);
    EXPECT_NE(alone.find("<script src=\"mesh.js\"></script>\n<script src=\"preview.js\"></script>"), std::string::npos);
    EXPECT_NE(alone.find("<h1>x &amp; y</h1>"), std::string::npos);
}

TEST(WebAssets, OnlyTheFixedNamesAndTheFilesThemselves) {
    auto read = [](const std::filesystem::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    };
    const auto js = asset("preview.js");
    ASSERT_TRUE(js.has_value());
    EXPECT_EQ(js->content_type, "text/javascript; charset=utf-8");
    EXPECT_EQ(std::string(js->bytes), read(kSource / "src/web/preview.js"));  // embedded at build time
    const auto mesh = asset("mesh.js");
    ASSERT_TRUE(mesh.has_value());
    EXPECT_EQ(mesh->content_type, "text/javascript; charset=utf-8");
    EXPECT_EQ(std::string(mesh->bytes), read(kSource / "src/web/mesh.js"));
    const auto css = asset("style.css");
    ASSERT_TRUE(css.has_value());
    EXPECT_EQ(std::string(css->bytes), read(kSource / "src/web/style.css"));
    const auto glow = asset("glow.png");
    ASSERT_TRUE(glow.has_value());
    EXPECT_EQ(glow->content_type, "image/png");
    EXPECT_EQ(glow->bytes.substr(0, 8), std::string_view("\x89PNG\r\n\x1a\n", 8));
    for (const char* name : {"", "index.html", "../preview.js", "preview.js/", "PREVIEW.JS", "/preview.js", "record.h"})
        EXPECT_FALSE(asset(name).has_value()) << name;
    EXPECT_EQ(asset_names().size(), 4u);
}

TEST(WebPreview, TheDataHoldsNeatfxRendersCameraAndTheGeneratedShaders) {
    const fx::CheckedEffect e = io::load_effect(kSource / "tests/shader/effects/evolved.neatfx").effect;
    PreviewOptions o;
    o.width = 320;
    o.height = 200;
    o.seed = 3;
    const Preview p = make_preview(e, o);
    ASSERT_EQ(p.unsupported, "");
    const nlohmann::json d = nlohmann::json::parse(p.data_json);
    const float aspect = 320.0f / 200.0f;
    const render::OrbitCamera camera = render::auto_frame(e, 3, render::kDefaultFovDeg, aspect);
    const glm::mat4 view = camera.view();
    const float* v = glm::value_ptr(view);
    ASSERT_EQ(d["view"].size(), 16u);
    for (size_t k = 0; k < 16; ++k) EXPECT_FLOAT_EQ(d["view"][k].get<float>(), v[k]) << k;
    EXPECT_EQ(d["width"], 320);
    EXPECT_EQ(d["height"], 200);
    EXPECT_EQ(d["shaders"]["step"].get<std::string>(), shader::generate(e, shader::Backend::WebGl, 3));
    EXPECT_EQ(d["shaders"]["billboard_vertex"].get<std::string>().rfind("#version 300 es\n", 0), 0u);
    EXPECT_EQ(d["capacity"], e->settings.max_particles);
    EXPECT_EQ(d["blend"], "additive");
    EXPECT_DOUBLE_EQ(d["emission"]["rate"].get<double>(), double(e->settings.emission_rate));
    // A streaming effect runs on; a single burst starts again when its longest life is over.
    EXPECT_EQ(d["restart_seconds"], 0.0);
    fx::Effect burst = e.edit();
    burst.settings.emission_rate = 0.0f;
    burst.settings.burst_count = 40;
    burst.settings.burst_interval = 0.0f;
    const fx::CheckedEffect b = fx::CheckedEffect::check_or_throw(std::move(burst));
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(make_preview(b).data_json)["restart_seconds"].get<double>(),
                     double(b->settings.ttl_max) + kRestartPause);
}

TEST(WebPreview, WhatWebGlCannotShowIsNamedNotThrown) {
    Rng rng(3);
    const Preview recurrent = make_preview(recurrent_effect(rng));
    EXPECT_EQ(recurrent.data_json, "");
    EXPECT_EQ(recurrent.unsupported, "webgl: recurrent connections (per-particle network state) cannot be generated");
    // A trail effect is shown: its heads stepped by the shader, its points kept by the page.
    const Preview trail = make_preview(fixtures::minimal_effect(fx::EffectClass::Trail, rng));
    ASSERT_EQ(trail.unsupported, "");
    const nlohmann::json t = nlohmann::json::parse(trail.data_json)["trail"];
    EXPECT_EQ(t["length"], 16);
    EXPECT_DOUBLE_EQ(t["life"].get<double>(), fx::trail_life(fixtures::minimal_effect(fx::EffectClass::Trail, rng)->settings));
    EXPECT_FALSE(nlohmann::json::parse(make_preview(fixtures::minimal_effect(fx::EffectClass::Generic, rng)).data_json).contains("trail"));
}

TEST(WebPreview, BeamsAndPlanesAreShownAsNeatfxRenderDrawsThem) {
    Rng rng(4);
    fx::Effect b = fixtures::minimal_effect(fx::EffectClass::Beam, rng).edit();
    b.settings.control_points = 9;
    b.settings.beams_per_system = 5;
    b.settings.beam_curve = fx::BeamCurve::Spline;
    const fx::CheckedEffect beam_effect = fx::CheckedEffect::check_or_throw(std::move(b));
    const Preview beam = make_preview(beam_effect);
    ASSERT_EQ(beam.unsupported, "");
    const nlohmann::json d = nlohmann::json::parse(beam.data_json);
    // Five beams of nine control point records, all born at once and reborn where they die.
    EXPECT_EQ(d["geometry"], "curves");
    EXPECT_EQ(d["capacity"], 5);
    EXPECT_EQ(d["elements"], 9);
    EXPECT_EQ(d["emits"], false);
    EXPECT_EQ(d["restart_seconds"], 0.0);
    EXPECT_EQ(d["shaders"]["step"].get<std::string>(), shader::generate(beam_effect, shader::Backend::WebGl, 1));
    // The ribbons of render::build_beams: the curve, its tessellation and width, the soft tips, the
    // eye they face, the renderer's mesh shader.
    EXPECT_EQ(d["beam"]["curve"], "spline");
    EXPECT_EQ(d["beam"]["segments"], render::RenderStyle{}.beam_segments);
    EXPECT_FLOAT_EQ(d["beam"]["width"].get<float>(), 2.0f * beam_effect->settings.particle_size);
    EXPECT_FLOAT_EQ(d["beam"]["tip"].get<float>(), render::kBeamTip);
    const glm::vec3 eye = render::auto_frame(beam_effect, 1, render::kDefaultFovDeg, 1.0f).eye();
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(d["eye"][k].get<float>(), eye[k]) << k;
    EXPECT_EQ(d["shaders"]["mesh_vertex"].get<std::string>().rfind("#version 300 es\n", 0), 0u);
    EXPECT_EQ(d["step"]["texture"], "");

    const fx::CheckedEffect plane_effect = fixtures::minimal_effect(fx::EffectClass::Plane, rng);
    const nlohmann::json q = nlohmann::json::parse(make_preview(plane_effect).data_json);
    // Quads emitted up to max_particles, four corner records each, which read their quads' corners
    // from the records' texture.
    EXPECT_EQ(q["geometry"], "quads");
    EXPECT_EQ(q["capacity"], plane_effect->settings.max_particles);
    EXPECT_EQ(q["elements"], 4);
    EXPECT_EQ(q["emits"], true);
    EXPECT_EQ(q["owners"], "sheets");
    EXPECT_EQ(q["step"]["texture"], shader::webgl::kRecordTexture);
    EXPECT_EQ(q["step"]["texture_width"], shader::webgl::kRecordTextureWidth);
    EXPECT_FALSE(q.contains("beam"));
}

TEST(WebPreview, TheRecordsAPageKeepsAreBounded) {
    Rng rng(6);
    fx::Effect b = fixtures::minimal_effect(fx::EffectClass::Beam, rng).edit();
    b.settings.beams_per_system = 100000;  // 3.2 million control points
    b.settings.control_points = 32;
    const nlohmann::json d = nlohmann::json::parse(make_preview(fx::CheckedEffect::check_or_throw(std::move(b))).data_json);
    EXPECT_EQ(d["capacity"], kMaxPreviewParticles / 32);
    EXPECT_EQ(d["capped"], true);
    EXPECT_EQ(d["owners"], "beams");
}

}  // namespace
}  // namespace neatfx::web
