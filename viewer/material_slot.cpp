#include "viewer/material_slot.h"

namespace neumip::viewer {

bool MaterialSlot::load(const std::filesystem::path& folder) {
    try {
        auto loaded = std::make_shared<const Material>(loadMaterial(folder));
        current_ = std::move(loaded);
        path_ = folder;
        error_.clear();
        return true;
    } catch (const std::exception& e) {  // MaterialError, and ImageError from the EXR reader
        error_ = e.what();
        return false;
    }
}

void MaterialSlot::adopt(std::shared_ptr<const Material> material, const std::filesystem::path& folder) {
    current_ = std::move(material);
    path_ = folder;
    error_.clear();
}

}  // namespace neumip::viewer
