// neumip-offset-depth MATERIAL...: the sign and size of the offset network's depth r over a fixed
// grid of positions and views (level 0). The light read (docs/conventions.md) assumes r < 0, the
// negative depth below the top of the layer; this prints how often that holds and the mean r.
#include <cmath>
#include <cstdio>
#include <exception>

#include "material/material.h"
#include "model/offset.h"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: neumip-offset-depth MATERIAL.neumip...\n");
        return 2;
    }
    for (int a = 1; a < argc; ++a) {
        try {
            const neumip::Material m = neumip::loadMaterial(argv[a]);
            if (!m.offset) {
                std::printf("%s: no offset module\n", argv[a]);
                continue;
            }
            // uv on a 47 x 43 grid, views from 11° to 70° off the normal at many azimuths.
            constexpr int kQueries = 2000;
            int negative = 0;
            double sum = 0.0;
            for (int k = 0; k < kQueries; ++k) {
                const glm::vec2 uv((k % 47 + 0.3f) / 47.0f, (k / 47 + 0.7f) / 43.0f);
                const float theta = 0.2f + 1.1f * float((k * 7) % 13) / 13.0f, phi = 2.4f * float(k);
                const glm::vec3 wo(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
                float r = 0.0f;
                neumip::offsetUv(*m.offset, uv, 0.0f, wo, &r);
                negative += r < 0.0f;
                sum += r;
            }
            std::printf("%s: r < 0 in %d of %d queries, mean r %.4f periods\n", argv[a], negative, kQueries, sum / kQueries);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "neumip-offset-depth: %s\n", e.what());
            return 1;
        }
    }
}
