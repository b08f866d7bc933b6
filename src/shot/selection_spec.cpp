// `weights.materials` and `weights.joints` (selection_spec.h).
#include "shot/selection_spec.h"

#include "shot/constraint_spec.h"
#include "shot/lackey_keys.h"
#include "shot/projection_spec.h"

#include <fmt/format.h>

namespace ryan::shot {

void readMaterials(const Field& f, LackeySpec& spec) {
  spec.lackey.materials = readNames(f);
  spec.materialsWhere = f.where();
}

void readJoints(const Field& f, LackeySpec& spec) {
  JointWeight j;
  LackeyKeys& k = spec.keys;
  spec.jointsWhere = f.where();
  if (f.isMap()) {
    const Map m = f.asMap(lackeyKeys("weights.joints"));
    const Field names = m.require("names", " (joint node names or globs)");
    j.names = readNames(names);
    spec.jointsWhere = names.where();
    if (const Field v = m["children"]) j.children = v.asBool();
    const NumberRange share = NumberRange::between(0, 1, false, false);
    if (const Field v = m["low"]) k.jointsLow = v.asKeyed<double>(share);
    if (const Field v = m["high"]) k.jointsHigh = v.asKeyed<double>(share);
    j.falloff = readFalloff(m["falloff"], j.falloff);
  } else {
    j.names = readNames(f);  // the short form: the names alone
  }
  if (j.names.empty()) f.fail("expected at least one joint name");
  spec.lackey.joints = std::move(j);
}

}  // namespace ryan::shot
