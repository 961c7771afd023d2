#include "report/view_registry.h"

#include "report/json_report.h"
#include "report/text_views.h"

namespace p5 {
namespace {

const View kViews[] = {
    {"summary", "", "", true, true, ViewNeeds::Nothing,
     [](const ViewInputs& in) { return summary_text(in.analysis); },
     [](const ViewInputs& in) { return summary_json(in.analysis); }},
    {"instructions", "", "", true, true, ViewNeeds::Nothing,
     [](const ViewInputs& in) { return instruction_info_text(in.analysis, in.lines, in.files); },
     [](const ViewInputs& in) { return instructions_json(in.analysis, in.lines, in.files); }},
    {"memory", "--memory", "per instruction: accesses, L1 misses and the clocks memory cost", false,
     true, ViewNeeds::Nothing,
     [](const ViewInputs& in) { return memory_text(in.analysis, in.memory); },
     [](const ViewInputs& in) { return memory_json(in.memory); }},
    {"pairs", "--pairs", "one row per issue clock of a steady iteration", false, false,
     ViewNeeds::Nothing, [](const ViewInputs& in) { return pairs_text(in.analysis); }, nullptr},
    {"timeline", "--timeline", "clock grid of the first iterations", false, false,
     ViewNeeds::TimelineRecords, [](const ViewInputs& in) { return timeline_text(in.analysis); },
     [](const ViewInputs& in) { return timeline_json(in.analysis); }},
    {"bottlenecks", "--bottlenecks", "rerun with each effect free", false, false,
     ViewNeeds::AblationRuns,
     [](const ViewInputs& in) { return bottlenecks_text(*in.bottlenecks); },
     [](const ViewInputs& in) { return bottlenecks_json(*in.bottlenecks); }},
};

}  // namespace

std::span<const View> analyze_views() { return kViews; }

bool ViewChoice::needs(ViewNeeds what) const {
  for (size_t i = 0; i < asked.size(); ++i)
    if (analyze_views()[i].needs == what && (in_text(i) || in_json(i))) return true;
  return false;
}

}  // namespace p5
