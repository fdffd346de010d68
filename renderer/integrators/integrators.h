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

// Mitsuba's hide_emitters is not implemented: false (its default) is
// accepted, true is an InputError at the property's line.
inline void refuse_hide_emitters(const Properties& props) {
    if (props.get_bool("hide_emitters", false))
        props.fail("hide_emitters", "hide_emitters = true is not supported: emitters seen directly always count");
}

}  // namespace wb
