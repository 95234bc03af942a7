#pragma once
// The placement parameters target-add and target-transform share: one declaration each,
// so both read the same in help, journals and the GUI.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/targets.hpp"

namespace hexforge::operators {

inline const kernel::ParamDeclaration kTranslateParameter{.name = "translate",
                                                          .type = kernel::ParamType::Vec3,
                                                          .defaultValue = kernel::Vec3(0, 0, 0),
                                                          .help = "moved by this vector, last"};
inline const kernel::ParamDeclaration kRotateParameter{
    .name = "rotate",
    .type = kernel::ParamType::Vec3,
    .defaultValue = kernel::Vec3(0, 0, 0),
    .min = -360,
    .max = 360,
    .help = "rotated by these angles in degrees about x, then y, then z (through the origin), after scaling"};
inline const kernel::ParamDeclaration kScaleParameter{.name = "scale",
                                                      .type = kernel::ParamType::Real,
                                                      .defaultValue = 1.0,
                                                      .min = 1e-9,
                                                      .max = 1e9,
                                                      .help = "scaled about the origin by this factor, first"};

kernel::Placement placementFromParameters(const kernel::Parameters& parameters);

}  // namespace hexforge::operators
