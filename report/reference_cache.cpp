#include "report/reference_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "reference/scene_render.h"

namespace neumip {
namespace fs = std::filesystem;
namespace {

std::string readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(file.string() + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The renderer's code: every source file of its folder, in name order.
std::string hashFolder(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<std::string> parts;
    for (const fs::path& f : files) {
        parts.push_back(f.filename().string());
        parts.push_back(readBytes(f));
    }
    return contentKey(parts);
}

// The shot as the reference renderer sees it: the material is its source.
Shot referenceShot(const Shot& shot) {
    Shot s = shot;
    s.material = fs::weakly_canonical(reference::resolveSourcePath(shot.material));
    s.output.clear();
    return s;
}

}  // namespace

std::string contentKey(const std::vector<std::string>& parts) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a 64 offset basis
    auto mix = [&](unsigned char byte) {
        h ^= byte;
        h *= 1099511628211ull;  // FNV prime
    };
    for (const std::string& p : parts) {
        for (unsigned char c : p) mix(c);
        mix(0xff);  // separator: ("ab", "c") and ("a", "bc") differ
    }
    return fmt::format("{:016x}", h);
}

ReferenceCache::ReferenceCache(ReferenceSettings settings) : settings_(std::move(settings)) {
    codeHash_ = hashFolder(settings_.rendererCode);
    fs::create_directories(settings_.folder);
}

std::string ReferenceCache::key(const Shot& shot, uint64_t seed) const {
    const Shot s = referenceShot(shot);
    nlohmann::json j = s.toJson(settings_.folder);
    // Neither the label nor where the source lies changes the image; its bytes do.
    j.erase("name");
    j.erase("material");
    j.erase("frames");
    return contentKey({j.dump(), readBytes(s.material), fmt::format("spp {} bounces {} seed {}", settings_.spp, settings_.bounces, seed),
                       codeHash_});
}

Image ReferenceCache::render(const Shot& shot, uint64_t seed) {
    const std::string k = key(shot, seed);
    const fs::path image = settings_.folder / (k + ".exr");
    if (fs::exists(image)) {
        ++reused_;
        return readImage(image);
    }
    const Shot s = referenceShot(shot);
    const fs::path scene = settings_.folder / (k + ".json");
    {
        std::ofstream out(scene);
        out << s.toJson(settings_.folder).dump(2) << "\n";
    }
    // Written under a temporary name and renamed, so an interrupted run leaves no entry.
    const fs::path partial = settings_.folder / (k + ".partial.exr");
    const std::string command = fmt::format("'{}' render '{}' --out '{}' --spp {} --bounces {} --threads {} --seed {} --no-progress",
                                            settings_.binary.string(), scene.string(), partial.string(), settings_.spp,
                                            settings_.bounces, settings_.threads, seed);
    const auto start = std::chrono::steady_clock::now();
    if (std::system(command.c_str()) != 0) throw std::runtime_error("reference render failed: " + command);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fs::rename(partial, image);
    ++rendered_;
    std::fprintf(stderr, "reference %s (%s, seed %llu) -> %s\n", shot.name.c_str(), s.material.filename().c_str(),
                 (unsigned long long)seed, image.filename().c_str());
    return readImage(image);
}

}  // namespace neumip
