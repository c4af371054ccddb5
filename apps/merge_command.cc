#include "apps/merge_command.h"

#include <chrono>
#include <exception>
#include <filesystem>
#include <map>

#include "apps/error_report.h"
#include "apps/shard_manifest.h"
#include "apps/sweep_outputs.h"
#include "apps/sweep_report.h"
#include "core/base/errors.h"
#include "core/loader/study_parser.h"
#include "core/study/study_runs.h"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

struct ShardDir {
  std::string dir;
  ShardManifest manifest;
};

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

std::string Of(const ShardManifest& manifest) {
  return "shard " + std::to_string(manifest.shard) + " of " + std::to_string(manifest.shards);
}

// The shards by k, checked to be one study split one way, each once, none missing or cut short.
std::vector<ShardDir> CheckShards(const std::vector<std::string>& dirs) {
  std::map<int, ShardDir> by_shard;
  const ShardDir* first = nullptr;
  for (const std::string& dir : dirs) {
    ShardDir shard{dir, ReadShardManifest((fs::path(dir) / "shard.json").string())};
    const ShardManifest& m = shard.manifest;
    if (first && m.study_hash != first->manifest.study_hash) {
      throw Error({dir}, "a shard of study " + Quoted(m.study) + " (study file hash " +
                             m.study_hash + "), but " + Quoted(first->dir) + " is of study " +
                             Quoted(first->manifest.study) + " (hash " +
                             first->manifest.study_hash + "): shards of different studies");
    }
    if (first && m.shards != first->manifest.shards) {
      throw Error({dir}, Of(m) + ", but " + Quoted(first->dir) + " is " + Of(first->manifest) +
                             ": the shards must split the study into the same number");
    }
    if (m.interrupted || m.completed != m.runs.size()) {
      throw Error({dir}, Of(m) + " is incomplete: " + std::to_string(m.completed) + " of its " +
                             std::to_string(m.runs.size()) +
                             " runs finished; run it again with --shard " +
                             std::to_string(m.shard) + "/" + std::to_string(m.shards));
    }
    const auto [place, inserted] = by_shard.emplace(m.shard, shard);
    if (!inserted) {
      throw Error({dir},
                  Of(m) + " is given twice: " + Quoted(place->second.dir) + " and " + Quoted(dir));
    }
    if (!first) first = &place->second;
  }
  std::vector<ShardDir> shards;
  for (int k = 0; k < first->manifest.shards; ++k) {
    const auto found = by_shard.find(k);
    if (found == by_shard.end()) {
      const std::string n = std::to_string(first->manifest.shards);
      throw Error({}, "shard " + std::to_string(k) + " of " + n + " of study " +
                          Quoted(first->manifest.study) + " is missing (a folder shard-" +
                          std::to_string(k) + "-of-" + n + "): a merge needs every shard once");
    }
    shards.push_back(found->second);
  }
  return shards;
}

// The study the shards ran, read again from its file, which must not have changed since.
StudyDefinition ReadShardStudy(const ShardDir& shard) {
  const XmlSource xml = XmlSource::Read(shard.manifest.study_file);
  if (StudyHash(xml.text()) != shard.manifest.study_hash) {
    throw Error({shard.manifest.study_file},
                "the study file has changed since the shards ran (its hash is now " +
                    StudyHash(xml.text()) + ", theirs " + shard.manifest.study_hash + ")");
  }
  return ParseStudy(xml).definition;
}

SweepResults Merge(const std::vector<ShardDir>& shards) {
  SweepResults results;
  results.study = ReadShardStudy(shards.front());
  const int run_count = RunCount(results.study);
  results.diagram = shards.front().manifest.diagram;
  results.range = {0, run_count};
  for (const ShardDir& shard : shards) {
    const RunRange range = Shard(run_count, shard.manifest.shard, shard.manifest.shards);
    RunsCsv table = ReadRunTable(shard.dir, results.study);
    const bool exact = static_cast<int>(table.records.size()) == range.size() &&
                       (range.size() == 0 || (table.records.front().point.index == range.begin &&
                                              table.records.back().point.index == range.end - 1));
    if (!exact) {
      throw Error({(fs::path(shard.dir) / "runs.csv").string()},
                  Of(shard.manifest) + " must hold runs " + std::to_string(range.begin) + " to " +
                      std::to_string(range.end - 1) + ", one row each");
    }
    if (&shard != &shards.front() && table.index_names != results.index_names) {
      throw Error({(fs::path(shard.dir) / "runs.csv").string()},
                  "its performance indices differ from those of " + Quoted(shards.front().dir));
    }
    results.index_names = std::move(table.index_names);
    for (RunRecord& record : table.records) results.records.push_back(std::move(record));
  }
  return results;
}

}  // namespace

int MergeCommand(const MergeOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const SweepResults results = Merge(CheckShards(options.shard_dirs));
    const fs::path dir = StudyOutputDir(options.output_dir, results.study);
    WriteStudyOutputs(results, dir);
    ReportSweep(results, dir, options.quiet, out, err);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!options.quiet) out << WallTimeLine(seconds, 0) << '\n';
    return results.failures() ? 1 : 0;
  } catch (const std::exception& error) {
    err << ErrorReport(error, "blocksim merge") << '\n';
    return 1;
  }
}

}  // namespace blocksim
