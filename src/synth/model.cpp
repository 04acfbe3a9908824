#include "synth/model.h"

#include "core/diagnostic.h"

namespace mm {

const char* prompt_mode_name(PromptMode m) {
  switch (m) {
    case PromptMode::Text:
      return "text";
    case PromptMode::Mixed:
      return "mixed";
    case PromptMode::Graph:
      return "graph";
  }
  return "text";
}

PromptMode parse_prompt_mode(const std::string& s, const std::string& field_for_errors) {
  if (s == "text") return PromptMode::Text;
  if (s == "mixed") return PromptMode::Mixed;
  if (s == "graph") return PromptMode::Graph;
  throw UserError("", field_for_errors,
                  "unknown prompt mode '" + s + "' (expected text, mixed or graph)");
}

}  // namespace mm
