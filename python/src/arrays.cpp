#include "python/src/arrays.h"

#include "renderer/core/log.h"

#include <fmt/format.h>

namespace wb::python {
namespace {

std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += fmt::format("{}{}", i ? ", " : "", a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string expected_shape(py::ssize_t rows, py::ssize_t columns) {
    const std::string n = rows >= 0 ? std::to_string(rows) : "n";
    return columns > 0 ? fmt::format("({}, {})", n, columns) : fmt::format("({},)", n);
}

}  // namespace

DoubleArray as_doubles(const py::handle& value, const std::string& what) {
    const py::array a = py::array::ensure(value);
    if (!a) throw InputError(fmt::format("{}: expected a numpy array, got {}", what, std::string(py::str(py::type::of(value)))));
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
        throw InputError(fmt::format("{}: expected an array of real numbers, got dtype {}", what, std::string(py::str(a.dtype()))));
    return DoubleArray::ensure(a);
}

DoubleArray as_rows(const py::handle& value, const std::string& what, py::ssize_t columns, py::ssize_t rows,
                    py::ssize_t broadcast_rows) {
    DoubleArray a = as_doubles(value, what);
    if (broadcast_rows > 0 && columns > 0 && a.ndim() == 1 && a.shape(0) == columns) {
        DoubleArray out({broadcast_rows, columns});
        for (py::ssize_t i = 0; i < broadcast_rows; ++i)
            std::copy(a.data(), a.data() + columns, out.mutable_data() + i * columns);
        return out;
    }
    const bool shape_ok = columns > 0 ? a.ndim() == 2 && a.shape(1) == columns : a.ndim() == 1;
    if (!shape_ok || (rows >= 0 && a.shape(0) != rows))
        throw InputError(fmt::format("{}: expected shape {}, got {}", what, expected_shape(rows, columns), shape_text(a)));
    return a;
}

py::array_t<double> empty_rows(py::ssize_t n, py::ssize_t columns) {
    return columns > 0 ? py::array_t<double>({n, columns}) : py::array_t<double>(n);
}

py::array_t<float> channels_array(const Image& image, const std::vector<std::string>& names) {
    const py::ssize_t h = image.height(), w = image.width(), k = py::ssize_t(names.size());
    py::array_t<float> out = k == 1 ? py::array_t<float>({h, w}) : py::array_t<float>({h, w, k});
    std::vector<int> index;
    for (const std::string& name : names) index.push_back(*image.channel_index(name));
    float* dst = out.mutable_data();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c : index) *dst++ = image.at(x, y, c);
    return out;
}

void set_channels(Image& image, const py::handle& array, int first, int count, const std::string& what) {
    const DoubleArray a = as_doubles(array, what);
    const bool shape_ok = a.ndim() >= 2 && a.shape(0) == image.height() && a.shape(1) == image.width() &&
                          (count == 1 ? a.ndim() == 2 : a.ndim() == 3 && a.shape(2) == count);
    if (!shape_ok)
        throw InputError(fmt::format("{}: expected shape ({}, {}{}), got {}", what, image.height(), image.width(),
                                     count == 1 ? "" : fmt::format(", {}", count), shape_text(a)));
    const double* src = a.data();
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < count; ++c) image.at(x, y, first + c) = float(*src++);
}

Image rgb_image(const py::handle& array, const std::string& what) {
    const DoubleArray a = as_doubles(array, what);
    if (a.ndim() != 3 || a.shape(2) != 3)
        throw InputError(fmt::format("{}: expected an (h, w, 3) colour array, got shape {}", what, shape_text(a)));
    Image image(int(a.shape(1)), int(a.shape(0)), RgbChannels);
    set_channels(image, a, 0, 3, what);
    return image;
}

}  // namespace wb::python
