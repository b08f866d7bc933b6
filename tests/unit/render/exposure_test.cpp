// `render.exposure` (docs/shot-format.md "render"): the film's colour, background included,
// times 2^stops; alpha and the AOVs as they were.
#include <gtest/gtest.h>

#include <cmath>

#include "render/film.h"
#include "scenes.h"

namespace ryan {
namespace {

using testing::diffuse;
using testing::directional;
using testing::quadZ;
using testing::settings;
using testing::topCamera;

// A white quad under a 3 W/m² sun, half of the frame, over a grey background.
Film renderQuad(float exposure) {
  Scene scene;
  scene.materials.push_back(diffuse(glm::vec3(1.0f)));
  scene.meshes.push_back(quadZ(-1, -10, 10, 10, 0.0f, 0));
  testing::finish(scene);
  RenderSettings rs = settings(16, 16, 1);
  rs.background = glm::vec3(0.25f);
  rs.aovs = {Aov::Depth, Aov::Albedo};
  rs.exposure = exposure;
  return testing::render(scene, {directional({0, 0, -1}, 3.0f)}, topCamera(5.0f, 0.5f), rs);
}

TEST(Exposure, ScalesColourByTwoToTheStopsAndNothingElse) {
  const Film base = renderQuad(0.0f);
  const Film up = renderQuad(1.5f);
  const Film down = renderQuad(-2.0f);
  const float k = std::exp2(1.5f);
  int lit = 0, background = 0;
  for (std::size_t i = 0; i < base.color.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_FLOAT_EQ(up.color[i][c], base.color[i][c] * k) << i;
      EXPECT_FLOAT_EQ(down.color[i][c], base.color[i][c] * 0.25f) << i;
    }
    EXPECT_EQ(up.color[i].w, base.color[i].w);
    EXPECT_EQ(up.depth[i], base.depth[i]);
    EXPECT_EQ(up.albedo[i], base.albedo[i]);
    lit += base.color[i].w == 1.0f && base.color[i].x > 0.5f;
    background += base.color[i].w == 0.0f && base.color[i].x == 0.25f;
  }
  EXPECT_GT(lit, 0);  // both the lit quad and the background were scaled
  EXPECT_GT(background, 0);
}

TEST(Exposure, ZeroStopsLeaveTheFilmAsItIs) {
  Film film;
  film.width = 2;
  film.height = 1;
  film.color = {glm::vec4(0.1f, 0.2f, 0.3f, 0.5f), glm::vec4(7.0f, 0.0f, 1e-3f, 1.0f)};
  const std::vector<glm::vec4> before = film.color;
  render::applyExposure(film, 0.0f);
  EXPECT_EQ(film.color, before);
  render::applyExposure(film, -1.0f);
  EXPECT_EQ(film.color[1], glm::vec4(3.5f, 0.0f, 5e-4f, 1.0f));
}

}  // namespace
}  // namespace ryan
