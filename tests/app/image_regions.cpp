/// tests/app helper: how much of each rectangle of a PNG is lit, and how many distinct colours
/// it shows. Usage: image_regions FILE.png X,Y,W,H [X,Y,W,H ...]; prints one line per rectangle,
/// "lit FRACTION colours N": FRACTION of pixels with any channel above 48 (the editor's
/// backgrounds are darker), N colour buckets (3 bits per channel) holding at least 12 lit
/// pixels. Exit 2 on a bad argument or an unreadable file.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "render/image.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: image_regions FILE.png X,Y,W,H...\n");
        return 2;
    }
    std::string err;
    const auto img = neatfx::render::read_image(argv[1], &err);
    if (!img) {
        std::fprintf(stderr, "image_regions: %s\n", err.c_str());
        return 2;
    }
    for (int a = 2; a < argc; ++a) {
        double x = 0, y = 0, w = 0, h = 0;
        if (std::sscanf(argv[a], "%lf,%lf,%lf,%lf", &x, &y, &w, &h) != 4) {
            std::fprintf(stderr, "image_regions: bad rectangle \"%s\"\n", argv[a]);
            return 2;
        }
        const int x0 = std::clamp(static_cast<int>(x), 0, img->width), y0 = std::clamp(static_cast<int>(y), 0, img->height);
        const int x1 = std::clamp(static_cast<int>(x + w), 0, img->width), y1 = std::clamp(static_cast<int>(y + h), 0, img->height);
        long total = 0, lit = 0;
        std::map<int, int> buckets;
        for (int py = y0; py < y1; ++py) {
            for (int px = x0; px < x1; ++px) {
                const uint8_t* p = img->pixel(px, py);
                ++total;
                if (std::max({p[0], p[1], p[2]}) <= 48) continue;
                ++lit;
                ++buckets[(p[0] >> 5) << 6 | (p[1] >> 5) << 3 | (p[2] >> 5)];
            }
        }
        int colours = 0;
        for (const auto& [key, n] : buckets) colours += n >= 12 ? 1 : 0;
        std::printf("lit %.5f colours %d\n", total > 0 ? static_cast<double>(lit) / static_cast<double>(total) : 0.0, colours);
    }
    return 0;
}
