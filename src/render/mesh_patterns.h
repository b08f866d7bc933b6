// Names the shot gives for mesh nodes (a lackey's selection, constraint objects, subdivision
// rules, per-object illumination, a ghost's objects) are checked against the scene before the
// first frame: a typo would otherwise select nothing, silently.
#pragma once

#include <ryan/error.h>
#include <ryan/scene.h>

#include <string>
#include <vector>

namespace ryan {

// Whether the glob `pattern` matches the node name of some mesh of `scene`.
bool anyMeshMatches(const Scene& scene, const std::string& pattern);

// Throws InputError for the first of `patterns` that matches no mesh node:
// "shot.yaml:LINE:COL: key 'KEY': 'PATTERN' matches no mesh node in SCENE (mesh nodes: ...)".
// Where the parser gave no key (a shot built in code) `what` names the setting instead, after
// the location when there is one.
void requireMeshMatches(const std::vector<std::string>& patterns, const Scene& scene,
                        const SourceLocation& where, const std::string& what);

}  // namespace ryan
