// Several independent renders of one image, from a renderer that writes no
// variance (any external renderer): their mean is the test image, and the
// spread between them estimates the variance of that mean, with K - 1
// degrees of freedom (so the z-test uses Student's t, see z_test.h).
#pragma once

#include "validation/compare/image_pair.h"

#include <string>
#include <vector>

namespace wb::compare {

// R, G, B: the mean of the renders; variance.R/G/B: the sample variance of
// the renders over K (the variance of the mean). Throws InputError when
// fewer than two renders are given, when any lacks R, G, B, differs in size
// from the first (SizeMismatch), or when all are bit-identical (a renderer
// that ignores its seed: the spread would claim zero noise). `names` name
// the renders in messages.
Image mean_of_renders(const std::vector<Image>& renders, const std::vector<std::string>& names);

// The pair of that mean against `reference`, with the test's degrees of
// freedom K - 1 and the renders kept for the block and image-mean tests.
ImagePair pair_of_renders(const std::vector<Image>& renders, const std::vector<std::string>& names,
                          const Image& reference, const std::string& reference_name);

}  // namespace wb::compare
