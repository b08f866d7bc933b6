#include "shot/yaml_syntax.h"

#include <yaml.h>

#include <memory>

namespace ryan::shot {

std::optional<YamlProblem> yamlProblem(const std::string& text) {
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser))
    return YamlProblem{1, 1, "YAML syntax error: out of memory"};
  const std::unique_ptr<yaml_parser_t, void (*)(yaml_parser_t*)> owner(&parser, yaml_parser_delete);
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()),
                               text.size());
  int documents = 0;
  for (;;) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      std::string message =
          std::string("YAML syntax error: ") + (parser.problem ? parser.problem : "cannot parse");
      if (parser.context) message += std::string(" (") + parser.context + ")";
      return YamlProblem{int(parser.problem_mark.line) + 1, int(parser.problem_mark.column) + 1,
                         message};
    }
    const yaml_event_type_t type = event.type;
    const yaml_mark_t at = event.start_mark;
    yaml_event_delete(&event);
    if (type == YAML_DOCUMENT_START_EVENT) ++documents;
    // Where the second document's content starts (its first node), as yaml-cpp's mark would.
    if (documents == 2 && (type == YAML_SCALAR_EVENT || type == YAML_SEQUENCE_START_EVENT ||
                           type == YAML_MAPPING_START_EVENT || type == YAML_ALIAS_EVENT))
      return YamlProblem{int(at.line) + 1, int(at.column) + 1,
                         "a second YAML document: a shot file holds one"};
    if (type == YAML_STREAM_END_EVENT) return std::nullopt;
  }
}

}  // namespace ryan::shot
