// duet — reading problems completely: core's reader plus the geometric validation.
//
// Layering (DESIGN §2): core's reader (core::parseProblem, core::parseProblemFile)
// checks everything that is plain arithmetic on the model (schema, fields, radii, names,
// table containment, footprint overlap between objects, reach). Whether an object
// footprint meets an obstacle polygon or a block, and whether a Kuka home agrees with
// the kinematics, needs geometry, which core must not depend on; duet_scene (core +
// geometry) adds it. Programs read problems through scene::readProblemFile to get both.
#pragma once

#include <filesystem>
#include <string>

#include "duet/core/model.h"

namespace duet::scene {

/// Throw core::InputError (file `file`, pointer /objects/i/start or /goal) when the
/// footprint disc of an object's start or goal meets an obstacle (interior or
/// boundary: distance from the centre to the closed polygon < radius, or the centre
/// inside it). O(n * total obstacle vertices).
/// Kuka domain: the same for blocks: the object's footprint circle (Object::radius)
/// meets the block's turned rectangle (distance < radius) while the height ranges
/// [z, z + size_z] and [centre.z - size_z/2, centre.z + size_z/2] overlap. O(n * blocks).
/// And the homes: /arms/k/home must be the tool point at the home joints (forward
/// kinematics, within 1 mm), and the home configurations must be collision-free
/// (scene/kuka_scene.h: table, blocks, self, the other arm).
void validateProblemGeometry(const core::Problem& problem, const std::string& file);

/// Read a problem file and validate it completely: core::parseProblemFile (the file can
/// be opened, JSON, schema and model-level semantics), then validateProblemGeometry.
/// Throws core::InputError naming the file, the JSON pointer and the value. This is the
/// reader every program uses.
core::Problem readProblemFile(const std::filesystem::path& path);

}  // namespace duet::scene
