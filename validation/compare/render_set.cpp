#include "validation/compare/render_set.h"

#include "validation/stats/ttest.h"

#include <algorithm>
#include <cstring>

namespace wb::compare {

namespace {

bool identical(const Image& a, const Image& b) {
    return a.buffer_bytes() == b.buffer_bytes() && std::memcmp(a.data(), b.data(), a.buffer_bytes()) == 0;
}

std::vector<Image> colours_of(const std::vector<Image>& renders, const std::vector<std::string>& names) {
    if (renders.size() < 2)
        throw InputError(names.empty() ? std::string("test") : names.front(), 0,
                         "several independent renders are needed to estimate the variance (got one)");
    std::vector<Image> colours;
    for (size_t k = 0; k < renders.size(); ++k) {
        const std::string& name = k < names.size() ? names[k] : names.back();
        if (!renders[k].has_channels(RgbChannels)) throw InputError(name, 0, "expected an image with channels R, G, B");
        if (renders[k].width() != renders[0].width() || renders[k].height() != renders[0].height())
            throw SizeMismatch(name, 0, fmt::format("size {}x{} differs from the {}x{} of {}", renders[k].width(),
                                                    renders[k].height(), renders[0].width(), renders[0].height(),
                                                    names.front()));
        colours.push_back(renders[k].select(RgbChannels));
    }
    if (std::all_of(colours.begin() + 1, colours.end(), [&](const Image& c) { return identical(c, colours[0]); }))
        throw InputError(names.front(), 0,
                         fmt::format("all {} renders are bit-identical: the renderer does not vary its random "
                                     "numbers with the seed, so their spread says nothing about its noise",
                                     colours.size()));
    return colours;
}

}  // namespace

Image mean_of_renders(const std::vector<Image>& renders, const std::vector<std::string>& names) {
    const std::vector<Image> colours = colours_of(renders, names);
    std::vector<std::string> channels = RgbChannels;
    channels.insert(channels.end(), VarianceChannels.begin(), VarianceChannels.end());
    const int width = colours[0].width(), height = colours[0].height();
    const double k = double(colours.size());
    Image out(width, height, channels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                stats::OnlineMoments moments;
                for (const Image& r : colours) moments.add(r.at(x, y, c));
                out.at(x, y, c) = float(moments.mean());
                out.at(x, y, 3 + c) = float(moments.variance() / k);
            }
    return out;
}

ImagePair pair_of_renders(const std::vector<Image>& renders, const std::vector<std::string>& names,
                          const Image& reference, const std::string& reference_name) {
    ImagePair pair(mean_of_renders(renders, names), reference, names.front(), reference_name);
    pair.test_dof = double(renders.size()) - 1;
    for (const Image& r : renders) pair.test_renders.push_back(r.select(RgbChannels));
    // Every pixel holds K renders: counted in renders, the z-test's
    // neighbourhood floor pools the renders' spread over the pixels around
    // (a pixel whose K renders agree by chance, e.g. all missed a rare
    // contribution, borrows its neighbours' spread), and it shares no
    // per-sample variance with the reference, whose counts are samples.
    pair.test_samples = Image(pair.width(), pair.height(), {EffectiveSampleCountChannel});
    for (int y = 0; y < pair.height(); ++y)
        for (int x = 0; x < pair.width(); ++x) pair.test_samples.at(x, y, 0) = float(renders.size());
    return pair;
}

}  // namespace wb::compare
