#include "clip/descriptor.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/glm.hpp>

#include "fx/system.h"
#include "render/framing.h"
#include "render/offscreen.h"
#include "render/renderer.h"

namespace neatfx::clip {

namespace {

constexpr int kPixels = kSide * kSide;
constexpr int kGrid = 8;               ///< the occupancy map's cells on a side
constexpr float kLit = 0.02f;          ///< a foreground pixel brighter than this is covered
/// Light of a billboard of side `size` per projected square unit: the glow texture's mean
/// over its quad, times the renderer's corner span (calibrated against the GL render).
constexpr float kSpriteEnergy = 0.45f;

/// Adds `rgb * weight` spread over the box centred on (x, y) of half sizes hx, hy (pixels;
/// below one pixel, bilinearly between the four nearest). Outside the frame adds nothing.
void deposit(float* frame, float x, float y, float hx, float hy, const float rgb[3], float weight) {
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(weight)) || weight <= 0.0f) return;
    auto add = [&](int px, int py, float w) {
        if (px < 0 || py < 0 || px >= kSide || py >= kSide) return;
        float* p = frame + (size_t(py) * kSide + size_t(px)) * 3;
        for (int c = 0; c < 3; ++c) p[c] += rgb[c] * w;
    };
    if (x < -kSide || y < -kSide || x > 2 * kSide || y > 2 * kSide) return;
    hx = std::min(hx, float(kSide)), hy = std::min(hy, float(kSide));
    if (hx <= 1.0f && hy <= 1.0f) {
        const float fx0 = std::floor(x - 0.5f), fy0 = std::floor(y - 0.5f);
        const float ax = x - 0.5f - fx0, ay = y - 0.5f - fy0;
        const int ix = int(fx0), iy = int(fy0);
        add(ix, iy, weight * (1 - ax) * (1 - ay));
        add(ix + 1, iy, weight * ax * (1 - ay));
        add(ix, iy + 1, weight * (1 - ax) * ay);
        add(ix + 1, iy + 1, weight * ax * ay);
        return;
    }
    const int x0 = int(std::floor(x - hx)), x1 = int(std::floor(x + hx));
    const int y0 = int(std::floor(y - hy)), y1 = int(std::floor(y + hy));
    const float share = weight / float((x1 - x0 + 1) * (y1 - y0 + 1));
    for (int py = std::max(y0, 0); py <= std::min(y1, kSide - 1); ++py)
        for (int px = std::max(x0, 0); px <= std::min(x1, kSide - 1); ++px) add(px, py, share);
}

/// Projects world points into the kSide x kSide frame (pixels, top row first) with the
/// pixels a unit covers there.
struct Projector {
    glm::mat4 m;
    float aspect, focal;  ///< focal: pixels per unit at depth 1, vertically
    bool project(const fx::Vec3& p, float& x, float& y, float& w) const {
        const glm::vec4 c = m * glm::vec4(p.x, p.y, p.z, 1.0f);
        if (!(c.w > 1e-3f)) return false;
        x = (c.x / c.w * 0.5f + 0.5f) * kSide;
        y = (0.5f - c.y / c.w * 0.5f) * kSide;
        w = c.w;
        return std::isfinite(x) && std::isfinite(y);
    }
    /// A square of side `size` units at depth w: its half sizes in pixels.
    void half_sizes(float size, float w, float& hx, float& hy) const {
        hy = 0.5f * size * focal / w;
        hx = hy / aspect;
    }
};

void splat_sprite(float* frame, const Projector& pr, const fx::Vec3& p, const float rgb[3], float size, float alpha) {
    float x, y, w, hx, hy;
    if (!pr.project(p, x, y, w)) return;
    pr.half_sizes(size, w, hx, hy);
    deposit(frame, x, y, hx, hy, rgb, alpha * kSpriteEnergy * 4.0f * hx * hy);
}

void splat_system(float* frame, const fx::System& sys, const Projector& pr) {
    const fx::ElementView e = sys.elements();
    const fx::ClassInfo& info = sys.class_info();
    switch (info.geometry) {
    case fx::Geometry::Particles:
        if (info.trails)
            for (size_t i = 0; i < sys.count(); ++i)
                for (size_t k = 0; k < sys.trail_count(i); ++k) {
                    const fx::TrailPoint t = sys.trail_point(i, k);
                    const float rgb[3] = {t.r, t.g, t.b};
                    splat_sprite(frame, pr, t.position, rgb, t.size, t.alpha);
                }
        for (size_t i = 0; i < e.px.size(); ++i) {
            const float rgb[3] = {e.r[i], e.g[i], e.b[i]};
            splat_sprite(frame, pr, fx::Vec3{e.px[i], e.py[i], e.pz[i]}, rgb, e.size[i], e.alpha[i]);
        }
        break;
    case fx::Geometry::Curves: {
        constexpr int kSamples = 16;
        for (size_t b = 0; b < sys.count(); ++b) {
            float px = 0, py = 0, pw = 0;
            bool had = false;
            for (int s = 0; s <= kSamples; ++s) {
                const fx::BeamSample bs = sys.beam_sample(b, float(s) / kSamples);
                float x, y, w;
                if (!pr.project(bs.position, x, y, w)) { had = false; continue; }
                if (had) {  // the ribbon segment from the last sample: width x length pixels
                    float hx, hy;
                    pr.half_sizes(bs.size, 0.5f * (w + pw), hx, hy);
                    const float len = std::hypot(x - px, y - py);
                    const float rgb[3] = {bs.r, bs.g, bs.b};
                    deposit(frame, 0.5f * (x + px), 0.5f * (y + py), 0.5f, 0.5f, rgb,
                            bs.alpha * kSpriteEnergy * 2.0f * hy * len);
                }
                px = x, py = y, pw = w, had = true;
            }
        }
        break;
    }
    case fx::Geometry::Quads:
        for (size_t q = 0; q < sys.count(); ++q) {
            float cx[4], cy[4], cw[4];
            bool ok = true;
            for (int c = 0; c < 4 && ok; ++c) ok = pr.project(sys.corner(q, size_t(c)), cx[c], cy[c], cw[c]);
            if (!ok) continue;
            float area = 0.0f;  // the projected quad's area (shoelace), pixels
            for (int c = 0; c < 4; ++c) area += cx[c] * cy[(c + 1) % 4] - cx[(c + 1) % 4] * cy[c];
            area = std::abs(area) * 0.5f;
            // Nine samples over the quad, colour and alpha blended from its corners.
            for (int sy = 0; sy < 3; ++sy)
                for (int sx = 0; sx < 3; ++sx) {
                    const float u = (sx + 0.5f) / 3, v = (sy + 0.5f) / 3;
                    const float wc[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
                    float x = 0, y = 0, a = 0, rgb[3] = {0, 0, 0};
                    for (int c = 0; c < 4; ++c) {
                        const size_t i = q * 4 + size_t(c);
                        x += wc[c] * cx[c], y += wc[c] * cy[c], a += wc[c] * e.alpha[i];
                        rgb[0] += wc[c] * e.r[i], rgb[1] += wc[c] * e.g[i], rgb[2] += wc[c] * e.b[i];
                    }
                    const float h = std::sqrt(area / 9.0f) * 0.5f;
                    deposit(frame, x, y, h, h, rgb, a * kSpriteEnergy * area / 9.0f);
                }
        }
        break;
    }
}

/// The hue (0..6) and saturation of an rgb colour.
void hue_saturation(const float* p, float& hue, float& sat) {
    const float mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
    sat = mx > 0 ? (mx - mn) / mx : 0;
    hue = 0;
    if (mx - mn <= 1e-6f) return;
    const float d = mx - mn;
    if (mx == p[0]) hue = std::fmod((p[1] - p[2]) / d + 6.0f, 6.0f);
    else if (mx == p[1]) hue = (p[2] - p[0]) / d + 2.0f;
    else hue = (p[0] - p[1]) / d + 4.0f;
}

/// The descriptor's layout: each feature's first index and weight.
enum Feature : size_t {
    kBrightness, kBrightnessSd, kCoverage, kCoverageSd, kCentreX, kCentreY, kSpreadX, kSpreadY,
    kDriftX, kDriftY, kMotion, kChroma, kHue = kChroma + 3, kOccupancy = kHue + 6,
    kLength = kOccupancy + kGrid * kGrid
};

double weight_of(size_t i) {
    if (i >= kOccupancy) return 1.0;
    if (i >= kHue) return 1.0;
    if (i >= kChroma) return 2.0;
    switch (i) {
    case kBrightnessSd: case kCoverageSd: case kDriftX: case kDriftY: return 1.0;
    case kMotion: return 1.5;
    default: return 2.0;
    }
}

}  // namespace

Frames downsample(const Clip& clip, double default_fps) {
    Frames out;
    out.count = int(clip.frames.size());
    out.fps = clip.fps > 0 ? clip.fps : default_fps;
    out.rgb.assign(size_t(out.count) * kPixels * 3, 0.0f);
    const int w = clip.width(), h = clip.height();
    for (int t = 0; t < out.count; ++t) {
        const render::Image& im = clip.frames[size_t(t)];
        float* f = out.rgb.data() + size_t(t) * kPixels * 3;
        std::array<float, kPixels> n{};
        for (int y = 0; y < h; ++y) {
            const int py = int(int64_t(y) * kSide / h);
            for (int x = 0; x < w; ++x) {
                const int px = int(int64_t(x) * kSide / w);
                const uint8_t* p = im.pixel(x, y);
                const float a = p[3] / 255.0f;
                float* q = f + (size_t(py) * kSide + size_t(px)) * 3;
                for (int c = 0; c < 3; ++c) q[c] += p[c] / 255.0f * a;
                n[size_t(py) * kSide + size_t(px)] += 1.0f;
            }
        }
        for (int i = 0; i < kPixels; ++i)
            if (n[size_t(i)] > 0)
                for (int c = 0; c < 3; ++c) f[i * 3 + c] /= n[size_t(i)];
    }
    return out;
}

Frames splat(const fx::CheckedEffect& effect, const SplatOptions& o) {
    Frames out;
    out.count = std::max(o.frames, 1);
    out.fps = o.fps;
    out.rgb.assign(size_t(out.count) * kPixels * 3, 0.0f);
    const render::OrbitCamera cam = render::view_camera(effect, o.camera, o.seed, o.fov_deg, o.aspect);
    const float tan_half = std::tan(glm::radians(cam.fov_deg) * 0.5f);
    const Projector pr{cam.projection(o.aspect) * cam.view(), o.aspect, (kSide * 0.5f) / tan_half};
    fx::System sys(effect, o.seed);
    const bool additive = effect->settings.blend == fx::BlendMode::Additive;
    for (int t = 0; t < out.count; ++t) {
        const uint64_t steps = render::steps_for_time(o.warmup + t / o.fps);
        while (sys.steps() < steps) sys.step_fixed();
        float* f = out.rgb.data() + size_t(t) * kPixels * 3;
        splat_system(f, sys, pr);
        for (int i = 0; i < kPixels; ++i) {
            float* p = f + i * 3;
            const float m = std::max({p[0], p[1], p[2]});
            if (!(m > 0.0f)) continue;
            const float scale = additive ? render::tone_curve(m) / m : std::min(1.0f, 1.0f / m);
            for (int c = 0; c < 3; ++c) p[c] *= scale;
        }
    }
    return out;
}

std::vector<double> describe(const Frames& in) {
    const int n = std::max(in.count, 1);
    // The background: the per-pixel median over the frames; the foreground what rises above it.
    std::vector<float> fg(size_t(n) * kPixels * 3, 0.0f);
    std::vector<float> column(static_cast<size_t>(n));
    for (size_t i = 0; i < size_t(kPixels) * 3 && in.count > 0; ++i) {
        for (int t = 0; t < n; ++t) column[size_t(t)] = in.rgb[size_t(t) * kPixels * 3 + i];
        std::nth_element(column.begin(), column.begin() + n / 2, column.end());
        const float median = column[size_t(n / 2)];
        for (int t = 0; t < n; ++t)
            fg[size_t(t) * kPixels * 3 + i] = std::max(0.0f, in.rgb[size_t(t) * kPixels * 3 + i] - median);
    }
    std::vector<double> d(kLength, 0.0);
    const size_t frames = static_cast<size_t>(n);
    std::vector<double> bright(frames), cover(frames), cx(frames), cy(frames);
    std::vector<bool> lit(frames, false);
    double chroma[3] = {0, 0, 0}, hue_hist[6] = {0, 0, 0, 0, 0, 0}, motion = 0;
    std::vector<double> occupancy(kGrid * kGrid, 0.0);
    for (int t = 0; t < n; ++t) {
        const float* f = fg.data() + size_t(t) * kPixels * 3;
        double sum = 0, sx = 0, sy = 0, sxx = 0, syy = 0, covered = 0, change = 0;
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                const int i = y * kSide + x;
                const float* p = f + i * 3;
                const double l = (double(p[0]) + p[1] + p[2]) / 3.0;
                const double u = (x + 0.5) / kSide * 2 - 1, v = (y + 0.5) / kSide * 2 - 1;
                sum += l, sx += l * u, sy += l * v, sxx += l * u * u, syy += l * v * v;
                covered += l > kLit ? 1 : 0;
                for (int c = 0; c < 3; ++c) chroma[c] += p[c];
                float hue, sat;
                hue_saturation(p, hue, sat);
                hue_hist[std::min(5, int(hue))] += l * sat;
                occupancy[size_t((y * kGrid / kSide) * kGrid + x * kGrid / kSide)] += l;
                if (t > 0) {
                    const float* q = p - kPixels * 3;
                    change += std::abs(l - (double(q[0]) + q[1] + q[2]) / 3.0);
                }
            }
        bright[size_t(t)] = sum / kPixels;
        cover[size_t(t)] = covered / kPixels;
        if (t > 0) motion += change / (sum + double(kPixels) * kLit);
        if (sum > 1e-6) {
            lit[size_t(t)] = true;
            cx[size_t(t)] = sx / sum, cy[size_t(t)] = sy / sum;
            d[kSpreadX] += std::sqrt(std::max(0.0, sxx / sum - cx[size_t(t)] * cx[size_t(t)])) / n;
            d[kSpreadY] += std::sqrt(std::max(0.0, syy / sum - cy[size_t(t)] * cy[size_t(t)])) / n;
        }
    }
    auto mean_sd = [&](const std::vector<double>& v, size_t at) {
        double m = 0, s = 0;
        for (double x : v) m += x / n;
        for (double x : v) s += (x - m) * (x - m) / n;
        d[at] = std::sqrt(m), d[at + 1] = std::sqrt(std::sqrt(s));
    };
    mean_sd(bright, kBrightness);
    mean_sd(cover, kCoverage);
    int lit_frames = 0, drifts = 0;
    for (int t = 0; t < n; ++t) {
        if (!lit[size_t(t)]) continue;
        d[kCentreX] += cx[size_t(t)], d[kCentreY] += cy[size_t(t)], ++lit_frames;
        if (t > 0 && lit[size_t(t) - 1]) {
            d[kDriftX] += cx[size_t(t)] - cx[size_t(t) - 1], d[kDriftY] += cy[size_t(t)] - cy[size_t(t) - 1];
            ++drifts;
        }
    }
    if (lit_frames > 0) d[kCentreX] /= lit_frames, d[kCentreY] /= lit_frames;
    for (size_t k : {size_t(kDriftX), size_t(kDriftY)})  // per second, in units of the frame
        d[k] = drifts > 0 ? std::clamp(d[k] / drifts * in.fps * 0.25, -1.0, 1.0) : 0.0;
    d[kMotion] = n > 1 ? std::min(motion / (n - 1), 2.0) : 0.0;
    const double total = chroma[0] + chroma[1] + chroma[2];
    for (int c = 0; c < 3; ++c) d[size_t(kChroma + c)] = total > 1e-6 ? chroma[c] / total : 1.0 / 3;
    double hue_total = 0, occ_total = 0;
    for (double h : hue_hist) hue_total += h;
    for (double o : occupancy) occ_total += o;
    for (int k = 0; k < 6; ++k) d[size_t(kHue + k)] = hue_total > 1e-6 ? std::sqrt(hue_hist[k] / hue_total) : 0.0;
    for (size_t k = 0; k < occupancy.size(); ++k)  // Hellinger: square roots of the shares
        d[kOccupancy + k] = occ_total > 1e-6 ? std::sqrt(occupancy[k] / occ_total) : 0.0;
    return d;
}

double descriptor_distance(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) s += weight_of(i) * (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
}

}  // namespace neatfx::clip
