// Frame times: the status bar's fps, the --bench-frames report, and the quality level the
// editor lowers when frames are slower than kTargetFps (and raises again, with backing off,
// when there is room). Pure logic, no GL: the app applies the level (app.h, view_style).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace neatfx::app {

inline constexpr double kTargetFps = 30.0;

/// What each level turns off: 0 nothing; 1 the tone-mapped glow (additive light is drawn
/// straight into the cell, without the float buffer and its extra pass).
inline constexpr int kMaxQualityLevel = 1;
/// One line for the status bar and the bench report ("full", "plain glow", ...).
const char* quality_name(int level);

struct FrameStats {
    size_t frames = 0;
    double mean_ms = 0, median_ms = 0, p95_ms = 0, max_ms = 0, fps = 0;
};

/// Statistics of frame times in seconds (fps = 1000 / mean_ms; zeros for none).
FrameStats frame_stats(std::vector<double> seconds);

class FrameRate {
public:
    /// One frame took `seconds` of wall time; `now` is the clock (seconds). Returns true when
    /// the level changed.
    bool add(double seconds, double now);
    double fps() const { return fps_; }  ///< over the last half second
    int level() const { return level_; }
    bool adaptive = true;  ///< false: the level stays where it is
    /// A fixed level (0..kMaxQualityLevel), adaptation off.
    void fix_level(int level);

    /// Every frame time since the start (the bench), seconds.
    const std::vector<double>& history() const { return history_; }
    void clear_history() { history_.clear(); }

private:
    std::vector<double> history_;
    std::vector<double> window_;  ///< frame times since the last decision
    double window_start_ = -1.0;
    double fps_ = 0.0, fps_since_ = -1.0;
    int fps_frames_ = 0;
    int level_ = 0;
    double last_change_ = -1e9;
    double raise_wait_ = 8.0;  ///< seconds at a level before trying the one above; doubles on failure
    bool raised_ = false;      ///< the last change was a raise (a fall right after it backs off)
};

}  // namespace neatfx::app
