// A lackey's selection by material and by skin joint (`weights.materials`, `weights.joints`;
// docs/shot-format.md): read here, resolved against the scene by the job.
#pragma once

#include <ryan/shot.h>

#include "shot/schema.h"

namespace ryan::shot {

// `weights.materials: [GLOB, ...]` (or one name).
void readMaterials(const Field& f, LackeySpec& spec);

// `weights.joints: [NAME, ...]` or `{names: [...], children: bool, low, high, falloff}`.
void readJoints(const Field& f, LackeySpec& spec);

}  // namespace ryan::shot
