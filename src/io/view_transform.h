// The PNG preview's view transforms (docs/output.md "View transforms"): scene-linear Rec.709
// colour to 8-bit display code values. The EXR is never transformed: it stays scene-linear.
#pragma once

#include <ryan/shot.h>

#include <cstddef>
#include <string>

namespace ryan::io {

// The OpenColorIO config the project ships (built into the program; docs/output.md prints
// it): scene reference ACES2065-1, a scene-linear Rec.709 colour space (the renderer's), one
// display "sRGB" with the views "Standard" and "Filmic" (the ACES 1.0 SDR-video output
// transform, from OpenColorIO's built-in transforms: no LUT files).
const std::string& ocioConfigText();

// Maps `pixels` straight-alpha linear RGB triplets, in place, to display-encoded values
// through `view`. Standard: the sRGB transfer function of the values clamped to [0, 1]
// (include/ryan/srgb.h, exact). Filmic: OpenColorIO's processor for the config's Filmic view.
void toDisplay(ViewTransform view, float* rgb, std::size_t pixels);

}  // namespace ryan::io
