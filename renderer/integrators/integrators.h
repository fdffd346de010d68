// Constructors of the individual integrators, used by create_integrator
// (integrator.cpp). Each reads its parameters in canonical names.
#pragma once

#include "renderer/integrators/integrator.h"

namespace wb {

std::unique_ptr<Integrator> make_normals_integrator(const Properties& props);
std::unique_ptr<Integrator> make_depth_integrator(const Properties& props);
std::unique_ptr<Integrator> make_simple_integrator(const Properties& props);
std::unique_ptr<Integrator> make_ao_integrator(const Properties& props);
std::unique_ptr<Integrator> make_whitted_integrator(const Properties& props);
std::unique_ptr<Integrator> make_path_mats_integrator(const Properties& props);
std::unique_ptr<Integrator> make_path_ems_integrator(const Properties& props);
std::unique_ptr<Integrator> make_path_mis_integrator(const Properties& props);
std::unique_ptr<Integrator> make_direct_integrator(const Properties& props);
std::unique_ptr<Integrator> make_mitsuba_path_integrator(const Properties& props);

}  // namespace wb
