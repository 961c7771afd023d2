#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "report/analysis.h"
#include "timing/memory_counters.h"

namespace p5 {

// --bottlenecks: for each effect made free in turn, the clocks per steady iteration it
// saves (none when either run has no steady state).
struct Saving {
  std::string_view effect;  // the JSON key
  std::optional<double> clocks;
};

// What the views of one analyze run read.
struct ViewInputs {
  const Analysis& analysis;
  const std::vector<int>& lines;                     // the source line of each static instruction
  const std::vector<std::string>& files;             // its file, when there are several
  const MemoryCounters& memory;                      // whole-run counters of the memory hierarchy
  const std::vector<Saving>* bottlenecks = nullptr;  // when the ablation runs were made
};

// What a view needs besides the base run's Analysis.
enum class ViewNeeds {
  Nothing,
  TimelineRecords,  // the analysis keeps the first iterations' records
  AblationRuns,     // the run again with each effect made free (driver/ablations.h)
};

// One view of `p5sim analyze`: its flag, and its text and JSON functions.
struct View {
  std::string_view key;   // its name, and its key in the JSON document
  std::string_view flag;  // the command-line flag that asks for it; empty: always shown
  std::string_view help;
  bool in_text_by_default;  // shown without its flag
  bool in_json_by_default;  // in every JSON document, asked for or not
  ViewNeeds needs;
  std::string (*text)(const ViewInputs&);     // null: JSON only
  nlohmann::json (*json)(const ViewInputs&);  // null: text only
};

// The views in print order (the JSON document is keyed, so its order is the keys').
std::span<const View> analyze_views();

// Which views a run shows: asked[i] says whether analyze_views()[i]'s flag was given.
struct ViewChoice {
  std::vector<bool> asked = std::vector<bool>(analyze_views().size(), false);

  bool in_text(size_t view) const {
    return asked[view] || analyze_views()[view].in_text_by_default;
  }
  bool in_json(size_t view) const {
    return asked[view] || analyze_views()[view].in_json_by_default;
  }
  // Whether a view that is asked for or on by default needs this.
  bool needs(ViewNeeds what) const;
};

}  // namespace p5
