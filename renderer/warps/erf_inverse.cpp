#include "renderer/warps/erf_inverse.h"

#include <cmath>

namespace wb {
namespace {

constexpr double TwoOverSqrtPi = 1.12837916709551257390;
constexpr double Limit = 6.0;

// Giles 2010, "Approximating the erfinv function" (GPU Computing Gems),
// single-precision polynomial: relative error ~1e-7, refined below.
double erf_inverse_giles(double x) {
    double w = -std::log((1.0 - x) * (1.0 + x));
    double p;
    if (w < 5.0) {
        w -= 2.5;
        p = 2.81022636e-08;
        p = 3.43273939e-07 + p * w;
        p = -3.5233877e-06 + p * w;
        p = -4.39150654e-06 + p * w;
        p = 0.00021858087 + p * w;
        p = -0.00125372503 + p * w;
        p = -0.00417768164 + p * w;
        p = 0.246640727 + p * w;
        p = 1.50140941 + p * w;
    } else {
        w = std::sqrt(w) - 3.0;
        p = -0.000200214257;
        p = 0.000100950558 + p * w;
        p = 0.00134934322 + p * w;
        p = -0.00367342844 + p * w;
        p = 0.00573950773 + p * w;
        p = -0.0076224613 + p * w;
        p = 0.00943887047 + p * w;
        p = 1.00167406 + p * w;
        p = 2.83297682 + p * w;
    }
    return p * x;
}

}  // namespace

double erf_inverse_approx(double x) {
    if (!(x > -1.0)) return -Limit;
    if (!(x < 1.0)) return Limit;
    return std::fmax(-Limit, std::fmin(Limit, erf_inverse_giles(x)));
}

double erf_inverse(double x) {
    if (!(x > -1.0)) return -Limit;
    if (!(x < 1.0)) return Limit;
    double y = erf_inverse_giles(x);
    // One Newton step on erf(y) = x squares the relative error (1e-7 -> 1e-14).
    const double slope = TwoOverSqrtPi * std::exp(-y * y);
    if (slope > 0.0) y -= (std::erf(y) - x) / slope;
    return std::fmax(-Limit, std::fmin(Limit, y));
}

}  // namespace wb
