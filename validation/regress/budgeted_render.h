// Rendering one case's image within its budget (samples or seconds).
#pragma once

#include "renderer/render/render.h"
#include "validation/regress/suite.h"

#include <atomic>
#include <functional>

namespace wb::regress {

// Renders a prepared scene with the given options (always with variance).
using RenderFunction = std::function<RenderResult(const RenderOptions&)>;

// Prepares the renders of one case's scene with one integrator. The runner
// takes it as a parameter so that tests can substitute synthetic images.
using SceneRenderer = std::function<RenderFunction(const SuiteCase&, const RenderSpec&)>;

// The scene file of the case, loaded once, with the spec's integrator.
RenderFunction prepare_scene_render(const SuiteCase& c, const RenderSpec& spec);

// Renders `budget.spp` samples, or as many one-sample passes as fit in
// `budget.seconds` (the pass in flight when time runs out is dropped).
// Setting `cancel` stops it early too; the result is then marked partial.
RenderResult render_within(const RenderFunction& render, const Budget& budget, uint64_t seed,
                           const std::atomic<bool>* cancel = nullptr);

}  // namespace wb::regress
