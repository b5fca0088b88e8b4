#include "viewer/material_catalog.h"

#include <algorithm>

#include <fmt/format.h>

#include "material/material.h"

namespace fs = std::filesystem;

namespace neumip::viewer {

std::vector<fs::path> findMaterials(const std::vector<fs::path>& folders) {
    std::vector<fs::path> found;
    auto add = [&](const fs::path& p) {
        const fs::path canonical = fs::weakly_canonical(p);
        if (std::find(found.begin(), found.end(), canonical) == found.end()) found.push_back(canonical);
    };
    for (const fs::path& folder : folders) {
        std::error_code ec;
        if (!fs::is_directory(folder, ec)) continue;
        if (folder.extension() == ".neumip") {
            add(folder);
            continue;
        }
        std::vector<fs::path> inside;
        for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
            if (e.is_directory() && e.path().extension() == ".neumip") inside.push_back(e.path());
        std::sort(inside.begin(), inside.end());
        for (const fs::path& p : inside) add(p);
    }
    return found;
}

fs::path defaultMaterial(const std::vector<fs::path>& materials, const std::vector<fs::path>& searched) {
    for (const fs::path& m : materials)
        if (m.filename() == "wool_twisted.neumip") return m;
    if (!materials.empty()) return materials.front();
    std::string where;
    for (const fs::path& s : searched) where += (where.empty() ? "" : ", ") + s.string();
    throw MaterialError(fmt::format("no *.neumip material found in {} (give one on the command line)",
                                    where.empty() ? "(no folder)" : where));
}

}  // namespace neumip::viewer
