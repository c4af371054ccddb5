#pragma once
// The chains of lags that the scale and memory benchmarks measure.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace blocksim::bench {

// Each chain runs rk4 for kChainSteps steps of kChainStep.
constexpr double kChainStep = 1e-3;
constexpr int kChainSteps = 200;

// The chain lengths measured, 10 .. 10,000 leaves, as benchmark arguments.
inline void ChainLengths(benchmark::internal::Benchmark* benchmark) {
  for (int leaves : {10, 100, 1000, 10000}) benchmark->Arg(leaves);
}

// A chain of `leaves` first-order lags 1/(s + 1) driven by a unit step, as a diagram file in the
// temporary directory, its last lag logged every 10 steps.
inline std::filesystem::path WriteChainFile(int leaves) {
  std::string blocks =
      "<block name=\"input\" type=\"Step\" time=\"0\" before=\"0\" after=\"1\"/>\n";
  std::string connections;
  std::string upstream = "input.y";
  for (int k = 0; k < leaves; ++k) {
    const std::string name = "lag" + std::to_string(k);
    blocks += "<block name=\"" + name +
              "\" type=\"TransferFunction\" numerator=\"1\" denominator=\"1 1\"/>\n";
    connections += "<connect from=\"" + upstream + "\" to=\"" + name + ".u\"/>\n";
    upstream = name + ".y";
  }
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("blocksim_scale_chain_" + std::to_string(leaves) + ".xml");
  std::ofstream(path) << "<diagram name=\"chain\">\n<simulation stop=\"" << kChainSteps * kChainStep
                      << "\" solver=\"rk4\" step=\"" << kChainStep << "\" output-step=\""
                      << 10 * kChainStep << "\"/>\n<blocks>\n"
                      << blocks << "</blocks>\n<connections>\n"
                      << connections << "</connections>\n<log><signal port=\"" << upstream
                      << "\" as=\"last\"/></log>\n</diagram>\n";
  return path;
}

}  // namespace blocksim::bench
