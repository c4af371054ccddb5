// libFuzzer target: the input is the text of a diagram file, taken as far as `blocksim run` takes
// it short of drawing pixels: load, compile, simulate a short stretch, build and lay out the
// figures. A blocksim::Error is the expected answer to a bad diagram; any other exception, a
// crash, a sanitizer report, a leak or a timeout is a finding.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/figure_builder.h"
#include "blocks/standard_blocks.h"
#include "core/base/errors.h"
#include "core/compiled_model.h"
#include "core/loader/diagram_loader.h"
#include "core/run_state.h"
#include "core/simulator.h"
#include "renderer/font.h"
#include "renderer/layout.h"
#include "renderer/render.h"

namespace blocksim {
namespace {

// The run is cut to this many steps of the diagram's <simulation step>, and its output grid to
// this many rows: enough to reach every block's equations and a few events, short enough for
// the paper's diagrams (whose motors' friction locates a zero crossing at almost every step) to
// take tens of milliseconds.
constexpr double kMaxSteps = 20;
// A run whose own sample times or events ask for more major steps than this within the cut
// stretch is skipped: it is slow by request, not by fault.
constexpr int kMaxScheduled = 200;

// A private directory laid out as the repository is, so that the seed corpus's includes
// resolve: the input is diagrams/paper/input.xml (the paper's diagrams include
// "../../models/pmdc_drive.xml"), and the project's models lie both in models/ and beside the
// input (tests and hand-written seeds include "pmdc_drive.xml").
class FuzzFolder {
 public:
  FuzzFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "blocksim_fuzz_XXXXXX");
    if (!mkdtemp(pattern.data())) std::abort();
    root_ = pattern;
    const std::filesystem::path input_dir = root_ / "diagrams" / "paper";
    std::filesystem::create_directories(input_dir);
    std::filesystem::create_directories(root_ / "models");
    for (const auto& entry : std::filesystem::directory_iterator(BLOCKSIM_MODELS_DIR)) {
      if (entry.path().extension() != ".xml") continue;
      std::filesystem::copy_file(entry.path(), root_ / "models" / entry.path().filename());
      std::filesystem::copy_file(entry.path(), input_dir / entry.path().filename());
    }
    input_ = (input_dir / "input.xml").string();
  }
  ~FuzzFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }

  const std::string& Write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream(input_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return input_;
  }

 private:
  std::filesystem::path root_;
  std::string input_;
};

// Whether more than kMaxScheduled sample hits or events fall before `stop`. A schedule that
// stops advancing is left to the simulator, which must cope with it.
bool ScheduleTooDense(const CompiledModel& model, double start, double stop) {
  const RunState state(model);
  double time = start;
  for (int hits = 0; hits < kMaxScheduled; ++hits) {
    const double next = model.NextScheduledTime(state, time);
    if (!(next > time) || next >= stop) return false;
    time = next;
  }
  return true;
}

void LoadRunAndLayOut(const std::string& path, const renderer::Font& font) {
  LoadedFile file = LoadDiagram(path, StandardBlocks());
  const LoadedDiagram& loaded = file.loaded;
  SimulatorConfig config = loaded.config;
  config.stop = std::min(config.stop, config.start + kMaxSteps * config.step);
  if (config.output_step > 0) {
    config.output_step = std::max(config.output_step, (config.stop - config.start) / kMaxSteps);
  }
  CompiledModel model = CompileLoaded(std::move(file.diagram), loaded);
  if (ScheduleTooDense(model, config.start, config.stop)) return;
  Simulator simulator(model, config, loaded.logs);
  simulator.Run();
  CheckFigureSignals(loaded.figures, simulator.log().names());
  for (const FigureSpec& spec : loaded.figures) {
    renderer::LayoutFigure(BuildFigure(spec, simulator.log()), font);
  }
}

}  // namespace
}  // namespace blocksim

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const blocksim::FuzzFolder folder;
  static const blocksim::renderer::Font font(blocksim::renderer::DefaultFontPath());
  try {
    blocksim::LoadRunAndLayOut(folder.Write(data, size), font);
  } catch (const blocksim::Error&) {
    // The diagram was rejected with a message: what bad input should get.
  }
  return 0;
}
