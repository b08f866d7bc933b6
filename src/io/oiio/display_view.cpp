// A display view through OpenColorIO (module.h): the PNG preview's Filmic view
// (src/io/view_transform.cpp holds the config).
#include "io/oiio/module.h"

#include <OpenColorIO/OpenColorIO.h>

#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

namespace OCIO = OCIO_NAMESPACE;

namespace ryan::io::oiio {

namespace {

using Key = std::tuple<std::string, std::string, std::string, std::string>;

// Made once per key: parsing the config and building the processor cost milliseconds, and
// OpenColorIO's CPU processors are thread-safe.
OCIO::ConstCPUProcessorRcPtr processor(const Key& key) {
  static std::mutex mutex;
  static std::map<Key, OCIO::ConstCPUProcessorRcPtr> made;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = made.find(key);
  if (it != made.end()) return it->second;
  const auto& [yaml, from, display, view] = key;
  std::istringstream in(yaml);
  const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromStream(in);
  auto cpu =
      config->getProcessor(from.c_str(), display.c_str(), view.c_str(), OCIO::TRANSFORM_DIR_FORWARD)
          ->getDefaultCPUProcessor();
  return made.emplace(key, cpu).first->second;
}

}  // namespace

int displayView(const char* configYaml, const char* from, const char* display, const char* view,
                float* rgb, std::size_t pixels, char* error, std::size_t errorSize) {
  try {
    const auto cpu = processor({configYaml, from, display, view});
    OCIO::PackedImageDesc image(rgb, long(pixels), 1, 3);
    cpu->apply(image);
    return 0;
  } catch (const std::exception& e) {  // OCIO::Exception is one
    return fail(e.what(), error, errorSize);
  }
}

}  // namespace ryan::io::oiio
