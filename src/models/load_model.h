#pragma once
// Choosing the model of a synthesis run: the embedded model (the build's default or a trained
// model file) or an OpenAI-compatible server through OpenAIClient. One factory for the CLI
// commands (generate; serve serves an embedded model only) and for library users.
#include <memory>
#include <string>

#include "synth/model.h"

namespace mm {

struct ModelOptions {
  std::string model;       // "" or "embedded": the default embedded model; else a model file
  std::string server;      // an OpenAI-compatible server URL: a client instead of `model`
  std::string model_name;  // the model's name on `server` (required with it)
  std::string server_flavour = "openai";  // llamacpp, vllm, sglang or openai (grammar field)
  std::string api_key_env = "OPENAI_API_KEY";
  bool completions = false;  // text mode through /v1/completions
};

// What is contradictory in `o` ("--server needs --model-name NAME", ...), empty when nothing:
// callers that report usage errors check this first.
std::string model_options_conflict(const ModelOptions& o);

// The model `o` selects. Throws UserError for a conflict (model_options_conflict), an unknown
// flavour, or a model file that is missing or corrupt.
std::unique_ptr<Model> load_model(const ModelOptions& o);

}  // namespace mm
