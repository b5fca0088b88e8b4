#pragma once
// The material on screen. Loading a new one either succeeds and replaces it, or fails and keeps
// the last good one with the error to show (a broken file never leaves the viewer without a
// material).
#include <filesystem>
#include <memory>
#include <string>

#include "material/material.h"

namespace neumip::viewer {

class MaterialSlot {
public:
    // true: `folder` loaded and is now current (the slot lets go of the previous one; re-upload it).
    // false: current() is unchanged and error() says why.
    bool load(const std::filesystem::path& folder);
    // A material loaded elsewhere (the background loader) becomes current.
    void adopt(std::shared_ptr<const Material> material, const std::filesystem::path& folder);
    const Material* current() const { return current_.get(); }
    // Shared: a renderer on another thread may still read the previous one.
    const std::shared_ptr<const Material>& shared() const { return current_; }
    void setError(std::string error) { error_ = std::move(error); }
    const std::filesystem::path& path() const { return path_; }
    const std::string& error() const { return error_; }
    void clearError() { error_.clear(); }

private:
    std::shared_ptr<const Material> current_;
    std::filesystem::path path_;
    std::string error_;
};

}  // namespace neumip::viewer
