#include "apps/shard_manifest.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/metrics.h"
#include "apps/version.h"
#include "core/base/errors.h"
#include "core/base/hash64.h"

namespace blocksim {

using Json = nlohmann::ordered_json;

std::string StudyHash(std::string_view bytes) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a64(bytes)));
  return hex;
}

void WriteShardManifest(const ShardManifest& manifest, const std::string& path) {
  Json json;
  json["study"] = manifest.study;
  json["study_file"] = manifest.study_file;
  json["study_hash"] = manifest.study_hash;
  json["diagram"] = manifest.diagram;
  json["shard"] = manifest.shard;
  json["shards"] = manifest.shards;
  json["runs"] = {{"begin", manifest.runs.begin}, {"end", manifest.runs.end}};
  json["run_count"] = manifest.run_count;
  json["completed"] = manifest.completed;
  json["interrupted"] = manifest.interrupted;
  json["blocksim_version"] = kBlocksimVersion;
  WriteMetrics(json, path);
}

ShardManifest ReadShardManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error({path}, "cannot open file (is this a folder that sweep --shard wrote?)");
  try {
    const Json json = Json::parse(in);
    ShardManifest manifest;
    manifest.study = json.at("study").get<std::string>();
    manifest.study_file = json.at("study_file").get<std::string>();
    manifest.study_hash = json.at("study_hash").get<std::string>();
    manifest.diagram = json.at("diagram").get<std::string>();
    manifest.shard = json.at("shard").get<int>();
    manifest.shards = json.at("shards").get<int>();
    manifest.runs = {json.at("runs").at("begin").get<int>(), json.at("runs").at("end").get<int>()};
    manifest.run_count = json.at("run_count").get<int>();
    manifest.completed = json.at("completed").get<int>();
    manifest.interrupted = json.at("interrupted").get<bool>();
    return manifest;
  } catch (const nlohmann::json::exception& error) {
    throw Error({path}, std::string("not a shard.json: ") + error.what());
  }
}

}  // namespace blocksim
