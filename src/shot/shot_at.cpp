// A shot's keyed values at a frame (docs/shot-format.md "Keyframes"), and the shot a ghost
// shows ("Ghosts"): the shot as read, its keys evaluated and checked, no YAML involved.
#include <ryan/shot.h>

#include "shot/camera_spec.h"
#include "shot/constraint_spec.h"
#include "shot/evaluation.h"
#include "shot/ghost_spec.h"
#include "shot/lackey_keys.h"
#include "shot/light_spec.h"
#include "shot/projection_spec.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace ryan {

namespace shot {

void evaluateShot(Shot& s, const Evaluation& at) {
  evaluateCamera(s.camera.keys, at, s.camera);
  if (s.overview) evaluateCamera(s.overview->keys, at, *s.overview);
  for (std::size_t i = 0; i < s.lightKeys.size(); ++i)
    evaluateLight(s.lightKeys[i], at, s.lightUnits, s.lights[i]);
  if (s.renderKeys.exposure)
    s.render.exposure = float(Sample(*s.renderKeys.exposure, at).number(kExposureStops));
  for (LackeySpec& l : s.lackeys) evaluateLackey(l, at);
  for (ConstraintSpec& c : s.constraints) evaluateConstraint(c, at);
  for (GhostSpec& g : s.ghosts) evaluateGhost(g, at);
  s.evaluatedFrame = at.frame;
}

Shot shotForGhost(const Shot& shot, const GhostSpec& ghost, int frame, bool perFrame) {
  const double shown = double(frame) + ghost.offset;
  Evaluation at{shown, perFrame && shot.keyed, ""};
  if (ghost.parameter.empty()) {
    if (!shot.keyed) return shot;
    at.note = fmt::format(" (for ghost '{}' ({}), which shows frame {} at frame {})", ghost.name,
                          ghost.where.str(), shown, frame);
    Shot s = shot;
    evaluateShot(s, at);
    return s;
  }
  at.note = fmt::format(
      " (for ghost '{}' ({}), setting '{}' of lackey '{}' to [{}]{})", ghost.name,
      ghost.where.str(), ghost.parameter, ghost.lackey, fmt::join(ghost.value, ", "),
      ghost.offset == 0.0 ? "" : fmt::format(", which shows frame {} at frame {}", shown, frame));
  // A shot built in code has no keys to change.
  if (shot.file.empty())
    throw InputError(ghost.where,
                     fmt::format("ghost '{}': a parameter ghost needs a shot file", ghost.name));
  Shot s = shot;
  const auto lackey = std::find_if(s.lackeys.begin(), s.lackeys.end(), [&](const LackeySpec& l) {
    return l.lackey.name == ghost.lackey;
  });
  if (lackey == s.lackeys.end())
    throw InputError(ghost.lackeyWhere, fmt::format("no lackey named '{}'", ghost.lackey));
  setLackeyParameter(*lackey, ghost, at);
  evaluateShot(s, at);
  return s;
}

}  // namespace shot

Shot Shot::at(double frame) const {
  if (!keyed) return *this;
  Shot s = *this;
  shot::evaluateShot(s, shot::Evaluation{frame, true, ""});
  return s;
}

Shot Shot::ghostAt(const GhostSpec& ghost, int frame) const {
  return shot::shotForGhost(*this, ghost, frame, true);
}

}  // namespace ryan
