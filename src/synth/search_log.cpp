#include "synth/search_log.h"

#include <nlohmann/json.hpp>

#include "compact/compact.h"
#include "core/diagnostic.h"

namespace mm {

using nlohmann::json;

std::string log_entry_to_json(const LogEntry& e) {
  json j;
  j["event"] = e.event;
  if (e.event == "start") {
    j["graph"] = e.graph_name;
    j["mode"] = e.mode;
  }
  if (e.event == "attempt" || e.event == "model_error") j["step"] = e.step;
  j["parent"] = e.parent;
  j["state"] = e.state;
  if (!e.candidate.empty() || e.event == "attempt") j["candidate"] = e.candidate;
  if (!e.outcome.empty()) j["outcome"] = e.outcome;
  if (!e.error.empty()) j["error"] = e.error;
  if (!e.repairs.empty()) {
    json r = json::array();
    for (const auto& x : e.repairs) {
      json o{{"kind", x.kind}, {"field", x.field}, {"detail", x.detail}};
      if (!x.inserted.empty()) o["inserted"] = x.inserted;
      r.push_back(std::move(o));
    }
    j["repairs"] = std::move(r);
  }
  if (!e.node_text.empty()) j["node_text"] = e.node_text;
  j["nodes"] = e.nodes;
  if (e.executed >= 0) j["executed"] = e.executed;
  if (e.event == "backtrack") {
    j["dropped"] = e.dropped;
    j["i"] = e.backtrack_index;
  }
  j["seconds"] = e.seconds;
  if (e.model_seconds > 0) j["model_seconds"] = e.model_seconds;
  if (e.distance >= 0) j["distance"] = e.distance;
  if (!e.stats.empty()) j["stats"] = e.stats;
  // Replacement of invalid UTF-8: model text is arbitrary bytes.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string SearchLog::jsonl() const {
  std::string out;
  for (const auto& e : entries_) {
    out += log_entry_to_json(e);
    out += '\n';
  }
  return out;
}

namespace {

[[noreturn]] void log_error(const std::string& file, int line, const std::string& msg) {
  Diagnostic d;
  d.file = file;
  d.field = "line " + std::to_string(line);
  d.message = msg;
  throw UserError(d);
}

}  // namespace

std::vector<LogEntry> parse_search_log(std::string_view text, const std::string& file) {
  std::vector<LogEntry> out;
  int line_no = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) log_error(file, line_no, "not a JSON object");
    try {
      LogEntry e;
      e.event = j.at("event").get<std::string>();
      e.step = j.value("step", 0);
      e.parent = j.value("parent", -1);
      e.state = j.value("state", -1);
      e.candidate = j.value("candidate", std::string{});
      e.outcome = j.value("outcome", std::string{});
      e.error = j.value("error", std::string{});
      e.node_text = j.value("node_text", std::string{});
      e.nodes = j.value("nodes", 0);
      e.executed = j.value("executed", -1);
      e.dropped = j.value("dropped", 0);
      e.backtrack_index = j.value("i", 0);
      e.seconds = j.value("seconds", 0.0);
      e.model_seconds = j.value("model_seconds", 0.0);
      e.distance = j.value("distance", -1.0);
      e.graph_name = j.value("graph", std::string{});
      e.mode = j.value("mode", std::string{});
      if (j.contains("repairs"))
        for (const auto& r : j.at("repairs"))
          e.repairs.push_back({r.at("kind").get<std::string>(), r.value("field", std::string{}),
                               r.value("detail", std::string{}),
                               r.value("inserted", std::string{})});
      if (j.contains("stats"))
        for (const auto& [k, v] : j.at("stats").items()) e.stats[k] = v.get<double>();
      out.push_back(std::move(e));
    } catch (const json::exception& ex) {
      log_error(file, line_no, std::string("bad log entry: ") + ex.what());
    }
  }
  return out;
}

Graph replay_search_log(const std::vector<LogEntry>& entries, const Catalog& catalog) {
  std::map<int, std::pair<int, std::string>> states;  // state -> (parent, node text)
  Graph g;
  g.name = "generated";
  int final_state = 0;
  for (const auto& e : entries) {
    if (e.event == "start" && !e.graph_name.empty()) g.name = e.graph_name;
    if (e.event == "restart") states.clear();  // a new whole graph starts from state 0
    if (((e.event == "attempt" && (e.outcome == "accepted" || e.outcome == "unchecked")) ||
         e.event == "seed") &&
        e.state > 0) {
      states[e.state] = {e.parent, e.node_text};
      final_state = e.state;
    }
    if (e.event == "attempt" && e.outcome == "end") final_state = e.parent;
    if (e.event == "summary" && e.state >= 0) final_state = e.state;
  }
  std::vector<const std::string*> path;
  for (int s = final_state; s != 0;) {
    auto it = states.find(s);
    if (it == states.end())
      throw UserError("", "state " + std::to_string(s),
                      "the search log does not record how this state was reached");
    path.push_back(&it->second.second);
    if (path.size() > states.size())
      throw UserError("", "state " + std::to_string(s), "the search log's states form a cycle");
    s = it->second.first;
  }
  for (auto p = path.rbegin(); p != path.rend(); ++p) {
    std::string_view t = **p;
    size_t pos = 0;
    while (pos < t.size()) {
      size_t end = t.find('\n', pos);
      if (end == std::string_view::npos) end = t.size();
      std::string_view line = t.substr(pos, end - pos);
      pos = end + 1;
      if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
      g.nodes.push_back(read_compact_node(line, catalog));
    }
  }
  return g;
}

}  // namespace mm
