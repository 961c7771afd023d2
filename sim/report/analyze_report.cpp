#include "report/analyze_report.h"

#include <fmt/format.h>

#include "report/json_report.h"

namespace p5 {

std::string analyze_text(const ViewInputs& in, const ViewChoice& choice, const std::string& file,
                         bool loop) {
  std::string out = fmt::format("{} ({} mode)\n", file, loop ? "loop" : "block");
  for (size_t i = 0; i < analyze_views().size(); ++i)
    if (analyze_views()[i].text && choice.in_text(i)) out += '\n' + analyze_views()[i].text(in);
  return out;
}

nlohmann::json analyze_json(const ViewInputs& in, const ViewChoice& choice,
                            const nlohmann::json& parameters, const MachineConfig& m) {
  nlohmann::json doc = report_document(parameters, m);
  for (size_t i = 0; i < analyze_views().size(); ++i) {
    const View& v = analyze_views()[i];
    if (v.json && choice.in_json(i)) doc[std::string(v.key)] = v.json(in);
  }
  return doc;
}

std::string ticks_only_text(const Analysis& a) {
  return a.has_steady_state() ? fmt::format("{:.2f}\n", a.ticks_per_iteration()) : "n/a\n";
}

std::string analyze_notes(const Analysis& a, bool mem_over_code) {
  std::string out;
  if (mem_over_code)
    out += "note: --mem loads over the file's code: the instruction views list the code that ran\n";
  const IterationFacts& facts = a.facts();
  if (a.iterations_done() < facts.requested) {
    out += fmt::format("note: the code stopped ({}) after {} of {} iterations\n",
                       facts.ended.empty() ? "aborted" : facts.ended, a.iterations_done(),
                       facts.requested);
    if (a.warmup() < facts.warmup_requested)
      out += fmt::format("note: warm-up {} instead of {}: the default for a run of {} iterations\n",
                         a.warmup(), facts.warmup_requested, a.iterations_done());
  }
  if (!a.has_steady_state()) out += "note: no steady state: no iteration followed the warm-up\n";
  return out;
}

}  // namespace p5
