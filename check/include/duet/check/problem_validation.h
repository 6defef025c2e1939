// duet — geometric validation of problems (obstacles), on top of core's reader.
//
// Layering (DESIGN §2): core's reader checks everything that is plain arithmetic on
// the model (fields, radii, names, table containment, footprint overlap between
// objects, reach). Whether an object footprint meets an obstacle polygon needs
// geometry, which core must not depend on; duet_check (core + geometry) adds it.
// Programs read problems through duet::check::readProblemFile to get both.
#pragma once

#include <filesystem>
#include <string>

#include "duet/core/model.h"

namespace duet::check {

/// Throw core::InputError (file `file`, pointer /objects/i/start or /goal) when the
/// footprint disc of an object's start or goal meets an obstacle (interior or
/// boundary: distance from the centre to the closed polygon < radius, or the centre
/// inside it). O(n * total obstacle vertices).
/// Kuka domain: the same for blocks: the object's footprint circle (Object::radius)
/// meets the block's turned rectangle (distance < radius) while the height ranges
/// [z, z + size_z] and [centre.z - size_z/2, centre.z + size_z/2] overlap. O(n * blocks).
/// And the homes: /arms/k/home must be the tool point at the home joints (forward
/// kinematics, within 1 mm), and the home configurations must be collision-free
/// (check/kuka_scene.h: table, blocks, self, the other arm).
void validateProblemGeometry(const core::Problem& problem, const std::string& file);

/// core::readProblemFile followed by validateProblemGeometry.
core::Problem readProblemFile(const std::filesystem::path& path);

}  // namespace duet::check
