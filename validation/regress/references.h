// Reference images of a suite: read for every comparison, written only by
// --update-references (EXR with variance, plus a JSON sidecar saying how it
// was made), atomically.
#pragma once

#include "renderer/image/exr.h"
#include "renderer/render/render.h"
#include "validation/regress/suite.h"

#include <string>

namespace wb::regress {

// Raised when a case's reference file does not exist.
class MissingReference : public InputError {
public:
    using InputError::InputError;
};

// The sidecar of reference.exr is reference.json.
std::string sidecar_path(const std::string& reference);

// Throws MissingReference (with a hint how to create it) or InputError.
ExrFile load_reference(const SuiteCase& c);

// Writes the reference EXR and its sidecar, each via temp file + rename.
void write_reference(const SuiteCase& c, const RenderResult& result);

}  // namespace wb::regress
