#include "validation/cli/error_log.h"

#include "renderer/core/log.h"
#include "renderer/image/exr.h"

#include <filesystem>

namespace wb::cli {

ImageErrors image_errors(const Image& image, const Image& reference) {
    if (image.width() != reference.width() || image.height() != reference.height())
        throw InputError(fmt::format("the reference is {}x{} but the image is {}x{}", reference.width(),
                                     reference.height(), image.width(), image.height()));
    ImageErrors e;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const double ref = reference.at(x, y, c);
                const double diff = static_cast<double>(image.at(x, y, c)) - ref;
                e.mse += diff * diff;
                e.mae += std::abs(diff);
                // pbrt-v4's relative MSE: the 0.01 keeps black pixels finite.
                e.rel_mse += diff * diff / sqr(ref + 0.01);
            }
    const double n = 3.0 * image.width() * image.height();
    e.mse /= n;
    e.mae /= n;
    e.rel_mse /= n;
    return e;
}

ErrorLog::ErrorLog(const std::string& path, const std::string& reference_path)
    : path_(path), temp_path_(path + ".tmp"), reference_(read_exr(reference_path).image.select(RgbChannels)) {
    file_ = std::fopen(temp_path_.c_str(), "w");
    if (!file_) throw InputError(path, 0, "cannot write the error log");
    std::fprintf(file_, "seconds,spp,relmse,mse,mae\n");
}

ErrorLog::~ErrorLog() {
    if (!file_) return;
    std::fclose(file_);
    std::remove(temp_path_.c_str());
}

void ErrorLog::add(double seconds, uint32_t spp, const Image& image) {
    const ImageErrors e = image_errors(image, reference_);
    std::fprintf(file_, "%.6f,%u,%.9g,%.9g,%.9g\n", seconds, spp, e.rel_mse, e.mse, e.mae);
}

void ErrorLog::finish() {
    const bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    std::error_code error;
    if (ok) std::filesystem::rename(temp_path_, path_, error);
    if (!ok || error) throw InputError(path_, 0, "cannot write the error log");
}

}  // namespace wb::cli
