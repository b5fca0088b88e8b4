#include "material/texture_io.h"

#include <OpenImageIO/imageio.h>

#include <fmt/format.h>

#include <string>

namespace neumip {
namespace {

// File rows run top (high v) to bottom; Texture rows run bottom (low v) to top.
std::vector<float> flipRows(const std::vector<float>& data, int width, int height, int channels) {
    std::vector<float> out(data.size());
    const size_t row = size_t(width) * channels;
    for (int r = 0; r < height; ++r)
        std::copy_n(data.begin() + r * row, row, out.begin() + (height - 1 - r) * row);
    return out;
}

}  // namespace

Texture boxDownsample(const Texture& t) {
    Texture out;
    out.size = std::max(1, t.size / 2);
    out.channels = t.channels;
    out.texels.resize(size_t(out.size) * out.size * t.channels);
    for (int j = 0; j < out.size; ++j)
        for (int i = 0; i < out.size; ++i)
            for (int c = 0; c < t.channels; ++c) {
                const int i0 = (2 * i) % t.size, i1 = (2 * i + 1) % t.size;
                const int j0 = (2 * j) % t.size, j1 = (2 * j + 1) % t.size;
                out.at(i, j, c) = 0.25f * (t.at(i0, j0, c) + t.at(i1, j0, c) + t.at(i0, j1, c) + t.at(i1, j1, c));
            }
    return out;
}

std::vector<Texture> readMipmappedExr(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file)) throw MaterialError(file.string() + ": file not found");
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw MaterialError(file.string() + ": cannot open: " + OIIO::geterror());
    std::vector<Texture> levels;
    for (int mip = 0; in->seek_subimage(0, mip); ++mip) {
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.width != spec.height)
            throw MaterialError(file.string() + ": MIP level " + std::to_string(mip) + " is " +
                                std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", not square");
        Texture t;
        t.size = spec.width;
        t.channels = spec.nchannels;
        std::vector<float> data(size_t(spec.width) * spec.height * spec.nchannels);
        if (!in->read_image(0, mip, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
            throw MaterialError(file.string() + ": cannot read MIP level " + std::to_string(mip) + ": " +
                                in->geterror());
        t.texels = flipRows(data, spec.width, spec.height, spec.nchannels);
        levels.push_back(std::move(t));
    }
    if (levels.empty()) throw MaterialError(file.string() + ": no image data");
    return levels;
}

void writeMipmappedExr(const std::filesystem::path& file, const std::vector<Texture>& levels,
                       const char* channelPrefix, bool half) {
    std::vector<Texture> chain = levels;
    while (chain.back().size > 1) chain.push_back(boxDownsample(chain.back()));

    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw MaterialError(file.string() + ": no EXR writer: " + OIIO::geterror());
    const int channels = chain[0].channels;
    const int tile = std::min(64, chain[0].size);
    for (size_t s = 0; s < chain.size(); ++s) {
        OIIO::ImageSpec spec(chain[s].size, chain[s].size, channels, half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
        spec.tile_width = spec.tile_height = tile;
        spec.attribute("compression", "zip");
        spec.attribute("DateTime", "");  // no write-time stamp: the same material gives the same bytes
        spec.attribute("openexr:levelmode", 1);  // MIPMAP_LEVELS
        spec.attribute("textureformat", "Plain Texture");  // what makes the EXR writer accept MIP levels
        spec.channelnames.clear();
        for (int c = 0; c < channels; ++c) spec.channelnames.push_back(fmt::format("{}{:02d}", channelPrefix, c));  // EXR sorts channel names: pad
        const auto mode = s == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendMIPLevel;
        if (!out->open(file.string(), spec, mode))
            throw MaterialError(file.string() + ": cannot write: " + out->geterror());
        const std::vector<float> rows = flipRows(chain[s].texels, chain[s].size, chain[s].size, channels);
        if (!out->write_image(OIIO::TypeDesc::FLOAT, rows.data()))
            throw MaterialError(file.string() + ": cannot write MIP level " + std::to_string(s) + ": " + out->geterror());
    }
    out->close();
}

}  // namespace neumip
