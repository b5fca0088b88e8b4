#include "imaging/image.h"

#include <OpenImageIO/imageio.h>

namespace neumip {

Image readImage(const std::filesystem::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) throw ImageError(file.string() + ": cannot open image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Image image(spec.width, spec.height, spec.nchannels);
    image.channelNames = spec.channelnames;
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
        throw ImageError(file.string() + ": cannot read pixels: " + in->geterror());
    return image;
}

void writeImage(const std::filesystem::path& file, const Image& image, bool half) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw ImageError(file.string() + ": no writer for this file type: " + OIIO::geterror());
    const bool exr = file.extension() == ".exr";
    OIIO::TypeDesc type = exr ? (half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT) : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    if (!image.channelNames.empty()) {
        if (int(image.channelNames.size()) != image.channels)
            throw ImageError(file.string() + ": " + std::to_string(image.channelNames.size()) + " channel names for " +
                             std::to_string(image.channels) + " channels");
        spec.channelnames = image.channelNames;
    }
    if (exr) spec.attribute("compression", "zip");
    spec.attribute("DateTime", "");  // no write-time stamp: the same pixels give the same bytes
    if (!out->open(file.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !out->close())
        throw ImageError(file.string() + ": cannot write image: " + out->geterror());
}

}  // namespace neumip
