#include "validation/compare/comparison.h"

#include "renderer/image/png.h"
#include "validation/compare/error_maps.h"
#include "validation/compare/false_color.h"

#include <cmath>
#include <filesystem>

namespace wb::compare {

Comparison compare(const ImagePair& images, const ZTestOptions& options) {
    return {compute_metrics(images), z_test(images, options)};
}

Image rejection_map(const ZTestResult& z_test) {
    const Image& p = z_test.p_values;
    Image map(p.width(), p.height(), {"Y"});
    const double threshold = -std::log10(z_test.significance);
    for (int y = 0; y < p.height(); ++y)
        for (int x = 0; x < p.width(); ++x) {
            const double smallest = std::min({p.at(x, y, 0), p.at(x, y, 1), p.at(x, y, 2)});
            map.at(x, y, 0) = float(-std::log10(std::max(smallest, 1e-300)) / threshold);
        }
    return map;
}

ComparisonImages write_comparison_images(const std::string& directory, const ImagePair& images,
                                         const Comparison& comparison) {
    namespace fs = std::filesystem;
    fs::create_directories(directory);
    const auto path = [&](const std::string& name) { return (fs::path(directory) / name).string(); };
    ComparisonImages files{"test.png", "reference.png", "pvalues.png", {}};
    write_png(path(files.test), images.test);
    write_png(path(files.reference), images.reference);
    write_png(path(files.p_values), false_color(rejection_map(comparison.z_test), {0, 1}, Palette::Sequential));
    for (ErrorMetric metric : AllErrorMetrics) {
        const Image map = error_map(images, metric);
        const Palette palette = is_signed(metric) ? Palette::Diverging : Palette::Sequential;
        const std::string file = "error_" + metric_name(metric) + ".png";
        write_png(path(file), false_color(map, robust_range(map, is_signed(metric)), palette));
        files.error_maps.emplace_back(metric_name(metric), file);
    }
    return files;
}

}  // namespace wb::compare
