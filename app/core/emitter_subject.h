// An emitter as the explorer shows it: the directions sample() draws from
// the reference point (checks::sample_emitter_direction: sample() and the
// shadow test hidden(), what the chi2 test's batches count), the solid-angle pdf (checks::emitter_solid_angle_pdf)
// as its value, and the light's outline projected on the sphere of
// directions around the reference point.
#pragma once

#include "app/core/subject.h"
#include "validation/checks/emitter_checks.h"

namespace wb::gui {

// The light and reference point of an emitter selection, built by the
// function `warpbench chi2 --emitter` uses (checks::emitter_view).
checks::EmitterView emitter_view(const Selection& selection);

// Throws wb::InputError for an unknown emitter or a bad placement.
std::unique_ptr<Subject> make_emitter_subject(const Selection& selection);

}  // namespace wb::gui
