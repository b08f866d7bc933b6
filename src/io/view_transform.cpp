// The PNG preview's view transforms (view_transform.h). Standard is computed here; Filmic
// runs OpenColorIO in the module that also holds OpenImageIO (io/oiio_module.h), so that a
// process that writes no Filmic PNG never loads OpenColorIO.
#include "io/view_transform.h"

#include <ryan/error.h>
#include <ryan/srgb.h>

#include "io/oiio_module.h"

namespace ryan::io {

namespace {

// Built from OpenColorIO's built-in transforms only, so the config needs no files beside it.
// The Linear Rec.709 space reaches ACES2065-1 through ACEScg (AP1, Bradford-adapted D65 to
// D60), the way OpenColorIO's own ACES configs define it.
constexpr const char* kConfig = R"(ocio_profile_version: 2.1
name: ryanrender
description: ryanrender's PNG preview views (docs/output.md "View transforms")
search_path: ""
roles:
  default: Linear Rec.709
  scene_linear: Linear Rec.709
  aces_interchange: ACES2065-1
  cie_xyz_d65_interchange: CIE-XYZ-D65
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  sRGB:
    - !<View> {name: Standard, colorspace: sRGB}
    - !<View> {name: Filmic, view_transform: ACES 1.0 SDR-video, display_colorspace: sRGB - Display}
active_displays: []
active_views: []
view_transforms:
  - !<ViewTransform>
    name: ACES 1.0 SDR-video
    description: The ACES 1.0 output transform (RRT + ODT) for SDR video, a filmic tone scale
    from_scene_reference: !<BuiltinTransform> {style: ACES-OUTPUT - ACES2065-1_to_CIE-XYZ-D65 - SDR-VIDEO_1.0}
display_colorspaces:
  - !<ColorSpace>
    name: CIE-XYZ-D65
    isdata: false
  - !<ColorSpace>
    name: sRGB - Display
    isdata: false
    from_display_reference: !<BuiltinTransform> {style: DISPLAY - CIE-XYZ-D65_to_sRGB}
colorspaces:
  - !<ColorSpace>
    name: ACES2065-1
    isdata: false
  - !<ColorSpace>
    name: Linear Rec.709
    description: ryanrender's scene-linear colour (the EXR's)
    isdata: false
    to_scene_reference: !<GroupTransform>
      children:
        - !<BuiltinTransform> {style: UTILITY - ACES-AP1_to_LINEAR-REC709_BFD, direction: inverse}
        - !<BuiltinTransform> {style: ACEScg_to_ACES2065-1}
  - !<ColorSpace>
    name: sRGB
    description: Linear Rec.709 clamped to [0, 1] and sRGB-encoded (the Standard view)
    isdata: false
    from_scene_reference: !<GroupTransform>
      children:
        - !<ColorSpaceTransform> {src: ACES2065-1, dst: Linear Rec.709}
        - !<RangeTransform> {min_in_value: 0, max_in_value: 1, min_out_value: 0, max_out_value: 1}
        - !<ExponentWithLinearTransform> {gamma: 2.4, offset: 0.055, direction: inverse}
)";

}  // namespace

const std::string& ocioConfigText() {
  static const std::string text(kConfig);
  return text;
}

void toDisplay(ViewTransform view, float* rgb, std::size_t pixels) {
  if (view == ViewTransform::Standard) {
    for (std::size_t i = 0; i < pixels * 3; ++i) rgb[i] = linearToSrgb(rgb[i]);
    return;
  }
  try {
    callOiio([&](const OiioModule& m, char* error, std::size_t size) {
      return m.displayView(kConfig, "Linear Rec.709", "sRGB", "Filmic", rgb, pixels, error, size);
    });
  } catch (const std::exception& e) {
    throw RenderError(std::string("OpenColorIO: the Filmic view: ") + e.what());
  }
}

}  // namespace ryan::io
