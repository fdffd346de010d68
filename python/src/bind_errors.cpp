#include "python/src/bindings.h"

#include "renderer/core/log.h"

namespace wb::python {

void bind_errors(pybind11::module_& m) {
    // A ValueError, so that `except ValueError` catches bad input too.
    static pybind11::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
    input_error.doc() = "Bad input (an unknown name, a malformed file, an array of the wrong shape); the message is the C++ one.";
    pybind11::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            PyErr_SetString(input_error.ptr(), e.what());
        }
    });
}

}  // namespace wb::python
