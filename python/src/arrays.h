// numpy <-> C++ for the bindings: shape and dtype checks that raise
// InputError (warpbench.InputError) with a message naming the argument, and
// copies between arrays and Eigen vectors / images.
#pragma once

#include "renderer/core/math.h"
#include "renderer/image/image.h"
#include "validation/stats/domain.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace wb::python {

namespace py = pybind11;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// `value` as a C-contiguous float64 array; InputError unless it holds real
// numbers (bool, int or float dtype).
DoubleArray as_doubles(const py::handle& value, const std::string& what);
// `value` as float64 of shape (n, columns) (columns 0: shape (n,)); a 1-D
// array of `columns` values is one row when `broadcast_rows` > 0, repeated
// that many times. InputError names `what` and the shapes.
DoubleArray as_rows(const py::handle& value, const std::string& what, py::ssize_t columns,
                    py::ssize_t rows = -1, py::ssize_t broadcast_rows = 0);

// Row i of an (n, 3) array as a vector.
inline Vector3f row3f(const DoubleArray& a, py::ssize_t i) {
    const double* p = a.data() + 3 * i;
    return {float(p[0]), float(p[1]), float(p[2])};
}

py::array_t<double> empty_rows(py::ssize_t n, py::ssize_t columns);

// An image's channels `names` (in this order) as an (h, w, k) float32 array,
// or (h, w) when there is one.
py::array_t<float> channels_array(const Image& image, const std::vector<std::string>& names);
// An (h, w, 3) or (h, w) array written into `image`'s channels starting at
// `first`; InputError when its shape is not the image's.
void set_channels(Image& image, const py::handle& array, int first, int count, const std::string& what);
// An (h, w, 3) colour array as an image with channels R, G, B.
Image rgb_image(const py::handle& array, const std::string& what);

}  // namespace wb::python
