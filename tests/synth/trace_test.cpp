#include "synth/trace_svg.h"

#include <gtest/gtest.h>

#include "compact/compact.h"
#include "synth/replay_model.h"
#include "synth/search.h"

namespace mm {
namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Trace, DrawsAcceptedRejectedAndBacktracks) {
  test::ReplayModel model(read_compact_graph(test::kSmallMaterial));
  model.fault = [](int idx, int c) -> std::optional<std::string> {
    if (idx == 6 && c < 2) return std::string("garbage");
    return std::nullopt;
  };
  SearchLog log;
  SearchOptions o;
  o.exec_size_log2 = 6;
  o.candidates = 1;
  o.calls_per_step = 1;
  o.log = &log;
  SearchResult r = run_search(model, o);
  ASSERT_TRUE(r.valid) << r.failure;
  TraceStats st;
  std::string svg = trace_svg(parse_search_log(log.jsonl()), &st);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(st.backtracks, 2);
  EXPECT_EQ(st.rejected, 2);
  EXPECT_EQ(st.states, r.stats.generated - r.stats.rejected);
  EXPECT_GT(st.width, 100);
  // Dashes are only used by backtrack arcs.
  EXPECT_GE(count(svg, "stroke-dasharray"), 1u);
  EXPECT_THROW(trace_svg({}), UserError);
}

}  // namespace
}  // namespace mm
