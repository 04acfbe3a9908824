// The model factory: option conflicts, a server gives the OpenAI client, a model file the
// embedded model (a missing file is a UserError naming it).
#include "models/load_model.h"

#include <gtest/gtest.h>

#include "core/diagnostic.h"
#include "models/openai_client.h"

namespace mm {
namespace {

TEST(LoadModel, ConflictsAndChoices) {
  ModelOptions o;
  EXPECT_EQ(model_options_conflict(o), "");
  o.server = "http://127.0.0.1:1";
  EXPECT_EQ(model_options_conflict(o), "--server needs --model-name NAME");
  EXPECT_THROW(load_model(o), UserError);
  o.model_name = "m";
  o.model = "some.json";
  EXPECT_EQ(model_options_conflict(o), "--model PATH and --server are exclusive");
  o.model = "embedded";
  EXPECT_EQ(model_options_conflict(o), "");
  o.server_flavour = "llamacpp";
  std::unique_ptr<Model> client = load_model(o);  // no connection is made yet
  EXPECT_NE(dynamic_cast<OpenAIClient*>(client.get()), nullptr);
  o.server_flavour = "nonsense";
  EXPECT_THROW(load_model(o), UserError);

  ModelOptions e;
  e.model_name = "m";
  EXPECT_EQ(model_options_conflict(e), "--model-name needs --server URL");
  e.model_name.clear();
  e.model = "/nonexistent/model.json";
  try {
    load_model(e);
    ADD_FAILURE() << "a missing model file must be refused";
  } catch (const UserError& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/model.json"), std::string::npos)
        << ex.what();
  }
}

}  // namespace
}  // namespace mm
