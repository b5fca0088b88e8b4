#pragma once
// Which trained materials the viewer offers: every NAME.neumip folder in the searched folders.
#include <filesystem>
#include <vector>

namespace neumip::viewer {

// Every `*.neumip` folder directly inside each of `folders` (a folder that is itself a
// `.neumip` is taken as is), in folder order, sorted by name within a folder, without repeats.
// Folders that do not exist are skipped.
std::vector<std::filesystem::path> findMaterials(const std::vector<std::filesystem::path>& folders);

// The material opened when none is asked for: `wool_twisted.neumip` if it is among `materials`,
// else the first. Throws MaterialError naming the searched folders when `materials` is empty.
std::filesystem::path defaultMaterial(const std::vector<std::filesystem::path>& materials,
                                      const std::vector<std::filesystem::path>& searched);

}  // namespace neumip::viewer
