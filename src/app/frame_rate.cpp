/// Frame statistics and the adaptive quality level (frame_rate.h).
#include "app/frame_rate.h"

#include <algorithm>
#include <numeric>

namespace neatfx::app {

namespace {

/// Seconds of frames one decision looks at.
constexpr double kWindow = 1.0;
/// Raise the level again only when frames are this much faster than the target.
constexpr double kRaiseMargin = 1.6;

}  // namespace

const char* quality_name(int level) {
    switch (level) {
        case 0: return "full";
        default: return "plain glow";
    }
}

FrameStats frame_stats(std::vector<double> s) {
    FrameStats st;
    st.frames = s.size();
    if (s.empty()) return st;
    std::sort(s.begin(), s.end());
    const double sum = std::accumulate(s.begin(), s.end(), 0.0);
    st.mean_ms = 1000.0 * sum / double(s.size());
    st.median_ms = 1000.0 * s[s.size() / 2];
    st.p95_ms = 1000.0 * s[std::min(s.size() - 1, s.size() * 95 / 100)];
    st.max_ms = 1000.0 * s.back();
    st.fps = st.mean_ms > 0 ? 1000.0 / st.mean_ms : 0.0;
    return st;
}

void FrameRate::fix_level(int level) {
    level_ = std::clamp(level, 0, kMaxQualityLevel);
    adaptive = false;
}

bool FrameRate::add(double seconds, double now) {
    history_.push_back(seconds);
    ++fps_frames_;
    if (fps_since_ < 0) fps_since_ = now;
    if (now - fps_since_ >= 0.5) {
        fps_ = fps_frames_ / (now - fps_since_);
        fps_frames_ = 0;
        fps_since_ = now;
    }
    if (window_start_ < 0) window_start_ = now;
    window_.push_back(seconds);
    if (now - window_start_ < kWindow) return false;
    // The median of the window: one slow frame (a new generation being built) decides nothing.
    std::vector<double> w = std::move(window_);
    window_.clear();
    window_start_ = now;
    if (!adaptive || w.size() < 3) return false;
    std::nth_element(w.begin(), w.begin() + long(w.size() / 2), w.end());
    const double typical = w[w.size() / 2];
    const double target = 1.0 / kTargetFps;
    if (typical > target && level_ < kMaxQualityLevel) {
        if (raised_ && now - last_change_ < 2 * kWindow + 0.5) raise_wait_ *= 2.0;  // the raise did not hold
        raised_ = false;
        ++level_;
        last_change_ = now;
        return true;
    }
    if (level_ > 0 && typical * kRaiseMargin < target && now - last_change_ >= raise_wait_) {
        raised_ = true;
        --level_;
        last_change_ = now;
        return true;
    }
    return false;
}

}  // namespace neatfx::app
