// Multiple importance sampling weights for one sample of strategy a combined
// with one of strategy b (Veach and Guibas 1995, eqs. 8 and 9). Densities
// may be pre-multiplied by sample counts.
#pragma once

namespace wb {

enum class MisHeuristic : unsigned char { Balance, Power };

// Balance: w_a = p_a / (p_a + p_b). Power (beta = 2): w_a = p_a^2 / (p_a^2 + p_b^2).
inline float mis_weight(MisHeuristic heuristic, float pdf_a, float pdf_b) {
    if (heuristic == MisHeuristic::Power) {
        pdf_a *= pdf_a;
        pdf_b *= pdf_b;
    }
    const float sum = pdf_a + pdf_b;
    // Both zero only happens for samples that carry no radiance anyway.
    return sum > 0.0f ? pdf_a / sum : 0.0f;
}

}  // namespace wb
