#include "models/load_model.h"

#include "core/diagnostic.h"
#include "models/embedded.h"
#include "models/openai_client.h"

namespace mm {

std::string model_options_conflict(const ModelOptions& o) {
  if (!o.server.empty()) {
    if (o.model_name.empty()) return "--server needs --model-name NAME";
    if (!o.model.empty() && o.model != "embedded") return "--model PATH and --server are exclusive";
    return {};
  }
  if (!o.model_name.empty()) return "--model-name needs --server URL";
  return {};
}

std::unique_ptr<Model> load_model(const ModelOptions& o) {
  if (std::string why = model_options_conflict(o); !why.empty())
    throw UserError("", o.server.empty() ? "--model-name" : "--server", why);
  if (!o.server.empty()) {
    OpenAIClientOptions co;
    co.base_url = o.server;
    co.model_name = o.model_name;
    co.flavour = parse_server_flavour(o.server_flavour, "--server-flavour");
    co.api_key_env = o.api_key_env;
    co.use_completions = o.completions;
    return std::make_unique<OpenAIClient>(co);
  }
  return load_embedded_model(o.model == "embedded" ? std::string{} : o.model);
}

}  // namespace mm
