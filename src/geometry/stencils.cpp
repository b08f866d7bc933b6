// Stencil tables flattened onto the base vertices, and their evaluation: the whole per-frame
// cost of refining positions and face-varying attributes (docs/subdivision.md).
#include <opensubdiv/far/stencilTableFactory.h>

#include <algorithm>

#include "geometry/subdivision_detail.h"
#include "ryan/error.h"

namespace ryan::geometry_detail {

namespace osd = OpenSubdiv;

Stencils Stencils::from(const osd::Far::StencilTableReal<float>& t,
                        const std::vector<std::uint32_t>& remap) {
  Stencils s;
  const int n = t.GetNumStencils();
  s.offsets.resize(std::size_t(n) + 1);
  const auto& sizes = t.GetSizes();
  const auto& idx = t.GetControlIndices();
  const auto& w = t.GetWeights();
  s.indices.reserve(idx.size());
  s.weights.assign(w.begin(), w.end());
  std::uint32_t at = 0;
  for (int i = 0; i < n; ++i) {
    s.offsets[std::size_t(i)] = at;
    at += std::uint32_t(sizes[std::size_t(i)]);
  }
  s.offsets[std::size_t(n)] = at;
  for (int k : idx) s.indices.push_back(remap[std::size_t(k)]);
  return s;
}

template <std::size_t Stride>
void Stencils::applyFixed(const float* src, float* dst) const {
  const auto n = std::ptrdiff_t(count());
#pragma omp parallel for schedule(static) if (worthThreads(std::size_t(n)))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    float acc[Stride] = {};
    for (std::uint32_t k = offsets[std::size_t(i)]; k < offsets[std::size_t(i) + 1]; ++k) {
      const float wk = weights[k];
      const float* in = src + std::size_t(indices[k]) * Stride;
      for (std::size_t c = 0; c < Stride; ++c) acc[c] += wk * in[c];
    }
    std::copy_n(acc, Stride, dst + std::size_t(i) * Stride);
  }
}

// applyFixed<S> for the S in `Strides` that equals `stride`; false when none does.
template <std::size_t... Strides>
bool Stencils::applyAnyFixed(const float* src, float* dst, std::size_t stride) const {
  return ((stride == Strides && (applyFixed<Strides>(src, dst), true)) || ...);
}

void Stencils::apply(const float* src, float* dst, std::size_t stride) const {
  // The strides the attribute layouts give most often get their own unrolled loop.
  if (applyAnyFixed<2, 3, 4, 6, 8, 10, 12>(src, dst, stride)) return;
  const auto n = std::ptrdiff_t(count());
#pragma omp parallel for schedule(static) if (worthThreads(std::size_t(n)))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    float* out = dst + std::size_t(i) * stride;
    std::fill(out, out + stride, 0.0f);
    for (std::uint32_t k = offsets[std::size_t(i)]; k < offsets[std::size_t(i) + 1]; ++k) {
      const float wk = weights[k];
      const float* in = src + std::size_t(indices[k]) * stride;
      for (std::size_t c = 0; c < stride; ++c) out[c] += wk * in[c];
    }
  }
}

LastLevelStencils lastLevelStencils(const osd::Far::TopologyRefiner& refiner, int level,
                                    const WeldedBase& welded, const std::string& who) {
  // The Real<float> factory: the plain StencilTableFactory downcasts its result to
  // StencilTable, which UBSan reports as an invalid downcast.
  using Factory = osd::Far::StencilTableFactoryReal<float>;
  Factory::Options so;
  so.generateOffsets = true;
  so.generateControlVerts = false;
  so.generateIntermediateLevels = false;  // only the last level, factorised onto the base
  so.factorizeIntermediateLevels = true;
  so.maxLevel = unsigned(level);
  so.interpolationMode = Factory::INTERPOLATE_VERTEX;
  std::unique_ptr<const osd::Far::StencilTableReal<float>> vst(Factory::Create(refiner, so));
  so.interpolationMode = Factory::INTERPOLATE_FACE_VARYING;
  so.fvarChannel = 0;
  std::unique_ptr<const osd::Far::StencilTableReal<float>> fst(Factory::Create(refiner, so));
  if (!vst || !fst) throw RenderError(who + ": OpenSubdiv built no stencil table");
  return {Stencils::from(*vst, welded.weldedRep), Stencils::from(*fst, welded.fvarRep)};
}

}  // namespace ryan::geometry_detail
