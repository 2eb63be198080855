// image_distance A.png B.png [CELLS]: a spatial distance between two pictures of the same size for
// tests/export/test_godot.sh. Each is averaged over a CELLS x CELLS grid (default 16) per channel;
// the distance is the mean absolute difference of those cell means over r, g, b, 0..255. Prints
// "distance D" and each picture's mean brightness; exit 2 on bad input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "render/image.h"

namespace {

std::vector<double> cells(const neatfx::render::Image& im, int n) {
    std::vector<double> sum(static_cast<size_t>(n * n * 3), 0.0), count(static_cast<size_t>(n * n), 0.0);
    for (int y = 0; y < im.height; ++y) {
        for (int x = 0; x < im.width; ++x) {
            const size_t c = static_cast<size_t>((y * n / im.height) * n + x * n / im.width);
            const size_t p = static_cast<size_t>(y * im.width + x) * 4;
            for (size_t k = 0; k < 3; ++k) sum[c * 3 + k] += im.rgba[p + k];
            count[c] += 1.0;
        }
    }
    for (size_t c = 0; c < count.size(); ++c)
        for (size_t k = 0; k < 3; ++k) sum[c * 3 + k] /= count[c];
    return sum;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: image_distance A.png B.png [CELLS]\n");
        return 2;
    }
    const int n = argc == 4 ? std::atoi(argv[3]) : 16;
    std::string error;
    const auto a = neatfx::render::read_image(argv[1], &error);
    if (!a) return std::fprintf(stderr, "image_distance: %s: %s\n", argv[1], error.c_str()), 2;
    const auto b = neatfx::render::read_image(argv[2], &error);
    if (!b) return std::fprintf(stderr, "image_distance: %s: %s\n", argv[2], error.c_str()), 2;
    if (a->width != b->width || a->height != b->height || n < 1 || n > a->width || n > a->height) {
        std::fprintf(stderr, "image_distance: %dx%d and %dx%d: sizes differ or %d cells do not fit\n", a->width,
                     a->height, b->width, b->height, n);
        return 2;
    }
    const std::vector<double> ca = cells(*a, n), cb = cells(*b, n);
    double d = 0.0;
    for (size_t i = 0; i < ca.size(); ++i) d += std::fabs(ca[i] - cb[i]);
    std::printf("distance %.3f\nbrightness %.3f %.3f\n", d / double(ca.size()), neatfx::render::mean_brightness(*a),
                neatfx::render::mean_brightness(*b));
    return 0;
}
