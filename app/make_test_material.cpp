// neumip-make-test-material OUT.neumip: writes the deterministic synthetic material of
// material/test_material.h (for tests and goldens; trained materials live in materials/).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "material/test_material.h"

int main(int argc, char** argv) {
    CLI::App app{"Write the deterministic synthetic test material."};
    std::string out;
    neumip::TestMaterialOptions o;
    bool noOffset = false;
    app.add_option("out", out, "output folder (NAME.neumip)")->required();
    app.add_option("--resolution", o.resolution, "texels per period of level 0 (power of two)");
    app.add_option("--levels", o.levels, "pyramid levels");
    app.add_option("--channels", o.channels, "latent channels");
    app.add_option("--seed", o.seed, "random seed");
    app.add_option("--hidden", o.hidden, "width of the decoder's hidden layers")->check(CLI::Range(1, 1024));
    app.add_option("--offset-hidden", o.offsetHidden, "width of the offset network's hidden layers (0: --hidden)")->check(CLI::Range(0, 1024));
    app.add_flag("--no-offset", noOffset, "leave out the neural offset module");
    CLI11_PARSE(app, argc, argv);
    o.offset = !noOffset;
    try {
        neumip::Material m = neumip::makeTestMaterial(o);
        neumip::saveMaterial(m, out);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-make-test-material: %s\n", e.what());
        return 1;
    }
    return 0;
}
