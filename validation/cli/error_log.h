// `warpbench render --reference REF.exr --error-log FILE.csv`: after every
// pass, the error of the image so far against a reference, for
// speed-versus-error plots.
#pragma once

#include "renderer/image/image.h"

#include <cstdio>
#include <string>

namespace wb::cli {

// Means over all pixels and the R, G, B channels.
struct ImageErrors {
    double rel_mse = 0;  // (x - ref)^2 / (ref + 0.01)^2, pbrt's relative MSE
    double mse = 0;
    double mae = 0;
};

// Throws InputError when the sizes differ.
ImageErrors image_errors(const Image& image, const Image& reference);

// Lines "seconds,spp,relmse,mse,mae" under a header; written to a temporary
// file and renamed onto `path` by finish(), so a crash leaves no half log.
class ErrorLog {
public:
    ErrorLog(const std::string& path, const std::string& reference_path);
    ~ErrorLog();
    ErrorLog(const ErrorLog&) = delete;
    ErrorLog& operator=(const ErrorLog&) = delete;

    void add(double seconds, uint32_t spp, const Image& image);
    void finish();
    const Image& reference() const { return reference_; }

private:
    std::string path_, temp_path_;
    Image reference_;
    std::FILE* file_ = nullptr;
};

}  // namespace wb::cli
