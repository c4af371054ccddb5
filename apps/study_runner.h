#pragma once
// One compiled model serving many runs: the diagram's files are read once, the diagram is loaded
// and compiled once, and each run loads an instance with its own overrides (evaluating the
// expressions again, reading no file) and hands the block parameters that differ from the
// compiled ones to its run state. A run whose overrides change a structural parameter (a width,
// an order) cannot share the layout: it gets a compile of its own, and says so.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/block_registry.h"
#include "core/compiled_model.h"
#include "core/loader/diagram_source.h"
#include "core/loader/loaded_diagram.h"
#include "core/signal_log.h"
#include "core/simulator.h"
#include "core/study/study_definition.h"

namespace blocksim {

struct StudyRunResult {
  std::string error;  // empty when the run finished
  double end_time = 0;
  RunStats stats;
  // The final value of every performance index (CompiledModel::PerformanceIndices), in order.
  std::vector<std::pair<std::string, double>> indices;
  SignalLog log{{}};        // the diagram's logged signals, or those Run was asked to keep
  bool recompiled = false;  // a structural parameter differed from the base: own compile

  bool ok() const { return error.empty(); }
};

class StudyRunner {
 public:
  // Loads and compiles `source` with the `base` options. Throws Error as loading does.
  StudyRunner(const DiagramSource& source, const BlockRegistry& registry, LoadOptions base);

  const CompiledModel& model() const { return model_; }
  const LoadedDiagram& loaded() const { return loaded_; }

  // One run with `overrides` after the base ones and, if given, `seed` as its run seed (as
  // --seed) and only the signals `keep` selects in its log (kept_signals.h): a study keeping a
  // few saves copying the whole log, whose fresh pages cost a Figure 4 run about 2 %. A load or
  // simulation error is reported in the result, not thrown, so one failing run does not stop a
  // study. Safe to call from several threads at once.
  StudyRunResult Run(const std::vector<std::pair<std::string, std::string>>& overrides,
                     std::optional<std::uint64_t> seed = std::nullopt,
                     const Keep* keep = nullptr) const;

 private:
  StudyRunner(const DiagramSource& source, const BlockRegistry& registry, LoadOptions base,
              LoadedFile file);

  const DiagramSource& source_;
  const BlockRegistry& registry_;
  LoadOptions base_;
  LoadedDiagram loaded_;
  CompiledModel model_;
};

}  // namespace blocksim
