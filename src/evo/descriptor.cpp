// The behaviour descriptor (evo/descriptor.h): a thinned headless run, two snapshots, a distance
// and a motion-kind classifier.
#include "evo/descriptor.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fx/system.h"

namespace neatfx::evo {

namespace {

using fx::Vec3;

struct Point {  // one drawn point: an element or a trail point
    Vec3 p;
    float r, g, b;
    float alpha;
    float size;  ///< drawn size, units
    float weight = 1.0f;  ///< drawn points it stands for (trail points are subsampled; beams: ribbon area / size^2)
};

struct Mover {  // one element with its motion and life
    Vec3 p, v;
    float life;        ///< age / time to live, 0..1
    float visibility;  ///< alpha x size / particle size, clamped to 0..1
};

/// Eigenvalues (ascending) and the eigenvector of the smallest of a symmetric 3x3 matrix (cyclic
/// Jacobi; a few sweeps suffice at float precision).
void eigen3(double m[3][3], double values[3], double smallest[3]) {
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 12; ++sweep) {
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::fabs(m[p][q]) < 1e-15) continue;
                const double theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 3; ++k) {  // m = J^T m J
                    const double mkp = m[k][p], mkq = m[k][q];
                    m[k][p] = c * mkp - s * mkq;
                    m[k][q] = s * mkp + c * mkq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double mpk = m[p][k], mqk = m[q][k];
                    m[p][k] = c * mpk - s * mqk;
                    m[q][k] = s * mpk + c * mqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return m[a][a] < m[b][b]; });
    for (int i = 0; i < 3; ++i) values[i] = std::max(0.0, m[order[i]][order[i]]);
    for (int k = 0; k < 3; ++k) smallest[k] = v[k][order[0]];
}

int cell(float a, float b, float half) {
    const auto index = [&](float x) {
        return std::clamp(static_cast<int>(std::floor((x + half) / (2.0f * half) * kGridSide)), 0, kGridSide - 1);
    };
    return index(b) * kGridSide + index(a);
}

bool inside(float a, float b, float half) { return std::fabs(a) <= half && std::fabs(b) <= half; }

/// `scale`: drawn points of the full effect per point of the thinned run.
Snapshot snapshot(const std::vector<Point>& points, const std::vector<Mover>& movers, uint32_t max_elements,
                  double scale) {
    Snapshot s;
    s.alive = static_cast<float>(movers.size()) / static_cast<float>(std::max<uint32_t>(1, max_elements));
    if (points.empty()) return s;
    const float w = 1.0f / static_cast<float>(points.size());
    for (const Point& q : points) {
        for (int k = 0; k < 2; ++k) {
            const float half = kGridHalfExtent[static_cast<size_t>(k)];
            if (inside(q.p.x, q.p.y, half)) s.density[static_cast<size_t>(k)][static_cast<size_t>(cell(q.p.x, -q.p.y, half))] += w;
            if (inside(q.p.x, q.p.z, half)) s.density[static_cast<size_t>(2 + k)][static_cast<size_t>(cell(q.p.x, q.p.z, half))] += w;
        }
        s.colour[0] += q.r * w;
        s.colour[1] += q.g * w;
        s.colour[2] += q.b * w;
        s.brightness += std::max(q.r, std::max(q.g, q.b)) * q.alpha * w;
        s.coverage += std::min(1.0f, std::max(q.r, std::max(q.g, q.b))) * std::clamp(q.alpha, 0.0f, 1.0f) * q.size * q.size * q.weight;
    }
    // Shape: centroid, covariance, its eigenvalues.
    double c[3] = {0, 0, 0};
    for (const Point& q : points) c[0] += q.p.x, c[1] += q.p.y, c[2] += q.p.z;
    for (double& x : c) x /= static_cast<double>(points.size());
    double m[3][3] = {};
    std::vector<float> radius(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const double d[3] = {points[i].p.x - c[0], points[i].p.y - c[1], points[i].p.z - c[2]};
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) m[a][b] += d[a] * d[b];
        radius[i] = static_cast<float>(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    }
    for (auto& row : m)
        for (double& x : row) x /= static_cast<double>(points.size());
    const double trace = m[0][0] + m[1][1] + m[2][2];
    double ev[3], normal[3];
    eigen3(m, ev, normal);
    s.extent = static_cast<float>(std::sqrt(std::max(0.0, trace)));
    const double view = std::max(1.0, 2.0 * s.extent);
    s.coverage = static_cast<float>(std::min(1.0, s.coverage * scale / (view * view)));
    s.anisotropy = trace > 1e-12 ? static_cast<float>(ev[2] / trace) : 1.0f / 3.0f;
    s.planarity = trace > 1e-12 ? static_cast<float>(ev[0] / trace) : 1.0f / 3.0f;
    // Colour by radius third (sorted radii), and the in-plane radius spread for rings.
    std::vector<float> sorted = radius;
    std::sort(sorted.begin(), sorted.end());
    const float r1 = sorted[sorted.size() / 3], r2 = sorted[sorted.size() * 2 / 3];
    std::array<float, 3> n{};
    for (size_t i = 0; i < points.size(); ++i) {
        const size_t band = radius[i] < r1 ? 0 : radius[i] < r2 ? 1 : 2;
        s.colour_by_radius[band][0] += points[i].r;
        s.colour_by_radius[band][1] += points[i].g;
        s.colour_by_radius[band][2] += points[i].b;
        n[band] += 1.0f;
    }
    for (size_t band = 0; band < 3; ++band)
        for (float& x : s.colour_by_radius[band]) x = n[band] > 0 ? x / n[band] : 0.0f;
    double rsum = 0, rsq = 0;
    for (const Point& q : points) {
        const double d[3] = {q.p.x - c[0], q.p.y - c[1], q.p.z - c[2]};
        const double along = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
        const double r = std::sqrt(std::max(0.0, d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along));
        rsum += r;
        rsq += r * r;
    }
    const double rmean = rsum / static_cast<double>(points.size());
    const double rvar = std::max(0.0, rsq / static_cast<double>(points.size()) - rmean * rmean);
    s.ring_radius = static_cast<float>(rmean);
    s.ring_spread = rmean > 1e-6 ? static_cast<float>(std::sqrt(rvar) / rmean) : 1.0f;
    // Motion, about the system centre (the origin of system space).
    if (movers.empty()) return s;
    double speed = 0, radial = 0, swirl = 0, rise = 0;
    for (const Mover& q : movers) {
        const double v = std::sqrt(q.v.x * q.v.x + q.v.y * q.v.y + q.v.z * q.v.z);
        const double r = std::sqrt(q.p.x * q.p.x + q.p.y * q.p.y + q.p.z * q.p.z);
        const double rxz = std::sqrt(q.p.x * q.p.x + q.p.z * q.p.z);
        speed += v;
        rise += q.v.y;
        if (v > 1e-6 && r > 1e-6) radial += (q.v.x * q.p.x + q.v.y * q.p.y + q.v.z * q.p.z) / (v * r);
        if (v > 1e-6 && rxz > 1e-6) swirl += (q.p.x * q.v.z - q.p.z * q.v.x) / (v * rxz);
    }
    const double count = static_cast<double>(movers.size());
    s.speed = static_cast<float>(speed / count);
    s.radial = static_cast<float>(radial / count);
    s.swirl = static_cast<float>(swirl / count);
    s.rise = static_cast<float>(rise / count / (speed / count + 0.1));
    return s;
}

/// Trail points a snapshot reads at most (a subsample beyond; the cost of trails' descriptors).
constexpr size_t kMaxTrailPoints = 1200;

/// The drawn points and the moving elements of `sys` now (system space, velocities with S).
void gather(const fx::System& sys, std::vector<Point>& points, std::vector<Mover>& movers, bool* finite) {
    points.clear();
    movers.clear();
    const fx::ElementView e = sys.elements();
    const size_t per = sys.elements_per_owner();
    const float S = sys.settings().speed_scale;
    const float size0 = std::max(sys.settings().particle_size, 1e-6f);
    for (size_t i = 0; i < e.px.size(); ++i) {
        const Vec3 p{e.px[i], e.py[i], e.pz[i]};
        const Vec3 v{e.vx[i] * S, e.vy[i] * S, e.vz[i] * S};
        if (!std::isfinite(p.x + p.y + p.z + v.x + v.y + v.z + e.r[i] + e.g[i] + e.b[i])) {
            *finite = false;
            continue;
        }
        points.push_back({p, e.r[i], e.g[i], e.b[i], e.alpha[i], e.size[i]});
        const size_t owner = i / per;
        const float life = std::clamp(sys.ages()[owner] / std::max(sys.ttls()[owner], 1e-6f), 0.0f, 1.0f);
        const float visibility = std::clamp(e.alpha[i] * std::min(1.0f, e.size[i] / size0), 0.0f, 1.0f);
        movers.push_back({p, v, life, visibility});
    }
    const fx::ClassInfo& info = sys.class_info();
    if (info.geometry == fx::Geometry::Curves && per > 1 && points.size() == e.px.size()) {
        // A curve (beam) is drawn as a ribbon 2 x particle_size wide through its points: each
        // point stands for half of the curve on either side of it, so a long thin beam counts by
        // its area, not as a few dots.
        const float width = 2.0f * sys.settings().particle_size;
        const auto gap = [&](size_t a, size_t b) {
            const Vec3 d = points[b].p - points[a].p;
            return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        };
        for (size_t i = 0; i < points.size(); ++i) {
            const size_t k = i % per;
            const float share = 0.5f * ((k > 0 ? gap(i - 1, i) : 0.0f) + (k + 1 < per ? gap(i, i + 1) : 0.0f));
            const float size = std::max(points[i].size, 1e-3f);
            points[i].weight = std::min(share * width / (size * size), 1e4f);
        }
    }
    if (info.trails) {
        // Every stride-th trail point, so the snapshot reads at most about kMaxTrailPoints.
        size_t total = 0;
        for (size_t o = 0; o < sys.count(); ++o) total += sys.trail_count(o);
        const size_t stride = std::max<size_t>(1, (total + kMaxTrailPoints - 1) / kMaxTrailPoints);
        for (size_t o = 0; o < sys.count(); ++o)
            for (size_t k = o % stride; k < sys.trail_count(o); k += stride) {
                const fx::TrailPoint t = sys.trail_point(o, k);
                if (std::isfinite(t.position.x + t.position.y + t.position.z))
                    points.push_back({t.position, t.r, t.g, t.b, t.alpha, t.size, static_cast<float>(stride)});
            }
    }
}

double l1(const std::array<float, kGridCells>& a, const std::array<float, kGridCells>& b) {
    double d = 0;
    for (size_t i = 0; i < a.size(); ++i) d += std::fabs(a[i] - b[i]);
    return d;
}

double rgb_distance(const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

fx::CheckedEffect thinned_effect(const fx::CheckedEffect& effect, uint32_t cap, double* scale) {
    *scale = 1.0;
    fx::Effect e = effect.edit();
    fx::EffectSettings& s = e.settings;
    const fx::ClassInfo& info = fx::class_info(e.cls);
    if (!info.emits) {  // a fixed number of owners (beams): fewer of them
        const uint32_t per_owner = static_cast<uint32_t>(std::max<size_t>(1, fx::elements_per_owner(e.cls, s)));
        const uint32_t owners = static_cast<uint32_t>(fx::owner_capacity(e.cls, s));
        const uint32_t kept = std::min(owners, std::max<uint32_t>(1, cap / per_owner));
        *scale = static_cast<double>(owners) / kept;
        fx::set_fixed_owners(e.cls, s, kept);
    } else {  // emitted owners: a thinner stream
        const double per_owner = static_cast<double>(fx::elements_per_owner(e.cls, s));
        const double owners_cap = std::max(1.0, static_cast<double>(cap) / per_owner);
        const double mean_ttl = 0.5 * (static_cast<double>(s.ttl_min) + s.ttl_max);
        const double steady = std::min<double>(s.max_particles, s.emission_rate * mean_ttl + s.burst_count);
        if (steady > owners_cap) {
            const double f = owners_cap / steady;
            *scale = 1.0 / f;
            s.emission_rate = static_cast<float>(s.emission_rate * f);
            s.burst_count = static_cast<uint32_t>(std::ceil(s.burst_count * f));
            s.max_particles = std::max<uint32_t>(1, static_cast<uint32_t>(std::ceil(s.max_particles * f)));
        }
    }
    // The System allocates for max_particles: no more than the run can have alive at once (the
    // stream over the longest life, and every burst that can overlap), so the cap never binds
    // sooner than it did and a large budget costs no allocation.
    if (info.emits) {
        const double bursts = s.burst_interval > 0.0f ? std::ceil(s.ttl_max / s.burst_interval) + 1.0 : 1.0;
        const double most = s.emission_rate * s.ttl_max + s.burst_count * bursts;
        s.max_particles = static_cast<uint32_t>(std::clamp(std::ceil(most * 1.1) + 8.0, 1.0, static_cast<double>(s.max_particles)));
    }
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

std::string_view motion_kind_name(MotionKind kind) {
    switch (kind) {
        case MotionKind::Blob: return "blob";
        case MotionKind::Jet: return "jet";
        case MotionKind::Burst: return "burst";
        case MotionKind::Swirl: return "swirl";
        case MotionKind::Fountain: return "fountain";
        case MotionKind::Ring: return "ring";
        case MotionKind::Drift: return "drift";
    }
    return "blob";
}

Descriptor describe(const fx::CheckedEffect& effect, const DescriptorOptions& o) {
    Descriptor d;
    double scale = 1.0;
    fx::System sys(thinned_effect(effect, o.max_elements, &scale), o.seed);
    std::vector<Point> points;
    std::vector<Mover> movers;
    std::array<double, 3> n_age{};
    for (size_t k = 0; k < o.times.size(); ++k) {
        const auto steps = static_cast<uint64_t>(std::llround(o.times[k] / fx::kFixedStep));
        while (sys.steps() < steps) sys.step_fixed();
        gather(sys, points, movers, &d.finite);
        d.at[k] = snapshot(points, movers, o.max_elements, scale);
        if (k + 1 < o.times.size()) continue;
        // Life: colour and rise by age third, and who is about to vanish at full visibility.
        double young_rise = 0, old_rise = 0, near = 0, popping = 0;
        for (size_t i = 0; i < movers.size(); ++i) {  // movers[i] is points[i]
            const Mover& m = movers[i];
            const size_t third = m.life < 1.0f / 3 ? 0 : m.life < 2.0f / 3 ? 1 : 2;
            n_age[third] += 1;
            d.colour_by_age[third][0] += points[i].r;
            d.colour_by_age[third][1] += points[i].g;
            d.colour_by_age[third][2] += points[i].b;
            if (third == 0) young_rise += m.v.y;
            if (third == 2) old_rise += m.v.y;
            if (m.life > 0.9f) {
                near += 1;
                popping += m.visibility >= 0.9f ? 1 : 0;
            }
        }
        for (size_t t = 0; t < 3; ++t)
            for (float& x : d.colour_by_age[t]) x = n_age[t] > 0 ? static_cast<float>(x / n_age[t]) : 0.0f;
        d.rise_young = n_age[0] > 0 ? static_cast<float>(young_rise / n_age[0]) : 0.0f;
        d.rise_old = n_age[2] > 0 ? static_cast<float>(old_rise / n_age[2]) : 0.0f;
        d.pop = near > 0 ? static_cast<float>(popping / near) : 0.0f;
        d.colour_change = n_age[0] > 0 && n_age[2] > 0
                              ? static_cast<float>(rgb_distance(d.colour_by_age[0], d.colour_by_age[2]))
                              : 0.0f;
    }
    return d;
}

double descriptor_distance(const Descriptor& a, const Descriptor& b) {
    double density = 0, colour = 0, motion = 0;
    for (size_t k = 0; k < a.at.size(); ++k) {
        const Snapshot& x = a.at[k];
        const Snapshot& y = b.at[k];
        for (size_t h = 0; h < x.density.size(); ++h) density += 0.5 * l1(x.density[h], y.density[h]);
        colour += rgb_distance(x.colour, y.colour);
        for (size_t band = 0; band < 3; ++band) colour += rgb_distance(x.colour_by_radius[band], y.colour_by_radius[band]) / 3.0;
        motion += std::fabs(std::log((x.extent + 0.1) / (y.extent + 0.1))) / 2.0;
        motion += std::fabs(std::log((x.speed + 0.1) / (y.speed + 0.1))) / 2.0;
        motion += std::fabs(x.anisotropy - y.anisotropy) * 1.5;
        motion += std::fabs(x.radial - y.radial) / 2.0;
        motion += std::fabs(x.swirl - y.swirl) / 2.0;
        motion += std::fabs(x.rise - y.rise) / 2.0;
        motion += std::fabs(std::min(x.alive, 1.5f) - std::min(y.alive, 1.5f));
    }
    for (size_t t = 0; t < 3; ++t) colour += rgb_distance(a.colour_by_age[t], b.colour_by_age[t]) / 3.0;
    const double n = static_cast<double>(a.at.size());
    // Each group about 0..1 (density: half the L1 of share histograms; colour: rgb distances).
    return density / (n * kDensityHistograms) + colour / (n * 2.0 + 1.0) + motion / (n * 3.0);
}

MotionKind classify(const Descriptor& d) {
    const Snapshot& s = d.at.back();
    if (s.alive <= 0.0f || s.speed < 0.25f || s.extent < 0.35f) return MotionKind::Blob;
    if (s.planarity < 0.05f && s.ring_spread < 0.25f && s.ring_radius > 0.6f) return MotionKind::Ring;
    if (std::fabs(s.swirl) > 0.45f) return MotionKind::Swirl;
    if (d.rise_young > 0.3f && d.rise_old < -0.15f) return MotionKind::Fountain;
    if (s.radial > 0.6f && s.anisotropy < 0.6f) return MotionKind::Burst;
    if (s.anisotropy > 0.85f) return MotionKind::Jet;
    return MotionKind::Drift;
}

}  // namespace neatfx::evo
