#include "renderer/image/exr.h"

#include "renderer/core/log.h"
#include "renderer/image/atomic_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <exception>
#include <filesystem>

namespace wb {
namespace {

// Slice of channel `c` of an interleaved image whose data window starts at `origin`.
Imf::Slice channel_slice(float* data, const Image& image, int c, const Imath::V2i& origin) {
    const size_t x_stride = sizeof(float) * static_cast<size_t>(image.channel_count());
    const size_t y_stride = x_stride * static_cast<size_t>(image.width());
    // OpenEXR addresses pixel (x, y) as base + x * xStride + y * yStride with
    // absolute data-window coordinates; shift the base accordingly (as
    // integers, to keep the arithmetic well defined).
    const auto base = reinterpret_cast<intptr_t>(data + c) - static_cast<intptr_t>(origin.x * x_stride) -
                      static_cast<intptr_t>(origin.y * y_stride);
    return Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(base), x_stride, y_stride);
}

void add_attributes(Imf::Header& header, const RenderAttributes& a) {
    if (a.spp) header.insert("spp", Imf::IntAttribute(*a.spp));
    if (a.seconds) header.insert("seconds", Imf::FloatAttribute(*a.seconds));
    if (a.seed) header.insert("seed", Imf::StringAttribute(std::to_string(*a.seed)));
    if (a.integrator) header.insert("integrator", Imf::StringAttribute(*a.integrator));
    if (a.partial) header.insert("partial", Imf::IntAttribute(*a.partial ? 1 : 0));
}

template <typename Attribute>
const Attribute* find_attribute(const Imf::Header& header, const char* name) {
    return header.findTypedAttribute<Attribute>(name);
}

RenderAttributes read_attributes(const Imf::Header& header, const std::string& path) {
    RenderAttributes a;
    if (const auto* spp = find_attribute<Imf::IntAttribute>(header, "spp")) a.spp = spp->value();
    if (const auto* s = find_attribute<Imf::FloatAttribute>(header, "seconds")) a.seconds = s->value();
    if (const auto* seed = find_attribute<Imf::StringAttribute>(header, "seed")) {
        try {
            a.seed = std::stoull(seed->value());
        } catch (const std::exception&) {
            throw InputError(path, 0, fmt::format("header attribute 'seed' = '{}' is not an integer", seed->value()));
        }
    }
    if (const auto* name = find_attribute<Imf::StringAttribute>(header, "integrator")) a.integrator = name->value();
    if (const auto* partial = find_attribute<Imf::IntAttribute>(header, "partial")) a.partial = partial->value() != 0;
    return a;
}

// Render-layout channels first, in layout order, then the others by name.
std::vector<std::string> ordered_channel_names(const Imf::ChannelList& list) {
    std::vector<std::string> layout = RgbChannels;
    layout.insert(layout.end(), VarianceChannels.begin(), VarianceChannels.end());
    layout.push_back(EffectiveSampleCountChannel);
    std::vector<std::string> names;
    for (const auto& name : layout)
        if (list.findChannel(name)) names.push_back(name);
    for (auto it = list.begin(); it != list.end(); ++it)
        if (std::find(layout.begin(), layout.end(), it.name()) == layout.end()) names.emplace_back(it.name());
    return names;
}

}  // namespace

void write_exr(const std::string& path, const Image& image, const RenderAttributes& attributes) {
    if (image.width() <= 0 || image.height() <= 0 || image.channel_count() == 0)
        throw InputError(path, 0, "cannot write an empty image");
    write_file_atomically(path, [&](const std::string& temp) {
        Imf::Header header(image.width(), image.height());
        add_attributes(header, attributes);
        Imf::FrameBuffer frame;
        // OpenEXR writes from a non-const buffer pointer but only reads it.
        auto* data = const_cast<float*>(image.data());
        for (int c = 0; c < image.channel_count(); ++c) {
            header.channels().insert(image.channels()[c], Imf::Channel(Imf::FLOAT));
            frame.insert(image.channels()[c], channel_slice(data, image, c, {0, 0}));
        }
        try {
            Imf::OutputFile file(temp.c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(image.height());
        } catch (const std::exception& e) {
            throw InputError(path, 0, fmt::format("cannot write OpenEXR file: {}", e.what()));
        }
    });
}

ExrFile read_exr(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path, 0, "no such image file");
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
        ExrFile out{Image(width, height, ordered_channel_names(file.header().channels())),
                    read_attributes(file.header(), path)};
        Imf::FrameBuffer frame;
        for (int c = 0; c < out.image.channel_count(); ++c)
            frame.insert(out.image.channels()[c], channel_slice(out.image.data(), out.image, c, window.min));
        file.setFrameBuffer(frame);
        // A truncated file has scan lines missing; OpenEXR then throws here.
        file.readPixels(window.min.y, window.max.y);
        return out;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path, 0, fmt::format("not a readable OpenEXR file: {}", e.what()));
    }
}

}  // namespace wb
